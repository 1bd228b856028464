"""solutions.metrics: MSE (2.15), RMS (2.16), PSNR (2.17) against skimage.metrics.

Tolerances. Both compute the MSE in float64 from exact differences of integer images, so for integers
the results agree to 1e-12 relative (summation order only). skimage subtracts float32 images in
float32: 1e-6 relative there.
"""
import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import metrics

from solutions.metrics import mse, psnr, rmse


def test_notes_definitions_by_hand():
    truth = np.array([[52, 55], [61, 59]], dtype=np.uint8)
    test = np.array([[54, 55], [60, 62]], dtype=np.uint8)
    assert mse(truth, test) == (4 + 0 + 1 + 9) / 4
    assert rmse(truth, test) == math.sqrt(3.5)
    assert psnr(truth, test) == pytest.approx(10 * math.log10(255 ** 2 / 3.5))
    assert psnr(truth, test) == pytest.approx(20 * math.log10(255 / math.sqrt(3.5)))   # both forms of (2.17)


def test_uint8_differences_do_not_wrap():
    assert mse(np.array([0], np.uint8), np.array([255], np.uint8)) == 255.0 ** 2


def test_identical_images_give_inf_without_a_warning():
    image = np.arange(12, dtype=np.uint8).reshape(3, 4)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert psnr(image, image) == math.inf
    with pytest.warns(RuntimeWarning):
        assert metrics.peak_signal_noise_ratio(image, image) == math.inf    # skimage divides by zero


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.int8, np.int16, np.int32, np.float32, np.float64, bool])
@pytest.mark.parametrize("signed_values", [False, True])
def test_default_data_range_follows_skimage(dtype, signed_values):
    rng = np.random.default_rng(5)
    if np.dtype(dtype).kind == "b":
        truth, test = rng.random((6, 7)) > 0.5, rng.random((6, 7)) > 0.5
    elif np.dtype(dtype).kind == "f":
        low = -1.0 if signed_values else 0.0
        truth = rng.uniform(low, 1, (6, 7)).astype(dtype)
        test = np.clip(truth + rng.normal(0, 0.05, truth.shape), -1, 1).astype(dtype)
    else:
        info = np.iinfo(dtype)
        low = max(info.min, -100) if signed_values else 0
        truth = rng.integers(low, min(info.max, 100), (6, 7)).astype(dtype)
        test = (truth.astype(np.int64) + rng.integers(-3, 4, truth.shape)).clip(info.min, info.max).astype(dtype)
    expected = metrics.peak_signal_noise_ratio(truth, test)
    rtol = 1e-6 if dtype == np.float32 else 1e-12
    assert psnr(truth, test) == pytest.approx(expected, rel=rtol)


def test_negative_floats_use_a_range_of_two_and_values_beyond_one_are_refused():
    truth = np.array([[-0.5, 0.5]])
    test = np.array([[-0.4, 0.5]])
    assert psnr(truth, test) == pytest.approx(10 * math.log10(4 / 0.005))
    assert psnr(truth, test) == pytest.approx(metrics.peak_signal_noise_ratio(truth, test))
    with pytest.raises(ValueError, match="data_range"):
        psnr(np.array([[0.0, 2.0]]), np.array([[0.0, 1.0]]))
    with pytest.raises(ValueError):
        metrics.peak_signal_noise_ratio(np.array([[0.0, 2.0]]), np.array([[0.0, 1.0]]))
    assert psnr(np.array([[0.0, 2.0]]), np.array([[0.0, 1.0]]), data_range=2.0) == pytest.approx(
        metrics.peak_signal_noise_ratio(np.array([[0.0, 2.0]]), np.array([[0.0, 1.0]]), data_range=2.0))


def test_mismatched_dtypes_warn_and_use_image_true():
    truth = np.array([[10, 20]], dtype=np.uint8)
    test = np.array([[11.0, 20.0]])
    with pytest.warns(UserWarning, match="image_true"):
        ours = psnr(truth, test)
    with pytest.warns(UserWarning):
        theirs = metrics.peak_signal_noise_ratio(truth, test)
    assert ours == pytest.approx(theirs)


@settings(deadline=None, max_examples=30)
@given(arrays(np.uint8, st.tuples(st.integers(1, 9), st.integers(1, 9))),
       arrays(np.uint8, st.tuples(st.integers(1, 9), st.integers(1, 9))), st.floats(1, 1000))
def test_matches_skimage_on_any_uint8_pair(first, second, data_range):
    second = np.resize(second, first.shape)
    assert mse(first, second) == pytest.approx(metrics.mean_squared_error(first, second), rel=1e-12)
    if not np.array_equal(first, second):
        assert psnr(first, second) == pytest.approx(metrics.peak_signal_noise_ratio(first, second), rel=1e-12)
        assert psnr(first, second, data_range=data_range) == pytest.approx(
            metrics.peak_signal_noise_ratio(first, second, data_range=data_range), rel=1e-12)
    assert rmse(first, second) == pytest.approx(math.sqrt(mse(first, second)))


def test_halving_the_rms_adds_six_decibels():
    truth = np.zeros((4, 4))
    assert psnr(truth, truth + 0.1) - psnr(truth, truth + 0.2) == pytest.approx(20 * math.log10(2))


def test_return_types_and_errors():
    image = np.zeros((2, 3, 3), dtype=np.uint8)
    assert type(mse(image, image + 1)) is float and type(psnr(image, image + 1)) is float
    with pytest.raises(ValueError, match="image_test"):
        mse(np.zeros((2, 2)), np.zeros((2, 3)))
    with pytest.raises(ValueError, match="data_range"):
        psnr(image, image + 1, data_range=0)
    with pytest.raises(ValueError, match="image_true"):
        psnr(np.array([np.nan]), np.array([0.0]))
    with pytest.raises(TypeError, match="image_true"):
        rmse(np.array(["a"]), np.array(["b"]))
