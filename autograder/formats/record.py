"""The grading record of one submission: what happened, as typed data.

Every stage of grading adds to one :class:`GradingRecord`, which travels in
memory (in nbgrader's ``resources`` while a notebook is processed, then back
from the worker process) and is written once, when the submission's grades are
saved, to ``COURSE/grading/records/<assignment>/<student>/record.json``. The table,
feedback, the report and the tests read it with :func:`read`.

A :class:`Reason` has a *kind* from the fixed set :class:`Kind` and a text. The
report and feedback group by kind; the text says what happened in words.
"""
from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from enum import Enum
from pathlib import Path

WHOLE_SUBMISSION = "*"  # the notebook name of reasons about the whole submission


class Kind(str, Enum):
    """What a recorded reason is about (the report's and feedback's groups)."""

    TIMEOUT = "timeout"  # a cell, the notebook or the hidden cases ran out of time
    KERNEL = "kernel died"  # the kernel died, ignored an interrupt or ended early
    LIMIT = "resource limit"  # memory or output caps
    BANNED = "banned name"  # a banned name, statically or while the hidden cases ran
    TAMPERED = "tampering"  # release cells, order, metadata or kernelspec restored
    UNREADABLE = "unreadable file"  # a notebook or folder graded as the blank release
    MISSING = "missing or extra"  # missing solution cells, missing or extra notebooks
    ACTIVE_CONTENT = "active content"  # markup or attachments made inert for formgrader
    TIMESTAMP = "timestamp"  # an unreadable timestamp.txt
    ANSWERS = "unsafe answers"  # the collected answers could not be read safely
    GRADER = "grader failure"  # the grader itself failed: no score was saved


@dataclass(frozen=True)
class Reason:
    kind: Kind
    text: str

    def __str__(self) -> str:
        return self.text


@dataclass(frozen=True)
class CaseResult:
    id: str
    label: str
    passed: bool
    message: str


@dataclass
class TestResult:
    """The trusted verdict on one test cell.

    ``visible_output`` is what the student's own visible check printed in the
    grading run (capped); it is shown back to them and never used for the score.
    """

    score: float
    max: float
    passed: int
    total: int
    visible_check_passed: bool
    cases: list[CaseResult] = field(default_factory=list)
    visible_output: str = ""
    visible_images: list[str] = field(default_factory=list)


# A submission can make thousands of distinct reasons (one per dropped attachment):
# the record keeps the first ones and says how many more there were.
MAX_REASONS = 200


@dataclass
class NotebookRecord:
    reasons: list[Reason] = field(default_factory=list)
    tests: dict[str, TestResult] = field(default_factory=dict)
    more_reasons: int = 0  # reasons beyond MAX_REASONS, counted but not kept

    def __post_init__(self):
        self._texts = {r.text for r in self.reasons}  # not a field: never written

    def add(self, kind: Kind, text: str) -> None:
        if text in self._texts:
            return
        if len(self.reasons) >= MAX_REASONS:
            self.more_reasons += 1
            return
        self._texts.add(text)
        self.reasons.append(Reason(Kind(kind), text))


@dataclass
class GradingRecord:
    assignment: str
    student: str
    notebooks: dict[str, NotebookRecord] = field(default_factory=dict)

    def notebook(self, name: str) -> NotebookRecord:
        return self.notebooks.setdefault(name, NotebookRecord())

    def add(self, notebook: str, kind: Kind, text: str) -> None:
        self.notebook(notebook).add(kind, text)

    def reasons(self) -> list[Reason]:
        return [r for nb in self.notebooks.values() for r in nb.reasons]

    def has(self, kind: Kind) -> bool:
        return any(r.kind == kind for r in self.reasons())

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=1)

    @classmethod
    def from_json(cls, text: str) -> "GradingRecord":
        data = json.loads(text)
        notebooks = {}
        for name, nb in data["notebooks"].items():
            tests = {tid: TestResult(**{**t, "cases": [CaseResult(**c) for c in t["cases"]]})
                     for tid, t in nb["tests"].items()}
            notebooks[name] = NotebookRecord([Reason(Kind(r["kind"]), r["text"]) for r in nb["reasons"]], tests,
                                             nb.get("more_reasons", 0))
        return cls(data["assignment"], data["student"], notebooks)


def path_of(course, assignment: str, student: str) -> Path:
    # A folder per student: its name is the student's folder name, which exists, so
    # it is never too long (a suffix on a 250-byte id would be).
    return course.root / "grading" / "records" / assignment / student / "record.json"


def write(course, record: GradingRecord) -> None:
    """Replace the submission's record (atomically: a reader never sees half of one)."""
    path = path_of(course, record.assignment, record.student)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"record.tmp{os.getpid()}")
    tmp.write_text(record.to_json())
    os.replace(tmp, path)


def read(course, assignment: str, student: str) -> GradingRecord:
    """The submission's record; an empty one if it was never graded."""
    path = path_of(course, assignment, student)
    if not path.exists():
        return GradingRecord(assignment, student)
    return GradingRecord.from_json(path.read_text())


def recorded_students(course, assignment: str) -> list[str]:
    """Every student with a record for ``assignment``."""
    folder = path_of(course, assignment, "_").parent.parent
    return sorted(p.parent.name for p in folder.glob("*/record.json")) if folder.exists() else []
