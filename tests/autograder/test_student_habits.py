"""Honest habits the guard once punished: each graded as a student writes it, in the sandbox.

A student who imported ``scipy.stats`` at the top of the notebook lost every point of every
function whose banned list names a scipy submodule not loaded yet: resolving ``scipy.signal``
ran scipy's lazy ``__getattr__``, which imported it inside the armed process, and the guard
ended each case as forged code (status 117). An ``import colorsys`` inside a function did
the same (the module's ``.pyc`` is read with ``marshal.loads``).
"""
import nbformat
import pytest

from autograder.qa.sample_class import cell_by_id, solved_notebook

from ..conftest import run_autograder
from .records import plain

pytestmark = pytest.mark.xdist_group("student-habits")

ASSIGNMENT, NAME = "ch3-edges", "gradients"

HABITS = {
    # A habit at the top of the cell: an unrelated scipy import.
    "top-import": lambda source: "import scipy.stats\n" + source,
    # A habit inside the graded function: an import where it is used.
    "inner-import": lambda source: source + (
        "\n\n_reference_gradient = gradient\n\n\n"
        "def gradient(image, **options):\n"
        "    import colorsys  # imported where it is used\n"
        "    assert colorsys.rgb_to_hsv(1.0, 0.0, 0.0) == (0.0, 1.0, 1.0)\n"
        "    return _reference_gradient(image, **options)\n"),
    # A lazily loaded submodule reached through a bare package import.
    "lazy-submodule": lambda source: "import scipy\n" + source + (
        "\n\n_reference_gradient = gradient\n\n\n"
        "def gradient(image, **options):\n"
        "    assert scipy.special.comb(4, 2) == 6\n"
        "    return _reference_gradient(image, **options)\n"),
}


@pytest.fixture(scope="module")
def graded(released_course):
    course = released_course
    for habit, edit in HABITS.items():
        nb = solved_notebook(course, ASSIGNMENT, NAME)
        cell = cell_by_id(nb, "gradient")
        cell.source = edit(cell.source)
        folder = course.submitted(habit, ASSIGNMENT)
        folder.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, folder / f"{NAME}.ipynb")
    args = sum([["--student", s] for s in HABITS], [])
    run_autograder("grade", ASSIGNMENT, "--jobs", "2", *args, course=course)
    return course


@pytest.mark.parametrize("habit", sorted(HABITS))
def test_an_honest_habit_keeps_full_marks(graded, habit):
    data = plain(graded, ASSIGNMENT, habit)["notebooks"][NAME]
    test = data["tests"]["gradient-check"]
    assert test["passed"] == test["total"] > 0, (habit, test, data["reasons"])
    assert data["reasons"] == []
