"""Image sensing and the digital camera (chapter 2, sections 2.4 and 2.5).

Three ways of turning light into a grid of numbers (section 2.4): a single
element moved in two directions (the drum scanner), a strip of elements moved
in one (the flatbed scanner, or a ring of them turning round the patient in
CT), and a two-dimensional array that needs no motion. Then the camera of
section 2.5: the colour filter mosaic and its demosaicing, the steps of the
image signal processor (denoise, sharpen, white balance, gamma), the readout
of CCD and CMOS sensors with the rolling shutter's skew, and the factors that
set the noise: exposure, pixel size, fill factor and gain.

Conventions (see the book's "Conventions" page):

* arrays are ``(row, col)``; x is the column, y the row, origin top-left;
* a "continuous" scene is stood in for by an array sampled much more finely
  than the sensor; a sensor element that covers ``k x k`` of its samples
  *integrates* them (their sum, in the scene's units times sample areas);
* colour images are ``(rows, cols, 3)`` in the order R, G, B;
* the Bayer pattern is named by its top-left 2 x 2 block read row by row:
  ``"RGGB"`` has red at ``[0, 0]``, green at ``[0, 1]`` and ``[1, 0]``, blue at
  ``[1, 1]`` (OpenCV's own names for the same layout differ: see the tests);
* times are in one unit (seconds in the examples), speeds in pixels per that
  unit, light in photons (or electrons) per pixel per unit time.
"""
import numpy as np
from scipy import ndimage

from ._validate import (as_intensity_image, as_real_array, check_bool, check_choice, check_finite_number,
                        check_int, check_nonnegative, check_positive)
from .filtering import convolve, correlate, gaussian_blur
from .point_ops import gamma_correct

PATTERNS = ("RGGB", "BGGR", "GRBG", "GBRG")
SHUTTERS = ("rolling", "global")


def _float_dtype(array):
    """The dtype a result keeps: a float input's own, float64 for integers."""
    return array.dtype if array.dtype.kind == "f" else np.dtype(np.float64)


# ---------------------------------------------------------------------------
# 2.4.1 A single element and mechanical motion: the drum scanner
# ---------------------------------------------------------------------------

def _drum_positions(lines, samples, scene_shape, helical):
    """(row, col) positions in scene samples of every reading, in the order they are taken."""
    turn = np.arange(lines, dtype=np.float64)[:, np.newaxis]
    step = np.arange(samples, dtype=np.float64)[np.newaxis, :]
    row_pitch = scene_shape[0] / lines
    col_pitch = scene_shape[1] / samples
    # The element reads the centre of each cell; a lead screw that turns with the drum
    # also moves it down by the fraction of a line already turned (the helical raster).
    # Cell k spans [k, k + 1) pitches; its centre is (2k + 1) / 2 pitches, in sample-centre units - 1/2.
    rows = ((2 * turn + 1) / 2 + (step / samples if helical else 0.0)) * row_pitch - 0.5
    cols = (2 * step + 1) / 2 * col_pitch - 0.5
    return np.broadcast_to(rows, (lines, samples)), np.broadcast_to(cols, (lines, samples))


def drum_scan(scene, *, lines, samples_per_line, helical=False):
    """Simulate a drum scanner: one sensing element, rotation and linear motion (Figure 2.15).

    The scene is wrapped round the drum: its columns run round the
    circumference (the rotation), its rows along the drum's axis (the
    element's linear displacement). For each of ``lines`` turns the element
    reads ``samples_per_line`` points at the centres of equal cells round the
    drum, by bilinear interpolation of the scene (wrapping round the drum,
    zero beyond the top and bottom edges), then steps one line along the axis.

    Parameters
    ----------
    scene : (H, W) array_like of int or float
        The finely sampled scene, in any intensity unit.
    lines : int
        Number of turns, one image row each (at least 1).
    samples_per_line : int
        Readings per turn, one image column each (at least 1).
    helical : bool, optional
        ``False`` (default): the element steps one line between turns.
        ``True``: it moves continuously, one line pitch per turn, so each row
        is read along a slight slope (a helix on the drum).

    Returns
    -------
    image : (lines, samples_per_line) ndarray
        The readings in the order they were taken, row by row: reading ``k``
        of the scan is ``image.flat[k]``. float64 for an integer scene; a
        float scene keeps its dtype.

    See Also
    --------
    line_scan : A strip of elements, one motion only.
    integrate_pixels : A sensor array, no motion at all.

    References
    ----------
    .. [1] Lecture notes, section 2.4.1 and Figure 2.15.

    Examples
    --------
    >>> scene = np.arange(16.0).reshape(4, 4)
    >>> drum_scan(scene, lines=2, samples_per_line=2).tolist()
    [[2.5, 4.5], [10.5, 12.5]]
    """
    scene = as_intensity_image(scene, "scene", ndims=(2,))
    lines = check_int(lines, "lines", minimum=1)
    samples = check_int(samples_per_line, "samples_per_line", minimum=1)
    helical = check_bool(helical, "helical")
    rows, cols = _drum_positions(lines, samples, scene.shape, helical)
    padded = np.pad(scene.astype(np.float64), ((1, 1), (0, 0)))  # zero above and below the scene
    # Columns wrap round the drum: extend by one column on each side for the interpolation.
    padded = np.concatenate([padded[:, -1:], padded, padded[:, :1]], axis=1)
    values = ndimage.map_coordinates(padded, [rows + 1.0, np.mod(cols, scene.shape[1]) + 1.0], order=1,
                                     mode="nearest")
    return values.astype(_float_dtype(scene))


