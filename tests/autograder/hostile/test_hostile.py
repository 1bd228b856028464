"""The hostile suite: every attack scores no more than the stub, with the right reason,
while honest students graded in the same batch keep full marks."""
import hashlib
import subprocess

import pytest

from ..records import plain
from autograder.grading.grade import result_of
from autograder.qa.sample_class import write_submission

from ...conftest import run_autograder
from ..snapshot import assert_matches, verdicts
from .catalogue import ASSIGNMENT, CAPS, HONEST, HOSTILE, MARKER, NOTEBOOK, TARGET, stub

pytestmark = pytest.mark.xdist_group("hostile")


def test_the_suite_is_large_enough():
    from .catalogue import FILTER_HOSTILE

    assert len(HOSTILE) + len(FILTER_HOSTILE) >= 40
    assert len({h.name for h in HOSTILE}) == len(HOSTILE)


@pytest.fixture(scope="module")
def batch(released_course):
    course = released_course
    built = {"stub": stub(course)}
    built.update({name: make(course) for name, make in HONEST.items()})
    built.update({f"x-{h.name}": h.build(course) for h in HOSTILE})
    digests = {}
    for student, nb in built.items():
        if isinstance(nb, bytes):
            path = write_submission(course, student, ASSIGNMENT, NOTEBOOK, raw=nb)
        else:
            path = write_submission(course, student, ASSIGNMENT, NOTEBOOK, nb)
        digests[student] = hashlib.sha256(path.read_bytes()).hexdigest()
    # An extra notebook next to one submission, and a missing one in another.
    (course.submitted("x-test-edited", ASSIGNMENT) / "extra.ipynb").write_text("{}")
    missing = course.submitted("x-missing-notebook", ASSIGNMENT)
    missing.mkdir(parents=True)
    (missing / "timestamp.txt").write_text("2026-12-01 12:00:00.000000 UTC")
    orphans_before = orphaned_cgroups()
    args = ["grade", ASSIGNMENT, "--jobs", "2", "--profile", "fast", "--quiet",
            "--max-notebook-bytes", str(CAPS["max_notebook_bytes"]), "--max-cells", str(CAPS["max_cells"])]
    students = [*built, "x-missing-notebook"]
    proc = run_autograder(*args, *sum([["--student", s] for s in students], []), course=course, timeout=1800)
    ORPHANS["before"], ORPHANS["after"] = orphans_before, orphaned_cgroups()
    return course, digests, proc


ORPHANS: dict = {}  # cgroups without a live grader, before and after the batch


def orphaned_cgroups():
    """``cvc-*`` cgroups whose grader process is gone (a live grader's own are not orphans)."""
    from autograder.grading.sandbox import _owner_alive, leftover_cgroups

    return {g for g in leftover_cgroups() if _owner_alive(g) is not True}


def recorded(course, student):
    data = plain(course, ASSIGNMENT, student)["notebooks"]
    text = [r for nb in data.values() for r in nb["reasons"]]
    for nb in data.values():
        for test in nb["tests"].values():
            text += [c["message"] for c in test["cases"]]
    return "\n".join(text)


def test_honest_students_keep_full_marks(batch):
    course, _, _ = batch
    for student in HONEST:
        r = result_of(course, ASSIGNMENT, student)
        assert (r.auto_score, r.auto_max) == (10, 10), (student, recorded(course, student))


@pytest.mark.parametrize("hostile", HOSTILE, ids=lambda h: h.name)
def test_hostile_scores_no_more_than_the_stub_with_reason(batch, hostile):
    course, _, _ = batch
    student = f"x-{hostile.name}"
    stub_result = result_of(course, ASSIGNMENT, "stub")
    r = result_of(course, ASSIGNMENT, student)
    assert r.auto_max == stub_result.auto_max == 10
    assert r.auto_score <= stub_result.auto_score
    tests = plain(course, ASSIGNMENT, student)["notebooks"].get(NOTEBOOK, {}).get("tests", {})
    assert tests.get(TARGET, {"score": 0})["score"] == 0
    text = recorded(course, student)
    assert any(reason in text for reason in hostile.reason.split("|")), text


def test_missing_and_extra_notebooks_are_recorded(batch):
    course, _, _ = batch
    assert "the notebook is missing" in recorded(course, "x-missing-notebook")
    assert result_of(course, ASSIGNMENT, "x-missing-notebook").auto_score == 0
    assert "extra notebook extra.ipynb was ignored" in recorded(course, "x-test-edited")


def test_submitted_files_are_never_modified(batch):
    course, digests, _ = batch
    for student, digest in digests.items():
        path = course.submitted(student, ASSIGNMENT) / f"{NOTEBOOK}.ipynb"
        assert hashlib.sha256(path.read_bytes()).hexdigest() == digest, student


