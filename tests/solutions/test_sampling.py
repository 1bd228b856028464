"""solutions.sampling.quantize: half-up ties, saturation, dtypes, scikit-image as oracle."""
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import util

from solutions.sampling import quantize


def test_small_example_and_half_up_tie():
    # 0.5 * 3 = 1.5 is a tie: half up gives 2 (np.round would also give 2, so check 2.5 too).
    assert quantize(np.array([0.0, 0.2, 0.5, 1.0]), levels=4).tolist() == [0, 1, 2, 3]
    # 0.5 * 5 = 2.5: half up gives 3 where half to even gives 2.
    assert quantize(np.array([[0.5]]), levels=6).tolist() == [[3]]


def test_saturates_outside_the_range():
    out = quantize(np.array([[-3.0, 0.0, 1.0, 7.5]]), levels=8)
    assert out.tolist() == [[0, 0, 7, 7]]


@pytest.mark.parametrize("levels, dtype", [(2, np.uint8), (256, np.uint8), (257, np.uint16),
                                           (65536, np.uint16), (65537, np.uint32)])
def test_output_dtype_is_the_smallest_unsigned_holding_L_minus_1(levels, dtype):
    out = quantize(np.array([[0.0, 1.0]]), levels=levels)
    assert out.dtype == dtype
    assert out.tolist() == [[0, levels - 1]]


@pytest.mark.parametrize("dtype", [np.uint8, np.int16, np.int32, np.float32, np.float64])
def test_dtype_grid_of_inputs(dtype):
    image = np.array([[0, 10, 20], [30, 40, 50]]).astype(dtype)
    out = quantize(image, levels=6, value_range=(0, 50))
    assert out.dtype == np.uint8 and out.tolist() == [[0, 1, 2], [3, 4, 5]]


def test_colour_and_scan_line_shapes_are_kept():
    rgb = np.linspace(0, 1, 24).reshape(2, 4, 3)
    assert quantize(rgb, levels=4).shape == (2, 4, 3)
    assert quantize(np.linspace(0, 1, 9), levels=3).tolist() == [0, 0, 1, 1, 1, 1, 2, 2, 2]


@pytest.mark.parametrize("bad, kwargs, error, name", [
    (np.zeros((2, 2)), {"levels": 1}, ValueError, "levels"),
    (np.zeros((2, 2)), {"levels": 4.0}, TypeError, "levels"),
    (np.zeros((2, 2)), {"levels": 4, "value_range": (1, 1)}, ValueError, "value_range"),
    (np.zeros((2, 2)), {"levels": 4, "value_range": 1.0}, TypeError, "value_range"),
    (np.array([[np.nan]]), {"levels": 4}, ValueError, "image"),
    (np.zeros((2, 2), bool), {"levels": 4}, TypeError, "image"),
    (np.zeros((0, 2)), {"levels": 4}, ValueError, "image"),
])
def test_bad_input_names_the_argument(bad, kwargs, error, name):
    with pytest.raises(error, match=name):
        quantize(bad, **kwargs)


@given(st.integers(2, 300), st.integers(0, 10_000), st.integers(1, 10_000))
def test_property_matches_exact_rational_rounding(levels, num, den):
    # f = num/den, clipped to [0, 1]; exact answer floor(f (L-1) + 1/2) in rationals.
    f = min(Fraction(num, den), Fraction(1))
    exact = int(f * (levels - 1) + Fraction(1, 2))
    got = int(quantize(np.array([[num / den]]), levels=levels)[0, 0])
    # A float near a tie can fall either side only if the rational is within 1 ulp of it.
    assert got == exact or abs(f * (levels - 1) - (exact - Fraction(1, 2))) < Fraction(1, 10**9)


@given(arrays(np.float64, st.tuples(st.integers(1, 8), st.integers(1, 8)),
              elements=st.floats(-1, 2, allow_nan=False)), st.integers(2, 64))
def test_property_monotone_and_in_range(image, levels):
    out = quantize(image, levels=levels).astype(np.int64)
    assert out.min() >= 0 and out.max() <= levels - 1
    order = np.argsort(image.ravel(), kind="stable")
    assert (np.diff(out.ravel()[order]) >= 0).all()


def test_oracle_img_as_ubyte_away_from_ties():
    # skimage scales by 255 and rounds half to even; a random float is never on a tie.
    image = np.random.default_rng(1).random((64, 64))
    scaled = image * 255
    assert not np.any(np.abs(scaled - np.floor(scaled) - 0.5) < 1e-9)
    assert np.array_equal(quantize(image, levels=256), util.img_as_ubyte(image))


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
def test_lookup_path_equals_the_direct_formula(dtype):
    # 8- and 16-bit unsigned images go through a look-up table; it must agree with floats.
    image = np.random.default_rng(2).integers(0, np.iinfo(dtype).max, (32, 32), endpoint=True).astype(dtype)
    for levels, value_range in [(256, (0, 255)), (7, (30, 200)), (1024, (0, 65535))]:
        direct = quantize(image.astype(np.float64), levels=levels, value_range=value_range)
        assert np.array_equal(quantize(image, levels=levels, value_range=value_range), direct)
