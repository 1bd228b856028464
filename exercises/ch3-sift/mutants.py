"""Deliberately wrong solutions of the SIFT assignment: single edits of the inlined references.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).

SIFT is staged, so the chapter standard asks for **one mutant per submission**, and each
submission costs a kernel at grading: the catalogue keeps the four the issue names (the wrong
neighbourhood, no edge rejection, a missed orientation normalisation, no ratio test), one that
passes the visible check for every exercise where one exists, and one more where a stage's most
likely slip differs from those (15 in all).
``tests/autograder/test_assignments.py`` builds one submission per mutant, with
every other cell the reference's, and the hidden cases of each stage are fed
the *reference* output of the stages before it (``cases.py``).
"""
from autograder.qa.mutants import Mutant

# Where no single edit can pass the visible check, and why.
NO_VISIBLE_PASSING = {
    "octave-from-seed": "the visible check compares the whole octave of an impulse with scipy's Gaussian filters "
                        "to 1e-12, borders included: every edit of the blurs or the padding shows",
    "difference-of-gaussians": "a two-line subtraction: the visible 3-image example shows every sign, order or "
                               "axis mistake",
}

MUTANTS = [
    # A: octave_from_seed
    Mutant("octave-absolute-blur", "octave-from-seed", "_octave",
           "math.sqrt(after ** 2 - before ** 2)", "after", passes_visible=False,
           note="blurs each image by its whole sigma on top of the last: far too blurred"),
    # B: difference_of_gaussians
    Mutant("dog-lower-minus-upper", "difference-of-gaussians", "difference_of_gaussians",
           "work[1:] - work[:-1]", "work[:-1] - work[1:]", passes_visible=False,
           note="the sign of the DoG flipped"),
    # C: local_extrema
    Mutant("extrema-8-neighbours", "local-extrema", "_extrema",
           "for ds in (-1, 0, 1):", "for ds in (0,):", passes_visible=False,
           note="the wrong neighbourhood: compares within one image only (8 neighbours, not 26)"),
    Mutant("extrema-maxima-only", "local-extrema", "_extrema",
           "keep = is_max | is_min", "keep = is_max", passes_visible=True,
           note="forgets the minima; the visible example has maxima only"),
    # D: refine_extrema
    Mutant("refine-offset-sign", "refine-extrema", "_offsets",
           "off[regular] = -np.linalg.solve", "off[regular] = np.linalg.solve", passes_visible=False,
           note="+H^-1 g: walks away from the peak"),
    Mutant("refine-moves-at-half", "refine-extrema", "_refine",
           "np.where(off > OFFSET_MAX, 1, np.where(off < -OFFSET_MAX, -1, 0))",
           "np.where(off > 0.5, 1, np.where(off < -0.5, -1, 0))", passes_visible=True,
           note="moves when an offset exceeds 0.5 (Lowe's paper) instead of the stated 0.6; "
                "the visible offsets are 0.8 and 0.2"),
    # E: keypoint_mask
    Mutant("mask-no-edge-rejection", "keypoint-mask", "_keep",
           "return contrast & not_edge", "return contrast", passes_visible=False,
           note="no edge rejection: the visible ridge and saddle stay"),
    Mutant("mask-ratio-is-r", "keypoint-mask", "_keep",
           "(c_edge + 1) ** 2 / c_edge * det", "c_edge * det", passes_visible=True,
           note="compares tr^2/det with r instead of (r + 1)^2 / r: rejects ratios 8 and 9"),
    # F: orientation_histogram
    Mutant("orientation-bin-floor", "orientation-histogram", "_histogram",
           "np.floor(theta / TWO_PI * n_bins + 0.5)", "np.floor(theta / TWO_PI * n_bins)", passes_visible=True,
           note="bins start at their angle instead of being centred on it; the visible angles are all 0"),
    # G: principal_orientations
    Mutant("principal-strict-peak", "principal-orientations", "_principal",
           "(hist >= before) & (hist >= after)", "(hist > before) & (hist > after)", passes_visible=True,
           note="'>' for a peak: a flat top of two equal bins gives no orientation; the visible peaks are strict"),
    # H: sift_descriptor
    Mutant("descriptor-no-orientation-normalisation", "sift-descriptor", "_descriptor",
           "relative = np.mod(angle[inside] - theta, TWO_PI)",
           "relative = angle[inside]", passes_visible=False,
           note="a missed orientation normalisation: absolute gradient angles, not relative to theta; "
                "the visible rot90 check catches it"),
    Mutant("descriptor-no-clip", "sift-descriptor", "_descriptor",
           "hist = np.minimum(hist / norm, CLIP)", "hist = hist / norm", passes_visible=True,
           note="no clipping at 0.2: still unit length and rotation invariant"),
    # I: match_descriptors
    Mutant("match-no-ratio-test", "match-descriptors", "_match",
           "if max_ratio < 1.0:", "if False:", passes_visible=False,
           note="no ratio test: every nearest neighbour is a match"),
    Mutant("match-ignores-cross-check", "match-descriptors", "_match",
           "if cross_check:", "if False:", passes_visible=True, note="the visible example does not cross-check"),
    # J: fit_homography
    Mutant("dlt-no-normalisation", "fit-homography", "_normaliser",
           "scale = np.sqrt(2) / spread if spread > 0 else 1.0", "scale = 1.0", passes_visible=True,
           note="centred but unscaled: exact data still fit; noisy data give another least-squares answer"),
]
