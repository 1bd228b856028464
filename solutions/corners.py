"""Corner detection with the Harris response (chapter 3, section 3.12).

The steps of the section, one public function each::

    M = patch_second_moment(ix, iy)                 # (3.34) summed over one patch
    semi_major, semi_minor, angle = gradient_ellipse(M)   # the ellipse fitted to the gradients
    lam1, lam2 = second_moment_eigenvalues(mxx, mxy, myy)
    region = classify_eigenvalues(lam1, lam2, threshold=t)  # flat / edge / corner (Fig. 3.30)
    R = harris_from_eigenvalues(lam1, lam2, k=0.05)  # Fig. 3.31
    R = harris_response(image, sigma=1.0, k=0.05)    # the response map (Fig. 3.32)
    corners = corner_peaks(R, min_distance=3)       # non-maximum suppression (Fig. 3.33)

The conventions are those of ``skimage.feature.corner_harris(image,
method='k', k=0.05, sigma=1)`` (scikit-image 0.26):

* an integer or boolean image is first scaled to [0, 1] as
  ``skimage.util.img_as_float`` does (uint8 divided by 255); a float16 image is
  worked in float32, other floating images as they are;
* ``Ix`` and ``Iy`` are the unnormalised Sobel masks applied by correlation
  with **zero padding** (``mode='constant'``), x = column, y = row;
* the window w of (3.34) is a Gaussian of standard deviation ``sigma``
  (truncated at 4 sigma, zero padding), applied to ``Ix**2``, ``Ix*Iy`` and
  ``Iy**2``;
* ``R = det M - k (trace M)**2``.
"""
import numpy as np
from scipy.ndimage import maximum_filter

from ._validate import as_real_array, check_bool, check_finite_number, check_int, check_nonnegative, check_positive
from .edges.canny import _unit_range
from .edges.gradients import gradient
from .filtering import gaussian_blur, gaussian_kernel

# Region classes of classify_eigenvalues (Fig. 3.30).
REGIONS = ("flat", "edge", "corner")


def _second_moment(image, sigma):
    """Private kernel of :func:`second_moment_matrix` on a validated image."""
    work, _ = _unit_range(image)
    ix, iy = gradient(work, operator="sobel", mode="constant")
    # The three products are blurred in one call, stacked one above the other with r zero rows
    # between them (r the kernel's radius): with zero padding that gap is exactly the padding each
    # would get alone, so the sums are the same terms in the same order, in a third of the calls.
    rows = work.shape[0]
    gap = gaussian_kernel(sigma, truncate=4.0, ndim=1).size // 2
    stacked = np.zeros((3 * rows + 2 * gap, work.shape[1]), dtype=ix.dtype)
    for i, product in enumerate((ix * ix, ix * iy, iy * iy)):
        stacked[i * (rows + gap):i * (rows + gap) + rows] = product
    blurred = gaussian_blur(stacked, sigma, truncate=4.0, mode="constant")
    mxx, mxy, myy = (blurred[i * (rows + gap):i * (rows + gap) + rows] for i in range(3))
    return mxx, mxy, myy


def second_moment_matrix(image, *, sigma=1.0):
    """The entries of the second-moment matrix M (3.34) at every pixel, with a Gaussian window.

    M = sum over the window of w(u, v) [[Ix^2, Ix Iy], [Ix Iy, Iy^2]], the
    window being a Gaussian of standard deviation ``sigma`` centred on the
    pixel; the sums are Gaussian blurs of the three products.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
        A gray image, indexed ``(row, col)``; integer and boolean images are
        scaled to [0, 1] first (uint8: divided by 255), floating images are not.
    sigma : float, optional
        The window's standard deviation in pixels, above 0 (1 by default).

    Returns
    -------
    mxx, mxy, myy : three (M, N) ndarrays
        The entries ``M[0, 0] = w * Ix**2``, ``M[0, 1] = M[1, 0] = w * Ix*Iy``
        and ``M[1, 1] = w * Iy**2``; x is the column, so ``mxx`` is
        scikit-image's ``Acc`` and ``myy`` its ``Arr``. float64, or float32 for
        a float16 or float32 image.

    See Also
    --------
    harris_response : det M - k trace(M)**2 from these entries.
    patch_second_moment : The same sum over one patch, with any weights.

    References
    ----------
    .. [1] Lecture notes, section 3.12.3, Eq. (3.34).

    Examples
    --------
    >>> step = np.tile([0.0, 0.0, 1.0, 1.0], (9, 1))     # a vertical edge
    >>> mxx, mxy, myy = second_moment_matrix(step, sigma=0.5)
    >>> bool(mxx[4, 1] > 0), float(mxy[4, 1]), float(myy[4, 1])
    (True, 0.0, 0.0)
    """
    image = as_real_array(image, "image", ndims=(2,), finite=True)
    sigma = check_positive(sigma, "sigma")
    return _second_moment(image, sigma)


