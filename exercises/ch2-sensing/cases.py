"""Hidden cases of the sensing assignment (sections 2.4-2.6).

Only inputs live here; every expected value is computed by the reference in
``solutions.sensor`` and ``solutions.sampling`` at build time. ``rng`` is
seeded per case set by the build. The numeric answers' instances differ from
every one the book, the notes and the visible checks show.
"""
import math

import numpy as np

from autograder.authoring.cases import Call
from solutions.filtering import gaussian_blur
from solutions.sampling import aliased_energy, alias_frequency
from solutions.sensor import expected_electrons, rolling_shutter_skew, sensor_snr

# --- acquisition.ipynb ------------------------------------------------------------------


def integrate_cases(rng):
    return [
        Call("random light, fill factor 0.6", (rng.uniform(0, 50, (12, 18)), 3), {"fill_factor": 0.6}),
        Call("a part-element at the bottom and right is dropped", (rng.uniform(0, 9, (11, 14)), 4)),
        Call("factor 1: every sample is an element", (rng.uniform(0, 1, (5, 7)), 1), {"fill_factor": 0.35}),
        Call("integer photon counts give float64", (rng.integers(0, 200, (8, 10)).astype(np.uint16), 2),
             {"fill_factor": 0.5}, exact_dtype=True),
        Call("one element covers the whole square scene", (rng.uniform(0, 3, (6, 6)), 6), {"fill_factor": 0.9}),
        Call("tall scene, factor 5", (rng.uniform(0, 1, (23, 10)), 5)),
        Call("uint8 counts sum past 255", (np.full((8, 8), 250, dtype=np.uint8), 4)),
    ]


