"""The claims of chapter 1's pages, checked on their sources and by running the code they describe.

The numbering (headings, captions) is checked on the sources, so this module
needs no book build; the built book is covered by test_book.py and
test_completeness.py.
"""
import re

import numpy as np
import yaml
from skimage import data

from autograder.paths import REPO
from solutions.intro import checker_shadow, pixel_index

CH1 = REPO / "book" / "ch1"
PAGES = {p.stem: p.read_text() for p in sorted(CH1.glob("*.md"))}
TEXT = "\n".join(PAGES.values())


def test_chapter_1_comes_first_in_the_toc():
    toc = yaml.safe_load((REPO / "_toc.yml").read_text())
    chapters = toc["parts"][0]["chapters"]
    assert chapters[0]["file"] == "book/ch1/index"
    assert [s["file"] for s in chapters[0]["sections"]] == [
        f"book/ch1/{name}" for name in ("challenge", "history", "seeing", "looking", "everyday", "review")]


def test_every_section_of_the_chapter_has_its_heading():
    for heading in ("# 1.1–1.2 The Challenge of Vision", "## 1.1 Why Vision Is Hard", "## 1.2 Disciplines and Applications",
                    "# 1.3 A Short History", "## 1.3.1 The Summer Vision Project", "## 1.3.2 Hubel and Wiesel",
                    "## 1.3.3 Marr's Three Levels", "## 1.3.4 The Neocognitron", "## 1.3.5 LeNet-5",
                    "## 1.3.6 The Deep-Learning Era", "## 1.4 Ambient Light", "## 1.5 Seeing Is Interpreting",
                    "## 1.6 The Tasks of Vision", "### 1.6.1 Perspective and Parallel Projection",
                    "## 1.7.1 Looking at Individual Pixels", "## 1.7.2 Look Longer, See More",
                    "## 1.8.1 Pictures of the Sun", "## 1.8.2 Line Drawings", "## 1.8.3 Motion Blur and Depth",
                    "## 1.8.4 Raindrops as a Light-Field Camera", "## 1.8.5 Why Does Wet Sand Look Dark?"):
        assert heading in TEXT, heading


def test_figures_1_1_to_1_13_are_captioned_once_with_the_notes_numbers():
    captions = re.findall(r'caption: "Figure (1\.\d+):', TEXT)
    assert sorted(captions, key=lambda n: int(n.split(".")[1])) == [f"1.{n}" for n in range(1, 14)]
    coverage = yaml.safe_load((REPO / "book" / "coverage.yml").read_text())["figures"]
    for number in captions:
        page = coverage[number]["page"]
        assert f'caption: "Figure {number}:' in (REPO / f"{page}.md").read_text(), number


def test_the_broken_references_of_the_notes_are_repaired():
    exercise = (REPO / "exercises" / "ch1-introduction" / "review_introduction.md").read_text()
    for text in (TEXT, exercise):
        assert not re.search(r"Figure 11\b", text) and not re.search(r"Figure 3\b", text)
    assert "Figure 1.11" in exercise and "Figure 1.2(c)" in exercise


def test_checker_shadow_squares_a_and_b_have_exactly_equal_pixels():
    image, a, b = checker_shadow()
    assert np.array_equal(image[a], image[b])
    assert image[a].size == 18 * 18 and int(image[a][0, 0]) == 80
    # The whole 20 x 20 squares (A at square (1, 1), B at (4, 3)), not only their inner pixels.
    assert np.array_equal(image[20:40, 20:40], image[80:100, 60:80]) and (image[20:40, 20:40] == 80).all()
    # The page's numbers: lit light squares 200, dark 80, shadow core 40 %.
    assert "200 × 0.4 is exactly A's 80" in PAGES["seeing"]


def test_the_tiny_image_is_32_by_32_and_the_pixel_index_is_19_11():
    photo = data.astronaut()
    assert photo.shape == (512, 512, 3) and photo.dtype == np.uint8
    tiny = np.floor(photo.reshape(32, 16, 32, 16, 3).mean(axis=(1, 3)) + 0.5).astype(np.uint8)
    assert tiny.shape == (32, 32, 3)
    assert pixel_index(13, 12, shape=tiny.shape[:2]) == (19, 11)
    # "an orange": red clearly above green above blue at that pixel (the page says so).
    r, g, b = (int(v) for v in tiny[19, 11])
    assert r > g + 50 and g > b
    assert "photo.reshape(32, 16, 32, 16, 3).mean(axis=(1, 3))" in PAGES["looking"]


def test_the_review_page_lists_the_ten_questions_and_links_the_zip():
    review = PAGES["review"]
    assert "../../course/release/ch1-introduction.zip" in review
    assert [int(n) for n in re.findall(r"^ {0,1}(\d+)\. \*\*", review, re.M)] == list(range(1, 11))
    assert all(f"(Q{n})" in review for n in range(1, 11))


def test_every_citation_of_the_chapter_is_in_the_bibliography():
    bib = (REPO / "book" / "references.bib").read_text()
    keys = set(re.findall(r"\{cite\}`([^`]+)`", TEXT + (REPO / "book" / "instructors.md").read_text()))
    assert {"papert1966", "hubel1959", "marr1982", "fukushima1980", "lecun1998", "krizhevsky2012", "gibson1979",
            "shepard1990", "adelson2000", "ballard1982"} <= keys
    for key in keys:
        assert re.search(rf"@\w+\{{{key},", bib), key
