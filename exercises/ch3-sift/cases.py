"""Hidden cases of the SIFT assignment (section 3.14).

Only inputs live here; every expected value is computed by the reference in
``solutions.sift`` at build time. Each stage is fed the *reference* output of
the stages before it (the reference octave, DoG stack, candidates, refined
points, orientations), so one wrong stage cannot fail, or hide a mistake in,
a later one. Images are at most 86 x 96 (each mutant is one more graded notebook). ``rng`` is seeded per case set by the build.
"""
import math

import numpy as np
from skimage import data

from autograder.authoring.cases import Call
from solutions.sift import (difference_of_gaussians, disc_characteristic_scale, gaussian_scale_space,
                            keypoint_mask, local_extrema, orientation_histogram, principal_orientations,
                            refine_extrema)

# Review questions (review_sift.md shows the same literals; a test keeps them equal).
DISC_RADIUS = 9.0
BLOB_SIGMA = 4.2
GRID_HIST, GRID_ORI = 3, 6
SCALES_PER_OCTAVE = 4
RATIO_DISTANCES = (0.42, 0.5)
HESSIAN = {"dxx": -0.08, "dyy": -0.011, "dxy": 0.004}
EDGE_R = 10.0


def _photos():
    # small on purpose (at most 86 x 96): every mutant is one more graded notebook
    return {"camera": data.camera()[::6, ::6], "coins": data.coins()[::4, ::4][:72, :96],
            "astronaut": data.astronaut()[::6, ::6, 1]}


def _octaves(image, upsampling=1):
    octaves, _ = gaussian_scale_space(image, upsampling=upsampling)
    return octaves


def _dog(image, octave=0):
    return difference_of_gaussians(_octaves(image)[octave])


def octave_cases(rng):
    photos = _photos()
    seed = _octaves(photos["camera"])[0][0]
    k = 2 ** (1 / 3)
    return [
        Call("camera seed, skimage's sigmas", (seed, 1.6 * k ** np.arange(6))),
        Call("coins, 2 scales per octave", (photos["coins"] / 255.0, 1.2 * 2 ** (np.arange(5) / 2))),
        Call("random image, 3 sigmas", (rng.random((20, 27)), [0.5, 0.9, 1.7])),
        Call("integer image", (rng.integers(0, 255, (16, 12)), [1.0, 1.5])),
        Call("constant image stays constant", (np.full((9, 11), 0.3), [1.0, 2.0, 4.0])),
        Call("one row", (rng.random((1, 30)), [0.8, 1.1, 2.0])),
    ]


def dog_cases(rng):
    photos = _photos()
    return [
        Call("camera octave", (_octaves(photos["camera"])[1],)),
        Call("random stack", (rng.random((4, 7, 9)),)),
        Call("two images", (rng.random((2, 5, 5)),)),
        Call("integer stack", (rng.integers(0, 9, (3, 4, 6)),)),
    ]


def extrema_cases(rng):
    photos = _photos()
    cases = []
    for name in ("camera", "astronaut"):
        dog = _dog(photos[name])
        cases.append(Call(f"DoG of {name}, threshold 0.8 c_dog", (dog,), {"threshold": 0.8 * 0.04 / 3}))
    cases.append(Call("DoG of camera, octave 1, threshold 0", (_dog(photos["camera"], 1),)))
    noise = rng.normal(size=(5, 17, 19))
    cases.append(Call("random stack (minima and maxima)", (noise,), {"threshold": 0.5}))
    plateau = np.zeros((3, 6, 7))
    plateau[1, 2:4, 3] = 1.0                                  # a tie: both samples count
    plateau[1, 4, 5] = -2.0
    cases.append(Call("a tie and a minimum", (plateau,)))
    beaten = np.zeros((3, 5, 5))
    beaten[1, 2, 2] = 1.0
    beaten[0, 1, 1] = 1.5                                     # beaten by the scale below
    beaten[1, 1, 3] = -0.5
    beaten[2, 1, 4] = -0.7                                    # a minimum beaten by the scale above
    cases.append(Call("extrema in one image beaten by a neighbouring scale", (beaten,)))
    cases.append(Call("3 x 3 x 3 only", (rng.normal(size=(3, 3, 3)),)))
    return cases


