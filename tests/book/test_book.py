"""The book: a strict build, the worked example, alt text, scans, our own words."""
import html
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from autograder.paths import REPO, Course
from autograder.qa.scan import hidden_answer_secrets, scan

from ..conftest import run_autograder
from .wording import shared_runs

pytestmark = pytest.mark.xdist_group("book")
SEED = REPO.parent / "shared" / "seed" / "lecture-notes.txt"
BIN = Path(sys.executable).parent


@pytest.fixture(scope="module")
def book_root(tmp_path_factory):
    """A copy of the book's sources with a fresh course beside it.

    The download links point at ``course/release`` next to the book, so the
    copy gets its own release and the repository's ``course/`` (which may hold
    an instructor's gradebook) is never touched.
    """
    root = tmp_path_factory.mktemp("bookroot")
    for name in ("_config.yml", "_toc.yml"):
        shutil.copy(REPO / name, root / name)
    shutil.copytree(REPO / "book", root / "book")
    course = Course.at(root / "course")
    run_autograder("build", course=course)
    run_autograder("release", course=course)
    return root


@pytest.fixture(scope="module")
def course_of_book(book_root):
    return Course.at(book_root / "course")


@pytest.fixture(scope="module")
def built_book(book_root, tmp_path_factory):
    out = tmp_path_factory.mktemp("book")
    env = {"PATH": f"{BIN}:/usr/bin:/bin", "HOME": str(out)}
    proc = subprocess.run([str(BIN / "jupyter-book"), "build", str(book_root), "-W", "-n", "--keep-going",
                           "--path-output", str(out)], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    return out / "_build" / "html"


def page(html_root, name):
    return (html_root / "book" / "ch3" / f"{name}.html").read_text()


def text_of(raw):
    return re.sub(r"\s+", " ", html.unescape(re.sub(r"<[^>]+>", " ", raw)))


def test_worked_table_rows_are_exact(built_book):
    text = text_of(page(built_book, "histogram-equalisation"))
    assert "Gray level 0 1 2 3 4 5 6 7" in text
    assert "Number of pixels 0 0 0 6 14 5 0 0" in text
    assert "Running sum 0 0 0 6 20 25 25 25" in text
    assert "Running sum / total 0/25 0/25 0/25 6/25 20/25 25/25 25/25 25/25" in text
    assert "Rounded (new level) 0 0 0 2 6 7 7 7" in text


def test_equalised_image_is_shown(built_book):
    raw = page(built_book, "histogram-equalisation")
    for row in ["6 & 6 & 6 & 6 & 6", "2 & 6 & 7 & 6 & 2", "2 & 7 & 7 & 7 & 2"]:
        assert row in html.unescape(raw)


def test_images_have_real_alt_text(built_book):
    for path in built_book.rglob("*.html"):
        for img in re.findall(r"<img[^>]*>", path.read_text()):
            alt = re.search(r'alt="([^"]*)"', img)
            assert alt and len(alt.group(1).split()) >= 5, (path.name, img[:120])
            assert not re.search(r"\.(png|jpe?g|svg)\b", alt.group(1)), img[:120]


def test_figures_carry_the_notes_numbers(built_book):
    # No automatic "Fig. N" in front of the notes' own "Figure 3.5:".
    for path in built_book.rglob("*.html"):
        assert "caption-number" not in path.read_text(), path.name
    text = text_of(page(built_book, "histogram-equalisation"))
    assert "Figure 3.5: Result of histogram equalisation" in text
    assert "3.2.3 Histogram Equalisation" in text


def test_no_page_sources_and_no_download_button(built_book, course_of_book):
    assert not (built_book / "_sources").exists()
    raw = page(built_book, "histogram-equalisation")
    assert "btn-download-source-button" not in raw and "btn-download-pdf-button" not in raw
    downloads = sorted(p.name for p in (built_book / "_downloads").rglob("*") if p.is_file())
    released = sorted(p.name for p in course_of_book.release().glob("*/*.ipynb"))
    assert downloads and set(downloads) <= set(released)


def test_downloads_are_the_student_release(built_book, course_of_book):
    released = {p.name: p for p in course_of_book.release().glob("*/*.ipynb")}
    for nb in (built_book / "_downloads").rglob("*.ipynb"):
        assert nb.read_bytes() == released[nb.name].read_bytes(), nb.name


def test_scan_finds_no_reference_code_in_the_html(built_book, course_of_book):
    assert scan([built_book], secrets=hidden_answer_secrets(course_of_book)) == []


def test_book_and_exercise_text_is_in_our_own_words():
    seed = SEED.read_text()
    for path in sorted((REPO / "book").rglob("*.md")) + sorted((REPO / "exercises").rglob("*.md")):
        assert shared_runs(path.read_text(), seed) == [], path


def test_own_words_positive_control():
    seed = SEED.read_text()
    copied = "As we saw, the parameters can also be spatially varying, a(x) and b(x), to create effects like a graded density filter."
    assert shared_runs(copied, seed)
    hyphenated = "The raw data from a camera's sensor is often not in an ideal state for either human viewing or ma-\nchine analysis."
    assert shared_runs(hyphenated, seed)


def test_pages_load_nothing_from_a_cdn(built_book):
    # Readers offline (and this machine) reach no CDN: MathJax is served from _static.
    assert (built_book / "_static" / "mathjax" / "es5" / "tex-chtml.js").is_file()
    for path in built_book.rglob("*.html"):
        raw = path.read_text()
        assert not re.search(r"""(src|href)=["']https?://""", raw.replace('href="https://github.com', "")), path.name
        # (sphinx-thebe names its script URL in an inline config, but with launch
        # buttons off nothing ever loads it: only real loads are checked here.)
        assert "cdn.jsdelivr" not in raw, path.name
