"""Input checks shared by the reference functions.

Each check names the offending argument, so that a student calling the
reference (or reading its inlined copy) sees which input was wrong.
"""
import numpy as np


def _as_gray_levels(image, name="image"):
    """Return ``image`` as a 2-D integer ndarray of non-negative gray levels."""
    array = np.asarray(image)
    if array.ndim != 2:
        raise ValueError(f"{name} must be 2-D, got an array of shape {array.shape}")
    if array.dtype.kind not in "iu":
        raise TypeError(f"{name} must have an integer dtype, got {array.dtype}")
    if array.size == 0:
        raise ValueError(f"{name} must not be empty")
    if array.min() < 0:
        raise ValueError(f"{name} must not contain negative gray levels")
    return array


def _check_levels(levels, name="levels"):
    """Return ``levels`` as a Python int, rejecting non-integers and L < 2."""
    if isinstance(levels, (bool, np.bool_)) or not isinstance(levels, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {type(levels).__name__}")
    if levels < 2:
        raise ValueError(f"{name} must be at least 2, got {levels}")
    return int(levels)