def refine_cases(rng):
    photos = _photos()
    cases = []
    for name in ("camera", "astronaut"):
        dog = _dog(photos[name])
        points = local_extrema(dog, threshold=0.8 * 0.04 / 3)
        cases.append(Call(f"candidates of {name}", (dog, points), atol=1e-7))
    s, r, c = np.meshgrid(np.arange(3.0), np.arange(7.0), np.arange(7.0), indexing="ij")
    moved = -((s - 1.1) ** 2 + 2 * (r - 4.2) ** 2 + (c - 1.7) ** 2)
    cases.append(Call("a quadratic whose peak is a sample away", (moved, [[1, 3, 3], [1, 4, 2]])))
    saddle = (r - 3.3) ** 2 - (c - 2.8) ** 2 - (s - 0.9) ** 2
    cases.append(Call("a saddle", (saddle, [[1, 3, 3]])))
    cases.append(Call("pushed out of the stack", (rng.normal(size=(3, 6, 6)), [[1, 1, 1], [1, 4, 4], [1, 2, 3]]),
                      atol=1e-7))
    return cases


def _refined(image):
    dog = _dog(image)
    points = local_extrema(dog, threshold=0.8 * 0.04 / 3)
    keys, _, values, ok = refine_extrema(dog, points)
    return dog, keys[ok], values[ok]


def keypoint_mask_cases(rng):
    photos = _photos()
    cases = []
    for name in ("camera", "coins"):
        dog, keys, values = _refined(photos[name])
        cases.append(Call(f"refined points of {name}", (dog, keys, values)))
        cases.append(Call(f"refined points of {name}, c_edge 4, c_dog 0.02", (dog, keys, values),
                          {"c_dog": 0.02, "c_edge": 4.0}))
    rows, cols = np.mgrid[:5, :5].astype(float)
    surfaces = [-((cols - 2) ** 2 * ratio + (rows - 2) ** 2) for ratio in (1.0, 8.0, 12.0, -3.0, 10.0)]
    dog = np.stack([surfaces[0]] + surfaces + [surfaces[0]])
    keys = [[i, 2, 2] for i in range(1, 6)]
    cases.append(Call("curvature ratios 1, 8, 12, -3 and exactly 10", (dog, keys, [1.0, 1.0, 1.0, 1.0, 1.0])))
    cases.append(Call("negative contrast and a value at the threshold", (dog, keys[:3], [-0.5, 0.04 / 3, 0.02])))
    return cases


def _keypoints(image, count=6):
    """Reference keypoints of octave 0: (gaussian image, row, col, sigma in octave pixels)."""
    octaves = _octaves(image)
    dog = difference_of_gaussians(octaves[0])
    points = local_extrema(dog, threshold=0.8 * 0.04 / 3)
    keys, offsets, values, ok = refine_extrema(dog, points)
    ok &= keypoint_mask(dog, keys, values)
    sigmas = 1.6 * 2 ** (np.arange(6) / 3)
    found = []
    for key, off in zip(keys[ok][:count], offsets[ok][:count]):
        found.append((octaves[0][key[0]], float(key[1] + off[1]), float(key[2] + off[2]),
                      float(sigmas[key[0]] * 2 ** (off[0] / 3))))
    return found


def orientation_cases(rng):
    photos = _photos()
    cases = []
    for name in ("camera", "astronaut"):
        for image, row, col, sigma in _keypoints(photos[name], 3):
            cases.append(Call(f"keypoint of {name} at ({row:.1f}, {col:.1f})", (image, row, col, sigma)))
    image = _octaves(photos["coins"])[0][2]
    cases.append(Call("near the top-left corner (window clipped)", (image, 1.3, 2.6, 2.5)))
    cases.append(Call("18 bins, lambda 1", (image, 40.2, 51.7, 3.1), {"n_bins": 18, "lambda_ori": 1.0}))
    cases.append(Call("integer image", (rng.integers(0, 9, (21, 23)), 10.0, 11.0, 1.5)))
    return cases


def principal_cases(rng):
    photos = _photos()
    cases = []
    for image, row, col, sigma in _keypoints(photos["camera"], 4):
        cases.append(Call("histogram of a camera keypoint", (orientation_histogram(image, row, col, sigma),)))
    two = np.zeros(36)
    two[[3, 4, 5]] = [2.0, 5.0, 1.0]
    two[[35, 0, 1]] = [4.4, 4.5, 3.0]                        # a peak at bin 0, pulled back across 0
    cases.append(Call("two peaks, one across 0", (two,)))
    cases.append(Call("two peaks, c_max 0.95", (two,), {"c_max": 0.95}))
    cases.append(Call("random histogram", (rng.random(36),)))
    cases.append(Call("zeros: no orientation", (np.zeros(36),)))
    flat = np.zeros(12)
    flat[[5, 6]] = 1.0
    cases.append(Call("a flat top of two bins", (flat,)))
    return cases


