"""Blobs and their characteristic scale (chapter 3, sections 3.14.1-3.14.2).

A blob is found where the *scale-normalised* Laplacian of Gaussian
``sigma**2 * (nabla^2 n_sigma) * f`` reaches an extremum over position and
scale. Without the factor ``sigma**2`` the response of every structure would
fall as sigma grows (a derivative of a wider Gaussian is smaller), so the
scales could not be compared.

The characteristic scale of a disc. For a bright disc of radius r on a dark
background (a continuous image), the normalised LoG at the disc's centre is,
by the divergence theorem (the integral of ``nabla^2 n`` over the disc is the
flux of ``grad n`` through its rim)::

    sigma**2 * (nabla^2 n_sigma * f)(centre) = -(r**2 / sigma**2) * exp(-r**2 / (2 sigma**2))

With ``u = r**2 / sigma**2`` this is ``-u exp(-u / 2)``, extremal at ``u = 2``:
the characteristic scale is ``sigma* = r / sqrt(2)``, where the response is
``-2 / e``. It is proportional to the blob's size, with the constant
``1 / sqrt(2)`` (about 0.707).
"""
import math

import numpy as np

from .._validate import as_real_array, check_int, check_positive
from ..edges import laplacian_of_gaussian

# sigma* / r for a disc in 2-D (for a bar of half-width a in 1-D, sigma* = a).
DISC_SCALE_RATIO = 1.0 / math.sqrt(2.0)


def _sigmas(sigmas):
    values = as_real_array(sigmas, "sigmas", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    if (values <= 0).any():
        raise ValueError("sigmas must all be above 0")
    return values


def normalized_log(image, sigma, *, mode="reflect"):
    """The scale-normalised Laplacian of Gaussian ``sigma**2 * (nabla^2 n_sigma) * f``.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
    sigma : float
        The Gaussian's standard deviation in pixels, above 0.
    mode : str, optional
        Border handling, as ``scipy.ndimage`` (``'reflect'`` by default).

    Returns
    -------
    response : (M, N) ndarray of float64 (a floating image's dtype is kept)
        Negative at the centre of a bright blob, positive at a dark one.

    See Also
    --------
    solutions.edges.laplacian_of_gaussian : The LoG without the factor sigma**2.
    characteristic_scale : The sigma at which this response peaks.

    Examples
    --------
    >>> rows, cols = np.mgrid[:41, :41]
    >>> disc = ((rows - 20) ** 2 + (cols - 20) ** 2 <= 8 ** 2).astype(float)
    >>> bool(normalized_log(disc, 5.0)[20, 20] < -0.7)
    True
    """
    sigma = check_positive(sigma, "sigma")
    return sigma ** 2 * laplacian_of_gaussian(image, sigma, mode=mode)


def normalized_log_stack(image, sigmas, *, mode="reflect"):
    """The normalised LoG at each scale: a (S, M, N) stack, one image per sigma.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
    sigmas : (S,) array_like of float
        The scales in pixels, each above 0.
    mode : str, optional
        Border handling, as ``scipy.ndimage``.

    Returns
    -------
    stack : (S, M, N) ndarray of float64
        ``stack[i] = normalized_log(image, sigmas[i])``.

    Examples
    --------
    >>> normalized_log_stack(np.zeros((6, 7)), [1.0, 2.0]).shape
    (2, 6, 7)
    """
    image = as_real_array(image, "image", ndims=(2,))
    sigmas = _sigmas(sigmas)
    return np.stack([normalized_log(image, s, mode=mode) for s in sigmas]).astype(np.float64)


def characteristic_scale(image, sigmas, *, row, col, mode="reflect"):
    """The scale sigma* at which ``|sigma**2 nabla^2 n_sigma * f|`` peaks at one pixel.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
    sigmas : (S,) array_like of float
        Candidate scales in pixels.
    row, col : int
        The pixel (y = row, x = col).
    mode : str, optional
        Border handling, as ``scipy.ndimage``.

    Returns
    -------
    sigma_star : float
        The candidate with the largest absolute normalised response (the first on a tie).

    Examples
    --------
    >>> rows, cols = np.mgrid[:61, :61]
    >>> disc = ((rows - 30) ** 2 + (cols - 30) ** 2 <= 10 ** 2).astype(float)
    >>> characteristic_scale(disc, np.arange(5.0, 10.01, 0.25), row=30, col=30)
    7.0
    """
    image = as_real_array(image, "image", ndims=(2,))
    sigmas = _sigmas(sigmas)
    row = check_int(row, "row", minimum=0)
    col = check_int(col, "col", minimum=0)
    if row >= image.shape[0] or col >= image.shape[1]:
        raise ValueError(f"(row, col) = ({row}, {col}) lies outside the image of shape {image.shape}")
    responses = np.array([abs(normalized_log(image, s, mode=mode)[row, col]) for s in sigmas])
    return float(sigmas[int(np.argmax(responses))])


def disc_centre_response(radius, sigma):
    """The normalised LoG at the centre of a continuous unit disc: ``-(r/sigma)**2 exp(-r**2 / 2 sigma**2)``.

    Parameters
    ----------
    radius, sigma : float
        The disc's radius r and the scale, in pixels, above 0.

    Returns
    -------
    response : float
        Extremal (``-2 / e``) at ``sigma = r / sqrt(2)``.

    Examples
    --------
    >>> round(disc_centre_response(2 ** 0.5, 1.0), 6) == round(-2 / np.e, 6)
    True
    """
    radius = check_positive(radius, "radius")
    sigma = check_positive(sigma, "sigma")
    u = (radius / sigma) ** 2
    return float(-u * math.exp(-u / 2))


def disc_characteristic_scale(radius):
    """sigma* of a disc of radius r: ``r / sqrt(2)``, from :func:`disc_centre_response`.

    Examples
    --------
    >>> round(disc_characteristic_scale(10.0), 4)
    7.0711
    """
    return check_positive(radius, "radius") * DISC_SCALE_RATIO
