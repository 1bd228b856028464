"""solutions.sensor: the notes' statements, oracles with stated tolerances, hypothesis, the dtype grid.

Oracles and their tolerances:

* ``skimage.transform.radon(circle=True)`` rotates with the same bilinear
  interpolation (its ``warp`` with zero padding, as ``map_coordinates``'
  ``'grid-constant'``), so the projections agree to float64 rounding of sums
  of about 30 terms: ``atol=1e-12``.
* ``skimage.transform.iradon(filter_name=None)`` is the unfiltered
  back-projection times pi / 2, zeroed outside the inscribed circle; for an
  odd size its detector grid is ours, so the agreement is to rounding. (For
  an even size it pads the sinogram and shifts the centre by one detector.)
* ``cv2.cvtColor(COLOR_BayerBG2RGB)`` is OpenCV's bilinear demosaicing of our
  RGGB layout (OpenCV names a pattern by the second row's second and third
  pixels: checked below). It rounds to uint8, so inside the 1-pixel border the
  two differ by at most 0.5; at the border OpenCV extends differently.
* ``skimage.measure.block_reduce(np.sum)`` sums blocks exactly as we do (the
  same float64 additions up to order): ``rtol=1e-12``.
* The shot-noise SNR is checked against a seeded Monte-Carlo draw of 250 000
  pixels: the sample SNR's relative standard error is below 0.3 %, so 2 %
  leaves a wide margin while still catching a missing noise term (>= 10 %).
"""
import math

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy import ndimage
from skimage import data, measure
from skimage.transform import iradon, radon

from solutions import sensor
from solutions.filtering import gaussian_blur
from solutions.point_ops import gamma_correct
from solutions.sensor import (back_project, bayer_mosaic, capture_moving_scene, ct_projections, demosaic_bilinear,
                              drum_scan, expected_electrons, grey_world_gains, integrate_pixels, isp_pipeline,
                              line_scan, motion_blur, motion_blur_kernel, rolling_shutter_skew, sensor_snr,
                              simulate_exposure, unsharp_mask, white_balance_grey_world)

DTYPES = [np.uint8, np.uint16, np.int32, np.float32, np.float64]


