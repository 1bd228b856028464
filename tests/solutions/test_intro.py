"""solutions.intro: the chapter 1 computations, against closed forms, libraries and properties.

Oracles: OpenCV's ``projectPoints`` for the perspective side of the projection
comparison (float64 throughout, so ``rtol=1e-12``); scipy's ``ndimage.convolve``
for the dappled light (the same sums of products, ``atol=1e-12``);
``np.linalg.pinv`` for the least-squares light direction (exact data, so both
solve it to rounding: ``atol=1e-10``); scikit-image's ``draw.disk`` for the
sun's disc (the same pixel-centre rule, exact).
"""
import math

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import ndimage
from skimage import draw

from solutions.camera import project_points
from solutions.intro import (checker_shadow, crescent_width, dappled_light, motion_blur_length, parallel_project,
                             pinhole_spot_diameter, pixel_index, projected_size, raindrop_depth,
                             raindrop_disparity, recover_light_direction, sun_spot)
from solutions.shading import render_sphere, sphere_normals


# --- the notes' own statements ---------------------------------------------------------------

def test_the_notes_pixel_row_13_from_the_bottom_column_12_from_the_left():
    assert pixel_index(13, 12, shape=(32, 32)) == (19, 11)
    image = np.arange(32 * 32).reshape(32, 32)
    # Row 13 from the bottom is 12 rows above the last one; column 12 from the left is index 11.
    assert image[pixel_index(13, 12, shape=(32, 32))] == image[::-1][12, 11]
    assert all(type(v) is int for v in pixel_index(1, 1, shape=(5, 7)))


def test_checker_shadow_squares_a_and_b_are_equal_and_look_different_in_context():
    image, a, b = checker_shadow()
    assert image.dtype == np.uint8 and image.shape == (120, 120)
    assert np.array_equal(image[a], image[b]) and image[a].min() == image[a].max() == 80
    # A's lit neighbours are light squares (200), B's shaded neighbours dark squares in shadow (32).
    rows, cols = a
    assert image[rows.start + 20, cols.start] == 200
    rows, cols = b
    assert image[rows.start - 20 + 5, cols.start + 5] == 32
    other, a2, b2 = checker_shadow(light=180, dark=72, shadow=0.4, square_px=12)
    assert np.array_equal(other[a2], other[b2])


def test_perspective_foreshortening_and_parallel_projection():
    # Twice as far, half as large; parallel projection ignores depth.
    assert projected_size(3.0, 6.0, focal_length=35.0) == 2 * projected_size(3.0, 12.0, focal_length=35.0)
    points = np.array([[1.0, -2.0, 5.0], [1.0, -2.0, 50.0]])
    assert parallel_project(points, scale=2.0).tolist() == [[2.0, -4.0], [2.0, -4.0]]
    height = project_points(np.array([[0.0, -3.0, 12.0]]), focal_length=35.0)[0, 1]
    assert -height == pytest.approx(projected_size(3.0, 12.0, focal_length=35.0), rel=1e-15)


def test_projection_against_opencv():
    rng = np.random.default_rng(0)
    points = rng.uniform(-5, 5, size=(20, 3)) + [0, 0, 12]
    f = 35.0
    camera = np.array([[f, 0, 0], [0, f, 0], [0, 0, 1.0]])
    expected, _ = cv2.projectPoints(points, np.zeros(3), np.zeros(3), camera, np.zeros(5))
    np.testing.assert_allclose(project_points(points, focal_length=f), expected[:, 0, :], rtol=1e-12)


# --- closed forms ------------------------------------------------------------------------------

def test_raindrop_disparity_and_depth_are_inverse():
    d = raindrop_disparity(400.0, baseline=3.0, focal_length=1.5)
    assert d == pytest.approx(0.01125, rel=1e-15)
    assert raindrop_depth(d, baseline=3.0, focal_length=1.5) == pytest.approx(400.0, rel=1e-15)
    depths = np.array([100.0, 1000.0, 1e5])
    assert np.allclose(raindrop_depth(raindrop_disparity(depths, baseline=2, focal_length=1), baseline=2,
                                      focal_length=1), depths, rtol=1e-14)


def test_spot_diameter_is_about_height_over_108():
    assert pinhole_spot_diameter(108.0) == pytest.approx(1.0, rel=0.002)
    assert pinhole_spot_diameter(1000.0, angular_diameter_deg=90.0) == pytest.approx(2000.0 * math.tan(math.pi / 4))


def test_crescent_width_limits():
    d = 7500.0
    full = pinhole_spot_diameter(d)
    # First contact (offset = r_s + r_m): the whole spot; central cover of equal discs: nothing.
    assert crescent_width(d, offset_deg=0.53) == pytest.approx(full, rel=1e-12)
    assert crescent_width(d, offset_deg=0.0) == pytest.approx(0.0, abs=1e-12)
    # A smaller moon centred on the sun (annular eclipse): a ring, whose width is r_s - r_m on each side.
    ring = crescent_width(d, offset_deg=0.0, moon_deg=0.5)
    assert ring == pytest.approx(d * (math.tan(math.radians(0.265)) - math.tan(math.radians(0.25))), rel=1e-12)
    with pytest.raises(ValueError, match="offset_deg"):
        crescent_width(d, offset_deg=0.6)


