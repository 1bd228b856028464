"""What students call an exercise: "Part A · adjust_gain_bias", not ``gain-bias-check``.

The part comes from the source notebook's level-2 markdown heading before the
graded cell (``## Part A: gain and bias (3 points)``), the function from the
hidden manifest. Both are instructor-side and trusted. Only heading lines of
locked markdown cells are read: never a solution cell (which holds the
inlined reference) or a written answer (which holds the model answer and
rubric). Anything not found falls back to the grade id.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import nbformat

from autograder.formats.hidden import read_manifest
from autograder.paths import Course

_HEADING = re.compile(r"##\s+(?P<text>[^#].*?)\s*#*\s*")
_POINTS = re.compile(r"\s*\([^()]*\bpoints?\)\s*$")


@dataclass(frozen=True)
class ExerciseName:
    part: str  # "Part A", or the grade id when nothing better is known
    function: str | None = None  # the graded function, for a "call" test
    subject: str | None = None  # the heading's words after the part, for answers and written cells
    written: bool = False

    @property
    def text(self) -> str:
        """Plain text: ``Part A · adjust_gain_bias``."""
        detail = self.function or self.subject
        return f"{self.part} · {detail}" if detail else self.part


def split_heading(heading: str) -> tuple[str, str | None]:
    """``"Part A: gain and bias (3 points)"`` -> ``("Part A", "gain and bias")``.

    >>> split_heading("Part C: the log transform (3 + 2 points)")
    ('Part C', 'the log transform')
    >>> split_heading("Quantise (3 points)")
    ('Quantise', None)
    >>> split_heading("Part A: `convolve` (5 points)")
    ('Part A', 'convolve')
    """
    text = _POINTS.sub("", heading).strip()
    part, _, subject = text.partition(":")
    subject = subject.replace("`", "").strip()
    return part.strip(), subject or None


def headings(nb) -> dict[str, str]:
    """Each grade id -> the last level-2 heading above its cell (in locked markdown cells only)."""
    found, current = {}, None
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        if cell.cell_type == "markdown" and not meta.get("solution") and not meta.get("grade"):
            for line in cell.source.splitlines():
                match = _HEADING.fullmatch(line.strip())
                if match:
                    current = match["text"]
        gid = meta.get("grade_id")
        if gid and current:
            found[gid] = current
    return found


def exercise_names(course: Course, assignment: str, notebook: str) -> dict[str, ExerciseName]:
    """Every known grade id of ``notebook`` -> its name, in the notebook's order.

    Use :func:`name_of` to look one up (it falls back to the id).
    """
    source: Path = course.source(assignment) / f"{notebook}.ipynb"
    try:
        nb = nbformat.read(source, as_version=4)
    except (OSError, ValueError):
        return {}
    above = headings(nb)
    manifest = read_manifest(course.hidden(assignment, notebook))
    tests = manifest.tests if manifest else {}
    names: dict[str, ExerciseName] = {}
    for cell in nb.cells:
        meta = cell.metadata.get("nbgrader", {})
        gid = meta.get("grade_id")
        if cell.cell_type == "markdown" and meta.get("grade") and gid in above:
            part, subject = split_heading(above[gid])
            names[gid] = ExerciseName(part, None, subject, written=True)
        elif gid in tests:
            entry = tests[gid]
            heading = above.get(entry.solution) or above.get(gid)
            function = entry.function if entry.kind == "call" else None
            if heading:
                part, subject = split_heading(heading)
                names[gid] = ExerciseName(part, function, None if function else subject)
            elif function:
                names[gid] = ExerciseName(gid, function)
    for gid, entry in tests.items():  # a comment on a solution cell is named like its test
        if gid in names:
            names.setdefault(entry.solution, names[gid])
    return names


def name_of(names: dict[str, ExerciseName], grade_id: str) -> ExerciseName:
    return names.get(grade_id) or ExerciseName(grade_id)