def _disc_slice(size, seed=0):
    rng = np.random.default_rng(seed)
    image = rng.random((size, size))
    rows, cols = np.mgrid[:size, :size] - size // 2
    image[rows ** 2 + cols ** 2 > (size // 2) ** 2] = 0
    return image


# --- 2.4 acquisition -------------------------------------------------------------------

def test_drum_scan_reads_cell_centres_in_raster_order():
    scene = np.arange(24.0).reshape(4, 6)
    # Cells of 2 x 3 samples: the centre (0.5, 1) of the first is the mean of scene[0:2, 1].
    assert drum_scan(scene, lines=2, samples_per_line=2).tolist() == [[4.0, 7.0], [16.0, 19.0]]
    # One reading per cell of the same size returns the scene itself.
    assert np.array_equal(drum_scan(scene, lines=4, samples_per_line=6), scene)


def test_drum_scan_wraps_round_the_drum_and_the_helix_slopes():
    scene = np.zeros((8, 8))
    scene[:, 7] = 1.0
    # 16 samples round a drum of 8 columns: sample 15 sits at column 7.25, between columns 7 and 0.
    out = drum_scan(scene, lines=8, samples_per_line=16)
    assert out[0, 15] == pytest.approx(0.75) and out[0, 0] == pytest.approx(0.25)
    ramp = np.tile(np.arange(8.0)[:, None], (1, 8))
    helix = drum_scan(ramp, lines=4, samples_per_line=4, helical=True)
    # Row 0 starts at scene row 0.5 and climbs a quarter of the 2-row line pitch per sample.
    assert helix[0].tolist() == [0.5, 1.0, 1.5, 2.0]
    assert drum_scan(ramp, lines=4, samples_per_line=4)[0].tolist() == [0.5] * 4


def test_line_scan_and_array_agree_and_conserve_light():
    scene = data.camera()[:64, :96].astype(float)
    strip = line_scan(scene, sensors=24, lines=16)
    array = integrate_pixels(scene, 4)
    assert np.allclose(strip, array, rtol=1e-12)
    assert strip.sum() == pytest.approx(scene.sum(), rel=1e-12)
    assert np.allclose(array, measure.block_reduce(scene, (4, 4), np.sum), rtol=1e-12)


def test_fill_factor_scales_the_light_collected():
    scene = np.random.default_rng(3).random((12, 18))
    assert np.allclose(integrate_pixels(scene, 3, fill_factor=0.4), 0.4 * integrate_pixels(scene, 3))
    # A part-element at the edge is dropped: 13 x 19 samples give the same 4 x 6 elements.
    assert integrate_pixels(np.ones((13, 19)), 3).shape == (4, 6)


def test_notes_sensor_array_of_4000_by_4000():
    # 2.4.3: a CCD array can have 4000 x 4000 elements; a scene of 4 samples per element integrates to
    # 16 samples' light each.
    out = integrate_pixels(np.ones((4000 * 4, 4)), 4)
    assert out.shape == (4000, 1) and out.max() == 16.0


@pytest.mark.parametrize("size", [31, 33])
def test_ct_projections_equal_skimage_radon(size):
    image = _disc_slice(size)
    angles = np.linspace(0.0, 180.0, 24, endpoint=False)
    assert np.allclose(ct_projections(image, angles), radon(image, angles, circle=True), rtol=0, atol=1e-12)


def test_back_projection_is_iradon_without_filter_over_pi_halves():
    size = 31
    image = _disc_slice(size, seed=1)
    angles = np.linspace(0.0, 180.0, 30, endpoint=False)
    ours = back_project(ct_projections(image, angles), angles) * np.pi / 2
    theirs = iradon(radon(image, angles, circle=True), angles, filter_name=None, circle=True)
    rows, cols = np.mgrid[:size, :size] - size // 2
    inside = rows ** 2 + cols ** 2 <= (size // 2) ** 2
    assert np.allclose(ours[inside], theirs[inside], rtol=0, atol=1e-10)


def test_back_projection_of_a_point_peaks_there_and_falls_as_one_over_distance():
    size = 41
    image = np.zeros((size, size))
    image[14, 26] = 1.0
    angles = np.arange(0.0, 180.0, 1.0)
    out = back_project(ct_projections(image, angles), angles)
    assert np.unravel_index(out.argmax(), out.shape) == (14, 26)
    # 1/r blur: at 4 and 8 pixels away the mean over a ring roughly halves.
    rows, cols = np.mgrid[:size, :size]
    r = np.hypot(rows - 14, cols - 26)
    ring = [out[np.abs(r - d) < 0.5].mean() for d in (4, 8)]
    assert ring[1] / ring[0] == pytest.approx(0.5, rel=0.1)


def test_projection_conserves_mass_at_every_angle():
    image = _disc_slice(25, seed=2)
    sinogram = ct_projections(image, [0.0, 17.0, 45.0, 90.0, 133.0])
    assert np.allclose(sinogram[:, [0, 3]].sum(axis=0), image.sum(), rtol=1e-12)  # no resampling at 0 and 90
    # Bilinear resampling of a rough image is not mass-preserving: within 1 % at the other angles.
    assert np.allclose(sinogram.sum(axis=0), image.sum(), rtol=1e-2)


# --- 2.5.1 Bayer and the ISP ---------------------------------------------------------

def test_opencv_names_the_rggb_layout_bayer_bg():
    # A flat colour (R, G, B) = (200, 100, 50) behind our RGGB filter.
    rgb = np.zeros((6, 6, 3), np.uint8)
    rgb[...] = (200, 100, 50)
    mosaic = bayer_mosaic(rgb)
    assert mosaic[0, 0] == 200 and mosaic[0, 1] == 100 and mosaic[1, 1] == 50
    assert cv2.cvtColor(mosaic, cv2.COLOR_BayerBG2RGB)[2, 2].tolist() == [200, 100, 50]
    assert cv2.cvtColor(mosaic, cv2.COLOR_BayerRG2RGB)[2, 2].tolist() == [50, 100, 200]  # red and blue swap
    assert cv2.COLOR_BayerRGGB2RGB == cv2.COLOR_BayerBG2RGB                          # the newer alias


@pytest.mark.parametrize("pattern, code", [("RGGB", cv2.COLOR_BayerBG2RGB), ("BGGR", cv2.COLOR_BayerRG2RGB),
                                           ("GRBG", cv2.COLOR_BayerGB2RGB), ("GBRG", cv2.COLOR_BayerGR2RGB)])
def test_bilinear_demosaic_equals_opencv_inside_the_border(pattern, code):
    rgb = data.astronaut()[100:140, 180:226]
    mosaic = bayer_mosaic(rgb, pattern=pattern)
    ours = demosaic_bilinear(mosaic, pattern=pattern)
    theirs = cv2.cvtColor(mosaic, code).astype(np.float64)
    assert np.abs(ours - theirs)[1:-1, 1:-1].max() <= 0.5


def test_demosaic_keeps_samples_and_a_flat_colour_everywhere_border_included():
    rgb = np.empty((7, 9, 3))
    rgb[...] = (0.8, 0.5, 0.2)
    for pattern in sensor.PATTERNS:
        out = demosaic_bilinear(bayer_mosaic(rgb, pattern=pattern), pattern=pattern)
        assert np.allclose(out, rgb, rtol=0, atol=1e-15)
    mosaic = np.random.default_rng(0).random((8, 10))
    out = demosaic_bilinear(mosaic)
    assert np.array_equal(out[0::2, 0::2, 0], mosaic[0::2, 0::2])
    assert np.array_equal(out[1::2, 1::2, 2], mosaic[1::2, 1::2])
    # A missing green is the mean of its four direct neighbours; a red at a blue site, of four diagonals.
    assert out[3, 3, 1] == pytest.approx((mosaic[2, 3] + mosaic[4, 3] + mosaic[3, 2] + mosaic[3, 4]) / 4)
    assert out[3, 3, 0] == pytest.approx((mosaic[2, 2] + mosaic[2, 4] + mosaic[4, 2] + mosaic[4, 4]) / 4)
    # At the border 'mirror' doubles the inner neighbour: green at (0, 0) is the mean of (0, 1) and (1, 0).
    assert out[0, 0, 1] == pytest.approx((mosaic[0, 1] + mosaic[1, 0]) / 2)


def test_demosaic_a_horizontal_ramp_is_exact_in_the_interior():
    # Bilinear interpolation reproduces a linear function wherever it averages symmetric neighbours.
    ramp = np.tile(np.arange(10.0), (8, 1))
    rgb = np.stack([ramp, 2 * ramp, 3 * ramp], axis=-1)
    out = demosaic_bilinear(bayer_mosaic(rgb))
    assert np.allclose(out[1:-1, 1:-1], rgb[1:-1, 1:-1])


def test_grey_world_equalises_channel_means_and_removes_a_cast():
    scene = data.astronaut()[::4, ::4] / 255.0
    cast = scene * np.array([1.0, 0.8, 0.5])
    balanced = white_balance_grey_world(cast)
    means = balanced.reshape(-1, 3).mean(axis=0)
    assert np.allclose(means, means.mean(), rtol=1e-12)
    gains = grey_world_gains(cast)
    assert np.allclose(gains, cast.reshape(-1, 3).mean(axis=0).mean() / cast.reshape(-1, 3).mean(axis=0))
    # Balancing the cast image or the original gives the same picture up to one common factor.
    reference = white_balance_grey_world(scene)
    assert np.allclose(balanced, reference * (balanced.sum() / reference.sum()), rtol=1e-12, atol=1e-15)
    with pytest.raises(ValueError, match="channel"):
        grey_world_gains(np.zeros((2, 2, 3)))


def test_unsharp_mask_against_scipy_and_a_zero_amount():
    image = data.camera()[:30, :40].astype(float)
    expected = image + 1.5 * (image - ndimage.gaussian_filter(image, 1.2, mode="reflect"))
    assert np.allclose(unsharp_mask(image, sigma=1.2, amount=1.5), expected, rtol=0, atol=1e-9)
    assert np.array_equal(unsharp_mask(image, sigma=2.0, amount=0.0), image)


def test_isp_pipeline_is_the_steps_in_order():
    rgb = data.astronaut()[200:232, 200:240] / 255.0
    raw = bayer_mosaic(rgb * np.array([0.9, 1.0, 0.6]))
    out = isp_pipeline(raw, denoise_sigma=0.8, sharpen=0.5, gamma=2.2)
    steps = demosaic_bilinear(raw)
    steps = np.stack([gaussian_blur(steps[..., c], 0.8, mode="reflect") for c in range(3)], axis=-1)
    steps = np.stack([unsharp_mask(steps[..., c], sigma=1.0, amount=0.5) for c in range(3)], axis=-1)
    steps = gamma_correct(np.clip(white_balance_grey_world(steps), 0, 1), gamma=2.2)
    assert np.allclose(out, steps, rtol=0, atol=1e-15)
    assert out.min() >= 0 and out.max() <= 1 and out.dtype == np.float64


# --- 2.5.2 readout ---------------------------------------------------------------------

def test_rolling_shutter_slants_a_vertical_bar_by_the_predicted_skew():
    scene = np.zeros((50, 120))
    scene[:, 20:24] = 1.0
    velocity, line_time = 3000.0, 2e-4          # 0.6 px per row
    rolling = capture_moving_scene(scene, velocity=velocity, line_time=line_time)
    global_ = capture_moving_scene(scene, velocity=velocity, line_time=line_time, shutter="global")
    assert np.array_equal(global_, scene)
    centre = lambda row: (row * np.arange(row.size)).sum() / row.sum()  # noqa: E731
    measured = centre(rolling[-1]) - centre(rolling[0])
    assert measured == pytest.approx(rolling_shutter_skew(velocity=velocity, line_time=line_time, rows=50),
                                     rel=1e-9)
    assert rolling_shutter_skew(velocity=velocity, line_time=line_time, rows=50) == pytest.approx(29.4)


def test_rolling_shutter_matches_scipy_shift_row_by_row():
    scene = np.random.default_rng(5).random((6, 15))
    out = capture_moving_scene(scene, velocity=-2.5, line_time=0.3)
    for r in range(6):
        expected = ndimage.shift(scene[r], -2.5 * 0.3 * r, order=1, mode="grid-wrap")
        assert np.allclose(out[r], expected, rtol=0, atol=1e-12)


# --- 2.5.3 the key factors ---------------------------------------------------------------

def test_motion_blur_kernel_fractional_ends():
    assert motion_blur_kernel(0.0).tolist() == [1.0]
    assert motion_blur_kernel(3.0).tolist() == pytest.approx([1 / 3] * 3)
    assert motion_blur_kernel(2.0).tolist() == [0.25, 0.5, 0.25]
    k = motion_blur_kernel(4.4)
    assert k.sum() == pytest.approx(1.0) and k.size == 5 and k[0] == pytest.approx(0.7 / 4.4)


def test_motion_blur_grows_with_the_shutter_time_and_matches_scipy():
    image = data.camera()[100:120, 100:160].astype(float)
    weights = motion_blur_kernel(200.0 * (1 / 50))
    expected = ndimage.correlate1d(image, weights, axis=1, mode="nearest")
    assert np.allclose(motion_blur(image, speed=200.0, exposure=1 / 50), expected, rtol=0, atol=1e-9)
    edge = np.zeros((1, 40))
    edge[0, 20:] = 1.0
    widths = [np.count_nonzero((motion_blur(edge, speed=400.0, exposure=t) > 0.01)
                               & (motion_blur(edge, speed=400.0, exposure=t) < 0.99)) for t in (1 / 1000, 1 / 100)]
    assert widths[0] == 0 and widths[1] == 4  # 0.4 px is below a pixel; 4 px smears the edge over 4 pixels


def test_shot_noise_snr_closed_forms():
    # Shot-noise limited: SNR = sqrt(S).
    assert sensor_snr(40000.0, exposure=0.01) == pytest.approx(20.0)
    # Four times the light doubles it; a quarter of the fill factor halves it.
    assert sensor_snr(160000.0, exposure=0.01) == pytest.approx(40.0)
    assert sensor_snr(40000.0, exposure=0.01, fill_factor=0.25) == pytest.approx(10.0)
    # Gain does nothing against noise that comes before it...
    assert sensor_snr(4e4, exposure=0.01, read_noise=3.0, gain=8.0) == pytest.approx(
        sensor_snr(4e4, exposure=0.01, read_noise=3.0, gain=1.0))
    # ...and helps against noise added after it.
    low, high = (sensor_snr(4e4, exposure=0.01, adc_noise=10.0, gain=g) for g in (1.0, 8.0))
    assert low == pytest.approx(400 / math.sqrt(400 + 100)) and high > low
    assert sensor_snr(0.0, exposure=1.0, read_noise=2.0) == 0.0
    assert sensor_snr(0.0, exposure=1.0) == math.inf
    assert expected_electrons(np.array([1e3, 2e3]), exposure=0.5, quantum_efficiency=0.6).tolist() == [300.0,
                                                                                                         600.0]


def test_iso_trade_short_exposure_and_gain_loses_snr():
    # Same brightness (G * S constant): a quarter of the exposure at four times the gain.
    base = sensor_snr(2e4, exposure=0.01, gain=1.0, read_noise=4.0, adc_noise=2.0)
    pushed = sensor_snr(2e4, exposure=0.0025, gain=4.0, read_noise=4.0, adc_noise=2.0)
    assert pushed < base / 1.8


@pytest.mark.parametrize("kwargs", [{}, {"read_noise": 6.0}, {"gain": 3.0, "adc_noise": 20.0},
                                    {"dark_current": 800.0, "fill_factor": 0.6, "quantum_efficiency": 0.5}])
def test_monte_carlo_agrees_with_the_snr_formula(kwargs):
    rng = np.random.default_rng(11)
    values = simulate_exposure(np.full((500, 500), 9000.0), exposure=0.01, rng=rng, **kwargs)
    measured = values.mean() / values.std()
    assert measured == pytest.approx(sensor_snr(9000.0, exposure=0.01, **kwargs), rel=0.02)


# --- validation and dtypes ------------------------------------------------------------------

@pytest.mark.parametrize("call, error, name", [
    (lambda: integrate_pixels(np.ones((4, 4)), 2, fill_factor=1.5), ValueError, "fill_factor"),
    (lambda: integrate_pixels(-np.ones((4, 4)), 2), ValueError, "irradiance"),
    (lambda: integrate_pixels(np.ones((4, 4)), 5), ValueError, "factor"),
    (lambda: line_scan(np.ones((4, 6)), sensors=4, lines=2), ValueError, "sensors"),
    (lambda: drum_scan(np.ones((4, 4)), lines=0, samples_per_line=2), ValueError, "lines"),
    (lambda: ct_projections(np.ones((4, 5)), [0.0]), ValueError, "square"),
    (lambda: back_project(np.ones((5, 3)), [0.0, 1.0]), ValueError, "angles"),
    (lambda: bayer_mosaic(np.ones((4, 4)), pattern="RGGB"), ValueError, "rgb"),
    (lambda: bayer_mosaic(np.ones((4, 4, 3)), pattern="RGBG"), ValueError, "pattern"),
    (lambda: demosaic_bilinear(np.ones((1, 4))), ValueError, "mosaic"),
    (lambda: capture_moving_scene(np.ones((3, 3)), velocity=1.0, line_time=0.1, shutter="leaf"), ValueError,
     "shutter"),
    (lambda: rolling_shutter_skew(velocity=1.0, line_time=-1.0, rows=3), ValueError, "line_time"),
    (lambda: motion_blur(np.ones((3, 3)), speed=np.nan, exposure=1.0), ValueError, "speed"),
    (lambda: sensor_snr(1.0, exposure=1.0, gain=0.0), ValueError, "gain"),
    (lambda: sensor_snr(-1.0, exposure=1.0), ValueError, "photon_rate"),
    (lambda: expected_electrons(1.0, exposure=1.0, quantum_efficiency=2.0), ValueError, "quantum_efficiency"),
    (lambda: simulate_exposure(1.0, exposure=1.0, rng=0), TypeError, "rng"),
])
def test_bad_input_names_the_argument(call, error, name):
    with pytest.raises(error, match=name):
        call()


@pytest.mark.parametrize("dtype", DTYPES)
def test_dtype_grid(dtype):
    float_out = np.dtype(dtype) if np.dtype(dtype).kind == "f" else np.dtype(np.float64)
    image = (np.arange(48).reshape(6, 8) % 7).astype(dtype)
    rgb = np.stack([image, image, image], axis=-1)
    assert bayer_mosaic(rgb).dtype == dtype
    assert demosaic_bilinear(image).dtype == float_out
    assert white_balance_grey_world(rgb + 1).dtype == float_out
    assert capture_moving_scene(image, velocity=1.0, line_time=0.5).dtype == float_out
    assert motion_blur(image, speed=1.0, exposure=2.0).dtype == float_out
    assert drum_scan(image, lines=3, samples_per_line=4).dtype == float_out
    assert integrate_pixels(image, 2).dtype == np.float64
    assert ct_projections(image[:6, :6], [0.0, 45.0]).dtype == np.float64
    assert unsharp_mask(image, sigma=1.0, amount=1.0).dtype == float_out
    # Integer images are computed in float64: no wrap-around.
    assert np.allclose(demosaic_bilinear(image), demosaic_bilinear(image.astype(np.float64)), rtol=1e-6)


# --- properties -------------------------------------------------------------------------------

small_images = arrays(np.float64, st.tuples(st.integers(2, 9), st.integers(2, 9)),
                      elements=st.floats(0, 1e3, allow_nan=False))


@settings(deadline=None, max_examples=30)
@given(small_images, st.sampled_from(sensor.PATTERNS))
def test_property_demosaic_keeps_every_measured_sample(mosaic, pattern):
    out = demosaic_bilinear(mosaic, pattern=pattern)
    masks = sensor._channel_masks(mosaic.shape, pattern)
    for channel in range(3):
        assert np.array_equal(out[..., channel][masks[channel]], mosaic[masks[channel]])
    assert out.min() >= mosaic.min() - 1e-9 and out.max() <= mosaic.max() + 1e-9  # means stay in range


@settings(deadline=None, max_examples=30)
@given(small_images, st.integers(1, 3), st.floats(0.05, 1.0))
def test_property_integration_conserves_light_on_whole_elements(scene, factor, fill):
    factor = min(factor, *scene.shape)
    rows, cols = (n // factor * factor for n in scene.shape)
    out = integrate_pixels(scene, factor, fill_factor=fill)
    assert out.sum() == pytest.approx(fill * scene[:rows, :cols].sum(), rel=1e-9, abs=1e-9)


@settings(deadline=None, max_examples=20)
@given(st.floats(1.0, 1e6), st.floats(1e-4, 1.0), st.floats(0.1, 16.0), st.floats(0, 20), st.floats(0, 20))
def test_property_snr_never_beats_the_shot_noise_limit_and_grows_with_exposure(rate, t, gain, read, adc):
    kwargs = {"gain": gain, "read_noise": read, "adc_noise": adc}
    snr = sensor_snr(rate, exposure=t, **kwargs)
    assert snr <= math.sqrt(rate * t) * (1 + 1e-12)
    assert sensor_snr(rate, exposure=2 * t, **kwargs) >= snr


@settings(deadline=None, max_examples=20)
@given(st.floats(-50, 50), st.floats(0, 0.2))
def test_property_global_shutter_ignores_motion_and_rolling_skew_is_linear(velocity, line_time):
    scene = np.random.default_rng(0).random((5, 12))
    assert np.array_equal(capture_moving_scene(scene, velocity=velocity, line_time=line_time,
                                               shutter="global"), scene)
    assert rolling_shutter_skew(velocity=velocity, line_time=line_time, rows=11) == pytest.approx(
        10 * rolling_shutter_skew(velocity=velocity, line_time=line_time, rows=2), abs=1e-12)
