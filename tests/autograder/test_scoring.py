"""The trusted comparison on forged, truncated and racing answer files."""
import json

import numpy as np
import pytest

from autograder.cases import write_expected
from autograder.scoring import compare_array, judge_case


@pytest.fixture
def dirs(tmp_path):
    answer, expected = tmp_path / "answer", tmp_path / "expected"
    answer.mkdir()
    write_expected(expected, np.arange(4, dtype=np.uint8), exact_dtype=True)
    return answer, expected


def record(answer, **fields):
    (answer / "result.json").write_text(json.dumps(fields))


def test_a_correct_answer_passes(dirs):
    answer, expected = dirs
    record(answer, status="ok", structure="single")
    np.save(answer / "0.npy", np.arange(4, dtype=np.uint8), allow_pickle=False)
    assert judge_case(answer, expected) is None


@pytest.mark.parametrize("content, message", [
    (b"", "could not be read safely"),  # a thread truncated it mid-write (EOFError)
    (b"garbage", "could not be read safely"),
    (None, "could not be read safely"),  # no file at all
])
def test_unreadable_answer_files_fail_without_crashing(dirs, content, message):
    answer, expected = dirs
    record(answer, status="ok", structure="single")
    if content is not None:
        (answer / "0.npy").write_bytes(content)
    assert message in judge_case(answer, expected)


def test_a_pickled_object_array_is_refused(dirs):
    answer, expected = dirs
    record(answer, status="ok", structure="single")
    np.save(answer / "0.npy", np.array([object()] * 4), allow_pickle=True)
    assert "could not be read safely" in judge_case(answer, expected)


@pytest.mark.parametrize("text", ["[1, 2", "[1, 2]", '"ok"', "{}"])
def test_forged_records_never_pass(dirs, text):
    answer, expected = dirs
    (answer / "result.json").write_text(text)
    assert judge_case(answer, expected) is not None


def test_student_text_is_never_echoed(dirs):
    answer, expected = dirs
    record(answer, status="error", error="SecretError: 1 2 3 4")
    assert judge_case(answer, expected) == "raised an exception"
    record(answer, status="unsupported", error="hidden values 1 2 3")
    assert "hidden" not in judge_case(answer, expected)


@pytest.mark.parametrize("got, problem", [
    (np.arange(4, dtype=np.int64), "dtype"),
    (np.arange(5, dtype=np.uint8), "shape"),
    (np.array([0, 1, 2, 4], dtype=np.uint8), "values differ"),
])
def test_compare_array_names_the_problem(got, problem):
    want = np.arange(4, dtype=np.uint8)
    assert problem in compare_array(got, want, exact_dtype=True, rtol=0, atol=0)


def test_nan_and_inf_are_checked():
    want = np.array([1.0, np.inf])
    assert "NaN" in compare_array(np.array([np.nan, np.inf]), want, exact_dtype=False, rtol=1e-7, atol=0)
    assert "inf" in compare_array(np.array([np.inf, np.inf]), want, exact_dtype=False, rtol=1e-7, atol=0)
    assert compare_array(np.array([1.0, np.inf]), want, exact_dtype=False, rtol=1e-7, atol=0) is None
