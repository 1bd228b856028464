"""Deliberately wrong solutions: single edits of the inlined reference.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
Each edit is made inside the one function named by its third field, a helper
nested in the inlined ``equalize_histogram``.
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    Mutant("round-half-even", "equalize-histogram", "_equalization_columns",
           "round_half_up(scaled)", "np.round(scaled)", passes_visible=False,
           note="np.round rounds half to even: the visible 2x2 tie shows it"),
    Mutant("total-of-a-square", "equalize-histogram", "_equalization_columns",
           "total = image.size", "total = image.shape[0] ** 2", passes_visible=True,
           note="counts M * M pixels: right for the square visible images, wrong for M x N ones"),
    Mutant("levels-not-minus-one", "equalize-histogram", "_equalization_columns",
           "(levels - 1) / total", "levels / total", passes_visible=False,
           note="scales by L instead of L - 1"),
    Mutant("cumsum-exclusive", "equalize-histogram", "_equalization_columns",
           "running_sum = np.cumsum(counts)", "running_sum = np.cumsum(counts) - counts",
           passes_visible=False, note="running sum without the level itself"),
]
