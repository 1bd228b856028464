"""solutions.hough against scikit-image and the notes (section 3.13).

The line accumulator is compared for equality: both sides compute
x cos(theta) + y sin(theta) with the same two float64 products and one sum,
and round it the same way (C's round, ties away from zero), so every vote
lands in the same bin.
"""
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import draw, transform

from solutions.hough import (_HALF, accumulator_size, circle_offsets, default_angles, hough_circles,
                             hough_line_peaks, hough_lines, polar_line_through, slope_intercept_accumulator,
                             to_half_turn, to_notes_range)


def _lines_image(shape, segments):
    image = np.zeros(shape, dtype=bool)
    for r0, c0, r1, c1 in segments:
        rr, cc = draw.line(r0, c0, r1, c1)
        image[rr, cc] = True
    return image


@given(arrays(np.bool_, st.tuples(st.integers(1, 30), st.integers(1, 30))),
       st.one_of(st.none(), arrays(np.float64, st.integers(1, 12), elements=st.floats(-7, 7))))
@settings(deadline=None, max_examples=60)
def test_hough_lines_equals_skimage_exactly(image, theta):
    ours = hough_lines(image, theta=theta)
    theirs = transform.hough_line(image, theta=theta)
    assert ours[0].dtype == theirs[0].dtype == np.uint64
    for a, b in zip(ours, theirs):
        assert a.shape == b.shape and np.array_equal(a, b)


@pytest.mark.parametrize("dtype", [np.uint8, np.int16, np.float32, np.float64, bool])
def test_every_nonzero_pixel_votes_whatever_the_dtype(dtype):
    rng = np.random.default_rng(3)
    image = (rng.random((17, 23)) < 0.2) * rng.integers(1, 5, (17, 23))
    cast = image.astype(dtype)
    acc, angles, distances = hough_lines(cast)
    assert np.array_equal(acc, transform.hough_line(cast)[0])
    assert np.all(acc.sum(axis=0) == np.count_nonzero(image))  # one vote per pixel and angle
    assert angles.dtype == distances.dtype == np.float64


def test_the_defaults_are_skimage_bins_and_a_half_open_turn():
    acc, angles, distances = hough_lines(np.ones((10, 7), dtype=bool))
    d = math.ceil(math.hypot(10, 7))
    assert acc.shape == (2 * d + 1, 180) and distances.tolist() == list(range(-d, d + 1))
    assert angles[0] == -np.pi / 2 and angles[-1] < np.pi / 2
    assert np.allclose(np.diff(angles), np.pi / 180)
    assert np.array_equal(default_angles(), np.linspace(-np.pi / 2, np.pi / 2, 180, endpoint=False))


@given(st.floats(-1e4, 1e4, allow_nan=False))
@settings(deadline=None, max_examples=300)
def test_the_rounding_is_c_round_ties_away_from_zero(v):
    exact = Fraction(v)
    want = math.floor(abs(exact) + Fraction(1, 2)) * (1 if v >= 0 else -1)
    assert int(v + math.copysign(_HALF, v)) == want


@pytest.mark.parametrize("v", [0.49999999999999994, 2.5, -2.5, -0.5, 0.5, 1.4999999999999998, 7.5, -7.499999999999999])
def test_the_rounding_at_the_awkward_values(v):
    exact = Fraction(v)
    assert int(v + math.copysign(_HALF, v)) == math.floor(abs(exact) + Fraction(1, 2)) * (1 if v >= 0 else -1)


def test_collinear_points_meet_in_one_cell_and_the_line_is_found():
    # A line at 30 degrees from the x axis: its normal is at -60 degrees (y points down).
    image = _lines_image((60, 80), [(50, 5, 10, 74)])
    votes, theta, rho = hough_line_peaks(*hough_lines(image), num_peaks=1)
    t, r = polar_line_through((5, 50), (74, 10))
    assert abs(theta[0] - t) <= np.pi / 180 and abs(rho[0] - r) <= 1.5
    assert votes[0] >= 0.7 * np.count_nonzero(image)  # a digital line spreads over neighbouring bins


def test_peaks_match_skimage_hough_line_peaks():
    image = _lines_image((100, 120), [(5, 5, 90, 100), (10, 110, 80, 3), (50, 0, 50, 119), (0, 60, 99, 60)])
    for kwargs in ({}, {"num_peaks": 2}, {"threshold": 30}, {"min_distance": 3, "min_angle": 3}):
        ours = hough_line_peaks(*hough_lines(image), **kwargs)
        theirs = transform.hough_line_peaks(*transform.hough_line(image), **kwargs)
        for a, b in zip(ours, theirs):
            assert np.array_equal(a, b)


