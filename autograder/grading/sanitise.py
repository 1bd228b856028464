"""Our nbgrader preprocessors for release and sanitising.

``StubClearSolutions`` releases the exercise's own stub (signature and
docstring) instead of nbgrader's generic one. ``RebuildFromRelease`` puts a
submission back into the release's shape before anything runs: locked and
test cells come from the release, solution cells from the student, deleted
cells are re-inserted, duplicates and foreign cells are demoted to scratch.
"""
from __future__ import annotations

import uuid

import nbformat
from nbgrader.preprocessors import ClearSolutions, NbGraderPreprocessor
from traitlets import Unicode

from autograder.formats.cells import grade_id, nbgrader_meta
from autograder.formats.record import Kind, NotebookRecord
from autograder.grading.formgrader_safety import safe_attachments
from autograder.paths import Course


class StubClearSolutions(ClearSolutions):
    """Replace a solution cell by ``metadata.cvc.stub`` where the exercise gave one."""

    def _replace_solution_region(self, cell, language):
        stub = cell.metadata.get("cvc", {}).pop("stub", None)
        if not cell.metadata.get("cvc"):
            cell.metadata.pop("cvc", None)
        if stub is None:
            return super()._replace_solution_region(cell, language)
        cell.source = stub
        return True


def _keep_attachments(cell, theirs, reasons, where):
    """Give ``cell`` the student's pasted images (``theirs``), PNG/JPEG/GIF within the size cap."""
    cell.pop("attachments", None)
    if cell.cell_type not in ("markdown", "raw") or not theirs.get("attachments"):
        return
    kept, dropped = safe_attachments(theirs["attachments"])
    reasons.extend((Kind.ACTIVE_CONTENT, f"cell {where}: {reason}") for reason in dropped)
    if kept:
        cell.attachments = kept


def _scratch(cell, reasons=None, where="a scratch cell"):
    """A student's own cell: kept, but it carries no nbgrader identity."""
    theirs = cell
    cell = nbformat.from_dict(cell)
    cell.metadata.pop("nbgrader", None)
    if "id" in cell:
        cell.id = uuid.uuid4().hex[:8]  # a copy of a release cell must not share its id
    _keep_attachments(cell, theirs, [] if reasons is None else reasons, where)
    return cell


IDENTITY_KEYS = ("grade", "solution", "locked", "points", "grade_id", "checksum", "cell_type")


def rebuild(template, submitted):
    """Return (notebook, reasons): ``submitted`` merged into ``template``'s cells.

    Each reason is a ``(Kind, text)`` pair (see :mod:`autograder.formats.record`).

    Each template cell is an anchor. A student's cell without a known grade id
    (their own scratch cell) stays just before the next anchor it preceded.
    Locked and test cells, their nbgrader metadata and the kernelspec always
    come from the template; only solution cells keep the student's source (and,
    for markdown, their pasted images: see :func:`safe_attachments`).
    """
    reasons = []
    anchors = {grade_id(c): c for c in template.cells}
    first = {}
    before = {}  # grade id -> scratch cells that came before it
    pending = []
    for cell in submitted.cells:
        gid = grade_id(cell)
        if gid in anchors and gid not in first:
            first[gid] = cell
            before[gid], pending = pending, []
        elif gid in anchors:
            reasons.append((Kind.TAMPERED, f"cell {gid} appeared more than once: the copy was kept as an ungraded cell"))
            pending.append(_scratch(cell, reasons))
        else:
            pending.append(_scratch(cell, reasons))
    order = [gid for gid in (grade_id(c) for c in template.cells) if gid in first]
    if [gid for gid in first] != order:
        reasons.append((Kind.TAMPERED, "cells were reordered: the release's order was restored"))
    if submitted.metadata.get("kernelspec", {}).get("name") != template.metadata.get("kernelspec", {}).get("name"):
        reasons.append((Kind.TAMPERED, "the kernelspec was changed: the release's was restored"))
    cells = []
    for tcell in template.cells:
        gid = grade_id(tcell)
        cells.extend(before.get(gid, []))
        mine = first.get(gid)
        meta = nbgrader_meta(tcell)
        if mine is not None:
            theirs = nbgrader_meta(mine)
            if any(theirs.get(k) != meta.get(k) for k in IDENTITY_KEYS if k in meta or k in theirs):
                reasons.append((Kind.TAMPERED, f"the nbgrader metadata of cell {gid} was changed: restored"))
            if meta.get("grade") and mine.cell_type == "code" and any(
                    o.get("output_type") == "execute_result" for o in mine.get("outputs", [])):
                reasons.append((Kind.TAMPERED, f"pre-filled outputs of test cell {gid} were discarded"))
        if meta.get("solution") and mine is not None and mine.cell_type == tcell.cell_type:
            cell = nbformat.from_dict(tcell)
            cell.source = mine.source
            # A pasted image lives in the cell's attachments, not its source: without
            # them the answer loses its figure and nbconvert cannot render the cell.
            _keep_attachments(cell, mine, reasons, gid)
            cells.append(cell)
            continue
        if meta.get("solution"):
            what = "was missing" if mine is None else "changed its cell type"
            reasons.append((Kind.MISSING, f"solution cell {gid} {what}: the stub was graded"))
        elif mine is None and meta.get("grade"):
            reasons.append((Kind.TAMPERED, f"test cell {gid} was missing: re-inserted"))
        elif mine is not None and (mine.source != tcell.source or mine.cell_type != tcell.cell_type):
            kind = "test" if meta.get("grade") else "locked"
            reasons.append((Kind.TAMPERED, f"{kind} cell {gid} was edited: restored"))
        cells.append(nbformat.from_dict(tcell))
    cells.extend(pending)
    out = nbformat.from_dict(template)
    out.cells = cells
    return out, reasons


class RebuildFromRelease(NbGraderPreprocessor):
    """Sanitise a submission against the released notebook (see :func:`rebuild`)."""

    course_root = Unicode("").tag(config=True)

    def preprocess(self, nb, resources):
        info = resources["nbgrader"]
        course = Course.at(self.course_root)
        path = course.release(info["assignment"]) / f"{info['notebook']}.ipynb"
        template = nbformat.read(path, as_version=4)
        rebuilt, reasons = rebuild(template, nb)
        record = resources.setdefault("cvc_record", NotebookRecord())
        for kind, text in reasons:
            record.add(kind, text)
        return rebuilt, resources


class ReplayExecuted(NbGraderPreprocessor):
    """Take the notebook a grading worker sanitised, executed, scored and made inert.

    The worker ran the full sanitising stages, so nothing of the submitted file
    is used here. ``grade`` checks that every executed notebook exists before
    nbgrader is called: a missing one is the grader's own failure, never a score.
    """

    course_root = Unicode("", help="The course directory (where grading/executed is).").tag(config=True)

    def preprocess(self, nb, resources):
        info = resources["nbgrader"]
        course = Course.at(self.course_root)
        path = course.executed(info["student"], info["assignment"]) / f"{info['notebook']}.ipynb"
        return nbformat.read(path, as_version=4), resources
