"""Image processing operations on gray levels (chapter 3, section 3.2).

Point operations (section 3.2.1) change each pixel from its own value alone:
gain and bias (3.5), contrast reversal (3.6), the log transform (3.7) and its
inverse, contrast stretching (3.8)-(3.9), linear blending (3.10) and gamma
correction. Histograms (section 3.2.2) describe the gray levels of the whole
image; :func:`classify_histogram` names the notes' four basic image types.
The cost of local and global operations (sections 3.2.4-3.2.5) is counted by
:func:`neighbourhood_cost` and :func:`global_cost`.

Histogram equalisation follows the notes' four-step recipe (section 3.2.3):

1. find the number of gray levels L (the smallest power of two above the
   image maximum, at least 2 levels, unless ``levels`` is given);
2. count the pixels at each level and form the running sum;
3. divide the running sum by the pixel count and multiply by L - 1;
4. round half up and use the result as a look-up table.

Rounding is half up, ``floor(x + 0.5)``, everywhere.
"""
from dataclasses import dataclass

import numpy as np

from ._validate import (_as_gray_levels, _as_intensity_image, _check_finite_number, _check_interval,
                        _check_levels)
from .sampling import quantize


@dataclass(frozen=True)
class EqualizationTable:
    """The worked table of histogram equalisation, one column per gray level.

    Attributes
    ----------
    levels : int
        Number of gray levels L; the columns are the levels 0 .. L-1.
    counts : ndarray of int64, shape (L,)
        Number of pixels at each gray level (the histogram).
    running_sum : ndarray of int64, shape (L,)
        Cumulative pixel count up to and including each level.
    fraction : ndarray of float64, shape (L,)
        ``running_sum / image.size``.
    mapped : ndarray of int64, shape (L,)
        New gray level for each old one: ``fraction * (L - 1)`` rounded half up.
    """

    levels: int
    counts: np.ndarray
    running_sum: np.ndarray
    fraction: np.ndarray
    mapped: np.ndarray


def _levels_for(image):
    # The notes' first step: the bits needed for the maximum, never fewer than 1.
    return 2 ** max(1, int(image.max()).bit_length())


def _equalization_columns(image, levels):
    """Private kernel: the table's columns for a validated image."""
    counts = np.bincount(image.ravel(), minlength=levels).astype(np.int64)
    running_sum = np.cumsum(counts)
    total = image.size
    fraction = running_sum / total
    # Divide the exact integer product once, so a tie such as 2.5 stays exact.
    scaled = running_sum * (levels - 1) / total
    mapped = np.floor(scaled + 0.5).astype(np.int64)
    return counts, running_sum, fraction, mapped


def _check_within(image, levels):
    # The scan is skipped when the dtype cannot hold a level >= levels (uint8, L = 256).
    if np.iinfo(image.dtype).max < levels:
        return
    if int(image.max()) >= levels:
        raise ValueError(
            f"image has gray level {int(image.max())}, which is not below levels={levels}"
        )


def equalization_table(image, *, levels=None):
    """Compute the histogram-equalisation table of an integer image.

    Parameters
    ----------
    image : (M, N) array_like of int
        Gray levels, all in ``[0, levels)``.
    levels : int, optional
        Number of gray levels L (at least 2). By default
        ``2 ** max(1, int(image.max()).bit_length())``, the smallest power of
        two that can hold the maximum (5 gives 8 levels, 0 gives 2).

    Returns
    -------
    table : EqualizationTable
        ``counts``, ``running_sum`` and ``mapped`` are int64 arrays of length
        L and ``fraction`` is float64; rounding is half up.

    Examples
    --------
    >>> notes_image = [[4, 4, 4, 4, 4], [3, 4, 5, 4, 3], [3, 5, 5, 5, 3],
    ...                [3, 4, 5, 4, 3], [4, 4, 4, 4, 4]]
    >>> table = equalization_table(notes_image)
    >>> table.levels
    8
    >>> table.running_sum.tolist()
    [0, 0, 0, 6, 20, 25, 25, 25]
    >>> table.mapped.tolist()
    [0, 0, 0, 2, 6, 7, 7, 7]
    """
    image = _as_gray_levels(image)
    levels = _levels_for(image) if levels is None else _check_levels(levels)
    _check_within(image, levels)
    return EqualizationTable(levels, *_equalization_columns(image, levels))


