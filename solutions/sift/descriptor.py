"""The SIFT orientation and descriptor (chapter 3, section 3.14.4).

Both work on the Gaussian image ``L`` of the keypoint's scale, with its
gradient by central differences (``numpy.gradient``: one-sided on the border),
x = column, y = row. Angles are ``atan2(gy, gx)`` in radians, in [0, 2 pi),
measured from +x towards +y (clockwise on the screen, since y points down).

Orientation (Lowe's 36-bin histogram, the IPOL variant of skimage):

* every pixel within ``3 lambda_ori sigma`` of the keypoint (a square, clipped
  to the image) votes ``|grad| * exp(-d**2 / (2 (lambda_ori sigma)**2))`` for
  bin ``floor(n_bins * theta / (2 pi) + 0.5) mod n_bins`` (bin b is centred on
  ``2 pi b / n_bins``);
* the histogram is smoothed 6 times by the circular box ``[1, 1, 1] / 3``;
* every bin that is ``>=`` both circular neighbours and ``>= c_max`` times the
  highest bin gives an orientation, refined by the parabola through its
  neighbours (so one keypoint may get several).

Descriptor (4 x 4 x 8 = 128 numbers):

* rotate the neighbourhood by the keypoint's orientation theta and scale it by
  sigma: ``u = (dx cos theta + dy sin theta) / sigma``,
  ``v = (-dx sin theta + dy cos theta) / sigma`` (dx = col - x0, dy = row - y0);
* gradient angles are taken **relative to theta** (``atan2(gy, gx) - theta``):
  this is what makes the descriptor rotation invariant;
* pixels with ``max(|u|, |v|) < lambda_descr (1 + 1 / n_hist)`` vote
  ``|grad| exp(-(u**2 + v**2) / (2 lambda_descr**2))``, shared trilinearly
  between the nearest spatial cells (centres ``(i - (n_hist - 1) / 2) * 2 lambda_descr / n_hist``)
  and the nearest orientation bins (centres ``2 pi k / n_ori``);
* entry ``(i * n_hist + j) * n_ori + k`` holds cell row i (along v), cell
  column j (along u), bin k; the vector is scaled to unit length, clipped at
  0.2 (so no single large gradient dominates) and scaled to unit length again.
  A vector of zeros (a flat patch) stays zero.
"""
import math

import numpy as np

from .._validate import as_real_array, check_finite_number, check_int, check_positive

TWO_PI = 2 * math.pi
CLIP = 0.2


def _gradients(image):
    """The central-difference gradient (gy, gx) of the image (x = column, y = row)."""
    gy, gx = np.gradient(image)
    return gy, gx


def _polar(gradient, r0, r1, c0, c1):
    """Magnitude and angle in [0, 2 pi) of the gradient in rows r0..r1, columns c0..c1 (only where needed)."""
    gy, gx = gradient[0][r0:r1 + 1, c0:c1 + 1], gradient[1][r0:r1 + 1, c0:c1 + 1]
    return np.hypot(gx, gy), np.mod(np.arctan2(gy, gx), TWO_PI)


