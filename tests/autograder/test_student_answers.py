"""Students get full marks for honest answers, and the book's download runs on its own.

Numeric answers are values: every answer cell, written as a student writes it, gets full marks.

A student writes ``growth_3_to_9 = 9`` and ``g = [8, 3, -2, 4, 7, 2]``, not
``np.float64(9.0)`` or ``np.array(...)``. For every answer cell of every
assignment the expected values (read from the hidden folder the build wrote)
are turned into plain Python literals, an int wherever the value is integral,
and submitted into the untouched release. Those cells must score full marks,
and their visible check must call them OK: the check and the grader agree.
A second student writes every number as a float and every list as a tuple,
which is still the same value.
"""
import json
import subprocess
import sys
import zipfile

import numpy as np
import nbformat
import pytest

from autograder.authoring.build import assignments
from autograder.formats.hidden import expected_folder, read_expected, read_manifest
from autograder.paths import STUDENT_PYTHON, Course
from autograder.qa.sample_class import cell_by_id, release_notebook

from ..conftest import run_autograder
from .records import plain

pytestmark = pytest.mark.xdist_group("student-answers")
ASSIGNMENTS = assignments()


def _number(value, as_float):
    value = value.item() if hasattr(value, "item") else value
    if as_float:
        return float(value)
    if isinstance(value, float) and value.is_integer():
        return int(value)  # 9.0 -> 9: a count written as a count
    return value


def as_student_writes(value: np.ndarray, *, as_float=False):
    """The expected value as a plain Python literal: an int, a float or a list (tuple) of them."""
    if value.ndim == 0:
        return _number(value, as_float)
    items = [as_student_writes(v, as_float=as_float) for v in value]
    return tuple(items) if as_float else items


def answer_tests(course, assignment, name):
    manifest = read_manifest(course.hidden(assignment, name))
    return {} if manifest is None else {t: e for t, e in manifest.tests.items() if e.kind == "answers"}


@pytest.fixture(scope="module")
def released(tmp_path_factory):
    """A course of its own, built and released."""
    course = Course.at(tmp_path_factory.mktemp("answers-course"))
    run_autograder("build", course=course)
    run_autograder("release", course=course)
    return course


@pytest.fixture(scope="module")
def answered(released):
    """Per assignment, two students who fill in every answer cell."""
    course = released
    written = {}
    for assignment in ASSIGNMENTS:
        names = sorted(p.stem for p in course.release(assignment).glob("*.ipynb"))
        for student, as_float in (("ints-and-lists", False), ("floats-and-tuples", True)):
            for name in names:
                nb = release_notebook(course, assignment, name)
                hidden = course.hidden(assignment, name)
                for test_id, entry in answer_tests(course, assignment, name).items():
                    lines = []
                    for case in entry.cases:
                        value = read_expected(expected_folder(hidden, test_id, case.id)).parts[0]
                        literal = as_student_writes(value, as_float=as_float)
                        lines.append(f"{case.id} = {literal!r}")
                        written[(assignment, student, name, case.id)] = literal
                    cell_by_id(nb, entry.solution).source = "\n".join(lines) + "\n"
                folder = course.submitted(student, assignment)
                folder.mkdir(parents=True, exist_ok=True)
                nbformat.write(nb, folder / f"{name}.ipynb")
        run_autograder("grade", assignment, "--student", "ints-and-lists", "--student", "floats-and-tuples",
                       course=course)
    return course, written


