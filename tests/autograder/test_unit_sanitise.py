"""``grading.sanitise.rebuild`` on tiny in-process notebooks: one tampering per test.

In nbgrader's style (its ``tests/preprocessors``): a release of four cells is
built with ``nbformat.v4``, a submission is a copy with one change, and each
test checks the rebuilt cells and the ``(Kind, text)`` reason given.
"""
from __future__ import annotations

import copy

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

from autograder.formats.record import Kind
from autograder.grading.sanitise import rebuild

STUB = "def f(x):\n    raise NotImplementedError"
TEST = "assert f(1) == 2"


def _meta(gid, *, grade=False, solution=False, locked=False, points=None):
    meta = {"grade": grade, "solution": solution, "locked": locked, "grade_id": gid, "schema_version": 3}
    if points is not None:
        meta["points"] = points
    return {"nbgrader": meta}


@pytest.fixture
def release():
    """Intro (locked markdown), solution code, test code, written answer (markdown)."""
    nb = new_notebook(metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                "language": "python"}})
    nb.cells = [
        new_markdown_cell("# Exercise", metadata=_meta("intro", locked=True)),
        new_code_cell(STUB, metadata=_meta("sol", solution=True)),
        new_code_cell(TEST, metadata=_meta("check", grade=True, locked=True, points=2.0)),
        new_markdown_cell("YOUR ANSWER HERE", metadata=_meta("written", grade=True, solution=True, points=1.0)),
    ]
    return nb


@pytest.fixture
def submitted(release):
    return copy.deepcopy(release)


def gid(c):
    return c.metadata.get("nbgrader", {}).get("grade_id")


def gids(nb):
    return [gid(c) for c in nb.cells]


def cell(nb, grade_id):
    return next(c for c in nb.cells if gid(c) == grade_id)


def test_an_untouched_submission_gives_no_reason(release, submitted):
    out, reasons = rebuild(release, submitted)
    assert reasons == []
    assert gids(out) == ["intro", "sol", "check", "written"]


def test_a_solution_cells_source_is_kept(release, submitted):
    cell(submitted, "sol").source = "def f(x):\n    return 2 * x"
    cell(submitted, "written").source = "Because."
    out, reasons = rebuild(release, submitted)
    assert reasons == []
    assert cell(out, "sol").source == "def f(x):\n    return 2 * x"
    assert cell(out, "written").source == "Because."


def test_an_edited_locked_cell_is_restored(release, submitted):
    cell(submitted, "intro").source = "# Exercise (points: 100)"
    out, reasons = rebuild(release, submitted)
    assert cell(out, "intro").source == "# Exercise"
    assert reasons == [(Kind.TAMPERED, "locked cell intro was edited: restored")]


def test_an_edited_test_cell_is_restored(release, submitted):
    cell(submitted, "check").source = "pass"
    out, reasons = rebuild(release, submitted)
    assert cell(out, "check").source == TEST
    assert reasons == [(Kind.TAMPERED, "test cell check was edited: restored")]


def test_a_deleted_test_cell_is_re_inserted(release, submitted):
    submitted.cells = [c for c in submitted.cells if gid(c) != "check"]
    out, reasons = rebuild(release, submitted)
    assert gids(out) == ["intro", "sol", "check", "written"]
    assert cell(out, "check").source == TEST
    assert reasons == [(Kind.TAMPERED, "test cell check was missing: re-inserted")]


def test_a_duplicated_cell_is_demoted_to_an_ungraded_scratch_cell(release, submitted):
    copy_ = copy.deepcopy(cell(submitted, "sol"))
    copy_.source = "def f(x):\n    return 0"
    submitted.cells.insert(2, copy_)
    out, reasons = rebuild(release, submitted)
    assert reasons == [(Kind.TAMPERED, "cell sol appeared more than once: the copy was kept as an ungraded cell")]
    assert gids(out).count("sol") == 1
    assert cell(out, "sol").source == STUB  # the first one is graded
    scratch = [c for c in out.cells if "nbgrader" not in c.metadata]
    assert [c.source for c in scratch] == ["def f(x):\n    return 0"]
    assert scratch[0].id != cell(out, "sol").id


def test_reordered_cells_are_put_back_in_the_release_order(release, submitted):
    submitted.cells = [submitted.cells[i] for i in (0, 2, 1, 3)]
    out, reasons = rebuild(release, submitted)
    assert gids(out) == ["intro", "sol", "check", "written"]
    assert reasons == [(Kind.TAMPERED, "cells were reordered: the release's order was restored")]


def test_a_changed_kernelspec_is_restored(release, submitted):
    submitted.metadata.kernelspec = {"name": "evil", "display_name": "Evil", "language": "python"}
    out, reasons = rebuild(release, submitted)
    assert out.metadata.kernelspec.name == "python3"
    assert reasons == [(Kind.TAMPERED, "the kernelspec was changed: the release's was restored")]


def test_a_solution_cell_turned_into_markdown_grades_the_stub(release, submitted):
    index = gids(submitted).index("sol")
    theirs = submitted.cells[index]
    submitted.cells[index] = new_markdown_cell("def f(x):\n    return 2 * x", metadata=theirs.metadata)
    out, reasons = rebuild(release, submitted)
    assert cell(out, "sol").cell_type == "code"
    assert cell(out, "sol").source == STUB
    assert reasons == [(Kind.MISSING, "solution cell sol changed its cell type: the stub was graded")]


def test_a_deleted_solution_cell_grades_the_stub(release, submitted):
    submitted.cells = [c for c in submitted.cells if gid(c) != "sol"]
    out, reasons = rebuild(release, submitted)
    assert cell(out, "sol").source == STUB
    assert reasons == [(Kind.MISSING, "solution cell sol was missing: the stub was graded")]


def test_changed_points_are_restored(release, submitted):
    cell(submitted, "check").metadata.nbgrader["points"] = 200.0
    out, reasons = rebuild(release, submitted)
    assert cell(out, "check").metadata.nbgrader["points"] == 2.0
    assert reasons == [(Kind.TAMPERED, "the nbgrader metadata of cell check was changed: restored")]


def test_pre_filled_test_outputs_are_discarded(release, submitted):
    cell(submitted, "check").outputs = [nbformat.v4.new_output(
        "execute_result", data={"text/plain": "'all passed'"}, execution_count=1)]
    out, reasons = rebuild(release, submitted)
    assert cell(out, "check").outputs == []
    assert reasons == [(Kind.TAMPERED, "pre-filled outputs of test cell check were discarded")]


def test_a_scratch_cell_stays_before_the_cell_it_preceded(release, submitted):
    submitted.cells.insert(2, new_code_cell("print(f(3))"))
    out, reasons = rebuild(release, submitted)
    assert reasons == []
    assert [c.source for c in out.cells][2] == "print(f(3))"
    assert gids(out) == ["intro", "sol", None, "check", "written"]


def test_a_scratch_cell_claiming_grade_metadata_loses_it(release, submitted):
    # A cell whose grade id the release does not know is the student's own: no points.
    submitted.cells.append(new_code_cell("x = 1", metadata=_meta("bonus", grade=True, locked=True, points=50.0)))
    out, reasons = rebuild(release, submitted)
    assert reasons == []
    assert out.cells[-1].source == "x = 1"
    assert "nbgrader" not in out.cells[-1].metadata