def _check_image_point(image, row, col, sigma):
    image = as_real_array(image, "image", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    row = check_finite_number(row, "row")
    col = check_finite_number(col, "col")
    if not (0 <= row <= image.shape[0] - 1 and 0 <= col <= image.shape[1] - 1):
        raise ValueError(f"(row, col) = ({row:g}, {col:g}) lies outside the image of shape {image.shape}")
    sigma = check_positive(sigma, "sigma")
    return image, row, col, sigma


def _histogram(gradient, row, col, sigma, n_bins, lambda_ori):
    radius = 3 * lambda_ori * sigma
    r0, r1 = max(0, math.ceil(row - radius)), min(gradient[0].shape[0] - 1, math.floor(row + radius))
    c0, c1 = max(0, math.ceil(col - radius)), min(gradient[0].shape[1] - 1, math.floor(col + radius))
    magnitude, theta = _polar(gradient, r0, r1, c0, c1)
    rows = np.arange(r0, r1 + 1)[:, None]
    cols = np.arange(c0, c1 + 1)[None, :]
    weight = np.exp(-((rows - row) ** 2 + (cols - col) ** 2) / (2 * (lambda_ori * sigma) ** 2))
    bins = np.floor(theta / TWO_PI * n_bins + 0.5).astype(np.int64) % n_bins
    votes = weight * magnitude
    hist = np.bincount(bins.ravel(), weights=votes.ravel(), minlength=n_bins)
    before, after = np.arange(-1, n_bins - 1), np.arange(1, n_bins + 1) % n_bins
    for _ in range(6):
        hist = (hist[before] + hist + hist[after]) / 3
    return hist


def orientation_histogram(image, row, col, sigma, *, n_bins=36, lambda_ori=1.5):
    """The smoothed histogram of gradient orientations around a keypoint.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
        The Gaussian image of the keypoint's scale.
    row, col : float
        The keypoint (y, x) in this image's pixels.
    sigma : float
        The keypoint's scale in this image's pixels, above 0.
    n_bins : int, optional
        Bins over [0, 2 pi) (36: 10 degrees each).
    lambda_ori : float, optional
        The Gaussian weight's sigma, in units of ``sigma`` (1.5).

    Returns
    -------
    hist : (n_bins,) ndarray of float64
        Bin b is centred on the angle ``2 pi b / n_bins``, after 6 circular ``[1, 1, 1] / 3`` smoothings.

    See Also
    --------
    principal_orientations : The peaks of this histogram.

    Examples
    --------
    >>> ramp = np.tile(np.arange(21.0), (21, 1))      # brighter to the right: gradient along +x
    >>> int(np.argmax(orientation_histogram(ramp, 10, 10, 2.0)))
    0
    """
    image, row, col, sigma = _check_image_point(image, row, col, sigma)
    n_bins = check_int(n_bins, "n_bins", minimum=3)
    lambda_ori = check_positive(lambda_ori, "lambda_ori")
    return _histogram(_gradients(image), row, col, sigma, n_bins, lambda_ori)


def _principal(hist, c_max):
    top = hist.max()
    if not top > 0:
        return np.zeros(0)
    n = len(hist)
    before, after = hist[np.arange(-1, n - 1)], hist[np.arange(1, n + 1) % n]
    peaks = np.flatnonzero((hist >= before) & (hist >= after) & (hist >= c_max * top))
    h0, h1, h2 = before[peaks], hist[peaks], after[peaks]
    curvature = h0 - 2 * h1 + h2
    shift = np.where(curvature < 0, (h0 - h2) / (2 * np.where(curvature < 0, curvature, -1.0)), 0.0)
    return np.mod((peaks + shift) * TWO_PI / len(hist), TWO_PI)


def principal_orientations(hist, *, c_max=0.8):
    """The keypoint's orientations: the peaks of its orientation histogram.

    Parameters
    ----------
    hist : (n_bins,) array_like of float
        A circular histogram, bin b centred on ``2 pi b / n_bins``.
    c_max : float, optional
        A peak (a bin ``>=`` both circular neighbours) is kept if it reaches
        ``c_max`` times the highest bin (0.8).

    Returns
    -------
    angles : (P,) ndarray of float64
        In radians, in [0, 2 pi), in bin order: ``2 pi (b + shift) / n_bins``
        with the parabola's ``shift = (h[b-1] - h[b+1]) / (2 (h[b-1] - 2 h[b] + h[b+1]))``
        (0 on a flat top). Empty for a histogram of zeros.

    Examples
    --------
    >>> hist = np.zeros(36)
    >>> hist[[8, 9, 10]] = [1.0, 3.0, 2.0]
    >>> np.round(np.degrees(principal_orientations(hist)), 6).tolist()
    [91.666667]
    """
    hist = as_real_array(hist, "hist", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    if len(hist) < 3:
        raise ValueError(f"hist must have at least 3 bins, got {len(hist)}")
    c_max = check_finite_number(c_max, "c_max")
    return _principal(hist, c_max)


def _descriptor(gradient, row, col, sigma, theta, n_hist, n_ori, lambda_descr):
    half = lambda_descr * (1 + 1 / n_hist)
    reach = math.sqrt(2) * half * sigma
    r0, r1 = max(0, math.ceil(row - reach)), min(gradient[0].shape[0] - 1, math.floor(row + reach))
    c0, c1 = max(0, math.ceil(col - reach)), min(gradient[0].shape[1] - 1, math.floor(col + reach))
    magnitude, angle = _polar(gradient, r0, r1, c0, c1)
    dy = np.arange(r0, r1 + 1, dtype=np.float64)[:, None] - row
    dx = np.arange(c0, c1 + 1, dtype=np.float64)[None, :] - col
    cos, sin = math.cos(theta), math.sin(theta)
    u = (dx * cos + dy * sin) / sigma
    v = (-dx * sin + dy * cos) / sigma
    inside = np.maximum(np.abs(u), np.abs(v)) < half
    u, v = u[inside], v[inside]
    weight = magnitude[inside] * np.exp(-(u * u + v * v) / (2 * lambda_descr ** 2))
    relative = np.mod(angle[inside] - theta, TWO_PI)
    width = 2 * lambda_descr / n_hist
    # trilinear interpolation as tent weights: a pixel gives 1 - |distance| / spacing to each of the
    # (at most 2) nearest cell rows, cell columns and orientation bins
    centres = (np.arange(n_hist) - (n_hist - 1) / 2) * width
    wv = np.maximum(0.0, 1 - np.abs(v[:, None] - centres) / width)                  # (P, n_hist)
    wu = np.maximum(0.0, 1 - np.abs(u[:, None] - centres) / width)
    # the two nearest bins of each angle (bin k centred on 2 pi k / n_ori), circularly
    position = relative * (n_ori / TWO_PI)
    low = np.floor(position)
    frac = position - low
    low = low.astype(np.int64) % n_ori
    pixel = np.arange(len(u))
    wo = np.zeros((len(u), n_ori))                                                    # (P, n_ori)
    wo[pixel, low] = 1 - frac
    wo[pixel, (low + 1) % n_ori] += frac
    cells = (wv[:, :, None] * wu[:, None, :]).reshape(len(u), n_hist * n_hist) * weight[:, None]
    hist = (cells.T @ wo).ravel()        # entry (i * n_hist + j) * n_ori + k
    norm = np.linalg.norm(hist)
    if norm == 0:
        return hist
    hist = np.minimum(hist / norm, CLIP)
    return hist / np.linalg.norm(hist)


def sift_descriptor(image, row, col, sigma, theta, *, n_hist=4, n_ori=8, lambda_descr=6.0):
    """The SIFT descriptor of one keypoint: n_hist x n_hist cells of n_ori-bin histograms.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
        The Gaussian image of the keypoint's scale.
    row, col : float
        The keypoint (y, x) in this image's pixels.
    sigma : float
        Its scale in this image's pixels, above 0.
    theta : float
        Its orientation in radians (from :func:`principal_orientations`).
    n_hist, n_ori : int, optional
        Cells per side (4) and orientation bins per cell (8).
    lambda_descr : float, optional
        Half the grid's width in units of sigma (6).

    Returns
    -------
    descriptor : (n_hist * n_hist * n_ori,) ndarray of float64
        128 numbers by default, of unit length (or all 0), none above 0.2
        before the last renormalisation.

    Examples
    --------
    >>> rows, cols = np.mgrid[:64, :64]
    >>> blob = np.exp(-((rows - 31.5) ** 2 + (cols - 33.0) ** 2) / 50.0)
    >>> d = sift_descriptor(blob, 31.5, 33.0, 2.0, 0.0)
    >>> d.shape, round(float(np.linalg.norm(d)), 12)
    ((128,), 1.0)
    """
    image, row, col, sigma = _check_image_point(image, row, col, sigma)
    theta = check_finite_number(theta, "theta")
    n_hist = check_int(n_hist, "n_hist", minimum=1)
    n_ori = check_int(n_ori, "n_ori", minimum=2)
    lambda_descr = check_positive(lambda_descr, "lambda_descr")
    return _descriptor(_gradients(image), row, col, sigma, theta, n_hist, n_ori, lambda_descr)
