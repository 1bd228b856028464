"""Trusted scoring: compare the collected answers with the reference's, outside the kernel.

Runs in the instructor's process after ``StudentExecute`` and before nbgrader's
``SaveAutoGrades``. It rewrites each test cell's outputs into a verdict that
``nbgrader.utils.determine_grade`` understands: an ``error`` output for 0, an
``execute_result`` holding the partial score otherwise. Messages never contain
hidden inputs, expected values or the student's own exception text for a
hidden case (which could echo the inputs).
"""
from __future__ import annotations

import builtins
import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from nbformat.v4 import new_output
from nbgrader.preprocessors import NbGraderPreprocessor
from traitlets import Unicode

from . import ledger
from .banned import find_banned_in_cells
from .paths import Course


@dataclass
class CaseVerdict:
    case: str
    label: str
    passed: bool
    message: str


# Exception names that may be shown as they are; any other name could carry data.
KNOWN_EXCEPTIONS = {n for n in dir(builtins) if isinstance(getattr(builtins, n), type)
                    and issubclass(getattr(builtins, n), BaseException)} | {
    "gaierror", "herror", "timeout", "LinAlgError", "AxisError", "CheckFailed"}


def _load_parts(folder: Path, count: int) -> list[np.ndarray]:
    parts = []
    for i in range(count):
        # allow_pickle=False: an object array in a forged file is refused here.
        parts.append(np.load(folder / f"{i}.npy", allow_pickle=False))
    return parts


def compare_array(got, want: np.ndarray, *, exact_dtype: bool, rtol: float, atol: float) -> str | None:
    """Return None if ``got`` is an acceptable answer for ``want``, else a short reason."""
    if type(got) is not np.ndarray:
        return f"an answer must be a numpy array or number, got {type(got).__name__}"
    if exact_dtype and got.dtype != want.dtype:
        return f"dtype {got.dtype}, expected {want.dtype}"
    if not exact_dtype and got.dtype.kind != want.dtype.kind and not (
        got.dtype.kind in "iu" and want.dtype.kind in "iu"
    ):
        return f"dtype kind {got.dtype} does not match the expected kind"
    if got.shape != want.shape:
        return f"shape {got.shape}, expected {want.shape}"
    if got.dtype.kind in "fc":
        if np.isnan(got).any():
            return "contains NaN"
        if not np.array_equal(np.isinf(got), np.isinf(want)) or not np.array_equal(
            got[np.isinf(got)], want[np.isinf(want)]
        ):
            return "has ±inf where none is expected"
        finite = np.isfinite(want)
        bad = ~np.isclose(got[finite], want[finite], rtol=rtol, atol=atol)
    elif got.dtype.kind in "iub" and want.dtype.kind in "iub":
        bad = got.astype(np.int64) != want.astype(np.int64)
    else:
        bad = got != want
    wrong = int(np.count_nonzero(bad))
    if wrong:
        return f"{wrong} of {want.size} values differ"
    return None


def judge_case(answer_dir: Path, expected_dir: Path) -> str | None:
    """Compare one collected answer with its expected value; None means it passed."""
    meta = json.loads((expected_dir / "meta.json").read_text())
    # Everything under answer_dir was written by the student's kernel, possibly by a
    # thread racing the collector: any failure to read it is that answer's failure.
    try:
        record = json.loads((answer_dir / "result.json").read_text())
    except Exception:  # noqa: BLE001 - hostile input, any exception type
        return "no answer was collected (the kernel stopped or timed out first)"
    status = record.get("status") if isinstance(record, dict) else None
    # Every message is chosen here from a fixed vocabulary: the record is written by
    # the student's kernel, so none of its text (which could quote a hidden input) is shown.
    if status == "error":
        name = str(record.get("error", "")).split(":")[0]
        return f"raised {name}" if name in KNOWN_EXCEPTIONS else "raised an exception"
    if status == "timeout":
        return "took too long"
    if status == "missing":
        return "the function or variable is not defined"
    if status != "ok":
        return "an answer must be a numpy array or number"
    if record.get("structure") != meta["structure"]:
        return "returned a tuple" if meta["structure"] == "single" else "should return a tuple"
    count = meta["parts"]
    try:
        got = _load_parts(answer_dir, count)
    except Exception as exc:  # noqa: BLE001 - truncated, forged or racing files
        name = type(exc).__name__
        return f"the answer could not be read safely ({name if name in KNOWN_EXCEPTIONS else 'unreadable'})"
    want = _load_parts(expected_dir, count)
    for i, (g, w) in enumerate(zip(got, want)):
        problem = compare_array(g, w, exact_dtype=meta["exact_dtype"], rtol=meta["rtol"], atol=meta["atol"])
        if problem:
            return problem if count == 1 else f"item {i}: {problem}"
    return None