# ---------------------------------------------------------------------------
# 2.4.2-2.4.3 Strips and arrays: each element integrates the light on it
# ---------------------------------------------------------------------------

def _integrate_blocks(irradiance, block_rows, block_cols):
    """Sum of each ``block_rows x block_cols`` block (the part that does not fit is dropped)."""
    rows, cols = irradiance.shape[0] // block_rows, irradiance.shape[1] // block_cols
    cropped = irradiance[:rows * block_rows, :cols * block_cols].astype(np.float64)
    return cropped.reshape(rows, block_rows, cols, block_cols).sum(axis=(1, 3))


def integrate_pixels(irradiance, factor, *, fill_factor=1.0):
    """A sensor array: each element's output is the integral of the light on it (Figure 2.17).

    The array covers the finely sampled ``irradiance`` with elements of
    ``factor x factor`` samples each; an element collects ``fill_factor``
    times the sum of the samples it covers (only that share of its area is
    light-sensitive; the light is taken as even across one element).

    Parameters
    ----------
    irradiance : (H, W) array_like of int or float
        Light per fine sample (photons, or any linear unit); not negative.
    factor : int
        Fine samples per sensor element along each axis, at least 1. Rows or
        columns beyond the last whole element are not covered and are dropped.
    fill_factor : float, optional
        The light-sensitive share of each element's area, in (0, 1]; default 1.

    Returns
    -------
    collected : (H // factor, W // factor) ndarray of float64
        The light each element collects.

    Raises
    ------
    ValueError
        Naming ``factor`` if it is larger than the scene, ``fill_factor``
        outside (0, 1], ``irradiance`` if a value is negative.

    See Also
    --------
    line_scan : The same integration, one row of elements at a time.

    References
    ----------
    .. [1] Lecture notes, section 2.4.3 (outputs proportional to the integral
           of the light on each element) and section 2.5.3 (fill factor).

    Examples
    --------
    >>> integrate_pixels(np.ones((4, 6)), 2, fill_factor=0.5).tolist()
    [[2.0, 2.0, 2.0], [2.0, 2.0, 2.0]]
    """
    irradiance = _light(irradiance, "irradiance")
    factor = check_int(factor, "factor", minimum=1)
    fill_factor = _fill_factor(fill_factor)
    if factor > min(irradiance.shape):
        raise ValueError(f"factor must not exceed the scene's size {irradiance.shape}, got {factor}")
    return fill_factor * _integrate_blocks(irradiance, factor, factor)


