"""Hidden cases of the corners assignment (section 3.12).

Only inputs live here; every expected value is computed by the reference in
``solutions.corners`` at build time. ``rng`` is seeded per case set by the build.
Images are at most 64 x 64. float32 cases allow rtol 1e-5: a student may work
in float32 where the reference sums in float64 and casts once.
"""
import numpy as np
from scipy.optimize import brentq
from skimage import data

from autograder.authoring.cases import Call
from solutions.corners import (REGIONS, classify_eigenvalues, gradient_ellipse, harris_from_eigenvalues,
                               harris_response, patch_second_moment, second_moment_eigenvalues)

# harris.ipynb, part A: the gradients of one 3 x 3 window (the notebook shows the same literals).
PATCH_IX = [[1, 3, 4], [0, 2, 5], [-1, 2, 3]]
PATCH_IY = [[0, 1, 2], [-2, 0, 1], [1, 3, 2]]
PATCH_K = 0.05
PATCH_THRESHOLD = 10.0
# review_corners.ipynb, R1 and R2.
WINDOWS = {"A": (7.5, 0.4), "B": (0.25, 0.15), "C": (6.0, 4.5)}
REVIEW_K = 0.06
BOUNDARY_LAMBDA1 = 8.0


def harris_answers():
    m = patch_second_moment(PATCH_IX, PATCH_IY)
    lam1, lam2 = (float(v) for v in second_moment_eigenvalues(m[0, 0], m[0, 1], m[1, 1]))
    major, minor, angle = gradient_ellipse(m)
    region = classify_eigenvalues(lam1, lam2, threshold=PATCH_THRESHOLD)
    return {"m_xx": m[0, 0], "m_xy": m[0, 1], "m_yy": m[1, 1], "lambda1": lam1, "lambda2": lam2,
            "R": float(harris_from_eigenvalues(lam1, lam2, k=PATCH_K)), "semi_major": major,
            "axis_angle_deg": float(np.degrees(angle)), "region": REGIONS.index(region) + 1}


def review_answers():
    r = {name: float(harris_from_eigenvalues(*pair, k=REVIEW_K)) for name, pair in WINDOWS.items()}
    corner = max(r, key=r.get)
    return {"R_A": r["A"], "R_B": r["B"], "R_C": r["C"], "corner_window": "ABC".index(corner) + 1}


def boundary_answers():
    def boundary(k):
        f = lambda lam2: float(harris_from_eigenvalues(BOUNDARY_LAMBDA1, lam2, k=k))
        return brentq(f, 0.0, BOUNDARY_LAMBDA1, xtol=1e-14, rtol=1e-15)  # R < 0 below, R > 0 above
    return {"lambda2_at_k004": boundary(0.04), "lambda2_at_k015": boundary(0.15)}


def _photo():
    return data.camera()[100:164, 200:264]   # 64 x 64 uint8


def _square(size=24, low=40, high=210):
    image = np.full((size, size), low, dtype=np.uint8)
    image[6:18, 8:20] = high
    return image


def harris_cases(rng):
    return [
        Call("uint8 photo crop, sigma 1", (_photo(),)),
        Call("uint8 square, sigma 1.5, k 0.04", (_square(),), {"sigma": 1.5, "k": 0.04}),
        Call("float image, sigma 0.7", (rng.random((17, 23)),), {"sigma": 0.7}),
        Call("float image not scaled (values up to 50)", (50 * rng.random((12, 15)),), {"sigma": 1.2, "k": 0.06}),
        Call("float32 stays float32", (rng.random((14, 11)).astype(np.float32),), exact_dtype=True,
             rtol=1e-5, atol=1e-6),
        Call("uint16 image", (rng.integers(0, 65536, (10, 13)).astype(np.uint16),), {"sigma": 1.0}),
        Call("boolean image", (rng.random((12, 12)) < 0.5,), {"sigma": 2.0}),
        Call("constant image: only the border responds", (np.full((9, 10), 0.5),)),
        Call("image narrower than the window", (rng.random((3, 16)),), {"sigma": 2.5}),
        Call("int16 image with -32768", (np.where(rng.random((11, 9)) < 0.2, -32768,
                                                    rng.integers(-300, 300, (11, 9))).astype(np.int16),)),
    ]


def corner_peaks_cases(rng):
    photo_r = harris_response(_photo(), sigma=1.5)
    square_r = harris_response(_square(), sigma=1.0)
    plateau = np.zeros((7, 9))
    plateau[3, 2:6] = [1.0, 0.0, 1.0, 1.0]
    ties = np.round(rng.random((16, 16)) * 3)
    return [
        Call("harris map of a photo, d = 3, 5 %", (photo_r,), {"min_distance": 3, "threshold_rel": 0.05}),
        Call("harris map of a square, d = 2", (square_r,), {"min_distance": 2, "threshold_rel": 0.1}),
        Call("random map, d = 1 (3 x 3)", (rng.random((20, 25)),)),
        Call("random map, d = 4, border kept", (rng.random((30, 30)),), {"min_distance": 4, "exclude_border": False}),
        Call("absolute threshold", (rng.normal(size=(18, 18)),), {"min_distance": 2, "threshold_abs": 1.0}),
        Call("a plateau of equal maxima, d = 2", (plateau,), {"min_distance": 2, "exclude_border": False}),
        Call("many ties, d = 2", (ties,), {"min_distance": 2}),
        Call("maxima equal to the threshold", (ties,), {"min_distance": 1, "threshold_abs": 2.0}),
        Call("constant map: no corner", (np.full((8, 8), 3.0),)),
        Call("integer map", (rng.integers(0, 50, (12, 14)),), {"min_distance": 1, "threshold_rel": 0.5}),
        Call("everything at the border", (np.pad(np.ones((1, 1)), 1),), {"min_distance": 1}),
    ]