def _visible_text(outputs) -> str:
    """The student's own check output, as plain text (it cannot set the grade)."""
    lines = []
    for out in outputs:
        if out.output_type == "stream":
            lines.append(out.text)
        elif out.output_type == "error":
            lines.append(f"{out.ename}: {out.evalue}\n")
        elif out.output_type in ("execute_result", "display_data"):
            lines.append(str(out.get("data", {}).get("text/plain", "")) + "\n")
    return "".join(lines)[-4000:]


class TrustedScoring(NbGraderPreprocessor):
    """Write each test cell's verdict from collected answers and expected outputs."""

    course_root = Unicode("").tag(config=True)

    def preprocess(self, nb, resources):
        info = resources["nbgrader"]
        course = Course.at(self.course_root)
        assignment, student, notebook = info["assignment"], info["student"], info["notebook"]
        hidden = course.hidden(assignment, notebook)
        manifest_path = hidden / "manifest.json"
        if not manifest_path.exists():
            return nb, resources
        manifest = json.loads(manifest_path.read_text())
        answers = course.answers(student, assignment, notebook)
        # Banned names are checked in every cell the student could write, not only the
        # solution cell: a scratch cell could otherwise redefine the function.
        written = [c.source for c in nb.cells
                   if c.cell_type == "code" and not c.metadata.get("nbgrader", {}).get("locked")]
        tests = {}
        for cell in nb.cells:
            test_id = cell.metadata.get("nbgrader", {}).get("grade_id")
            if test_id not in manifest["tests"]:
                continue
            entry = manifest["tests"][test_id]
            violations = find_banned_in_cells(written, entry["banned"])
            verdicts = []
            for case in entry["cases"]:
                if violations:
                    problem = "not run: the solution " + "; ".join(violations)
                else:
                    problem = judge_case(answers / test_id / case["id"], hidden / "expected" / test_id / case["id"])
                verdicts.append(CaseVerdict(case["id"], case["label"], problem is None, problem or "passed"))
            if violations:
                ledger.add_reason(course, assignment, student, notebook,
                                  f"{entry['solution']}: " + "; ".join(violations))
            passed = sum(v.passed for v in verdicts)
            score = round(entry["points"] * passed / len(verdicts), 2)
            # Whether the student's own run of the visible check raised: kept for
            # feedback and for the mutant tests, never used for the score.
            visible_ok = not any(o.output_type == "error" for o in cell.outputs)
            tests[test_id] = {"score": score, "max": entry["points"], "passed": passed,
                              "total": len(verdicts), "visible_check_passed": visible_ok,
                              "cases": [asdict(v) for v in verdicts]}
            cell.outputs = self._verdict_outputs(cell.outputs, verdicts, score)
        ledger.set_tests(course, assignment, student, notebook, tests)
        return nb, resources

    @staticmethod
    def _verdict_outputs(outputs, verdicts, score):
        visible = _visible_text(outputs)
        report = [f"Graded on {len(verdicts)} cases: {sum(v.passed for v in verdicts)} passed."]
        report += [f"  {'ok  ' if v.passed else 'FAIL'} {v.label}: {v.message}" for v in verdicts]
        text = ("Your check printed:\n" + visible + "\n" if visible.strip() else "") + "\n".join(report) + "\n"
        result = [new_output("stream", name="stdout", text=text)]
        if score == 0:
            result.append(new_output("error", ename="NoCasesPassed", evalue="no hidden case passed",
                                     traceback=["no hidden case passed"]))
        else:
            result.append(new_output("execute_result", data={"text/plain": repr(score)}, execution_count=None))
        return result