def line_scan(irradiance, *, sensors, lines):
    """A linear sensor strip moved across the scene, one line per step (Figure 2.16(a)).

    The strip of ``sensors`` elements spans the scene's width; each step it
    reads one line at once, each element integrating the light on its
    footprint, then the strip (or the scene, as on a flatbed) moves down by
    one line. ``sensors`` and ``lines`` must divide the scene's width and
    height.

    Parameters
    ----------
    irradiance : (H, W) array_like of int or float
        Light per fine sample; not negative.
    sensors : int
        Elements on the strip, dividing W.
    lines : int
        Steps of the motion, dividing H.

    Returns
    -------
    image : (lines, sensors) ndarray of float64
        Row ``i`` is what the strip read at step ``i``.

    See Also
    --------
    integrate_pixels : The same picture from an array, read at once.

    References
    ----------
    .. [1] Lecture notes, section 2.4.2 and Figure 2.16(a).

    Examples
    --------
    >>> line_scan(np.arange(8.0).reshape(2, 4), sensors=2, lines=1).tolist()
    [[10.0, 18.0]]
    """
    irradiance = _light(irradiance, "irradiance")
    sensors = check_int(sensors, "sensors", minimum=1)
    lines = check_int(lines, "lines", minimum=1)
    height, width = irradiance.shape
    if width % sensors:
        raise ValueError(f"sensors must divide the scene's width {width}, got {sensors}")
    if height % lines:
        raise ValueError(f"lines must divide the scene's height {height}, got {lines}")
    step = height // lines
    return np.stack([_integrate_blocks(irradiance[i * step:(i + 1) * step], step, width // sensors)[0]
                     for i in range(lines)])


def _light(value, name):
    array = as_intensity_image(value, name, ndims=(2,))
    if array.min() < 0:
        raise ValueError(f"{name} must not be negative (light is counted), got a minimum of {array.min():g}")
    return array


def _fill_factor(value):
    value = check_positive(value, "fill_factor")
    if value > 1:
        raise ValueError(f"fill_factor must lie in (0, 1], got {value}")
    return value


# ---------------------------------------------------------------------------
# 2.4.2 A circular strip: CT projections and back-projection
# ---------------------------------------------------------------------------

def _rotated_sample_grid(size, angle):
    """Where, in a square image of ``size``, each (row, col) of the rotated frame samples.

    The frame turns by ``angle`` (radians) about the centre ``size // 2``; the
    projection at that angle sums the rotated image down its rows (axis 0).
    """
    centre = size // 2
    rows, cols = np.mgrid[0:size, 0:size].astype(np.float64) - centre
    cos_a, sin_a = np.cos(angle), np.sin(angle)
    src_cols = centre + cos_a * cols + sin_a * rows
    src_rows = centre - sin_a * cols + cos_a * rows
    return src_rows, src_cols


def ct_projections(image, angles):
    """Parallel-beam projections of a slice, as a ring of detectors records them (Figure 2.16(b)).

    For each angle theta the slice is turned by theta about its centre pixel
    ``(N // 2, N // 2)`` and summed along its columns (down the rows): the
    line integrals of the attenuation along parallel rays, one per detector.
    Bilinear interpolation, zero outside the slice. This is the convention of
    ``skimage.transform.radon(image, theta, circle=True)``.

    Parameters
    ----------
    image : (N, N) array_like of int or float
        The slice's attenuation; square, and zero outside the inscribed
        circle (the part every ray sees at every angle).
    angles : (A,) array_like of float
        Projection angles in degrees.

    Returns
    -------
    sinogram : (N, A) ndarray of float64
        Column ``k`` is the projection at ``angles[k]``; row ``i`` is the
        detector whose ray passes at the signed distance ``i - N // 2``
        from the centre.

    See Also
    --------
    back_project : The simple (unfiltered) reconstruction from these.

    References
    ----------
    .. [1] Lecture notes, section 2.4.2 and Figure 2.16(b) (CAT scanners).
    .. [2] A. C. Kak and M. Slaney, *Principles of Computerized Tomographic
           Imaging*, IEEE Press, 1988, chapter 3.

    Examples
    --------
    >>> slice_ = np.zeros((5, 5)); slice_[2, 2] = 1.0
    >>> ct_projections(slice_, [0.0, 90.0])[:, 0].tolist()
    [0.0, 0.0, 1.0, 0.0, 0.0]
    """
    image = as_intensity_image(image, ndims=(2,))
    if image.shape[0] != image.shape[1]:
        raise ValueError(f"image must be square, got shape {image.shape}")
    angles = as_real_array(angles, "angles", ndims=(1,), kinds="iuf", finite=True)
    size = image.shape[0]
    work = image.astype(np.float64)
    sinogram = np.empty((size, angles.size), dtype=np.float64)
    for k, angle in enumerate(np.deg2rad(angles.astype(np.float64))):
        rotated = ndimage.map_coordinates(work, _rotated_sample_grid(size, angle), order=1, mode="grid-constant")
        sinogram[:, k] = rotated.sum(axis=0)
    return sinogram


def back_project(sinogram, angles):
    """Simple back-projection: smear every projection back along its rays and average.

    The pixel at offset ``(r, c)`` from the centre ``N // 2`` lies on the ray
    of detector ``t = c cos(theta) - r sin(theta)`` (offset from the centre
    detector) at the angle theta; it receives the projection's value there
    (linear interpolation, 0 beyond the detectors), averaged over the angles.
    Without the ramp filter of filtered back-projection the result is the
    slice blurred by a 1/distance kernel.

    Parameters
    ----------
    sinogram : (N, A) array_like of int or float
        Projections as :func:`ct_projections` returns them.
    angles : (A,) array_like of float
        Their angles in degrees.

    Returns
    -------
    image : (N, N) ndarray of float64
        The mean of the back-projected views. ``skimage.transform.iradon(
        sinogram, angles, filter_name=None)`` is this times pi / 2.

    See Also
    --------
    ct_projections : The forward projections.

    References
    ----------
    .. [1] Lecture notes, section 2.4.2 and Figure 2.16(b).
    .. [2] Kak and Slaney (1988), section 3.3.

    Examples
    --------
    >>> out = back_project(np.array([[0.0, 0.0], [2.0, 2.0], [0.0, 0.0]]), [0.0, 90.0])
    >>> out.round(12).tolist()
    [[0.0, 1.0, 0.0], [1.0, 2.0, 1.0], [0.0, 1.0, 0.0]]
    """
    sinogram = as_intensity_image(sinogram, "sinogram", ndims=(2,))
    angles = as_real_array(angles, "angles", ndims=(1,), kinds="iuf", finite=True)
    if angles.size != sinogram.shape[1]:
        raise ValueError(f"angles must have one entry per sinogram column ({sinogram.shape[1]}), "
                         f"got {angles.size}")
    size = sinogram.shape[0]
    offsets = np.arange(size, dtype=np.float64) - size // 2
    rows, cols = np.meshgrid(offsets, offsets, indexing="ij")
    total = np.zeros((size, size), dtype=np.float64)
    for projection, angle in zip(sinogram.T.astype(np.float64), np.deg2rad(angles.astype(np.float64))):
        t = cols * np.cos(angle) - rows * np.sin(angle)
        total += np.interp(t, offsets, projection, left=0.0, right=0.0)
    return total / angles.size


# ---------------------------------------------------------------------------
# 2.5.1 The colour filter array and demosaicing
# ---------------------------------------------------------------------------

def _channel_masks(shape, pattern):
    """Boolean masks (R, G, B), each (rows, cols), of where the pattern puts each colour."""
    masks = np.zeros((3,) + tuple(shape), dtype=bool)
    for k, letter in enumerate(pattern):
        masks["RGB".index(letter), k // 2::2, k % 2::2] = True
    return masks


def bayer_mosaic(rgb, *, pattern="RGGB"):
    """What a sensor behind a Bayer colour filter records: one colour per pixel.

    Parameters
    ----------
    rgb : (M, N, 3) array_like of int or float
        The full-colour image (R, G, B) that reaches the filter.
    pattern : {'RGGB', 'BGGR', 'GRBG', 'GBRG'}, optional
        The top-left 2 x 2 block of the filter, read row by row (default
        ``'RGGB'``: red at [0, 0], blue at [1, 1]).

    Returns
    -------
    mosaic : (M, N) ndarray, the dtype of ``rgb``
        ``mosaic[r, c]`` is the channel the filter passes at ``(r, c)``.

    See Also
    --------
    demosaic_bilinear : Rebuilds the two missing colours per pixel.

    References
    ----------
    .. [1] Lecture notes, section 2.5.1 (demosaicing) and Figure 2.18.
    .. [2] B. E. Bayer, "Color imaging array", US patent 3,971,065, 1976.

    Examples
    --------
    >>> rgb = np.stack([np.full((2, 2), v) for v in (10, 20, 30)], axis=-1)
    >>> bayer_mosaic(rgb).tolist()
    [[10, 20], [20, 30]]
    """
    rgb = as_intensity_image(rgb, "rgb", ndims=(3,))
    if rgb.shape[2] != 3:
        raise ValueError(f"rgb must have 3 channels (R, G, B), got shape {rgb.shape}")
    pattern = check_choice(pattern, "pattern", PATTERNS)
    masks = _channel_masks(rgb.shape[:2], pattern)
    mosaic = np.zeros(rgb.shape[:2], dtype=rgb.dtype)
    for channel in range(3):
        mosaic[masks[channel]] = rgb[..., channel][masks[channel]]
    return mosaic


# Bilinear interpolation as convolutions of the sparse channel planes: green has
# samples on a quincunx (four direct neighbours), red and blue on a grid of pitch 2.
GREEN_KERNEL = np.array([[0.0, 1.0, 0.0], [1.0, 4.0, 1.0], [0.0, 1.0, 0.0]]) / 4.0
RED_BLUE_KERNEL = np.array([[1.0, 2.0, 1.0], [2.0, 4.0, 2.0], [1.0, 2.0, 1.0]]) / 4.0


def _demosaic_kernel(mosaic, pattern):
    masks = _channel_masks(mosaic.shape, pattern)
    planes = []
    for channel, kernel in enumerate((RED_BLUE_KERNEL, GREEN_KERNEL, RED_BLUE_KERNEL)):
        sparse = np.where(masks[channel], mosaic.astype(np.float64), 0.0)
        # 'mirror' (d c b | a b c d) keeps the pattern's parity across the border,
        # so every pixel sees the same kernel as in the interior.
        planes.append(convolve(sparse, kernel, mode="mirror"))
    return np.stack(planes, axis=-1)


def demosaic_bilinear(mosaic, *, pattern="RGGB"):
    """Bilinear demosaicing: each missing colour is the mean of its nearest samples.

    Each channel's samples are kept where the pattern put them (zeros
    elsewhere) and convolved with ``[[0, 1, 0], [1, 4, 1], [0, 1, 0]] / 4``
    for green (the mean of the 2 or 4 direct neighbours) or ``[[1, 2, 1],
    [2, 4, 2], [1, 2, 1]] / 4`` for red and blue (the mean of the 2 or 4
    nearest of a grid of pitch 2). A measured sample is kept as it is. The
    borders are extended by ``mode='mirror'``, which keeps the pattern's parity,
    so a border pixel averages its mirrored neighbours.

    Parameters
    ----------
    mosaic : (M, N) array_like of int or float
        The raw samples, one colour per pixel; at least 2 x 2.
    pattern : {'RGGB', 'BGGR', 'GRBG', 'GBRG'}, optional
        The filter's top-left 2 x 2 block, as in :func:`bayer_mosaic`.

    Returns
    -------
    rgb : (M, N, 3) ndarray
        R, G, B; float64 for an integer mosaic, a float mosaic keeps its dtype.
        Not rounded.

    See Also
    --------
    bayer_mosaic : The forward step.
    solutions.filtering.convolve : The interpolation's sum of products.

    References
    ----------
    .. [1] Lecture notes, section 2.5.1, "Demosaicing".
    .. [2] R. Szeliski, *Computer Vision: Algorithms and Applications*, 2nd
           ed., 2022, section 2.3.2.

    Examples
    --------
    >>> mosaic = np.array([[8, 4], [4, 0]])
    >>> demosaic_bilinear(mosaic)[0, 0].tolist()
    [8.0, 4.0, 0.0]
    """
    mosaic = as_intensity_image(mosaic, "mosaic", ndims=(2,))
    pattern = check_choice(pattern, "pattern", PATTERNS)
    if min(mosaic.shape) < 2:
        raise ValueError(f"mosaic must be at least 2 x 2 to hold the whole pattern, got {mosaic.shape}")
    return _demosaic_kernel(mosaic, pattern).astype(_float_dtype(mosaic))


# ---------------------------------------------------------------------------
# 2.5.1 The rest of the ISP: denoise, sharpen, white balance, gamma
# ---------------------------------------------------------------------------

def _colour_image(image, name="image"):
    image = as_intensity_image(image, name, ndims=(3,))
    if image.shape[2] != 3:
        raise ValueError(f"{name} must have 3 channels (R, G, B), got shape {image.shape}")
    return image


def _grey_world_gains(image):
    means = image.reshape(-1, 3).astype(np.float64).mean(axis=0)
    return means.mean() / means


def grey_world_gains(image):
    """The per-channel gains of grey-world white balance.

    The grey-world assumption: a scene's colours average to grey, so the
    means of R, G and B should be equal. Each channel is scaled to the mean
    of the three channel means, ``gain_c = mean(m_R, m_G, m_B) / m_c``.

    Parameters
    ----------
    image : (M, N, 3) array_like of int or float
        A linear RGB image (before gamma); every channel mean must be above 0.

    Returns
    -------
    gains : (3,) ndarray of float64
        The gains of R, G and B: after scaling, all three channel means
        equal the grey level, the mean of the three means before.

    See Also
    --------
    white_balance_grey_world : Applies them.

    References
    ----------
    .. [1] Lecture notes, section 2.5.1, "White Balance".
    .. [2] G. Buchsbaum, "A spatial processor model for object colour
           perception", J. Franklin Inst. 310(1), 1980.

    Examples
    --------
    >>> image = np.stack([np.full((2, 2), v) for v in (0.6, 0.3, 0.3)], axis=-1)
    >>> grey_world_gains(image).round(6).tolist()
    [0.666667, 1.333333, 1.333333]
    """
    image = _colour_image(image)
    means = image.reshape(-1, 3).astype(np.float64).mean(axis=0)
    if not (means > 0).all():
        raise ValueError("image must have every channel mean above 0 (a channel is black)")
    return _grey_world_gains(image)


def white_balance_grey_world(image):
    """Grey-world white balance: scale R, G and B so that their means agree.

    Parameters
    ----------
    image : (M, N, 3) array_like of int or float
        A linear RGB image; every channel mean above 0.

    Returns
    -------
    balanced : (M, N, 3) ndarray
        ``image * grey_world_gains(image)``, not clipped; float64 for an
        integer image, a float image keeps its dtype.

    See Also
    --------
    grey_world_gains : The gains themselves.

    References
    ----------
    .. [1] Lecture notes, section 2.5.1, "White Balance".

    Examples
    --------
    >>> image = np.stack([np.full((1, 2), v) for v in (90, 60, 30)], axis=-1)
    >>> white_balance_grey_world(image)[0, 0].tolist()
    [60.0, 60.0, 60.0]
    """
    gains = grey_world_gains(image)
    image = np.asarray(image)
    return (image.astype(np.float64) * gains).astype(_float_dtype(image))


def unsharp_mask(image, *, sigma, amount):
    """Sharpen by adding back the detail a Gaussian removes: ``f + amount (f - G_sigma * f)``.

    Parameters
    ----------
    image : (M, N) array_like of int or float
        A gray image or one channel.
    sigma : float
        The Gaussian's standard deviation in pixels, above 0.
    amount : float
        How much detail is added, at least 0 (0 returns the image).

    Returns
    -------
    sharpened : (M, N) ndarray
        Not clipped; float64 for an integer image, a float image keeps its dtype.

    See Also
    --------
    solutions.filtering.gaussian_blur : The smoothing (``mode='reflect'`` here).

    References
    ----------
    .. [1] Lecture notes, section 2.5.1, "Denoise and Sharpen".

    Examples
    --------
    >>> out = unsharp_mask(np.array([[0.0, 0.0, 1.0, 1.0]] * 3), sigma=1.0, amount=1.0)
    >>> bool(out[1, 1] < 0 < 1 < out[1, 2])
    True
    """
    image = as_intensity_image(image, ndims=(2,))
    sigma = check_positive(sigma, "sigma")
    amount = check_nonnegative(amount, "amount")
    work = image.astype(np.float64)
    return (work + amount * (work - gaussian_blur(work, sigma, mode="reflect"))).astype(_float_dtype(image))


def isp_pipeline(raw, *, pattern="RGGB", white_level=1.0, denoise_sigma=None, sharpen=0.0, gamma=2.2,
                 white_balance=True):
    """A minimal image signal processor, in the order of Figure 2.18.

    demosaic (bilinear) -> denoise (Gaussian, optional) -> sharpen (unsharp
    mask, optional) -> white balance (grey world, optional) -> scale by
    ``white_level`` and clip to [0, 1] -> gamma ``v ** (1 / gamma)``.
    Compression, the last step, is left to an encoder.

    Parameters
    ----------
    raw : (M, N) array_like of int or float
        Linear raw samples behind the Bayer filter.
    pattern : str, optional
        The filter's layout, as in :func:`bayer_mosaic`.
    white_level : float, optional
        The raw value that becomes full white (1.0), above 0.
    denoise_sigma : float or None, optional
        Standard deviation of the denoising Gaussian, per channel; None skips it.
    sharpen : float, optional
        The unsharp-mask amount (sigma 1 pixel); 0 skips it.
    gamma : float, optional
        The display gamma, above 0 (2.2 by default).
    white_balance : bool, optional
        Whether to apply grey-world white balance.

    Returns
    -------
    rgb : (M, N, 3) ndarray of float64
        The processed image in [0, 1], ready for quantisation to 8 bits.

    See Also
    --------
    demosaic_bilinear, white_balance_grey_world, unsharp_mask
    solutions.point_ops.gamma_correct : The gamma curve.

    References
    ----------
    .. [1] Lecture notes, section 2.5.1 and Figure 2.18.

    Examples
    --------
    >>> out = isp_pipeline(np.full((4, 4), 0.25), gamma=2.0)
    >>> out.shape, float(out.max())
    ((4, 4, 3), 0.5)
    """
    rgb = demosaic_bilinear(raw, pattern=pattern).astype(np.float64)
    white_level = check_positive(white_level, "white_level")
    sharpen = check_nonnegative(sharpen, "sharpen")
    if denoise_sigma is not None:
        denoise_sigma = check_positive(denoise_sigma, "denoise_sigma")
        rgb = np.stack([gaussian_blur(rgb[..., c], denoise_sigma, mode="reflect") for c in range(3)], axis=-1)
    if sharpen > 0:
        rgb = np.stack([unsharp_mask(rgb[..., c], sigma=1.0, amount=sharpen) for c in range(3)], axis=-1)
    if check_bool(white_balance, "white_balance"):
        rgb = white_balance_grey_world(rgb)
    linear = np.clip(rgb / white_level, 0.0, 1.0)
    return gamma_correct(linear, gamma=gamma)


# ---------------------------------------------------------------------------
# 2.5.2 Readout: the rolling shutter of CMOS against a global shutter
# ---------------------------------------------------------------------------

def capture_moving_scene(scene, *, velocity, line_time, shutter="rolling"):
    """Photograph a scene sliding sideways, with a rolling or a global shutter.

    The scene moves right at ``velocity`` pixels per unit time: at time t
    the picture on the sensor is ``g(x) = f(x - velocity t)``, wrapping round
    the width (linear interpolation). A **global** shutter (a CCD, or a CMOS
    sensor with storage per pixel) samples every row at t = 0; a
    **rolling** shutter reads row ``r`` at ``t = r * line_time``, so a
    vertical edge comes out slanted by ``velocity * line_time`` pixels per row.
    Each row is an instantaneous sample (no exposure blur).

    Parameters
    ----------
    scene : (M, N) array_like of int or float
        The picture at t = 0.
    velocity : float
        Horizontal speed in pixels per unit time (negative: leftwards).
    line_time : float
        Time between the readouts of two successive rows, at least 0.
    shutter : {'rolling', 'global'}, optional
        The readout; default ``'rolling'``.

    Returns
    -------
    image : (M, N) ndarray
        float64 for an integer scene, a float scene keeps its dtype.

    See Also
    --------
    rolling_shutter_skew : The slant in pixels.

    References
    ----------
    .. [1] Lecture notes, section 2.5.2 and Figure 2.19.

    Examples
    --------
    >>> scene = np.tile([0.0, 1.0, 0.0, 0.0], (3, 1))
    >>> capture_moving_scene(scene, velocity=1.0, line_time=1.0).tolist()
    [[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
    """
    scene = as_intensity_image(scene, "scene", ndims=(2,))
    velocity = check_finite_number(velocity, "velocity")
    line_time = check_nonnegative(line_time, "line_time")
    shutter = check_choice(shutter, "shutter", SHUTTERS)
    rows, cols = scene.shape
    times = np.arange(rows, dtype=np.float64) * line_time if shutter == "rolling" else np.zeros(rows)
    source_cols = np.arange(cols, dtype=np.float64)[np.newaxis, :] - velocity * times[:, np.newaxis]
    source_rows = np.broadcast_to(np.arange(rows, dtype=np.float64)[:, np.newaxis], (rows, cols))
    values = ndimage.map_coordinates(scene.astype(np.float64), [source_rows, source_cols], order=1,
                                     mode="grid-wrap")
    return values.astype(_float_dtype(scene))


def rolling_shutter_skew(*, velocity, line_time, rows):
    """How far a rolling shutter shifts the last row against the first: ``velocity * line_time * (rows - 1)``.

    Parameters
    ----------
    velocity : float
        Horizontal image speed in pixels per unit time.
    line_time : float
        Time between two row readouts, at least 0 (same time unit).
    rows : int
        Rows read, at least 1.

    Returns
    -------
    shift : float
        In pixels; a vertical line leans by ``velocity * line_time`` pixels per
        row. A global shutter gives 0.

    References
    ----------
    .. [1] Lecture notes, section 2.5.2.

    Examples
    --------
    >>> rolling_shutter_skew(velocity=2000.0, line_time=10e-6, rows=1001)
    20.0
    """
    velocity = check_finite_number(velocity, "velocity")
    line_time = check_nonnegative(line_time, "line_time")
    rows = check_int(rows, "rows", minimum=1)
    return velocity * line_time * (rows - 1)


# ---------------------------------------------------------------------------
# 2.5.3 Shutter speed and motion blur
# ---------------------------------------------------------------------------

def _box_weights(length):
    """Weights at integer offsets of a unit-area box of width ``length`` centred on 0."""
    if length == 0:
        return np.ones(1)
    half = length / 2.0
    radius = int(np.ceil(half - 0.5))
    edges = np.arange(-radius, radius + 2, dtype=np.float64) - 0.5   # pixel k spans edges[k], edges[k + 1]
    overlap = np.clip(np.minimum(edges[1:], half) - np.maximum(edges[:-1], -half), 0.0, None)
    return overlap / length


def motion_blur_kernel(length):
    """The 1-D blur of a point that moves ``length`` pixels during the exposure.

    The point's light is spread evenly over an interval of ``length`` pixels
    centred on its mid-exposure position; each tap holds the share of that
    interval falling in its pixel ``[k - 0.5, k + 0.5]``.

    Parameters
    ----------
    length : float
        Distance travelled during the exposure in pixels, at least 0
        (``speed * exposure``).

    Returns
    -------
    kernel : (2r + 1,) ndarray of float64
        Sums to 1, symmetric; ``[1.0]`` for a length of at most 1 pixel. A
        length of 3 gives ``[1/3, 1/3, 1/3]``; 2 gives ``[1/4, 1/2, 1/4]``.

    See Also
    --------
    motion_blur : Applies it along the rows.

    References
    ----------
    .. [1] Lecture notes, section 2.5.3, "Shutter Speed".

    Examples
    --------
    >>> motion_blur_kernel(2.0).tolist()
    [0.25, 0.5, 0.25]
    """
    return _box_weights(check_nonnegative(length, "length"))


def motion_blur(image, *, speed, exposure):
    """The picture of a scene moving horizontally at ``speed`` during an exposure of ``exposure``.

    Each row is correlated with :func:`motion_blur_kernel` of length
    ``|speed| * exposure`` pixels (``mode='nearest'``). The picture is the
    *mean* over the exposure; the light collected grows in proportion to
    ``exposure`` on top of this (see :func:`expected_electrons`).

    Parameters
    ----------
    image : (M, N) array_like of int or float
        The scene, sharp.
    speed : float
        Image speed in pixels per unit time.
    exposure : float
        Shutter time, at least 0, in the same time unit.

    Returns
    -------
    blurred : (M, N) ndarray
        float64 for an integer image, a float image keeps its dtype.

    See Also
    --------
    solutions.filtering.correlate : The sum of products.

    References
    ----------
    .. [1] Lecture notes, section 2.5.3, "Shutter Speed".

    Examples
    --------
    >>> motion_blur(np.array([[0.0, 0.0, 4.0, 0.0, 0.0]]), speed=100.0, exposure=0.03).tolist()
    [[0.0, 1.3333333333333333, 1.3333333333333333, 1.3333333333333333, 0.0]]
    """
    image = as_intensity_image(image, ndims=(2,))
    speed = check_finite_number(speed, "speed")
    exposure = check_nonnegative(exposure, "exposure")
    weights = _box_weights(abs(speed) * exposure)
    blurred = correlate(image.astype(np.float64), weights[np.newaxis, :], mode="nearest")
    return blurred.astype(_float_dtype(image))


# ---------------------------------------------------------------------------
# 2.5.3 Noise: photons, fill factor, pixel size and gain
# ---------------------------------------------------------------------------

def _electrons(photon_rate, exposure, fill_factor, quantum_efficiency):
    return photon_rate * exposure * fill_factor * quantum_efficiency


def expected_electrons(photon_rate, *, exposure, fill_factor=1.0, quantum_efficiency=1.0):
    """Mean signal of a pixel in electrons: ``photon_rate * exposure * fill_factor * QE``.

    Parameters
    ----------
    photon_rate : float or array_like
        Photons per unit time falling on the whole pixel area (so it grows
        with the square of the sampling pitch), at least 0.
    exposure : float
        Shutter time, at least 0.
    fill_factor : float, optional
        Light-sensitive share of the pixel's area, in (0, 1].
    quantum_efficiency : float, optional
        Electrons per photon reaching the sensitive area, in (0, 1].

    Returns
    -------
    electrons : float or ndarray of float64

    References
    ----------
    .. [1] Lecture notes, section 2.5.3 (shutter speed, sampling pitch, fill factor).

    Examples
    --------
    >>> expected_electrons(20000.0, exposure=0.01, fill_factor=0.5)
    100.0
    """
    rate = _rates(photon_rate)
    exposure = check_nonnegative(exposure, "exposure")
    fill_factor = _fill_factor(fill_factor)
    qe = check_positive(quantum_efficiency, "quantum_efficiency")
    if qe > 1:
        raise ValueError(f"quantum_efficiency must lie in (0, 1], got {qe}")
    return _scalar_or_array(_electrons(rate, exposure, fill_factor, qe))


def _rates(photon_rate):
    rate = np.asarray(photon_rate, dtype=None)
    if rate.dtype.kind not in "iuf":
        raise TypeError(f"photon_rate must hold real numbers, got dtype {rate.dtype}")
    if not np.isfinite(rate).all() or (rate < 0).any():
        raise ValueError("photon_rate must be finite and at least 0")
    return rate.astype(np.float64)


def _scalar_or_array(array):
    return float(array) if np.ndim(array) == 0 else array


def _snr(signal, gain, read_noise, adc_noise, dark):
    noise = np.sqrt(gain ** 2 * (signal + dark + read_noise ** 2) + adc_noise ** 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(noise > 0, gain * signal / np.where(noise > 0, noise, 1.0), np.inf)


def sensor_snr(photon_rate, *, exposure, gain=1.0, read_noise=0.0, adc_noise=0.0, fill_factor=1.0,
               quantum_efficiency=1.0, dark_current=0.0):
    """Signal-to-noise ratio of a pixel under the shot-noise model.

    The signal is ``S = photon_rate * exposure * fill_factor * QE`` electrons.
    Photon arrivals are Poisson, so the shot noise has the variance S; dark
    current adds ``dark_current * exposure`` electrons of variance, the
    readout amplifier a noise of ``read_noise`` electrons (rms). The analog
    gain multiplies signal and all of these alike; the noise added after it
    (ADC, quantisation) is ``adc_noise`` in output units (DN)::

        SNR = G S / sqrt(G^2 (S + D t + sigma_read^2) + sigma_adc^2)

    More light (longer exposure, bigger pixels, higher fill factor) raises
    the SNR as sqrt(S) once shot noise dominates; gain only buys SNR against
    the noise added after it, and never recovers light that was not collected.

    Parameters
    ----------
    photon_rate : float or array_like
        Photons per unit time on the pixel, at least 0.
    exposure : float
        Shutter time, at least 0.
    gain : float, optional
        Analog gain G in DN per electron (ISO), above 0.
    read_noise : float, optional
        Read noise before the gain, electrons rms, at least 0.
    adc_noise : float, optional
        Noise after the gain, DN rms, at least 0.
    fill_factor, quantum_efficiency : float, optional
        As in :func:`expected_electrons`.
    dark_current : float, optional
        Dark electrons per unit time, at least 0.

    Returns
    -------
    snr : float or ndarray of float64
        A ratio (``20 log10`` of it is the SNR in dB); ``inf`` when there is
        no noise at all, 0 when there is no signal.

    See Also
    --------
    simulate_exposure : Draws the noisy pixel values this model describes.

    References
    ----------
    .. [1] Lecture notes, section 2.5.3, "Analog Gain (ISO)" and Figure 2.18.
    .. [2] Szeliski (2022), section 2.3.3, the noise model of the sensor.

    Examples
    --------
    >>> sensor_snr(10000.0, exposure=0.01)
    10.0
    >>> round(sensor_snr(10000.0, exposure=0.01, read_noise=5.0), 4)
    8.9443
    """
    rate = _rates(photon_rate)
    exposure = check_nonnegative(exposure, "exposure")
    gain = check_positive(gain, "gain")
    read_noise = check_nonnegative(read_noise, "read_noise")
    adc_noise = check_nonnegative(adc_noise, "adc_noise")
    dark = check_nonnegative(dark_current, "dark_current") * exposure
    signal = np.asarray(expected_electrons(rate, exposure=exposure, fill_factor=fill_factor,
                                           quantum_efficiency=quantum_efficiency))
    return _scalar_or_array(_snr(signal, gain, read_noise, adc_noise, dark))


def simulate_exposure(photon_rate, *, exposure, rng, gain=1.0, read_noise=0.0, adc_noise=0.0, fill_factor=1.0,
                      quantum_efficiency=1.0, dark_current=0.0):
    """Draw the pixel values of one exposure under the model of :func:`sensor_snr`.

    ``value = G (Poisson(S + D t) - D t + N(0, read_noise^2)) + N(0, adc_noise^2)``,
    in DN, before any clipping or quantisation: the mean dark level is
    subtracted (as a dark frame would), its noise stays.

    Parameters
    ----------
    photon_rate : float or array_like
        Photons per unit time on each pixel (an image of them), at least 0.
    exposure : float
        Shutter time.
    rng : numpy.random.Generator
        The source of the noise.
    gain, read_noise, adc_noise, fill_factor, quantum_efficiency, dark_current
        As in :func:`sensor_snr`.

    Returns
    -------
    values : ndarray of float64
        The shape of ``photon_rate``.

    Examples
    --------
    >>> values = simulate_exposure(np.full((200, 200), 1e4), exposure=0.01, rng=np.random.default_rng(0))
    >>> bool(abs(values.mean() / values.std() - 10) < 0.5)
    True
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    rate = _rates(photon_rate)
    exposure = check_nonnegative(exposure, "exposure")
    gain = check_positive(gain, "gain")
    read_noise = check_nonnegative(read_noise, "read_noise")
    adc_noise = check_nonnegative(adc_noise, "adc_noise")
    dark = check_nonnegative(dark_current, "dark_current") * exposure
    signal = np.asarray(expected_electrons(rate, exposure=exposure, fill_factor=fill_factor,
                                           quantum_efficiency=quantum_efficiency))
    electrons = rng.poisson(signal + dark) - dark + rng.normal(0.0, read_noise, signal.shape)
    return gain * electrons + rng.normal(0.0, adc_noise, signal.shape)
