"""Point operations on intensities (chapter 3, section 3.2.1).

A point operation changes each pixel from its own value alone: gain and bias
(3.5), contrast reversal (3.6), the log transform (3.7) and its inverse,
contrast stretching (3.8)-(3.9), linear blending (3.10) and gamma correction.

An integer image keeps its dtype where the operation maps levels to levels
(gain and bias, reversal, gamma); the arithmetic is done in float64, so that
neither the image's dtype nor a numpy-scalar parameter (``np.uint8(2)``) can
wrap around, and rounding is half up, ``floor(x + 0.5)``.
"""
import numpy as np

from ._rounding import round_half_up
from ._validate import (as_coefficient, as_intensity_image, check_finite_number, check_fits_dtype,
                        check_gray_levels_within, check_interval, check_levels, check_levels_fit,
                        check_positive, check_within)
from .sampling import quantize


# ---------------------------------------------------------------------------
# Gain and bias (3.5), contrast reversal (3.6)
# ---------------------------------------------------------------------------

def _gain_bias_kernel(image, gain, bias, low, high):
    """Private kernel: ``gain`` and ``bias`` are already float64 (or wider) arrays."""
    result = gain * image + bias
    if image.dtype.kind in "iu":
        result = round_half_up(result)
    return np.clip(result, low, high).astype(image.dtype)


def adjust_gain_bias(image, *, gain, bias, out_range=(0, 255)):
    """Brightness and contrast: ``g = gain * f + bias`` (3.5), clipped to ``out_range``.

    Parameters
    ----------
    image : (M, N) or (M, N, C) array_like of int or float
        Input intensities f.
    gain : float or array_like
        The gain a (contrast). A scalar, or an array that broadcasts to the
        image shape without changing it, for a spatially varying a(x): shape
        (M, 1) varies down the rows, (1, N) along the columns.
    bias : float or array_like
        The bias b (brightness), in intensity units; scalar or array as ``gain``.
    out_range : (number, number), optional
        The output is clipped to ``[low, high]``; default (0, 255). For an
        integer image both ends must be whole numbers that fit its dtype.

    Returns
    -------
    adjusted : ndarray, same shape and dtype as ``image``
        Computed in float64 whatever the dtypes of ``image``, ``gain`` and
        ``bias`` (nothing wraps around). For an integer image the values are
        rounded half up before clipping; a float image keeps its float dtype
        and is not rounded.

    See Also
    --------
    blend : Another linear point operation, of two images.
    stretch_contrast : The gain and bias that map a range onto 0 .. L-1.

    References
    ----------
    .. [1] Lecture notes, section 3.2.1, Eq. (3.5), with the spatially
           varying a(x) and b(x) of a graded density filter.

    Examples
    --------
    >>> adjust_gain_bias(np.array([[10, 100, 200]], np.uint8), gain=1.5, bias=-20).tolist()
    [[0, 130, 255]]
    """
    image = as_intensity_image(image)
    gain = as_coefficient(gain, image.shape, "gain")
    bias = as_coefficient(bias, image.shape, "bias")
    low, high = check_interval(out_range, "out_range")
    if image.dtype.kind in "iu":
        low, high = check_fits_dtype(image.dtype, low, high, "out_range")
    return _gain_bias_kernel(image, gain, bias, low, high)


def invert_contrast(image, *, i_min=0, i_max=255):
    """Contrast reversal, the image negative (3.6): ``(i_max - I) + i_min``.

    Parameters
    ----------
    image : (M, N) or (M, N, C) array_like of int or float
        Intensities, all in ``[i_min, i_max]``.
    i_min, i_max : number, optional
        The intensity range, ``i_min < i_max``; (0, 255) for 8-bit images,
        (0, 1) for normalised float images. Whole numbers that fit the dtype
        for an integer image.

    Returns
    -------
    negative : ndarray, same shape and dtype as ``image``
        Black becomes white and white black: ``i_min <-> i_max``.

    See Also
    --------
    adjust_gain_bias : Reversal is gain -1 and bias ``i_max + i_min``.

    References
    ----------
    .. [1] Lecture notes, section 3.2.1, Eq. (3.6) (the negative of a mammogram).

    Examples
    --------
    >>> invert_contrast(np.array([[0, 55, 255]], np.uint8)).tolist()
    [[255, 200, 0]]
    """
    image = as_intensity_image(image)
    low, high = check_interval((i_min, i_max), "i_min, i_max")
    if image.dtype.kind in "iu":
        low, high = check_fits_dtype(image.dtype, low, high, "i_min, i_max")
    check_within(image, low, high)
    # Computed in the image's own dtype: (high - I) stays in [0, high - low].
    negative = np.subtract(image.dtype.type(high), image)
    if low:
        negative += image.dtype.type(low)
    return negative


# ---------------------------------------------------------------------------
# Log and inverse log (3.7)
# ---------------------------------------------------------------------------

