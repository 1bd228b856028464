"""The small computations behind chapter 1 (the introduction) and its review questions.

Each function is one idea of the chapter put into numbers: parallel against
perspective projection (foreshortening), raindrops as a row of pinholes
(disparity and depth), the pictures of the sun that gaps in a tree canopy
cast (spot size, eclipse crescents), motion blur against depth, recovering
the light's direction from a Lambertian image (an inverse problem), the
checker-shadow analogue, and counting pixels "from the bottom".

Building blocks are reused, never re-implemented: perspective projection and
vanishing points are :mod:`solutions.camera`, Lambertian shading is
:mod:`solutions.shading`, convolution and Gaussian blur are
:mod:`solutions.filtering`.

Conventions (the book's "Conventions" page): arrays are ``(row, col)``,
x = column, y = row, origin top-left; rounding is half up; angles are in
degrees where an argument says ``_deg``; every length of one call is in one
unit, and the result carries it.
"""
import numpy as np

from ._rounding import round_half_up
from ._validate import (as_directions, as_real_array, check_finite_number, check_int, check_nonnegative,
                        check_positive, check_shape)
from .camera import _camera_points
from .filtering import convolve, gaussian_blur

#: The sun's (and, near enough, the moon's) angular diameter seen from the Earth, in degrees.
SUN_DEG = 0.53


def _positive(value, name):
    """A scalar or array of finite numbers above 0, as float64."""
    array = as_real_array(value, name, ndims=(0, 1, 2), kinds="iuf", finite=True).astype(np.float64)
    if not (array > 0).all():
        raise ValueError(f"{name} must be above 0")
    return array


def _scalar_or_array(array):
    return float(array) if np.ndim(array) == 0 else array


# --- projection: parallel against perspective ------------------------------------


def parallel_project(points, *, scale=1.0):
    """Parallel (orthographic) projection: ``(x, y) = (s X, s Y)``, whatever the depth Z.

    Parameters
    ----------
    points : (n, 3) array_like of real numbers
        Scene points ``(X, Y, Z)`` in the camera's frame; every Z above 0
        (in front of the camera), although Z does not enter the result.
    scale : float, optional
        The magnification s, above 0 (1 by default): image units per scene unit.

    Returns
    -------
    xy : (n, 2) ndarray of float64
        Image coordinates; two points at different depths with the same X and
        Y land on the same spot, so sizes do not shrink with distance.

    See Also
    --------
    solutions.camera.project_points : Perspective projection, ``f X / Z``.

    Examples
    --------
    >>> parallel_project([[1.0, 2.0, 4.0], [1.0, 2.0, 8.0]], scale=10.0).tolist()
    [[10.0, 20.0], [10.0, 20.0]]
    """
    points = _camera_points(points)
    scale = check_positive(scale, "scale")
    return scale * points[:, :2].astype(np.float64)


def projected_size(size, depth, *, focal_length):
    """The image size ``f S / Z`` of an object of size S at depth Z under perspective projection.

    The same object twice as far away is half as large in the image: this
    is foreshortening, the cue that parallel projection lacks.

    Parameters
    ----------
    size : float or array_like
        The object's size S (height), above 0, in m (any unit).
    depth : float or array_like
        Its depth Z, above 0, in the unit of ``size``.
    focal_length : float
        f, above 0, in the unit wanted for the result (mm).

    Returns
    -------
    image_size : float or ndarray of float64
        In the unit of ``focal_length``; a Python float for scalar inputs.

    Examples
    --------
    >>> projected_size(2.0, 10.0, focal_length=50.0)
    10.0
    """
    size, depth = _positive(size, "size"), _positive(depth, "depth")
    focal_length = check_positive(focal_length, "focal_length")
    return _scalar_or_array(focal_length * size / depth)


# --- raindrops as pinholes: disparity and depth -------------------------------------


