"""Per-submission grading records: reasons and trusted verdicts, as JSON.

One file per (assignment, student) under ``course/grading/verdicts/``. Each
stage adds what it found; the report, the feedback and the demo table read it.
"""
from __future__ import annotations

import json
from pathlib import Path

from autograder.paths import Course


def _load(path: Path) -> dict:
    return json.loads(path.read_text()) if path.exists() else {"notebooks": {}}


def _entry(data: dict, notebook: str) -> dict:
    return data["notebooks"].setdefault(notebook, {"reasons": [], "tests": {}})


def reset(course: Course, assignment: str, student: str) -> None:
    path = course.verdicts(assignment, student)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"notebooks": {}}))


def add_reason(course: Course, assignment: str, student: str, notebook: str, reason: str) -> None:
    path = course.verdicts(assignment, student)
    data = _load(path)
    reasons = _entry(data, notebook)["reasons"]
    if reason not in reasons:
        reasons.append(reason)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1))


def set_tests(course: Course, assignment: str, student: str, notebook: str, tests: dict) -> None:
    path = course.verdicts(assignment, student)
    data = _load(path)
    _entry(data, notebook)["tests"] = tests
    path.write_text(json.dumps(data, indent=1))


def read(course: Course, assignment: str, student: str) -> dict:
    return _load(course.verdicts(assignment, student))
