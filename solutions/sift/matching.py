"""Matching SIFT descriptors (chapter 3, section 3.14.5).

The distance between two descriptors is the Euclidean distance of the
vectors: a smaller distance means a better match. Lowe's ratio test keeps a
match only when the nearest descriptor of the other image is clearly nearer
than the second nearest: ``d1 < max_ratio * d2`` (the ratio ``d1 / d2`` below 0.8
by default). The convention is ``skimage.feature.match_descriptors``
(``metric='euclidean'``) with Lowe's 0.8 as the default ratio and no cross-check.
"""
import numpy as np

from .._validate import as_real_array, check_bool, check_finite_number


def _pair(first, second):
    first = as_real_array(first, "descriptors1", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    second = as_real_array(second, "descriptors2", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    if first.shape[1] != second.shape[1]:
        raise ValueError(f"descriptors2 must have the length of descriptors1 ({first.shape[1]}), "
                         f"got {second.shape[1]}")
    return first, second


def _distances(first, second):
    return np.sqrt(((first[:, None, :] - second[None, :, :]) ** 2).sum(axis=2))


def descriptor_distances(descriptors1, descriptors2):
    """Every Euclidean distance between the rows of two descriptor arrays.

    Parameters
    ----------
    descriptors1 : (N1, D) array_like of real numbers
    descriptors2 : (N2, D) array_like of real numbers

    Returns
    -------
    distances : (N1, N2) ndarray of float64
        ``distances[i, j] = ||descriptors1[i] - descriptors2[j]||``.

    Examples
    --------
    >>> descriptor_distances([[0, 0], [3, 4]], [[0, 0]]).tolist()
    [[0.0], [5.0]]
    """
    return _distances(*_pair(descriptors1, descriptors2))


def _match(first, second, max_ratio, cross_check):
    distances = _distances(first, second)
    nearest = np.argmin(distances, axis=1)
    rows = np.arange(len(first))
    keep = np.ones(len(first), dtype=bool)
    if cross_check:
        keep &= np.argmin(distances, axis=0)[nearest] == rows
    if max_ratio < 1.0:
        if distances.shape[1] < 2:
            keep[:] = False
        else:
            ordered = np.partition(distances, 1, axis=1)
            keep &= ordered[:, 0] < max_ratio * ordered[:, 1]
    return np.stack([rows[keep], nearest[keep]], axis=1).astype(np.int64)


def match_descriptors(descriptors1, descriptors2, *, max_ratio=0.8, cross_check=False):
    """Match each descriptor of the first image to its nearest one in the second, with the ratio test.

    Parameters
    ----------
    descriptors1 : (N1, D) array_like of real numbers
    descriptors2 : (N2, D) array_like of real numbers
    max_ratio : float, optional
        Keep a match if ``nearest < max_ratio * second nearest`` (0.8, Lowe's value);
        1 or more switches the test off. With one descriptor in the second image
        and ``max_ratio < 1``, nothing is kept (no second neighbour to compare with);
        here scikit-image differs: it then skips the test and keeps every match.
    cross_check : bool, optional
        Also require that the first descriptor is the nearest to its match.

    Returns
    -------
    matches : (K, 2) ndarray of int64
        ``(i, j)``: row i of ``descriptors1`` matches row j of ``descriptors2``; increasing i.

    Examples
    --------
    >>> a = [[0.0, 0.0], [10.0, 0.0]]
    >>> b = [[0.0, 1.0], [10.0, 4.0], [10.0, -4.5]]
    >>> match_descriptors(a, b).tolist()
    [[0, 0]]
    """
    first, second = _pair(descriptors1, descriptors2)
    max_ratio = check_finite_number(max_ratio, "max_ratio")
    if max_ratio <= 0:
        raise ValueError(f"max_ratio must be above 0, got {max_ratio}")
    cross_check = check_bool(cross_check, "cross_check")
    return _match(first, second, max_ratio, cross_check)
