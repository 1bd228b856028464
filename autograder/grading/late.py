"""The late-submission penalty, as an nbgrader plugin (``AssignLatePenalties.plugin_class``).

A notebook handed in after the assignment's due date loses ``percent_per_day``
of its score for every started day late, down to zero. The due date lives in
``exercises/<assignment>/assignment.json``; ``build`` copies it into the course
(``COURSE/assignments/<assignment>.json``) and ``release`` stores it in the
gradebook; the submission time is nbgrader's ``timestamp.txt``, as
``grade.stage_files`` checked and rewrote it: one that cannot be read counts
as handed in when the grader staged it (its content and mtime are the
student's to set, the grader's clock is not), with the reason recorded; a
submission without one is never late (nbgrader's own rule).
"""
from __future__ import annotations

import json
import math
from datetime import datetime, timezone

from nbgrader.plugins.latesubmission import LateSubmissionPlugin
from traitlets import Float

from autograder.paths import Course


class PerDayPenalty(LateSubmissionPlugin):
    percent_per_day = Float(10.0, help="Share of the score lost per started day late.").tag(config=True)

    def late_submission_penalty(self, student_id, score, total_seconds_late):
        if total_seconds_late <= 0:
            return 0.0
        days = math.ceil(total_seconds_late / 86400)
        return round(min(score, score * self.percent_per_day * days / 100), 2)


def due_date(course: Course, assignment: str) -> datetime | None:
    """The due date of ``assignment`` in ``course`` (naive UTC, as nbgrader stores it), or None."""
    path = course.assignment_settings(assignment)
    if not path.exists():
        return None
    text = json.loads(path.read_text()).get("duedate")
    if not text:
        return None
    moment = datetime.fromisoformat(text)
    if moment.tzinfo is not None:
        moment = moment.astimezone(timezone.utc).replace(tzinfo=None)
    return moment
