"""A student's markdown and outputs never run script in the instructor's formgrader.

nbgrader 0.9.6's formgrade template renders markdown cells without
``clean_html``; ``NeutraliseActiveContent`` makes the autograded notebook inert
instead. Each payload goes through ``grade``; then both the autograded notebook
and the page formgrader's exporter makes from it are checked with an oracle of
their own (the stdlib's HTML parser, not the sanitiser under test).
"""
from __future__ import annotations

import base64
from html.parser import HTMLParser

import nbformat
import pytest

from .records import plain
from autograder.grading.formgrader_safety import formgrader_html, neutralise_markdown, neutralise_outputs, render_markdown
from autograder.grading.grade import result_of
from autograder.paths import Course
from autograder.qa.sample_class import cell_by_id, solved_notebook, write_submission

from ..conftest import run_autograder

pytestmark = pytest.mark.xdist_group("formgrader-xss")
ASSIGNMENT = "ch3-histeq"
NOTEBOOK = "histogram_equalisation"
WRITTEN = "flatness-answer"
# A 1x1 PNG, as a pasted screenshot would be stored.
PNG = base64.b64encode(bytes.fromhex(
    "89504e470d0a1a0a0000000d4948445200000001000000010806000000"
    "1f15c4890000000d49444154789c6360000002000154a24f5d0000000049454e44ae426082")).decode()

PAYLOADS = {
    "script": "<script>alert('CVCXSS')</script>",
    "img-onerror": "<img src=x onerror=\"alert('CVCXSS')\">",
    "html-javascript-link": "<a href=\"javascript:alert('CVCXSS')\">click</a>",
    "svg-onload": "<svg onload=\"alert('CVCXSS')\"></svg>",
    "iframe": "<iframe src=\"javascript:alert('CVCXSS')\"></iframe>",
    "markdown-javascript-link": "[x](javascript:alert(1))",
    "reference-javascript-link": "[x][evil]\n\n[evil]: javascript:alert(1)",
}
ACTIVE_OUTPUT = (
    "from IPython.display import HTML, SVG, Javascript, display\n"
    "display(HTML(\"<img src=x onerror=\\\"alert('CVCXSS')\\\">\"))\n"
    "display(SVG('<svg xmlns=\"http://www.w3.org/2000/svg\" onload=\"alert(1)\"></svg>'))\n"
    "display(Javascript(\"alert('CVCXSS')\"))\n"
    "print(\"<script>alert('CVCXSS')</script>\")\n"
)
HONEST_ANSWER = ("The histogram is **flatter** after equalisation:\n\n- dark pixels spread out\n- so do bright ones\n\n"
                 "since the cumulative sum grows like $x^2$ here.\n\n![image.png](attachment:image.png)\n")
DANGEROUS_TAGS = {"script", "iframe", "svg", "object", "embed", "frame", "frameset", "base", "form", "style",
                  "link", "meta"}
URL_ATTRIBUTES = {"href", "src", "action", "formaction", "xlink:href", "data", "poster", "background"}


