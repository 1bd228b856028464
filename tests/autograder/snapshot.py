"""Verdict snapshots: what the grader decided for a batch, in a form that survives refactors.

The restructuring of the autograder (issue 7) must not change a single verdict. The
sample class and the hostile suite are compared with a committed snapshot of what
the grader decided before it. To record a new snapshot on purpose (a deliberate change
of behaviour, stated in its commit), run the tests with ``CVC_UPDATE_SNAPSHOTS=1``.
"""
from __future__ import annotations

import json
import os
import re
from pathlib import Path

from .records import plain
from autograder.grading.grade import result_of

SNAPSHOTS = Path(__file__).parent / "snapshots"

# Whether a heavy attack (a flood, a huge print, a late program) also reaches its
# cell's wall-clock limit depends on the machine's load, so these reasons are left
# out of the comparison; scores and every case verdict are still compared, and the
# hostile suite checks each attack's own reason separately.
LOAD_DEPENDENT = re.compile(r"cell \d+ timed out after \d+ s|the notebook ran out of time")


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


def _comparable(data: dict | None) -> dict | None:
    """``data`` without the reasons that depend on the machine's load (see LOAD_DEPENDENT)."""
    if data is None:
        return None

    def keep(reasons):
        return [r for r in reasons if not LOAD_DEPENDENT.search(r)]

    return {**data, "reasons": keep(data["reasons"]),
            "notebooks": {nb: {**e, "reasons": keep(e["reasons"])} for nb, e in data["notebooks"].items()}}


def _differences(expected, got, where="") -> list[str]:
    """Each leaf that differs, as ``path: expected -> got``."""
    if isinstance(expected, dict) and isinstance(got, dict):
        return [d for k in sorted(set(expected) | set(got), key=str)
                for d in _differences(expected.get(k), got.get(k), f"{where}/{k}")]
    if isinstance(expected, list) and isinstance(got, list) and len(expected) == len(got):
        return [d for i, (e, g) in enumerate(zip(expected, got)) for d in _differences(e, g, f"{where}[{i}]")]
    return [] if expected == got else [f"{where}: {expected!r} -> {got!r}"]


def assert_matches(name: str, got: dict) -> None:
    path = SNAPSHOTS / f"{name}.json"
    if os.environ.get("CVC_UPDATE_SNAPSHOTS") == "1":
        path.write_text(json.dumps(got, indent=1, sort_keys=True) + "\n")
    expected = json.loads(path.read_text())
    changed = sorted(s for s in set(expected) | set(got)
                     if _comparable(expected.get(s)) != _comparable(got.get(s)))
    report = [f"{s}{d}" for s in changed for d in _differences(_comparable(expected.get(s)), _comparable(got.get(s)))]
    assert not changed, f"verdicts changed for {changed}:\n" + "\n".join(report[:40])
