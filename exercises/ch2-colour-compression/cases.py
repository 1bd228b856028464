"""Hidden cases of the colour-and-compression assignment (sections 2.7-2.8.1).

Only inputs live here; every expected value is computed by the reference in
``solutions.color``, ``solutions.compression`` and ``solutions.metrics`` at
build time. ``rng`` is seeded per case set by the build. The numeric answers'
instances differ from every one the book, the notes and the visible checks show.
"""
import numpy as np

from autograder.authoring.cases import Call
from solutions.color import hsi_to_rgb, mix_additive, mix_subtractive, trichromatic_coefficients
from solutions._rounding import round_half_up
from solutions.compression import (dct2, dequantize_coefficients, energy_compaction, idct2, quality_table,
                                   quantize_coefficients, subsample_420)
from solutions.metrics import mse, psnr, rmse


# --- colour_models.ipynb -------------------------------------------------------------------

def rgb_to_hsi_cases(rng):
    primaries = np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [0, 1, 1], [1, 0, 1]])
    return [
        Call("random float64 colours", (rng.uniform(0, 1, (7, 9, 3)),), rtol=1e-7, atol=1e-7),
        Call("uint8 image: fractions of 255", (rng.integers(0, 256, (6, 5, 3)).astype(np.uint8),),
             exact_dtype=True, atol=1e-7),
        Call("blue above green: 360 - theta", (np.column_stack([rng.uniform(0, 1, 12), rng.uniform(0, 0.4, 12),
                                                                 rng.uniform(0.5, 1, 12)]),), atol=1e-7),
        Call("primaries and secondaries", (primaries,), atol=1e-7),
        Call("greys and black: no hue", (np.array([[0.0, 0, 0], [0.3, 0.3, 0.3], [1, 1, 1]]),)),
        Call("float32 image stays float32", (rng.uniform(0, 1, (4, 4, 3)).astype(np.float32),),
             exact_dtype=True, rtol=1e-5, atol=1e-3),
        Call("uint16 pixels", (rng.integers(0, 65536, (3, 3)).astype(np.uint16)[..., np.newaxis].repeat(3, -1)
                               * np.array([1, 0, 1], dtype=np.uint16),), atol=1e-7),
        Call("a single pixel, 1-D", (np.array([0.9, 0.2, 0.4]),), atol=1e-7),
    ]


def cmy_to_cmyk_cases(rng):
    return [
        Call("random CMY", (rng.uniform(0, 1, (5, 6, 3)),)),
        Call("pure black and white paper", (np.array([[1.0, 1.0, 1.0], [0.0, 0.0, 0.0], [0.97, 0.97, 0.97]]),)),
        Call("uint8 amounts: fractions of 255", (rng.integers(0, 256, (4, 3)).astype(np.uint8),), exact_dtype=True),
        Call("one ink at zero already", (np.array([[0.0, 0.4, 0.9], [0.3, 0.0, 0.0]]),)),
        Call("float32 stays float32", (rng.uniform(0, 1, (3, 3)).astype(np.float32),),
             exact_dtype=True, rtol=1e-5, atol=1e-6),
        Call("nearly black", (np.array([[0.99, 0.999, 0.995]]),), rtol=1e-6, atol=1e-9),
    ]


LIGHTS = [[0.55, 0.35, 0.0], [0.6, 0.15, 0.65]]
INKS = [[0.15, 0.85, 0.05], [0.1, 0.35, 0.75]]
TRISTIMULUS = [0.31, 0.44, 0.17]
HSI_GIVEN = [205.0, 0.3, 0.55]


def colour_answers():
    return {"projected": mix_additive(LIGHTS).tolist(), "printed": mix_subtractive(INKS).tolist(),
            "chromaticity": trichromatic_coefficients(TRISTIMULUS).tolist(),
            "rgb_from_hsi": hsi_to_rgb(HSI_GIVEN).tolist()}


# --- jpeg_steps.ipynb ----------------------------------------------------------------------

def rgb_to_ycbcr_cases(rng):
    return [
        Call("uint8 image", (rng.integers(0, 256, (6, 7, 3)).astype(np.uint8),), exact_dtype=True),
        Call("float64 image in 0..255", (rng.uniform(0, 255, (5, 5, 3)),)),
        Call("saturated colours", (np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0]], np.uint8),)),
        Call("float32 stays float32", (rng.uniform(0, 255, (4, 3, 3)).astype(np.float32),),
             exact_dtype=True, rtol=1e-6, atol=1e-3),
        Call("int16 pixels", (rng.integers(0, 256, (3, 3)).astype(np.int16)[..., np.newaxis].repeat(3, -1),)),
        Call("one pixel", (np.array([12.0, 250.0, 99.0]),)),
    ]


def subsample_420_cases(rng):
    return [
        Call("odd rows and columns", (rng.uniform(0, 255, (7, 9)),)),
        Call("odd rows, even columns", (rng.integers(0, 256, (5, 6)).astype(np.uint8),), exact_dtype=True),
        Call("even size", (rng.uniform(0, 255, (8, 10)),)),
        Call("one row", (rng.uniform(0, 255, (1, 5)),)),
        Call("1 x 1", (np.array([[42.0]]),)),
        Call("float32 stays float32", (rng.uniform(0, 255, (6, 3)).astype(np.float32),),
             exact_dtype=True, rtol=1e-6, atol=1e-4),
    ]


