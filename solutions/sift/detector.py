"""The SIFT detector on a DoG stack: extrema, refinement, rejection (chapter 3, section 3.14.3).

All positions are ``(s, row, col)`` in one octave's DoG stack ``dog[s, row, col]``
(s the scale index, row = y, col = x, in that octave's pixels).

* :func:`local_extrema`: a sample is a candidate if it is ``>=`` all 26
  neighbours of its 3 x 3 x 3 block (8 in its own image, 9 above, 9 below) or
  ``<=`` all of them, and ``|D| > threshold``; the outer layer of the stack
  (first and last image, border rows and columns) has no full block and is skipped.
* :func:`refine_extrema`: the quadratic (second-order Taylor) model of D around
  a candidate, with central differences for the gradient g and the 3 x 3
  Hessian H; the offset ``-H^-1 g`` moves the candidate by one sample along every
  axis where it exceeds 0.6, up to 5 times (the IPOL scheme of skimage); the value at the
  refined point is ``D + g . offset / 2``.
* :func:`keypoint_mask`: low contrast (``|D(refined)| <= c_dog``) and edges are
  rejected. An edge has one large and one small principal curvature; with the
  2 x 2 spatial Hessian ``[[Dxx, Dxy], [Dxy, Dyy]]``, ``tr**2 / det = (r + 1)**2 / r``
  where r is the ratio of its eigenvalues, so a point is kept only if ``det > 0``
  and ``tr**2 / det < (c_edge + 1)**2 / c_edge`` (Lowe: c_edge = 10).
"""
import numpy as np
from .._validate import as_real_array, check_finite_number, check_int, check_positive

OFFSET_MAX = 0.6
REFINE_STEPS = 5


def _check_dog(dog):
    dog = as_real_array(dog, "dog", ndims=(3,), finite=True).astype(np.float64)
    if min(dog.shape) < 3:
        raise ValueError(f"dog must be at least 3 x 3 x 3, got shape {dog.shape}")
    return dog


def _check_points(points, dog, name="points"):
    points = np.asarray(points)
    if points.dtype.kind not in "iu":
        raise TypeError(f"{name} must hold integers (s, row, col), got dtype {points.dtype}")
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"{name} must have shape (K, 3), got {points.shape}")
    inner = (points >= 1) & (points <= np.array(dog.shape) - 2)
    if not inner.all():
        raise ValueError(f"{name} must lie inside the stack, 1 .. size - 2 along every axis")
    return points.astype(np.int64)


def _extrema(dog, threshold):
    # only samples above the threshold can qualify: compare those with their 26 neighbours
    s, r, c = np.nonzero(np.abs(dog[1:-1, 1:-1, 1:-1]) > threshold)
    s, r, c = s + 1, r + 1, c + 1
    centre = dog[s, r, c]
    is_max = np.ones(len(s), dtype=bool)
    is_min = np.ones(len(s), dtype=bool)
    for ds in (-1, 0, 1):
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                if ds == dr == dc == 0:
                    continue
                neighbour = dog[s + ds, r + dr, c + dc]
                is_max &= centre >= neighbour
                is_min &= centre <= neighbour
    keep = is_max | is_min
    return np.stack([s[keep], r[keep], c[keep]], axis=1).astype(np.int64)


def local_extrema(dog, *, threshold=0.0):
    """Samples of a DoG stack that are extrema among their 26 neighbours.

    Parameters
    ----------
    dog : (S, M, N) array_like of real numbers
        One octave's difference-of-Gaussians stack, S, M, N >= 3.
    threshold : float, optional
        Only samples with ``|D| > threshold`` are candidates (skimage uses
        0.8 of the contrast threshold here).

    Returns
    -------
    points : (K, 3) ndarray of int64
        ``(s, row, col)`` of each candidate, in increasing (s, row, col) order,
        with ``1 <= s <= S - 2``, ``1 <= row <= M - 2``, ``1 <= col <= N - 2``.
        A sample equal to its largest (or smallest) neighbour counts.

    Examples
    --------
    >>> dog = np.zeros((3, 3, 3))
    >>> dog[1, 1, 1] = 1.0
    >>> local_extrema(dog).tolist()
    [[1, 1, 1]]
    """
    dog = _check_dog(dog)
    threshold = check_finite_number(threshold, "threshold")
    return _extrema(dog, threshold)


def _derivatives(dog, keys):
    s, r, c = keys[:, 0], keys[:, 1], keys[:, 2]
    d = dog[s, r, c]
    g = np.stack([(dog[s + 1, r, c] - dog[s - 1, r, c]) / 2,
                  (dog[s, r + 1, c] - dog[s, r - 1, c]) / 2,
                  (dog[s, r, c + 1] - dog[s, r, c - 1]) / 2], axis=1)
    hss = dog[s + 1, r, c] + dog[s - 1, r, c] - 2 * d
    hrr = dog[s, r + 1, c] + dog[s, r - 1, c] - 2 * d
    hcc = dog[s, r, c + 1] + dog[s, r, c - 1] - 2 * d
    hsr = (dog[s + 1, r + 1, c] - dog[s + 1, r - 1, c] - dog[s - 1, r + 1, c] + dog[s - 1, r - 1, c]) / 4
    hsc = (dog[s + 1, r, c + 1] - dog[s + 1, r, c - 1] - dog[s - 1, r, c + 1] + dog[s - 1, r, c - 1]) / 4
    hrc = (dog[s, r + 1, c + 1] - dog[s, r + 1, c - 1] - dog[s, r - 1, c + 1] + dog[s, r - 1, c - 1]) / 4
    h = np.stack([np.stack([hss, hsr, hsc], -1), np.stack([hsr, hrr, hrc], -1),
                  np.stack([hsc, hrc, hcc], -1)], axis=1)
    return d, g, h


