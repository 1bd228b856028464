"""Serial and parallel grading agree; regrading is identical; feedback and report are safe."""
import re
import shutil
from collections import Counter

import numpy as np
import pytest

from autograder.formats import record as records
from autograder.grading.grade import result_of
from autograder.formats.record import Kind
from autograder.paths import Course
from autograder.qa.sample_class import make as make_sample_class
from autograder.qa.scan import hidden_answer_secrets, squash, squash_text

from ..conftest import run_autograder

pytestmark = pytest.mark.xdist_group("determinism")
ASSIGNMENT = "ch3-histeq"
HANGS = {"infinite-loop"}  # built to hang: graded elsewhere with a short timeout


@pytest.fixture(scope="module")
def two_courses(released_course, tmp_path_factory):
    # released_course is this module's own: it holds the sample class and nothing else.
    sample = [n for n in make_sample_class(released_course, ASSIGNMENT) if n not in HANGS]
    assert {p.name for p in released_course.submitted().iterdir()} == set(sample) | HANGS
    serial = Course.at(tmp_path_factory.mktemp("serial") / "course")
    parallel = Course.at(tmp_path_factory.mktemp("parallel") / "course")
    for course in (serial, parallel):
        shutil.copytree(released_course.root, course.root)
    names = sorted(sample)
    students = sum([["--student", s] for s in names], [])
    run_autograder("grade", ASSIGNMENT, "--jobs", "1", "--quiet", *students, course=serial)
    run_autograder("grade", ASSIGNMENT, "--jobs", "2", "--quiet", *students, course=parallel)
    for course in (serial, parallel):
        run_autograder("feedback", ASSIGNMENT, course=course)
    return serial, parallel, names


def feedback_pages(course):
    """Every file under feedback/, by path, time-like text normalised."""
    pages = {}
    for path in sorted(course.feedback().rglob("*")):
        rel = path.relative_to(course.feedback())
        if path.is_file():
            # Normalise anything time-like, should a page ever carry one.
            pages[str(rel)] = re.sub(r"\d{4}-\d\d-\d\d[ T]\d\d:\d\d:\d\d(\.\d+)?", "<time>", path.read_text())
    return pages


def whole_records(course):
    """Every grading record of the course, as typed data (kinds, cases, visible output...)."""
    return {s: records.read(course, ASSIGNMENT, s) for s in records.recorded_students(course, ASSIGNMENT)}


def test_every_graded_student_has_a_record_and_nobody_else(two_courses):
    serial, parallel, names = two_courses
    assert sorted(whole_records(serial)) == sorted(whole_records(parallel)) == names


def test_parallel_scores_and_records_equal_serial(two_courses):
    serial, parallel, names = two_courses
    assert [result_of(serial, ASSIGNMENT, n) for n in names] == [result_of(parallel, ASSIGNMENT, n) for n in names]
    assert whole_records(serial) == whole_records(parallel)


def test_parallel_feedback_equals_serial(two_courses):
    serial, parallel, names = two_courses
    pages = feedback_pages(serial)
    assert sorted({key.split("/")[0] for key in pages}) == names
    assert pages == feedback_pages(parallel)


def test_regrade_is_identical(two_courses):
    _, parallel, names = two_courses
    before = whole_records(parallel)
    results = [result_of(parallel, ASSIGNMENT, n) for n in names]
    pages = feedback_pages(parallel)
    run_autograder("grade", ASSIGNMENT, "--jobs", "2", "--quiet", *sum([["--student", s] for s in names], []),
                   course=parallel)
    run_autograder("feedback", ASSIGNMENT, course=parallel)
    assert whole_records(parallel) == before
    assert [result_of(parallel, ASSIGNMENT, n) for n in names] == results
    assert feedback_pages(parallel) == pages


def hidden_secrets(course):
    """Squashed text of every hidden input and expected value (arrays of 4+ values)."""
    secrets = set(hidden_answer_secrets(course))
    for npy in course.root.glob("hidden/*/*/*/*/*.npy"):
        value = np.load(npy)
        if value.size >= 4:
            secrets.add(squash(repr(value.ravel()[:6].tolist()))[1:-1])
    for npy in course.root.glob("hidden/*/*/expected/*/*/*.npy"):
        value = np.load(npy)
        if value.size >= 4:
            secrets.add(squash(repr(value.ravel()[:6].tolist()))[1:-1])
    return secrets


FORBIDDEN = ["Traceback", "hidden/", "/expected/", "_cvc_collect", "kernel_collect", "BEGIN SOLUTION"]


def leaks(page: str, secrets) -> list[str]:
    text = squash_text(page)
    found = [s for s in secrets if s in text]
    return found + [word for word in FORBIDDEN if word in page]


def test_feedback_has_no_hidden_source_traceback_input_or_expected(two_courses):
    serial, _, names = two_courses
    secrets = hidden_secrets(serial)
    assert secrets
    pages = feedback_pages(serial)
    # Per student: the notebook's page, the assignment's index page, and the exchange's timestamp.
    notebook_pages = [k for k in pages if k.endswith("/histogram_equalisation.html")]
    assert len(notebook_pages) == len(names)
    assert len([k for k in pages if k.endswith("/index.html")]) == len(names)
    for key, page in pages.items():
        assert leaks(page, secrets) == [], key
    assert all("Score:" in pages[k] for k in notebook_pages)


def test_feedback_scan_positive_control(two_courses):
    serial, _, _ = two_courses
    secret = sorted(hidden_secrets(serial))[0]
    planted = f"<pre>{secret.replace(',', ', ')}</pre>"
    assert leaks(planted, [secret])
    assert leaks("<pre>Traceback (most recent call last)</pre>", [])


def test_feedback_shows_scores_verdicts_and_visible_messages(two_courses):
    serial, _, _ = two_courses
    page = (serial.feedback("mutant", ASSIGNMENT) / "histogram_equalisation.html").read_text()
    # The sample class's mutant counts M * M pixels: right for square images only.
    assert "Part B · <code>equalize_histogram</code>: 2.18 / 6" in page
    assert "random 7x5, L=8" in page and "values differ" in page
    assert "OK: every gray level of the example maps as expected" in page
    invalid = (serial.feedback("invalid-json", ASSIGNMENT) / "histogram_equalisation.html").read_text()
    assert "not valid JSON" in invalid


def test_report_has_plots_and_counts(two_courses):
    serial, _, names = two_courses
    run_autograder("report", ASSIGNMENT, course=serial)
    folder = serial.root / "reports" / ASSIGNMENT
    page = (folder / "index.html").read_text()
    for png in ("scores.png", "exercises.png", "messages.png", "incidents.png"):
        assert (folder / png).stat().st_size > 1000
        assert f"src='{png}'" in page
    # The course holds the sample class alone: the graded students and the one built to hang.
    assert f"({len(names) + len(HANGS)} submissions)" in page
    kinds = Counter(r.kind.value for rec in whole_records(serial).values() for r in rec.reasons())
    assert kinds[Kind.TAMPERED.value] == 2 and kinds[Kind.UNREADABLE.value] == 1
    for kind in Kind:  # each kind that occurred, with its count; none that did not
        assert (f"<li>{kind.value}: {kinds[kind.value]}</li>" in page) == bool(kinds[kind.value]), kind
    assert "values differ" in page
