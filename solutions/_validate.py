"""Input checks shared by the reference functions: each written once, here.

Every check names the offending argument, so that a student calling the
reference (or reading its inlined copy) sees which input was wrong. Each
returns the validated value (an ndarray, a Python ``int`` or ``float``), so a
public function reads ``levels = check_levels(levels)`` and then works with
plain values. ``TypeError`` means the kind of the value is wrong (a float where
an integer is needed, a string), ``ValueError`` that its value is.
"""
import numpy as np

# --- arrays ------------------------------------------------------------------


def as_gray_levels(image, name="image"):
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


def as_real_array(value, name, ndims=(1, 2), *, kinds="biuf", finite=False):
    """Return ``value`` as a non-empty ndarray of one of the dtype ``kinds`` with an allowed ndim.

    ``kinds`` are numpy's dtype kinds ("b" bool, "i"/"u" integers, "f" floats);
    nothing is cast. With ``finite``, NaN and infinity are refused too.
    """
    array = np.asarray(value)
    if array.dtype.kind not in kinds:
        what = "real numbers" if "b" in kinds else "integer or floating-point numbers"
        raise TypeError(f"{name} must hold {what}, got dtype {array.dtype}")
    if array.ndim not in ndims:
        raise ValueError(f"{name} must have {' or '.join(map(str, ndims))} dimensions, "
                         f"got an array of shape {array.shape}")
    if array.size == 0:
        raise ValueError(f"{name} must not be empty, got shape {array.shape}")
    if finite and array.dtype.kind == "f" and not np.isfinite(array).all():
        raise ValueError(f"{name} must not contain NaN or infinity")
    return array


def as_intensity_image(image, name="image", ndims=(2, 3)):
    """Return ``image`` as a non-empty, finite ndarray of integer or floating intensities.

    Gray (2-D) or colour channels (3-D) by default; booleans, complex numbers
    and objects are refused, and no dtype is cast.
    """
    return as_real_array(image, name, ndims, kinds="iuf", finite=True)


def as_matching_arrays(first, second, names=("image", "kernel")):
    """Return two real, non-empty arrays with the same ndim (1 or 2), named ``names``."""
    first = as_real_array(first, names[0])
    second = as_real_array(second, names[1])
    if first.ndim != second.ndim:
        raise ValueError(f"{names[1]} must have the same number of dimensions as {names[0]} "
                         f"({first.ndim}), got {second.ndim}")
    return first, second


def as_directions(value, name):
    """Return ``value`` as a finite real ndarray of shape (..., 3): vectors (x, y, z) on the last axis.

    Nothing is cast or normalised; any number of leading axes is allowed.
    """
    array = as_real_array(value, name, ndims=tuple(range(1, 33)), kinds="iuf", finite=True)
    if array.shape[-1] != 3:
        raise ValueError(f"{name} must have 3 components (x, y, z) along its last axis, "
                         f"got an array of shape {array.shape}")
    return array


def as_coefficient(value, shape, name):
    """A finite scalar or array that broadcasts to ``shape`` without changing it.

    Returned in a wide floating dtype (float64, or longer), so that arithmetic
    with an integer image never wraps around, whatever the value's own dtype
    (a ``np.uint8(2)`` gain included).
    """
    array = np.asarray(value)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be a real number or array, got dtype {array.dtype}")
    if not np.isfinite(array).all():
        raise ValueError(f"{name} must be finite")
    try:
        full = np.broadcast_shapes(array.shape, shape)
    except ValueError:
        full = None
    if full != tuple(shape):
        raise ValueError(f"{name} of shape {array.shape} does not broadcast to the image shape {shape}")
    return array.astype(np.result_type(array.dtype, np.float64))


# --- scalars -----------------------------------------------------------------


def is_int(value):
    """True for a Python or numpy integer; False for a bool and anything else."""
    return isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_))


def check_int(value, name, *, minimum=None):
    """Return ``value`` as a Python int, refusing bools, floats and values below ``minimum``."""
    if not is_int(value):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    if minimum is not None and value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {value}")
    return int(value)


def check_levels(levels, name="levels"):
    """Return the number of gray levels L as a Python int, at least 2."""
    return check_int(levels, name, minimum=2)


