"""The Gaussian scale space and the difference-of-Gaussians stack (chapter 3, section 3.14.3).

"DoG" here is the **difference of Gaussians** (two blurs subtracted), not the
derivative of Gaussian of section 3.9.1 (``solutions.edges.derivative_of_gaussian``).

The scheme is Lowe's, as described in "Anatomy of the SIFT method" (Rey-Otero
and Delbracio, IPOL 2014) and used by ``skimage.feature.SIFT``:

* the image, on a [0, 1] scale, is enlarged ``upsampling`` times (bilinear)
  and is assumed to be blurred already by ``sigma_in`` input pixels;
* octave o has pixel spacing ``delta_o = 2**o / upsampling`` (input pixels)
  and ``n_scales + 3`` images with blur ``sigma_{o,s} = (sigma_min / upsampling) 2**(o + s / n_scales)``
  (input pixels), s = 0 .. n_scales + 2; so ``sigma_min`` is measured in the
  pixels of the enlarged image, as in skimage and IPOL (1.6 there is 0.8 input pixels); consecutive images differ by the
  factor ``k = 2**(1 / n_scales)``;
* each image is blurred from the one before by the *extra* Gaussian
  ``sqrt(sigma_s**2 - sigma_{s-1}**2) / delta_o`` (variances add), in
  ``mode='reflect'``, truncated at 4 sigma;
* the seed of octave o + 1 is image ``n_scales`` of octave o (blur ``2 sigma_{o,0}``)
  with every second pixel kept;
* the DoG stack of an octave is ``G[s + 1] - G[s]``, s = 0 .. n_scales + 1.
  ``D ~ (k - 1) sigma**2 nabla^2 G``: :func:`dog_log_gap` measures how close.
"""
import math

import numpy as np
from scipy import ndimage

from .._validate import as_real_array, check_choice, check_int, check_positive
from ..filtering import gaussian_blur


def _unit_float(image):
    """An image on the [0, 1] scale as float64: integers divided by their dtype's largest value."""
    if image.dtype.kind == "b":
        return image.astype(np.float64)
    if image.dtype.kind in "iu":
        return np.maximum(image / np.iinfo(image.dtype).max, -1.0)
    return image.astype(np.float64)


def _result_dtype(array):
    """float64 arithmetic throughout; a floating input's dtype is kept for the result (chapter standard)."""
    return array.dtype if array.dtype.kind == "f" else np.dtype(np.float64)


def _octave(seed, sigmas):
    levels = [seed]
    for before, after in zip(sigmas[:-1], sigmas[1:]):
        levels.append(gaussian_blur(levels[-1], math.sqrt(after ** 2 - before ** 2), mode="reflect"))
    return np.stack(levels)


def octave_from_seed(seed, sigmas):
    """One octave of the Gaussian scale space, built from its seed by incremental blurs.

    Parameters
    ----------
    seed : (M, N) array_like of real numbers
        The octave's first image, already blurred by ``sigmas[0]``.
    sigmas : (S,) array_like of float
        The blur of each image **in this octave's pixels**, strictly increasing, above 0.

    Returns
    -------
    octave : (S, M, N) ndarray
        float64 (computed in float64; a floating seed's dtype, e.g. float32, is kept). ``octave[0] = seed``; ``octave[s]`` is ``octave[s - 1]`` blurred by
        ``sqrt(sigmas[s]**2 - sigmas[s - 1]**2)`` with ``gaussian_blur(...,
        mode='reflect')`` (radius ``int(4 sigma + 0.5)``).

    See Also
    --------
    difference_of_gaussians : The DoG stack of an octave.
    gaussian_scale_space : Every octave, from the input image.

    Examples
    --------
    >>> octave = octave_from_seed(np.eye(8), [1.0, 1.25, 1.6])
    >>> octave.shape, bool(octave[2].max() < octave[1].max() < 1)
    ((3, 8, 8), True)
    """
    seed = as_real_array(seed, "seed", ndims=(2,))
    sigmas = as_real_array(sigmas, "sigmas", ndims=(1,), kinds="iuf", finite=True).astype(np.float64)
    if (sigmas <= 0).any() or (np.diff(sigmas) <= 0).any():
        raise ValueError("sigmas must be above 0 and strictly increasing")
    return _octave(seed.astype(np.float64), sigmas).astype(_result_dtype(seed), copy=False)


