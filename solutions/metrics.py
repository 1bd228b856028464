"""Measuring compression quality (chapter 2, section 2.8.1): MSE (2.15), RMS (2.16) and PSNR (2.17).

The three compare an original image ``I`` with its compressed counterpart
``I_hat`` of the same shape, pixel by pixel (every channel of a colour image
counts as its own sample). :func:`psnr` picks its peak value as
``skimage.metrics.peak_signal_noise_ratio`` does.
"""
import warnings

import numpy as np

from ._validate import as_same_shape, check_positive

def _mse(image_true, image_test):
    """Mean of the squared differences, computed in float64 (exact differences for any integer dtype)."""
    # Squared in place and summed pairwise: no BLAS call, whose threads stall on a busy machine.
    difference = np.subtract(image_true, image_test, dtype=np.float64)
    np.square(difference, out=difference)
    return float(difference.sum() / difference.size)


def _checked_mse(image_true, image_test):
    """:func:`_mse`, refusing NaN or infinity in either image (only then are they looked for)."""
    error = _mse(image_true, image_test)
    if not np.isfinite(error):
        for name, image in (("image_true", image_true), ("image_test", image_test)):
            if image.dtype.kind == "f" and not np.isfinite(image).all():
                raise ValueError(f"{name} must not contain NaN or infinity")
    return error


def mse(image_true, image_test):
    """The mean squared error (2.15): ``(1 / n) sum (I(x) - I_hat(x))^2`` over all n samples.

    Parameters
    ----------
    image_true : array_like of bool, int or float
        The original image I, any shape.
    image_test : array_like, the shape of ``image_true``
        The compressed (or otherwise changed) image I_hat.

    Returns
    -------
    mse : float
        In squared intensity units; the differences are taken in float64, so
        integer images never wrap around.

    See Also
    --------
    rmse : Its square root (2.16).
    psnr : The same error on a logarithmic scale (2.17).

    References
    ----------
    .. [1] Lecture notes, section 2.8.1 (the equation numbered (2.15) in the book).

    Examples
    --------
    >>> mse(np.array([[0, 10]], dtype=np.uint8), np.array([[3, 6]], dtype=np.uint8))
    12.5
    """
    return _checked_mse(*as_same_shape(image_true, image_test, ("image_true", "image_test")))


def rmse(image_true, image_test):
    """The root mean square error (2.16): ``sqrt(MSE)``, in the images' intensity units.

    Parameters
    ----------
    image_true, image_test : array_like of the same shape
        As in :func:`mse`.

    Returns
    -------
    rms : float

    See Also
    --------
    mse : The mean squared error (2.15).

    References
    ----------
    .. [1] Lecture notes, section 2.8.1, equation (2.16).

    Examples
    --------
    >>> round(rmse([[0.0, 0.0]], [[3.0, 4.0]]), 4)     # sqrt(12.5)
    3.5355
    """
    return float(np.sqrt(_checked_mse(*as_same_shape(image_true, image_test, ("image_true", "image_test")))))


def _default_data_range(image_true):
    """The peak I_max as scikit-image chooses it, from image_true's dtype and sign."""
    if image_true.dtype.kind == "b":
        return 1.0
    if image_true.dtype.kind == "u":
        return float(np.iinfo(image_true.dtype).max)
    if image_true.dtype.kind == "i":
        low, high = np.iinfo(image_true.dtype).min, np.iinfo(image_true.dtype).max
    else:
        low, high = -1, 1
    true_min, true_max = image_true.min(), image_true.max()
    if not (np.isfinite(true_min) and np.isfinite(true_max)):
        raise ValueError("image_true must not contain NaN or infinity")
    if true_max > high or true_min < low:
        raise ValueError(f"image_true has values in [{true_min:g}, {true_max:g}], outside the range "
                         f"[{low}, {high}] expected for its dtype {image_true.dtype}; give data_range")
    return float(high) if true_min >= 0 else float(high) - float(low)


def _psnr(image_true, image_test, data_range):
    error = _checked_mse(image_true, image_test)
    if error == 0:
        return float("inf")
    return float(10.0 * np.log10(data_range ** 2 / error))


def psnr(image_true, image_test, *, data_range=None):
    """The peak signal-to-noise ratio (2.17): ``10 log10(I_max^2 / MSE)``, in decibels.

    ``I_max`` is ``data_range``. When it is not given it is chosen as
    ``skimage.metrics.peak_signal_noise_ratio`` does, from ``image_true``:

    * unsigned integers: the dtype's maximum (255 for ``uint8``);
    * signed integers: the dtype's maximum when ``image_true`` has no
      negative value (127 for ``int8``), otherwise the dtype's whole range
      (255 for ``int8``);
    * floats: 1 when ``image_true`` has no negative value, otherwise 2 (the
      range [-1, 1]); values outside [-1, 1] raise ``ValueError``;
    * bool: 1.

    If the two dtypes differ, a warning says that ``image_true``'s is used.

    Parameters
    ----------
    image_true : array_like of bool, int or float
        The original image, any shape; finite.
    image_test : array_like, the shape of ``image_true``
        The compressed image.
    data_range : float, optional
        ``I_max``, above 0.

    Returns
    -------
    psnr : float
        In dB; ``inf`` for identical images (the MSE is 0).

    See Also
    --------
    mse : The mean squared error (2.15).
    rmse : ``I_max / RMS`` is the amplitude ratio of the second form of (2.17).

    References
    ----------
    .. [1] Lecture notes, section 2.8.1, equation (2.17).

    Examples
    --------
    >>> a = np.array([[50, 100], [150, 200]], dtype=np.uint8)
    >>> round(psnr(a, a + np.uint8(5)), 4)     # MSE 25: 10 log10(255^2 / 25)
    34.1514
    >>> psnr(a, a)
    inf
    """
    image_true, image_test = as_same_shape(image_true, image_test, ("image_true", "image_test"))
    if data_range is None:
        if image_true.dtype != image_test.dtype:
            warnings.warn("image_true and image_test have different dtypes: "
                          "data_range is set from image_true's", UserWarning, stacklevel=2)
        data_range = _default_data_range(image_true)
    else:
        data_range = check_positive(data_range, "data_range")
    return _psnr(image_true, image_test, data_range)