def check_finite_number(value, name):
    """Return ``value`` as a float if it is a finite real number (not a bool)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    if not np.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return float(value)


def check_nonnegative(value, name):
    """Return ``value`` as a float if it is a finite real number of at least 0."""
    value = check_finite_number(value, name)
    if value < 0:
        raise ValueError(f"{name} must be at least 0, got {value}")
    return value


def check_positive(value, name):
    """Return ``value`` as a float if it is a finite real number above zero."""
    value = check_finite_number(value, name)
    if value <= 0:
        raise ValueError(f"{name} must be above 0, got {value}")
    return value


def check_interval(value, name):
    """Return ``value`` as a pair of floats ``(low, high)`` with ``low < high``."""
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise TypeError(f"{name} must be a pair (low, high), got {value!r}")
    low = check_finite_number(value[0], name)
    high = check_finite_number(value[1], name)
    if not low < high:
        raise ValueError(f"{name} must have low < high, got {tuple(value)}")
    return low, high


def check_choice(value, name, choices):
    """Return ``value`` if it is one of the strings ``choices``, else raise naming ``name``."""
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name} must be one of {list(choices)}, got {value!r}")
    return value


def check_bool(value, name):
    """Return ``value`` as a Python bool if it is ``True`` or ``False`` (numpy's included)."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def check_shape(shape, name="shape"):
    """Return an image size ``(M, N)`` as two positive Python ints."""
    if not isinstance(shape, (tuple, list)) or len(shape) != 2:
        raise TypeError(f"{name} must be a pair (M, N), got {shape!r}")
    if not all(is_int(n) and n >= 1 for n in shape):
        raise ValueError(f"{name} must hold two positive integers, got {tuple(shape)}")
    return int(shape[0]), int(shape[1])


# --- ranges ------------------------------------------------------------------


def check_within(image, low, high, name="image", *, context=""):
    """Raise unless every value of ``image`` lies in ``[low, high]``.

    The scan is skipped when the dtype cannot hold anything outside.
    ``context`` is appended to the interval in the message, e.g. which
    argument set the bounds.
    """
    if image.dtype.kind in "iu":
        info = np.iinfo(image.dtype)
        if info.min >= low and info.max <= high:
            return
    if image.min() < low or image.max() > high:
        raise ValueError(f"{name} values must lie in [{low:g}, {high:g}]{context}, "
                         f"got [{image.min():g}, {image.max():g}]")


def check_gray_levels_within(image, levels):
    """Validate ``levels`` (L >= 2) and that every value of ``image`` lies in ``[0, L - 1]``.

    Returns L as a Python int.
    """
    levels = check_levels(levels)
    check_within(image, 0, levels - 1, context=f" for levels={levels}")
    return levels


def check_fits_dtype(dtype, low, high, name, *, shown=None):
    """Return ``(low, high)`` as Python ints if both are whole and fit the integer ``dtype``.

    ``shown`` is how the message writes the value (by default the pair).
    """
    info = np.iinfo(dtype)
    shown = (low, high) if shown is None else shown
    if low != int(low) or high != int(high):
        raise ValueError(f"{name} must hold whole numbers for an image of dtype {dtype}, got {shown}")
    if low < info.min or high > info.max:
        raise ValueError(f"{name} {shown} does not fit the image dtype {dtype} [{info.min}, {info.max}]")
    return int(low), int(high)


def check_levels_fit(levels, dtype):
    """Raise unless the levels ``0 .. L-1`` fit an integer image's ``dtype``.

    A result kept in the image's dtype would otherwise wrap around: ``L = 256``
    in an ``int8`` image would turn level 255 into -1.
    """
    check_fits_dtype(dtype, 0, levels - 1, "levels", shown=f"{levels} (top level {levels - 1})")


# --- colour channels, blocks and image pairs (chapter 2, sections 2.7-2.8) ---------------


def as_channels(value, name, channels=3):
    """Return ``value`` as a finite real ndarray with ``channels`` values on its last axis.

    Any number of leading axes is allowed (one pixel, a list of pixels, an
    image); integer or floating dtypes only, nothing cast.
    """
    array = as_real_array(value, name, tuple(range(1, 33)), kinds="iuf", finite=True)
    if array.shape[-1] != channels:
        raise ValueError(f"{name} must have {channels} channels along its last axis, "
                         f"got an array of shape {array.shape}")
    return array


def as_square_blocks(value, name):
    """Return ``value`` as a finite real ndarray of square blocks on its last two axes, ``(..., n, n)``."""
    array = as_real_array(value, name, tuple(range(2, 33)), kinds="iuf", finite=True)
    if array.shape[-1] != array.shape[-2]:
        raise ValueError(f"{name} must be square blocks (..., n, n), got an array of shape {array.shape}")
    return array


def as_same_shape(first, second, names):
    """Return two non-empty real arrays (bool, int or float) of one shape, named ``names``.

    NaN is not looked for here: a caller that reduces the two arrays can
    detect it in the result, at no extra pass.
    """
    first = as_real_array(first, names[0], tuple(range(1, 33)), kinds="biuf")
    second = as_real_array(second, names[1], tuple(range(1, 33)), kinds="biuf")
    if first.shape != second.shape:
        raise ValueError(f"{names[1]} must have the shape of {names[0]} {first.shape}, got {second.shape}")
    return first, second


def check_fraction_dtype(array, name):
    """Refuse integer dtypes other than uint8 and uint16, whose reading as fractions would be ambiguous."""
    if array.dtype.kind in "iu" and array.dtype not in (np.uint8, np.uint16):
        raise TypeError(f"{name} must be float fractions in [0, 1], or a uint8 or uint16 image, "
                        f"got dtype {array.dtype} (a list of Python ints is int64: write fractions "
                        f"such as 0.5, or make it np.uint8)")
