"""nbgrader's cell metadata, read in one place (with nbgrader's own predicates)."""
from __future__ import annotations

from nbgrader.utils import is_grade, is_locked, is_solution

__all__ = ["grade_id", "is_grade", "is_locked", "is_solution", "nbgrader_meta"]


def nbgrader_meta(cell) -> dict:
    """The cell's ``nbgrader`` metadata ({} for a student's own cell)."""
    return cell.get("metadata", {}).get("nbgrader", {})


def grade_id(cell) -> str | None:
    """The cell's nbgrader id, or None for a cell without one."""
    return nbgrader_meta(cell).get("grade_id")