def raindrop_disparity(depth, *, baseline, focal_length):
    """How far a scene point shifts between the images of two pinholes ``baseline`` apart: ``f B / Z``.

    Two drops (or the lenslets of a light-field camera) a distance B apart
    see the scene from two viewpoints; a point at depth Z lands ``f B / Z``
    apart in their two images, each formed at the distance f behind its
    pinhole. Far points barely move, near ones move a lot.

    Parameters
    ----------
    depth : float or array_like
        Z, above 0, in mm.
    baseline : float
        B, the distance between the two pinholes, above 0, in mm.
    focal_length : float
        f, the pinhole-to-image distance, above 0, in mm.

    Returns
    -------
    disparity : float or ndarray of float64
        In mm on the image plane; a Python float for a scalar depth.

    See Also
    --------
    raindrop_depth : The inverse, depth from disparity.

    Examples
    --------
    >>> raindrop_disparity(1000.0, baseline=4.0, focal_length=2.0)
    0.008
    """
    depth = _positive(depth, "depth")
    baseline = check_positive(baseline, "baseline")
    focal_length = check_positive(focal_length, "focal_length")
    return _scalar_or_array(focal_length * baseline / depth)


def raindrop_depth(disparity, *, baseline, focal_length):
    """Triangulated depth ``Z = f B / d`` of a point whose two pinhole images are ``d`` apart.

    Parameters
    ----------
    disparity : float or array_like
        d, above 0, in the unit of ``focal_length`` (mm).
    baseline : float
        B, above 0, in mm: the result's unit.
    focal_length : float
        f, above 0, in mm.

    Returns
    -------
    depth : float or ndarray of float64
        In the unit of ``baseline``; a Python float for a scalar disparity.

    Examples
    --------
    >>> raindrop_depth(0.008, baseline=4.0, focal_length=2.0)
    1000.0
    """
    disparity = _positive(disparity, "disparity")
    baseline = check_positive(baseline, "baseline")
    focal_length = check_positive(focal_length, "focal_length")
    return _scalar_or_array(focal_length * baseline / disparity)


# --- gaps in a canopy: pictures of the sun -------------------------------------------


def pinhole_spot_diameter(distance, *, angular_diameter_deg=SUN_DEG):
    """Diameter ``2 d tan(theta / 2)`` of the image of the sun that a small gap casts at ``distance``.

    A gap much smaller than this acts as a pinhole: every point of the sun
    lights its own point of the ground, so the spot is a (reversed) picture
    of the sun, whose size grows with the distance from the gap and not with
    the gap. For the sun straight overhead ``distance`` is the gap's height;
    for a sun at elevation e it is ``height / sin(e)`` along the ray, and
    the spot is stretched to an ellipse ``1 / sin(e)`` times longer.

    Parameters
    ----------
    distance : float or array_like
        d, from the gap to the ground along the sun's rays, above 0, in mm.
    angular_diameter_deg : float, optional
        theta, the source's angular diameter in degrees, above 0 and below
        180 (the sun's 0.53 by default).

    Returns
    -------
    diameter : float or ndarray of float64
        In the unit of ``distance``; a Python float for a scalar distance.

    Examples
    --------
    >>> round(pinhole_spot_diameter(1000.0), 3)
    9.25
    """
    distance = _positive(distance, "distance")
    theta = check_positive(angular_diameter_deg, "angular_diameter_deg")
    if theta >= 180:
        raise ValueError(f"angular_diameter_deg must be below 180, got {theta}")
    return _scalar_or_array(2.0 * distance * np.tan(np.radians(theta) / 2.0))


def crescent_width(distance, *, offset_deg, sun_deg=SUN_DEG, moon_deg=SUN_DEG):
    """The widest part of the crescent spot during a partial eclipse: ``d (tan(r_s) + tan(delta - r_m))``.

    Along the line through the two centres, the sun's uncovered part runs
    from the sun's edge, the angle ``r_s = sun_deg / 2`` on the side away
    from the moon, to the moon's near edge, at the signed angle
    ``delta - r_m`` (``r_m = moon_deg / 2``) from the sun's centre. The gap
    maps each direction at angle a from the sun's centre to ``d tan(a)``
    from the spot's centre (reversed), so the crescent is that wide.

    Parameters
    ----------
    distance : float
        d from the gap to the ground along the rays, above 0, in mm.
    offset_deg : float
        delta, the angle between the sun's and the moon's centres, in
        degrees, from 0 (centred: a total eclipse, or a ring when the moon
        is the smaller) to ``r_s + r_m`` (first contact).
    sun_deg, moon_deg : float, optional
        The two angular diameters in degrees, above 0 (0.53 each by default).

    Returns
    -------
    width : float
        In the unit of ``distance``: from 0 (total cover) to the full spot
        diameter; for a smaller moon inside the sun's disc, the ring's width
        on the side away from the moon.

    Examples
    --------
    >>> round(crescent_width(1000.0, offset_deg=0.265), 4)
    4.6252
    """
    distance = check_positive(distance, "distance")
    offset = check_nonnegative(offset_deg, "offset_deg")
    r_sun = check_positive(sun_deg, "sun_deg") / 2.0
    r_moon = check_positive(moon_deg, "moon_deg") / 2.0
    if not offset <= r_sun + r_moon:
        raise ValueError(f"offset_deg must be at most {r_sun + r_moon:g} (the discs overlap), got {offset}")
    near_edge = max(offset - r_moon, -r_sun)
    return float(distance * (np.tan(np.radians(r_sun)) + np.tan(np.radians(near_edge))))


