"""A submission's points as the gradebook holds them: auto, by hand, pending, late.

Read by feedback (the notebook pages and the index page) and by the report.
Hand grades are the markdown grade cells (written answers); a hand grade is
*pending* while nbgrader says it needs a manual grade or it has no score yet.
Only the grader's own comment (``manual_comment``) is kept: nbgrader's
automatic "No response." is not a grader's word.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from nbgrader.api import Gradebook, MissingEntry


@dataclass(frozen=True)
class HandGrade:
    grade_id: str
    score: float | None  # None while pending
    max: float
    comment: str  # the grader's own comment, "" if none


@dataclass
class NotebookStanding:
    name: str
    raw: float = 0.0  # nbgrader's score, before the late penalty
    max: float = 0.0
    late: float = 0.0
    auto: float = 0.0
    auto_max: float = 0.0
    hand: list[HandGrade] = field(default_factory=list)
    comments: dict[str, str] = field(default_factory=dict)  # solution grade id -> the grader's comment

    @property
    def hand_points(self) -> float:
        return sum(h.score or 0.0 for h in self.hand)

    @property
    def hand_max(self) -> float:
        return sum(h.max for h in self.hand)

    @property
    def pending(self) -> int:
        return sum(h.score is None for h in self.hand)

    @property
    def total(self) -> float:
        return self.raw - self.late  # the export's score


@dataclass
class Standing:
    assignment: str
    student: str
    in_gradebook: bool = False
    notebooks: dict[str, NotebookStanding] = field(default_factory=dict)

    def _sum(self, attribute: str) -> float:
        return sum(getattr(nb, attribute) for nb in self.notebooks.values())

    raw = property(lambda self: self._sum("raw"))
    max = property(lambda self: self._sum("max"))
    late = property(lambda self: self._sum("late"))
    auto = property(lambda self: self._sum("auto"))
    auto_max = property(lambda self: self._sum("auto_max"))
    hand_points = property(lambda self: self._sum("hand_points"))
    hand_max = property(lambda self: self._sum("hand_max"))
    pending = property(lambda self: int(self._sum("pending")))
    total = property(lambda self: self._sum("total"))


def read_standing(gb: Gradebook, assignment: str, student: str) -> Standing:
    standing = Standing(assignment, student)
    try:
        submission = gb.find_submission(assignment, student)
    except MissingEntry:
        return standing
    standing.in_gradebook = True
    for nb in sorted(submission.notebooks, key=lambda n: n.name):
        entry = NotebookStanding(nb.name, raw=nb.score or 0.0, max=nb.max_score or 0.0,
                                 late=nb.late_submission_penalty or 0.0)
        comments = {c.name: (c.manual_comment or "").strip() for c in nb.comments}
        for grade in sorted(nb.grades, key=lambda g: g.name):
            if grade.cell.cell_type == "code":
                entry.auto += grade.score or 0.0
                entry.auto_max += grade.max_score
            else:
                pending = grade.needs_manual_grade or grade.score is None
                entry.hand.append(HandGrade(grade.name, None if pending else grade.score, grade.max_score,
                                            comments.pop(grade.name, "")))
        entry.comments = {name: text for name, text in comments.items() if text}
        standing.notebooks[nb.name] = entry
    return standing


def standing_of(db_url: str, assignment: str, student: str) -> Standing:
    with Gradebook(db_url) as gb:
        return read_standing(gb, assignment, student)