def test_peaks_wrap_around_the_angle_ends():
    # A line at the -90 degree end is near one just below +90 degrees with rho flipped:
    # only one of the two may be kept.
    acc = np.zeros((21, 180), dtype=np.uint64)
    angles = default_angles()
    acc[5, 0] = 10           # theta = -90 degrees, rho = -5
    acc[15, 179] = 9         # theta = +89 degrees, rho = +5: the same line, one degree away
    votes, theta, rho = hough_line_peaks(acc, angles, np.arange(-10.0, 11.0))
    assert votes.tolist() == [10] and rho.tolist() == [-5.0]


def test_the_notes_range_and_skimage_range_describe_the_same_lines():
    rng = np.random.default_rng(5)
    for _ in range(50):
        theta, rho = rng.uniform(0, np.pi), rng.uniform(-40, 40)
        t2, r2 = to_half_turn(theta, rho)
        assert -np.pi / 2 <= t2 < np.pi / 2
        # Two points of the line: on both forms.
        for s in (-3.0, 7.0):
            x = rho * np.cos(theta) - s * np.sin(theta)
            y = rho * np.sin(theta) + s * np.cos(theta)
            assert abs(x * np.cos(t2) + y * np.sin(t2) - r2) < 1e-9
        back = to_notes_range(t2, r2)
        assert back == pytest.approx((theta, rho), abs=1e-12)


def test_a_vertical_line_has_theta_zero_and_no_slope():
    image = _lines_image((60, 20), [(0, 7, 59, 7)])
    votes, theta, rho = hough_line_peaks(*hough_lines(image), num_peaks=1)
    assert theta.tolist() == [0.0] and rho.tolist() == [7.0] and votes.tolist() == [60]
    # In (m, c) space a vertical line has no cell: its points vote for c = y - m x, different for every y.
    slopes = np.linspace(-10, 10, 81)
    acc = slope_intercept_accumulator(image, slopes, np.arange(-100.0, 101.0))
    assert acc.max() < 60 / 2


def test_slope_intercept_votes_follow_3_35():
    # y = 2x + 1 through x = 0..4 (the row grows with x here): every point votes for (2, 1).
    image = np.zeros((12, 6), dtype=bool)
    for x in range(5):
        image[2 * x + 1, x] = True
    slopes, intercepts = np.array([-1.0, 0.0, 2.0, 3.0]), np.arange(-5.0, 13.0)
    acc = slope_intercept_accumulator(image, slopes, intercepts)
    assert acc.dtype == np.uint64 and acc.shape == (4, 18)
    assert acc[2, list(intercepts).index(1.0)] == 5 and acc.max() == 5
    for i, m in enumerate(slopes):
        for x in range(5):
            c = (2 * x + 1) - m * x
            if -5 <= c <= 12:
                assert acc[i, int(c) + 5] >= 1


@given(arrays(np.bool_, st.tuples(st.integers(1, 12), st.integers(1, 12))),
       arrays(np.float64, st.integers(1, 6), elements=st.floats(-3, 3)), st.floats(0.25, 2.0))
@settings(deadline=None, max_examples=40)
def test_slope_intercept_matches_a_plain_loop(image, slopes, step):
    intercepts = -10 + step * np.arange(int(30 / step))
    acc = slope_intercept_accumulator(image, slopes, intercepts)
    want = np.zeros_like(acc)
    for y, x in zip(*np.nonzero(image)):
        for i, m in enumerate(slopes):
            j = math.floor((y - m * x + 10) / step + 0.5)
            if 0 <= j < intercepts.size:
                want[i, j] += 1
    assert np.array_equal(acc, want)


def test_circle_offsets_are_the_ring_that_rounds_to_r():
    for r in range(0, 12):
        dy, dx = circle_offsets(r)
        d = np.hypot(dy, dx)
        assert np.all((d >= r - 0.5) & (d < r + 0.5))
        span = np.arange(-r - 2, r + 3)
        yy, xx = np.meshgrid(span, span, indexing="ij")
        assert dy.size == np.count_nonzero(np.floor(np.hypot(yy, xx) + 0.5) == r)
    assert circle_offsets(0)[0].tolist() == [0]


