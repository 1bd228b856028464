"""The SIFT pages (book/ch3/blobs-and-scale-space.md, sift.md, sift-matching.md): figures, numbers, claims.

The strict build and the scans of the whole book are in ``test_book.py``; here the
pages' sources are read directly, and every number and library behaviour they state is computed.
"""
import inspect
import math
import re

import jupytext
import numpy as np
import pytest
from skimage import feature

from autograder.authoring.exercise import exercise_module
from autograder.paths import EXERCISES, REPO
from solutions.sift import DISC_SCALE_RATIO, disc_centre_response, dog_log_gap, match_descriptors

PAGES = {name: REPO / "book" / "ch3" / f"{name}.md" for name in ("blobs-and-scale-space", "sift", "sift-matching")}


def text(name):
    return PAGES[name].read_text()


def test_headings_of_the_notes():
    assert "\n# 3.14 SIFT: Scale-Invariant Feature Transform\n" in text("blobs-and-scale-space")
    assert "\n## 3.14.1 What is an Interesting Point?\n" in text("blobs-and-scale-space")
    assert "\n## 3.14.2 Detecting Blobs using Scale-Space\n" in text("blobs-and-scale-space")
    assert "\n## 3.14.3 The SIFT Detector: Implementation with DoG\n" in text("sift")
    assert "\n## 3.14.4 The SIFT Descriptor: Creating a Robust Signature\n" in text("sift")
    assert "\n## 3.14.5 Matching SIFT Descriptors\n" in text("sift-matching")
    assert "\n## 3.14.6 SIFT in Practice\n" in text("sift-matching")


def test_figure_numbers_and_alt_text():
    expected = {"blobs-and-scale-space": ["3.40", "3.41"], "sift": ["3.42", "3.43", "3.44", "3.45", "3.46", "3.47"],
                "sift-matching": ["3.48", "3.49"]}
    for name, numbers in expected.items():
        assert re.findall(r'caption: "Figure (3\.\d+):', text(name)) == numbers
        figures = [c for c in jupytext.read(PAGES[name]).cells if "figure" in c.metadata.get("mystnb", {})]
        assert len(figures) == len(numbers) + (name == "sift-matching")      # + the unnumbered viewpoint figure
        for cell in figures:
            assert cell.cell_type == "code" and "remove-input" in cell.metadata.get("tags", [])
            alt = cell.metadata["mystnb"]["image"]["alt"]
            assert len(alt.split()) >= 12 and not alt.endswith(".png")
    assert "name: fig-sift-viewpoint" in text("sift-matching")
    assert "the book numbers it 3.49" in text("sift-matching")


def test_no_invented_equation_numbers():
    for name in PAGES:
        assert "\\tag{" not in text(name)
        assert "unnumbered" in text(name)


def test_dog_is_always_the_difference_of_gaussians():
    for name in ("sift",):
        assert "**difference of Gaussians**" in text(name) and "never the\nderivative of Gaussian" in text(name)
    assert "derivative of Gaussian of §3.9.1" in text("blobs-and-scale-space")


def test_the_disc_constant_and_its_numbers():
    page = text("blobs-and-scale-space")
    assert "\\sigma^* = \\frac{r}{\\sqrt 2} \\approx 0.707\\, r" in page
    assert DISC_SCALE_RATIO == pytest.approx(math.sqrt(0.5), rel=1e-15)
    assert disc_centre_response(10.0, 10 / math.sqrt(2)) == pytest.approx(-2 / math.e, rel=1e-12)
    assert "-\\frac{2}{e}" in page and "slope 0.71" in page


def test_the_dog_gap_table():
    page = text("sift")
    rows = {"1.01": (0.015, 0.005), "1.1": (0.13, 0.046), "2^(1/3) ≈ 1.26 (SIFT)": (0.29, 0.10), "1.6": (0.49, 0.19)}
    values = {"1.01": 1.01, "1.1": 1.1, "2^(1/3) ≈ 1.26 (SIFT)": 2 ** (1 / 3), "1.6": 1.6}
    for label, (lower, mean) in rows.items():
        assert f"| {label} | {lower:g} | {mean:g} |" in page.replace("0.1 |", "0.10 |").replace("| 0.10 |\n", "| 0.1 |\n") \
            or f"| {label} | {lower} | {mean} |" in page
        k = values[label]
        assert round(dog_log_gap(2.0, k), 3 if lower < 0.1 else 2) == lower
        assert abs(dog_log_gap(2.0, k, at="mean") - mean) < 0.006


def test_claims_about_scikit_image():
    # skimage's defaults are the ones the pages name (IPOL's parameters)
    sift = feature.SIFT()
    assert (sift.upsampling, sift.n_scales, sift.n_bins, sift.lambda_ori, sift.c_max, sift.lambda_descr,
            sift.n_hist, sift.n_ori, sift.c_edge) == (2, 3, 36, 1.5, 0.8, 6, 4, 8, 10)
    defaults = inspect.signature(feature.match_descriptors).parameters
    assert defaults["max_ratio"].default == 1.0 and defaults["cross_check"].default is True
    a = np.array([[0.0, 0.0], [1.0, 1.0]])
    b = np.array([[0.30, 0.0], [0.0, 0.45], [1.0, 1.30], [1.33, 1.0]])
    assert match_descriptors(a, b).tolist() == [[0, 0]]
    assert feature.match_descriptors(a, b, metric="euclidean", max_ratio=0.8, cross_check=False).tolist() == [[0, 0]]
    page = text("sift-matching")
    assert "0.30 and 0.45" in page and "0.30 and 0.33 (ratio 0.91)" in page


def test_pages_link_the_release_notebooks():
    link = "{download}`ch3-sift.zip <../../course/release/ch3-sift.zip>`"
    for name, notebooks in {"blobs-and-scale-space": ["review_sift"],
                            "sift": ["sift_detector", "sift_descriptor", "review_sift"],
                            "sift-matching": ["sift_matching", "review_sift"]}.items():
        for nb in notebooks:
            assert (EXERCISES / "ch3-sift" / f"{nb}.md").exists()
            assert f"`{nb}.ipynb` in {link}" in text(name)
    review = (REPO / "book" / "ch3" / "review.md").read_text()
    assert review.count("review_sift.ipynb") == 2


def test_graded_instances_are_not_shown_in_the_book_or_the_visible_checks():
    cases = exercise_module(EXERCISES / "ch3-sift", "cases")
    pages = "".join(text(name) for name in PAGES)
    # the discs of Figure 3.41 and the ratio-test example
    assert "radii = np.array([3.0, 5.0, 7.0, 10.0, 12.0, 15.0])" in pages
    assert cases.DISC_RADIUS not in (3.0, 5.0, 7.0, 10.0, 12.0, 15.0)
    assert not re.search(r"(?<![\d.§])4\.2(?!\d)", pages) and cases.BLOB_SIGMA == 4.2
    assert cases.RATIO_DISTANCES != (0.30, 0.45) and "0.42" not in pages
    assert (cases.GRID_HIST, cases.GRID_ORI) != (4, 8) and cases.SCALES_PER_OCTAVE != 3
    review = (EXERCISES / "ch3-sift" / "review_sift.md").read_text()
    assert "radius **9**" in review and "**4.2**" in review and "**0.42**" in review and "**0.5**" in review
    assert "**3 × 3**" in review and "**6** orientation" in review and "with **4** scales" in review
    h = cases.HESSIAN
    assert f"`Dxx = {h['dxx']}`, `Dyy = {h['dyy']}`" in review and f"`Dxy = {h['dxy']}`" in review
