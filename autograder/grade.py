"""``grade``: autograde every submission of an assignment into nbgrader's gradebook.

A submission goes through an explicit list of stages (``STAGES``). Each stage
takes the :class:`Submission` and raises only for a fault of the grader itself;
anything wrong with the submission becomes a recorded reason and a fair score.
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
from dataclasses import dataclass, field

from nbgrader.api import Gradebook, MissingEntry
from nbgrader.apps import NbGraderAPI

from . import ledger
from .nbconfig import GradingSettings, make_config
from .paths import Course

MAX_NOTEBOOK_BYTES = 20 * 1024 * 1024
MAX_CELLS = 2000


@dataclass
class Submission:
    course: Course
    assignment: str
    student: str
    settings: GradingSettings = field(default_factory=GradingSettings)

    def reason(self, notebook: str, text: str) -> None:
        ledger.add_reason(self.course, self.assignment, self.student, notebook, text)


@dataclass
class StudentResult:
    student: str
    auto_score: float
    auto_max: float
    manual_pending: int
    reasons: list


class GradingError(RuntimeError):
    """The grader itself failed (not the submission)."""


def release_notebooks(course: Course, assignment: str) -> list[str]:
    names = sorted(p.stem for p in course.release(assignment).glob("*.ipynb"))
    if not names:
        raise GradingError(f"{assignment} has no released notebooks: run `release` first")
    return names


def notebook_problem(raw: bytes, max_bytes: int = MAX_NOTEBOOK_BYTES, max_cells: int = MAX_CELLS) -> str | None:
    """Why a submitted notebook cannot be graded as it is, or None. Caps come first."""
    if len(raw) > max_bytes:
        return f"the notebook is larger than {max_bytes} bytes"
    if raw.count(b'"cell_type"') > max_cells:
        return f"the notebook has more than {max_cells} cells"
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        return "the notebook is not valid UTF-8"
    try:
        data = json.loads(text)
    except ValueError as exc:
        return f"the notebook is not valid JSON ({exc.msg} at line {exc.lineno})"
    if not isinstance(data, dict) or data.get("nbformat") != 4 or not isinstance(data.get("cells"), list):
        return "the notebook is not in nbformat 4"
    return None


def stage_files(sub: Submission) -> None:
    """Copy the submission to grading/staged; an unusable notebook is replaced by the blank release."""
    src = sub.course.submitted(sub.student, sub.assignment)
    dst = sub.course.staged(sub.student, sub.assignment)
    shutil.rmtree(dst, ignore_errors=True)
    dst.mkdir(parents=True)
    expected = release_notebooks(sub.course, sub.assignment)
    for extra in sorted(set(p.stem for p in src.glob("*.ipynb")) - set(expected)):
        sub.reason(extra, f"extra notebook {extra}.ipynb was ignored")
    for name in expected:
        path = src / f"{name}.ipynb"
        problem = "the notebook is missing" if not path.exists() else notebook_problem(path.read_bytes())
        if problem:
            sub.reason(name, f"{problem}: graded as the blank release")
            shutil.copy(sub.course.release(sub.assignment) / f"{name}.ipynb", dst / f"{name}.ipynb")
        else:
            shutil.copy(path, dst / f"{name}.ipynb")
    if (src / "timestamp.txt").exists():
        shutil.copy(src / "timestamp.txt", dst / "timestamp.txt")


def autograde(sub: Submission) -> None:
    """nbgrader's Autograde, with our sanitise and autograde stage lists."""
    config = make_config(sub.course, sub.settings)
    config.CourseDirectory.submitted_directory = str(sub.course.staged().relative_to(sub.course.root))
    api = NbGraderAPI(config=config)
    result = api.autograde(sub.assignment, sub.student, force=True, create=True)
    if not result["success"]:
        sub.reason("*", "nbgrader could not grade this submission: " + str(result.get("error", ""))[-300:])


STAGES = [stage_files, autograde]


def grade_one(sub: Submission) -> None:
    ledger.reset(sub.course, sub.assignment, sub.student)
    for stage in STAGES:
        stage(sub)


def students(course: Course, assignment: str) -> list[str]:
    return sorted(p.parent.name for p in course.root.glob(f"submitted/*/{assignment}") if p.is_dir())


def result_of(course: Course, assignment: str, student: str) -> StudentResult:
    reasons = [r for nb in ledger.read(course, assignment, student)["notebooks"].values() for r in nb["reasons"]]
    auto = auto_max = 0.0
    pending = 0
    with Gradebook(course.db_url) as gb:
        try:
            submission = gb.find_submission(assignment, student)
        except MissingEntry:
            return StudentResult(student, 0.0, 0.0, 0, reasons + ["not in the gradebook"])
        for nb in submission.notebooks:
            for grade in nb.grades:
                if grade.cell.cell_type == "code":
                    auto += grade.score or 0.0
                    auto_max += grade.max_score
                elif grade.needs_manual_grade:
                    pending += 1
    return StudentResult(student, auto, auto_max, pending, reasons)


def summarise(sub: Submission, result: StudentResult) -> str:
    """The short reason shown in the table."""
    if result.reasons:
        return result.reasons[0] + (f" (+{len(result.reasons) - 1} more)" if len(result.reasons) > 1 else "")
    data = ledger.read(sub.course, sub.assignment, sub.student)
    failed = [f"{tid}: {t['passed']}/{t['total']} cases" for nb in data["notebooks"].values()
              for tid, t in nb["tests"].items() if t["passed"] < t["total"]]
    return "; ".join(failed) if failed else "all cases passed"


def print_table(course: Course, assignment: str, names: list[str], *, sandboxed: bool, out=sys.stdout) -> None:
    title = f"{assignment}: autograded scores" + ("" if sandboxed else "  [UNSANDBOXED]")
    print(title, file=out)
    rows = []
    for name in names:
        result = result_of(course, assignment, name)
        reason = summarise(Submission(course, assignment, name), result)
        if result.manual_pending:
            reason += f"; {result.manual_pending} written answer(s) to grade by hand"
        rows.append((name, f"{result.auto_score:g}/{result.auto_max:g}", reason))
    width = max([len(r[0]) for r in rows] + [7])
    print(f"{'student':<{width}}  {'score':>7}  reason", file=out)
    for name, score, reason in rows:
        print(f"{name:<{width}}  {score:>7}  {reason}", file=out)


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    settings = GradingSettings(cell_timeout=args.timeout)
    names = args.student or students(course, args.assignment)
    if not names:
        raise GradingError(f"no submissions of {args.assignment} under {course.submitted()}")
    for name in names:
        grade_one(Submission(course, args.assignment, name, settings))
    print_table(course, args.assignment, names, sandboxed=False)


def add_parser(sub) -> None:
    p = sub.add_parser("grade", help="autograde the submissions of an assignment", description=__doc__)
    p.add_argument("assignment")
    p.add_argument("--student", action="append", help="grade only this student (repeatable)")
    p.add_argument("--timeout", type=int, default=GradingSettings.cell_timeout,
                   help="wall-clock seconds per cell (default %(default)s)")
    p.set_defaults(run=run)
    return p
