"""``grade``: autograde every submission of an assignment into nbgrader's gradebook.

Grading is an explicit list of stages (``STAGES``). The first two run per
submission in parallel worker processes (``--jobs``); the last runs in this
process alone, because it is the only one allowed to write the gradebook:

1. ``stage_files``: copy the submission aside; a notebook that is missing,
   oversized, not UTF-8, not JSON or not nbformat 4 is replaced by the blank
   release, with the reason recorded (the submitted file is never modified);
2. ``execute_and_score``: sanitise against the release, run the notebook in the
   sandboxed student kernel, collect answers, score them on the trusted side;
3. ``save_grades``: nbgrader's Autograde replays the scored notebook and saves
   the grades, late penalty included.

A stage raises only for a fault of the grader itself; anything wrong with a
submission becomes a recorded reason and a fair score.
"""
from __future__ import annotations

import argparse
import json
import shutil
import sys
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field

import nbformat
from nbgrader.api import Gradebook, MissingEntry
from nbgrader.apps import NbGraderAPI
from tqdm import tqdm

from . import ledger
from .nbconfig import EXECUTE_STAGES, REPLAY_STAGES, SANITIZE_STAGES, GradingSettings, make_config
from .paths import Course
from .sandbox import SandboxUnavailable, check_available

MAX_NOTEBOOK_BYTES = 20 * 1024 * 1024
MAX_CELLS = 2000


@dataclass
class Submission:
    course: Course
    assignment: str
    student: str
    settings: GradingSettings = field(default_factory=GradingSettings)
    max_bytes: int = MAX_NOTEBOOK_BYTES
    max_cells: int = MAX_CELLS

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


def notebook_problem(path, max_bytes: int = MAX_NOTEBOOK_BYTES, max_cells: int = MAX_CELLS) -> str | None:
    """Why a submitted notebook cannot be graded as it is, or None. Both caps come before parsing."""
    if path.stat().st_size > max_bytes:
        return f"the notebook is larger than {max_bytes} bytes"
    raw = path.read_bytes()
    if raw.count(b'"cell_type"') > max_cells:
        return f"the notebook has more than {max_cells} cells"
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        return "the notebook is not valid UTF-8"
    try:
        data = json.loads(text)
    except ValueError as exc:
        return f"the notebook is not valid JSON ({getattr(exc, 'msg', exc)})"
    if not isinstance(data, dict) or data.get("nbformat") != 4 or not isinstance(data.get("cells"), list):
        return "the notebook is not in nbformat 4"
    try:
        nbformat.reads(text, as_version=4)
    except Exception as exc:  # nbformat raises several types for a malformed structure
        return f"the notebook's structure is invalid ({type(exc).__name__})"
    return None


def stage_files(sub: Submission) -> None:
    """Copy the submission to grading/staged; an unusable notebook becomes the blank release."""
    src = sub.course.submitted(sub.student, sub.assignment)
    dst = sub.course.staged(sub.student, sub.assignment)
    shutil.rmtree(dst, ignore_errors=True)
    dst.mkdir(parents=True)
    expected = release_notebooks(sub.course, sub.assignment)
    for extra in sorted(set(p.stem for p in src.glob("*.ipynb")) - set(expected)):
        sub.reason(extra, f"extra notebook {extra}.ipynb was ignored")
    for name in expected:
        path = src / f"{name}.ipynb"
        problem = "the notebook is missing" if not path.is_file() else notebook_problem(path, sub.max_bytes, sub.max_cells)
        if problem:
            sub.reason(name, f"{problem}: graded as the blank release")
            shutil.copy(sub.course.release(sub.assignment) / f"{name}.ipynb", dst / f"{name}.ipynb")
        else:
            shutil.copy(path, dst / f"{name}.ipynb")
    if (src / "timestamp.txt").is_file():
        shutil.copy(src / "timestamp.txt", dst / "timestamp.txt")


def _resources(sub: Submission, notebook: str, path) -> dict:
    db_url = sub.settings.db_url or sub.course.db_url
    return {"unique_key": notebook, "metadata": {"path": str(path)},
            "nbgrader": {"student": sub.student, "assignment": sub.assignment,
                         "notebook": notebook, "db_url": db_url}}