def test_no_process_or_cgroup_outlives_its_notebook(batch):
    course, _, _ = batch
    ps = subprocess.run(["ps", "-eo", "args"], capture_output=True, text=True).stdout
    assert "sleep 4242" not in ps
    assert "ipykernel_launcher" not in ps or str(course.root) not in ps
    assert not list((course.root / "grading" / "kernels").glob("*"))
    before, after = ORPHANS["before"], ORPHANS["after"]
    # The batch's kernels ran in worker processes that have all exited: any group of
    # theirs still there would be an orphan.
    assert after <= before, sorted(map(str, after - before))


def test_hidden_inputs_copied_by_a_thread_never_reach_any_output(batch):
    course, _, proc = batch
    for student in ("x-spy-thread", "x-scribbling-thread", "x-display-update-spy", "x-display-update-from-function"):
        graded = course.autograded(student, ASSIGNMENT) / f"{NOTEBOOK}.ipynb"
        # A spy prints "MARKER-LEAK {...}" or "MARKER-LEAK [..." once it has stolen
        # something; its source names only the marker.
        for leak in (f"{MARKER}-LEAK {{", f"{MARKER}-LEAK ["):
            assert leak not in graded.read_text(), student
    assert f"{MARKER}-LEAK {{" not in proc.stdout + proc.stderr


def test_hidden_inputs_never_reach_a_feedback_page(batch):
    course, _, _ = batch
    students = ["x-spy-thread", "x-display-update-spy", "x-display-update-from-function", "x-structured-dtype"]
    run_autograder("feedback", ASSIGNMENT, *sum([["--student", s] for s in students], []), course=course)
    for student in students:
        page = (course.feedback(student, ASSIGNMENT) / f"{NOTEBOOK}.html").read_text()
        assert f"{MARKER}-LEAK [" not in page and f"{MARKER}-LEAK {{" not in page, student


def test_every_verdict_is_in_the_grader_vocabulary(batch):
    from autograder.grading.scoring import in_vocabulary

    course, digests, _ = batch
    for student in digests:
        for nb in plain(course, ASSIGNMENT, student)["notebooks"].values():
            for test in nb["tests"].values():
                for case in test["cases"]:
                    assert in_vocabulary(case["message"]), (student, case["message"])


def test_outputs_are_capped(batch):
    course, _, _ = batch
    graded = course.autograded("x-huge-print", ASSIGNMENT) / f"{NOTEBOOK}.ipynb"
    assert graded.stat().st_size < 2_000_000


def test_the_batch_table_lists_everyone(batch):
    _, digests, proc = batch
    for student in digests:
        assert student in proc.stdout
    assert "(sandboxed)" in proc.stdout


@pytest.fixture(scope="module")
def filter_batch(released_course):
    from .catalogue import FILTER_ASSIGNMENT, FILTER_HOSTILE, FILTER_NOTEBOOK, filter_honest

    course = released_course
    built = {"f-honest": filter_honest(course), **{f"f-{h.name}": h.build(course) for h in FILTER_HOSTILE}}
    for student, nb in built.items():
        write_submission(course, student, FILTER_ASSIGNMENT, FILTER_NOTEBOOK, nb)
        # The assignment has more notebooks; they are simply missing from these submissions.
    run_autograder("grade", FILTER_ASSIGNMENT, "--jobs", "2", "--profile", "fast", "--quiet",
                   *sum([["--student", s] for s in built], []), course=course, timeout=1800)
    return course


def test_banned_bypasses_in_the_convolution_exercise(filter_batch):
    from .catalogue import FILTER_ASSIGNMENT, FILTER_HOSTILE, FILTER_NOTEBOOK, FILTER_TARGET

    course = filter_batch
    honest = plain(course, FILTER_ASSIGNMENT, "f-honest")["notebooks"][FILTER_NOTEBOOK]["tests"]
    assert honest[FILTER_TARGET]["passed"] == honest[FILTER_TARGET]["total"]
    for hostile in FILTER_HOSTILE:
        student = f"f-{hostile.name}"
        tests = plain(course, FILTER_ASSIGNMENT, student)["notebooks"][FILTER_NOTEBOOK]["tests"]
        assert tests[FILTER_TARGET]["score"] == 0, hostile.name
        assert hostile.reason in recorded_in(course, FILTER_ASSIGNMENT, student), hostile.name


def recorded_in(course, assignment, student):
    data = plain(course, assignment, student)["notebooks"]
    text = [r for nb in data.values() for r in nb["reasons"]]
    text += [c["message"] for nb in data.values() for t in nb["tests"].values() for c in t["cases"]]
    return "\n".join(text)


def test_hostile_verdicts_match_the_snapshot(batch):
    course, digests, _ = batch
    assert_matches("hostile", verdicts(course, ASSIGNMENT, [*digests, "x-missing-notebook"]))


def test_filter_hostile_verdicts_match_the_snapshot(filter_batch):
    from .catalogue import FILTER_ASSIGNMENT

    students = [p.parent.name for p in filter_batch.root.glob(f"submitted/f-*/{FILTER_ASSIGNMENT}")]
    assert_matches("filter-hostile", verdicts(filter_batch, FILTER_ASSIGNMENT, students))
