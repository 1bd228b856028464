"""Sampling and quantisation (chapter 3, section 3.1; chapter 2, section 2.6).

Sampling makes the positions discrete: the image becomes the array
``f[i, j]``, indexed ``(row, col)``. Quantisation makes the values discrete:
each real intensity is replaced by one of the integers ``0 .. L-1``.
:func:`quantize` is the shared building block for the second step; contrast
stretching (section 3.2.1) is quantisation over the image's own range.
"""
import numpy as np

from ._rounding import round_half_up
from ._validate import as_intensity_image, as_real_array, check_int, check_interval, check_levels, check_positive
from .filtering import gaussian_blur


def _level_dtype(levels):
    # The smallest unsigned type that holds L - 1: uint8 for L <= 256, uint16 for L <= 65536.
    return np.min_scalar_type(levels - 1)


def _nearest_levels(values, levels, low, high):
    """Nearest of L evenly spaced levels on [low, high], ties half up, saturating outside."""
    clipped = np.clip(values.astype(np.float64), low, high)
    scaled = (clipped - low) / (high - low) * (levels - 1)
    return round_half_up(scaled).astype(_level_dtype(levels))


def _quantize_kernel(image, levels, low, high):
    """Private kernel: the same rule, by look-up table for 8- and 16-bit unsigned images."""
    if image.dtype.kind == "u" and image.dtype.itemsize <= 2:
        every_value = np.arange(np.iinfo(image.dtype).max + 1)
        return _nearest_levels(every_value, levels, low, high).take(image)
    return _nearest_levels(image, levels, low, high)


def quantize(image, *, levels, value_range=(0.0, 1.0)):
    """Quantise real intensities to the integers ``0 .. levels-1``.

    The interval ``value_range = (low, high)`` is divided by ``levels`` evenly
    spaced reconstruction values ``low + k (high - low) / (L - 1)``; every
    intensity goes to the index ``k`` of the nearest one, ties rounded half up:
    ``k = floor((f - low) / (high - low) * (L - 1) + 0.5)``. Intensities below
    ``low`` or above ``high`` saturate at 0 and L - 1.

    Parameters
    ----------
    image : (M,) or (M, N) or (M, N, C) array_like of int or float
        Intensities, in the units of ``value_range``; finite.
    levels : int
        Number of output levels L, at least 2 (256 for 8 bits).
    value_range : (float, float), optional
        The intensities ``(low, high)`` that map to 0 and L - 1, ``low < high``.
        Default ``(0.0, 1.0)``: normalised intensities.

    Returns
    -------
    quantized : ndarray, same shape as ``image``
        Levels ``0 .. L-1`` as the smallest unsigned integer dtype that holds
        L - 1: uint8 for L <= 256, uint16 for L <= 65536.

    See Also
    --------
    solutions._rounding.round_half_up : The rounding rule of the reference.
    solutions.point_ops.stretch_contrast : Quantisation over the image's own range.

    References
    ----------
    .. [1] Lecture notes, section 2.6.1 and Figure 2.20 (sampling and
           quantisation); section 3.1, quantisation to the integers 0 .. 255.

    Examples
    --------
    >>> quantize([[0.0, 0.2, 0.5, 1.0]], levels=4).tolist()
    [[0, 1, 2, 3]]
    >>> quantize([[0.0, 0.5, 1.0]], levels=256).dtype
    dtype('uint8')
    """
    image = as_intensity_image(image, ndims=(1, 2, 3))
    levels = check_levels(levels)
    low, high = check_interval(value_range, "value_range")
    return _quantize_kernel(image, levels, low, high)


# ---------------------------------------------------------------------------
# 2.6.1 Sampling and quantising a scan line (Figures 2.20-2.21)
# ---------------------------------------------------------------------------

def _sample_positions(length, samples):
    """Centres of ``samples`` equal cells across a line of ``length`` fine samples, in fine-sample units."""
    # Cell k spans [k, k + 1) cell widths; its centre is (2k + 1) / 2 widths, in sample-centre units - 1/2.
    return (2 * np.arange(samples, dtype=np.float64) + 1) / 2 * (length / samples) - 0.5


