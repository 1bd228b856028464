"""Every assignment, generically: reference 100 %, release 0, every mutant caught.

Each submission is graded in the student venv (``solutions`` unimportable),
and its points are decided by the trusted side from hidden cases.
"""
import json

import nbformat
import pytest

from autograder.authoring.build import assignments
from autograder.authoring.exercise import build_notebook
from autograder.grading.grade import result_of
from autograder.qa.mutants import Mutant, catalogue, function_spans, no_visible_passing
from autograder.paths import EXERCISES
from autograder.qa.sample_class import cell_by_id, release_notebook, solved_notebook

from ..conftest import run_autograder
from .records import plain
from .snapshot import assert_matches, verdicts

pytestmark = pytest.mark.xdist_group("assignments")
ASSIGNMENTS = assignments()
# One xdist group per assignment (the closest mark wins over the module's): the grading of a
# dozen assignments is spread over the workers instead of queueing on one.
BY_ASSIGNMENT = [pytest.param(a, marks=pytest.mark.xdist_group(f"assignment-{a}")) for a in ASSIGNMENTS]


def notebooks(course, assignment):
    return sorted(p.stem for p in course.release(assignment).glob("*.ipynb"))


@pytest.fixture(scope="module")
def graded(released_course):
    """``graded(assignment)``: grade, once per module, its reference, release and one submission per mutant.

    Each assignment is graded when a test first asks for it, so ``-k ch2-camera`` grades only that
    one. A submission holds only the notebook under test: the others would be graded for nothing
    (they are missing from it, which costs no kernel).
    """
    course, done = released_course, {}

    def grade(assignment):
        if assignment in done:
            return course, done[assignment]
        students, plan = [], {}
        for name in notebooks(course, assignment):
            def submit(student, nb):
                folder = course.submitted(student, assignment)
                folder.mkdir(parents=True, exist_ok=True)
                nbformat.write(nb, folder / f"{name}.ipynb")
                students.append(student)

            submit(f"ref-{name}", solved_notebook(course, assignment, name))
            submit(f"release-{name}", release_notebook(course, assignment, name))
            for mutant in catalogue(assignment):
                nb = solved_notebook(course, assignment, name)
                try:
                    cell = cell_by_id(nb, mutant.grade_id)
                except StopIteration:
                    continue
                cell.source = mutant.apply(cell.source)
                submit(f"mut-{mutant.name}", nb)
                plan[mutant.name] = (name, mutant)
        args = sum([["--student", s] for s in students], [])
        run_autograder("grade", assignment, "--jobs", "2", *args, course=course)
        done[assignment] = plan
        return course, plan

    return grade


@pytest.mark.parametrize("assignment", BY_ASSIGNMENT)
def test_reference_scores_full_marks(graded, assignment):
    course, _ = graded(assignment)
    for name in notebooks(course, assignment):
        r = result_of(course, assignment, f"ref-{name}")
        data = plain(course, assignment, f"ref-{name}")["notebooks"][name]
        assert r.auto_max > 0
        assert all(t["passed"] == t["total"] for t in data["tests"].values()), data["tests"]
        assert data["reasons"] == []


@pytest.mark.parametrize("assignment", BY_ASSIGNMENT)
def test_release_scores_zero_without_errors(graded, assignment):
    course, _ = graded(assignment)
    for name in notebooks(course, assignment):
        data = plain(course, assignment, f"release-{name}")["notebooks"][name]
        assert all(t["score"] == 0 for t in data["tests"].values())
        assert data["reasons"] == []


@pytest.mark.parametrize("assignment", BY_ASSIGNMENT)
def test_every_mutant_is_caught(graded, assignment):
    course, plan = graded(assignment)
    assert plan, f"{assignment} has no mutants"
    for mutant_name, (name, mutant) in plan.items():
        manifest = json.loads((course.hidden(assignment, name) / "manifest.json").read_text())
        tests = plain(course, assignment, f"mut-{mutant_name}")["notebooks"][name]["tests"]
        mine = [t for t, e in manifest["tests"].items() if e["solution"] == mutant.grade_id]
        assert mine, mutant_name
        assert any(tests[t]["passed"] < tests[t]["total"] for t in mine), f"{mutant_name} not caught"
        assert all(tests[t]["visible_check_passed"] == mutant.passes_visible for t in mine), mutant_name


