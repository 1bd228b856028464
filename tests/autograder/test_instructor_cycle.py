"""The instructor's cycle through nbgrader's own apps, around our `grade`.

One course of its own, five students who reach ``submitted/`` in the ways a
course meets in practice:

- ``alice``: nbgrader's exchange (a local exchange directory): the instructor
  runs ``release_assignment``, the student ``fetch_assignment`` and ``submit``,
  the instructor ``collect``;
- ``carol`` (solved, in a zip) and ``dave`` (untouched, a loose file): an LMS's
  downloads, gathered by ``zip_collect`` from their file names;
- ``late`` (solved, 36 hours after the due date) and ``ontime`` (solved, an hour
  before it): written straight into ``submitted/`` with their ``timestamp.txt``.

All five are graded by one ``python -m autograder grade`` run; the tests then
check the gradebook, a hand grade of the written answer, and the CSV export.
"""
from __future__ import annotations

import csv
import os
import subprocess
import zipfile
from datetime import timedelta
from pathlib import Path

import nbformat
import pytest
from nbgrader.api import Gradebook

from autograder.formats.record import path_of
from autograder.grading.grade import result_of
from autograder.grading.late import due_date
from autograder.nbconfig import COURSE_ID
from autograder.paths import Course
from autograder.qa.sample_class import release_notebook, solved_notebook, write_submission

from ..conftest import PYTHON, run_autograder

pytestmark = pytest.mark.xdist_group("instructor-cycle")
ASSIGNMENT = "ch3-histeq"
NOTEBOOK = "histogram_equalisation"
WRITTEN = "flatness-answer"
STUDENTS = ["alice", "carol", "dave", "late", "ontime"]
# Compact timestamps: nbgrader's parse_utc reads an all-hyphen "2026-12-20-09-30-15"
# as 2026-12-21 00:00 (the "-30-15" taken for a UTC offset), across the due date.
LMS_REGEXP = r".*_(?P<student_id>\w+)_attempt_(?P<timestamp>[0-9]{8}T[0-9]{6})_(?P<file_id>\w+)"