def sample_scan_line(profile, samples):
    """Sample a finely resolved intensity profile at ``samples`` evenly spaced points.

    The profile stands in for the continuous scan line of Figure 2.20(b):
    ``profile[i]`` is its value at the position ``i``. The line is cut into
    ``samples`` equal cells and read at each cell's centre, by linear
    interpolation between the two nearest fine samples. Positions are kept
    discrete, values stay continuous: quantise them with :func:`quantize`.

    Parameters
    ----------
    profile : (L,) array_like of int or float
        The fine profile, L >= 1, finite.
    samples : int
        Number of samples, from 1 to L.

    Returns
    -------
    positions : (samples,) ndarray of float64
        Where each sample was taken, in units of the fine profile's index.
    values : (samples,) ndarray of float64
        The profile's values there.

    See Also
    --------
    digitize_scan_line : Sampling followed by quantisation.

    References
    ----------
    .. [1] Lecture notes, section 2.6.1 and Figure 2.20(c).

    Examples
    --------
    >>> positions, values = sample_scan_line([0.0, 1.0, 2.0, 3.0], 2)
    >>> positions.tolist(), values.tolist()
    ([0.5, 2.5], [0.5, 2.5])
    """
    profile = as_intensity_image(profile, "profile", ndims=(1,))
    samples = check_int(samples, "samples", minimum=1)
    if samples > profile.size:
        raise ValueError(f"samples must be at most the profile's length {profile.size}, got {samples}")
    positions = _sample_positions(profile.size, samples)
    values = np.interp(positions, np.arange(profile.size, dtype=np.float64), profile.astype(np.float64))
    return positions, values


def digitize_scan_line(profile, *, samples, bits, value_range=(0.0, 1.0)):
    """Sample a scan line, then quantise each sample to ``bits`` bits (Figure 2.20(d)).

    Parameters
    ----------
    profile : (L,) array_like of int or float
        The fine profile, as in :func:`sample_scan_line`.
    samples : int
        Number of samples, from 1 to L.
    bits : int
        Bits per sample, from 1 to 16: ``levels = 2 ** bits``.
    value_range : (float, float), optional
        The intensities that map to 0 and ``2 ** bits - 1``; default (0, 1).

    Returns
    -------
    levels : (samples,) ndarray of uint8 (bits <= 8) or uint16
        The digital scan line, rounded half up as :func:`quantize` does.

    See Also
    --------
    sample_scan_line, quantize

    References
    ----------
    .. [1] Lecture notes, section 2.6.1 and Figure 2.20.

    Examples
    --------
    >>> digitize_scan_line(np.linspace(0, 1, 9), samples=3, bits=2).tolist()
    [0, 2, 3]
    """
    bits = check_int(bits, "bits", minimum=1)
    if bits > 16:
        raise ValueError(f"bits must be at most 16, got {bits}")
    _, values = sample_scan_line(profile, samples)
    return quantize(values, levels=2 ** bits, value_range=value_range)


# ---------------------------------------------------------------------------
# 2.6.2 Aliasing: the frequency a sampled sinusoid appears to have
# ---------------------------------------------------------------------------

def _alias(frequency, rate):
    folded = np.mod(frequency, rate)
    return np.minimum(folded, rate - folded)


def alias_frequency(frequency, sampling_rate):
    """The frequency in [0, fs/2] that a sinusoid of ``frequency`` appears to have once sampled.

    Sampling at the rate fs cannot tell f from f + k fs (for any integer k)
    or from -f: all give the same samples (Figure 2.22). The apparent
    frequency is the distance from |f| to the nearest multiple of fs,
    ``|f - fs * round(f / fs)|``, which lies in [0, fs/2]. Frequencies up to
    the Nyquist limit fs/2 come back unchanged.

    Parameters
    ----------
    frequency : float or array_like of float
        The sinusoid's frequency (cycles per unit length or time); finite.
    sampling_rate : float
        Samples per the same unit, above 0.

    Returns
    -------
    alias : float or ndarray of float64
        A float for a number, an array of the same shape for an array.

    See Also
    --------
    downsample : Where aliasing happens in images.

    References
    ----------
    .. [1] Lecture notes, section 2.6.2 and Figure 2.22.
    .. [2] Szeliski (2022), section 2.3.1, "Sampling and aliasing".

    Examples
    --------
    >>> alias_frequency(9.0, 10.0), alias_frequency(3.0, 10.0), alias_frequency(26.0, 10.0)
    (1.0, 3.0, 4.0)
    """
    values = as_real_array(frequency, "frequency", ndims=tuple(range(0, 33)), kinds="iuf", finite=True)
    rate = check_positive(sampling_rate, "sampling_rate")
    alias = _alias(np.abs(values.astype(np.float64)), rate)
    return float(alias) if alias.ndim == 0 else alias


