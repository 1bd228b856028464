"""The grading record as plain data, for assertions that read like the feedback does."""
from __future__ import annotations

from dataclasses import asdict

from autograder.formats import record as records


def plain(course, assignment: str, student: str) -> dict:
    """``{"notebooks": {nb: {"reasons": [text, ...], "tests": {id: {score, passed, cases...}}}}}``."""
    rec = records.read(course, assignment, student)
    return {"notebooks": {name: {"reasons": [r.text for r in nb.reasons],
                                 "tests": {tid: asdict(t) for tid, t in nb.tests.items()}}
                          for name, nb in rec.notebooks.items()}}
