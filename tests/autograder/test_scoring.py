"""The trusted side on forged, truncated, racing and hostile answer files.

``read_collected`` is the only reader of what the kernel wrote; ``judge_answer``
turns an answer into a verdict. Each test builds a tiny answers folder by hand.
"""
import json
import os

import numpy as np
import pytest

from autograder.formats.answers import Answer, ReadLimits, read_collected
from autograder.formats.hidden import write_expected
from autograder.grading.scoring import compare_array, judge_answer

PLAN = [{"test": "t", "kind": "call", "cases": ["c00"]}]


@pytest.fixture
def dirs(tmp_path):
    answers, expected = tmp_path / "answers", tmp_path / "expected"
    (answers / "t" / "c00").mkdir(parents=True)
    write_expected(expected, np.arange(4, dtype=np.uint8), exact_dtype=True)
    return answers, expected


def case(answers):
    return answers / "t" / "c00"


def record(answers, **fields):
    (case(answers) / "result.json").write_text(json.dumps(fields))


def verdict(answers, expected, limits=ReadLimits()):
    return judge_answer(read_collected(answers, PLAN, limits)["t"]["c00"], expected)


def ok_answer(answers, value=np.arange(4, dtype=np.uint8)):
    record(answers, status="ok", structure="single", parts=1)
    np.save(case(answers) / "0.npy", value, allow_pickle=False)


def test_a_correct_answer_passes(dirs):
    answers, expected = dirs
    ok_answer(answers)
    assert verdict(answers, expected) is None


@pytest.mark.parametrize("content", [b"", b"garbage", None])
def test_unreadable_answer_files_fail_without_crashing(dirs, content):
    answers, expected = dirs
    record(answers, status="ok", structure="single", parts=1)
    if content is not None:
        (case(answers) / "0.npy").write_bytes(content)
    assert "could not be read safely" in verdict(answers, expected)


def test_a_symlink_to_the_expected_value_is_never_followed(dirs):
    answers, expected = dirs
    record(answers, status="ok", structure="single", parts=1)
    (case(answers) / "0.npy").symlink_to(expected / "0.npy")
    assert (case(answers) / "0.npy").read_bytes()  # the link itself works for anyone who follows it
    assert "could not be read safely" in verdict(answers, expected)


def test_a_symlinked_case_folder_is_refused(dirs, tmp_path):
    answers, expected = dirs
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (elsewhere / "result.json").write_text(json.dumps({"status": "ok", "structure": "single", "parts": 1}))
    (elsewhere / "0.npy").symlink_to(expected / "0.npy")
    os.rename(case(answers), tmp_path / "gone")
    case(answers).symlink_to(elsewhere)
    assert "no answer was collected" in verdict(answers, expected)


def test_a_hard_link_is_refused(dirs):
    answers, expected = dirs
    ok_answer(answers)
    os.link(case(answers) / "0.npy", case(answers).parent / "second-name")
    assert "could not be read safely" in verdict(answers, expected)


def test_a_fifo_never_blocks_the_reader(dirs):
    answers, expected = dirs
    record(answers, status="ok", structure="single", parts=1)
    os.mkfifo(case(answers) / "0.npy")
    assert "could not be read safely" in verdict(answers, expected)


def test_a_link_to_dev_zero_is_refused(dirs):
    answers, expected = dirs
    record(answers, status="ok", structure="single", parts=1)
    (case(answers) / "0.npy").symlink_to("/dev/zero")
    assert "could not be read safely" in verdict(answers, expected)


def test_files_over_the_cap_are_refused(dirs):
    answers, expected = dirs
    ok_answer(answers, np.zeros(10_000, dtype=np.uint8))
    assert "could not be read safely" in verdict(answers, expected, ReadLimits(file_bytes=1000))


def test_the_folder_total_is_capped(dirs):
    answers, expected = dirs
    ok_answer(answers, np.zeros(4, dtype=np.uint8))
    assert "could not be read safely" in verdict(answers, expected, ReadLimits(total_bytes=50))