def equalize_histogram(image, *, levels=256):
    """Equalise the histogram of an integer gray-level image.

    Parameters
    ----------
    image : (M, N) array_like of int
        Gray levels, all in ``[0, levels)``.
    levels : int, optional
        Number of gray levels L, at least 2 (256 for 8-bit images).

    Returns
    -------
    equalized : (M, N) ndarray
        Each pixel replaced by ``round_half_up(running_sum / image.size * (L - 1))``
        of its level. Same dtype as ``image`` (int64 for a nested list).

    Examples
    --------
    >>> notes_image = [[4, 4, 4, 4, 4], [3, 4, 5, 4, 3], [3, 5, 5, 5, 3],
    ...                [3, 4, 5, 4, 3], [4, 4, 4, 4, 4]]
    >>> equalize_histogram(notes_image, levels=8)[1].tolist()
    [2, 6, 7, 6, 2]
    """
    image = _as_gray_levels(image)
    levels = _check_levels(levels)
    _check_within(image, levels)
    mapped = _equalization_columns(image, levels)[3]
    return mapped[image].astype(image.dtype)


# ---------------------------------------------------------------------------
# Point operations (section 3.2.1)
# ---------------------------------------------------------------------------

def _round_half_up(values):
    return np.floor(values + 0.5)


def _integer_bounds(dtype, low, high, name):
    """Check that the integer interval [low, high] fits ``dtype``; return it as ints."""
    info = np.iinfo(dtype)
    if low != int(low) or high != int(high):
        raise ValueError(f"{name} must hold whole numbers for an image of dtype {dtype}, got {(low, high)}")
    if low < info.min or high > info.max:
        raise ValueError(f"{name} {(low, high)} does not fit the image dtype {dtype} "
                         f"[{info.min}, {info.max}]")
    return int(low), int(high)


def _as_coefficient(value, shape, name):
    """A scalar or an array that broadcasts to ``shape`` without changing it."""
    array = np.asarray(value)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be a real number or array, got dtype {array.dtype}")
    if not np.isfinite(array).all():
        raise ValueError(f"{name} must be finite")
    try:
        full = np.broadcast_shapes(array.shape, shape)
    except ValueError:
        full = None
    if full != tuple(shape):
        raise ValueError(f"{name} of shape {array.shape} does not broadcast to the image shape {shape}")
    return array


def _gain_bias_kernel(image, gain, bias, low, high):
    result = gain * image + bias
    if image.dtype.kind in "iu":
        result = _round_half_up(result)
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
        For an integer image the values are rounded half up before clipping;
        a float image keeps its float dtype and is not rounded.

    Examples
    --------
    >>> adjust_gain_bias(np.array([[10, 100, 200]], np.uint8), gain=1.5, bias=-20).tolist()
    [[0, 130, 255]]
    """
    image = _as_intensity_image(image)
    gain = _as_coefficient(gain, image.shape, "gain")
    bias = _as_coefficient(bias, image.shape, "bias")
    low, high = _check_interval(out_range, "out_range")
    if image.dtype.kind in "iu":
        low, high = _integer_bounds(image.dtype, low, high, "out_range")
    return _gain_bias_kernel(image, gain, bias, low, high)


def _check_values_within(image, low, high, name="image"):
    """Raise unless every value of ``image`` lies in ``[low, high]``.

    The scan is skipped when the dtype cannot hold anything outside.
    """
    if image.dtype.kind in "iu":
        info = np.iinfo(image.dtype)
        if info.min >= low and info.max <= high:
            return
    if image.min() < low or image.max() > high:
        raise ValueError(f"{name} values must lie in [{low:g}, {high:g}], "
                         f"got [{image.min():g}, {image.max():g}]")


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

    Examples
    --------
    >>> invert_contrast(np.array([[0, 55, 255]], np.uint8)).tolist()
    [[255, 200, 0]]
    """
    image = _as_intensity_image(image)
    low, high = _check_interval((i_min, i_max), "i_min, i_max")
    if image.dtype.kind in "iu":
        low, high = _integer_bounds(image.dtype, low, high, "i_min, i_max")
    _check_values_within(image, low, high)
    # Computed in the image's own dtype: (high - I) stays in [0, high - low].
    negative = np.subtract(image.dtype.type(high), image)
    if low:
        negative += image.dtype.type(low)
    return negative


