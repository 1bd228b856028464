"""Hidden cases of the quantisation / point-operation / histogram / cost assignment.

Only inputs live here; every expected value is computed by the reference in
``solutions`` at build time. ``rng`` is seeded per case set by the build.
Images are small (at most 64x64) so grading stays fast.
"""
import numpy as np
from skimage import data

from autograder.authoring.cases import Call
from solutions.intensity import (_full_range_log_constant, global_cost, log_transform,
                                 neighbourhood_cost)


def _photo():
    """A small 8-bit photograph (scikit-image's camera, every 8th pixel)."""
    return data.camera()[::8, ::8]


# --- point_operations.ipynb ------------------------------------------------

def quantize_cases(rng):
    cases = [
        Call("random floats in [0, 1], L=256", (rng.random((17, 23)),), {"levels": 256}, exact_dtype=True),
        Call("random floats, L=5", (rng.random((9, 11)),), {"levels": 5}, exact_dtype=True),
        # Ties exact in binary: 0.5 * 5 = 2.5 (L = 6), and with L = 7 0.25 * 6 = 1.5, 0.75 * 6 = 4.5;
        # half up gives 3, 2 and 5 where half to even gives 2, 2 and 4.
        Call("rounding ties, L=6", (np.array([[0.5, 0.0, 1.0]]),), {"levels": 6}, exact_dtype=True),
        Call("rounding ties, L=7", (np.array([[0.25, 0.75, 0.5, 0.125]]),), {"levels": 7}, exact_dtype=True),
        Call("values outside the range saturate", (rng.uniform(-0.5, 1.5, (8, 8)),), {"levels": 8},
             exact_dtype=True),
        Call("value_range (-1, 1), 3-D colour", (rng.uniform(-1, 1, (6, 5, 3)),),
             {"levels": 16, "value_range": (-1.0, 1.0)}, exact_dtype=True),
        Call("8-bit photo to 4 levels", (_photo(),), {"levels": 4, "value_range": (0, 255)}, exact_dtype=True),
        Call("1-D scan line, L=1024 (uint16 out)", (rng.random(40),), {"levels": 1024}, exact_dtype=True),
        Call("float32 input, L=2", (rng.random((5, 7)).astype(np.float32),), {"levels": 2}, exact_dtype=True),
    ]
    return cases


def gain_bias_cases(rng):
    photo = _photo()
    ramp = np.linspace(0.4, 1.0, photo.shape[0])[:, None]
    return [
        Call("8-bit photo, gain 1.3, bias 12", (photo,), {"gain": 1.3, "bias": 12}, exact_dtype=True),
        Call("8-bit photo, darker: gain 0.5, bias -10", (photo,), {"gain": 0.5, "bias": -10}, exact_dtype=True),
        # 0.5 * odd numbers end in .5: half up.
        Call("rounding ties", (np.array([[1, 3, 5, 7, 9]], np.uint8),), {"gain": 0.5, "bias": 0}, exact_dtype=True),
        Call("graded filter: gain ramp down the rows", (photo,), {"gain": ramp, "bias": 0}, exact_dtype=True),
        Call("per-pixel bias, int16, out_range (-100, 100)",
             (rng.integers(-100, 101, (10, 12)).astype(np.int16),),
             {"gain": 1.0, "bias": rng.integers(-30, 31, (10, 12)), "out_range": (-100, 100)}, exact_dtype=True),
        Call("float image in [0, 1]", (rng.random((9, 9)),), {"gain": 1.8, "bias": -0.3, "out_range": (0.0, 1.0)},
             exact_dtype=True),
        Call("colour uint8, gain per channel", (rng.integers(0, 256, (6, 7, 3), dtype=np.uint8),),
             {"gain": np.array([1.2, 1.0, 0.8]), "bias": 5}, exact_dtype=True),
    ]


def invert_cases(rng):
    return [
        Call("8-bit photo", (_photo(),), {}, exact_dtype=True),
        Call("video range [16, 235]", (rng.integers(16, 236, (12, 10)).astype(np.uint8),),
             {"i_min": 16, "i_max": 235}, exact_dtype=True),
        Call("12-bit image in uint16", (rng.integers(0, 4096, (8, 9)).astype(np.uint16),),
             {"i_max": 4095}, exact_dtype=True),
        Call("float image in [0, 1]", (rng.random((7, 7)),), {"i_max": 1}, exact_dtype=True),
        Call("constant black image", (np.zeros((4, 5), np.uint8),), {}, exact_dtype=True),
    ]


