"""solutions.sampling, section 2.6: scan lines, the alias frequency, Moire and its prefilter.

Oracles: ``np.interp`` for the scan line is our own tool, so the line is
checked against closed forms instead; sampled sinusoids themselves are the
oracle of the alias frequency (equal samples to 1e-9 on values of size 1, the
rounding of ``cos`` of arguments up to ~1e3); ``scipy.ndimage.gaussian_filter``
(``mode='reflect'``) then slicing is the prefiltered downsampling, to 1e-12 as
in ``test_filtering``; Parseval's theorem with ``np.fft.fft2`` (the full
spectrum, no half-spectrum weights) checks the aliased energy to 1e-12, and
the Gaussian's transfer function ``exp(-2 pi^2 sigma^2 f^2)`` bounds what the
prefilter leaves (the reflected border adds a little, hence a factor 4).
"""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import ndimage
from skimage import data

from solutions.sampling import (aliased_energy, alias_frequency, digitize_scan_line, downsample,
                                quantize, sample_scan_line)


# --- 2.6.1 ---------------------------------------------------------------------------------

def test_scan_line_is_read_at_cell_centres():
    positions, values = sample_scan_line(np.arange(12.0) ** 2, 4)
    assert positions.tolist() == [1.0, 4.0, 7.0, 10.0]
    assert values.tolist() == [1.0, 16.0, 49.0, 100.0]
    # Between two fine samples the value is interpolated linearly.
    positions, values = sample_scan_line([0.0, 10.0, 0.0, 10.0], 2)
    assert positions.tolist() == [0.5, 2.5] and values.tolist() == [5.0, 5.0]
    assert sample_scan_line([3.0], 1)[1].tolist() == [3.0]


def test_digitize_is_sampling_then_the_shared_quantizer():
    profile = 0.5 + 0.5 * np.sin(np.linspace(0, 3 * np.pi, 301))
    for bits in (1, 3, 8):
        _, values = sample_scan_line(profile, 25)
        assert np.array_equal(digitize_scan_line(profile, samples=25, bits=bits),
                              quantize(values, levels=2 ** bits))
    assert digitize_scan_line(profile, samples=25, bits=8).dtype == np.uint8
    assert digitize_scan_line(profile, samples=25, bits=12).dtype == np.uint16
    # A tie: 0.5 on 2 bits is 1.5 levels, rounded half up to 2.
    assert digitize_scan_line([0.5, 0.5], samples=1, bits=2).tolist() == [2]


def test_quantization_error_shrinks_by_half_per_bit():
    profile = np.linspace(0, 1, 4001) ** 2
    errors = []
    for bits in (2, 4, 6, 8):
        _, values = sample_scan_line(profile, 500)
        levels = digitize_scan_line(profile, samples=500, bits=bits)
        errors.append(np.abs(levels / (2 ** bits - 1) - values).max())
    for bits, err in zip((2, 4, 6, 8), errors):
        assert err <= 0.5 / (2 ** bits - 1) + 1e-12
    assert errors[-1] < errors[0] / 40


# --- 2.6.2 ---------------------------------------------------------------------------------

def test_alias_frequency_examples_and_nyquist():
    assert alias_frequency(9.0, 10.0) == 1.0
    assert alias_frequency(3.0, 10.0) == 3.0
    assert alias_frequency(5.0, 10.0) == 5.0          # the Nyquist frequency itself
    assert alias_frequency(10.0, 10.0) == 0.0         # looks constant
    assert alias_frequency(-7.0, 10.0) == 3.0
    out = alias_frequency(np.array([[0.0, 14.0], [26.0, 55.0]]), 10.0)
    assert out.tolist() == [[0.0, 4.0], [4.0, 5.0]] and out.dtype == np.float64
    assert isinstance(alias_frequency(3, 10), float)


@settings(deadline=None, max_examples=40)
@given(st.floats(0, 200), st.floats(1, 50), st.floats(0, 2 * math.pi))
def test_property_the_alias_has_the_same_samples(frequency, rate, phase):
    alias = alias_frequency(frequency, rate)
    assert 0 <= alias <= rate / 2 + 1e-12
    n = np.arange(20)
    original = np.cos(2 * np.pi * frequency * n / rate + phase)
    # f = k fs + a gives the phase +phase; f = k fs - a gives -phase (a reflected alias).
    k = round(frequency / rate)
    sign = 1.0 if frequency - k * rate >= 0 else -1.0
    apparent = np.cos(2 * np.pi * alias * n / rate + sign * phase)
    assert np.allclose(original, apparent, atol=1e-9 * max(1.0, frequency))


def test_figure_2_22_two_sinusoids_with_identical_samples():
    # 1 Hz and 9 Hz sampled at 10 Hz: the high one cannot be told from the low one.
    t = np.arange(10) / 10.0
    assert np.allclose(np.sin(2 * np.pi * 9 * t), -np.sin(2 * np.pi * 1 * t), atol=1e-12)
    assert alias_frequency(9.0, 10.0) == 1.0


# --- 2.6.3 ---------------------------------------------------------------------------------

def _grating(shape=(128, 128), frequency=0.42, angle_deg=8.0):
    rows, cols = np.mgrid[:shape[0], :shape[1]].astype(float)
    a = np.deg2rad(angle_deg)
    return 0.5 + 0.5 * np.cos(2 * np.pi * frequency * (cols * np.cos(a) + rows * np.sin(a)))


