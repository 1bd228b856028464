"""Hidden cases of the Hough assignment (section 3.13).

Only inputs live here; every expected value is computed by the reference in
``solutions.hough`` at build time. ``rng`` is seeded per case set by the build.
Edge images are at most 64 x 64.
"""
import math

import numpy as np
from skimage import draw

from autograder.authoring.cases import Call
from solutions.hough import (accumulator_size, circle_offsets, hough_line_peaks, hough_lines, polar_line_through,
                             to_notes_range)

# hough.ipynb, part A (the notebook shows the same literals).
P, Q = (2, 9), (6, 1)
P2, Q2 = (1, 2), (7, 8)
IMAGE_SHAPE = (480, 640)
N_RADII = 96
N_ORIENTATIONS = 180
# review_hough.ipynb, R1: one peak of a scikit-image accumulator, and R3.
PEAK_THETA_DEG, PEAK_RHO = -30.0, -12.0
SMALL, LARGE = (300, 400), (600, 800)
# review_hough.ipynb, R5: peaks by hand (rho -3 .. 3 down the rows, theta -90 .. 60 degrees across).
PEAK_ACCUMULATOR = [[0, 0, 0, 0, 3, 0], [9, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 6, 5, 0, 0],
                    [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 7], [0, 0, 0, 4, 0, 0]]
PEAK_THRESHOLD = 3


def hough_answers():
    m = (Q[1] - P[1]) / (Q[0] - P[0])
    theta, rho = polar_line_through(P, Q)
    theta2, rho2 = polar_line_through(P2, Q2)
    theta2_notes, rho2_notes = to_notes_range(theta2, rho2)
    return {"m_line": m, "c_line": P[1] - m * P[0], "theta_deg": math.degrees(theta), "rho": rho,
            "theta2_deg": math.degrees(theta2), "rho2": rho2, "theta2_notes_deg": math.degrees(theta2_notes),
            "rho2_notes": rho2_notes}


def size_answers():
    return {"cells_line": accumulator_size("line", IMAGE_SHAPE),
            "cells_circle": accumulator_size("circle", IMAGE_SHAPE, n_sizes=N_RADII),
            "cells_ellipse": accumulator_size("ellipse", IMAGE_SHAPE, n_sizes=N_RADII, n_angles=N_ORIENTATIONS)}


def peak_answers():
    theta = math.radians(PEAK_THETA_DEG)
    theta_notes, rho_notes = to_notes_range(theta, PEAK_RHO)
    return {"peak_theta_notes_deg": math.degrees(theta_notes), "peak_rho_notes": rho_notes,
            "y_at_x0": PEAK_RHO / math.sin(theta), "x_at_y0": PEAK_RHO / math.cos(theta)}


def growth_answers():
    def ratio(kind, **kw):
        big = {k: 2 * v for k, v in kw.items() if k == "n_sizes"}
        return accumulator_size(kind, LARGE, **{**kw, **big}) / accumulator_size(kind, SMALL, **kw)
    return {"growth_line": ratio("line"), "growth_circle": ratio("circle", n_sizes=100),
            "growth_ellipse": ratio("ellipse", n_sizes=100, n_angles=90)}


def peaks_by_hand_answers():
    votes, theta, rho = hough_line_peaks(np.array(PEAK_ACCUMULATOR), np.deg2rad(np.arange(-90.0, 90.0, 30.0)),
                                         np.arange(-3.0, 4.0), min_distance=1, min_angle=1, threshold=PEAK_THRESHOLD)
    return {"n_peaks": len(votes), "peak_votes": [int(v) for v in votes],
            "peak_theta_deg": [float(t) for t in np.degrees(theta)], "peak_rho": [float(r) for r in rho]}


def _segments(shape, segments):
    image = np.zeros(shape, dtype=bool)
    for r0, c0, r1, c1 in segments:
        rr, cc = draw.line(r0, c0, r1, c1)
        image[rr, cc] = True
    return image