def log_transform_cases(rng):
    return [
        Call("8-bit photo, default c", (_photo(),), {}, exact_dtype=True, rtol=1e-9),
        Call("all 256 levels", (np.arange(256).reshape(16, 16),), {}, exact_dtype=True, rtol=1e-9),
        Call("explicit c = 20", (rng.integers(0, 256, (8, 8)),), {"c": 20.0}, exact_dtype=True, rtol=1e-9),
        Call("L = 1024, default c", (rng.integers(0, 1024, (9, 7)),), {"levels": 1024}, exact_dtype=True,
             rtol=1e-9),
        Call("float32 image keeps float32", (rng.uniform(0, 255, (6, 6)).astype(np.float32),), {},
             exact_dtype=True, rtol=1e-5),
        Call("L = 2", (np.array([[0, 1], [1, 0]]),), {"levels": 2}, exact_dtype=True, rtol=1e-9),
    ]


def log_constant_answers():
    """The review question: full-range c for 12 bits and the output for r = 100."""
    c = float(_full_range_log_constant(4096))
    s = float(log_transform(np.array([[100]]), levels=4096)[0, 0])
    return {"c_12bit": c, "s_100": s}


def stretch_cases(rng):
    narrow = rng.integers(90, 161, (20, 20)).astype(np.uint8)
    return [
        Call("narrow 8-bit image, own range", (narrow,), {}, exact_dtype=True),
        Call("8-bit photo, in_range (50, 200)", (_photo(),), {"in_range": (50, 200)}, exact_dtype=True),
        # (1 - 0) / 2 * 5 = 2.5: half up gives 3.
        Call("rounding tie", (np.array([[0, 1, 2]]),), {"levels": 6}, exact_dtype=True),
        Call("constant image keeps its values", (np.full((5, 6), 77, np.uint8),), {}, exact_dtype=True),
        Call("float image to 16 levels", (rng.uniform(0.2, 0.4, (9, 8)),), {"levels": 16}, exact_dtype=True),
        Call("12-bit output (uint16)", (rng.integers(0, 50, (7, 7)),), {"levels": 4096}, exact_dtype=True),
    ]


def blend_cases(rng):
    f0 = rng.integers(0, 256, (16, 16)).astype(np.uint8)
    f1 = rng.integers(0, 256, (16, 16)).astype(np.uint8)
    return [
        Call("alpha = 0.3", (f0, f1), {"alpha": 0.3}, exact_dtype=True),
        Call("alpha = 0 gives f0", (f0, f1), {"alpha": 0.0}, exact_dtype=True),
        Call("alpha = 1 gives f1", (f0, f1), {"alpha": 1.0}, exact_dtype=True),
        Call("float32 images", (rng.random((8, 8)).astype(np.float32), rng.random((8, 8)).astype(np.float32)),
             {"alpha": 0.75}, exact_dtype=True, rtol=1e-6),
        Call("colour images, alpha = 0.9", (rng.random((5, 6, 3)), rng.random((5, 6, 3))), {"alpha": 0.9},
             exact_dtype=True),
    ]


def gamma_cases(rng):
    return [
        Call("8-bit photo, gamma 2.2", (_photo(),), {}, exact_dtype=True),
        Call("all 256 levels, gamma 1.8", (np.arange(256, dtype=np.uint8).reshape(16, 16),), {"gamma": 1.8},
             exact_dtype=True),
        # L = 3, gamma 0.5: 2 * (1/2)**2 = 0.5 exactly, half up gives 1.
        Call("rounding tie", (np.array([[0, 1, 2]]),), {"gamma": 0.5, "levels": 3}, exact_dtype=True),
        Call("float image, gamma 2.2", (rng.random((9, 9)),), {}, exact_dtype=True, rtol=1e-12),
        Call("float32 image, gamma 0.45", (rng.random((6, 6)).astype(np.float32),), {"gamma": 0.45},
             exact_dtype=True, rtol=1e-5),
        Call("10-bit uint16 image", (rng.integers(0, 1024, (8, 8)).astype(np.uint16),), {"levels": 1024},
             exact_dtype=True),
        Call("gamma 1 changes nothing", (rng.integers(0, 16, (5, 5)),), {"gamma": 1.0, "levels": 16},
             exact_dtype=True),
    ]