def _disc(size, radius, centre):
    rows, cols = np.mgrid[0:size, 0:size].astype(np.float64)
    return (rows - centre[0]) ** 2 + (cols - centre[1]) ** 2 <= radius ** 2


def sun_spot(size, *, moon_offset=None, moon_ratio=1.0):
    """The spot a point-like gap casts: the sun's disc, minus the moon's in an eclipse, turned 180 degrees.

    The sun is drawn as it appears on the sky (x = column to the right,
    y = row downwards, in a ``size`` x ``size`` grid, radius ``size / 2``
    pixels about the grid's centre); the pinhole reverses it in both axes.

    Parameters
    ----------
    size : int
        Grid size in pixels, at least 3.
    moon_offset : (float, float), optional
        The moon's centre relative to the sun's, as (x, y) in sun radii, on
        the sky; ``None`` (the default) means no eclipse.
    moon_ratio : float, optional
        The moon's radius over the sun's, above 0 (1 by default).

    Returns
    -------
    spot : (size, size) ndarray of float64
        1 where the ground is lit, 0 elsewhere; ``spot.sum()`` is the light
        in pixels.

    Examples
    --------
    >>> spot = sun_spot(5, moon_offset=(1.0, 0.0))
    >>> spot.astype(int)[2].tolist()
    [0, 0, 0, 1, 1]
    """
    size = check_int(size, "size", minimum=3)
    moon_ratio = check_positive(moon_ratio, "moon_ratio")
    centre, radius = ((size - 1) / 2.0, (size - 1) / 2.0), size / 2.0
    sky = _disc(size, radius, centre)
    if moon_offset is not None:
        if not isinstance(moon_offset, (tuple, list)) or len(moon_offset) != 2:
            raise TypeError(f"moon_offset must be a pair (x, y), got {moon_offset!r}")
        dx = check_finite_number(moon_offset[0], "moon_offset")
        dy = check_finite_number(moon_offset[1], "moon_offset")
        sky &= ~_disc(size, moon_ratio * radius, (centre[0] + dy * radius, centre[1] + dx * radius))
    return sky[::-1, ::-1].astype(np.float64)


