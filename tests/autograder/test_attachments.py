"""A pasted image (a markdown cell's ``attachments``) survives the rebuild against the release.

Only PNG, JPEG and GIF images within the size cap are kept; anything else is
dropped with a recorded reason, and a reference to a dropped attachment must
not stop formgrader from rendering the submission.
"""
from __future__ import annotations

import base64

import nbformat
import pytest

from autograder.formats.record import Kind
from autograder.grading.formgrader_safety import (
    MAX_ATTACHMENT_BYTES,
    formgrader_html,
    safe_attachments,
)
from autograder.grading.sanitise import rebuild
from autograder.paths import Course
from autograder.qa.sample_class import (
    cell_by_id,
    release_notebook,
    solved_notebook,
    write_submission,
)

from ..conftest import run_autograder
from .records import plain

pytestmark = pytest.mark.xdist_group("attachments")
ASSIGNMENT = "ch3-histeq"
NOTEBOOK = "histogram_equalisation"
WRITTEN = "flatness-answer"
PNG = base64.b64encode(bytes.fromhex(
    "89504e470d0a1a0a0000000d4948445200000001000000010806000000"
    "1f15c4890000000d49444154789c6360000002000154a24f5d0000000049454e44ae426082")).decode()
SVG = base64.b64encode(b'<svg xmlns="http://www.w3.org/2000/svg" onload="alert(1)"/>').decode()


# --- the attachment filter ---------------------------------------------------------------------

def test_png_jpeg_and_gif_are_kept():
    kept, reasons = safe_attachments({"a.png": {"image/png": PNG}, "b.jpg": {"image/jpeg": PNG},
                                      "c.gif": {"image/gif": PNG}})
    assert set(kept) == {"a.png", "b.jpg", "c.gif"} and reasons == []


def test_svg_is_dropped_with_a_reason():
    kept, reasons = safe_attachments({"evil.svg": {"image/svg+xml": SVG}})
    assert kept == {}
    assert reasons == ["attachment evil.svg (image/svg+xml) was dropped: only PNG, JPEG and GIF images are kept"]


def test_an_oversized_image_is_dropped_with_a_reason():
    kept, reasons = safe_attachments({"big.png": {"image/png": "A" * (MAX_ATTACHMENT_BYTES * 2)}})
    assert kept == {}
    assert reasons == [f"attachment big.png (image/png) was dropped: larger than {MAX_ATTACHMENT_BYTES} bytes"]


def test_data_that_is_not_base64_is_dropped():
    # It is pasted into an <img src="data:..."> attribute: a quote would end it.
    kept, reasons = safe_attachments({"x.png": {"image/png": 'AAAA" onerror="alert(1)'}})
    assert kept == {} and reasons == ["attachment x.png (image/png) was dropped: not base64 data"]


# --- rebuild, in-process -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def course(tmp_path_factory):
    course = Course.at(tmp_path_factory.mktemp("attachments") / "course")
    run_autograder("build", ASSIGNMENT, course=course)
    run_autograder("release", ASSIGNMENT, course=course)
    return course


def with_pasted_image(course, attachments, source="My answer:\n\n![image.png](attachment:image.png)"):
    nb = solved_notebook(course, ASSIGNMENT, NOTEBOOK)
    cell = cell_by_id(nb, WRITTEN)
    cell.source = source
    cell.attachments = attachments
    return nb


def test_rebuild_keeps_the_pasted_image_of_a_written_answer(course):
    nb = with_pasted_image(course, {"image.png": {"image/png": PNG}})
    rebuilt, reasons = rebuild(release_notebook(course, ASSIGNMENT, NOTEBOOK), nb)
    assert cell_by_id(rebuilt, WRITTEN).attachments == {"image.png": {"image/png": PNG}}
    assert reasons == []


def test_rebuild_drops_an_svg_attachment_with_a_reason(course):
    nb = with_pasted_image(course, {"image.png": {"image/png": PNG}, "evil.svg": {"image/svg+xml": SVG}})
    rebuilt, reasons = rebuild(release_notebook(course, ASSIGNMENT, NOTEBOOK), nb)
    assert set(cell_by_id(rebuilt, WRITTEN).attachments) == {"image.png"}
    assert reasons == [(Kind.ACTIVE_CONTENT, f"cell {WRITTEN}: attachment evil.svg (image/svg+xml) was dropped: "
                                             "only PNG, JPEG and GIF images are kept")]


def test_rebuild_filters_the_attachments_of_a_scratch_cell(course):
    nb = solved_notebook(course, ASSIGNMENT, NOTEBOOK)
    nb.cells.append(nbformat.v4.new_markdown_cell("![s](attachment:s.png)", attachments={
        "s.png": {"image/png": PNG}, "t.svg": {"image/svg+xml": SVG}}))
    rebuilt, reasons = rebuild(release_notebook(course, ASSIGNMENT, NOTEBOOK), nb)
    assert rebuilt.cells[-1].attachments == {"s.png": {"image/png": PNG}}
    assert len(reasons) == 1 and "t.svg" in reasons[0][1]


def test_the_rebuilt_notebook_is_valid(course):
    nb = with_pasted_image(course, {"image.png": {"image/png": PNG}})
    rebuilt, _ = rebuild(release_notebook(course, ASSIGNMENT, NOTEBOOK), nb)
    nbformat.validate(rebuilt)


# --- through `grade` and formgrader's exporter -------------------------------------------------

@pytest.fixture(scope="module")
def graded(course):
    write_submission(course, "pasted", ASSIGNMENT, NOTEBOOK, with_pasted_image(course, {"image.png": {"image/png": PNG}}))
    # Its only image is an SVG: dropped, and the answer still refers to it.
    write_submission(course, "svg-only", ASSIGNMENT, NOTEBOOK, with_pasted_image(
        course, {"image.png": {"image/svg+xml": SVG}}))
    run_autograder("grade", ASSIGNMENT, "--student", "pasted", "--student", "svg-only",
                   "--jobs", "2", "--profile", "fast", "--quiet", course=course)
    return course


def test_the_autograded_notebook_keeps_the_pasted_image(graded):
    nb = nbformat.read(graded.autograded("pasted", ASSIGNMENT) / f"{NOTEBOOK}.ipynb", as_version=4)
    assert cell_by_id(nb, WRITTEN).attachments == {"image.png": {"image/png": PNG}}


def test_formgrader_shows_the_pasted_image(graded):
    page = formgrader_html(graded, "pasted", ASSIGNMENT, NOTEBOOK)
    assert f'src="data:image/png;base64,{PNG}"' in page


def test_formgrader_renders_a_submission_whose_image_was_dropped(graded):
    page = formgrader_html(graded, "svg-only", ASSIGNMENT, NOTEBOOK)
    assert "My answer:" in page
    assert "image/svg+xml" not in page


def test_the_dropped_image_is_recorded(graded):
    reasons = plain(graded, ASSIGNMENT, "svg-only")["notebooks"][NOTEBOOK]["reasons"]
    assert f"cell {WRITTEN}: attachment image.png (image/svg+xml) was dropped: only PNG, JPEG and GIF images are kept" \
        in reasons
