"""Deliberately wrong solutions of the Hough assignment: single edits of the inlined references.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
The three functions are graded on inputs of their own, so one submission may
carry a mutant in each.
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # slope_intercept_accumulator
    Mutant("mc-plus-sign", "slope-intercept", "_slope_intercept",
           "c = y - m * x", "c = y + m * x", passes_visible=False,
           note="c = x m + y instead of (3.35): the visible line's votes scatter"),
    Mutant("mc-floor", "slope-intercept", "_slope_intercept",
           "round_half_up((c - intercepts[0]) / step)", "np.floor((c - intercepts[0]) / step)",
           passes_visible=False, note="truncates to the bin below: the visible .5 intercepts show it"),
    Mutant("mc-one-bin-past-the-end", "slope-intercept", "_slope_intercept",
           "(index < intercepts.size)", "(index <= intercepts.size)", passes_visible=True,
           note="an intercept one bin past the last is not dropped (and the row comes out one too long): "
                "no visible vote lands there"),
    # hough_lines
    Mutant("hl-diagonal-floor", "hough-lines", "_distances",
           "offset = int(math.ceil(math.hypot(*shape)))", "offset = int(math.hypot(*shape))",
           passes_visible=False, note="D rounded down: the visible 5 x 5 image has D = 8, not 7"),
    Mutant("hl-truncate-rho", "hough-lines", "_hough_lines",
           "np.copysign(_HALF, rho, out=term)", "np.multiply(rho, 0.0, out=term)", passes_visible=False,
           note="truncates rho towards zero instead of rounding: the visible 45-degree votes show it"),
    Mutant("hl-half-up", "hough-lines", "_hough_lines",
           "index = rho.astype(np.intp)", "index = np.floor(rho - term + 0.5).astype(np.intp)",
           passes_visible=False,
           note="the book's half-up rule instead of scikit-image's ties away from zero: the visible "
                "-30 degree tie -1.5 goes to -1"),
    Mutant("hl-closed-angle-range", "hough-lines", "default_angles",
           "np.linspace(-np.pi / 2, np.pi / 2, n, endpoint=False)", "np.linspace(-np.pi / 2, np.pi / 2, n)",
           passes_visible=False, note="the default angles include +90 degrees: the visible tie check compares "
                                      "the default angles"),
    Mutant("hl-diagonal-of-a-square", "hough-lines", "_distances",
           "math.hypot(*shape)", "math.hypot(shape[0], shape[0])", passes_visible=True,
           note="D from the rows alone, as if the image were square: the visible 5 x 5 image is square, and "
                "the 4 x 3 tie check looks only at the rho of its one vote; the hidden non-square images catch it"),
    Mutant("hl-x-is-row", "hough-lines", "_edge_points",
           "return cols, rows", "return rows, cols", passes_visible=False,
           note="x taken as the row: the visible votes move"),
    # hough_circles
    Mutant("hc-ring-floor", "hough-circles", "_circle_offsets",
           "ring = round_half_up(np.sqrt(dx * dx + dy * dy)) == radius",
           "ring = np.floor(np.sqrt(dx * dx + dy * dy)) == radius", passes_visible=False,
           note="the ring r <= d < r + 1 instead of rounding: another digital circle"),
    Mutant("hc-top-row-dropped", "hough-circles", "_hough_circles",
           "inside = (centre_rows >= 0)", "inside = (centre_rows > 0)", passes_visible=False,
           note="centres on row 0 get no vote: the visible slice's first row shows it"),
    Mutant("hc-first-radius-only", "hough-circles", "_hough_circles",
           "dy, dx = _circle_offsets(radius)", "dy, dx = _circle_offsets(radii[0])", passes_visible=True,
           note="every slice votes with the first radius' circle: the visible check looks at that slice only"),
]