def _offsets(g, h):
    """``-H^-1 g`` per point; 0 (and flagged) where H is singular."""
    det = np.linalg.det(h) if len(h) else np.zeros(0)
    regular = np.abs(det) > 1e-300
    off = np.zeros_like(g)
    if regular.any():
        off[regular] = -np.linalg.solve(h[regular], g[regular][..., None])[..., 0]
    return off, regular


def _refine(dog, points):
    keys = points.copy()
    upper = np.array(dog.shape) - 2
    inside = np.ones(len(keys), dtype=bool)
    for step in range(REFINE_STEPS):
        d, g, h = _derivatives(dog, keys)
        off, regular = _offsets(g, h)
        if step == REFINE_STEPS - 1:
            break
        move = np.where(off > OFFSET_MAX, 1, np.where(off < -OFFSET_MAX, -1, 0)) * (inside & regular)[:, None]
        if not move.any():
            break
        moved = keys + move
        ok = ((moved >= 1) & (moved <= upper)).all(axis=1)
        inside &= ok
        keys = np.where(ok[:, None], moved, keys)
    converged = inside & regular & (np.abs(off) < OFFSET_MAX).all(axis=1)
    values = d + 0.5 * np.sum(g * off, axis=1)
    return keys, off, values, converged


def refine_extrema(dog, points):
    """Sub-pixel (and sub-scale) refinement of DoG extrema by a quadratic fit.

    Parameters
    ----------
    dog : (S, M, N) array_like of real numbers
    points : (K, 3) array_like of int
        Candidates ``(s, row, col)``, e.g. from :func:`local_extrema`.

    Returns
    -------
    keys : (K, 3) ndarray of int64
        The sample each candidate ended on (it moves by one along an axis where
        the offset exceeds 0.6, at most 4 times, never onto the outer layer).
    offsets : (K, 3) ndarray of float64
        ``-H^-1 g`` at ``keys`` (0 where H is singular); the refined point is ``keys + offsets``.
    values : (K,) ndarray of float64
        ``D(keys) + g . offsets / 2``, the interpolated value.
    converged : (K,) ndarray of bool
        Every ``|offset| < 0.6``, H regular and the candidate never pushed out of the stack.

    Examples
    --------
    >>> s, r, c = np.meshgrid(np.arange(3.0), np.arange(5.0), np.arange(5.0), indexing="ij")
    >>> dog = -((s - 1.2) ** 2 + (r - 2.3) ** 2 + (c - 1.9) ** 2)
    >>> keys, offsets, values, ok = refine_extrema(dog, [[1, 2, 2]])
    >>> np.round(keys + offsets, 6).tolist(), np.round(values, 6).tolist(), ok.tolist()
    ([[1.2, 2.3, 1.9]], [0.0], [True])
    """
    dog = _check_dog(dog)
    points = _check_points(points, dog)
    return _refine(dog, points)


def _edge_measure(dog, keys):
    s, r, c = keys[:, 0], keys[:, 1], keys[:, 2]
    d = dog[s, r, c]
    dyy = dog[s, r + 1, c] + dog[s, r - 1, c] - 2 * d
    dxx = dog[s, r, c + 1] + dog[s, r, c - 1] - 2 * d
    dxy = (dog[s, r + 1, c + 1] - dog[s, r + 1, c - 1] - dog[s, r - 1, c + 1] + dog[s, r - 1, c - 1]) / 4
    return dxx + dyy, dxx * dyy - dxy * dxy


def _keep(dog, keys, values, c_dog, c_edge):
    trace, det = _edge_measure(dog, keys)
    contrast = np.abs(values) > c_dog
    with np.errstate(divide="ignore", invalid="ignore"):
        not_edge = (det > 0) & (trace * trace < (c_edge + 1) ** 2 / c_edge * det)
    return contrast & not_edge


def keypoint_mask(dog, keys, values, *, c_dog=0.04 / 3, c_edge=10.0):
    """Which refined extrema survive the low-contrast and the edge tests.

    Parameters
    ----------
    dog : (S, M, N) array_like of real numbers
    keys : (K, 3) array_like of int
        The samples ``(s, row, col)`` the refinement ended on.
    values : (K,) array_like of float
        The refined DoG values there.
    c_dog : float, optional
        Contrast threshold: kept only if ``|value| > c_dog`` (skimage's 0.04 / 3 for 3 scales).
    c_edge : float, optional
        Largest allowed ratio of the principal curvatures, above 0 (Lowe's 10).

    Returns
    -------
    keep : (K,) ndarray of bool
        ``|value| > c_dog`` and ``det > 0`` and ``tr**2 < (c_edge + 1)**2 / c_edge * det``
        for the spatial Hessian of ``dog[s]`` at (row, col).

    Examples
    --------
    >>> rows, cols = np.mgrid[:5, :5]
    >>> blob = -((rows - 2.0) ** 2 + (cols - 2.0) ** 2)
    >>> ridge = -((cols - 2.0) ** 2) - 0.01 * (rows - 2.0) ** 2
    >>> dog = np.stack([blob, blob, ridge])[[0, 1, 2, 2]]
    >>> keypoint_mask(dog, [[1, 2, 2], [2, 2, 2]], [1.0, 1.0]).tolist()
    [True, False]
    """
    dog = _check_dog(dog)
    keys = _check_points(keys, dog, "keys")
    values = as_real_array(values, "values", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    if len(values) != len(keys):
        raise ValueError(f"values must have one entry per key ({len(keys)}), got {len(values)}")
    c_dog = check_finite_number(c_dog, "c_dog")
    c_edge = check_positive(c_edge, "c_edge")
    return _keep(dog, keys, values, c_dog, c_edge)
