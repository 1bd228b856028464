"""Deliberately wrong solutions of the corners assignment: single edits of the inlined references.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
``harris_response`` and ``corner_peaks`` are graded on their own inputs (the
peaks on reference response maps), so one submission may carry a mutant in
each.
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # harris_response
    Mutant("harris-reflect-sobel", "harris-response", "_second_moment",
           'gradient(work, operator="sobel", mode="constant")', 'gradient(work, operator="sobel", mode="reflect")',
           passes_visible=False, note="reflected borders (Canny's choice): the visible corner touches two borders"),
    Mutant("harris-not-scaled", "harris-response", "_unit_range",
           "scaled = np.multiply(image, 1.0 / top, dtype=np.float64)",
           "scaled = np.multiply(image, 1.0, dtype=np.float64)", passes_visible=False,
           note="keeps 0..255: R grows by 255**4; the visible image is uint8"),
    Mutant("harris-trace-not-squared", "harris-response", "_harris",
           "return det - k * trace ** 2", "return det - k * trace", passes_visible=False,
           note="k times the trace, not its square"),
    Mutant("harris-float32-to-float64", "harris-response", "_unit_range",
           "work = image.astype(np.float32) if image.dtype == np.float16 else image",
           "work = image.astype(np.float64)", passes_visible=True,
           note="a float32 image comes back as float64; the visible image is uint8"),
    Mutant("harris-signed-not-clipped", "harris-response", "_unit_range",
           "np.maximum(scaled, -1.0, out=scaled)", "scaled", passes_visible=True,
           note="int16 -32768 becomes -32768/32767, not -1: only a signed image shows it"),
    # corner_peaks
    Mutant("peaks-window-too-small", "corner-peaks", "_peaks",
           "size = 2 * min_distance + 1", "size = min_distance + 1", passes_visible=True,
           note="a window of d + 1 instead of 2d + 1: on the visible map the spacing passes still drop the "
                "3.0 next to the 5.0; a neighbour farther than d / 2 but not stronger shows it"),
    Mutant("peaks-border-kept", "corner-peaks", "corner_peaks",
           "return _peaks(response, min_distance, threshold, check_bool(exclude_border, \"exclude_border\"))",
           "return _peaks(response, min_distance, threshold, False)", passes_visible=False,
           note="never excludes the border: the visible 9.0 on row 0 appears"),
    Mutant("peaks-at-or-above", "corner-peaks", "_peaks",
           "candidate = local_max & (response > threshold)", "candidate = local_max & (response >= threshold)",
           passes_visible=True, note="'>=' for the threshold: every visible window holds a peak, so no zero "
                                     "background pixel is a maximum; a maximum equal to threshold_abs shows it"),
    Mutant("peaks-one-spacing-pass", "corner-peaks", "_peaks",
           "for reach in (min_distance - 1, min_distance):", "for reach in (min_distance,):", passes_visible=True,
           note="one greedy pass at distance <= d: differs only on a plateau such as 1, 0, 1, 1 with d = 2"),
    Mutant("peaks-weakest-first", "corner-peaks", "_peaks",
           "order = np.argsort(-response[rows, cols], kind=\"stable\")",
           "order = np.argsort(response[rows, cols], kind=\"stable\")", passes_visible=False,
           note="ascending order: the corners come out weakest first"),
]
