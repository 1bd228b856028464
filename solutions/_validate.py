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
    # An unsigned dtype cannot hold a negative level: skip the scan then.
    if array.dtype.kind == "i" and array.min() < 0:
        raise ValueError(f"{name} must not contain negative gray levels")
    return array


def _check_levels(levels, name="levels"):
    """Return ``levels`` as a Python int, rejecting non-integers and L < 2."""
    if isinstance(levels, (bool, np.bool_)) or not isinstance(levels, (int, np.integer)):
        raise TypeError(f"{name} must be an integer, got {type(levels).__name__}")
    if levels < 2:
        raise ValueError(f"{name} must be at least 2, got {levels}")
    return int(levels)


def _as_real_array(value, name, ndims=(1, 2)):
    """Return ``value`` as a non-empty ndarray of real numbers with an allowed ndim."""
    array = np.asarray(value)
    if array.dtype.kind not in "biuf":
        raise TypeError(f"{name} must hold real numbers, got dtype {array.dtype}")
    if array.ndim not in ndims:
        raise ValueError(f"{name} must have {' or '.join(map(str, ndims))} dimensions, "
                         f"got an array of shape {array.shape}")
    if array.size == 0:
        raise ValueError(f"{name} must not be empty, got shape {array.shape}")
    return array


def _as_image_and_kernel(image, kernel):
    """Return ``image`` and ``kernel`` as real, non-empty arrays of the same ndim (1 or 2)."""
    image = _as_real_array(image, "image")
    kernel = _as_real_array(kernel, "kernel")
    if image.ndim != kernel.ndim:
        raise ValueError(f"kernel must have the same number of dimensions as image "
                         f"({image.ndim}), got {kernel.ndim}")
    return image, kernel


def _check_choice(value, name, choices):
    """Return ``value`` if it is one of ``choices``, else raise naming ``name``."""
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} must be one of {list(choices)}, got {value!r}")
    return value


def _check_positive(value, name):
    """Return ``value`` as a float if it is a finite number above zero."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    if not np.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be finite and above 0, got {value}")
    return float(value)


def _as_intensity_image(image, name="image", ndims=(2, 3)):
    """Return ``image`` as a non-empty, finite, real ndarray (gray or colour channels).

    Integer and floating dtypes are accepted as they are (no cast); booleans,
    complex numbers and objects are refused.
    """
    array = np.asarray(image)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must have an integer or floating dtype, got {array.dtype}")
    if array.ndim not in ndims:
        raise ValueError(f"{name} must have {' or '.join(map(str, ndims))} dimensions, "
                         f"got an array of shape {array.shape}")
    if array.size == 0:
        raise ValueError(f"{name} must not be empty")
    if array.dtype.kind == "f" and not np.isfinite(array).all():
        raise ValueError(f"{name} must not contain NaN or infinity")
    return array


def _check_finite_number(value, name):
    """Return ``value`` as a float if it is a finite real number (not a bool)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return float(value)


def _check_interval(value, name):
    """Return ``value`` as a pair of floats ``(low, high)`` with ``low < high``."""
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise TypeError(f"{name} must be a pair (low, high), got {value!r}")
    low = _check_finite_number(value[0], name)
    high = _check_finite_number(value[1], name)
    if not low < high:
        raise ValueError(f"{name} must have low < high, got {tuple(value)}")
    return low, high
