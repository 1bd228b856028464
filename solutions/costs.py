"""The cost of local and global operations (chapter 3, sections 3.2.4-3.2.5).

A point operation reads one pixel per output pixel, a local (neighbourhood)
operation the p**2 pixels of a p x p window, and a global operation every
pixel of the image. The functions count multiply-adds exactly, as Python ints.
"""
from ._validate import check_shape, is_int


def neighbourhood_cost(shape, *, size):
    """Multiply-adds of a ``size`` x ``size`` neighbourhood operation: ``M N p**2``.

    Each of the M N output pixels is a weighted sum of the p**2 input pixels
    of its neighbourhood: p**2 multiply-adds per pixel (borders padded).

    Parameters
    ----------
    shape : (int, int)
        The image size (M, N) = (rows, columns).
    size : int
        The side p of the neighbourhood, at least 1.

    Returns
    -------
    cost : int
        ``M * N * p**2`` (a Python int, exact).

    See Also
    --------
    global_cost : The cost when every output depends on every input.
    solutions.filtering.correlate : A neighbourhood operation of this cost.

    References
    ----------
    .. [1] Lecture notes, section 3.2.4 (local operations): the work per
           pixel grows as p**2 for a p x p neighbourhood.

    Examples
    --------
    >>> neighbourhood_cost((100, 200), size=3)
    180000
    """
    rows, cols = check_shape(shape)
    if not is_int(size) or size < 1:
        raise ValueError(f"size must be a positive integer, got {size!r}")
    return rows * cols * int(size) ** 2


def global_cost(shape):
    """Multiply-adds of a direct global operation: ``(M N)**2``.

    In a global operation, such as the 2-D discrete Fourier transform computed
    from its definition, each of the M N outputs is a weighted sum of all M N
    inputs.

    Parameters
    ----------
    shape : (int, int)
        The image size (M, N) = (rows, columns).

    Returns
    -------
    cost : int
        ``(M * N)**2`` (a Python int, exact).

    See Also
    --------
    neighbourhood_cost : The cost of a p x p local operation.

    References
    ----------
    .. [1] Lecture notes, section 3.2.5 (global operations).

    Examples
    --------
    >>> global_cost((10, 20))
    40000
    """
    rows, cols = check_shape(shape)
    return (rows * cols) ** 2
