"""Visible checks for CV Companion notebooks (released as ``cvc_checks.py``).

These run in your own kernel, at home, with no instructor files. They explain
what is wrong; the grade is decided afterwards on further cases.
"""
import numpy as np


class CheckFailed(AssertionError):
    """A visible check found a problem; the message says which."""


def _fail(message):
    raise CheckFailed(message)


def check_array_basics(result, *, shape, dtype=None, name="result"):
    """Check type, shape, dtype and NaN, with a message for the first problem."""
    if not isinstance(result, np.ndarray):
        _fail(f"{name} should be a numpy array, got {type(result).__name__}")
    if result.shape != tuple(shape):
        _fail(f"{name} has shape {result.shape}, expected {tuple(shape)}")
    if dtype is not None and result.dtype != dtype:
        _fail(f"{name} has dtype {result.dtype}, expected {np.dtype(dtype)}")
    if result.dtype.kind == "f" and np.isnan(result).any():
        _fail(f"{name} contains NaN")


def check_gray_mapping(function, image, *, levels, expected_mapping):
    """Run ``function(image, levels=levels)`` and name the first gray level mapped wrongly."""
    result = function(image, levels=levels)
    check_array_basics(result, shape=image.shape, dtype=image.dtype)
    for level in sorted(expected_mapping):
        got = np.unique(result[image == level])
        want = expected_mapping[level]
        if got.size != 1:
            _fail(f"pixels of gray level {level} were mapped to several levels {got.tolist()}; "
                  f"all should become {want}")
        if int(got[0]) != want:
            _fail(f"gray level {level} should map to {want}, got {int(got[0])}")
    print(f"OK: every gray level of the example maps as expected ({expected_mapping}).")


def check_table_shape(image, levels, counts, running_sum, mapped):
    """Check the form of a hand-made equalisation table, not its numbers."""
    if not isinstance(levels, (int, np.integer)) or levels < 2:
        _fail(f"levels should be an integer of at least 2, got {levels!r}")
    if levels <= int(np.max(image)):
        _fail(f"levels={levels} cannot hold the image's largest gray level")
    for name, row in [("counts", counts), ("running_sum", running_sum), ("mapped", mapped)]:
        if len(row) != levels:
            _fail(f"{name} should have one entry per gray level ({levels}), got {len(row)}")
        if not all(isinstance(v, (int, np.integer)) for v in row):
            _fail(f"{name} should hold integers only")
    if sum(counts) != np.size(image):
        _fail(f"counts should add up to the number of pixels ({np.size(image)}), got {sum(counts)}")
    if list(running_sum) != sorted(running_sum) or running_sum[-1] != np.size(image):
        _fail("running_sum should never decrease and should end at the number of pixels")
    if not all(0 <= v < levels for v in mapped) or list(mapped) != sorted(mapped):
        _fail("mapped should never decrease and stay within 0 .. levels-1")
    print("OK: the table has the right form; its numbers are graded later.")
