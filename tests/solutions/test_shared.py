"""The shared building blocks: one rounding rule, one set of validators, the split of intensity.

Also the overflow rules of issue 8: nothing wraps around in a result that keeps
an integer image's dtype.
"""
import ast
import math
import re
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import solutions
from autograder.authoring import inline
from autograder.paths import EXERCISES
from solutions import costs, histogram, intensity, point_ops
from solutions._rounding import round_half_up
from solutions._validate import (check_fits_dtype, check_int, check_levels, check_levels_fit, check_positive,
                                 check_shape, is_int)

PACKAGE = Path(solutions.__file__).parent


# --- round_half_up: the one rounding rule ------------------------------------

def test_round_half_up_ties_go_up():
    assert round_half_up(np.array([-1.5, -0.5, 0.5, 1.5, 2.5, 2.49])).tolist() == [-1, 0, 1, 2, 3, 2]
    assert round_half_up(np.array([2.5], np.float32)).dtype == np.float32


@given(st.integers(-10_000, 10_000), st.integers(0, 6))
def test_round_half_up_matches_exact_rationals(num, power):
    # x = num / 2**power is exact in binary, and so is every tie: floor(x + 1/2) in rationals.
    x = Fraction(num, 2 ** power)
    assert round_half_up(num / 2 ** power) == math.floor(x + Fraction(1, 2))


def _code_files():
    return sorted(p for p in PACKAGE.glob("*.py"))


def test_half_up_rounding_is_written_only_in_round_half_up():
    """No ``+ 0.5``, ``np.round``, ``np.rint`` or ``np.around`` in code outside ``_rounding.py``."""
    offenders = []
    for path in _code_files():
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            half = (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add)
                    and any(isinstance(v, ast.Constant) and v.value == 0.5 for v in (node.left, node.right)))
            rounds = (isinstance(node, ast.Attribute) and node.attr in {"round", "rint", "around", "round_"})
            if (half and path.name != "_rounding.py") or rounds:
                offenders.append(f"{path.name}:{node.lineno}")
    assert offenders == []


# --- validators: written once, in _validate.py --------------------------------

def test_validators_live_only_in_validate():
    """The other modules define no check/as_ helper of their own and raise no type checks on ints."""
    for path in _code_files():
        if path.name == "_validate.py":
            continue
        text = path.read_text()
        tree = ast.parse(text)
        names = [n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)]
        assert not [n for n in names if re.match(r"_?(check|as)_", n)], path.name
        # "an int but not a bool" is is_int's job.
        assert "np.bool_" not in text or path.name == "_validate.py", path.name


@pytest.mark.parametrize("value", [True, np.bool_(True), 2.0, "2", None])
def test_check_int_refuses_non_integers_and_names_the_argument(value):
    assert not is_int(value)
    with pytest.raises(TypeError, match="levels"):
        check_levels(value)


@pytest.mark.parametrize("value", [2, np.int8(2), np.uint64(2)])
def test_check_int_accepts_numpy_integers_as_python_ints(value):
    assert type(check_int(value, "n")) is int and check_levels(value) == 2


def test_check_int_minimum_and_positive_name_the_argument():
    with pytest.raises(ValueError, match="levels must be at least 2, got 1"):
        check_levels(1)
    with pytest.raises(ValueError, match="sigma"):
        check_positive(0, "sigma")
    with pytest.raises(ValueError, match="gamma"):
        check_positive(float("inf"), "gamma")
    with pytest.raises(ValueError, match="shape"):
        check_shape((3, True))


def test_dtype_fit_names_the_argument():
    assert check_fits_dtype(np.uint8, 0.0, 255.0, "out_range") == (0, 255)
    with pytest.raises(ValueError, match="out_range"):
        check_fits_dtype(np.uint8, 0, 256, "out_range")
    check_levels_fit(128, np.int8)
    with pytest.raises(ValueError, match="levels 256"):
        check_levels_fit(256, np.int8)


# --- overflow (issue 8): results kept in the image's dtype never wrap ------------

def test_equalize_refuses_levels_that_do_not_fit_the_dtype():
    # Before: [[-128, -1]], the levels 128 and 255 wrapped around in int8.
    with pytest.raises(ValueError, match="levels"):
        intensity.equalize_histogram(np.array([[0, 100]], np.int8), levels=256)
    with pytest.raises(ValueError, match="levels"):
        intensity.equalize_histogram(np.array([[0, 100]], np.uint8), levels=257)
    out = intensity.equalize_histogram(np.array([[0, 100]], np.int8), levels=128)
    assert out.dtype == np.int8 and out.tolist() == [[64, 127]]


def test_equalize_levels_fitting_the_dtype_exactly_still_work():
    image = np.array([[0, 255]], np.uint8)
    assert intensity.equalize_histogram(image, levels=256).tolist() == [[128, 255]]


def test_gamma_refuses_levels_that_do_not_fit_the_dtype():
    # Before: 32, the level 288 wrapped around in uint8.
    with pytest.raises(ValueError, match="levels"):
        intensity.gamma_correct(np.array([[255]], np.uint8), levels=1024)
    out = intensity.gamma_correct(np.array([[255]], np.uint16), levels=1024)
    # 1023 * (255 / 1023) ** (1 / 2.2) = 544.2...: in uint16 it fits.
    assert out.dtype == np.uint16 and out.tolist() == [[544]]


@pytest.mark.parametrize("gain, bias, want", [
    (np.uint8(2), 0, [[255, 20]]),  # before: 200 * 2 wrapped to 144
    (2, np.uint8(100), [[255, 120]]),
    (np.uint8(2), np.uint8(100), [[255, 120]]),
    (np.array([2], np.uint8), np.array([100], np.uint8), [[255, 120]]),
    (np.float32(0.5), np.int64(0), [[100, 5]]),
])
def test_gain_bias_numpy_parameters_never_wrap(gain, bias, want):
    out = intensity.adjust_gain_bias(np.array([[200, 10]], np.uint8), gain=gain, bias=bias)
    assert out.dtype == np.uint8 and out.tolist() == want


def test_gain_bias_int16_image_with_numpy_parameters():
    image = np.array([[-300, 300]], np.int16)
    out = intensity.adjust_gain_bias(image, gain=np.int16(200), bias=np.int16(1), out_range=(-32768, 32767))
    assert out.dtype == np.int16 and out.tolist() == [[-32768, 32767]]


# --- the split of intensity: every dotted path still resolves ---------------------

def test_intensity_re_exports_the_split_modules():
    for module in (histogram, point_ops, costs):
        for name in dir(module):
            obj = getattr(module, name)
            if callable(obj) and getattr(obj, "__module__", None) == module.__name__ and not name.startswith("_"):
                assert getattr(intensity, name) is obj, name


def test_every_reference_of_a_solution_cell_resolves_and_inlines():
    references = set()
    for md in EXERCISES.glob("*/*.md"):
        references |= set(re.findall(r"reference: (solutions\.[\w.]+)", md.read_text()))
    assert references
    for dotted in sorted(references):
        function = inline.resolve(dotted)
        namespace = {}
        exec(compile(inline.closure(dotted), dotted, "exec"), namespace)
        assert callable(namespace[function.__name__]), dotted
