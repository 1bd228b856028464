"""The one rounding rule of the reference: half up, ``floor(x + 0.5)``.

"Round to the nearest integer" means half up everywhere in CV Companion, so
that 2.5 becomes 3 and -2.5 becomes -2. ``np.round`` rounds half to even and
``np.rint`` likewise; neither is used.
"""
import numpy as np


def round_half_up(x):
    """Round to the nearest integer, ties upwards: ``floor(x + 0.5)``.

    Parameters
    ----------
    x : float or array_like of float
        Values to round. Integers pass through unchanged (as floats).

    Returns
    -------
    rounded : float64 or ndarray
        The nearest integers, still of a floating dtype (float64 for integer
        or float64 input, the input's own float dtype otherwise); cast them
        where an integer dtype is wanted.

    See Also
    --------
    solutions.sampling.quantize : Rounds real intensities to L levels with this rule.

    Examples
    --------
    >>> round_half_up(np.array([0.5, 1.5, 2.5, -0.5, 2.4])).tolist()
    [1.0, 2.0, 3.0, 0.0, 2.0]
    """
    return np.floor(x + 0.5)