def _harris(image, sigma, k):
    """Private kernel of :func:`harris_response`."""
    mxx, mxy, myy = _second_moment(image, sigma)
    det = myy * mxx - mxy ** 2
    trace = myy + mxx
    return det - k * trace ** 2


def harris_response(image, *, sigma=1.0, k=0.05):
    """The Harris corner response R = det M - k (trace M)^2 at every pixel.

    As ``skimage.feature.corner_harris(image, method='k', k=k, sigma=sigma)``:
    Sobel derivatives with zero padding, a Gaussian window of standard
    deviation ``sigma``, then det and trace of the second-moment matrix.
    R is large and positive at a corner, negative along an edge and near 0 in
    a flat region.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
        A gray image, indexed ``(row, col)``. Integer and boolean images are
        scaled to [0, 1] first (uint8: divided by 255); floating images are used
        as they are, so R of a uint8 image is R of ``image / 255``.
    sigma : float, optional
        The Gaussian window's standard deviation in pixels, above 0.
    k : float, optional
        The sensitivity constant, 0.05 by default (0.04-0.06 is usual).

    Returns
    -------
    response : (M, N) ndarray
        float64, or float32 for a float16 or float32 image.

    See Also
    --------
    second_moment_matrix : The three entries of M.
    corner_peaks : The corners, by non-maximum suppression of R.

    References
    ----------
    .. [1] Lecture notes, section 3.12.5.
    .. [2] C. Harris and M. Stephens, "A combined corner and edge detector", 1988.

    Examples
    --------
    >>> square = np.zeros((10, 10))
    >>> square[2:8, 2:8] = 1
    >>> R = harris_response(square)
    >>> bool(R[2, 2] > 0), bool(R[2, 5] < 0)      # a corner, an edge
    (True, True)
    """
    image = as_real_array(image, "image", ndims=(2,), finite=True)
    sigma = check_positive(sigma, "sigma")
    k = check_finite_number(k, "k")
    return _harris(image, sigma, k)


def _real(value, name):
    return as_real_array(value, name, ndims=tuple(range(0, 33)), kinds="iuf", finite=True)


def _float(array):
    return array.astype(array.dtype if array.dtype.kind == "f" else np.float64, copy=False)


def patch_second_moment(ix, iy, weights=None):
    """The 2 x 2 second-moment matrix (3.34) of one patch of gradients.

    M = sum_i w_i [[Ix_i^2, Ix_i Iy_i], [Ix_i Iy_i, Iy_i^2]], the sum running
    over the patch's pixels; the weights are 1 (a box window) unless given.

    Parameters
    ----------
    ix, iy : array_like of real numbers, the same shape
        The gradient components of the patch's pixels (any shape).
    weights : array_like of real numbers, optional
        The window w, of the same shape; all ones by default.

    Returns
    -------
    matrix : (2, 2) ndarray of float64
        Symmetric: ``matrix[0, 1] == matrix[1, 0]``.

    See Also
    --------
    second_moment_matrix : The same at every pixel with a Gaussian window.
    gradient_ellipse : The ellipse this matrix describes.

    References
    ----------
    .. [1] Lecture notes, section 3.12.3, Eq. (3.34).

    Examples
    --------
    >>> patch_second_moment([1, 0, 2], [0, 1, 1]).tolist()
    [[5.0, 2.0], [2.0, 2.0]]
    """
    ix = _real(ix, "ix").astype(np.float64)
    iy = _real(iy, "iy").astype(np.float64)
    if ix.shape != iy.shape:
        raise ValueError(f"ix and iy must have the same shape, got {ix.shape} and {iy.shape}")
    if weights is None:
        w = np.ones_like(ix)
    else:
        w = _real(weights, "weights").astype(np.float64)
        if w.shape != ix.shape:
            raise ValueError(f"weights must have the shape of ix {ix.shape}, got {w.shape}")
    sxx = float(np.sum(w * ix * ix))
    sxy = float(np.sum(w * ix * iy))
    syy = float(np.sum(w * iy * iy))
    return np.array([[sxx, sxy], [sxy, syy]])


def _eigenvalues(mxx, mxy, myy):
    """Private kernel of :func:`second_moment_eigenvalues`: closed form of a symmetric 2 x 2."""
    half_trace = (mxx + myy) / 2
    radius = np.sqrt(((mxx - myy) / 2) ** 2 + mxy ** 2)
    return half_trace + radius, half_trace - radius


