"""``release``: nbgrader's generate_assignment, source/ -> release/."""
from __future__ import annotations

import argparse

from nbgrader.api import Gradebook
from nbgrader.apps import NbGraderAPI

from autograder.grading.late import due_date
from autograder.nbconfig import COURSE_ID, make_config
from autograder.settings import GradingSettings
from autograder.paths import Course


class ReleaseError(RuntimeError):
    pass


def release(course: Course, assignment: str, db_url: str | None = None) -> None:
    with Gradebook(db_url or course.db_url, COURSE_ID) as gb:
        gb.update_or_create_assignment(assignment, duedate=due_date(course, assignment))
    api = NbGraderAPI(config=make_config(course, GradingSettings(db_url=db_url)))
    result = api.generate_assignment(assignment, force=True, create=True)
    if not result["success"]:
        raise ReleaseError(f"generate_assignment {assignment} failed:\n{result['log']}\n{result.get('error', '')}")


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    for assignment in args.assignments or course.built_assignments():
        release(course, assignment, args.db)
        print(f"released {assignment} -> {course.release(assignment)}")


# The command reads or writes the gradebook: the CLI gives it --db.
USES_GRADEBOOK = True


def add_parser(sub) -> None:
    p = sub.add_parser("release", help="generate the student release (nbgrader generate_assignment)",
                       description=__doc__)
    p.add_argument("assignments", nargs="*", help="assignments to release (default: all)")
    p.set_defaults(run=run)
    return p
