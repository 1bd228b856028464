"""``build``: exercises/ + solutions/ -> course/source/ and course/hidden/."""
from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import nbformat

from autograder import nbconfig
from autograder.authoring.cases import write_call_inputs, write_expected
from autograder.authoring.exercise import build_notebook
from autograder.paths import EXERCISES, IN_KERNEL, Course

STUDENT_FILES = {
    "cvc_checks.py": IN_KERNEL / "cvc_checks.py",
    "requirements.txt": EXERCISES / "requirements.txt",
}


def assignments() -> list[str]:
    """Every folder of exercises/ that holds at least one MyST notebook."""
    return sorted(p.name for p in EXERCISES.iterdir() if p.is_dir() and any(p.glob("*.md")))


def write_hidden(course: Course, assignment: str, built) -> None:
    """Hidden inputs and expected outputs, in two separate folders."""
    root = course.hidden(assignment, built.name)
    shutil.rmtree(root, ignore_errors=True)
    manifest = {"notebook": built.name, "tests": {}}
    for spec in built.tests:
        entry = {"solution": spec.solution_id, "points": spec.points, "kind": spec.kind,
                 "function": spec.function, "banned": spec.banned, "cases": []}
        for i, (case, value) in enumerate(zip(spec.cases, spec.expected)):
            if spec.kind == "call":
                case_id, label = f"c{i:02d}", case.label
                write_call_inputs(root / "inputs" / spec.test_id, case_id, case)
                write_expected(root / "expected" / spec.test_id / case_id, value,
                               exact_dtype=case.exact_dtype, rtol=case.rtol, atol=case.atol)
            else:
                case_id, label = case, f"the value of {case}"
                write_expected(root / "expected" / spec.test_id / case_id, value, exact_dtype=False)
            entry["cases"].append({"id": case_id, "label": label})
        manifest["tests"][spec.test_id] = entry
    (root / "manifest.json").write_text(json.dumps(manifest, indent=1))


def build_assignment(course: Course, assignment: str) -> list[str]:
    folder = EXERCISES / assignment
    target = course.source(assignment)
    shutil.rmtree(target, ignore_errors=True)
    target.mkdir(parents=True)
    names = []
    for md in sorted(folder.glob("*.md")):
        built = build_notebook(md, assignment)
        nbformat.write(built.notebook, target / f"{built.name}.ipynb")
        write_hidden(course, assignment, built)
        names.append(built.name)
    for name, src in STUDENT_FILES.items():
        shutil.copy(src, target / name)
    return names


def run(args: argparse.Namespace) -> None:
    course = Course.at(args.course)
    course.root.mkdir(parents=True, exist_ok=True)
    nbconfig.write_config_file(course)
    for assignment in args.assignments or assignments():
        names = build_assignment(course, assignment)
        print(f"built {assignment}: {', '.join(names)}")


def add_parser(sub) -> None:
    p = sub.add_parser("build", help="assemble the nbgrader source notebooks and hidden cases",
                       description=__doc__)
    p.add_argument("assignments", nargs="*", help="assignments to build (default: all)")
    p.set_defaults(run=run)
    return p
