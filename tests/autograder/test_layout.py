"""The tree shows the architecture: what runs in the student's kernel imports nothing of ours."""
import ast
import sys

import pytest

from autograder.paths import IN_KERNEL, REPO

# The student's kernel has the standard library, numpy and ipykernel (which runs it).
ALLOWED_THIRD_PARTY = {"numpy", "ipykernel"}


def imported_roots(source: str) -> set[str]:
    roots = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            roots |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            roots.add("." if node.level else node.module.split(".")[0])
    return roots


@pytest.mark.parametrize("path", sorted(IN_KERNEL.glob("*.py")), ids=lambda p: p.name)
def test_in_kernel_code_imports_only_the_standard_library_and_numpy(path):
    foreign = imported_roots(path.read_text()) - set(sys.stdlib_module_names) - ALLOWED_THIRD_PARTY
    assert not foreign, f"{path.name} imports {sorted(foreign)}"


def test_the_import_check_sees_relative_and_project_imports():
    assert imported_roots("from . import record\nimport autograder.paths\nfrom solutions import x") == \
        {".", "autograder", "solutions"}


def test_every_stage_has_its_package():
    stages = ["authoring", "formats", "in_kernel", "grading", "reporting", "qa"]
    for name in stages:
        assert (REPO / "autograder" / name / "__init__.py").exists(), name
    assert not [p.name for p in (REPO / "autograder").glob("*.py")
                if p.stem not in {"__init__", "__main__", "cli", "paths", "nbconfig", "settings"}]