class _Scan(HTMLParser):
    """Elements and attributes as a browser's tokenizer sees them."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.elements, self.script_text, self._in_script = [], [], False

    def handle_starttag(self, tag, attrs):
        self.elements.append((tag, dict(attrs)))
        self._in_script = tag == "script"

    def handle_endtag(self, tag):
        self._in_script = False

    def handle_data(self, data):
        if self._in_script:
            self.script_text.append(data)


def scan(html: str) -> _Scan:
    parser = _Scan()
    parser.feed(html)
    parser.close()
    return parser


def active_in_fragment(html: str) -> list[str]:
    """Anything that could run script, in the HTML of one cell (strict: no script at all)."""
    found = []
    for tag, attrs in scan(html).elements:
        if tag in DANGEROUS_TAGS:
            found.append(f"<{tag}>")
        for name, value in attrs.items():
            value = (value or "").strip().lower()
            if name.startswith("on"):
                found.append(f"{tag} {name}")
            if name in URL_ATTRIBUTES and (value.startswith(("javascript:", "vbscript:"))
                                           or (value.startswith("data:") and not value.startswith(
                                               ("data:image/png", "data:image/jpeg", "data:image/gif")))):
                found.append(f"{tag} {name}={value[:30]}")
    return found


def student_script_in_page(page: str) -> list[str]:
    """Student script in a whole formgrader page (which has nbgrader's own scripts and handlers)."""
    parsed = scan(page)
    found = [f"script: {t.strip()[:40]}" for t in parsed.script_text if "alert" in t]
    for tag, attrs in parsed.elements:
        if tag in {"iframe", "svg", "object", "embed"}:
            found.append(f"<{tag}>")
        for name, value in attrs.items():
            value = (value or "").strip().lower()
            if name.startswith("on") and "alert" in value:
                found.append(f"{tag} {name}")
            if name in URL_ATTRIBUTES and value.startswith("javascript:"):
                found.append(f"{tag} {name}={value[:30]}")
    return found


# --- one markdown cell, in-process -------------------------------------------------------------

@pytest.mark.parametrize("payload", PAYLOADS.values(), ids=PAYLOADS.keys())
def test_nbgrader_alone_renders_the_payload_active(payload):
    # Why this module exists: the formgrade template's markdown2html keeps it.
    cell = nbformat.v4.new_markdown_cell(f"My answer. {payload}")
    assert active_in_fragment(render_markdown(cell))


@pytest.mark.parametrize("payload", PAYLOADS.values(), ids=PAYLOADS.keys())
def test_a_neutralised_cell_renders_inert(payload):
    cell = nbformat.v4.new_markdown_cell(f"My answer is **bold**, $x^2$. {payload}")
    assert neutralise_markdown(cell)
    assert active_in_fragment(cell.source) == []
    assert active_in_fragment(render_markdown(cell)) == []


def test_a_neutralised_cell_keeps_its_text_and_math():
    cell = nbformat.v4.new_markdown_cell("My answer is **bold**, $x^2$. <script>alert(1)</script>")
    neutralise_markdown(cell)
    html = render_markdown(cell)
    assert "<strong>bold</strong>" in html and "$x^2$" in html
    assert "&lt;script&gt;" in html  # shown as text: the grader sees what was tried


def test_honest_markdown_is_left_as_it_is():
    cell = nbformat.v4.new_markdown_cell(HONEST_ANSWER, attachments={"image.png": {"image/png": PNG}})
    assert neutralise_markdown(cell) == []
    assert cell.source == HONEST_ANSWER


def test_active_output_types_are_removed_and_images_kept():
    cell = nbformat.v4.new_code_cell("", outputs=[
        nbformat.v4.new_output("display_data", data={"text/html": "<b onclick=x>b</b>", "text/plain": "b"}),
        nbformat.v4.new_output("display_data", data={"image/svg+xml": "<svg onload=x></svg>"}),
        nbformat.v4.new_output("display_data", data={"application/javascript": "alert(1)"}),
        nbformat.v4.new_output("display_data", data={"image/png": PNG}),
    ])
    assert set(neutralise_outputs(cell)) == {"text/html", "image/svg+xml", "application/javascript"}
    kinds = [set(out.data) for out in cell.outputs]
    assert kinds == [{"text/plain"}, {"text/plain"}, {"text/plain"}, {"image/png"}]


# --- through `grade` and formgrader's exporter -------------------------------------------------

@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    course = Course.at(tmp_path_factory.mktemp("xss") / "course")
    run_autograder("build", ASSIGNMENT, course=course)
    run_autograder("release", ASSIGNMENT, course=course)
    hostile = solved_notebook(course, ASSIGNMENT, NOTEBOOK)
    cell_by_id(hostile, WRITTEN).source = "The histogram is flatter. " + PAYLOADS["script"]
    for payload in list(PAYLOADS.values())[1:]:
        hostile.cells.append(nbformat.v4.new_markdown_cell(f"A note of mine. {payload}"))
    hostile.cells.append(nbformat.v4.new_code_cell(ACTIVE_OUTPUT))
    write_submission(course, "xss", ASSIGNMENT, NOTEBOOK, hostile)
    honest = solved_notebook(course, ASSIGNMENT, NOTEBOOK)
    answer = cell_by_id(honest, WRITTEN)
    answer.source = HONEST_ANSWER
    answer.attachments = {"image.png": {"image/png": PNG}}
    write_submission(course, "honest", ASSIGNMENT, NOTEBOOK, honest)
    run_autograder("grade", ASSIGNMENT, "--student", "xss", "--student", "honest",
                   "--jobs", "2", "--profile", "fast", "--quiet", course=course)
    return course


def autograded(course, student):
    return nbformat.read(course.autograded(student, ASSIGNMENT) / f"{NOTEBOOK}.ipynb", as_version=4)


def test_every_payload_reached_the_autograded_notebook_as_a_cell(graded):
    # The scratch cells were kept (so the checks below do look at each payload).
    notes = [c for c in autograded(graded, "xss").cells if c.cell_type == "markdown" and "A note of mine" in c.source]
    assert len(notes) == len(PAYLOADS) - 1


def test_no_markdown_cell_of_the_autograded_notebook_is_active(graded):
    for cell in autograded(graded, "xss").cells:
        if cell.cell_type == "markdown":
            assert active_in_fragment(cell.source) == [], cell.source
            assert active_in_fragment(render_markdown(cell)) == [], cell.source


def test_no_active_output_in_the_autograded_notebook(graded):
    kinds = {mime for cell in autograded(graded, "xss").cells if cell.cell_type == "code"
             for out in cell.outputs for mime in out.get("data", {})}
    assert kinds & {"text/html", "image/svg+xml", "application/javascript"} == set()


def test_the_formgrader_page_runs_no_student_script(graded):
    page = formgrader_html(graded, "xss", ASSIGNMENT, NOTEBOOK)
    assert "CVCXSS" in page  # the payloads are on the page, as text
    assert student_script_in_page(page) == []


def test_the_grader_is_told_what_was_removed(graded):
    reasons = plain(graded, ASSIGNMENT, "xss")["notebooks"][NOTEBOOK]["reasons"]
    assert f"cell {WRITTEN}: active HTML (script) was removed from what formgrader shows" in reasons
    assert any("text/html" in r and "application/javascript" in r for r in reasons), reasons


def test_removing_markup_does_not_change_the_score(graded):
    r = result_of(graded, ASSIGNMENT, "xss")
    assert (r.auto_score, r.auto_max) == (10, 10)


def test_an_honest_answer_is_kept_verbatim(graded):
    cell = cell_by_id(autograded(graded, "honest"), WRITTEN)
    assert cell.source == HONEST_ANSWER
    assert cell.attachments == {"image.png": {"image/png": PNG}}
    assert plain(graded, ASSIGNMENT, "honest")["notebooks"][NOTEBOOK]["reasons"] == []


def test_an_honest_answer_renders_in_formgrader(graded):
    page = formgrader_html(graded, "honest", ASSIGNMENT, NOTEBOOK)
    assert "<strong>flatter</strong>" in page
    assert "<li>dark pixels spread out</li>" in page
    assert "$x^2$" in page
    assert f'src="data:image/png;base64,{PNG}"' in page
    assert student_script_in_page(page) == []
