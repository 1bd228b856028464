"""``feedback``: HTML pages per student and assignment, from trusted data only.

Pages are rendered from the jinja2 templates in ``autograder/reporting/templates``
with autoescape on, from the grading record, the gradebook, the hidden manifest
(function names) and the source notebook's headings (part names), never from
a student's cell. A notebook page shows each exercise by part and function
("Part A · ``adjust_gain_bias``"), its points, what the student's own visible
check printed, the trusted verdict of every hidden case in the grader's fixed
words, the reasons recorded while grading (by kind), the written answers with
the grader's comments ("not graded yet" until then), and the assignment's
totals. It never shows hidden source, a traceback from hidden code, or any
hidden input or expected value: none of those are in the data it is made from.

Files, in ``feedback/<student>/<assignment>/``:

``<notebook>.html``
    one page per notebook. This is the name nbgrader's exchange returns:
    ``nbgrader release_feedback`` copies every ``*.html`` of the folder to the
    exchange under ``md5(submission secret + file stem)``, and the student's
    ``fetch_feedback`` fetches only the stems of the notebooks they submitted.
    A page under any other name (``<notebook>.feedback.html``) would be
    released but never fetched, so ours keep nbgrader's names.
``index.html``
    the assignment's total, autograded and hand points and the hand grades
    still pending. It is for the LMS route and the instructor; the exchange
    cannot return it (no notebook is called ``index``), which is why every
    notebook page repeats the totals.
``timestamp.txt``, ``submission_secret.txt``
    what ``release_feedback`` needs beside the pages (it fails without them):
    the grader's clean timestamp and the secret ``nbgrader submit`` wrote.

Stock ``nbgrader generate_feedback`` writes the same ``<notebook>.html`` files
(and ``--force`` removes the folder first), so whichever runs last wins. To make
both commands write *these* pages, the course configuration names our exporter:
``c.GenerateFeedback.exporter_class = FeedbackExporter`` (see
``book/instructors.md``); until then, run ``autograder feedback`` last.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
from pathlib import Path

from jinja2 import Environment, FileSystemLoader, StrictUndefined
from nbconvert.exporters import Exporter
from nbgrader.api import Gradebook

from autograder.formats import record as records
from autograder.formats.record import WHOLE_SUBMISSION, NotebookRecord
from autograder.grading.grade import Unreadable, _open_dir, read_student_file
from autograder.paths import Course
from autograder.reporting.names import exercise_names, name_of
from autograder.reporting.numbers import points
from autograder.reporting.standing import Standing, read_standing

TEMPLATES = Path(__file__).resolve().parent / "templates"
MAX_VISIBLE_CHARS = 3000
INDEX = "index.html"
_SECRET = re.compile(rb"[0-9A-Za-z]{1,512}")  # what nbgrader submit writes: token_hex(64)


def environment() -> Environment:
    env = Environment(loader=FileSystemLoader(TEMPLATES), autoescape=True, undefined=StrictUndefined,
                      trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True)
    env.filters["points"] = points
    return env


ENV = environment()


def _standing(course: Course, assignment: str, student: str, db_url=None) -> Standing:
    with Gradebook(db_url or course.db_url) as gb:
        return read_standing(gb, assignment, student)


def page_context(course: Course, assignment: str, student: str, notebook: str, standing: Standing) -> dict:
    """Everything the notebook page shows: trusted data only."""
    record = records.read(course, assignment, student)
    mine = record.notebooks.get(notebook, NotebookRecord())
    whole = record.notebooks.get(WHOLE_SUBMISSION, NotebookRecord())
    names = exercise_names(course, assignment, notebook)
    order = {gid: i for i, gid in enumerate(names)}
    nb = standing.notebooks.get(notebook)
    tests = [(name_of(names, tid), test) for tid, test in mine.tests.items()]
    hand = sorted(nb.hand, key=lambda h: order.get(h.grade_id, len(order))) if nb else []
    return {
        "assignment": assignment, "student": student, "notebook": notebook,
        "standing": standing, "nb": nb,
        "reasons": mine.reasons + whole.reasons,
        "tests": tests,
        "details": [(name, test, test.visible_output[-MAX_VISIBLE_CHARS:]) for name, test in tests],
        "written": [(name_of(names, h.grade_id), h) for h in hand],
        "comments": [(name_of(names, gid), text) for gid, text in (nb.comments.items() if nb else ())],
    }


def render(course: Course, assignment: str, student: str, notebook: str, db_url=None,
           standing: Standing | None = None) -> str:
    standing = standing or _standing(course, assignment, student, db_url)
    context = page_context(course, assignment, student, notebook, standing)
    return ENV.get_template("feedback.html.j2").render(context)


def render_index(course: Course, assignment: str, student: str, db_url=None,
                 standing: Standing | None = None) -> str:
    standing = standing or _standing(course, assignment, student, db_url)
    pending = []
    for nb in standing.notebooks.values():
        names = exercise_names(course, assignment, nb.name)
        pending += [(nb.name, name_of(names, h.grade_id), h) for h in nb.hand if h.score is None]
    return ENV.get_template("index.html.j2").render(
        assignment=assignment, student=student, standing=standing, pending=pending)


def _exchange_files(course: Course, assignment: str, student: str, out: Path) -> None:
    """``timestamp.txt`` and ``submission_secret.txt``, which ``release_feedback`` reads beside the pages."""
    stamp = course.autograded(student, assignment) / "timestamp.txt"  # the grader's clean copy
    if stamp.is_file() and not stamp.is_symlink():
        shutil.copyfile(stamp, out / "timestamp.txt")
    try:  # the student's folder: read like every student file (no links, FIFOs or huge files)
        fd = _open_dir(course.submitted(student, assignment))
    except Unreadable:
        return
    try:
        secret = read_student_file(fd, "submission_secret.txt", 1024).strip()
    except Unreadable:
        return
    finally:
        os.close(fd)
    if _SECRET.fullmatch(secret):  # only a key for a file name hash, never shown
        (out / "submission_secret.txt").write_bytes(secret)


def generate(course: Course, assignment: str, student: str, db_url=None) -> list:
    out = course.feedback(student, assignment)
    out.mkdir(parents=True, exist_ok=True)
    standing = _standing(course, assignment, student, db_url)
    written = []
    for nb in sorted(course.release(assignment).glob("*.ipynb")):
        target = out / f"{nb.stem}.html"
        target.write_text(render(course, assignment, student, nb.stem, db_url, standing))
        written.append(target)
    index = out / INDEX
    index.write_text(render_index(course, assignment, student, db_url, standing))
    written.append(index)
    _exchange_files(course, assignment, student, out)
    return written


class FeedbackExporter(Exporter):
    """Our page as an nbconvert exporter, for stock ``nbgrader generate_feedback``.

    With ``c.GenerateFeedback.exporter_class = FeedbackExporter`` the stock
    command writes the same ``<notebook>.html`` as ``autograder feedback`` (and
    the index page); the notebook it is handed (the student's autograded copy)
    is not read, only which student, assignment and notebook it is.
    """

    file_extension = ".html"
    output_mimetype = "text/html"

    def from_notebook_node(self, nb, resources=None, **kw):
        nb_copy, resources = super().from_notebook_node(nb, resources, **kw)
        info = resources["nbgrader"]
        course = Course.at(self.parent.coursedir.root)
        db_url = info.get("db_url") or course.db_url
        standing = _standing(course, info["assignment"], info["student"], db_url)
        page = render(course, info["assignment"], info["student"], info["notebook"], db_url, standing)
        out = course.feedback(info["student"], info["assignment"])
        out.mkdir(parents=True, exist_ok=True)
        (out / INDEX).write_text(render_index(course, info["assignment"], info["student"], db_url, standing))
        return page, resources


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    names = args.student or sorted(p.parent.name for p in course.root.glob(f"autograded/*/{args.assignment}"))
    for name in names:
        for path in generate(course, args.assignment, name, args.db):
            print(f"feedback: {path}")


# The command reads or writes the gradebook: the CLI gives it --db.
USES_GRADEBOOK = True


def add_parser(sub):
    p = sub.add_parser("feedback", help="write per-student HTML feedback", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("assignment")
    p.add_argument("--student", action="append", help="only this student (repeatable)")
    p.set_defaults(run=run)
    return p