def slope_intercept_cases(rng):
    lines = _segments((40, 50), [(3, 0, 27, 48), (39, 5, 0, 44)])
    column = np.zeros((20, 20), dtype=bool)
    column[:, 9] = True
    return [
        Call("two segments, quarter slopes", (lines, np.arange(-2.0, 2.01, 0.25), np.arange(-60.0, 61.0))),
        Call("random edges, non-integer slopes", (rng.random((15, 18)) < 0.15, np.linspace(-1.7, 2.3, 11),
                                                 np.arange(-40.0, 41.0))),
        Call("half-pixel intercept bins", (rng.random((12, 12)) < 0.2, np.array([-0.5, 0.25, 1.0]),
                                          np.arange(-10.0, 20.0, 0.5))),
        Call("a vertical column: votes scatter", (column, np.linspace(-5, 5, 21), np.arange(-60.0, 61.0))),
        Call("intercepts off the grid get no vote", (rng.random((10, 10)) < 0.3, np.array([3.0, -3.0]),
                                                      np.arange(0.0, 6.0))),
        Call("uint8 edge map", ((rng.random((9, 11)) < 0.3).astype(np.uint8) * 255, np.array([0.0, 0.5, 1.0]),
                                np.arange(-12.0, 13.0))),
        Call("empty image", (np.zeros((5, 6)), np.array([1.0, 2.0]), np.arange(0.0, 4.0))),
        Call("one intercept bin", (rng.random((6, 6)) < 0.5, np.array([0.0, 1.0]), np.array([2.0]))),
    ]


def _column_zero():
    # sin(-30 degrees) is exactly -0.5 among the default angles: rho = -y / 2, a tie for every odd y,
    # which half up (-2.5 -> -2) and ties to even (-2.5 -> -2, -3.5 -> -4) both get wrong somewhere.
    image = np.zeros((9, 6), dtype=bool)
    image[:, 0] = True
    return image


def hough_lines_cases(rng):
    lines = _segments((48, 64), [(4, 2, 40, 60), (47, 10, 2, 33), (20, 0, 20, 63)])
    return [
        Call("three segments, default angles", (lines,)),
        Call("random edges, default angles", (rng.random((23, 31)) < 0.1,)),
        Call("a square image, 36 angles", (rng.random((20, 20)) < 0.2, np.deg2rad(np.arange(-90.0, 90.0, 5.0)))),
        Call("angles outside [-90, 90)", (rng.random((10, 14)) < 0.3, np.array([2.0, -2.5, 3.1]))),
        Call("float edge strengths vote once", (rng.random((12, 9)) * (rng.random((12, 9)) < 0.4),)),
        Call("the column x = 0: exact ties -0.5, -1.5, ... at -30 degrees", (_column_zero(),)),
        Call("one pixel at the far corner", (np.pad(np.ones((1, 1)), ((6, 0), (9, 0))),)),
        Call("a 1 x 1 image", (np.ones((1, 1), dtype=bool),)),
        Call("empty image", (np.zeros((7, 5), dtype=bool), np.array([0.0, 1.0]))),
    ]


def hough_circles_cases(rng):
    rings = np.zeros((48, 56), dtype=bool)
    for (r, c), radius in (((20, 22), 9), ((30, 40), 13)):
        rr, cc = draw.circle_perimeter(r, c, radius, shape=rings.shape)
        rings[rr, cc] = True
    near_top = np.zeros((30, 30), dtype=bool)
    dy, dx = circle_offsets(6)
    keep = (0 + dy >= 0)
    near_top[(0 + dy)[keep], (15 + dx)[keep]] = True      # a circle centred on row 0, half outside
    return [
        Call("two circles, radii 5..15", (rings, np.arange(5, 16))),
        Call("random edges, three radii", (rng.random((20, 24)) < 0.1, np.array([1, 4, 7]))),
        Call("a circle centred on the top row", (near_top, np.array([5, 6, 7]))),
        Call("radius larger than the image", (rng.random((8, 8)) < 0.3, np.array([2, 12]))),
        Call("radius 1", (rng.random((9, 10)) < 0.2, np.array([1]))),
        Call("uint8 edges", ((rng.random((12, 12)) < 0.2).astype(np.uint8), np.array([3, 5]))),
    ]
