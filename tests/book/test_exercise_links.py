"""Every exercise is reachable from the book, and every chapter ends with its review questions.

Read from the page sources (no build): a page links an assignment as one zip of its release,
``{download}`... <../../course/release/ASSIGNMENT.zip>```, and names the notebooks it grades
(``gradients.ipynb``). A reader who finishes a section finds its exercises; a student who opens
the review page finds, for each question, the notebook that grades it.
"""
import re
from pathlib import Path

import pytest
import yaml

from autograder.authoring.build import assignments
from autograder.paths import EXERCISES, REPO

ZIP = re.compile(r"<(?:\.\./)+course/release/([\w-]+)\.zip>")
NOTEBOOK = re.compile(r"`([\w-]+)\.ipynb`")


def toc_pages():
    """The pages of the table of contents, in reading order, grouped by chapter."""
    toc = yaml.safe_load((REPO / "_toc.yml").read_text())

    def walk(entries):
        for entry in entries or []:
            yield entry["file"]
            yield from walk(entry.get("sections"))

    chapters = [c for part in toc["parts"] for c in part["chapters"]]
    return {c["file"]: [c["file"], *walk(c.get("sections"))] for c in chapters}


def page_text(page):
    return (REPO / f"{page}.md").read_text()


def links(text):
    """(assignment, notebooks named within a few lines of its link) for every zip link of a page."""
    found = []
    lines = text.splitlines()
    for i, line in enumerate(lines):
        for assignment in ZIP.findall(line):
            near = "\n".join(lines[max(0, i - 3):i + 4])
            found.append((assignment, set(NOTEBOOK.findall(near))))
    return found


CHAPTERS = {k: v for k, v in toc_pages().items() if k.startswith("book/ch")}
ALL_LINKS = [(page, a, nbs) for pages in CHAPTERS.values() for page in pages for a, nbs in links(page_text(page))]


def released_notebooks(assignment):
    return {p.stem for p in (EXERCISES / assignment).glob("*.md")}


def test_every_link_names_an_existing_assignment():
    known = set(assignments())
    assert ALL_LINKS
    assert {a for _, a, _ in ALL_LINKS} <= known


@pytest.mark.parametrize("assignment", assignments())
def test_every_assignment_is_linked_from_a_chapter_page(assignment):
    assert any(a == assignment for _, a, _ in ALL_LINKS), f"no page links {assignment}.zip"


@pytest.mark.parametrize("assignment", assignments())
def test_every_notebook_is_named_beside_a_link_to_its_zip(assignment):
    named = set().union(*[nbs for _, a, nbs in ALL_LINKS if a == assignment])
    missing = released_notebooks(assignment) - named
    assert not missing, f"{assignment}: {sorted(missing)} never named beside a link to {assignment}.zip"


@pytest.mark.parametrize("chapter", sorted(CHAPTERS))
def test_each_chapter_ends_with_its_review_questions(chapter):
    last = CHAPTERS[chapter][-1]
    assert Path(last).name == "review", f"{chapter} ends with {last}, not its review page"
    text = page_text(last)
    questions = re.split(r"\n(?=\d+\. )", text)[1:]
    assert len(questions) >= 4, last
    for q in questions:
        assert ZIP.search(q) and NOTEBOOK.search(q), f"{last}: a question links no notebook: {q[:80]!r}"


def test_the_probes_catch_a_missing_link():
    # Positive control: a page naming a notebook with no zip link, and a review item without one.
    assert links("`a.ipynb` with no link") == []
    assert links("see `g.ipynb` in {download}`x.zip <../../course/release/ch9-x.zip>`") == [("ch9-x", {"g"})]
    assert not ZIP.search("1. **A question** with no notebook")
