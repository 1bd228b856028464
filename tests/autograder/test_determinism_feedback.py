"""Serial and parallel grading agree; regrading is identical; feedback and report are safe."""
import re
import shutil

import numpy as np
import pytest

from .records import plain
from autograder.grading.grade import result_of
from autograder.paths import Course
from autograder.qa.sample_class import make as make_sample_class
from autograder.qa.scan import hidden_answer_secrets, squash, squash_text

from ..conftest import run_autograder

pytestmark = pytest.mark.xdist_group("determinism")
ASSIGNMENT = "ch3-histeq"
HANGS = {"infinite-loop"}  # built to hang: graded elsewhere with a short timeout


@pytest.fixture(scope="module")
def two_courses(released_course, tmp_path_factory):
    # Only the sample class: other tests may leave their own submissions in this course.
    sample = [n for n in make_sample_class(released_course, ASSIGNMENT) if n not in HANGS]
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


def feedback_pages(course, names):
    pages = {}
    for name in names:
        for path in sorted(course.feedback(name, ASSIGNMENT).glob("*.html")):
            # Normalise anything time-like, should a page ever carry one.
            pages[(name, path.name)] = re.sub(r"\d{4}-\d\d-\d\d[ T]\d\d:\d\d:\d\d(\.\d+)?", "<time>", path.read_text())
    return pages


def test_parallel_scores_and_verdicts_equal_serial(two_courses):
    serial, parallel, names = two_courses
    for name in names:
        a, b = result_of(serial, ASSIGNMENT, name), result_of(parallel, ASSIGNMENT, name)
        assert (a.auto_score, a.auto_max, a.reasons) == (b.auto_score, b.auto_max, b.reasons), name
        assert plain(serial, ASSIGNMENT, name) == plain(parallel, ASSIGNMENT, name), name


def test_parallel_feedback_equals_serial(two_courses):
    serial, parallel, names = two_courses
    assert feedback_pages(serial, names) == feedback_pages(parallel, names)


def test_regrade_is_identical(two_courses):
    _, parallel, names = two_courses
    before = {n: plain(parallel, ASSIGNMENT, n) for n in names}
    pages = feedback_pages(parallel, names)
    run_autograder("grade", ASSIGNMENT, "--jobs", "2", "--quiet", *sum([["--student", s] for s in names], []),
                   course=parallel)
    run_autograder("feedback", ASSIGNMENT, course=parallel)
    assert {n: plain(parallel, ASSIGNMENT, n) for n in names} == before
    assert feedback_pages(parallel, names) == pages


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
    pages = feedback_pages(serial, names)
    assert pages
    for key, page in pages.items():
        assert leaks(page, secrets) == [], key
        assert "Score:" in page


def test_feedback_scan_positive_control(two_courses):
    serial, _, _ = two_courses
    secret = sorted(hidden_secrets(serial))[0]
    planted = f"<pre>{secret.replace(',', ', ')}</pre>"
    assert leaks(planted, [secret])
    assert leaks("<pre>Traceback (most recent call last)</pre>", [])


def test_feedback_shows_scores_verdicts_and_visible_messages(two_courses):
    serial, _, _ = two_courses
    page = (serial.feedback("mutant", ASSIGNMENT) / "histogram_equalisation.html").read_text()
    assert "Part B · <code>equalize_histogram</code>: 4.36 / 6" in page
    assert "rounding tie" in page and "values differ" in page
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
    submitted = len(list(serial.root.glob(f"submitted/*/{ASSIGNMENT}")))
    assert f"({submitted} submissions)" in page
    assert submitted >= len(names)
    # Other tests may add submissions to this course: at least the sample class's incidents.
    assert int(re.search(r"<li>tampering: (\d+)</li>", page).group(1)) >= 2
    assert int(re.search(r"<li>unreadable file: (\d+)</li>", page).group(1)) >= 1
    assert "values differ" in page
