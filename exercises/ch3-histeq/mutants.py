"""Deliberately wrong solutions: single edits of the inlined reference.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    Mutant("round-half-even", "equalize-histogram",
           "np.floor(scaled + 0.5)", "np.round(scaled)", passes_visible=True,
           note="np.round rounds half to even: identical on the notes' image, wrong on a tie"),
    Mutant("levels-not-minus-one", "equalize-histogram",
           "(levels - 1) / total", "levels / total", passes_visible=False,
           note="scales by L instead of L - 1"),
    Mutant("cumsum-exclusive", "equalize-histogram",
           "running_sum = np.cumsum(counts)", "running_sum = np.cumsum(counts) - counts",
           passes_visible=False, note="running sum without the level itself"),
]
