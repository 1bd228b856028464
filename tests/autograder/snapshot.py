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

from autograder import ledger
from autograder.grading.grade import result_of

SNAPSHOTS = Path(__file__).parent / "snapshots"


def verdicts(course, assignment: str, students: list[str]) -> dict:
    """Score, reasons and every case's message for each student, sorted for comparison."""
    out = {}
    for student in sorted(students):
        r = result_of(course, assignment, student)
        notebooks = {}
        for nb, entry in sorted(ledger.read(course, assignment, student)["notebooks"].items()):
            notebooks[nb] = {
                "reasons": sorted(entry["reasons"]),
                "tests": {tid: {"score": round(t.get("score", 0.0), 6),
                                "visible_check_passed": t.get("visible_check_passed"),
                                "cases": [[c["label"], c["passed"], c["message"]] for c in t.get("cases", [])]}
                          for tid, t in sorted(entry["tests"].items())},
            }
        out[student] = {"auto": [round(r.auto_score, 6), round(r.auto_max, 6)],
                        "reasons": sorted(r.reasons), "notebooks": notebooks}
    return out


def assert_matches(name: str, got: dict) -> None:
    path = SNAPSHOTS / f"{name}.json"
    if os.environ.get("CVC_UPDATE_SNAPSHOTS") == "1":
        path.write_text(json.dumps(got, indent=1, sort_keys=True) + "\n")
    expected = json.loads(path.read_text())
    changed = sorted(s for s in set(expected) | set(got) if expected.get(s) != got.get(s))
    assert not changed, f"verdicts changed for {changed}: e.g. {changed[0]}:\n" \
        f"expected {json.dumps(expected.get(changed[0]), indent=1)}\ngot {json.dumps(got.get(changed[0]), indent=1)}"