def second_moment_eigenvalues(mxx, mxy, myy):
    """The two eigenvalues lambda1 >= lambda2 of M = [[mxx, mxy], [mxy, myy]], elementwise.

    lambda = trace/2 +- sqrt(((mxx - myy) / 2)^2 + mxy^2): both are real, and
    both are >= 0 (up to rounding) when M is a sum of gradient outer products.

    Parameters
    ----------
    mxx, mxy, myy : array_like of real numbers, the same shape
        The entries, e.g. from :func:`second_moment_matrix`.

    Returns
    -------
    lambda1, lambda2 : ndarrays of that shape
        ``lambda1 >= lambda2``; float64 for integer inputs, a common floating
        dtype is kept.

    See Also
    --------
    classify_eigenvalues, harris_from_eigenvalues : What the pair says.

    References
    ----------
    .. [1] Lecture notes, section 3.12.4.

    Examples
    --------
    >>> [float(v) for v in second_moment_eigenvalues(5, 2, 2)]
    [6.0, 1.0]
    """
    entries = [_real(v, name) for v, name in ((mxx, "mxx"), (mxy, "mxy"), (myy, "myy"))]
    if not entries[0].shape == entries[1].shape == entries[2].shape:
        raise ValueError(f"mxx, mxy and myy must have the same shape, got {[e.shape for e in entries]}")
    dtype = np.result_type(*entries)
    dtype = dtype if dtype.kind == "f" else np.dtype(np.float64)
    return _eigenvalues(*(e.astype(dtype, copy=False) for e in entries))