def test_the_literals_are_plain_python(answered):
    _, written = answered
    assert written, "no answer cell was found"
    def numbers(literal):
        if isinstance(literal, (list, tuple)):
            return [v for item in literal for v in numbers(item)]
        return [literal]

    for key, literal in written.items():
        assert all(type(v) in (int, float) for v in numbers(literal)), key
    # Integral values are written as ints by the first student (9, not 9.0).
    assert any(type(v) is int for k, lit in written.items() if k[1] == "ints-and-lists" for v in numbers(lit))


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
@pytest.mark.parametrize("student", ["ints-and-lists", "floats-and-tuples"])
def test_every_answer_cell_scores_full_marks(answered, assignment, student):
    course, _ = answered
    seen = 0
    for name, entry in plain(course, assignment, student)["notebooks"].items():
        for test_id in answer_tests(course, assignment, name):
            result = entry["tests"][test_id]
            messages = [c["message"] for c in result["cases"] if not c["passed"]]
            assert result["passed"] == result["total"], (name, test_id, messages)
            assert result["score"] == result["max"], (name, test_id)
            if student == "ints-and-lists":
                # What the visible check calls OK is never refused for form at grading, and
                # the honest literal answers pass the check.
                assert result["visible_check_passed"], (name, test_id, result.get("visible_output", ""))
            seen += 1
    if any(answer_tests(course, assignment, p.stem) for p in course.release(assignment).glob("*.ipynb")):
        assert seen


# --- the book's download: one zip per assignment -----------------------------

def student_kernel(tmp_path):
    """A Jupyter data folder with a kernelspec naming the student venv's python by its absolute path,
    as ``make env`` registers it (``cvc-student``)."""
    folder = tmp_path / "jupyter" / "kernels" / "cvc-student"
    folder.mkdir(parents=True)
    (folder / "kernel.json").write_text(json.dumps({
        "argv": [str(STUDENT_PYTHON), "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (CV Companion student)", "language": "python"}))
    return tmp_path / "jupyter"


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_the_zip_holds_the_release_and_what_it_needs(released, assignment):
    course = released
    with zipfile.ZipFile(course.release() / f"{assignment}.zip") as zf:
        names = set(zf.namelist())
        released_files = {f"{assignment}/{p.relative_to(course.release(assignment)).as_posix()}"
                          for p in course.release(assignment).rglob("*") if p.is_file()}
        assert released_files <= names
        for needed in ("cvc_checks.py", "requirements.txt", "README.md"):
            assert f"{assignment}/{needed}" in names, needed
        for name in released_files:
            assert zf.read(name) == (course.release() / name).read_bytes(), name
        assert "cvc_checks.py" in zf.read(f"{assignment}/README.md").decode()


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_the_zip_runs_on_its_own_with_the_student_venv(released, assignment, tmp_path):
    """Unzipped into an empty folder, every stub notebook runs to the end without an import error."""
    work = tmp_path / "student-home"
    work.mkdir()
    with zipfile.ZipFile(released.release() / f"{assignment}.zip") as zf:
        zf.extractall(work)
    folder = work / assignment
    notebooks = sorted(folder.glob("*.ipynb"))
    assert notebooks
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "JUPYTER_PATH": str(student_kernel(tmp_path)),
           "JUPYTER_PLATFORM_DIRS": "1"}
    for path in notebooks:
        out = tmp_path / f"ran-{path.name}"
        # nbconvert drives the kernel (nbclient, allow_errors): the stubs raise NotImplementedError.
        proc = subprocess.run([sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
                               "--allow-errors", "--ExecutePreprocessor.kernel_name=cvc-student",
                               "--ExecutePreprocessor.timeout=300", "--output", str(out), str(path)],
                              cwd=folder, env=env, capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr[-3000:]
        nb = nbformat.read(out, as_version=4)
        code = [c for c in nb.cells if c.cell_type == "code"]
        assert all(c.get("execution_count") for c in code), f"{path.name}: not every cell ran"
        errors = [o for c in code for o in c.outputs if o.output_type == "error"]
        for error in errors:
            text = error.ename + error.evalue + "".join(error.traceback)
            assert error.ename not in ("ModuleNotFoundError", "ImportError"), (path.name, error.evalue)
            assert "No module named" not in text, (path.name, error.evalue)
        # The stubs raise NotImplementedError, which their check cells report; nothing else breaks.
        assert {e.ename for e in errors} <= {"NotImplementedError", "CheckFailed"}, \
            (path.name, sorted({(e.ename, e.evalue[:80]) for e in errors}))