@pytest.mark.parametrize("centre,radius", [((25, 33), 14), ((40, 20), 9), ((30, 30), 18)])
def test_circle_centre_and_radius_agree_with_skimage(centre, radius):
    image = np.zeros((64, 60), dtype=bool)
    rr, cc = draw.circle_perimeter(*centre, radius, shape=image.shape)
    image[rr, cc] = True
    radii = np.arange(6, 22)
    ours = hough_circles(image, radii)
    theirs = transform.hough_circle(image, radii)
    assert ours.shape == theirs.shape and ours.dtype == np.uint64
    assert np.unravel_index(ours.argmax(), ours.shape) == np.unravel_index(theirs.argmax(), theirs.shape)
    assert np.unravel_index(ours.argmax(), ours.shape) == (radius - 6, *centre)


def test_a_digital_circle_gets_every_vote():
    image = np.zeros((30, 30), dtype=bool)
    dy, dx = circle_offsets(7)
    image[12 + dy, 15 + dx] = True
    acc = hough_circles(image, [7])
    assert acc[0, 12, 15] == dy.size == acc.max()
    assert acc.sum() <= dy.size * dy.size  # each pixel casts at most one vote per offset


def test_accumulator_sizes_match_the_arrays_and_grow_with_the_parameters():
    image = np.zeros((40, 50), dtype=bool)
    assert accumulator_size("line", (40, 50)) == hough_lines(image)[0].size
    assert accumulator_size("line", (40, 50), n_angles=90) == hough_lines(image, theta=default_angles(90))[0].size
    assert accumulator_size("circle", (40, 50), n_sizes=7) == hough_circles(image, np.arange(1, 8)).size
    assert accumulator_size("ellipse", (40, 50), n_sizes=7, n_angles=36) == 40 * 50 * 7 * 7 * 36
    # A 512 x 512 image, 1-degree angles, radii 1..256: the counts of section 3.13.4.
    assert accumulator_size("line", (512, 512)) == 1451 * 180
    assert accumulator_size("circle", (512, 512), n_sizes=256) == 67_108_864
    assert accumulator_size("ellipse", (512, 512), n_sizes=256, n_angles=180) == 512 * 512 * 256 * 256 * 180


def test_validation_names_the_argument():
    with pytest.raises(ValueError, match="image"):
        hough_lines(np.zeros((3, 3, 3)))
    with pytest.raises(ValueError, match="theta"):
        hough_lines(np.zeros((3, 3)), theta=np.zeros((2, 2)))
    with pytest.raises(ValueError, match="intercepts"):
        slope_intercept_accumulator(np.zeros((3, 3)), [1.0], [0.0, 1.0, 3.0])
    with pytest.raises(ValueError, match="radii"):
        hough_circles(np.zeros((3, 3)), [0, 2])
    with pytest.raises(TypeError, match="radii"):
        hough_circles(np.zeros((3, 3)), [1.5])
    with pytest.raises(ValueError, match="n_sizes"):
        accumulator_size("circle", (4, 4))
    with pytest.raises(ValueError, match="kind"):
        accumulator_size("parabola", (4, 4))
    with pytest.raises(ValueError, match="accumulator"):
        hough_line_peaks(np.zeros((3, 4)), np.zeros(3), np.zeros(3))
    with pytest.raises(ValueError, match="theta"):
        to_half_turn(4.0, 1.0)
    with pytest.raises(ValueError, match="different"):
        polar_line_through((1, 2), (1, 2))


def test_peaks_drop_a_cell_that_is_not_the_maximum_of_its_window_as_skimage():
    """A chain 10, 8, 6 three angle bins apart: 6 is not suppressed by 10, but 8 beats it in its window."""
    acc = np.zeros((11, 20), dtype=np.uint64)
    acc[5, 2], acc[5, 5], acc[5, 8] = 10, 8, 6
    angles, dists = np.deg2rad(np.arange(-90.0, 90.0, 9.0)), np.arange(-5.0, 6.0)
    kwargs = dict(min_distance=1, min_angle=3, threshold=3)
    ours = hough_line_peaks(acc, angles, dists, **kwargs)
    theirs = transform.hough_line_peaks(acc, angles, dists, **kwargs)
    assert ours[0].tolist() == [10]
    assert all(np.array_equal(a, b) for a, b in zip(ours, theirs))