def test_sun_spot_is_skimage_disk_reversed():
    spot = sun_spot(21)
    rr, cc = draw.disk((10, 10), 10.5, shape=(21, 21))
    disk = np.zeros((21, 21)); disk[rr, cc] = 1
    assert np.array_equal(spot, disk)
    # An eclipse from the right of the sky leaves a crescent on the left of the sky, reversed: on the right.
    crescent = sun_spot(21, moon_offset=(0.8, 0.0))
    assert crescent[:, 11:].sum() > 0 and crescent[:, :5].sum() == 0 and crescent.sum() < spot.sum()


def test_motion_blur_falls_as_one_over_depth():
    kw = dict(speed=25.0, exposure=0.004, focal_length_px=1200.0)
    assert motion_blur_length(4.0, **kw) == pytest.approx(30.0)
    assert motion_blur_length(120.0, **kw) == pytest.approx(1.0)
    z = np.array([1.0, 2.0, 8.0])
    assert np.allclose(motion_blur_length(z, **kw) * z, 120.0)


# --- oracles -----------------------------------------------------------------------------------

def test_dappled_light_is_scipy_convolution():
    rng = np.random.default_rng(1)
    gaps = (rng.random((40, 50)) < 0.05).astype(float)
    spot = sun_spot(9, moon_offset=(0.5, -0.5))
    expected = ndimage.convolve(gaps, spot / spot.sum(), mode="constant")
    np.testing.assert_allclose(dappled_light(gaps, spot), expected, atol=1e-12)


def test_recover_light_direction_against_pinv_and_the_renderer():
    normals, _ = sphere_normals(24)
    p = np.array([0.3, -0.5, 0.6]); p /= np.linalg.norm(p)
    image = render_sphere(24, [(p, 0.7)], albedo=0.9)
    np.testing.assert_allclose(recover_light_direction(image, normals), p, atol=1e-10)
    lit = image > 0
    s = np.linalg.pinv(normals[lit]) @ image[lit]
    np.testing.assert_allclose(recover_light_direction(image, normals), s / np.linalg.norm(s), atol=1e-10)
    # Keeping the shadowed pixels (the clamp's zeros) biases the answer: that is why they are left out.
    s_all = np.linalg.lstsq(normals.reshape(-1, 3), image.reshape(-1), rcond=None)[0]
    assert np.linalg.norm(s_all / np.linalg.norm(s_all) - p) > 1e-2


def test_recover_light_refuses_too_few_directions():
    normals = np.zeros((2, 2, 3)); normals[..., 2] = 1
    with pytest.raises(ValueError, match="span 3"):
        recover_light_direction(np.ones((2, 2)), normals)
    with pytest.raises(ValueError, match="normals must have shape"):
        recover_light_direction(np.ones((3, 2)), normals)


# --- properties and the dtype grid ------------------------------------------------------------

@settings(deadline=None, max_examples=25)
@given(st.floats(-1, 1), st.floats(-1, 1), st.floats(0.05, 1), st.floats(0.1, 3))
def test_recovered_light_is_the_rendered_one(x, y, z, strength):
    p = np.array([x, y, z]); p /= np.linalg.norm(p)
    normals, _ = sphere_normals(16)
    image = render_sphere(16, [(p, strength)])
    np.testing.assert_allclose(recover_light_direction(image, normals), p, atol=1e-9)


@settings(deadline=None, max_examples=30)
@given(st.integers(1, 300), st.integers(1, 300), st.data())
def test_pixel_index_round_trips(rows, cols, data):
    r = data.draw(st.integers(1, rows)); c = data.draw(st.integers(1, cols))
    row, col = pixel_index(r, c, shape=(rows, cols))
    assert 0 <= row < rows and 0 <= col < cols
    assert rows - row == r and col + 1 == c


@pytest.mark.parametrize("dtype", [np.uint8, np.int32, np.float32, np.float64])
def test_recover_light_dtype_grid(dtype):
    normals, _ = sphere_normals(12)
    image = render_sphere(12, [((0.0, 0.0, 1.0), 1.0)]) * 200
    out = recover_light_direction(image.astype(dtype), normals.astype(np.float64 if dtype != np.float32 else dtype))
    assert out.dtype == np.float64 and out.shape == (3,)
    np.testing.assert_allclose(out, [0, 0, 1], atol=1e-2 if dtype in (np.uint8, np.int32) else 1e-6)


def test_validation_names_the_argument():
    with pytest.raises(ValueError, match="row_from_bottom"):
        pixel_index(33, 1, shape=(32, 32))
    with pytest.raises(TypeError, match="col_from_left"):
        pixel_index(1, 1.0, shape=(32, 32))
    with pytest.raises(ValueError, match="depth"):
        projected_size(1.0, 0.0, focal_length=35.0)
    with pytest.raises(ValueError, match="shadow"):
        checker_shadow(shadow=1.5)
    with pytest.raises(ValueError, match="spot"):
        dappled_light(np.ones((3, 3)), np.zeros((3, 3)))
