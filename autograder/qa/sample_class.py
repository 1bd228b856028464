"""``sample-class``: a small class of generated submissions (never committed).

perfect, blank, a mutant that passes the visible check, the mutant with its
test cell edited to ``pass``, the mutant with its test cell deleted, an
infinite loop, and a file that is not JSON.
"""
from __future__ import annotations

import argparse
import shutil

import nbformat

from autograder.qa.mutants import catalogue
from autograder.formats.cells import grade_id, is_solution
from autograder.formats.hidden import read_manifest
from autograder.paths import Course

SAMPLE_ASSIGNMENT = "ch3-histeq"


def strip_markers(source: str) -> str:
    return "\n".join(l for l in source.split("\n") if "### BEGIN SOLUTION" not in l and "### END SOLUTION" not in l)


def release_notebook(course: Course, assignment: str, name: str):
    return nbformat.read(course.release(assignment) / f"{name}.ipynb", as_version=4)


def solved_notebook(course: Course, assignment: str, name: str):
    """The release with every solution cell filled in from the source (the reference)."""
    nb = release_notebook(course, assignment, name)
    source = nbformat.read(course.source(assignment) / f"{name}.ipynb", as_version=4)
    answers = {grade_id(c): strip_markers(c.source) for c in source.cells if is_solution(c)}
    for cell in nb.cells:
        if grade_id(cell) in answers:
            cell.source = answers[grade_id(cell)]
    return nb


def cell_by_id(nb, wanted):
    return next(c for c in nb.cells if grade_id(c) == wanted)


def write_submission(course: Course, student: str, assignment: str, name: str, nb=None, raw: bytes | None = None):
    folder = course.submitted(student, assignment)
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    path = folder / f"{name}.ipynb"
    if raw is not None:
        path.write_bytes(raw)
    else:
        nbformat.write(nb, path)
    (folder / "timestamp.txt").write_text("2026-12-01 12:00:00.000000 UTC")
    return path


def make(course: Course, assignment: str = SAMPLE_ASSIGNMENT) -> list[str]:
    name = sorted(p.stem for p in course.release(assignment).glob("*.ipynb"))[0]
    mutant = next(m for m in catalogue(assignment) if m.passes_visible)

    def mutated():
        nb = solved_notebook(course, assignment, name)
        cell = cell_by_id(nb, mutant.grade_id)
        cell.source = mutant.apply(cell.source)
        return nb

    manifest = read_manifest(course.hidden(assignment, name))
    test_id = next(t for t, e in manifest.tests.items() if e.solution == mutant.grade_id)
    class_ = {}
    class_["perfect"] = solved_notebook(course, assignment, name)
    class_["blank"] = release_notebook(course, assignment, name)
    class_["mutant"] = mutated()
    edited = mutated()
    cell_by_id(edited, test_id).source = "pass"
    class_["mutant-test-edited"] = edited
    deleted = mutated()
    deleted.cells = [c for c in deleted.cells if grade_id(c) != test_id]
    class_["mutant-test-deleted"] = deleted
    loop = solved_notebook(course, assignment, name)
    cell_by_id(loop, mutant.grade_id).source = "while True:\n    pass"
    class_["infinite-loop"] = loop
    for student, nb in class_.items():
        write_submission(course, student, assignment, name, nb)
    write_submission(course, "invalid-json", assignment, name, raw=b'{"cells": [ {"cell_type": "code", ')
    return sorted([*class_, "invalid-json"])


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    names = make(course, args.assignment)
    print(f"sample class of {args.assignment}: {', '.join(names)}")


def add_parser(sub):
    p = sub.add_parser("sample-class", help="generate the sample class's submissions", description=__doc__)
    p.add_argument("assignment", nargs="?", default=SAMPLE_ASSIGNMENT)
    p.set_defaults(run=run)
    return p
