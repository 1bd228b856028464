"""Hidden cases of the spatial-filtering assignment (section 3.3).

Only inputs live here; every expected value is computed by the reference in
``solutions.filtering`` at build time. ``rng`` is seeded per case set by the build.
float32 cases allow rtol 1e-5: a student may sum in float32 where the
reference sums in float64 and rounds once.
"""
import numpy as np

from autograder.authoring.cases import Call
from solutions.filtering import compose_kernels, convolve, correlate, gaussian_kernel

# The literals of the hand-computed parts; the notebooks show the same values.
PART_A_F, PART_A_W = [3, 1, 0, 2, 4, 1], [2, -1, 1]
IMPULSE_F, IMPULSE_W = [0, 0, 0, 1, 0, 0, 0], [4, -2, 1, 3]
R1_F, R1_G, R1_H = [2, 0, 1, 3], [1, -1], [3, 1]
R1_P, R1_A, R1_B = [1, 2, 0, 3, 1], [1, 1, 1], [1, -1, 2]
R2_SIGMA, R2_TRUNCATE = 1.7, 3.0


def correlation_answers():
    return {"g": correlate(PART_A_F, PART_A_W),
            "g_full": correlate(PART_A_F, PART_A_W, shape="full")}


def impulse_answers():
    return {"corr_response": correlate(IMPULSE_F, IMPULSE_W),
            "conv_response": convolve(IMPULSE_F, IMPULSE_W)}


def properties_answers():
    full = {"shape": "full"}
    commute = np.abs(correlate(R1_F, R1_G, **full) - correlate(R1_G, R1_F, **full)).max()
    left = correlate(correlate(R1_F, R1_G, **full), R1_H, **full)
    right = correlate(R1_F, correlate(R1_G, R1_H, **full), **full)
    twice = convolve(convolve(R1_P, R1_A), R1_B)
    once = convolve(R1_P, compose_kernels(R1_A, R1_B))
    return {"corr_commute_gap": float(commute), "corr_assoc_gap": float(np.abs(left - right).max()),
            "same_size_gap": float(np.abs(twice - once).max())}


def separable_answers():
    taps = gaussian_kernel(R2_SIGMA, truncate=R2_TRUNCATE, ndim=1).size
    return {"taps_2d": gaussian_kernel(R2_SIGMA, truncate=R2_TRUNCATE).size, "taps_two_pass": 2 * taps}


def _filter_cases(rng):
    """Inputs shared by correlate and convolve: borders, even and 1xn kernels, dtypes, full."""
    ints = lambda shape, lo=-5, hi=6: rng.integers(lo, hi, size=shape)
    cases = [
        Call("1-D, 3 taps", (rng.normal(size=11), rng.normal(size=3))),
        Call("1-D, even kernel (4 taps)", (rng.normal(size=9), ints(4).astype(float))),
        Call("1-D, 2 taps", (ints(8).astype(float), np.array([-1.0, 1.0]))),
        Call("1-D, kernel longer than the signal", (rng.normal(size=3), rng.normal(size=6))),
        Call("2-D 3x3 kernel", (rng.normal(size=(13, 10)), rng.normal(size=(3, 3)))),
        Call("2-D non-square 3x5 kernel", (rng.normal(size=(9, 12)), rng.normal(size=(3, 5)))),
        Call("2-D even 2x2 kernel (Roberts)", (ints((8, 7)).astype(float), np.array([[1.0, 0.0], [0.0, -1.0]]))),
        Call("2-D even 4x2 kernel", (rng.normal(size=(10, 9)), rng.normal(size=(4, 2)))),
        Call("2-D 1x5 row kernel", (rng.normal(size=(6, 11)), rng.normal(size=(1, 5)))),
        Call("2-D 5x1 column kernel", (rng.normal(size=(11, 6)), rng.normal(size=(5, 1)))),
        Call("constant image (borders drop)", (np.full((7, 9), 4.0), np.ones((3, 3)))),
        Call("odd-sized image, kernel as big as the image", (rng.normal(size=(5, 3)), rng.normal(size=(5, 3)))),
        Call("1x1 image", (np.array([[2.5]]), rng.normal(size=(3, 3)))),
        Call("uint8 image gives float64", (rng.integers(0, 256, size=(12, 12)).astype(np.uint8),
                                           ints((3, 3)).astype(float)), exact_dtype=True),
        Call("int16 image, integer kernel", (ints((9, 9), -300, 300).astype(np.int16), ints((2, 3))),
             exact_dtype=True),
        Call("float32 image stays float32", (rng.normal(size=(10, 8)).astype(np.float32), rng.normal(size=(3, 3))),
             exact_dtype=True, rtol=1e-5, atol=1e-5),
        Call("full, 1-D even kernel", (rng.normal(size=7), rng.normal(size=4)), {"shape": "full"}),
        Call("full, 2-D 3x3", (rng.normal(size=(6, 8)), rng.normal(size=(3, 3))), {"shape": "full"}),
        Call("full, 2-D even 2x4", (rng.normal(size=(5, 5)), rng.normal(size=(2, 4))), {"shape": "full"}),
    ]
    return cases


def correlate_cases(rng):
    return _filter_cases(rng)


def convolve_cases(rng):
    return _filter_cases(rng)


def compose_kernels_cases(rng):
    return [
        Call("1-D, 2 and 3 taps", (rng.normal(size=2), rng.normal(size=3))),
        Call("1-D, a single tap", (np.array([2.0]), rng.normal(size=5))),
        Call("2-D 3x3 and 3x3", (rng.normal(size=(3, 3)), rng.normal(size=(3, 3)))),
        Call("2-D row and column (a separable product)", (rng.normal(size=(1, 3)), rng.normal(size=(3, 1)))),
        Call("2-D non-square 2x3 and 3x2", (rng.normal(size=(2, 3)), rng.normal(size=(3, 2)))),
        Call("2-D integer kernels give float64", (rng.integers(-3, 4, size=(3, 2)), rng.integers(-3, 4, size=(2, 2))),
             exact_dtype=True),
    ]


def gaussian_blur_cases(rng):
    return [
        Call("sigma 1, random image", (rng.normal(size=(20, 17)), 1.0)),
        Call("sigma 1.2 (radius 5 rounds up)", (rng.normal(size=(16, 16)), 1.2)),
        Call("sigma 1.125: 4.5 rounds half up", (rng.normal(size=(15, 14)), 1.125)),
        Call("sigma 0.8, truncate 3", (rng.normal(size=(12, 19)), 0.8), {"truncate": 3.0}),
        Call("constant image (borders darken)", (np.full((13, 11), 10.0), 1.5)),
        Call("kernel wider than the image", (rng.normal(size=(4, 6)), 2.0)),
        Call("uint8 image gives float64", (rng.integers(0, 256, size=(24, 24)).astype(np.uint8), 1.3),
             exact_dtype=True),
        Call("float32 image stays float32", (rng.normal(size=(14, 14)).astype(np.float32), 0.9),
             exact_dtype=True, rtol=1e-5, atol=1e-6),
        Call("tiny sigma: a 1-tap kernel", (rng.normal(size=(5, 5)), 0.1)),
    ]