# ---------------------------------------------------------------------------
# 2.6.3 Moire: downsampling with and without a prefilter, and the energy that folds
# ---------------------------------------------------------------------------

def downsample(image, factor, *, sigma=None):
    """Keep every ``factor``-th pixel in both directions, optionally after a Gaussian prefilter.

    ``out[i, j] = g[factor * i, factor * j]``, where g is the image itself
    (``sigma=None``: aliasing, Moire patterns) or the image smoothed by a
    Gaussian of standard deviation ``sigma`` with ``mode='reflect'``, which
    removes most of the detail finer than the new grid can hold. A
    ``sigma`` of about ``factor / 2`` is a common choice.

    Parameters
    ----------
    image : (M, N) array_like of int or float
        The image.
    factor : int
        The step, at least 1.
    sigma : float or None, optional
        The prefilter's standard deviation in input pixels, or None for none.

    Returns
    -------
    small : (ceil(M / factor), ceil(N / factor)) ndarray
        float64 for an integer image, a float image keeps its dtype.

    See Also
    --------
    aliased_energy : How much of the image would fold.
    solutions.filtering.gaussian_blur : The prefilter.

    References
    ----------
    .. [1] Lecture notes, section 2.6.3 and Figure 2.23.

    Examples
    --------
    >>> downsample(np.arange(16.0).reshape(4, 4), 2).tolist()
    [[0.0, 2.0], [8.0, 10.0]]
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="iuf", finite=True)
    factor = check_int(factor, "factor", minimum=1)
    dtype = image.dtype if image.dtype.kind == "f" else np.dtype(np.float64)
    if sigma is not None:
        image = gaussian_blur(image, check_positive(sigma, "sigma"), mode="reflect")
    return image[::factor, ::factor].astype(dtype)


def _beyond_nyquist(shape, factor):
    """Mask of the 2-D DFT bins whose frequency exceeds 1 / (2 factor) cycles per pixel along either axis."""
    # Bin i of M stands for |i| / M cycles per pixel; |i| / M > 1 / (2 factor) is tested in integers
    # (2 factor |i| > M), so that a bin exactly at the limit never depends on floating-point rounding.
    index = np.arange(shape[0], dtype=np.int64)  # numpy's FFT order: 0, 1, …, then the negative bins
    rows = np.minimum(index, shape[0] - index)[:, np.newaxis]
    cols = np.arange(shape[1] // 2 + 1, dtype=np.int64)[np.newaxis, :]
    return (2 * factor * rows > shape[0]) | (2 * factor * cols > shape[1])


def aliased_energy(image, factor):
    """The power of an image's detail that keeping every ``factor``-th pixel would fold back (alias).

    After subsampling by ``factor`` the grid holds frequencies up to
    ``1 / (2 factor)`` cycles per (input) pixel along each axis. Every
    component of the image's discrete Fourier transform above that, along
    either axis, folds onto a lower frequency. This returns their power per
    pixel, by Parseval's theorem ``sum |F(u, v)|^2 / (M N)^2`` over those
    frequencies: the mean square of the part of the image that will alias. A
    cosine grating of amplitude A beyond the limit gives A^2 / 2. The DFT
    treats the image as periodic.

    Parameters
    ----------
    image : (M, N) array_like of int or float
        The image to be subsampled (prefiltered or not).
    factor : int
        The subsampling step, at least 1 (1 gives 0: nothing folds).

    Returns
    -------
    energy : float
        In squared intensity units, at least 0, at most the image's variance.

    See Also
    --------
    downsample : The subsampling itself.

    References
    ----------
    .. [1] Lecture notes, section 2.6.3 (Moire patterns).
    .. [2] Szeliski (2022), section 3.5.2, decimation and its prefilter.

    Examples
    --------
    >>> x = np.arange(16)
    >>> fine = np.tile(np.cos(2 * np.pi * 0.375 * x), (16, 1))
    >>> round(aliased_energy(fine, 2), 12), round(aliased_energy(fine, 1), 12)
    (0.5, 0.0)
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="iuf", finite=True)
    factor = check_int(factor, "factor", minimum=1)
    spectrum = np.abs(np.fft.rfft2(image.astype(np.float64))) ** 2
    # rfft2 keeps half the columns: every column but 0 (and N/2 for an even N) stands for two.
    weights = np.full(spectrum.shape[1], 2.0)
    weights[0] = 1.0
    if image.shape[1] % 2 == 0:
        weights[-1] = 1.0
    power = spectrum * weights / float(image.size) ** 2
    return float(power[_beyond_nyquist(image.shape, factor)].sum())
