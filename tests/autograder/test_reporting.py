"""Feedback, the report and the table, on tiny in-process courses.

Each test builds what it reads by hand: a source notebook with two parts, its
hidden manifest, a grading record and a temporary sqlite gradebook. No kernel,
no sandbox, no subprocess.
"""
import io
import os
import shutil
import sys
from pathlib import Path

import nbformat
import pytest
from nbgrader.api import Gradebook

from autograder.formats import record as records
from autograder.formats import hidden
from autograder.formats.record import CaseResult, GradingRecord, Kind
from autograder.formats.record import TestResult as Result
from autograder.grading.grade import print_table
from autograder.paths import Course
from autograder.reporting import feedback, report

A, NB = "a1", "gains"
NOISY = 4.640000000000001  # 2.32 * 2 in floating point


def source_notebook():
    nb = nbformat.v4.new_notebook()

    def cell(kind, text, **meta):
        c = (nbformat.v4.new_markdown_cell if kind == "md" else nbformat.v4.new_code_cell)(text)
        c.metadata["nbgrader"] = {"grade": False, "solution": False, "locked": True, **meta}
        nb.cells.append(c)

    cell("md", "# 1.1 Gains (7 points)", grade_id="gains-cell-0")
    cell("md", "## Part A: gain and bias (5 points)\n\nWrite `adjust_gain_bias`.", grade_id="gains-cell-1")
    cell("code", "def adjust_gain_bias(x):\n    return x  # the reference", grade_id="gain-bias", solution=True,
         locked=False)
    cell("code", "check()", grade_id="gain-bias-check", grade=True, points=5.0)
    cell("md", "## Part B: why gain? (2 points)", grade_id="gains-cell-4")
    cell("md", "**Model answer.** Because.", grade_id="why-answer", grade=True, solution=True, points=2.0,
         locked=False)
    return nb