def descriptor_cases(rng):
    photos = _photos()
    cases = []
    for name in ("camera", "astronaut"):
        for image, row, col, sigma in _keypoints(photos[name], 2):
            for theta in principal_orientations(orientation_histogram(image, row, col, sigma))[:1]:
                cases.append(Call(f"keypoint of {name} at ({row:.1f}, {col:.1f})", (image, row, col, sigma,
                                                                                   float(theta))))
    image = _octaves(photos["coins"])[0][1]
    cases.append(Call("rotated 2 rad, near the border", (image, 3.4, 92.2, 2.2, 2.0)))
    cases.append(Call("3 x 3 cells of 6 bins", (image, 50.0, 60.0, 2.0, 0.7),
                      {"n_hist": 3, "n_ori": 6, "lambda_descr": 4.0}))
    cases.append(Call("a flat patch gives zeros", (np.full((30, 30), 0.4), 15.0, 15.0, 2.0, 1.0)))
    step = np.zeros((41, 41))
    step[:, 21:] = 1.0
    cases.append(Call("one strong edge (the clip matters)", (step, 20.0, 20.0, 1.5, 0.3)))
    return cases


def match_cases(rng):
    cases = []
    for n1, n2, dim in [(20, 25, 128), (8, 3, 16), (30, 30, 8)]:
        cases.append(Call(f"{n1} vs {n2} random descriptors", (rng.random((n1, dim)), rng.random((n2, dim)))))
    base = rng.random((15, 32))
    near = base + rng.normal(scale=0.02, size=base.shape)
    twins = np.concatenate([near, near[:5] + 0.001])           # five ambiguous pairs
    cases.append(Call("ambiguous twins", (base, twins)))
    cases.append(Call("ratio 0.6", (base, near[::-1]), {"max_ratio": 0.6}))
    cases.append(Call("ratio 1 (no test), cross-check", (rng.random((12, 8)), rng.random((10, 8))),
                      {"max_ratio": 1.0, "cross_check": True}))
    cases.append(Call("one descriptor to match against", (rng.random((4, 8)), rng.random((1, 8)))))
    return cases


def homography_cases(rng):
    cases = []
    for label, noise in [("exact, 4 points", 0.0), ("exact, 10 points", 0.0), ("noisy, 25 points", 0.7)]:
        n = 4 if "4 points" in label else (10 if "10" in label else 25)
        h = np.eye(3) + rng.normal(scale=[[0.1, 0.1, 8], [0.1, 0.1, 8], [5e-4, 5e-4, 0]])
        src = rng.uniform(0, 120, (n, 2))
        p = np.c_[src, np.ones(n)] @ h.T
        dst = p[:, :2] / p[:, 2:] + rng.normal(scale=noise, size=(n, 2))
        cases.append(Call(label, (src, dst), rtol=1e-6, atol=1e-9))
    src = np.array([[0, 0], [100, 0], [100, 50], [0, 50], [40, 20]], dtype=float)
    cases.append(Call("a pure translation, integer-valued", (src, src + [7.0, -3.0]), rtol=1e-6, atol=1e-9))
    return cases


def by_hand_answers():
    """The review questions: characteristic scale, sizes, ratio test, edge test."""
    ratio = RATIO_DISTANCES[0] / RATIO_DISTANCES[1]
    h = HESSIAN
    trace, det = h["dxx"] + h["dyy"], h["dxx"] * h["dyy"] - h["dxy"] ** 2
    return {
        "sigma_star": disc_characteristic_scale(DISC_RADIUS),
        "blob_radius": BLOB_SIGMA * math.sqrt(2),
        "descriptor_length": GRID_HIST * GRID_HIST * GRID_ORI,
        "dog_per_octave": SCALES_PER_OCTAVE + 2,
        "k_factor": 2 ** (1 / SCALES_PER_OCTAVE),
        "ratio": ratio, "ratio_accepted": int(ratio < 0.8),
        "edge_measure": trace ** 2 / det, "edge_kept": int(det > 0 and trace ** 2 / det < (EDGE_R + 1) ** 2 / EDGE_R),
    }