@pytest.mark.parametrize("assignment", BY_ASSIGNMENT)
def test_each_exercise_has_a_mutant_passing_the_visible_check(assignment):
    excused = no_visible_passing(assignment)
    mutants = catalogue(assignment)
    for md in sorted((EXERCISES / assignment).glob("*.md")):
        built = build_notebook(md, assignment)
        for spec in built.tests:
            if spec.kind != "call":
                continue
            mine = [m for m in mutants if m.grade_id == spec.solution_id]
            assert mine, f"{spec.solution_id} has no mutant"
            assert any(m.passes_visible for m in mine) or spec.solution_id in excused, spec.solution_id


@pytest.mark.parametrize("assignment", BY_ASSIGNMENT)
def test_every_mutant_is_one_edit_inside_its_function(assignment):
    cells = {}
    for md in sorted((EXERCISES / assignment).glob("*.md")):
        for cell in build_notebook(md, assignment).notebook.cells:
            if cell.metadata.get("nbgrader", {}).get("solution"):
                cells[cell.metadata["nbgrader"]["grade_id"]] = cell.source
    for mutant in catalogue(assignment):
        source = cells[mutant.grade_id]
        mutated = mutant.apply(source)
        if mutant.function is None:
            # An answers cell: one edit of its name = value lines, which still parse.
            assert "def " not in source and mutated != source and compile(mutated, mutant.name, "exec"), mutant.name
            continue
        (start, end), _ = function_spans(source, mutant.function)
        # Everything outside the named function is untouched, and the result still parses.
        assert mutated[:start] == source[:start], mutant.name
        assert mutated[len(mutated) - (len(source) - end):] == source[end:], mutant.name
        assert mutated != source and compile(mutated, mutant.name, "exec"), mutant.name


def test_a_mutant_edits_only_the_body_of_its_function():
    nb = build_notebook(EXERCISES / "ch3-histeq" / "histogram_equalisation.md", "ch3-histeq").notebook
    source = next(c.source for c in nb.cells if c.metadata.get("nbgrader", {}).get("grade_id") == "equalize-histogram")
    # The text is in the cell (in equalize_histogram's own body), but not in the named helper.
    outside = Mutant("outside", "equalize-histogram", "_equalization_columns",
                     "check_levels_fit(levels, image.dtype)", "pass", passes_visible=False)
    with pytest.raises(ValueError, match="0 times"):
        outside.apply(source)
    # equalize_histogram's own body does not include the helpers nested in it.
    nested = Mutant("nested", "equalize-histogram", "equalize_histogram",
                    "round_half_up(scaled)", "np.round(scaled)", passes_visible=False)
    with pytest.raises(ValueError, match="0 times"):
        nested.apply(source)
    answers = "### BEGIN SOLUTION\noption = 3\nother_option = 1\n### END SOLUTION"
    assert Mutant("wrong-choice", "answers", None, "\noption = ", "\noption = 5 - ",
                  passes_visible=True).apply(answers).split("\n")[1] == "option = 5 - 3"
    with pytest.raises(ValueError, match="2 times in the body of the answers cell"):
        Mutant("twice", "answers", None, "option = ", "option = 5 - ", passes_visible=True).apply(answers)
    with pytest.raises(ValueError, match="definitions of 'no_such_function'"):
        Mutant("missing", "equalize-histogram", "no_such_function", "x", "y", passes_visible=False).apply(source)


@pytest.mark.parametrize("assignment", BY_ASSIGNMENT)
def test_reference_release_and_mutant_verdicts_match_the_snapshot(graded, assignment):
    course, _ = graded(assignment)
    students = [p.parent.name for p in course.root.glob(f"submitted/*/{assignment}")
                if p.parent.name.startswith(("ref-", "release-", "mut-"))]
    assert_matches(f"assignment-{assignment}", verdicts(course, assignment, students))