@pytest.fixture(scope="module")
def empty_gradebook(tmp_path_factory):
    """The assignment's gradebook, made once: creating one runs nbgrader's `alembic` (seconds)."""
    path = tmp_path_factory.mktemp("gradebook") / "gradebook.db"
    env_path = os.environ["PATH"]
    os.environ["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env_path}"  # as autograder/cli.py does
    try:
        with Gradebook(f"sqlite:///{path}") as gb:
            gb.add_assignment(A)
            gb.add_notebook(NB, A)
            gb.add_grade_cell("gain-bias-check", NB, A, max_score=5.0, cell_type="code")
            gb.add_solution_cell("gain-bias", NB, A)
            gb.add_grade_cell("why-answer", NB, A, max_score=2.0, cell_type="markdown")
            gb.add_solution_cell("why-answer", NB, A)
    finally:
        os.environ["PATH"] = env_path
    return path


@pytest.fixture
def course(tmp_path, empty_gradebook):
    course = Course.at(tmp_path / "course")
    course.source(A).mkdir(parents=True)
    nbformat.write(source_notebook(), course.source(A) / f"{NB}.ipynb")
    hidden.write_manifest(course.hidden(A, NB), hidden.Manifest(NB, {
        "gain-bias-check": hidden.TestEntry("gain-bias", 5.0, "call", "adjust_gain_bias", [],
                                            [hidden.CaseRef("c00", "a ramp")])}))
    shutil.copyfile(empty_gradebook, course.gradebook)
    return course


def submit(course, student, *, auto=NOISY, written=None, comment=None, reasons=(), tests=None):
    """One graded submission: the gradebook's grades and the grading record."""
    with Gradebook(course.db_url) as gb:
        gb.add_student(student)
        gb.add_submission(A, student)
        code = gb.find_grade("gain-bias-check", NB, A, student)
        code.auto_score, code.needs_manual_grade = auto, False
        hand = gb.find_grade("why-answer", NB, A, student)
        hand.auto_score, hand.manual_score, hand.needs_manual_grade = None, written, written is None
        note = gb.find_comment("why-answer", NB, A, student)
        note.auto_comment, note.manual_comment = "No response.", comment  # nbgrader's words, then ours
        gb.db.commit()
    record = GradingRecord(A, student)
    nb = record.notebook(NB)
    if tests is None:
        tests = {"gain-bias-check": Result(auto, 5.0, 1, 2, True, [
            CaseResult("c00", "a ramp", True, "passed"), CaseResult("c01", "a step", False, "values differ")])}
    nb.tests.update(tests)
    for kind, text in reasons:
        record.add(NB, kind, text)
    records.write(course, record)
    course.submitted(student, A).mkdir(parents=True, exist_ok=True)
    return record


def page(course, student):
    return feedback.render(course, A, student, NB)


# --- feedback ----------------------------------------------------------------

def test_a_hostile_reason_text_is_escaped(course):
    submit(course, "s1", reasons=[(Kind.MISSING, "extra notebook <script>alert(1)</script>.ipynb was ignored")])
    html = page(course, "s1")
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert "<script" not in html


def test_rows_are_named_by_part_and_function_not_by_id(course):
    submit(course, "s1")
    html = page(course, "s1")
    assert "Part A · <code>adjust_gain_bias</code>" in html
    assert "Part B · why gain?" in html
    assert "gain-bias-check" not in html and "why-answer" not in html


def test_a_test_missing_from_the_manifest_is_named_by_its_id(course):
    submit(course, "s1", tests={"mystery-check": Result(1.0, 1.0, 1, 1, True)})
    assert "mystery-check" in page(course, "s1")


def test_the_index_page_has_the_totals_and_the_pending_hand_grades(course):
    submit(course, "s1")
    html = feedback.render_index(course, A, "s1")
    assert "Score: 4.64 / 7" in html
    assert "autograded 4.64 / 5" in html and "by hand – / 2" in html  # not graded yet is not a zero
    assert "0 / 2" not in html
    assert "1 written answer not graded yet" in html
    assert "Part B · why gain? (2 points)" in html.split("Not graded yet")[1]


def test_the_index_page_counts_a_hand_grade_once_it_is_given(course):
    submit(course, "s1", written=1.5, comment="clear")
    html = feedback.render_index(course, A, "s1")
    assert "Score: 6.14 / 7" in html and "by hand 1.5 / 2" in html
    assert "Not graded yet" not in html


def test_an_ungraded_written_answer_says_not_graded_yet(course):
    submit(course, "s1")
    html = page(course, "s1")
    assert "No response." not in html
    answers = html.split("<h2>Written answers</h2>")[1]
    assert "not graded yet" in answers


def test_a_graded_written_answer_shows_the_graders_comment(course):
    submit(course, "s1", written=2.0, comment="Right <b>and</b> short.")
    answers = page(course, "s1").split("<h2>Written answers</h2>")[1]
    assert "2 / 2" in answers and "Right &lt;b&gt;and&lt;/b&gt; short." in answers
    assert "not graded yet" not in answers


def test_feedback_rounds_points(course):
    submit(course, "s1")
    html = page(course, "s1")
    assert "4.64 / 5" in html and "4.640000000000001" not in html


def test_generate_writes_the_exchange_names_and_the_index(course):
    course.release(A).mkdir(parents=True)
    nbformat.write(nbformat.v4.new_notebook(), course.release(A) / f"{NB}.ipynb")
    submit(course, "s1")
    (course.submitted("s1", A) / "submission_secret.txt").write_text("ab12" * 32)
    written = feedback.generate(course, A, "s1")
    folder = course.feedback("s1", A)
    assert {p.name for p in written} == {f"{NB}.html", "index.html"}
    assert (folder / "submission_secret.txt").read_text() == "ab12" * 32


def test_a_secret_that_is_not_a_token_is_not_copied(course):
    course.release(A).mkdir(parents=True)
    nbformat.write(nbformat.v4.new_notebook(), course.release(A) / f"{NB}.ipynb")
    submit(course, "s1")
    (course.submitted("s1", A) / "submission_secret.txt").write_text("../../etc/passwd")
    feedback.generate(course, A, "s1")
    assert not (course.feedback("s1", A) / "submission_secret.txt").exists()


def test_stock_generate_feedback_can_use_our_exporter(course):
    from nbgrader.coursedir import CourseDirectory
    from traitlets.config import LoggingConfigurable

    submit(course, "s1")

    class Converter(LoggingConfigurable):  # what nbgrader's GenerateFeedback gives its exporter
        coursedir = CourseDirectory(root=str(course.root))

    exporter = feedback.FeedbackExporter(parent=Converter())
    resources = {"nbgrader": {"student": "s1", "assignment": A, "notebook": NB, "db_url": course.db_url}}
    output, _ = exporter.from_notebook_node(nbformat.v4.new_notebook(), resources)
    assert output == page(course, "s1")
    assert (course.feedback("s1", A) / "index.html").exists()


# --- the table ---------------------------------------------------------------

def test_the_table_rounds_and_explains_its_denominator(course):
    submit(course, "s1")
    out = io.StringIO()
    print_table(course, A, ["s1"], sandboxed=True, out=out)
    text = out.getvalue()
    assert "4.64/5" in text and "4.640000000000001" not in text
    assert "autograded points only (out of 5)" in text
    assert "written answers add 2 points graded by hand" in text


# --- the report --------------------------------------------------------------

def test_the_report_groups_incidents_by_kind_not_by_words(course):
    # The texts do not name their kind: only the record's Kind can group them.
    submit(course, "s1", reasons=[(Kind.TIMEOUT, "cell 3 stopped after 5 s"), (Kind.BANNED, "sorted is not allowed")])
    submit(course, "s2", reasons=[(Kind.BANNED, "a trap fired in Part A")])
    s = report.summarise(course, A, ["s1", "s2"])
    assert s.kinds == {Kind.TIMEOUT: 1, Kind.BANNED: 2}
    assert [i.student for i in s.incidents[Kind.BANNED]] == ["s1", "s2"]
    html = report.write(course, A).read_text()
    banned = html.split("<h3>banned name (2)</h3>")[1].split("<h3>")[0]
    assert "sorted is not allowed" in banned and "a trap fired in Part A" in banned
    assert "cell 3 stopped" not in banned


def test_the_report_ties_failure_messages_to_their_exercise(course):
    submit(course, "s1")
    html = report.write(course, A).read_text()
    row = html.split("<h2>Failure messages</h2>")[1].split("</tr>")[1]
    assert f"{NB}: Part A · <code>adjust_gain_bias</code>" in row and "values differ" in row


def test_the_report_has_no_incident_plot_without_incidents(course):
    submit(course, "s1")
    index = report.write(course, A)
    assert not (index.parent / "incidents.png").exists()
    assert "No incidents" in index.read_text()
    assert report.incident_figure(report.Summary().kinds) is None


def test_the_report_lists_every_student_and_the_hand_grades_to_do(course):
    submit(course, "s1")
    submit(course, "s2", written=2.0)
    html = report.write(course, A).read_text()
    assert "Hand grades still to do: <strong>1</strong> in 1 submission." in html
    students = html.split("<h2>Students</h2>")[1].split("</table>")[0]
    s2 = students.split("<td>s2</td>")[1].split("</tr>")[0]
    assert "6.64 / 7" in s2 and "2 / 2" in s2


@pytest.mark.parametrize("make, axis", [
    (lambda: report.count_figure(["a", "b"], [1, 2], "failed cases", "0.3"), "x"),
    (lambda: report.score_figure([10.0, 55.0, 55.0]), "y"),
])
def test_count_axes_have_integer_ticks(make, axis):
    fig = make()
    fig.canvas.draw()
    ax = fig.axes[0]
    lo, hi = (ax.get_xlim if axis == "x" else ax.get_ylim)()
    ticks = [t for t in (ax.get_xticks if axis == "x" else ax.get_yticks)() if lo <= t <= hi]
    assert ticks and all(float(t).is_integer() for t in ticks)