def execute_and_score(sub: Submission) -> None:
    """Sanitise, run and score every staged notebook; write the scored copies to grading/executed."""
    config = make_config(sub.course, sub.settings)
    staged = sub.course.staged(sub.student, sub.assignment)
    out = sub.course.executed(sub.student, sub.assignment)
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    # The kernel's working copy: the source's helper files over the student's own files.
    work = sub.course.root / "grading" / "work" / sub.student / sub.assignment
    shutil.rmtree(work, ignore_errors=True)
    shutil.copytree(staged, work, ignore=shutil.ignore_patterns("*.ipynb", "timestamp.txt"))
    shutil.copytree(sub.course.source(sub.assignment), work, dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns("*.ipynb"))
    stages = [cls(config=config) for cls in SANITIZE_STAGES + EXECUTE_STAGES]
    for name in release_notebooks(sub.course, sub.assignment):
        nb = nbformat.read(staged / f"{name}.ipynb", as_version=4)
        resources = _resources(sub, name, work)
        for stage in stages:
            nb, resources = stage.preprocess(nb, resources)
        nbformat.write(nb, out / f"{name}.ipynb")
    shutil.rmtree(work, ignore_errors=True)


def save_grades(sub: Submission) -> None:
    """nbgrader's Autograde over the staged copy, replaying the scored notebooks."""
    config = make_config(sub.course, sub.settings)
    config.CourseDirectory.submitted_directory = str(sub.course.staged().relative_to(sub.course.root))
    # The worker already sanitised against the release; the replay stage takes its
    # notebook whole, so nbgrader's own sanitising pass has nothing left to do.
    config.Autograde.sanitize_preprocessors = []
    config.Autograde.autograde_preprocessors = REPLAY_STAGES
    api = NbGraderAPI(config=config)
    result = api.autograde(sub.assignment, sub.student, force=True, create=True)
    if not result["success"]:
        raise GradingError(f"nbgrader could not save {sub.student}'s grades:\n{result['log'][-2000:]}")


WORKER_STAGES = [stage_files, execute_and_score]
WRITER_STAGES = [save_grades]
STAGES = WORKER_STAGES + WRITER_STAGES


def run_worker_stages(sub: Submission) -> str | None:
    """Run the parallel stages of one submission; return None, or the grader's own failure."""
    ledger.reset(sub.course, sub.assignment, sub.student)
    try:
        for stage in WORKER_STAGES:
            stage(sub)
    except Exception:  # a grader fault for this one submission must not stop the batch
        detail = traceback.format_exc(limit=3)
        sub.reason("*", "the grader failed on this submission; see the log")
        return detail
    return None


def grade_all(course: Course, assignment: str, names: list[str], settings: GradingSettings,
              jobs: int = 1, progress: bool = True, max_bytes: int = MAX_NOTEBOOK_BYTES,
              max_cells: int = MAX_CELLS) -> dict[str, str | None]:
    """Grade ``names``; kernels in ``jobs`` parallel processes, gradebook writes here only."""
    if settings.sandbox:
        check_available()
    subs = {name: Submission(course, assignment, name, settings, max_bytes, max_cells) for name in names}
    failures: dict[str, str | None] = {}
    bar = tqdm(total=len(names), desc=f"grading {assignment}", unit="nb", disable=not progress,
               file=sys.stderr, dynamic_ncols=True)
    def done(name, failure):
        # This process is the gradebook's only writer; it saves each submission as
        # soon as its worker is done, while the other workers go on.
        failures[name] = failure
        for stage in WRITER_STAGES:
            stage(subs[name])
        bar.update(1)
        bar.set_postfix(failed=sum(v is not None for v in failures.values()))

    if jobs <= 1:
        for name, sub in subs.items():
            done(name, run_worker_stages(sub))
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = {pool.submit(run_worker_stages, sub): name for name, sub in subs.items()}
            for future in as_completed(futures):
                done(futures[future], future.result())
    bar.close()
    return failures