def nbgrader(*args, cwd: Path, env: dict) -> str:
    """``python -m nbgrader ...`` as a shell would run it; returns its log."""
    proc = subprocess.run([PYTHON, "-m", "nbgrader", *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"nbgrader {' '.join(args)} failed:\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout + proc.stderr


def stamp(moment) -> str:
    """A timestamp.txt line as nbgrader's submit writes it."""
    return f"{moment:%Y-%m-%d %H:%M:%S.%f} UTC"


@pytest.fixture(scope="module")
def cycle(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("cycle")
    course = Course.at(tmp / "course")
    run_autograder("build", ASSIGNMENT, course=course)
    run_autograder("release", ASSIGNMENT, course=course)
    # No user-wide Jupyter config or nbgrader cache is read or written.
    env = {k: v for k, v in os.environ.items() if k != "VIRTUAL_ENV"}
    env.update(PATH=f"{Path(PYTHON).parent}:/usr/bin:/bin",
               JUPYTER_CONFIG_DIR=str(tmp / "jupyter-config"), JUPYTER_DATA_DIR=str(tmp / "jupyter-data"))
    exchange = tmp / "exchange"
    exchange.mkdir()
    root = f"--CourseDirectory.root={course.root}"
    on_exchange = [f"--Exchange.root={exchange}"]

    # 1. The exchange: release, fetch, solve, submit, collect.
    nbgrader("release_assignment", ASSIGNMENT, root, *on_exchange, cwd=course.root, env=env)
    home = tmp / "home" / "alice"
    home.mkdir(parents=True)
    student = [f"--CourseDirectory.course_id={COURSE_ID}", *on_exchange,
               f"--Exchange.cache={tmp / 'alice-cache'}"]
    nbgrader("fetch_assignment", ASSIGNMENT, *student, cwd=home, env=env)
    fetched = home / ASSIGNMENT / f"{NOTEBOOK}.ipynb"
    fetched_is_release = nbformat.read(fetched, as_version=4) == release_notebook(course, ASSIGNMENT, NOTEBOOK)
    nbformat.write(solved_notebook(course, ASSIGNMENT, NOTEBOOK), fetched)
    nbgrader("submit", ASSIGNMENT, *student, "--student=alice", cwd=home, env=env)
    nbgrader("collect", ASSIGNMENT, root, *on_exchange, cwd=course.root, env=env)

    # 2. LMS downloads: one zip and one loose file, named by the LMS; a stray file is skipped.
    lms = tmp / "lms"
    lms.mkdir()
    carol = lms / f"{ASSIGNMENT}_carol_attempt_20261219T100000_{NOTEBOOK}.ipynb"
    nbformat.write(solved_notebook(course, ASSIGNMENT, NOTEBOOK), carol)
    archive = course.root / "downloaded" / ASSIGNMENT / "archive"
    archive.mkdir(parents=True)
    with zipfile.ZipFile(archive / "lms-download.zip", "w") as zf:
        zf.write(carol, carol.name)
        zf.writestr("index.html", "<p>the LMS's own listing</p>")
    dave = archive / f"{ASSIGNMENT}_dave_attempt_20261220T093015_{NOTEBOOK}.ipynb"
    nbformat.write(release_notebook(course, ASSIGNMENT, NOTEBOOK), dave)
    nbgrader("zip_collect", ASSIGNMENT, root, f"--FileNameCollectorPlugin.named_regexp={LMS_REGEXP}",
             cwd=course.root, env=env)

    # 3. Timestamps around the due date.
    due = due_date(course, ASSIGNMENT)
    for name, moment in [("late", due + timedelta(hours=36)), ("ontime", due - timedelta(hours=1))]:
        write_submission(course, name, ASSIGNMENT, NOTEBOOK, solved_notebook(course, ASSIGNMENT, NOTEBOOK))
        (course.submitted(name, ASSIGNMENT) / "timestamp.txt").write_text(stamp(moment))

    run_autograder("grade", ASSIGNMENT, *sum([["--student", s] for s in STUDENTS], []),
                   "--jobs", "2", "--quiet", course=course)
    return {"course": course, "exchange": exchange, "carol": carol, "dave": dave,
            "fetched_is_release": fetched_is_release, "env": env}


def export_rows(course: Course, path: Path) -> dict[str, dict]:
    run_autograder("export", "--to", str(path), course=course)
    with path.open(newline="") as fh:
        return {row["student_id"]: row for row in csv.DictReader(fh) if row["assignment"] == ASSIGNMENT}


def test_exchange_release_fetch_submit_collect_then_grade(cycle):
    course, exchange = cycle["course"], cycle["exchange"]
    outbound = exchange / COURSE_ID / "outbound" / ASSIGNMENT
    released = {p.name for p in course.release(ASSIGNMENT).iterdir()}
    assert {p.name for p in outbound.iterdir()} == released  # the release, and nothing of source/ or hidden/
    assert cycle["fetched_is_release"]
    assert len(list((exchange / COURSE_ID / "inbound").glob(f"alice+{ASSIGNMENT}+*"))) == 1
    collected = course.submitted("alice", ASSIGNMENT)
    assert (collected / f"{NOTEBOOK}.ipynb").is_file()
    assert (collected / "timestamp.txt").read_text().endswith("UTC")
    r = result_of(course, ASSIGNMENT, "alice")
    assert r.auto_score == r.auto_max == 10
    assert r.reasons == []
    assert r.manual_pending == 1


def test_zip_collect_files_lms_downloads_under_submitted(cycle):
    course = cycle["course"]
    assert sorted(p.name for p in course.submitted().iterdir()) == sorted(STUDENTS)
    for student, source, when in [("carol", cycle["carol"], "2026-12-19 10:00:00"),
                                  ("dave", cycle["dave"], "2026-12-20 09:30:15")]:
        folder = course.submitted(student, ASSIGNMENT)
        assert sorted(p.name for p in folder.iterdir()) == [f"{NOTEBOOK}.ipynb", "timestamp.txt"]
        assert (folder / f"{NOTEBOOK}.ipynb").read_bytes() == source.read_bytes()
        assert (folder / "timestamp.txt").read_text().startswith(when)
    carol, dave = (result_of(course, ASSIGNMENT, s) for s in ("carol", "dave"))
    assert carol.auto_score == carol.auto_max == 10
    assert dave.auto_score == 0 and dave.auto_max == 10


def test_hand_grade_of_the_written_answer_is_in_the_export(cycle, tmp_path):
    course = cycle["course"]
    before = export_rows(course, tmp_path / "before.csv")["carol"]
    assert (float(before["score"]), float(before["max_score"])) == (10.0, 12.0)
    # What formgrader does when the grader types a score for the written answer.
    with Gradebook(course.db_url) as gb:
        grade = gb.find_grade(WRITTEN, NOTEBOOK, ASSIGNMENT, "carol")
        assert grade.needs_manual_grade and grade.max_score == 2
        grade.manual_score = 1.5
        grade.needs_manual_grade = False
        gb.db.commit()
    after = export_rows(course, tmp_path / "after.csv")["carol"]
    assert float(after["raw_score"]) == float(after["score"]) == 11.5
    assert float(after["late_submission_penalty"]) == 0
    assert result_of(course, ASSIGNMENT, "carol").manual_pending == 0


def test_late_submission_loses_ten_percent_per_started_day(cycle, tmp_path):
    course = cycle["course"]
    with Gradebook(course.db_url) as gb:
        late = gb.find_submission(ASSIGNMENT, "late")
        assert late.total_seconds_late == 36 * 3600
        assert gb.find_submission_notebook(NOTEBOOK, ASSIGNMENT, "late").late_submission_penalty == 2.0
        assert late.late_submission_penalty == 2.0  # two started days: 20 % of 10
        ontime = gb.find_submission(ASSIGNMENT, "ontime")
        assert ontime.total_seconds_late == 0
        assert ontime.late_submission_penalty == 0
    rows = export_rows(course, tmp_path / "grades.csv")
    assert rows["late"]["duedate"] == str(due_date(course, ASSIGNMENT))
    assert (float(rows["late"]["raw_score"]), float(rows["late"]["late_submission_penalty"]),
            float(rows["late"]["score"])) == (10.0, 2.0, 8.0)
    assert (float(rows["ontime"]["raw_score"]), float(rows["ontime"]["late_submission_penalty"]),
            float(rows["ontime"]["score"])) == (10.0, 0.0, 10.0)



def test_stock_autograde_runs_the_same_pipeline(cycle):
    """Formgrader's autograde button and `nbgrader autograde` grade through `grade`, sandbox and all."""
    course, env = cycle["course"], cycle["env"]
    before = result_of(course, ASSIGNMENT, "ontime")
    records = path_of(course, ASSIGNMENT, "ontime")
    records.unlink()
    executed = course.executed("ontime", ASSIGNMENT) / f"{NOTEBOOK}.ipynb"
    executed.unlink()
    log = nbgrader("autograde", ASSIGNMENT, "--student=ontime", "--force", cwd=course.root, env=env)
    assert "autograder grade --student=ontime" in log
    assert records.exists() and executed.exists()  # written by our pipeline's worker, not by nbgrader
    after = result_of(course, ASSIGNMENT, "ontime")
    assert (after.auto_score, after.auto_max) == (before.auto_score, before.auto_max) == (10, 10)
    assert (course.autograded("ontime", ASSIGNMENT) / f"{NOTEBOOK}.ipynb").exists()


def test_stock_generate_feedback_writes_our_pages(cycle):
    course, env = cycle["course"], cycle["env"]
    run_autograder("feedback", ASSIGNMENT, "--student", "carol", course=course)
    ours = (course.feedback("carol", ASSIGNMENT) / f"{NOTEBOOK}.html").read_text()
    nbgrader("generate_feedback", ASSIGNMENT, "--student=carol", "--force", cwd=course.root, env=env)
    assert (course.feedback("carol", ASSIGNMENT) / f"{NOTEBOOK}.html").read_text() == ours
    assert "hidden cases passed" in ours  # our page, not nbgrader's rendering of the notebook