def _slice(rng, size):
    image = rng.uniform(0, 1, (size, size))
    rows, cols = np.mgrid[:size, :size] - size // 2
    image[rows ** 2 + cols ** 2 > (size // 2) ** 2] = 0
    return image


def back_project_cases(rng):
    angles6 = np.linspace(0.0, 180.0, 6, endpoint=False)
    return [
        Call("random sinogram, 6 angles", (rng.uniform(0, 5, (9, 6)), angles6)),
        Call("even number of detectors: centre N // 2", (rng.uniform(0, 5, (8, 4)), np.array([0.0, 30.0, 60.0, 120.0]))),
        Call("one angle only", (rng.uniform(0, 5, (7, 1)), np.array([37.0]))),
        Call("non-zero end detectors: 0 beyond them", (np.ones((5, 3)), np.array([0.0, 45.0, 90.0]))),
        Call("integer sinogram, integer angles", (rng.integers(0, 9, (7, 4)), np.array([0, 45, 90, 135]))),
        Call("angles beyond 180", (rng.uniform(0, 1, (9, 3)), np.array([200.0, 290.0, 350.0]))),
    ]


DRUM = {"circumference_mm": 380.0, "pitch_mm": 0.04, "height_mm": 260.0, "rev_per_s": 32.0}
FLATBED = {"width_in": 8.5, "length_in": 11.7, "dpi": 1200, "line_ms": 1.5}


def acquisition_answers():
    samples = round(DRUM["circumference_mm"] / DRUM["pitch_mm"])
    lines = round(DRUM["height_mm"] / DRUM["pitch_mm"])
    flat_lines = round(FLATBED["length_in"] * FLATBED["dpi"])
    return {"drum_samples_per_line": samples, "drum_seconds": lines / DRUM["rev_per_s"],
            "flatbed_sensors": round(FLATBED["width_in"] * FLATBED["dpi"]),
            "flatbed_seconds": flat_lines * FLATBED["line_ms"] / 1000.0}


# --- camera.ipynb ---------------------------------------------------------------------------


def demosaic_cases(rng):
    return [
        Call("random RGGB mosaic, odd size", (rng.uniform(0, 1, (9, 11)),)),
        Call("BGGR", (rng.uniform(0, 1, (8, 8)),), {"pattern": "BGGR"}),
        Call("GRBG", (rng.uniform(0, 1, (7, 10)),), {"pattern": "GRBG"}),
        Call("GBRG", (rng.uniform(0, 1, (10, 7)),), {"pattern": "GBRG"}),
        Call("uint8 mosaic gives float64", (rng.integers(0, 256, (8, 12)).astype(np.uint8),), exact_dtype=True),
        Call("float32 mosaic stays float32", (rng.uniform(0, 1, (6, 6)).astype(np.float32),), exact_dtype=True,
             rtol=1e-6, atol=1e-6),
        Call("smallest mosaic, 2 x 2", (np.array([[0.9, 0.4], [0.6, 0.1]]),)),
        Call("uint16 raw values", (rng.integers(0, 4096, (6, 9)).astype(np.uint16),), {"pattern": "GBRG"}),
    ]


def grey_world_cases(rng):
    cast = rng.uniform(0.05, 1, (9, 12, 3)) * np.array([1.0, 0.7, 0.45])
    return [
        Call("a blue-poor cast", (cast,)),
        Call("uint8 image gives float64, unclipped", (rng.integers(1, 256, (7, 8, 3)).astype(np.uint8),),
             exact_dtype=True),
        Call("float32 stays float32", (rng.uniform(0.1, 1, (5, 6, 3)).astype(np.float32),), exact_dtype=True,
             rtol=1e-6, atol=1e-6),
        Call("already grey: unchanged", (np.repeat(rng.uniform(0.1, 1, (4, 5, 1)), 3, axis=2),)),
        Call("a single pixel", (np.array([[[0.2, 0.5, 0.8]]]),)),
        Call("values far above 1", (rng.uniform(0, 4000, (6, 4, 3)),)),
    ]


SNR = {"photon_rate": 52000.0, "exposure": 1 / 125, "fill_factor": 0.55, "quantum_efficiency": 0.6,
       "read_noise": 4.0}
ISO = {"photon_rate": 52000.0, "exposure": 1 / 125, "read_noise": 4.0, "adc_noise": 6.0, "push": 4.0}
CHIPS = {"large_mm": 23.5, "large_px": 6000, "small_mm": 6.4, "small_px": 4000}
ROLLING = {"readout_s": 1 / 40, "rows": 2400, "velocity": 1500.0}
BLUR = {"velocity": 720.0, "exposure": 1 / 90}


def camera_answers():
    base = {k: SNR[k] for k in ("photon_rate", "exposure", "fill_factor", "quantum_efficiency")}
    electrons = expected_electrons(SNR["photon_rate"], exposure=SNR["exposure"], fill_factor=SNR["fill_factor"],
                                   quantum_efficiency=SNR["quantum_efficiency"])
    iso_base = sensor_snr(ISO["photon_rate"], exposure=ISO["exposure"], gain=1.0, read_noise=ISO["read_noise"],
                          adc_noise=ISO["adc_noise"])
    iso_pushed = sensor_snr(ISO["photon_rate"], exposure=ISO["exposure"] / ISO["push"], gain=ISO["push"],
                            read_noise=ISO["read_noise"], adc_noise=ISO["adc_noise"])
    large_pitch = CHIPS["large_mm"] / CHIPS["large_px"] * 1000.0
    small_pitch = CHIPS["small_mm"] / CHIPS["small_px"] * 1000.0
    return {"electrons": electrons,
            "snr_shot": sensor_snr(**base),
            "snr_read": sensor_snr(**base, read_noise=SNR["read_noise"]),
            "snr_iso_base": iso_base, "snr_iso_pushed": iso_pushed,
            "pitch_um": large_pitch, "light_ratio": (large_pitch / small_pitch) ** 2}


def shutter_answers():
    line_time = ROLLING["readout_s"] / ROLLING["rows"]
    return {"skew_px": rolling_shutter_skew(velocity=ROLLING["velocity"], line_time=line_time,
                                            rows=ROLLING["rows"]),
            "blur_px": BLUR["velocity"] * BLUR["exposure"], "longest_exposure_s": 1.0 / BLUR["velocity"]}


def motion_kernel_cases(rng):
    return [
        Call("a whole odd length", (3.0,)),
        Call("a fractional length", (2.5,)),
        Call("below one pixel", (0.6,)),
        Call("exactly one pixel", (1.0,)),
        Call("a long odd blur: 7 taps", (7.0,)),
        Call("an integer length", (5,)),
        Call("a random length", (float(rng.uniform(5, 9)),)),
        Call("just over a whole number", (6.2,)),
    ]


def capture_moving_cases(rng):
    scene = rng.uniform(0, 1, (9, 12))
    return [
        Call("rolling, a fractional shift per row", (scene,), {"velocity": 730.0, "line_time": 0.0004}),
        Call("rolling, leftwards past the border", (rng.uniform(0, 1, (7, 6)),),
             {"velocity": -1250.0, "line_time": 0.001}),
        Call("global shutter: the scene itself", (scene,), {"velocity": 730.0, "line_time": 0.0004,
                                                           "shutter": "global"}),
        Call("no readout time: no skew", (scene,), {"velocity": 900.0, "line_time": 0.0}),
        Call("uint8 scene gives float64", (rng.integers(0, 256, (6, 8)).astype(np.uint8),),
             {"velocity": 333.0, "line_time": 0.001}, exact_dtype=True),
        Call("float32 stays float32", (rng.uniform(0, 1, (5, 7)).astype(np.float32),),
             {"velocity": 1500.0, "line_time": 0.0007}, exact_dtype=True, rtol=1e-5, atol=1e-6),
        Call("a shift of more than the width", (rng.uniform(0, 1, (4, 5)),), {"velocity": 4100.0,
                                                                          "line_time": 0.002}),
    ]


def unsharp_cases(rng):
    return [
        Call("random image", (rng.uniform(0, 1, (9, 11)),), {"sigma": 1.3, "amount": 0.8}),
        Call("amount 0: the image itself", (rng.uniform(0, 1, (5, 6)),), {"sigma": 1.0, "amount": 0.0}),
        Call("a wide Gaussian: reflect at the border", (rng.uniform(0, 255, (8, 7)),), {"sigma": 2.5, "amount": 1.0}),
        Call("uint8 image gives float64, unclipped", (rng.integers(0, 256, (7, 9)).astype(np.uint8),),
             {"sigma": 0.9, "amount": 2.0}, exact_dtype=True),
        Call("float32 stays float32", (rng.uniform(0, 1, (6, 6)).astype(np.float32),), {"sigma": 1.0, "amount": 1.2},
             exact_dtype=True, rtol=1e-5, atol=1e-6),
        Call("a constant image is unchanged", (np.full((5, 5), 0.4),), {"sigma": 1.5, "amount": 3.0}),
    ]


# --- sampling.ipynb -------------------------------------------------------------------------


def alias_cases(rng):
    return [
        Call("a number below Nyquist", (12.5, 40.0)),
        Call("exactly the Nyquist frequency", (20.0, 40.0)),
        Call("a whole multiple of the rate looks constant", (120.0, 40.0)),
        Call("negative frequency", (-33.0, 40.0)),
        Call("an array of frequencies", (rng.uniform(0, 300, (3, 4)), 48.0)),
        Call("an integer array", (np.arange(0, 70, 7), 25.0)),
        Call("spatial frequency in cycles per pixel", (0.83, 1.0)),
        Call("integer arguments give a float", (29, 11)),
    ]


def downsample_cases(rng):
    return [
        Call("factor 3, no prefilter, odd size", (rng.uniform(0, 1, (13, 17)), 3)),
        Call("factor 2 with the prefilter", (rng.uniform(0, 1, (12, 15)), 2), {"sigma": 1.0}),
        Call("factor 4 with a wide prefilter: reflect at the border", (rng.uniform(0, 255, (16, 16)), 4),
             {"sigma": 2.0}),
        Call("uint8 gives float64", (rng.integers(0, 256, (9, 9)).astype(np.uint8), 2), exact_dtype=True),
        Call("uint8 with the prefilter: no wrap-around", (rng.integers(0, 256, (10, 8)).astype(np.uint8), 2),
             {"sigma": 0.8}, exact_dtype=True),
        Call("float32 stays float32", (rng.uniform(0, 1, (8, 10)).astype(np.float32), 2), {"sigma": 1.0},
             exact_dtype=True, rtol=1e-5, atol=1e-6),
        Call("factor 1 with sigma: just the blur", (rng.uniform(0, 1, (6, 7)), 1), {"sigma": 0.7}),
        Call("factor larger than the image", (rng.uniform(0, 1, (3, 5)), 8)),
    ]


def aliased_energy_cases(rng):
    return [
        Call("random image, odd sizes, factor 2", (rng.uniform(0, 1, (9, 11)), 2)),
        Call("even sizes: the Nyquist row and column count once", (rng.uniform(0, 1, (8, 10)), 2)),
        Call("factor 3 on a 12 x 12: bins at exactly 1/6 are kept", (rng.uniform(0, 1, (12, 12)), 3)),
        Call("factor 1: nothing folds", (rng.uniform(0, 1, (6, 7)), 1)),
        Call("a constant image: no detail at all", (np.full((5, 6), 0.7), 4)),
        Call("uint8 counts", (rng.integers(0, 256, (10, 6)).astype(np.uint8), 2)),
        Call("a grating between the limits", (np.tile(np.cos(2 * np.pi * 0.2 * np.arange(20)), (4, 1)), 2)),
        Call("a large factor", (rng.uniform(0, 1, (7, 16)), 5)),
    ]


QUANT = {"bits": 14, "step_bits": 7, "precision": 0.0004}
ALIAS = {"wheel_hz": 26.0, "frame_rate": 24.0, "grating": 0.29, "factor": 3, "detail": 0.09}


def quantiser_answers():
    bits_needed = next(b for b in range(1, 40) if 1.0 / (2 ** b - 1) <= QUANT["precision"])
    step = 1.0 / (2 ** QUANT["step_bits"] - 1)
    return {"levels": 2 ** QUANT["bits"], "step": step, "max_error": step / 2, "bits_needed": bits_needed}


def aliasing_answers():
    # Keeping every k-th pixel samples at 1/k per pixel: the alias of f at that rate.
    alias = alias_frequency(ALIAS["grating"], 1.0 / ALIAS["factor"])
    return {"wheel_alias_hz": alias_frequency(ALIAS["wheel_hz"], ALIAS["frame_rate"]),
            "moire_period_px": 1.0 / alias,
            "largest_factor": math.floor(1.0 / (2 * ALIAS["detail"]))}


MOIRE = {"rows": 20, "cols": 250, "frequency": 0.36, "amplitude": 0.3, "factor": 2, "sigma": 0.8}


def moire_energy_answers():
    x = np.arange(MOIRE["cols"])
    grating = np.tile(0.5 + MOIRE["amplitude"] * np.cos(2 * np.pi * MOIRE["frequency"] * x), (MOIRE["rows"], 1))
    filtered = gaussian_blur(grating, MOIRE["sigma"], mode="wrap")
    return {"aliased_unfiltered": aliased_energy(grating, MOIRE["factor"]),
            "aliased_filtered": aliased_energy(filtered, MOIRE["factor"])}
