"""Sampling and quantisation (chapter 3, section 3.1; chapter 2, section 2.6).

Sampling makes the positions discrete: the image becomes the array
``f[i, j]``, indexed ``(row, col)``. Quantisation makes the values discrete:
each real intensity is replaced by one of the integers ``0 .. L-1``.
:func:`quantize` is the shared building block for the second step; contrast
stretching (section 3.2.1) is quantisation over the image's own range.
"""
import numpy as np

from ._rounding import round_half_up
from ._validate import as_intensity_image, check_interval, check_levels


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
