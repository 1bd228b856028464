"""``feedback``: one HTML page per student and notebook, from trusted data only.

Written where nbgrader's exchange looks for feedback
(``feedback/<student>/<assignment>/<notebook>.html``). A page shows the score
of each exercise, what the student's own visible check printed, the trusted verdict of every
hidden case in the grader's fixed words, the reasons recorded while grading,
and hand grades once they exist. It never shows hidden source, a traceback
from hidden code, or any hidden input or expected value: none of those are in
the notebook or in the verdict records it is made from.
"""
from __future__ import annotations

import argparse
import html

import nbformat
from nbgrader.api import Gradebook, MissingEntry

from autograder.formats import record as records
from autograder.formats.record import WHOLE_SUBMISSION, NotebookRecord
from autograder.paths import Course

STYLE = """
body { font-family: system-ui, sans-serif; max-width: 52rem; margin: 2rem auto; line-height: 1.45; }
h1 { font-size: 1.5rem; } h2 { font-size: 1.15rem; margin-top: 2rem; }
table { border-collapse: collapse; } td, th { padding: .2rem .6rem; border-bottom: 1px solid #ddd; text-align: left; }
.ok { color: #116329; } .fail { color: #a40e26; } pre { background: #f6f8fa; padding: .6rem; overflow-x: auto; }
"""

MAX_VISIBLE_CHARS = 3000


def _grades(course: Course, assignment: str, student: str, notebook: str, db_url=None) -> dict:
    """Per grade cell: (score, max, needs manual grade), from the gradebook."""
    with Gradebook(db_url or course.db_url) as gb:
        try:
            nb = gb.find_submission_notebook(notebook, assignment, student)
        except MissingEntry:
            return {}
        grades = {g.name: (g.score, g.max_score, g.needs_manual_grade) for g in nb.grades}
        comments = {c.name: c.comment for c in nb.comments if c.comment}
        grades["__total__"] = (nb.score, nb.max_score, nb.needs_manual_grade)
        grades["__late__"] = (nb.late_submission_penalty or 0.0, None, False)
        grades["__comments__"] = comments
        return grades


def render(course: Course, assignment: str, student: str, notebook: str, db_url=None) -> str:
    record = records.read(course, assignment, student)
    mine = record.notebooks.get(notebook, NotebookRecord())
    whole = record.notebooks.get(WHOLE_SUBMISSION, NotebookRecord())
    reasons = [r.text for r in mine.reasons + whole.reasons]
    grades = _grades(course, assignment, student, notebook, db_url)
    path = course.autograded(student, assignment) / f"{notebook}.ipynb"
    cells = {}
    if path.exists():
        nb = nbformat.read(path, as_version=4)
        cells = {c.metadata.get("nbgrader", {}).get("grade_id"): c for c in nb.cells}
    e = html.escape
    total = grades.get("__total__")
    parts = [f"<!doctype html><html lang='en'><head><meta charset='utf-8'><title>{e(notebook)}: feedback</title>",
             f"<style>{STYLE}</style></head><body>",
             f"<h1>{e(assignment)} / {e(notebook)}: feedback for {e(student)}</h1>"]
    if total:
        late = grades["__late__"][0]
        parts.append(f"<p><strong>Score: {total[0]:g} / {total[1]:g}</strong>"
                     + (f" (late penalty −{late:g})" if late else "")
                     + (" — some answers still wait for a hand grade." if total[2] else "") + "</p>")
    if reasons:
        parts.append("<h2>Notes from the grader</h2><ul>" + "".join(f"<li>{e(r)}</li>" for r in reasons) + "</ul>")
    parts.append("<h2>Exercises</h2><table><tr><th>exercise</th><th>score</th><th>hidden cases passed</th></tr>")
    for test_id, test in mine.tests.items():
        parts.append(f"<tr><td>{e(test_id)}</td><td>{test.score:g} / {test.max:g}</td>"
                     f"<td>{test.passed} / {test.total}</td></tr>")
    for gid, value in grades.items():
        if gid.startswith("__") or gid in mine.tests or gid not in cells or cells[gid].cell_type != "markdown":
            continue
        score, maximum, pending = value
        shown = "to be graded by hand" if pending or score is None else f"{score:g} / {maximum:g}"
        parts.append(f"<tr><td>{e(gid)} (written)</td><td>{e(shown)}</td><td>—</td></tr>")
    parts.append("</table>")
    for test_id, test in mine.tests.items():
        parts.append(f"<h2>{e(test_id)}: {test.score:g} / {test.max:g}</h2>")
        visible = test.visible_output[-MAX_VISIBLE_CHARS:]
        if visible.strip():
            parts.append("<p>Your visible check printed:</p><pre>" + e(visible) + "</pre>")
        parts.append("<table><tr><th>case</th><th>result</th></tr>")
        for case in test.cases:
            css = "ok" if case.passed else "fail"
            parts.append(f"<tr><td>{e(case.label)}</td><td class='{css}'>{e(case.message)}</td></tr>")
        parts.append("</table>")
    comments = grades.get("__comments__", {})
    if comments:
        parts.append("<h2>Comments</h2><ul>" + "".join(f"<li>{e(k)}: {e(v)}</li>" for k, v in comments.items()) + "</ul>")
    parts.append("</body></html>\n")
    return "\n".join(parts)


def generate(course: Course, assignment: str, student: str, db_url=None) -> list:
    out = course.feedback(student, assignment)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for nb in sorted(course.release(assignment).glob("*.ipynb")):
        target = out / f"{nb.stem}.html"
        target.write_text(render(course, assignment, student, nb.stem, db_url))
        written.append(target)
    return written


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    names = args.student or sorted(p.parent.name for p in course.root.glob(f"autograded/*/{args.assignment}"))
    for name in names:
        for path in generate(course, args.assignment, name, args.db):
            print(f"feedback: {path}")


def add_parser(sub):
    p = sub.add_parser("feedback", help="write per-student HTML feedback", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("assignment")
    p.add_argument("--student", action="append", help="only this student (repeatable)")
    p.add_argument("--db", help="gradebook URL (default: the course's sqlite gradebook.db)")
    p.set_defaults(run=run)
    return p
