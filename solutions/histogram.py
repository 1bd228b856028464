"""Histograms of gray levels and histogram equalisation (chapter 3, sections 3.2.2-3.2.3).

A histogram counts the pixels at each gray level; normalised, it is the
fraction ``p(r_k) = n_k / n``. Its mean and spread name the notes' four basic
image types (:func:`classify_histogram`, Figure 3.4).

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

from ._rounding import round_half_up
from ._validate import as_gray_levels, check_bool, check_gray_levels_within, check_levels_fit

# Thresholds of classify_histogram, as fractions of the full scale L - 1.
# Mean below a third: dark; above two thirds: light. In between, a spread
# (standard deviation) below 1 / (4 sqrt 3) ~ 0.144 is low contrast: that is
# the spread of a flat histogram covering half of the scale, the levels
# occupying less than half the range; a flat histogram over all of it has
# 1 / (2 sqrt 3) ~ 0.289.
_DARK_BELOW = 1 / 3
_LIGHT_ABOVE = 2 / 3
_LOW_CONTRAST_BELOW = 1 / (4 * np.sqrt(3))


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


# ---------------------------------------------------------------------------
# Histograms (section 3.2.2)
# ---------------------------------------------------------------------------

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

    See Also
    --------
    classify_histogram : The image type the histogram's shape shows.
    equalization_table : The running sum of these counts, mapped to new levels.

    References
    ----------
    .. [1] Lecture notes, section 3.2.2 and Figure 3.4: the horizontal axis
           holds the levels r_k, the vertical axis the normalised count p(r_k).

    Examples
    --------
    >>> gray_histogram([[0, 1, 1], [3, 1, 0]], levels=4).tolist()
    [2, 3, 0, 1]
    >>> gray_histogram([[0, 1], [1, 1]], levels=2, normalize=True).tolist()
    [0.25, 0.75]
    """
    image = as_gray_levels(image)
    levels = check_gray_levels_within(image, levels)
    normalize = check_bool(normalize, "normalize")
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

    See Also
    --------
    gray_histogram : The normalised histogram p(r_k) used here.
    equalize_histogram : Spreads a low-contrast histogram over all the levels.

    References
    ----------
    .. [1] Lecture notes, section 3.2.2, Figure 3.4: (a) dark, (b) light,
           (c) low contrast, (d) high contrast. The notes describe the shapes
           in words; the thresholds above are ours.

    Examples
    --------
    >>> classify_histogram([[10, 20], [30, 40]])
    'dark'
    >>> classify_histogram([[0, 255], [255, 0]])
    'high contrast'
    """
    image = as_gray_levels(image)
    levels = check_gray_levels_within(image, levels)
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
# Histogram equalisation (section 3.2.3)
# ---------------------------------------------------------------------------

def _default_levels(image):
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
    mapped = round_half_up(scaled).astype(np.int64)
    return counts, running_sum, fraction, mapped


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

    See Also
    --------
    equalize_histogram : Applies the ``mapped`` column to the image.
    gray_histogram : The ``counts`` column on its own.

    References
    ----------
    .. [1] Lecture notes, section 3.2.3: the four-step recipe and its worked
           5 x 5 example (gray levels 0 .. 7, mapped to 0 0 0 2 6 7 7 7).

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
    image = as_gray_levels(image)
    if levels is None:
        levels = _default_levels(image)
    else:
        levels = check_gray_levels_within(image, levels)
    return EqualizationTable(levels, *_equalization_columns(image, levels))


def equalize_histogram(image, *, levels=256):
    """Equalise the histogram of an integer gray-level image.

    Parameters
    ----------
    image : (M, N) array_like of int
        Gray levels, all in ``[0, levels)``.
    levels : int, optional
        Number of gray levels L, at least 2 (256 for 8-bit images). The
        output levels 0 .. L-1 must fit the image's dtype (L = 256 does not
        fit ``int8``), since the result keeps that dtype.

    Returns
    -------
    equalized : (M, N) ndarray
        Each pixel replaced by ``round_half_up(running_sum / image.size * (L - 1))``
        of its level. Same dtype as ``image`` (int64 for a nested list).

    Raises
    ------
    ValueError
        Naming ``levels`` if L - 1 does not fit the image's dtype, or if a
        gray level is not below L; naming ``image`` if it is not 2-D,
        empty or negative.
    TypeError
        If ``image`` is not of an integer dtype, or ``levels`` not an integer.

    See Also
    --------
    equalization_table : The worked table (counts, running sum, mapping).
    solutions.point_ops.stretch_contrast : A linear alternative that keeps the histogram's shape.

    References
    ----------
    .. [1] Lecture notes, section 3.2.3 and Figure 3.5 (the equalised 5 x 5 image).

    Examples
    --------
    >>> notes_image = [[4, 4, 4, 4, 4], [3, 4, 5, 4, 3], [3, 5, 5, 5, 3],
    ...                [3, 4, 5, 4, 3], [4, 4, 4, 4, 4]]
    >>> equalize_histogram(notes_image, levels=8)[1].tolist()
    [2, 6, 7, 6, 2]
    """
    image = as_gray_levels(image)
    levels = check_gray_levels_within(image, levels)
    check_levels_fit(levels, image.dtype)
    mapped = _equalization_columns(image, levels)[3]
    return mapped[image].astype(image.dtype)