def _full_range_log_constant(levels):
    # c = (L - 1) / log(1 + r_max) with r_max = L - 1: the full input range onto the full output range.
    return (levels - 1) / np.log(levels)


def _on_levels(image, levels, curve):
    """Apply a float curve to an image: by look-up for integer levels, directly for floats."""
    if image.dtype.kind in "iu":
        table = curve(np.arange(levels, dtype=np.float64))
        return table.take(image)
    return curve(image).astype(image.dtype, copy=False)


def log_transform(image, *, c=None, levels=256):
    """The log transform ``s = c log(1 + r)`` (3.7), natural logarithm.

    Parameters
    ----------
    image : (M, N) or (M, N, C) array_like of int or float
        Intensities r, all in ``[0, levels - 1]``.
    c : float, optional
        The scaling constant, > 0. By default ``(L - 1) / log(L)``, the
        ``(L - 1) / log(1 + r_max)`` with ``r_max = L - 1`` that maps the full
        input range [0, L-1] onto the full output range [0, L-1].
    levels : int, optional
        Number of gray levels L, at least 2; default 256.

    Returns
    -------
    transformed : ndarray, same shape as ``image``
        Not rounded: float64 for an integer image, the image's own float
        dtype for a float image.

    See Also
    --------
    inverse_log_transform : Undoes it with the same ``c``.
    gamma_correct : Another non-linear curve that brightens the dark levels.

    References
    ----------
    .. [1] Lecture notes, section 3.2.1, Eq. (3.7) and Figure 3.3 (the curve
           for several c).

    Examples
    --------
    >>> np.round(log_transform(np.array([[0, 15]]), levels=16), 6).tolist()
    [[0.0, 15.0]]
    >>> round(float(log_transform(np.array([[3]]), levels=16)[0, 0]), 4)
    7.5
    """
    image = as_intensity_image(image)
    levels = check_gray_levels_within(image, levels)
    c = _full_range_log_constant(levels) if c is None else check_positive(c, "c")
    return _on_levels(image, levels, lambda r: c * np.log1p(r))


def inverse_log_transform(image, *, c=None, levels=256):
    """The inverse log (exponential) transform ``r = exp(s / c) - 1``.

    It undoes :func:`log_transform` with the same ``c``: it expands the bright
    levels and compresses the dark ones.

    Parameters
    ----------
    image : (M, N) or (M, N, C) array_like of int or float
        Intensities s, all in ``[0, levels - 1]``.
    c : float, optional
        The constant of the log transform, > 0; default ``(L - 1) / log(L)``,
        which maps [0, L-1] onto itself.
    levels : int, optional
        Number of gray levels L, at least 2; default 256.

    Returns
    -------
    transformed : ndarray, same shape as ``image``
        Not rounded: float64 for an integer image, the image's own float
        dtype for a float image.

    See Also
    --------
    log_transform : The transform it inverts.

    References
    ----------
    .. [1] Lecture notes, section 3.2.1, after Eq. (3.7): the exponential
           curve expands the bright levels where (3.7) expands the dark ones.

    Examples
    --------
    >>> np.round(inverse_log_transform(np.array([[0, 15]]), levels=16), 6).tolist()
    [[0.0, 15.0]]
    >>> round(float(inverse_log_transform(np.array([[7.5]]), levels=16)[0, 0]), 4)
    3.0
    """
    image = as_intensity_image(image)
    levels = check_gray_levels_within(image, levels)
    c = _full_range_log_constant(levels) if c is None else check_positive(c, "c")
    return _on_levels(image, levels, lambda s: np.expm1(s / c))


# ---------------------------------------------------------------------------
# Contrast stretching (3.8)-(3.9), linear blending (3.10), gamma correction
# ---------------------------------------------------------------------------

def stretch_contrast(image, *, in_range=None, levels=256):
    """Contrast stretching (3.8)-(3.9): ``[r_min, r_max]`` onto ``0 .. L-1``.

    ``s = round_half_up((r - r_min) / (r_max - r_min) * (L - 1))``, with values
    outside ``[r_min, r_max]`` clipped first: this is :func:`quantize` over
    the interval ``in_range``.

    Parameters
    ----------
    image : (M, N) or (M, N, C) array_like of int or float
        Input intensities r.
    in_range : (float, float), optional
        ``(r_min, r_max)`` with ``r_min < r_max``. By default the image's own
        minimum and maximum (then the stretch is a global operation: the
        mapping depends on every pixel). A constant image has nothing to
        stretch and keeps its values, clipped to [0, L-1] and rounded half up.
    levels : int, optional
        Number of output levels L, at least 2; default 256.

    Returns
    -------
    stretched : ndarray, same shape as ``image``
        Levels 0 .. L-1 in the smallest unsigned dtype holding L - 1
        (uint8 for L <= 256, uint16 for L <= 65536).

    See Also
    --------
    solutions.sampling.quantize : The rule applied, over ``in_range``.
    solutions.histogram.equalize_histogram : Flattens the histogram instead of stretching it.

    References
    ----------
    .. [1] Lecture notes, section 3.2.1, Eqs. (3.8)-(3.9): a linear rescaling
           of [r_min, r_max] onto the whole scale.

    Examples
    --------
    >>> stretch_contrast(np.array([[100, 110, 150]]), levels=256).tolist()
    [[0, 51, 255]]
    """
    image = as_intensity_image(image)
    levels = check_levels(levels)
    if in_range is None:
        low, high = float(image.min()), float(image.max())
        if low == high:
            return quantize(image, levels=levels, value_range=(0, levels - 1))
    else:
        low, high = check_interval(in_range, "in_range")
    return quantize(image, levels=levels, value_range=(low, high))


