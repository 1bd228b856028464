"""Deliberately wrong answers: single edits of the solved cells of the chapter 1 review.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by the hidden cases only).
For a numeric-answer cell (``function=None``) the edit applies to its
``name = value`` lines: ``5 - option`` is always another of the options 1-4,
so it is a wrong choice that the form check accepts.
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # the function exercises
    Mutant("light-shadow-pixels-kept", "recover-light", "_light_least_squares",
           "lit = image > 0", "lit = image >= 0", passes_visible=True,
           note="fits the shadowed pixels too (they break the linear model); the visible light from the "
                "viewer leaves no shadow on the sphere"),
    Mutant("light-not-normalised", "recover-light", "_light_least_squares",
           "return s / np.sqrt(np.sum(s * s))", "return s", passes_visible=False,
           note="returns albedo x intensity x p: the visible 0.6 shows it"),
    Mutant("light-x-y-swapped", "recover-light", "_light_least_squares",
           "n = normals[lit].reshape(-1, 3)", "n = normals[lit].reshape(-1, 3)[:, [1, 0, 2]]", passes_visible=True,
           note="reads the normals as (y, x, z): the visible light has x = y = 0"),
    Mutant("pixel-rows-from-columns", "pixel-index", "pixel_index",
           "return rows - r, c - 1", "return cols - r, c - 1", passes_visible=True,
           note="counts rows from the image's width: the visible image is square"),
    Mutant("pixel-counted-from-0", "pixel-index", "pixel_index",
           "return rows - r, c - 1", "return rows - r, c", passes_visible=False,
           note="forgets that column c counts from 1"),
    Mutant("pixel-from-top", "pixel-index", "pixel_index",
           "return rows - r, c - 1", "return r - 1, c - 1", passes_visible=False,
           note="counts the rows from the top"),
    # the answers cells
    Mutant("summer-wrong-option", "summer-answers", None, "summer_option = ", "summer_option = 5 - ",
           passes_visible=True, note="another of the four claims"),
    Mutant("lenet-wrong-option", "lenet-answers", None, "lenet_option = ", "lenet_option = 5 - ",
           passes_visible=True, note="another of the four tasks"),
    Mutant("ballard-wrong-option", "ballard-answers", None, "ballard_option = ", "ballard_option = 5 - ",
           passes_visible=True, note="another of the four definitions"),
    Mutant("hubel-s-and-c-swapped", "hubel-answers", None, "s_cells_match = ", "s_cells_match = 4 - ",
           passes_visible=True, note="S-cells given the C-cells' description (3 -> 1)"),
    Mutant("projection-parallel-shrinks", "projection-answers", None, "parallel_ratio = ",
           "parallel_ratio = 2.5 * ", passes_visible=True,
           note="parallel projection given the perspective ratio"),
    Mutant("projection-vp-not-scaled", "projection-answers", None, "vp_x_mm = ", "vp_x_mm = 1 / 35 * ",
           passes_visible=True, note="D_x / D_z without the focal length"),
    Mutant("raindrop-depth-in-mm", "raindrop-answers", None, "depth_m = ", "depth_m = 1000 * ",
           passes_visible=False, note="the depth left in mm: 1250, out of the plausible range"),
    Mutant("raindrop-disparity-in-mm", "raindrop-answers", None, "disparity_um = ", "disparity_um = 0.001 * ",
           passes_visible=True, note="the disparity in mm where micrometres are asked for"),
    Mutant("checker-ratio-inverted", "checker-answers", None, "reflectance_ratio = ", "reflectance_ratio = 1 / ",
           passes_visible=True, note="A's reflectance over B's"),
    Mutant("checker-b-lit", "checker-answers", None, "b_mean = ", "b_mean = 20 / 7 * ",
           passes_visible=True, note="B's value as if it were lit (180)"),
    Mutant("tree-radius-for-diameter", "tree-answers", None, "spot_mm = ", "spot_mm = 0.5 * ",
           passes_visible=True, note="the spot's radius instead of its diameter"),
    Mutant("tree-crescent-full-spot", "tree-answers", None, "crescent_mm = ", "crescent_mm = 1.7664 * ",
           passes_visible=True, note="the whole spot's diameter instead of the crescent's width"),
    Mutant("blur-times-depth", "blur-answers", None, "blur_far_px = ", "blur_far_px = 225 * ",
           passes_visible=True, note="blur growing with depth (f v t Z / const) instead of falling"),
    Mutant("blur-exposure-in-ms", "blur-answers", None, "sharp_beyond_m = ", "sharp_beyond_m = 1000 * ",
           passes_visible=False, note="the exposure taken in milliseconds: 120000 m, out of the plausible range"),
    Mutant("pixel-answers-from-top", "pixel-answers", None, "big_row = ", "big_row = 47 - ",
           passes_visible=True, note="row 7 counted from the top, from 1 (6), instead of from the bottom"),
]