def _check_level_range(image, levels):
    """Validate ``levels`` and that the image's values lie in [0, L - 1]."""
    levels = _check_levels(levels)
    _check_values_within(image, 0, levels - 1)
    return levels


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

    Examples
    --------
    >>> np.round(log_transform(np.array([[0, 15]]), levels=16), 6).tolist()
    [[0.0, 15.0]]
    >>> round(float(log_transform(np.array([[3]]), levels=16)[0, 0]), 4)
    7.5
    """
    image = _as_intensity_image(image)
    levels = _check_level_range(image, levels)
    c = _full_range_log_constant(levels) if c is None else _check_scale(c, "c")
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

    Examples
    --------
    >>> np.round(inverse_log_transform(np.array([[0, 15]]), levels=16), 6).tolist()
    [[0.0, 15.0]]
    >>> round(float(inverse_log_transform(np.array([[7.5]]), levels=16)[0, 0]), 4)
    3.0
    """
    image = _as_intensity_image(image)
    levels = _check_level_range(image, levels)
    c = _full_range_log_constant(levels) if c is None else _check_scale(c, "c")
    return _on_levels(image, levels, lambda s: np.expm1(s / c))


def _check_scale(value, name):
    value = _check_finite_number(value, name)
    if value <= 0:
        raise ValueError(f"{name} must be above 0, got {value}")
    return value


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

    Examples
    --------
    >>> stretch_contrast(np.array([[100, 110, 150]]), levels=256).tolist()
    [[0, 51, 255]]
    """
    image = _as_intensity_image(image)
    levels = _check_levels(levels)
    if in_range is None:
        low, high = float(image.min()), float(image.max())
        if low == high:
            return quantize(image, levels=levels, value_range=(0, levels - 1))
    else:
        low, high = _check_interval(in_range, "in_range")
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

    Examples
    --------
    >>> blend(np.array([[0, 100]]), np.array([[200, 100]]), alpha=0.25).tolist()
    [[50.0, 100.0]]
    """
    image0 = _as_intensity_image(image0, "image0")
    image1 = _as_intensity_image(image1, "image1")
    if image0.shape != image1.shape:
        raise ValueError(f"image0 and image1 must have the same shape, got {image0.shape} and {image1.shape}")
    alpha = _check_finite_number(alpha, "alpha")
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
        Number of gray levels L of an integer image, 2 <= L <= 65536; default 256.

    Returns
    -------
    corrected : ndarray, same shape and dtype as ``image``
        Integer images: ``round_half_up((L - 1) * (f / (L - 1)) ** (1 / gamma))``.
        Float images: ``f ** (1 / gamma)``, not rounded.

    Examples
    --------
    >>> gamma_correct(np.array([[0, 64, 255]], np.uint8)).tolist()
    [[0, 136, 255]]
    >>> gamma_correct(np.array([[0.25]]), gamma=2.0).tolist()
    [[0.5]]
    """
    image = _as_intensity_image(image)
    gamma = _check_scale(gamma, "gamma")
    if image.dtype.kind == "f":
        _check_values_within(image, 0, 1)
        return image ** image.dtype.type(1 / gamma)
    levels = _check_level_range(image, levels)
    if levels > 65536:
        raise ValueError(f"levels must be at most 65536 for an integer image, got {levels}")
    top = levels - 1
    # Rounded half up here rather than through _round_half_up, so that the
    # inlined copies of gamma_correct and adjust_gain_bias share no code to mutate.
    table = np.floor(top * (np.arange(levels) / top) ** (1 / gamma) + 0.5)
    return table.astype(image.dtype).take(image)


# ---------------------------------------------------------------------------
# Histograms (section 3.2.2)
# ---------------------------------------------------------------------------

# Thresholds of classify_histogram, as fractions of the full scale L - 1.
# Mean below a third: dark; above two thirds: light. In between, a spread
# (standard deviation) below 1 / (4 sqrt 3) ~ 0.144 is low contrast: that is
# the spread of a flat histogram covering half of the scale, the levels
# occupying less than half the range; a flat histogram over all of it has
# 1 / (2 sqrt 3) ~ 0.289.
_DARK_BELOW = 1 / 3
_LIGHT_ABOVE = 2 / 3
_LOW_CONTRAST_BELOW = 1 / (4 * np.sqrt(3))


def _level_counts(image, levels):
    """Private kernel: pixels per level 0 .. L-1, counted one pixel at a time."""
    counts = np.zeros(levels, dtype=np.int64)
    # Any integer dtype indexes directly: no widened copy of the image is needed.
    np.add.at(counts, image.ravel(), 1)
    return counts


def gray_histogram(image, *, levels=256, normalize=False):
    """The histogram n_k of an integer image, or the normalised p(r_k) = n_k / n.

    Parameters
    ----------
    image : (M, N) array_like of int
        Gray levels, all in ``[0, levels)``.
    levels : int, optional
        Number of gray levels L, at least 2; default 256.
    normalize : bool, optional
        If True return ``p(r_k) = n_k / n`` (n = number of pixels), which sums to 1.

    Returns
    -------
    histogram : (L,) ndarray
        int64 counts n_k, or float64 fractions p(r_k) if ``normalize``.

    Examples
    --------
    >>> gray_histogram([[0, 1, 1], [3, 1, 0]], levels=4).tolist()
    [2, 3, 0, 1]
    >>> gray_histogram([[0, 1], [1, 1]], levels=2, normalize=True).tolist()
    [0.25, 0.75]
    """
    image = _as_gray_levels(image)
    levels = _check_levels(levels)
    _check_within(image, levels)
    if not isinstance(normalize, (bool, np.bool_)):
        raise TypeError(f"normalize must be True or False, got {normalize!r}")
    counts = _level_counts(image, levels)
    return counts / image.size if normalize else counts


def classify_histogram(image, *, levels=256):
    """Name the basic image type of section 3.2.2 from the histogram's mean and spread.

    With ``p(r_k)`` the normalised histogram, ``mean = sum r_k p(r_k)`` and
    ``spread = sqrt(sum (r_k - mean)**2 p(r_k))`` (the population standard
    deviation of the levels), both divided by the full scale L - 1:

    * ``mean < 1/3`` -> ``"dark"`` (histogram skewed to the left);
    * ``mean > 2/3`` -> ``"light"`` (skewed to the right);
    * otherwise ``spread < 1/(4 sqrt 3) ~ 0.144`` -> ``"low contrast"``
      (narrow: the spread of a flat histogram over half of the scale);
    * otherwise ``"high contrast"`` (spread widely).

    Parameters
    ----------
    image : (M, N) array_like of int
        Gray levels, all in ``[0, levels)``.
    levels : int, optional
        Number of gray levels L, at least 2; default 256.

    Returns
    -------
    kind : str
        ``"dark"``, ``"light"``, ``"low contrast"`` or ``"high contrast"``.

    Examples
    --------
    >>> classify_histogram([[10, 20], [30, 40]])
    'dark'
    >>> classify_histogram([[0, 255], [255, 0]])
    'high contrast'
    """
    image = _as_gray_levels(image)
    levels = _check_levels(levels)
    _check_within(image, levels)
    p = _level_counts(image, levels) / image.size
    r = np.arange(levels)
    mean = np.sum(r * p)
    spread = np.sqrt(np.sum((r - mean) ** 2 * p))
    top = levels - 1
    if mean < _DARK_BELOW * top:
        return "dark"
    if mean > _LIGHT_ABOVE * top:
        return "light"
    if spread < _LOW_CONTRAST_BELOW * top:
        return "low contrast"
    return "high contrast"


# ---------------------------------------------------------------------------
# Local and global operations (sections 3.2.4-3.2.5)
# ---------------------------------------------------------------------------

def _check_shape(shape, name="shape"):
    if not isinstance(shape, (tuple, list)) or len(shape) != 2:
        raise TypeError(f"{name} must be a pair (M, N), got {shape!r}")
    for n in shape:
        if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValueError(f"{name} must hold two positive integers, got {tuple(shape)}")
    return int(shape[0]), int(shape[1])


def neighbourhood_cost(shape, *, size):
    """Multiply-adds of a ``size`` x ``size`` neighbourhood operation: ``M N p**2``.

    Each of the M N output pixels is a weighted sum of the p**2 input pixels
    of its neighbourhood: p**2 multiply-adds per pixel (borders padded).

    Parameters
    ----------
    shape : (int, int)
        The image size (M, N) = (rows, columns).
    size : int
        The side p of the neighbourhood, at least 1.

    Returns
    -------
    cost : int
        ``M * N * p**2`` (a Python int, exact).

    Examples
    --------
    >>> neighbourhood_cost((100, 200), size=3)
    180000
    """
    rows, cols = _check_shape(shape)
    if isinstance(size, (bool, np.bool_)) or not isinstance(size, (int, np.integer)) or size < 1:
        raise ValueError(f"size must be a positive integer, got {size!r}")
    return rows * cols * int(size) ** 2


def global_cost(shape):
    """Multiply-adds of a direct global operation: ``(M N)**2``.

    In a global operation, such as the 2-D discrete Fourier transform computed
    from its definition, each of the M N outputs is a weighted sum of all M N
    inputs.

    Parameters
    ----------
    shape : (int, int)
        The image size (M, N) = (rows, columns).

    Returns
    -------
    cost : int
        ``(M * N)**2`` (a Python int, exact).

    Examples
    --------
    >>> global_cost((10, 20))
    40000
    """
    rows, cols = _check_shape(shape)
    return (rows * cols) ** 2