def blend(image0, image1, *, alpha):
    """Linear blend (3.10): ``g = (1 - alpha) f0 + alpha f1``.

    Parameters
    ----------
    image0, image1 : array_like of int or float, same shape (2-D or 3-D)
        The images f0 and f1.
    alpha : float
        The weight of ``image1``, in [0, 1]: 0 gives f0, 1 gives f1.

    Returns
    -------
    blended : ndarray, same shape as the images
        Not rounded: float64 if either image is an integer image, otherwise
        the wider of the two float dtypes.

    See Also
    --------
    adjust_gain_bias : The one-image linear point operation (3.5).

    References
    ----------
    .. [1] Lecture notes, section 3.2.1, Eq. (3.10): the cross-dissolve of
           video transitions and image morphing.

    Examples
    --------
    >>> blend(np.array([[0, 100]]), np.array([[200, 100]]), alpha=0.25).tolist()
    [[50.0, 100.0]]
    """
    image0 = as_intensity_image(image0, "image0")
    image1 = as_intensity_image(image1, "image1")
    if image0.shape != image1.shape:
        raise ValueError(f"image0 and image1 must have the same shape, got {image0.shape} and {image1.shape}")
    alpha = check_finite_number(alpha, "alpha")
    if not 0 <= alpha <= 1:
        raise ValueError(f"alpha must be in [0, 1], got {alpha}")
    dtype = np.result_type(image0.dtype, image1.dtype, np.float16)
    if image0.dtype.kind in "iu" or image1.dtype.kind in "iu":
        dtype = np.float64
    return ((1 - alpha) * image0 + alpha * image1).astype(dtype)


def gamma_correct(image, *, gamma=2.2, levels=256):
    """Gamma correction ``g = f ** (1 / gamma)`` on normalised intensities.

    Parameters
    ----------
    image : (M, N) or (M, N, C) array_like of int or float
        An integer image holds levels 0 .. L-1, normalised as ``f / (L - 1)``;
        a float image holds normalised intensities in [0, 1] (``levels`` is
        then not used).
    gamma : float, optional
        The exponent gamma > 0; about 2.2 fits most digital cameras. gamma > 1
        brightens the mid-tones, gamma < 1 darkens them, 1 changes nothing.
    levels : int, optional
        Number of gray levels L of an integer image, 2 <= L <= 65536; default
        256. The levels 0 .. L-1 must fit the image's dtype (L = 1024 does
        not fit ``uint8``), since the result keeps that dtype.

    Returns
    -------
    corrected : ndarray, same shape and dtype as ``image``
        Integer images: ``round_half_up((L - 1) * (f / (L - 1)) ** (1 / gamma))``.
        Float images: ``f ** (1 / gamma)``, not rounded.

    Raises
    ------
    ValueError
        Naming ``levels`` if L - 1 does not fit an integer image's dtype or
        L > 65536; naming ``image`` if a value lies outside [0, L - 1]
        (or [0, 1] for a float image); naming ``gamma`` unless gamma > 0.

    See Also
    --------
    log_transform : Another curve that brightens the dark levels.

    References
    ----------
    .. [1] Lecture notes, section 3.2.1, "Gamma Correction", after Eq. (3.10):
           gamma ~ 2.2 fits most digital cameras.

    Examples
    --------
    >>> gamma_correct(np.array([[0, 64, 255]], np.uint8)).tolist()
    [[0, 136, 255]]
    >>> gamma_correct(np.array([[0.25]]), gamma=2.0).tolist()
    [[0.5]]
    """
    image = as_intensity_image(image)
    gamma = check_positive(gamma, "gamma")
    if image.dtype.kind == "f":
        check_within(image, 0, 1)
        return image ** image.dtype.type(1 / gamma)
    levels = check_gray_levels_within(image, levels)
    if levels > 65536:
        raise ValueError(f"levels must be at most 65536 for an integer image, got {levels}")
    check_levels_fit(levels, image.dtype)
    top = levels - 1
    table = round_half_up(top * (np.arange(levels) / top) ** (1 / gamma))
    return table.astype(image.dtype).take(image)
