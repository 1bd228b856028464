"""``feedback``: nbgrader's generate_feedback on the autograded notebooks.

Test cells hold only the visible checks and the trusted verdicts (hidden cases
are data outside the notebook), so there is no hidden test source to show.
"""
from __future__ import annotations

import argparse

from nbgrader.apps import NbGraderAPI

from .grade import GradingError, students
from .nbconfig import make_config
from .paths import Course


def generate(course: Course, assignment: str, student: str) -> None:
    api = NbGraderAPI(config=make_config(course))
    result = api.generate_feedback(assignment, student, force=True)
    if not result["success"]:
        raise GradingError(f"feedback for {student} failed:\n{result['log']}")


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    names = args.student or [s for s in students(course, args.assignment)
                             if course.autograded(s, args.assignment).exists()]
    for name in names:
        generate(course, args.assignment, name)
        print(f"feedback: {course.feedback(name, args.assignment)}")


def add_parser(sub):
    p = sub.add_parser("feedback", help="write per-student HTML feedback", description=__doc__)
    p.add_argument("assignment")
    p.add_argument("--student", action="append", help="only this student (repeatable)")
    p.set_defaults(run=run)
    return p