def difference_of_gaussians(octave):
    """The difference-of-Gaussians stack of one octave: ``D[s] = G[s + 1] - G[s]``.

    Parameters
    ----------
    octave : (S, M, N) array_like of real numbers, S >= 2
        Gaussian images of increasing blur.

    Returns
    -------
    dog : (S - 1, M, N) ndarray
        float64, or the octave's floating dtype (float32 stays float32).

    Examples
    --------
    >>> difference_of_gaussians(np.arange(3.0)[:, None, None] * np.ones((3, 2, 2)))[:, 0, 0]
    array([1., 1.])
    """
    octave = as_real_array(octave, "octave", ndims=(3,))
    if octave.shape[0] < 2:
        raise ValueError(f"octave must hold at least 2 images, got {octave.shape[0]}")
    work = octave.astype(np.float64)
    return (work[1:] - work[:-1]).astype(_result_dtype(octave), copy=False)


def _upsample(image, factor):
    """Bilinear enlargement, pixel centres aligned, mirrored border (as ``skimage.transform.rescale(order=1)``)."""
    if factor == 1:
        return image
    rows = (np.arange(image.shape[0] * factor) + 0.5) / factor - 0.5
    cols = (np.arange(image.shape[1] * factor) + 0.5) / factor - 0.5
    grid = np.meshgrid(rows, cols, indexing="ij")
    return ndimage.map_coordinates(image, grid, order=1, mode="mirror")


def n_octaves_for(shape, upsampling=2, n_octaves=8):
    """skimage's rule: at most ``n_octaves``, and the last octave at least 12 pixels across.

    Examples
    --------
    >>> n_octaves_for((128, 128)), n_octaves_for((512, 400), upsampling=1)
    (5, 6)
    """
    smallest = min(shape) * upsampling
    return max(1, min(n_octaves, int(math.log2(smallest / 12) + 1)))


def scale_space_sigmas(n_octaves, *, sigma_min=1.6, n_scales=3):
    """The blur ``sigma_{o,s} = sigma_min 2**(o + s / n_scales)`` of every image, in input pixels.

    Returns
    -------
    sigmas : (n_octaves, n_scales + 3) ndarray of float64

    Examples
    --------
    >>> scale_space_sigmas(2, sigma_min=1.0, n_scales=2)
    array([[1.        , 1.41421356, 2.        , 2.82842712, 4.        ],
           [2.        , 2.82842712, 4.        , 5.65685425, 8.        ]])
    """
    n_octaves = check_int(n_octaves, "n_octaves", minimum=1)
    n_scales = check_int(n_scales, "n_scales", minimum=1)
    sigma_min = check_positive(sigma_min, "sigma_min")
    o = np.arange(n_octaves)[:, None]
    s = np.arange(n_scales + 3)[None, :]
    return sigma_min * 2.0 ** (o + s / n_scales)


def _scale_space(image, sigma_min, n_scales, n_octaves, sigma_in, upsampling):
    image = _upsample(_unit_float(image), upsampling)
    # sigma_min is in the pixels of the enlarged image (skimage's and IPOL's rule): in input pixels
    # the first blur is sigma_min / upsampling (0.8 for the defaults 1.6 and 2).
    sigma_min = sigma_min / upsampling
    sigmas = scale_space_sigmas(n_octaves, sigma_min=sigma_min, n_scales=n_scales)
    delta_min = 1.0 / upsampling
    seed_blur = math.sqrt(max(sigma_min ** 2 - sigma_in ** 2, 0.0)) / delta_min
    seed = gaussian_blur(image, seed_blur, mode="reflect") if seed_blur > 0 else image
    octaves = []
    for o in range(n_octaves):
        octave = _octave(seed, sigmas[o] / (delta_min * 2 ** o))
        octaves.append(octave)
        seed = octave[n_scales][::2, ::2]
    return octaves, sigmas