def dappled_light(gaps, spot):
    """Light on the ground under a canopy: every gap casts its own copy of ``spot``, added up.

    Each open point of the canopy is a pinhole, and light adds, so the ground
    is the convolution of the gap map with the spot a single point-like gap
    casts (``solutions.filtering.convolve``, zero padding), normalised so
    that a single open pixel gives a spot of total 1.

    Parameters
    ----------
    gaps : (M, N) array_like of bool or real numbers
        1 (True) where light passes the canopy, 0 where leaves block it.
    spot : (m, n) array_like of real numbers
        The picture one point-like gap casts, at the ground's scale (see
        :func:`sun_spot`); its sum above 0.

    Returns
    -------
    ground : (M, N) ndarray of float64
        The light on the ground. Gaps much smaller than the spot give copies
        of the spot (round suns, crescents in an eclipse); large gaps give
        patches shaped like the gaps, with blurred edges.

    Examples
    --------
    >>> ground = dappled_light(np.pad([[1]], 2), np.ones((3, 3)))
    >>> round(float(ground.sum()), 6), float(ground[2, 2])
    (1.0, 0.1111111111111111)
    """
    gaps = as_real_array(gaps, "gaps", ndims=(2,)).astype(np.float64)
    spot = as_real_array(spot, "spot", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    if not spot.sum() > 0:
        raise ValueError("spot must have a positive sum (some light)")
    return convolve(gaps, spot / spot.sum())


# --- motion blur ---------------------------------------------------------------------------


def motion_blur_length(depth, *, speed, exposure, focal_length_px):
    """Length in pixels of the streak a point at depth Z leaves when the camera moves sideways: ``f v t / Z``.

    During the exposure t the camera moves ``v t`` parallel to the image
    plane; a point at depth Z then moves ``f v t / Z`` pixels across the
    image (perspective projection of the shift). Near things are smeared,
    the far mountains stay sharp: blur falls as 1 / depth.

    Parameters
    ----------
    depth : float or array_like
        Z in m, above 0.
    speed : float
        v in m/s, at least 0.
    exposure : float
        t in s, at least 0.
    focal_length_px : float
        f in pixels, above 0.

    Returns
    -------
    length : float or ndarray of float64
        In pixels, not rounded; a Python float for a scalar depth.

    Examples
    --------
    >>> motion_blur_length(10.0, speed=20.0, exposure=0.01, focal_length_px=1000.0)
    20.0
    """
    depth = _positive(depth, "depth")
    speed = check_nonnegative(speed, "speed")
    exposure = check_nonnegative(exposure, "exposure")
    focal_length_px = check_positive(focal_length_px, "focal_length_px")
    return _scalar_or_array(focal_length_px * speed * exposure / depth)


# --- an inverse problem: the light's direction from shading -------------------------------


def _light_least_squares(image, normals):
    """Private kernel: solve ``N s = I`` over the lit pixels; return ``s / |s|``."""
    lit = image > 0
    n = normals[lit].reshape(-1, 3)
    s, *_ = np.linalg.lstsq(n, image[lit].reshape(-1), rcond=None)
    return s / np.sqrt(np.sum(s * s))


def recover_light_direction(image, normals):
    """The direction towards a distant light, from a Lambertian image and its normals (least squares).

    Where a pixel is lit, ``I = albedo * l_in * (n . p)`` is linear in the
    unknown vector ``s = albedo * l_in * p``: stacking the lit pixels gives
    the overdetermined system ``N s = I``, solved in the least-squares sense.
    Pixels with ``I = 0`` are left out: the clamp of (2.2) makes them say only
    ``n . p <= 0``, which is not a linear equation. The direction is ``s``
    normalised; its length, ``albedo * l_in``, cannot be split into the two.

    Parameters
    ----------
    image : (M, N) array_like of real numbers
        The rendered brightness, at least 0; at least three lit pixels whose
        normals are not coplanar.
    normals : (M, N, 3) array_like of real numbers
        The unit normal (x, y, z) of every pixel (x = column, y = row, z
        towards the viewer, as in :func:`solutions.shading.sphere_normals`).

    Returns
    -------
    direction : (3,) ndarray of float64
        The unit vector p towards the light.

    See Also
    --------
    solutions.shading.render_sphere : The forward model this inverts.

    Examples
    --------
    >>> from solutions.shading import render_sphere, sphere_normals
    >>> normals, _ = sphere_normals(16)
    >>> image = render_sphere(16, [((1.0, -1.0, 2.0), 0.8)])
    >>> recover_light_direction(image, normals).round(4).tolist()
    [0.4082, -0.4082, 0.8165]
    """
    image = as_real_array(image, "image", ndims=(2,), kinds="iuf", finite=True).astype(np.float64)
    normals = as_directions(normals, "normals").astype(np.float64)
    if normals.shape != image.shape + (3,):
        raise ValueError(f"normals must have shape {image.shape + (3,)} (one per pixel), got {normals.shape}")
    if (image < 0).any():
        raise ValueError("image must not hold negative brightness")
    if np.linalg.matrix_rank(normals[image > 0].reshape(-1, 3)) < 3:
        raise ValueError("image needs lit pixels whose normals span 3 directions")
    return _light_least_squares(image, normals)


# --- the checker-shadow analogue -------------------------------------------------------------


def checker_shadow(*, squares=6, square_px=20, light=200, dark=80, shadow=0.4, penumbra_px=3.0):
    """A checkerboard with a soft shadow, in which square A (dark, lit) and square B (light, shaded) are equal.

    Reflectances ``light`` and ``dark`` (gray levels of a fully lit square)
    are multiplied by the illumination, 1 in the light and ``shadow`` in the
    shadow's core, with a Gaussian penumbra; values are rounded half up to
    uint8. With ``light * shadow == dark`` the two squares get exactly the
    same pixel values: A is the dark square at (row, col) = (1, 1) of the
    board, outside the shadow, and B the light square at
    ``(squares - 2, squares - 3)``, deep inside it. A cylinder standing on the
    lower right casts the shadow (a disc around B) and is drawn over it.

    Parameters
    ----------
    squares : int, optional
        Squares per side, at least 5 (6 by default).
    square_px : int, optional
        Pixels per square, at least 4.
    light, dark : int, optional
        Gray levels of lit light and dark squares, 0-255 (200 and 80).
    shadow : float, optional
        Illumination in the shadow's core, in (0, 1]; 0.4 by default, so
        that ``200 * 0.4 = 80``.
    penumbra_px : float, optional
        The penumbra's Gaussian sigma in pixels, above 0.

    Returns
    -------
    image : (squares * square_px, squares * square_px) ndarray of uint8
        The picture.
    a, b : tuple of two slices
        ``image[a]`` and ``image[b]`` are the squares A and B (their inner
        pixels, one pixel in from each edge).

    Examples
    --------
    >>> image, a, b = checker_shadow()
    >>> int(image[a].min()), int(image[a].max()), int(image[b].min()), int(image[b].max())
    (80, 80, 80, 80)
    """
    squares = check_int(squares, "squares", minimum=5)
    square_px = check_int(square_px, "square_px", minimum=4)
    light = check_int(light, "light", minimum=0)
    dark = check_int(dark, "dark", minimum=0)
    if light > 255 or dark > 255:
        raise ValueError(f"light and dark must be at most 255, got {light} and {dark}")
    shadow = check_positive(shadow, "shadow")
    if shadow > 1:
        raise ValueError(f"shadow must be at most 1, got {shadow}")
    penumbra_px = check_positive(penumbra_px, "penumbra_px")
    size = squares * square_px
    rows, cols = np.mgrid[0:size, 0:size]
    reflectance = np.where((rows // square_px + cols // square_px) % 2 == 0, dark, light).astype(np.float64)
    b_row, b_col = squares - 2, squares - 3
    centre = ((2 * b_row + 1) * square_px / 2, (2 * b_col + 1) * square_px / 2)   # the middle of square B
    core = _disc(size, 1.6 * square_px, centre).astype(np.float64)
    cover = gaussian_blur(core, penumbra_px, mode="nearest")
    illumination = 1.0 - (1.0 - shadow) * cover
    illumination[core > 0] = shadow
    image = round_half_up(reflectance * illumination)
    # The cylinder: a shaded column on the lower right, drawn over the board.
    left, right = int((b_col + 1.6) * square_px), int((b_col + 2.6) * square_px)
    top = int((b_row - 1.2) * square_px)
    across = (np.arange(left, right) - left) / max(right - left - 1, 1)
    image[top:size, left:right] = round_half_up(90 + 120 * np.sin(np.pi * (0.15 + 0.7 * across)))
    inner = slice(1, square_px - 1)

    def square(r, c):
        return (slice(r * square_px + inner.start, r * square_px + inner.stop),
                slice(c * square_px + inner.start, c * square_px + inner.stop))

    return image.astype(np.uint8), square(1, 1), square(b_row, b_col)


# --- counting pixels ----------------------------------------------------------------------------


def pixel_index(row_from_bottom, col_from_left, *, shape):
    """The array index ``(row, col)`` of "row r counting from the bottom, column c counting from the left".

    People count from 1 and often from the bottom; arrays count rows from 0
    at the top. Row r from the bottom is array row ``M - r``, column c from
    the left is array column ``c - 1``.

    Parameters
    ----------
    row_from_bottom : int
        r, from 1 (the bottom row) to M.
    col_from_left : int
        c, from 1 (the leftmost column) to N.
    shape : tuple of two ints
        The image's (M, N) = (rows, cols).

    Returns
    -------
    index : tuple of two Python ints
        ``(M - r, c - 1)``: use it as ``image[index]``.

    Examples
    --------
    >>> pixel_index(1, 1, shape=(32, 40))
    (31, 0)
    """
    rows, cols = check_shape(shape)
    r = check_int(row_from_bottom, "row_from_bottom", minimum=1)
    c = check_int(col_from_left, "col_from_left", minimum=1)
    if r > rows:
        raise ValueError(f"row_from_bottom must be at most {rows} (the image's rows), got {r}")
    if c > cols:
        raise ValueError(f"col_from_left must be at most {cols} (the image's columns), got {c}")
    return rows - r, c - 1