def gradient_ellipse(matrix):
    """The ellipse fitted to a cloud of gradients, from its second-moment matrix.

    The ellipse {g : g^T M^-1 g = 1} has its axes along M's eigenvectors and
    semi-axes sqrt(lambda1) >= sqrt(lambda2): long along the direction in
    which the gradients spread most. (Divide M by the number of gradients first
    to get the one-standard-deviation ellipse.)

    Parameters
    ----------
    matrix : (2, 2) array_like of real numbers
        A symmetric matrix [[Sxx, Sxy], [Sxy, Syy]] with x first, e.g. from
        :func:`patch_second_moment`.

    Returns
    -------
    semi_major, semi_minor : float
        sqrt(lambda1) and sqrt(lambda2) (a rounding-negative lambda2 counts as 0).
    angle : float
        The direction of the major axis in radians in (-pi/2, pi/2], measured
        from +x towards +y (clockwise on the screen, as y points down); 0 for
        an isotropic matrix.

    See Also
    --------
    patch_second_moment : The matrix of one patch.

    References
    ----------
    .. [1] Lecture notes, section 3.12.3 (Fig. 3.29).

    Examples
    --------
    >>> a, b, angle = gradient_ellipse([[4.0, 0.0], [0.0, 1.0]])
    >>> a, b, angle
    (2.0, 1.0, 0.0)
    """
    m = as_real_array(matrix, "matrix", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    if m.shape != (2, 2):
        raise ValueError(f"matrix must have shape (2, 2), got {m.shape}")
    if m[0, 1] != m[1, 0]:
        raise ValueError(f"matrix must be symmetric, got {m.tolist()}")
    lam1, lam2 = _eigenvalues(m[0, 0], m[0, 1], m[1, 1])
    angle = 0.5 * np.arctan2(2 * m[0, 1], m[0, 0] - m[1, 1])
    if angle <= -np.pi / 2:
        angle += np.pi
    return float(np.sqrt(max(lam1, 0.0))), float(np.sqrt(max(lam2, 0.0))), float(angle)


def classify_eigenvalues(lambda1, lambda2, *, threshold):
    """Flat, edge or corner from the two eigenvalues (Fig. 3.30).

    Both below ``threshold``: flat; exactly one at or above it: edge; both at
    or above it: corner. The order of the two values does not matter.

    Parameters
    ----------
    lambda1, lambda2 : float
        The eigenvalues of M.
    threshold : float
        What "large" means, at least 0.

    Returns
    -------
    region : {'flat', 'edge', 'corner'}

    See Also
    --------
    harris_from_eigenvalues : One number instead of two comparisons.

    References
    ----------
    .. [1] Lecture notes, section 3.12.4.

    Examples
    --------
    >>> classify_eigenvalues(6.0, 0.1, threshold=1.0)
    'edge'
    """
    lambda1 = check_finite_number(lambda1, "lambda1")
    lambda2 = check_finite_number(lambda2, "lambda2")
    threshold = check_nonnegative(threshold, "threshold")
    return REGIONS[int(lambda1 >= threshold) + int(lambda2 >= threshold)]


def harris_from_eigenvalues(lambda1, lambda2, *, k=0.05):
    """R = lambda1 lambda2 - k (lambda1 + lambda2)^2, elementwise (Fig. 3.31).

    Equal to det M - k (trace M)^2, since det M = lambda1 lambda2 and
    trace M = lambda1 + lambda2.

    Parameters
    ----------
    lambda1, lambda2 : array_like of real numbers, the same shape
        The eigenvalues.
    k : float, optional
        The sensitivity constant (0.05 by default).

    Returns
    -------
    response : ndarray
        float64 for integer inputs; a common floating dtype is kept.

    See Also
    --------
    harris_response : The same from an image.

    References
    ----------
    .. [1] Lecture notes, section 3.12.5.

    Examples
    --------
    >>> float(harris_from_eigenvalues(6.0, 1.0, k=0.05))
    3.55
    """
    l1, l2 = _real(lambda1, "lambda1"), _real(lambda2, "lambda2")
    if l1.shape != l2.shape:
        raise ValueError(f"lambda1 and lambda2 must have the same shape, got {l1.shape} and {l2.shape}")
    k = check_finite_number(k, "k")
    l1, l2 = _float(l1), _float(l2)
    return l1 * l2 - k * (l1 + l2) ** 2


def _peaks(response, min_distance, threshold, exclude_border):
    """Private kernel of :func:`corner_peaks` on validated arguments."""
    size = 2 * min_distance + 1
    local_max = response == maximum_filter(response, size=size, mode="nearest")
    if local_max.all():  # a constant image has no peak
        return np.zeros((0, 2), dtype=np.int64)
    candidate = local_max & (response > threshold)
    if exclude_border:
        border = min_distance
        candidate[:border] = candidate[response.shape[0] - border:] = False
        candidate[:, :border] = candidate[:, response.shape[1] - border:] = False
    rows, cols = np.nonzero(candidate)
    order = np.argsort(-response[rows, cols], kind="stable")  # strongest first, ties in raster order
    # Equal maxima of a plateau: as scikit-image, two greedy passes (strongest first) drop the
    # candidates closer than d, then those at d or closer, to one already kept.
    kept = list(zip(rows[order].tolist(), cols[order].tolist()))
    for reach in (min_distance - 1, min_distance):
        kept = _spaced(kept, response.shape, reach)
    return np.array(kept, dtype=np.int64).reshape(-1, 2)


def _spaced(points, shape, reach):
    """Keep points in order, dropping those within ``reach`` rows and columns of one kept."""
    kept = []
    taken = np.zeros(shape, dtype=bool)
    for r, c in points:
        if taken[r, c]:
            continue
        kept.append((r, c))
        taken[max(r - reach, 0):r + reach + 1, max(c - reach, 0):c + reach + 1] = True
    return kept


def corner_peaks(response, *, min_distance=1, threshold_abs=None, threshold_rel=None, exclude_border=True):
    """Corner points by non-maximum suppression of a response map (Fig. 3.33).

    A pixel is kept when it is the largest value in the (2d + 1) x (2d + 1)
    window around it (d = ``min_distance``; the window is extended beyond the
    border by repeating the edge pixels), its value is above the threshold,
    and, with ``exclude_border``, it lies at least d pixels from the border.
    Of equal maxima near each other (a plateau), going strongest first and
    ties in raster order, those closer than d to a kept one are dropped, then
    of the rest those at distance d or closer (the distance being the larger
    of the row and column differences). As
    ``skimage.feature.corner_peaks(response, min_distance=d, ...)``.

    Parameters
    ----------
    response : (M, N) array_like of real numbers
        E.g. the Harris response.
    min_distance : int, optional
        d >= 1, the half-width of the suppression window (1: 3 x 3).
    threshold_abs : float, optional
        Keep values above it; the minimum of ``response`` by default.
    threshold_rel : float, optional
        Keep values above ``threshold_rel * response.max()`` too.
    exclude_border : bool, optional
        Drop peaks closer than d to the border (True by default).

    Returns
    -------
    corners : (K, 2) ndarray of int64
        ``(row, col)`` of each corner, strongest first. A constant map has
        none.

    See Also
    --------
    harris_response : The map to suppress.

    References
    ----------
    .. [1] Lecture notes, section 3.12.6.

    Examples
    --------
    >>> R = np.zeros((7, 7))
    >>> R[2, 2], R[2, 3], R[5, 4] = 3.0, 2.0, 1.0
    >>> corner_peaks(R).tolist()
    [[2, 2], [5, 4]]
    """
    response = as_real_array(response, "response", ndims=(2,), kinds="iuf", finite=True)
    min_distance = check_int(min_distance, "min_distance", minimum=1)
    threshold = float(response.min()) if threshold_abs is None else check_finite_number(threshold_abs, "threshold_abs")
    if threshold_rel is not None:
        threshold = max(threshold, check_finite_number(threshold_rel, "threshold_rel") * float(response.max()))
    return _peaks(response, min_distance, threshold, check_bool(exclude_border, "exclude_border"))