def dct2_cases(rng):
    return [
        Call("one 8 x 8 block", (rng.uniform(-128, 127, (8, 8)),), atol=1e-7),
        Call("a stack of blocks", (rng.uniform(-128, 127, (3, 8, 8)),), atol=1e-7),
        Call("integer block gives float64", (rng.integers(-128, 128, (8, 8)),), exact_dtype=True, atol=1e-7),
        Call("4 x 4 blocks", (rng.uniform(-50, 50, (2, 4, 4)),), atol=1e-7),
        Call("a vertical ramp (rows vary)", (np.repeat(np.arange(8.0)[:, np.newaxis] * 9 - 30, 8, axis=1),),
             atol=1e-7),
        Call("float32 stays float32", (rng.uniform(-128, 127, (8, 8)).astype(np.float32),),
             exact_dtype=True, rtol=1e-5, atol=1e-3),
        Call("16 x 16 block", (rng.uniform(-1, 1, (16, 16)),), atol=1e-9),
    ]


def quality_table_cases(rng):
    luminance = [Call(f"quality {q}", (q,)) for q in (1, 7, 10, 33, 49, 50, 51, 64, 90, 99, 100)]
    return luminance + [Call(f"chrominance, quality {q}", (q,), {"table": "chrominance"}) for q in (3, 35, 75, 100)]


IMAGE_ROWS, IMAGE_COLS = 2001, 2999
BLOCK = (np.add.outer(np.arange(8.0) * 3, np.arange(8.0) * 11) + 61).round()
BLOCK_QUALITY = 60


def jpeg_answers():
    coefficients = dct2(BLOCK - 128)
    table = quality_table(BLOCK_QUALITY)
    levels = quantize_coefficients(coefficients, table)
    decoded = np.clip(round_half_up(idct2(dequantize_coefficients(levels, table)) + 128), 0, 255)
    chroma = subsample_420(np.zeros((IMAGE_ROWS, IMAGE_COLS))).size
    return {"samples_444": 3 * IMAGE_ROWS * IMAGE_COLS, "samples_420": IMAGE_ROWS * IMAGE_COLS + 2 * chroma,
            "dc": float(coefficients[0, 0]), "energy_first_3": energy_compaction(coefficients, 3),
            "nonzero_levels": int(np.count_nonzero(levels)), "decoded_corner": int(decoded[0, 0])}


# --- quality.ipynb -------------------------------------------------------------------------

def psnr_cases(rng):
    base = rng.integers(0, 256, (10, 12)).astype(np.uint8)
    noisy = np.clip(base.astype(int) + rng.integers(-9, 10, base.shape), 0, 255).astype(np.uint8)
    floats = rng.uniform(0, 1, (8, 8))
    signed = rng.uniform(-1, 1, (6, 9))
    int8 = rng.integers(-100, 100, (5, 5)).astype(np.int8)
    int16 = rng.integers(0, 3000, (6, 6)).astype(np.int16)
    colour = rng.integers(0, 256, (5, 6, 3)).astype(np.uint8)
    return [
        Call("uint8, test above and below", (base, noisy)),
        Call("float in [0, 1]: peak 1", (floats, np.clip(floats + rng.normal(0, 0.02, floats.shape), 0, 1))),
        Call("float with negatives: peak 2", (signed, signed + rng.normal(0, 0.05, signed.shape))),
        Call("int8 with negatives: peak 255", (int8, (int8 + np.int8(3)).astype(np.int8))),
        Call("int16, no negatives: peak 32767", (int16, (int16 + rng.integers(-40, 40, int16.shape)).astype(np.int16))),
        Call("uint16", (rng.integers(0, 65536, (4, 7)).astype(np.uint16), rng.integers(0, 65536, (4, 7)).astype(np.uint16))),
        Call("colour uint8", (colour, np.roll(colour, 1, axis=1))),
        Call("data_range given", (floats * 4, floats * 4 + 0.1), {"data_range": 4.0}),
        Call("identical images: inf", (base, base.copy())),
        Call("1-D signals", (np.array([0.1, 0.5, 0.9]), np.array([0.2, 0.5, 0.7]))),
    ]


TRUE_3X3 = np.array([[12, 200, 37], [90, 255, 4], [61, 61, 130]], dtype=np.uint8)
TEST_3X3 = np.array([[15, 196, 37], [86, 250, 9], [61, 66, 128]], dtype=np.uint8)
GIVEN_PSNR_DB = 33.7


def hand_answers():
    return {"mse_3x3": mse(TRUE_3X3, TEST_3X3), "rms_3x3": rmse(TRUE_3X3, TEST_3X3),
            "psnr_3x3": psnr(TRUE_3X3, TEST_3X3)}


def backwards_answers():
    return {"rms_from_psnr": 255.0 / 10 ** (GIVEN_PSNR_DB / 20),
            "psnr_16bit": psnr(TRUE_3X3.astype(np.uint16), TEST_3X3.astype(np.uint16))}