def test_a_pickled_object_array_is_refused(dirs):
    answers, expected = dirs
    record(answers, status="ok", structure="single", parts=1)
    np.save(case(answers) / "0.npy", np.array([object()] * 4), allow_pickle=True)
    assert "could not be read safely" in verdict(answers, expected)


def test_a_structured_dtype_never_reaches_a_message(dirs):
    answers, expected = dirs
    # The field name could be a hidden input spelled out.
    value = np.zeros(4, dtype=[("c00_12_250_7", np.uint8)])
    record(answers, status="ok", structure="single", parts=1)
    np.save(case(answers) / "0.npy", value, allow_pickle=False)
    message = verdict(answers, expected)
    assert message == "an answer must be a numpy array or number"


@pytest.mark.parametrize("text", ["[1, 2", "[1, 2]", '"ok"', "{}", '{"status": "ok", "parts": 99}'])
def test_forged_records_never_pass(dirs, text):
    answers, expected = dirs
    (case(answers) / "result.json").write_text(text)
    assert verdict(answers, expected) is not None


def test_student_text_is_never_echoed(dirs):
    answers, expected = dirs
    record(answers, status="error", error="SecretError: 1 2 3 4")
    assert verdict(answers, expected) == "raised an exception"
    record(answers, status="error", error="c00_12_250_7")  # an identifier, but not a known exception
    assert verdict(answers, expected) == "raised an exception"
    record(answers, status="unsupported", error="hidden values 1 2 3")
    assert "hidden" not in verdict(answers, expected)


def test_a_banned_marker_voids_even_a_right_answer(dirs):
    answers, expected = dirs
    ok_answer(answers)
    (answers / "t" / "banned").write_text("")
    assert "banned" in verdict(answers, expected)


def test_nothing_collected_is_a_failure(tmp_path):
    expected = tmp_path / "expected"
    write_expected(expected, np.arange(4, dtype=np.uint8))
    collected = read_collected(tmp_path / "no-such-folder", PLAN)
    assert "no answer was collected" in judge_answer(collected["t"]["c00"], expected)


@pytest.mark.parametrize("got, problem", [
    (np.arange(4, dtype=np.int64), "dtype int64, expected uint8"),
    (np.arange(5, dtype=np.uint8), "has the wrong shape"),
    (np.zeros((2, 2), dtype=np.uint8), "wrong number of dimensions (expected 1)"),
    (np.array([0, 1, 2, 4], dtype=np.uint8), "values differ"),
])
def test_compare_array_names_the_problem(got, problem):
    want = np.arange(4, dtype=np.uint8)
    assert problem in compare_array(got, want, exact_dtype=True, rtol=0, atol=0)


def test_the_count_of_wrong_values_is_not_echoed():
    want = np.zeros(1000)
    for wrong in (3, 7):  # the student's function chooses this count freely
        got = want.copy()
        got[:wrong] = 1
        message = compare_array(got, want, exact_dtype=False, rtol=0, atol=0)
        assert str(wrong) not in message and "1000" not in message


def test_nan_and_inf_are_checked():
    want = np.array([1.0, np.inf])
    assert "NaN" in compare_array(np.array([np.nan, np.inf]), want, exact_dtype=False, rtol=1e-7, atol=0)
    assert "inf" in compare_array(np.array([np.inf, np.inf]), want, exact_dtype=False, rtol=1e-7, atol=0)
    assert compare_array(np.array([1.0, np.inf]), want, exact_dtype=False, rtol=1e-7, atol=0) is None


def test_an_answer_object_is_judged_without_files(tmp_path):
    expected = tmp_path / "expected"
    write_expected(expected, np.arange(4, dtype=np.uint8))
    assert judge_answer(Answer("ok", parts=(np.arange(4, dtype=np.uint8),)), expected) is None
    assert judge_answer(Answer("timeout"), expected) == "took too long"
