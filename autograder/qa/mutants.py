"""Mutants: single textual edits of a solution region, for tests and the sample class."""
from __future__ import annotations

import importlib.util
from dataclasses import dataclass

from autograder.paths import EXERCISES


@dataclass(frozen=True)
class Mutant:
    name: str
    grade_id: str  # the solution cell it edits
    find: str
    replace: str
    passes_visible: bool
    note: str = ""

    def apply(self, source: str) -> str:
        if source.count(self.find) != 1:
            raise ValueError(f"mutant {self.name}: {self.find!r} occurs {source.count(self.find)} times")
        return source.replace(self.find, self.replace)


def _module(assignment: str):
    path = EXERCISES / assignment / "mutants.py"
    spec = importlib.util.spec_from_file_location(f"cvc_mutants_{assignment.replace('-', '_')}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def catalogue(assignment: str) -> list[Mutant]:
    """The assignment's mutants (``MUTANTS`` in its ``mutants.py``)."""
    return list(_module(assignment).MUTANTS)


def no_visible_passing(assignment: str) -> dict[str, str]:
    """Solution cells for which no mutant can pass the visible check, with the reason why.

    ``NO_VISIBLE_PASSING = {"grade-id": "why"}`` in ``mutants.py``; empty by default.
    """
    return dict(getattr(_module(assignment), "NO_VISIBLE_PASSING", {}))
