"""Panoramas from matches: the homography by DLT, RANSAC, warping and blending (section 3.14.6).

Points are ``(x, y) = (col, row)`` in pixels, as in ``skimage.transform.ProjectiveTransform``
and OpenCV. A homography H (3 x 3, ``H[2, 2] = 1``) maps ``(x, y)`` to
``(x', y') = (h1 . p / h3 . p, h2 . p / h3 . p)`` with ``p = (x, y, 1)``.

* :func:`fit_homography`: the direct linear transform. Each pair gives two rows
  of ``A h = 0``; h is the right singular vector of the smallest singular value.
  Both point sets are first normalised (Hartley: centroid at 0, root-mean-square
  distance sqrt(2), as skimage does; Hartley's paper scales the mean distance),
  which makes the least-squares problem well conditioned.
* :func:`ransac_homography`: repeatedly fit 4 random pairs, count the pairs that
  the fit maps within ``threshold`` pixels, keep the largest consensus and refit on it.
* :func:`warp_image` and :func:`stitch`: inverse mapping with bilinear
  interpolation; the overlap is blended with weights that fall to 0 at each
  image's border (feathering), so no seam shows.
"""
import numpy as np
from scipy import ndimage

from .._validate import as_real_array, check_int, check_positive


def _points(value, name):
    array = as_real_array(value, name, ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    if array.shape[1] != 2:
        raise ValueError(f"{name} must have shape (N, 2) of (x, y) points, got {array.shape}")
    return array


def _normaliser(points):
    centre = points.mean(axis=0)
    spread = np.sqrt(((points - centre) ** 2).sum(axis=1).mean())
    scale = np.sqrt(2) / spread if spread > 0 else 1.0
    return np.array([[scale, 0, -scale * centre[0]], [0, scale, -scale * centre[1]], [0, 0, 1.0]])


def _dlt(src, dst):
    ts, td = _normaliser(src), _normaliser(dst)
    s = src @ ts[:2, :2].T + ts[:2, 2]
    d = dst @ td[:2, :2].T + td[:2, 2]
    n = len(s)
    a = np.zeros((2 * n, 9))
    x, y, u, v = s[:, 0], s[:, 1], d[:, 0], d[:, 1]
    a[0::2, 0:3] = np.stack([-x, -y, -np.ones(n)], 1)
    a[0::2, 6:9] = np.stack([u * x, u * y, u], 1)
    a[1::2, 3:6] = np.stack([-x, -y, -np.ones(n)], 1)
    a[1::2, 6:9] = np.stack([v * x, v * y, v], 1)
    h = np.linalg.svd(a)[2][-1].reshape(3, 3)
    h = np.linalg.inv(td) @ h @ ts
    return h / h[2, 2]


def fit_homography(src, dst):
    """The homography that maps ``src`` onto ``dst`` best, by the normalised DLT.

    Parameters
    ----------
    src, dst : (N, 2) array_like of float, N >= 4
        Corresponding points ``(x, y)``.

    Returns
    -------
    H : (3, 3) ndarray of float64
        ``H[2, 2] = 1``; exact for 4 pairs in general position, least squares
        (of the algebraic error) for more.

    Examples
    --------
    >>> src = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> (np.round(fit_homography(src, np.array(src) * 2 + 3), 9) + 0.0).tolist()
    [[2.0, 0.0, 3.0], [0.0, 2.0, 3.0], [0.0, 0.0, 1.0]]
    """
    src, dst = _points(src, "src"), _points(dst, "dst")
    if len(src) != len(dst):
        raise ValueError(f"dst must hold as many points as src ({len(src)}), got {len(dst)}")
    if len(src) < 4:
        raise ValueError(f"src must hold at least 4 points, got {len(src)}")
    return _dlt(src, dst)


def _apply(h, points):
    p = points @ h[:, :2].T + h[:, 2]
    return p[:, :2] / p[:, 2:3]


def apply_homography(H, points):
    """Map ``(x, y)`` points through a homography.

    Returns
    -------
    mapped : (N, 2) ndarray of float64

    Examples
    --------
    >>> apply_homography(np.diag([2.0, 3.0, 1.0]), [[1, 1]]).tolist()
    [[2.0, 3.0]]
    """
    h = as_real_array(H, "H", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    if h.shape != (3, 3):
        raise ValueError(f"H must be 3 x 3, got {h.shape}")
    return _apply(h, _points(points, "points"))


def _ransac(src, dst, threshold, max_trials, rng):
    best = np.zeros(len(src), dtype=bool)
    for _ in range(max_trials):
        sample = rng.choice(len(src), 4, replace=False)
        h = _dlt(src[sample], dst[sample])
        if not np.isfinite(h).all():
            continue
        with np.errstate(divide="ignore", invalid="ignore"):
            error = np.hypot(*(_apply(h, src) - dst).T)
        inliers = error < threshold
        if inliers.sum() > best.sum():
            best = inliers
    if best.sum() < 4:
        raise ValueError("RANSAC found no consensus of 4 or more pairs")
    return _dlt(src[best], dst[best]), best


def ransac_homography(src, dst, *, threshold=3.0, max_trials=500, seed=0):
    """A homography robust to wrong matches: RANSAC over 4-pair DLT fits.

    Parameters
    ----------
    src, dst : (N, 2) array_like of float, N >= 4
        Matched points ``(x, y)``, some of them wrong.
    threshold : float, optional
        A pair is an inlier when H maps src within this many pixels of dst (3).
    max_trials : int, optional
        Random 4-pair samples to try (500).
    seed : int, optional
        Seed of ``numpy.random.default_rng``, so the result is repeatable.

    Returns
    -------
    H : (3, 3) ndarray of float64
        Refitted on the largest consensus set.
    inliers : (N,) ndarray of bool

    Examples
    --------
    >>> rng = np.random.default_rng(1)
    >>> src = rng.uniform(0, 100, (30, 2))
    >>> dst = src + [5.0, -2.0]
    >>> dst[:6] = rng.uniform(0, 100, (6, 2))          # six wrong matches
    >>> H, inliers = ransac_homography(src, dst)
    >>> int(inliers.sum()), np.round(H[:2, 2], 6).tolist()
    (24, [5.0, -2.0])
    """
    src, dst = _points(src, "src"), _points(dst, "dst")
    if len(src) != len(dst) or len(src) < 4:
        raise ValueError("src and dst must hold the same number of points, at least 4")
    threshold = check_positive(threshold, "threshold")
    max_trials = check_int(max_trials, "max_trials", minimum=1)
    seed = check_int(seed, "seed", minimum=0)
    return _ransac(src, dst, threshold, max_trials, np.random.default_rng(seed))


def _warp(image, h, shape, offset):
    rows, cols = np.mgrid[0:shape[0], 0:shape[1]].astype(np.float64)
    canvas = np.stack([cols.ravel() + offset[0], rows.ravel() + offset[1]], axis=1)
    back = _apply(np.linalg.inv(h), canvas)
    coords = [back[:, 1].reshape(shape), back[:, 0].reshape(shape)]
    warped = ndimage.map_coordinates(image, coords, order=1, mode="constant", cval=0.0)
    inside = ((coords[0] >= 0) & (coords[0] <= image.shape[0] - 1)
              & (coords[1] >= 0) & (coords[1] <= image.shape[1] - 1))
    return warped, inside, coords


def warp_image(image, H, output_shape, *, offset=(0.0, 0.0)):
    """Warp an image by a homography, by inverse mapping and bilinear interpolation.

    Output pixel (row, col) shows the point ``H^-1 (col + offset_x, row + offset_y)``
    of the input.

    Returns
    -------
    warped : (M', N') ndarray of float64
        0 outside the input.
    inside : (M', N') ndarray of bool
        Where the output samples the input.

    Examples
    --------
    >>> warped, inside = warp_image(np.arange(12.0).reshape(3, 4), np.eye(3), (3, 5))
    >>> warped[1].tolist(), inside[1].tolist()
    ([4.0, 5.0, 6.0, 7.0, 0.0], [True, True, True, True, False])
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="biuf", finite=True).astype(np.float64)
    h = as_real_array(H, "H", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    if h.shape != (3, 3):
        raise ValueError(f"H must be 3 x 3, got {h.shape}")
    shape = (check_int(output_shape[0], "output_shape", minimum=1), check_int(output_shape[1], "output_shape",
                                                                              minimum=1))
    warped, inside, _ = _warp(image, h, shape, (float(offset[0]), float(offset[1])))
    return warped, inside


def _feather(shape):
    """Weights growing from 0 on an image's border: distance to the nearest pixel outside."""
    padded = np.pad(np.ones(shape, dtype=bool), 1)
    return ndimage.distance_transform_edt(padded)[1:-1, 1:-1]


def stitch(left, right, H):
    """A two-image panorama: ``right`` warped into ``left``'s frame by H, the overlap feathered.

    Parameters
    ----------
    left, right : 2-D array_like of real numbers
        Gray images.
    H : (3, 3) array_like
        Maps ``(x, y)`` of ``right`` to ``(x, y)`` of ``left``.

    Returns
    -------
    panorama : ndarray of float64
        The smallest canvas holding both images (``left`` at offset ``-origin``);
        in the overlap, ``(w1 I1 + w2 I2) / (w1 + w2)`` with w each image's
        distance to its own border; 0 where neither image reaches.
    origin : (2,) ndarray of float64
        The ``(x, y)`` of ``left``'s frame at the canvas pixel (0, 0).

    Examples
    --------
    >>> panorama, origin = stitch(np.ones((4, 6)), np.ones((4, 6)), [[1, 0, 3], [0, 1, 0], [0, 0, 1]])
    >>> panorama.shape, origin.tolist(), float(panorama.min())
    ((4, 9), [0.0, 0.0], 1.0)
    """
    left = as_real_array(left, "left", ndims=(2,), kinds="biuf", finite=True).astype(np.float64)
    right = as_real_array(right, "right", ndims=(2,), kinds="biuf", finite=True).astype(np.float64)
    h = as_real_array(H, "H", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    if h.shape != (3, 3):
        raise ValueError(f"H must be 3 x 3, got {h.shape}")
    m, n = right.shape
    corners = _apply(h, np.array([[0, 0], [n - 1, 0], [n - 1, m - 1], [0, m - 1]], dtype=np.float64))
    low = np.floor(np.minimum(corners.min(axis=0), 0.0))
    high = np.ceil(np.maximum(corners.max(axis=0), [left.shape[1] - 1, left.shape[0] - 1]))
    shape = (int(high[1] - low[1]) + 1, int(high[0] - low[0]) + 1)
    shift = np.array([[1, 0, -low[0]], [0, 1, -low[1]], [0, 0, 1.0]])
    first, first_in, _ = _warp(left, shift, shape, (0.0, 0.0))
    second, second_in, coords = _warp(right, shift @ h, shape, (0.0, 0.0))
    w1 = ndimage.map_coordinates(_feather(left.shape), _warp(left, shift, shape, (0.0, 0.0))[2], order=1) * first_in
    w2 = ndimage.map_coordinates(_feather(right.shape), coords, order=1) * second_in
    total = w1 + w2
    panorama = np.zeros(shape)
    np.divide(w1 * first + w2 * second, total, out=panorama, where=total > 0)
    return panorama, low