def gaussian_scale_space(image, *, sigma_min=1.6, n_scales=3, n_octaves=8, sigma_in=0.5, upsampling=2):
    """Every octave of the Gaussian scale space of an image (Lowe's scheme, skimage's defaults).

    Parameters
    ----------
    image : (M, N) array_like of real numbers
        Integers are put on a [0, 1] scale (divided by their dtype's largest value).
    sigma_min : float, optional
        Blur of the first image, in pixels of the enlarged image (1.6, i.e. 0.8 input pixels for
        ``upsampling=2``).
    n_scales : int, optional
        Scales per octave (3); each octave holds ``n_scales + 3`` images.
    n_octaves : int, optional
        At most this many octaves (fewer for a small image, see :func:`n_octaves_for`).
    sigma_in : float, optional
        The blur the input is assumed to have already (0.5 pixel).
    upsampling : {1, 2, 4}, optional
        Enlargement before the first octave (2: Lowe's doubling).

    Returns
    -------
    octaves : list of (n_scales + 3, M_o, N_o) ndarrays
        Computed in float64; float64 for integer or boolean images, else the image's floating dtype.
    sigmas : (n_octaves, n_scales + 3) ndarray of float64
        The blur of each image in input pixels (``scale_space_sigmas`` of ``sigma_min / upsampling``).

    Examples
    --------
    >>> octaves, sigmas = gaussian_scale_space(np.zeros((48, 48)), upsampling=1)
    >>> [o.shape for o in octaves], sigmas.shape
    ([(6, 48, 48), (6, 24, 24), (6, 12, 12)], (3, 6))
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="biuf", finite=True)
    sigma_min = check_positive(sigma_min, "sigma_min")
    n_scales = check_int(n_scales, "n_scales", minimum=1)
    n_octaves = check_int(n_octaves, "n_octaves", minimum=1)
    sigma_in = float(sigma_in)
    if not 0 <= sigma_in:
        raise ValueError(f"sigma_in must be at least 0, got {sigma_in}")
    if upsampling not in (1, 2, 4):
        raise ValueError(f"upsampling must be 1, 2 or 4, got {upsampling!r}")
    n = n_octaves_for(image.shape, upsampling, n_octaves)
    octaves, sigmas = _scale_space(image, sigma_min, n_scales, n, sigma_in, upsampling)
    return [octave.astype(_result_dtype(image), copy=False) for octave in octaves], sigmas


def dog_log_gap(sigma, k, *, at="lower", truncate=4.0):
    """How far the DoG kernel ``n_{k sigma} - n_sigma`` is from ``(k - 1) sigma**2 nabla^2 n_sigma``.

    Both kernels are sampled on the same grid (radius ``int(truncate k sigma + 0.5)``);
    the Gaussians are normalised to sum 1 and the LoG is the continuous formula
    sampled there. The gap is relative: ``max |DoG - (k - 1) sigma**2 LoG| / max |(k - 1) sigma**2 LoG|``.
    It shrinks in proportion to ``k - 1`` as k approaches 1; for ``k = 2**(1/3)``
    (SIFT's three scales per octave) it is about 0.29 with the LoG taken at the
    lower scale sigma, and about 0.10 with it taken at the geometric mean
    ``sqrt(k) sigma`` (``at='mean'``), since ``n_{k sigma} - n_sigma`` is a
    finite difference in sigma of ``sigma nabla^2 n``, most accurate mid-way.

    Parameters
    ----------
    sigma : float
        The smaller Gaussian's standard deviation in pixels, above 0.
    k : float
        The ratio of the two scales, above 1.
    at : {'lower', 'mean'}, optional
        The scale s of the LoG in ``(k - 1) s**2 nabla^2 n_s``: sigma, or ``sqrt(k) sigma``.

    Returns
    -------
    gap : float

    Examples
    --------
    >>> bool(dog_log_gap(4.0, 1.05) < dog_log_gap(4.0, 1.26) < 0.3)
    True
    """
    sigma = check_positive(sigma, "sigma")
    k = check_positive(k, "k")
    if k <= 1:
        raise ValueError(f"k must be above 1, got {k}")
    check_choice(at, "at", ("lower", "mean"))
    scale = sigma if at == "lower" else math.sqrt(k) * sigma
    radius = int(math.floor(truncate * k * sigma + 0.5))
    x = np.arange(-radius, radius + 1, dtype=np.float64)

    def gauss(s):
        g = np.exp(-0.5 * (x / s) ** 2)
        g2 = np.outer(g, g)
        return g2 / g2.sum()

    dog = gauss(k * sigma) - gauss(sigma)
    xx, yy = np.meshgrid(x, x)
    log = (xx ** 2 + yy ** 2 - 2 * scale ** 2) / scale ** 4 * gauss(scale)
    target = (k - 1) * scale ** 2 * log
    return float(np.abs(dog - target).max() / np.abs(target).max())
