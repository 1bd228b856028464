"""Verdict snapshots: what the grader decided for a batch, in a form that survives refactors.

The restructuring of the autograder (issue 7) must not change a single verdict. The
sample class and the hostile suite are compared with a committed snapshot of what
the grader decided before it. To record a new snapshot on purpose (a deliberate change
of behaviour, stated in its commit), run the tests with ``CVC_UPDATE_SNAPSHOTS=1``.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from .records import plain
from autograder.grading.grade import result_of

SNAPSHOTS = Path(__file__).parent / "snapshots"

# Floods keep the kernel busy sending output until the grader stops listening; whether
# the cell also reaches its timeout first depends on the machine's load. Their score
# and every case verdict are compared; only that one reason is not.
LOAD_DEPENDENT = {"x-comm-flood": "timed out after", "x-display-update-flood": "timed out after"}


def verdicts(course, assignment: str, students: list[str]) -> dict:
    """Score, reasons and every case's message for each student, sorted for comparison."""
    out = {}
    for student in sorted(students):
        result = result_of(course, assignment, student)
        notebooks = {}
        for nb, entry in sorted(plain(course, assignment, student)["notebooks"].items()):
            notebooks[nb] = {
                "reasons": sorted(entry["reasons"]),
                "tests": {tid: {"score": round(t.get("score", 0.0), 6),
                                "visible_check_passed": t.get("visible_check_passed"),
                                "cases": [[c["label"], c["passed"], c["message"]] for c in t.get("cases", [])]}
                          for tid, t in sorted(entry["tests"].items())},
            }
        out[student] = {"auto": [round(result.auto_score, 6), round(result.auto_max, 6)],
                        "reasons": sorted(result.reasons), "notebooks": notebooks}
    return out


def _comparable(student: str, data: dict | None) -> dict | None:
    """``data`` without the reasons that depend on the machine's load (see LOAD_DEPENDENT)."""
    skip = LOAD_DEPENDENT.get(student)
    if data is None or skip is None:
        return data

    def keep(reasons):
        return [r for r in reasons if skip not in r]

    return {**data, "reasons": keep(data["reasons"]),
            "notebooks": {nb: {**e, "reasons": keep(e["reasons"])} for nb, e in data["notebooks"].items()}}


def assert_matches(name: str, got: dict) -> None:
    path = SNAPSHOTS / f"{name}.json"
    if os.environ.get("CVC_UPDATE_SNAPSHOTS") == "1":
        path.write_text(json.dumps(got, indent=1, sort_keys=True) + "\n")
    expected = json.loads(path.read_text())
    changed = sorted(s for s in set(expected) | set(got)
                     if _comparable(s, expected.get(s)) != _comparable(s, got.get(s)))
    assert not changed, f"verdicts changed for {changed}: e.g. {changed[0]}:\n" \
        f"expected {json.dumps(expected.get(changed[0]), indent=1)}\ngot {json.dumps(got.get(changed[0]), indent=1)}"
