"""The Hough transform for lines and circles (chapter 3, section 3.13).

Every edge pixel votes, in an accumulator over the shape's parameters, for
every shape that passes through it; peaks of the accumulator are the shapes.

* :func:`slope_intercept_accumulator`: the lines y = m x + c voted in the
  (m, c) plane, each pixel along its line c = -x m + y (3.35);
* :func:`hough_lines`: the polar form x cos(theta) + y sin(theta) = rho (3.36),
  each pixel along its sinusoid (3.37), with ``skimage.transform.hough_line``'s
  conventions;
* :func:`hough_line_peaks`: the peaks, with non-maximum suppression;
* :func:`hough_circles`: circles of given radii, voted over their centres;
* :func:`accumulator_size`: how many cells each of them needs.

Coordinates: x is the column and y the row of a pixel, origin at the top-left
pixel's centre, y pointing down.

Angles as scikit-image. The notes let theta run over [0, pi) and rho over
[-D, D]. ``hough_line`` uses theta in [-pi/2, pi/2) instead. The two describe
the same lines: (theta, rho) with theta >= pi/2 is the line (theta - pi, -rho),
because cos and sin both change sign when pi is subtracted. See
:func:`to_half_turn` and :func:`to_notes_range`.
"""
import math

import numpy as np
from scipy import ndimage

from ._rounding import round_half_up
from ._validate import as_real_array, check_choice, check_finite_number, check_int

# Just below one half: trunc(v + copysign(_HALF, v)) is C's round(v), ties away from zero, exactly
# (v + 0.5 itself would round 0.49999999999999994 up to 1).
_HALF = float(np.nextafter(0.5, 0.0))
KINDS = ("line", "circle", "ellipse")


def _edge_points(image):
    """(x, y) of the nonzero pixels of a 2-D image, in raster order."""
    rows, cols = np.nonzero(image)
    return cols, rows


def default_angles(n=180):
    """skimage's default angles: ``n`` values from -pi/2 (included) to pi/2 (excluded).

    Examples
    --------
    >>> a = default_angles(4)
    >>> [round(float(v), 4) for v in a]
    [-1.5708, -0.7854, 0.0, 0.7854]
    """
    n = check_int(n, "n", minimum=1)
    return np.linspace(-np.pi / 2, np.pi / 2, n, endpoint=False)


def _distances(shape):
    """skimage's rho bins: the integers -D .. D, D = ceil(image diagonal)."""
    offset = int(math.ceil(math.hypot(*shape)))
    return offset, np.linspace(-offset, offset, 2 * offset + 1)


def _hough_lines(image, angles):
    """Private kernel of :func:`hough_lines` on validated arguments."""
    offset, distances = _distances(image.shape)
    cols, rows = _edge_points(image)
    x, y = cols.astype(np.float64), rows.astype(np.float64)
    cosines, sines = np.cos(angles), np.sin(angles)
    votes = np.empty((angles.size, distances.size), dtype=np.uint64)
    rho = np.empty_like(x)
    term = np.empty_like(x)
    for j in range(angles.size):  # one sinusoid sample per pixel and angle (3.37)
        np.multiply(x, cosines[j], out=rho)
        np.multiply(y, sines[j], out=term)
        rho += term
        np.copysign(_HALF, rho, out=term)  # to the nearest bin, ties away from zero
        rho += term
        index = rho.astype(np.intp)
        index += offset
        votes[j] = np.bincount(index, minlength=distances.size)
    return votes.T, angles, distances