def test_downsample_equals_slicing_and_scipy_prefilter():
    image = data.camera()[:64, :80].astype(float)
    assert np.array_equal(downsample(image, 3), image[::3, ::3])
    expected = ndimage.gaussian_filter(image, 1.5, mode="reflect")[::3, ::3]
    assert np.allclose(downsample(image, 3, sigma=1.5), expected, rtol=0, atol=1e-9)
    assert downsample(np.ones((7, 5), np.uint8), 2).shape == (4, 3)
    assert downsample(np.ones((4, 4), np.float32), 2, sigma=1.0).dtype == np.float32
    assert downsample(np.ones((4, 4), np.uint8), 2).dtype == np.float64


def test_moire_fine_grating_aliases_to_the_predicted_coarse_one():
    # 0.42 cycles/px kept every 2nd pixel: 0.84 cycles per new pixel, which looks like 0.16.
    grating = _grating(angle_deg=0.0)
    small = downsample(grating, 2)
    spectrum = np.abs(np.fft.rfft(small[0] - small[0].mean()))
    peak = np.argmax(spectrum) / small.shape[1]
    assert peak == pytest.approx(alias_frequency(0.84, 1.0), abs=1.0 / small.shape[1])


def test_prefilter_removes_the_aliased_energy():
    grating = _grating()
    unfiltered = aliased_energy(grating, 2)
    filtered = aliased_energy(ndimage.gaussian_filter(grating, 1.0, mode="reflect"), 2)
    # A cosine of amplitude 0.5 has the power 0.125; all of it lies beyond 0.25 cycles/px.
    assert unfiltered == pytest.approx(0.125, rel=0.01)
    transfer = math.exp(-2 * math.pi ** 2 * 1.0 ** 2 * 0.42 ** 2)
    assert 0.125 * transfer ** 2 < filtered < 4 * 0.125 * transfer ** 2 < unfiltered / 100
    # The Moire pattern's contrast after downsampling drops with the prefilter too.
    assert downsample(grating, 2).std() > 10 * downsample(grating, 2, sigma=1.0).std()


def test_aliased_energy_is_parseval_over_the_full_spectrum():
    image = np.random.default_rng(4).random((20, 17))
    power = np.abs(np.fft.fft2(image)) ** 2
    power[0, 0] = 0
    fr = np.abs(np.fft.fftfreq(20))[:, None]
    fc = np.abs(np.fft.fftfreq(17))[None, :]
    for factor in (1, 2, 3, 5):
        beyond = (fr > 0.5 / factor) | (fc > 0.5 / factor)
        assert aliased_energy(image, factor) == pytest.approx(power[beyond].sum() / image.size ** 2,
                                                              rel=1e-12, abs=1e-15)
    # Everything but the mean, at a factor that keeps nothing: the variance (Parseval).
    assert aliased_energy(image, 100) <= image.var() + 1e-12
    assert aliased_energy(np.full((6, 6), 3.0), 2) == 0.0
    even = np.random.default_rng(5).random((16, 16))
    p = np.abs(np.fft.fft2(even)) ** 2
    p[0, 0] = 0
    b = (np.abs(np.fft.fftfreq(16))[:, None] > 0.25) | (np.abs(np.fft.fftfreq(16))[None, :] > 0.25)
    assert aliased_energy(even, 2) == pytest.approx(p[b].sum() / even.size ** 2, rel=1e-12)


@pytest.mark.parametrize("call, error, name", [
    (lambda: sample_scan_line(np.ones(4), 5), ValueError, "samples"),
    (lambda: sample_scan_line(np.ones((2, 2)), 1), ValueError, "profile"),
    (lambda: digitize_scan_line(np.ones(4), samples=2, bits=0), ValueError, "bits"),
    (lambda: digitize_scan_line(np.ones(4), samples=2, bits=17), ValueError, "bits"),
    (lambda: alias_frequency(1.0, 0.0), ValueError, "sampling_rate"),
    (lambda: alias_frequency(np.nan, 1.0), ValueError, "frequency"),
    (lambda: downsample(np.ones((3, 3)), 0), ValueError, "factor"),
    (lambda: downsample(np.ones((3, 3)), 2, sigma=-1.0), ValueError, "sigma"),
    (lambda: aliased_energy(np.ones(3), 2), ValueError, "image"),
])
def test_bad_input_names_the_argument(call, error, name):
    with pytest.raises(error, match=name):
        call()


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.int32, np.float32, np.float64])
def test_dtype_grid(dtype):
    profile = (np.arange(10) * 20).astype(dtype)
    positions, values = sample_scan_line(profile, 5)
    assert values.dtype == np.float64 and positions.dtype == np.float64
    assert digitize_scan_line(profile, samples=5, bits=4, value_range=(0, 180)).tolist() == [1, 4, 8, 11, 14]
    image = (np.arange(64).reshape(8, 8) % 5).astype(dtype)
    assert downsample(image, 2).dtype == (np.dtype(dtype) if np.dtype(dtype).kind == "f" else np.float64)
    assert aliased_energy(image, 2) == pytest.approx(aliased_energy(image.astype(float), 2))


@settings(deadline=None, max_examples=25)
@given(st.integers(2, 40), st.integers(1, 6), st.integers(0, 2**32 - 1))
def test_property_energy_in_range_and_grows_with_the_factor(size, factor, seed):
    image = np.random.default_rng(seed).random((size, size + 1))
    low = aliased_energy(image, factor)
    high = aliased_energy(image, factor + 1)
    assert 0.0 <= low <= high <= image.var() * (1 + 1e-9) + 1e-15
