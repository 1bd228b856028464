"""``release``: nbgrader's generate_assignment, source/ -> release/, and one zip per assignment.

``release/<assignment>.zip`` is what the web book links: the release folder
(the notebooks, ``cvc_checks.py``, ``requirements.txt``) under
``<assignment>/``, with a short README, so a download runs on its own.
"""
from __future__ import annotations

import argparse
import zipfile
from pathlib import Path

from nbgrader.api import Gradebook
from nbgrader.apps import NbGraderAPI

from autograder.grading.late import due_date
from autograder.nbconfig import COURSE_ID, make_config
from autograder.settings import GradingSettings
from autograder.paths import Course


class ReleaseError(RuntimeError):
    pass


README = """# {assignment}: CV Companion exercises

This folder holds the notebooks of one assignment and what they need to run:

- `*.ipynb`: the exercise notebooks;
- `cvc_checks.py`: the visible checks the notebooks import (keep it beside them);
- `requirements.txt`: the exact packages the grader's kernel has.

Run them as the grader will:

    python3 -m venv .venv
    .venv/bin/pip install -r requirements.txt jupyterlab
    .venv/bin/python -m ipykernel install --user --name cvc-student \\
        --display-name "Python 3 (CV Companion student)"
    .venv/bin/jupyter lab

Open a notebook, choose the kernel "Python 3 (CV Companion student)", then
*Kernel -> Restart Kernel and Run All Cells*. A check cell that prints OK has
the right form; the points are decided afterwards on cases you do not see.
Hand in the notebooks (not this folder's other files) with their names unchanged.
"""


def write_zip(course: Course, assignment: str) -> Path:
    """``release/<assignment>.zip``: the release folder under ``<assignment>/`` and a README."""
    folder = course.release(assignment)
    target = course.release() / f"{assignment}.zip"
    tmp = target.with_suffix(".zip.tmp")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for path in sorted(p for p in folder.rglob("*") if p.is_file()):
            if ".ipynb_checkpoints" in path.parts:
                continue
            zf.write(path, f"{assignment}/{path.relative_to(folder).as_posix()}")
        zf.writestr(f"{assignment}/README.md", README.format(assignment=assignment))
    tmp.replace(target)
    return target


def release(course: Course, assignment: str, db_url: str | None = None) -> None:
    with Gradebook(db_url or course.db_url, COURSE_ID) as gb:
        gb.update_or_create_assignment(assignment, duedate=due_date(course, assignment))
    api = NbGraderAPI(config=make_config(course, GradingSettings(db_url=db_url)))
    result = api.generate_assignment(assignment, force=True, create=True)
    if not result["success"]:
        raise ReleaseError(f"generate_assignment {assignment} failed:\n{result['log']}\n{result.get('error', '')}")
    write_zip(course, assignment)


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    for assignment in args.assignments or course.built_assignments():
        release(course, assignment, args.db)
        print(f"released {assignment} -> {course.release(assignment)} (and {assignment}.zip)")


# The command reads or writes the gradebook: the CLI gives it --db.
USES_GRADEBOOK = True


def add_parser(sub) -> None:
    p = sub.add_parser("release", help="generate the student release (nbgrader generate_assignment)",
                       description=__doc__)
    p.add_argument("assignments", nargs="*", help="assignments to release (default: all)")
    p.set_defaults(run=run)
    return p