def hough_lines(image, theta=None):
    """The Hough accumulator of straight lines in the polar form x cos(theta) + y sin(theta) = rho.

    Every nonzero pixel (x, y) votes once per angle theta, for the distance bin
    nearest to rho = x cos(theta) + y sin(theta) (3.37). The conventions are
    those of ``skimage.transform.hough_line``: theta defaults to 180 angles in
    [-pi/2, pi/2) (steps of 1 degree), the bins are the integers
    -D, ..., D with D = ceil(sqrt(M^2 + N^2)), and rho is rounded to the
    nearest integer with ties away from zero (C's ``round``; with theta in
    [-pi/2, pi/2) and a generic angle, exact ties do not happen).

    Parameters
    ----------
    image : (M, N) array_like
        The edge map: every nonzero pixel votes (booleans, integers or floats).
    theta : (K,) array_like of float, optional
        The angles in radians (any values); :func:`default_angles` by default.

    Returns
    -------
    accumulator : (2D + 1, K) ndarray of uint64
        ``accumulator[i, j]`` counts the pixels on the line (theta[j], distances[i]).
    angles : (K,) ndarray of float64
        The angles used.
    distances : (2D + 1,) ndarray of float64
        The bin centres -D .. D, in pixels.

    See Also
    --------
    hough_line_peaks : The lines found.
    slope_intercept_accumulator : The (m, c) accumulator of (3.35).

    References
    ----------
    .. [1] Lecture notes, section 3.13.3, Eqs. (3.36)-(3.37).

    Examples
    --------
    >>> image = np.zeros((5, 5), dtype=bool)
    >>> image[:, 2] = True                       # the vertical line x = 2
    >>> acc, angles, distances = hough_lines(image, theta=np.array([0.0, np.pi / 4]))
    >>> acc.shape, int(acc[:, 0].max()), float(distances[acc[:, 0].argmax()])
    ((17, 2), 5, 2.0)
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="biuf", finite=True)
    if theta is None:
        angles = default_angles()
    else:
        angles = as_real_array(theta, "theta", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    return _hough_lines(image, angles)


def to_half_turn(theta, rho):
    """The notes' line (theta in [0, pi), rho) in scikit-image's range theta in [-pi/2, pi/2).

    An angle of pi/2 or more becomes theta - pi and its rho changes sign
    (cos and sin both do); other lines are unchanged. The line
    x cos(theta) + y sin(theta) = rho is the same.

    Parameters
    ----------
    theta, rho : float
        The notes' parameters, theta in radians in [0, pi).

    Returns
    -------
    theta, rho : float
        theta in [-pi/2, pi/2).

    See Also
    --------
    to_notes_range : The other way round.

    Examples
    --------
    >>> [round(v, 4) for v in to_half_turn(3 * np.pi / 4, 5.0)]
    [-0.7854, -5.0]
    """
    theta = check_finite_number(theta, "theta")
    rho = check_finite_number(rho, "rho")
    if not 0 <= theta < np.pi:
        raise ValueError(f"theta must lie in [0, pi), got {theta}")
    return (theta - np.pi, -rho) if theta >= np.pi / 2 else (theta, rho)


def to_notes_range(theta, rho):
    """scikit-image's line (theta in [-pi/2, pi/2), rho) in the notes' range theta in [0, pi).

    A negative angle becomes theta + pi and its rho changes sign.

    Examples
    --------
    >>> [round(v, 4) for v in to_notes_range(-np.pi / 4, -5.0)]
    [2.3562, 5.0]
    """
    theta = check_finite_number(theta, "theta")
    rho = check_finite_number(rho, "rho")
    if not -np.pi / 2 <= theta < np.pi / 2:
        raise ValueError(f"theta must lie in [-pi/2, pi/2), got {theta}")
    return (theta + np.pi, -rho) if theta < 0 else (theta, rho)


def polar_line_through(p, q):
    """The polar parameters (theta, rho) of the line through two points, theta in [-pi/2, pi/2).

    The normal (cos theta, sin theta) is perpendicular to q - p, and
    rho = x cos(theta) + y sin(theta) for either point.

    Parameters
    ----------
    p, q : pair of float
        Two different points ``(x, y)`` (x the column, y the row).

    Returns
    -------
    theta, rho : float
        theta in radians in [-pi/2, pi/2), rho in pixels (of either sign).

    Examples
    --------
    >>> [round(v, 4) for v in polar_line_through((3, 0), (3, 7))]   # the vertical line x = 3
    [0.0, 3.0]
    """
    (x0, y0), (x1, y1) = _point(p, "p"), _point(q, "q")
    if (x0, y0) == (x1, y1):
        raise ValueError(f"p and q must be different points, got {p} twice")
    theta = math.atan2(x1 - x0, -(y1 - y0))  # the direction (dx, dy) turned by -90 degrees
    if theta >= np.pi / 2:
        theta -= np.pi
    elif theta < -np.pi / 2:
        theta += np.pi
    return theta, x0 * math.cos(theta) + y0 * math.sin(theta)


def _point(value, name):
    if not isinstance(value, (tuple, list, np.ndarray)) or len(value) != 2:
        raise TypeError(f"{name} must be a point (x, y), got {value!r}")
    return check_finite_number(value[0], name), check_finite_number(value[1], name)


def _uniform_bins(values, name):
    bins = as_real_array(values, name, ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    if bins.size >= 2:
        step = bins[1] - bins[0]
        if step <= 0 or not np.allclose(np.diff(bins), step, rtol=1e-9, atol=0):
            raise ValueError(f"{name} must be evenly spaced and increasing")
    return bins


def _slope_intercept(image, slopes, intercepts):
    """Private kernel of :func:`slope_intercept_accumulator`."""
    cols, rows = _edge_points(image)
    x, y = cols.astype(np.float64), rows.astype(np.float64)
    step = intercepts[1] - intercepts[0] if intercepts.size > 1 else 1.0
    votes = np.zeros((slopes.size, intercepts.size), dtype=np.uint64)
    for i, m in enumerate(slopes.tolist()):
        c = y - m * x  # (3.35): the point's line in the (m, c) plane
        index = round_half_up((c - intercepts[0]) / step).astype(np.int64)
        inside = (index >= 0) & (index < intercepts.size)  # a c outside the grid gets no vote
        votes[i] = np.bincount(index[inside], minlength=intercepts.size)
    return votes


def slope_intercept_accumulator(image, slopes, intercepts):
    """The Hough accumulator of lines y = m x + c over a grid of slopes and intercepts (3.35).

    Each nonzero pixel (x, y) and each slope m of the grid gives the intercept
    c = -x m + y; the pixel votes for the intercept bin nearest to c (rounded
    half up in bin units). A c beyond the grid's ends gets no vote, which is
    why vertical and near-vertical lines, whose c runs off to infinity, are
    lost.

    Parameters
    ----------
    image : (M, N) array_like
        The edge map; every nonzero pixel votes.
    slopes : (P,) array_like of float
        The quantised slopes m (any values).
    intercepts : (Q,) array_like of float
        The intercept bin centres c, evenly spaced and increasing.

    Returns
    -------
    accumulator : (P, Q) ndarray of uint64
        ``accumulator[i, j]`` counts the pixels voting for (slopes[i], intercepts[j]).

    See Also
    --------
    hough_lines : The bounded polar form.

    References
    ----------
    .. [1] Lecture notes, sections 3.13.1-3.13.2, Eq. (3.35).

    Examples
    --------
    >>> image = np.eye(4, dtype=bool)               # y = x: m = 1, c = 0
    >>> acc = slope_intercept_accumulator(image, [0.0, 1.0], [-1.0, 0.0, 1.0])
    >>> acc.tolist()
    [[0, 1, 1], [0, 4, 0]]
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="biuf", finite=True)
    slopes = as_real_array(slopes, "slopes", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    intercepts = _uniform_bins(intercepts, "intercepts")
    return _slope_intercept(image, slopes, intercepts)


def _wrapped_window(accumulator, row, col, min_distance, min_angle):
    """Cells within min_distance rows and min_angle columns, the angle wrapping with rho flipped."""
    rows, cols = accumulator.shape
    cells = []
    for dc in range(-min_angle, min_angle + 1):
        c = col + dc
        flip = False
        if c < 0:
            c, flip = c + cols, True
        elif c >= cols:
            c, flip = c - cols, True
        centre = rows - 1 - row if flip else row  # theta - pi has rho of the opposite sign
        low, high = max(centre - min_distance, 0), min(centre + min_distance, rows - 1)
        cells.append((low, high, c))
    return cells


def _line_peaks(accumulator, min_distance, min_angle, threshold, num_peaks):
    """Private kernel of :func:`hough_line_peaks`: indices of the kept cells, strongest first."""
    # a candidate is the largest of its own window (no wrap), as skimage's first step
    window = (2 * min_distance + 1, 2 * min_angle + 1)
    local = accumulator == ndimage.maximum_filter(accumulator, size=window, mode="constant", cval=0)
    rows, cols = np.nonzero((accumulator > threshold) & local)
    values = accumulator[rows, cols]
    order = np.argsort(-values.astype(np.float64), kind="stable")
    suppressed = np.zeros(accumulator.shape, dtype=bool)
    kept = []
    for r, c in zip(rows[order].tolist(), cols[order].tolist()):
        if len(kept) == num_peaks:
            break
        if suppressed[r, c]:
            continue
        kept.append((r, c))
        for low, high, cc in _wrapped_window(accumulator, r, c, min_distance, min_angle):
            suppressed[low:high + 1, cc] = True
    return kept


def hough_line_peaks(accumulator, angles, distances, *, min_distance=9, min_angle=10, threshold=None,
                     num_peaks=None):
    """The strongest lines of a Hough accumulator, by non-maximum suppression.

    A candidate is a cell with more than ``threshold`` votes that has the most
    votes of its (2 min_distance + 1) x (2 min_angle + 1) window (zeros
    beyond the accumulator). Candidates are visited from the most votes down
    (ties in raster order); each one kept suppresses the cells within
    ``min_distance`` distance bins and ``min_angle`` angle bins of it. In that
    suppression the angle axis wraps around: past its last column it goes on
    at the first with rho's sign flipped, since (theta - pi, -rho) is the same
    line. This is ``skimage.transform.hough_line_peaks``, with its defaults,
    except in two details: skimage reduces a plateau of touching equal cells
    to its rounded centroid (here: its first cell in raster order), and its
    wrap maps row r to row R - r, one bin off the exact flip R - 1 - r used
    here, and leaves row 0 unsuppressed.

    Parameters
    ----------
    accumulator : (R, K) array_like of real numbers
        From :func:`hough_lines`.
    angles : (K,) array_like of float
        Its angles.
    distances : (R,) array_like of float
        Its distance bins.
    min_distance, min_angle : int, optional
        Half-sizes of the suppressed neighbourhood in bins (9 and 10).
    threshold : float, optional
        Votes needed, exclusive; half the accumulator's maximum by default.
    num_peaks : int, optional
        At most this many lines (all by default).

    Returns
    -------
    votes : (L,) ndarray
        The votes of each line kept, in the accumulator's dtype, decreasing.
    angles, distances : (L,) ndarrays of float64
        Their theta (radians) and rho (pixels).

    See Also
    --------
    hough_lines : The accumulator.

    References
    ----------
    .. [1] Lecture notes, section 3.13.2, step 4 (find local maxima).

    Examples
    --------
    >>> image = np.zeros((20, 20), dtype=bool)
    >>> image[5, :] = True                    # the row y = 5
    >>> votes, theta, rho = hough_line_peaks(*hough_lines(image))
    >>> votes.tolist(), [round(float(t), 4) for t in theta], rho.tolist()
    ([20], [-1.5708], [-5.0])
    """
    acc = as_real_array(accumulator, "accumulator", ndims=(2,), kinds="iuf", finite=True)
    angles = as_real_array(angles, "angles", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    distances = as_real_array(distances, "distances", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    if acc.shape != (distances.size, angles.size):
        raise ValueError(f"accumulator must have shape (len(distances), len(angles)) = "
                         f"{(distances.size, angles.size)}, got {acc.shape}")
    min_distance = check_int(min_distance, "min_distance", minimum=0)
    min_angle = check_int(min_angle, "min_angle", minimum=0)
    threshold = 0.5 * float(acc.max()) if threshold is None else check_finite_number(threshold, "threshold")
    num_peaks = math.inf if num_peaks is None else check_int(num_peaks, "num_peaks", minimum=1)
    kept = _line_peaks(acc, min_distance, min_angle, threshold, num_peaks)
    r = np.array([k[0] for k in kept], dtype=np.intp)
    c = np.array([k[1] for k in kept], dtype=np.intp)
    return acc[r, c], angles[c], distances[r]


def circle_offsets(radius):
    """The digital circle of a radius: every integer (dy, dx) at a distance rounding to it.

    The offsets with r - 1/2 <= sqrt(dx^2 + dy^2) < r + 1/2 (rounded half up
    to r), in raster order: a closed ring one pixel wide, 8-connected.

    Parameters
    ----------
    radius : int
        r >= 0 (0 gives the single offset (0, 0)).

    Returns
    -------
    dy, dx : (P,) ndarrays of int64

    Examples
    --------
    >>> dy, dx = circle_offsets(1)
    >>> list(zip(dy.tolist(), dx.tolist()))
    [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]
    """
    radius = check_int(radius, "radius", minimum=0)
    return _circle_offsets(radius)


def _circle_offsets(radius):
    span = np.arange(-radius - 1, radius + 2)
    dy, dx = np.meshgrid(span, span, indexing="ij")
    ring = round_half_up(np.sqrt(dx * dx + dy * dy)) == radius
    return dy[ring].astype(np.int64), dx[ring].astype(np.int64)


def _hough_circles(image, radii):
    """Private kernel of :func:`hough_circles`."""
    cols, rows = _edge_points(image)
    rows_n, cols_n = image.shape
    votes = np.zeros((len(radii), rows_n, cols_n), dtype=np.uint64)
    for i, radius in enumerate(radii):
        dy, dx = _circle_offsets(radius)
        # A pixel (x, y) on a circle of centre (a, b) has (a, b) = (x, y) - offset.
        centre_rows = (rows[:, None] - dy[None, :]).ravel()
        centre_cols = (cols[:, None] - dx[None, :]).ravel()
        inside = (centre_rows >= 0) & (centre_rows < rows_n) & (centre_cols >= 0) & (centre_cols < cols_n)
        flat = centre_rows[inside] * cols_n + centre_cols[inside]
        votes[i] = np.bincount(flat, minlength=rows_n * cols_n).reshape(rows_n, cols_n)
    return votes


def hough_circles(image, radii):
    """The Hough accumulator of circles (x - a)^2 + (y - b)^2 = r^2 of the given radii.

    For each radius r, every nonzero pixel votes for every centre (a, b) that
    puts it on the digital circle of radius r around (a, b)
    (:func:`circle_offsets`): the centres themselves lie on a circle of radius
    r around the pixel. Only centres inside the image are counted.

    Parameters
    ----------
    image : (M, N) array_like
        The edge map; every nonzero pixel votes.
    radii : (R,) array_like of int
        The radii in pixels, each >= 1.

    Returns
    -------
    accumulator : (R, M, N) ndarray of uint64
        ``accumulator[i, b, a]``: the votes for the circle of radius radii[i]
        centred at row b, column a.

    See Also
    --------
    accumulator_size : How large such accumulators get.

    References
    ----------
    .. [1] Lecture notes, section 3.13.4.

    Examples
    --------
    >>> image = np.zeros((9, 9), dtype=bool)
    >>> dy, dx = circle_offsets(3)
    >>> image[4 + dy, 4 + dx] = True
    >>> acc = hough_circles(image, [2, 3])
    >>> [int(i) for i in np.unravel_index(int(acc.argmax()), acc.shape)], int(acc.max()) == dy.size
    ([1, 4, 4], True)
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="biuf", finite=True)
    radii = np.asarray(radii)
    if radii.ndim == 0:
        radii = radii[np.newaxis]
    if radii.ndim != 1 or radii.size == 0 or radii.dtype.kind not in "iu":
        raise TypeError(f"radii must be a non-empty 1-D sequence of integers, got {radii!r}")
    if radii.min() < 1:
        raise ValueError(f"radii must be at least 1, got {radii.min()}")
    return _hough_circles(image, [int(r) for r in radii])


def accumulator_size(kind, shape, *, n_angles=180, n_sizes=None):
    """The number of accumulator cells for lines, circles or ellipses in an M x N image.

    * ``'line'`` (theta, rho): ``n_angles`` angles times the 2D + 1 distance
      bins of :func:`hough_lines`, D = ceil(sqrt(M^2 + N^2));
    * ``'circle'`` (a, b, r): a centre at every pixel times ``n_sizes`` radii;
    * ``'ellipse'`` (a, b, semi-axis 1, semi-axis 2, orientation): a centre at
      every pixel, ``n_sizes`` values for each semi-axis and ``n_angles``
      orientations.

    With q parameters of about n values each the accumulator has about n^q
    cells: each new parameter multiplies the size.

    Parameters
    ----------
    kind : {'line', 'circle', 'ellipse'}
    shape : (int, int)
        The image size (M, N).
    n_angles : int, optional
        Angles (lines) or orientations (ellipses), 180 by default.
    n_sizes : int, optional
        Radii (circles) or values of each semi-axis (ellipses); required for them.

    Returns
    -------
    cells : int
        A Python int (no overflow).

    References
    ----------
    .. [1] Lecture notes, section 3.13.4.

    Examples
    --------
    >>> accumulator_size("line", (3, 4)), accumulator_size("circle", (3, 4), n_sizes=2)
    (1980, 24)
    """
    kind = check_choice(kind, "kind", KINDS)
    if not isinstance(shape, (tuple, list)) or len(shape) != 2:
        raise TypeError(f"shape must be a pair (M, N), got {shape!r}")
    rows = check_int(shape[0], "shape[0]", minimum=1)
    cols = check_int(shape[1], "shape[1]", minimum=1)
    n_angles = check_int(n_angles, "n_angles", minimum=1)
    if kind == "line":
        offset, _ = _distances((rows, cols))
        return (2 * offset + 1) * n_angles
    if n_sizes is None:
        raise ValueError(f"n_sizes is required for kind={kind!r}")
    n_sizes = check_int(n_sizes, "n_sizes", minimum=1)
    if kind == "circle":
        return rows * cols * n_sizes
    return rows * cols * n_sizes * n_sizes * n_angles
