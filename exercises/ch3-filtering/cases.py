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


# --- convolution_properties.ipynb, template_matching.ipynb, correlation_by_hand.ipynb ---------
# (issue 8) The literals of the numeric parts; the notebooks show the same values.

from solutions.filtering import property_gaps  # noqa: E402
from solutions.matching import best_match, match_template  # noqa: E402

PROPS_F, PROPS_G, PROPS_H = [[2, -1], [0, 3]], [[1, 4], [-2, 0]], [[0, 1], [3, -1]]
HAND_IMAGE = [[3, 0, 2, 5, 1], [1, 4, 1, 0, 2], [2, 2, 6, 1, 3], [0, 5, 1, 2, 4]]
HAND_KERNEL = [[1, -1, 0], [2, 0, 1], [0, 3, -2]]
HAND_EVEN_KERNEL = [[2, -1], [1, 3]]


def _whole(values):
    """Integral gaps and sums as Python ints, as a student writes them by hand."""
    return [int(v) for v in np.asarray(values).ravel()]


def property_gap_answers():
    gaps = property_gaps(PROPS_F, PROPS_G, PROPS_H)
    kept_shape = lambda a: np.pad(a, [(1, 0), (1, 0)])[:-1, :-1]  # S0: the shift of a same-size result
    same = convolve(kept_shape(np.array(PROPS_F)), PROPS_G) - kept_shape(convolve(PROPS_F, PROPS_G))
    return {"gaps_given": [_whole(gaps[0]), _whole(gaps[1])], "same_shift_gap": int(np.abs(same).max())}


def property_gaps_cases(rng):
    ints = lambda shape, lo=-6, hi=7: rng.integers(lo, hi, size=shape)
    return [
        Call("1-D, 3 samples", (rng.normal(size=3), rng.normal(size=3), rng.normal(size=3))),
        Call("1-D, even length 4, integers", (ints(4), ints(4), ints(4))),
        Call("1-D, a single sample each", (ints(1), ints(1), ints(1))),
        Call("1-D, symmetric arrays (correlation keeps all six)",
             (np.array([1.0, 3.0, 1.0]), np.array([2.0, -1.0, 2.0]), np.array([0.5, 4.0, 0.5]))),
        Call("2-D 3x3, floats", (rng.normal(size=(3, 3)), rng.normal(size=(3, 3)), rng.normal(size=(3, 3)))),
        Call("2-D even 2x2, integers", (ints((2, 2)), ints((2, 2)), ints((2, 2)))),
        Call("2-D non-square 2x4", (rng.normal(size=(2, 4)), rng.normal(size=(2, 4)), rng.normal(size=(2, 4)))),
        Call("2-D single row 1x5", (ints((1, 5)), ints((1, 5)), ints((1, 5)))),
        Call("2-D single column 4x1", (ints((4, 1)), ints((4, 1)), ints((4, 1)))),
        Call("uint8 arrays: compute in float64", tuple(rng.integers(0, 256, size=(3, 2)).astype(np.uint8)
                                                       for _ in range(3)), exact_dtype=True),
        Call("float32 arrays give float64", tuple(rng.normal(size=(2, 3)).astype(np.float32) for _ in range(3)),
             exact_dtype=True, rtol=1e-6, atol=1e-6),
    ]


def _scene(rng, shape, template_shape, at, gain=1.0, bias=0.0):
    """A random image with ``gain * template + bias`` pasted at ``at``; returns (image, template)."""
    image = rng.integers(0, 256, size=shape).astype(np.float64)
    template = rng.integers(0, 256, size=template_shape).astype(np.float64)
    r, c = at
    image[r:r + template_shape[0], c:c + template_shape[1]] = gain * template + bias
    return image, template


def match_template_cases(rng):
    flat = rng.integers(0, 10, size=(12, 14))
    flat[2:8, 3:10] = 7  # a constant region: windows inside it score 0
    low_contrast = rng.random((9, 10)) * 1e-3
    return [
        Call("random image, 3x3 template", (rng.normal(size=(10, 11)), rng.normal(size=(3, 3)))),
        Call("non-square 2x5 template", (rng.normal(size=(9, 12)), rng.normal(size=(2, 5)))),
        Call("non-square 4x2 template", (rng.normal(size=(8, 7)), rng.normal(size=(4, 2)))),
        Call("a brighter, stronger copy pasted", _scene(rng, (16, 16), (4, 5), (9, 2), gain=1.5, bias=30)),
        Call("a negative copy scores -1", _scene(rng, (12, 13), (3, 4), (2, 6), gain=-1.0, bias=255)),
        Call("constant region (integer image)", (flat, rng.integers(0, 10, size=(3, 4)))),
        Call("constant template scores 0 everywhere", (rng.normal(size=(7, 8)), np.full((3, 2), 4.0))),
        Call("low-contrast image (values below 0.001)", (low_contrast, low_contrast[3:6, 4:8].copy())),
        Call("template as large as the image", (rng.normal(size=(5, 6)), rng.normal(size=(5, 6)))),
        Call("1x1 template: every window is constant", (rng.normal(size=(4, 5)), np.array([[2.0]]))),
        Call("uint8 photo crop gives float64", (rng.integers(0, 256, size=(20, 18)).astype(np.uint8),
                                                rng.integers(0, 256, size=(5, 5)).astype(np.uint8)),
             exact_dtype=True),
        Call("float32 image gives float64", (rng.random((11, 9)).astype(np.float32),
                                             rng.random((3, 3)).astype(np.float32)),
             exact_dtype=True, rtol=1e-5, atol=1e-5),
    ]


def best_match_cases(rng):
    return [
        Call("a copy pasted near the bottom right", _scene(rng, (18, 20), (4, 4), (12, 15))),
        Call("non-square template, brighter copy", _scene(rng, (15, 17), (3, 6), (1, 9), gain=0.5, bias=100)),
        Call("tall template, row != col", _scene(rng, (14, 12), (5, 2), (8, 1), gain=2.0, bias=-40)),
        Call("constant image: a tie, the first position wins", (np.full((6, 7), 9), rng.integers(0, 9, (2, 3)))),
        Call("template as large as the image", (rng.normal(size=(4, 3)), rng.normal(size=(4, 3)))),
        Call("uint8 image", tuple(a.astype(np.uint8) for a in _scene(rng, (16, 13), (3, 3), (10, 4)))),
    ]


def by_hand_answers():
    same = correlate(HAND_IMAGE, HAND_KERNEL)
    even = correlate(HAND_IMAGE, HAND_EVEN_KERNEL)
    return {"g_corner": int(same[0, 0]), "g_border": int(same[2, 4]), "g_interior": int(same[1, 2]),
            "g_even": int(even[2, 1])}
