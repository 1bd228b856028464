"""The whole SIFT pipeline: keypoints and their descriptors (chapter 3, sections 3.14.3-3.14.4).

The defaults are those of ``skimage.feature.SIFT`` (scikit-image 0.26), so the
two can be compared; the steps are this package's functions::

    octaves, sigmas = gaussian_scale_space(image)            # Gaussian images, per octave
    dog = difference_of_gaussians(octave)                     # the DoG stack of one octave
    points = local_extrema(dog, threshold=0.8 * c_dog)        # 26-neighbour extrema
    keys, offsets, values, ok = refine_extrema(dog, points)   # quadratic fit
    keep = ok & keypoint_mask(dog, keys, values, c_dog=c_dog, c_edge=c_edge)
    hist = orientation_histogram(G[s], row, col, sigma)       # per kept point
    for theta in principal_orientations(hist): sift_descriptor(G[s], row, col, sigma, theta)

Differences from scikit-image: the descriptor is kept as unit-length floats
(skimage multiplies by 512 and stores uint8); orientation bin b is centred on
``2 pi b / n_bins`` (skimage adds half a bin when it reads the angle back);
angles are ``atan2(gy, gx)`` from the x axis (skimage's are ``atan2(gx, gy)``,
from the row axis); and an edge point needs ``det > 0`` and a strict
``tr**2 / det < (c_edge + 1)**2 / c_edge`` (Lowe), where skimage keeps
``|tr**2 / det| <= (c_edge + 1)**2 / c_edge``. A float32 image gives float32
results (the arithmetic is float64).
"""
import math

import numpy as np

from .._validate import as_real_array, check_finite_number, check_int, check_positive
from .descriptor import _descriptor, _gradients, _histogram, _principal
from .detector import _extrema, _keep, _refine
from .scale_space import _result_dtype, _scale_space, n_octaves_for


def _contrast_threshold(c_dog, n_scales):
    """skimage's rule: c_dog is given for 3 scales per octave and scaled by (k - 1) / (2**(1/3) - 1)."""
    return (2 ** (1 / n_scales) - 1) / (2 ** (1 / 3) - 1) * c_dog


def detect_and_describe(image, *, upsampling=2, n_octaves=8, n_scales=3, sigma_min=1.6, sigma_in=0.5,
                        c_dog=0.04 / 3, c_edge=10.0, n_bins=36, lambda_ori=1.5, c_max=0.8, lambda_descr=6.0,
                        n_hist=4, n_ori=8):
    """SIFT keypoints of an image and their descriptors.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
        Gray image; integers are put on a [0, 1] scale first.
    upsampling : {1, 2, 4}, optional
        Enlargement before the first octave (2).
    n_octaves, n_scales, sigma_min, sigma_in : optional
        The scale space (see :func:`gaussian_scale_space`).
    c_dog : float, optional
        Contrast threshold for 3 scales per octave (0.04 / 3), scaled for other ``n_scales``.
    c_edge : float, optional
        Largest principal-curvature ratio (10).
    n_bins, lambda_ori, c_max : optional
        The orientation histogram and its peaks (see :func:`orientation_histogram`).
    lambda_descr, n_hist, n_ori : optional
        The descriptor (see :func:`sift_descriptor`).

    Returns
    -------
    keypoints : (K, 4) ndarray
        float64 for integer or boolean images, else the image's floating dtype (all the
        arithmetic is float64; a float32 image gives float32 keypoints and descriptors).
        ``(row, col, sigma, theta)`` per keypoint: position and scale in input
        pixels, orientation in radians in [0, 2 pi). A point with several
        orientations appears once for each.
    descriptors : (K, n_hist * n_hist * n_ori) ndarray
        Unit-length descriptors, row k for keypoint k, of the same dtype as ``keypoints``.

    See Also
    --------
    match_descriptors : Nearest neighbours with Lowe's ratio test.

    Examples
    --------
    >>> rows, cols = np.mgrid[:64, :64]
    >>> blob = np.exp(-((rows - 30.0) ** 2 + (cols - 34.0) ** 2) / (2 * 4.0 ** 2))
    >>> keypoints, descriptors = detect_and_describe(blob, upsampling=1)
    >>> descriptors.shape[1], bool(np.any(np.hypot(keypoints[:, 0] - 30, keypoints[:, 1] - 34) < 0.5))
    (128, True)
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="biuf", finite=True)
    if upsampling not in (1, 2, 4):
        raise ValueError(f"upsampling must be 1, 2 or 4, got {upsampling!r}")
    n_octaves = check_int(n_octaves, "n_octaves", minimum=1)
    n_scales = check_int(n_scales, "n_scales", minimum=1)
    sigma_min = check_positive(sigma_min, "sigma_min")
    sigma_in = check_finite_number(sigma_in, "sigma_in")
    c_dog = check_finite_number(c_dog, "c_dog")
    c_edge = check_positive(c_edge, "c_edge")
    n_bins = check_int(n_bins, "n_bins", minimum=3)
    lambda_ori = check_positive(lambda_ori, "lambda_ori")
    c_max = check_finite_number(c_max, "c_max")
    lambda_descr = check_positive(lambda_descr, "lambda_descr")
    n_hist = check_int(n_hist, "n_hist", minimum=1)
    n_ori = check_int(n_ori, "n_ori", minimum=2)
    if min(image.shape) * upsampling < 12:
        raise ValueError(f"image of shape {image.shape} is too small for SIFT (12 pixels after upsampling)")
    count = n_octaves_for(image.shape, upsampling, n_octaves)
    octaves, sigmas = _scale_space(image, sigma_min, n_scales, count, sigma_in, upsampling)
    threshold = _contrast_threshold(c_dog, n_scales)
    k = 2 ** (1 / n_scales)
    keypoints, descriptors = [], []
    for o, octave in enumerate(octaves):
        delta = 2 ** o / upsampling
        dog = octave[1:] - octave[:-1]
        if min(dog.shape) < 3:
            continue
        points = _extrema(dog, 0.8 * threshold)
        if len(points) == 0:
            continue
        keys, offsets, values, ok = _refine(dog, points)
        ok &= _keep(dog, keys, values, threshold, c_edge)
        keys, offsets = keys[ok], offsets[ok]
        position = (keys[:, 1:] + offsets[:, 1:]) * delta
        scale = sigmas[o, keys[:, 0]] * k ** offsets[:, 0]
        inside = ((position - scale[:, None] > 0) & (position + scale[:, None] < image.shape)).all(axis=1)
        gradients = {}
        for (s, _, _), (row, col), sigma in zip(keys[inside], position[inside], scale[inside]):
            if s not in gradients:
                gradients[s] = _gradients(octave[s])
            r, c, sg = row / delta, col / delta, sigma / delta
            hist = _histogram(gradients[s], r, c, sg, n_bins, lambda_ori)
            for theta in _principal(hist, c_max):
                keypoints.append((row, col, sigma, theta))
                descriptors.append(_descriptor(gradients[s], r, c, sg, theta, n_hist, n_ori, lambda_descr))
    length = n_hist * n_hist * n_ori
    dtype = _result_dtype(image)
    if not keypoints:
        return np.zeros((0, 4), dtype=dtype), np.zeros((0, length), dtype=dtype)
    return np.array(keypoints, dtype=dtype), np.array(descriptors, dtype=dtype)
