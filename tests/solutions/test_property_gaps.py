"""solutions.filtering.property_gaps: the table of section 3.3.4, measured.

Oracle: scipy.signal's full convolution and correlation (the same sums, in
another order), on small integer arrays so that every gap is exact.
"""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy import signal

from solutions.filtering import PROPERTIES, property_gaps


def scipy_gaps(f, g, h):
    f, g, h = (np.asarray(a, dtype=np.float64) for a in (f, g, h))
    later = lambda a: np.pad(a, [(1, 0)] * a.ndim)
    delta = np.ones((1,) * f.ndim)
    rows = []
    for op in (lambda a, b: signal.convolve(a, b, "full", method="direct"),
               lambda a, b: signal.correlate(a, b, "full", method="direct")):
        pairs = [(op(f, g), op(g, f)), (op(op(f, g), h), op(f, op(g, h))),
                 (op(f, g + h), op(f, g) + op(f, h)), (op(2 * f - 3 * h, g), 2 * op(f, g) - 3 * op(h, g)),
                 (op(later(f), g), later(op(f, g))), (op(f, delta), f)]
        rows.append([np.abs(a - b).max() for a, b in pairs])
    return np.array(rows)


def test_columns_are_the_six_properties():
    assert PROPERTIES == ("commutative", "associative", "distributive", "linear", "shift-invariant", "identity")


@pytest.mark.parametrize("shape", [(1,), (2,), (3,), (4,), (1, 1), (2, 2), (3, 3), (2, 4), (1, 5), (4, 1)])
def test_matches_scipy_signal_and_convolution_keeps_every_property(shape):
    rng = np.random.default_rng(sum(shape) * 7 + len(shape))
    f, g, h = (rng.integers(-5, 6, size=shape) for _ in range(3))
    gaps = property_gaps(f, g, h)
    assert gaps.shape == (2, 6) and gaps.dtype == np.float64
    np.testing.assert_array_equal(gaps, scipy_gaps(f, g, h))
    assert np.all(gaps[0] == 0)
    assert np.all(gaps[1, 2:] == 0)  # correlation: distributive, linear, shift-invariant, identity


def test_correlation_loses_commutativity_and_associativity_unless_symmetric():
    gaps = property_gaps([1, 2, 0], [0, 1, 3], [2, 0, 1])
    assert gaps[1, :2].tolist() == [7.0, 7.0]
    # Symmetric arrays: reversing changes nothing, so both gaps vanish.
    assert property_gaps([1, 2, 1], [3, 0, 3], [1, 1, 1])[1, :2].tolist() == [0.0, 0.0]


def test_integer_dtypes_never_wrap_around():
    # 2 f - 3 h in uint8 would wrap; the gaps are computed in float64.
    f, g, h = (np.array(v, np.uint8) for v in ([200, 3, 9], [1, 0, 4], [250, 7, 1]))
    np.testing.assert_array_equal(property_gaps(f, g, h), scipy_gaps(f, g, h))
    assert np.all(property_gaps(f, g, h)[:, 2:] == 0)


@given(st.integers(1, 2).flatmap(lambda nd: st.tuples(*[st.integers(1, 4)] * nd)).flatmap(
    lambda shape: st.tuples(*[arrays(np.float64, shape, elements=st.floats(-10, 10, width=32))] * 3)))
def test_float_gaps_of_kept_properties_are_rounding_only(fgh):
    gaps = property_gaps(*fgh)
    scale = max(1.0, max(float(np.abs(a).max()) for a in fgh)) ** 3 * 8 ** 3
    assert np.all(gaps[0] <= 1e-12 * scale)
    assert np.all(gaps[1, 2:] <= 1e-12 * scale)


@pytest.mark.parametrize("args, error, word", [
    (([1, 2], [1, 2, 3], [1, 2]), ValueError, "g"),
    (([1, 2], [1, 2], [1]), ValueError, "h"),
    (([[1, 2]], [1, 2], [1, 2]), ValueError, "g"),
    (([], [], []), ValueError, "f"),
    ((["a"], [1], [1]), TypeError, "f"),
    ((np.zeros((2, 2, 2)), np.zeros((2, 2, 2)), np.zeros((2, 2, 2))), ValueError, "f"),
])
def test_errors_name_the_argument(args, error, word):
    with pytest.raises(error, match=word):
        property_gaps(*args)