# --- histograms.ipynb ------------------------------------------------------

def histogram_cases(rng):
    return [
        Call("8-bit photo", (_photo(),), {}, exact_dtype=True),
        Call("8-bit photo, normalised", (_photo(),), {"normalize": True}, exact_dtype=True),
        Call("L = 8, random", (rng.integers(0, 8, (13, 7)),), {"levels": 8}, exact_dtype=True),
        Call("L = 16, normalised, empty levels", (rng.integers(3, 9, (10, 10)),),
             {"levels": 16, "normalize": True}, exact_dtype=True),
        Call("constant image", (np.full((4, 6), 5, np.uint8),), {"levels": 8}, exact_dtype=True),
        Call("single pixel, top level", (np.array([[255]], np.uint8),), {}, exact_dtype=True),
    ]


def _band(rng, low, high, shape=(32, 32)):
    return rng.integers(low, high + 1, shape)


def classify_cases(rng):
    return [
        Call("dark band", (_band(rng, 0, 70),), {}),
        Call("light band", (_band(rng, 190, 255),), {}),
        Call("narrow band in the middle", (_band(rng, 100, 160),), {}),
        Call("wide band 40..215", (_band(rng, 40, 215),), {}),
        Call("full range", (_band(rng, 0, 255),), {}),
        Call("8-bit photo (camera)", (_photo(),), {}),
        Call("8-bit photo (moon)", (data.moon()[::8, ::8],), {}),
        Call("L = 16, dark", (_band(rng, 0, 3, (8, 8)),), {"levels": 16}),
        Call("L = 4, mean exactly (L-1)/3", (np.array([[1]]),), {"levels": 4}),
        Call("two spikes at 0 and 255", (np.where(rng.random((16, 16)) < 0.5, 0, 255),), {}),
    ]


# --- local_global.ipynb ----------------------------------------------------

def cost_answers():
    """The review question: an HD frame (1080 rows, 1920 columns) and a 9x9 neighbourhood."""
    return {
        "multiply_adds_9x9": neighbourhood_cost((1080, 1920), size=9),
        "growth_3_to_9": neighbourhood_cost((1080, 1920), size=9) / neighbourhood_cost((1080, 1920), size=3),
    }


def global_answers():
    """A 128x96 image: a direct global operation and its ratio to a 7x7 neighbourhood."""
    return {
        "global_multiply_adds": global_cost((128, 96)),
        "global_vs_7x7": global_cost((128, 96)) / neighbourhood_cost((128, 96), size=7),
    }


# --- inverse_log.ipynb (issue 8) ---------------------------------------------

def inverse_log_cases(rng):
    logged = log_transform(_photo())  # float64 levels in [0, 255]
    return [
        Call("all 256 levels, default c", (np.arange(256).reshape(16, 16),), {}, exact_dtype=True, rtol=1e-9),
        Call("undoes the log transform of a photo", (logged,), {}, exact_dtype=True, rtol=1e-9),
        Call("explicit c = 30", (rng.integers(0, 256, (8, 8)),), {"c": 30.0}, exact_dtype=True, rtol=1e-9),
        Call("explicit c with L = 64", (rng.integers(0, 64, (5, 7)),), {"c": 9.5, "levels": 64},
             exact_dtype=True, rtol=1e-9),
        Call("L = 1024, default c (uint16)", (rng.integers(0, 1024, (9, 7)).astype(np.uint16),), {"levels": 1024},
             exact_dtype=True, rtol=1e-9),
        Call("float32 image keeps float32", (rng.uniform(0, 255, (6, 6)).astype(np.float32),), {},
             exact_dtype=True, rtol=1e-5),
        Call("colour uint8 image", (rng.integers(0, 256, (4, 5, 3)).astype(np.uint8),), {}, exact_dtype=True,
             rtol=1e-9),
        Call("L = 2", (np.array([[0, 1], [1, 0]]),), {"levels": 2}, exact_dtype=True, rtol=1e-9),
        Call("constant black image", (np.zeros((3, 4), np.uint8),), {}, exact_dtype=True),
    ]
