"""Point operations on gray levels (chapter 3, section 3.2).

Histogram equalisation follows the notes' four-step recipe (section 3.2.3):

1. find the number of gray levels L (the smallest power of two above the
   image maximum, at least 2 levels, unless ``levels`` is given);
2. count the pixels at each level and form the running sum;
3. divide the running sum by the pixel count and multiply by L - 1;
4. round half up and use the result as a look-up table.
"""
from dataclasses import dataclass

import numpy as np

from ._validate import _as_gray_levels, _check_levels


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
