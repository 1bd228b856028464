"""Mutants: single textual edits of a solution region, for tests and the sample class."""
from __future__ import annotations

import ast
from dataclasses import dataclass

from autograder.authoring.exercise import exercise_module
from autograder.paths import EXERCISES


@dataclass(frozen=True)
class Mutant:
    """One deliberate mistake: replace ``find`` by ``replace`` in one function's own code.

    ``function`` names the function of the inlined solution cell whose body the
    edit applies to: the cell's own function or one of the helpers nested in it
    (``_equalization_columns`` in ``equalize_histogram``). ``find`` must occur
    exactly once in that function's own code, not counting the functions and
    classes defined inside it, so the same text elsewhere in the cell (another
    helper, a docstring of another function) is never edited by mistake.

    A numeric-answer cell holds no function, only ``name = value`` lines:
    there ``function`` is ``None`` and ``find`` must occur exactly once in the
    whole cell (``"option = "`` -> ``"option = 5 - "``, a wrong choice).
    """

    name: str
    grade_id: str  # the solution cell it edits
    function: str | None  # the function, in that cell, whose body holds the edit; None for an answers cell
    find: str
    replace: str
    passes_visible: bool
    note: str = ""

    def apply(self, source: str) -> str:
        if self.function is None:
            (start, end), nested = (0, len(source)), []
        else:
            (start, end), nested = function_spans(source, self.function)
        hits = [at for at in _occurrences(source, self.find, start, end)
                if not any(a < at + len(self.find) and at < b for a, b in nested)]
        if len(hits) != 1:
            raise ValueError(f"mutant {self.name}: {self.find!r} occurs {len(hits)} times "
                             f"in the body of {self.function or 'the answers cell'}")
        at = hits[0]
        return source[:at] + self.replace + source[at + len(self.find):]


def _occurrences(text: str, find: str, start: int, end: int) -> list[int]:
    """Every index in ``[start, end)`` where ``find`` begins and ends before ``end`` (overlaps too)."""
    found, at = [], text.find(find, start, end)
    while at != -1:
        found.append(at)
        at = text.find(find, at + 1, end)
    return found


def function_spans(source: str, function: str):
    """The one definition of ``function`` in ``source``: its span and those of the definitions inside it.

    Returns ``((start, end), [(start, end), ...])`` as character offsets. The
    definition may be nested at any depth; decorators are not part of a span.
    """
    defs = (ast.FunctionDef, ast.AsyncFunctionDef)
    found = [node for node in ast.walk(ast.parse(source)) if isinstance(node, defs) and node.name == function]
    if len(found) != 1:
        raise ValueError(f"{len(found)} definitions of {function!r} in the solution cell, not one")
    node = found[0]
    lines = source.split("\n")

    def span(n: ast.AST) -> tuple[int, int]:
        def offset(lineno: int, col: int) -> int:
            # ast counts columns in UTF-8 bytes.
            before = sum(len(line) + 1 for line in lines[:lineno - 1])
            return before + len(lines[lineno - 1].encode()[:col].decode())
        return offset(n.lineno, n.col_offset), offset(n.end_lineno, n.end_col_offset)

    inner = [span(n) for n in ast.walk(node) if n is not node and isinstance(n, defs + (ast.ClassDef,))]
    return span(node), inner


def _module(assignment: str):
    return exercise_module(EXERCISES / assignment, "mutants")


def catalogue(assignment: str) -> list[Mutant]:
    """The assignment's mutants (``MUTANTS`` in its ``mutants.py``)."""
    return list(_module(assignment).MUTANTS)


def no_visible_passing(assignment: str) -> dict[str, str]:
    """Solution cells for which no mutant can pass the visible check, with the reason why.

    ``NO_VISIBLE_PASSING = {"grade-id": "why"}`` in ``mutants.py``; empty by default.
    """
    return dict(getattr(_module(assignment), "NO_VISIBLE_PASSING", {}))
