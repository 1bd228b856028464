"""Template matching by zero-mean normalised cross-correlation (chapter 3, section 3.3.4).

Correlation measures, at every position, how well a kernel agrees with the
image under it; normalised, it becomes a score in [-1, 1] that finds a known
pattern (a *template*) whatever the brightness and contrast of the image
there. The map is the one of ``skimage.feature.match_template`` with
``pad_input=False`` and of OpenCV's ``TM_CCOEFF_NORMED``: one score per
position of the template *inside* the image, indexed by the template's
top-left corner.
"""
import numpy as np
from numpy.lib.stride_tricks import sliding_window_view

from ._validate import as_real_array


def _zero_mean_ncc(image, template):
    """Private kernel: the score map of validated float64 arrays."""
    windows = sliding_window_view(image, template.shape)  # (H-h+1, W-w+1, h, w), a view
    t = template - template.mean()
    patches = windows - windows.mean(axis=(-2, -1), keepdims=True)
    numerator = np.einsum("ijkl,kl->ij", patches, t)
    denominator = np.sqrt(np.sum(patches * patches, axis=(-2, -1)) * np.sum(t * t))
    score = np.zeros(numerator.shape)
    # A constant window (or template) has no direction to compare: its score is 0, as in skimage.
    flat = denominator <= np.finfo(np.float64).eps
    np.divide(numerator, denominator, out=score, where=~flat)
    return score


def match_template(image, template):
    """Zero-mean normalised cross-correlation of ``template`` at every position inside ``image``.

    For the window p of the image whose top-left corner is (row r, col c),

    ``rho(r, c) = sum (t - mean t)(p - mean p) / sqrt(sum (t - mean t)**2 * sum (p - mean p)**2)``,

    the cosine between the template and the window once both have had their
    means removed: 1 where the window is ``a * t + b`` with ``a > 0``, -1
    where ``a < 0``. Where the denominator is 0 (at most machine epsilon, a
    constant window or a constant template) the score is 0.

    Parameters
    ----------
    image : (H, W) array_like of real numbers
        The image, indexed ``(row, col)``; any integer or float dtype.
    template : (h, w) array_like of real numbers
        The pattern, with ``h <= H`` and ``w <= W``.

    Returns
    -------
    score : (H - h + 1, W - w + 1) ndarray of float64
        ``score[r, c]`` for the window ``image[r:r + h, c:c + w]``, in [-1, 1].
        Equal to ``skimage.feature.match_template(image, template)`` (its
        default ``pad_input=False``) and to ``cv2.matchTemplate`` with
        ``TM_CCOEFF_NORMED``, up to their rounding.

    Raises
    ------
    ValueError
        Naming ``template`` if it is larger than the image along an axis.

    See Also
    --------
    best_match : The position of the highest score.
    solutions.filtering.correlate : The sum of products in the numerator.

    References
    ----------
    .. [1] Lecture notes, section 3.3.4: correlation is the tool for finding a
           known pattern in an image.

    Examples
    --------
    >>> image = np.array([[0, 0, 0, 0], [0, 1, 2, 0], [0, 3, 4, 0]])
    >>> np.round(match_template(image, [[1, 2], [3, 4]]), 3).tolist()
    [[0.775, 0.944, 0.258], [0.73, 1.0, -0.135]]
    """
    image = as_real_array(image, "image", ndims=(2,))
    template = as_real_array(template, "template", ndims=(2,))
    if template.shape[0] > image.shape[0] or template.shape[1] > image.shape[1]:
        raise ValueError(f"template of shape {template.shape} does not fit inside the image of shape {image.shape}")
    return _zero_mean_ncc(image.astype(np.float64), template.astype(np.float64))


def best_match(image, template):
    """The top-left corner ``(row, col)`` of the window that matches ``template`` best.

    Parameters
    ----------
    image : (H, W) array_like of real numbers
        The image.
    template : (h, w) array_like of real numbers
        The pattern, no larger than the image.

    Returns
    -------
    row, col : tuple of two Python ints
        The position of the largest score of :func:`match_template`, so that
        ``image[row:row + h, col:col + w]`` is the best window; among equal
        scores, the first in row-major order (as ``np.argmax`` picks it).

    See Also
    --------
    match_template : The score map.

    Examples
    --------
    >>> image = np.array([[0, 0, 0, 0], [0, 1, 2, 0], [0, 3, 4, 0]])
    >>> best_match(image, [[10, 20], [30, 40]])
    (1, 1)
    """
    score = match_template(image, template)
    row, col = np.unravel_index(np.argmax(score), score.shape)
    return int(row), int(col)