def students(course: Course, assignment: str) -> list[str]:
    return sorted(p.parent.name for p in course.root.glob(f"submitted/*/{assignment}") if p.is_dir())


def result_of(course: Course, assignment: str, student: str, db_url: str | None = None) -> StudentResult:
    reasons = [r for nb in ledger.read(course, assignment, student)["notebooks"].values() for r in nb["reasons"]]
    auto = auto_max = 0.0
    pending = 0
    with Gradebook(db_url or course.db_url) as gb:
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


def summarise(course: Course, assignment: str, student: str, result: StudentResult) -> str:
    """The short reason shown in the table."""
    if result.reasons:
        return result.reasons[0] + (f" (+{len(result.reasons) - 1} more)" if len(result.reasons) > 1 else "")
    data = ledger.read(course, assignment, student)
    failed = [f"{tid}: {t['passed']}/{t['total']} cases" for nb in data["notebooks"].values()
              for tid, t in nb["tests"].items() if t["passed"] < t["total"]]
    return "; ".join(failed) if failed else "all cases passed"


def print_table(course: Course, assignment: str, names: list[str], *, sandboxed: bool,
                db_url: str | None = None, out=sys.stdout) -> None:
    title = f"{assignment}: autograded scores" + (" (sandboxed)" if sandboxed else "  [UNSANDBOXED]")
    print(title, file=out)
    rows = []
    for name in names:
        result = result_of(course, assignment, name, db_url)
        reason = summarise(course, assignment, name, result)
        if result.manual_pending:
            reason += f"; {result.manual_pending} written answer(s) to grade by hand"
        rows.append((name, f"{result.auto_score:g}/{result.auto_max:g}", reason))
    width = max([len(r[0]) for r in rows] + [7])
    print(f"{'student':<{width}}  {'score':>7}  reason", file=out)
    for name, score, reason in rows:
        print(f"{name:<{width}}  {score:>7}  {reason}", file=out)


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    overrides = {"sandbox": not args.no_sandbox, "db_url": args.db}
    if args.timeout:
        overrides["cell_timeout"] = args.timeout
    settings = GradingSettings.profile(args.profile, **overrides)
    if args.no_sandbox:
        print("WARNING: --no-sandbox: student code runs with the grader's own rights, network "
              "and files. Use it only for code you trust.", file=sys.stderr)
    names = args.student or students(course, args.assignment)
    if not names:
        raise GradingError(f"no submissions of {args.assignment} under {course.submitted()}")
    try:
        failures = grade_all(course, args.assignment, names, settings, jobs=args.jobs,
                             progress=not args.quiet, max_bytes=args.max_notebook_bytes,
                             max_cells=args.max_cells)
    except SandboxUnavailable as exc:
        print(f"grade: {exc}", file=sys.stderr)
        raise SystemExit(2)
    for name, detail in failures.items():
        if detail:
            print(f"grader failure for {name}:\n{detail}", file=sys.stderr)
    print_table(course, args.assignment, names, sandboxed=settings.sandbox, db_url=args.db)


def add_parser(sub):
    p = sub.add_parser("grade", help="autograde the submissions of an assignment", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("assignment")
    p.add_argument("--student", action="append", help="grade only this student (repeatable)")
    p.add_argument("--jobs", type=int, default=1, help="kernels run in parallel (default %(default)s)")
    p.add_argument("--db", help="gradebook URL (default: the course's sqlite gradebook.db)")
    p.add_argument("--profile", choices=["normal", "fast"], default="normal",
                   help="limits: normal (real classes) or fast (tests; short timeouts)")
    p.add_argument("--timeout", type=int, help="wall-clock seconds per cell (default: the profile's)")
    p.add_argument("--max-notebook-bytes", type=int, default=MAX_NOTEBOOK_BYTES,
                   help="larger notebooks are not parsed (default %(default)s)")
    p.add_argument("--max-cells", type=int, default=MAX_CELLS,
                   help="notebooks with more cells are not parsed (default %(default)s)")
    p.add_argument("--no-sandbox", action="store_true",
                   help="run student code WITHOUT bubblewrap (trusted code only)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(run=run)
    return p
