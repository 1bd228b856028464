"""The corners and Hough pages (book/ch3/corners.md, book/ch3/hough.md): figures, worked examples, library claims.

The strict build and the scans of the whole book are in ``test_book.py``; here the
pages' sources are read directly and every library behaviour the pages state is run.
"""
import inspect
import math
import re

import cv2
import jupytext
import numpy as np
from scipy import ndimage
from skimage import data, draw, feature, transform

from autograder.authoring.exercise import exercise_module
from autograder.paths import EXERCISES, REPO
from solutions.corners import harris_response
from solutions.hough import accumulator_size, hough_lines, to_notes_range

CORNERS = REPO / "book" / "ch3" / "corners.md"
HOUGH = REPO / "book" / "ch3" / "hough.md"


def test_corner_headings_captions_and_equation():
    text = CORNERS.read_text()
    assert "\n# 3.12 Corner Detection\n" in text
    for heading in ("3.12.1 Analyzing Image Gradients", "3.12.2 Distribution of Image Gradients",
                    "3.12.3 Fitting an Ellipse to the Gradient Distribution", "3.12.4 Interpreting the Eigenvalues",
                    "3.12.5 The Harris Corner Response Function", "3.12.6 Non-Maximum Suppression"):
        assert f"\n## {heading}\n" in text
    assert re.findall(r'caption: "(Figure 3\.\d+):', text) == [f"Figure 3.{n}" for n in range(26, 34)]
    for n in range(26, 34):
        assert f"name: fig-3-{n}" in text
    assert text.count(r"\tag{3.34}") == 1 and "(eq-3-34)=" in text
    assert r"\tag{" not in text.replace(r"\tag{3.34}", "")   # R = det - k trace^2 stays unnumbered, as in the notes


def test_hough_headings_captions_and_equations():
    text = HOUGH.read_text()
    assert "\n# 3.13 Hough Transform\n" in text
    for heading in ("3.13.1 Line Detection: The Core Concept", "3.13.2 The Line Detection Algorithm",
                    "3.13.3 A Better Parameterization: Polar Coordinates", "3.13.4 Generalization to Other Shapes"):
        assert f"\n## {heading}\n" in text
    assert re.findall(r'caption: "(Figure 3\.\d+):', text) == [f"Figure 3.{n}" for n in range(34, 40)]
    for eq in ("3.35", "3.36", "3.37"):
        assert text.count(rf"\tag{{{eq}}}") == 1 and f"(eq-{eq.replace('.', '-')})=" in text
    # (3.36) is the polar line, (3.37) the sinusoid of one point.
    assert r"x \cos\theta + y \sin\theta = \rho . \tag{3.36}" in text
    assert r"\rho = x_i \cos\theta + y_i \sin\theta , \tag{3.37}" in text


def test_every_figure_cell_has_alt_text_and_is_executed_code():
    for page, count in ((CORNERS, 8), (HOUGH, 7)):
        figures = [c for c in jupytext.read(page).cells if "figure" in c.metadata.get("mystnb", {})]
        assert len(figures) == count, page.name
        for cell in figures:
            assert cell.cell_type == "code" and "remove-input" in cell.metadata.get("tags", [])
            alt = cell.metadata["mystnb"]["image"]["alt"]
            assert len(alt.split()) >= 8 and not alt.endswith(".png")


def test_the_pages_link_their_notebooks_and_the_review_questions():
    review = (REPO / "book" / "ch3" / "review.md").read_text()
    for page, assignment, names in ((CORNERS, "ch3-corners", ("harris", "review_corners")),
                                    (HOUGH, "ch3-hough", ("hough", "review_hough"))):
        text = page.read_text()
        for name in names:
            assert (EXERCISES / assignment / f"{name}.md").exists()
            assert f"`{name}.ipynb` in {{download}}`{assignment}.zip <../../course/release/{assignment}.zip>`" in text
        assert review.count(f"`{names[1]}.ipynb` in {{download}}`{assignment}.zip") == 1


def test_worked_examples_differ_from_the_graded_instances():
    corners = exercise_module(EXERCISES / "ch3-corners", "cases")
    hough = exercise_module(EXERCISES / "ch3-hough", "cases")
    text = CORNERS.read_text()
    assert "gx_demo = np.array([2.0, 1.0, 0.0, -1.0])" in text
    assert np.ravel(corners.PATCH_IX).size != 4
    assert "λ₁ = 11 and λ₂ = 6" in text and (11.0, 6.0) not in corners.WINDOWS.values()
    assert corners.BOUNDARY_LAMBDA1 != 11.0
    htext = HOUGH.read_text()
    assert "y = 0.5x + 2" in htext and "y = x + 10" in htext
    assert hough.P != (0, 2) and (hough.Q[1] - hough.P[1]) / (hough.Q[0] - hough.P[0]) != 0.5
    assert (hough.P2, hough.Q2) != ((0, 10), (1, 11)) and hough.P2[1] - hough.P2[0] != 10
    assert "512 × 512" in htext and hough.IMAGE_SHAPE != (512, 512) and hough.SMALL != (512, 512)
    assert (hough.PEAK_THETA_DEG, hough.PEAK_RHO) != (-45.0, -7.0)


def test_the_accumulator_table_is_exact():
    text = HOUGH.read_text()
    line, circle = accumulator_size("line", (512, 512)), accumulator_size("circle", (512, 512), n_sizes=256)
    ellipse = accumulator_size("ellipse", (512, 512), n_sizes=256, n_angles=180)
    assert math.ceil(math.hypot(512, 512)) == 725 and "2 · 725 + 1 = 1451" in text
    assert f"| {line:,} | 1 MB |" in text and f"| {circle:,} | 268 MB |" in text and f"| {ellipse:,} | 12 TB |" in text
    assert round(4 * line / 1e6) == 1 and round(4 * circle / 1e6) == 268 and round(4 * ellipse / 1e12) == 12


def test_skimage_harris_uses_zero_padded_sobel_and_a_gaussian():
    # "Sobel with zero padding, unlike Canny's reflect", and the conventions of corner_harris.
    image = data.camera()[::8, ::8].astype(float) / 255
    R = feature.corner_harris(image, method="k", k=0.05, sigma=1)
    assert inspect.signature(feature.corner_harris).parameters["k"].default == 0.05

    def by_hand(mode):
        ix, iy = ndimage.sobel(image, axis=1, mode=mode), ndimage.sobel(image, axis=0, mode=mode)
        g = lambda a: ndimage.gaussian_filter(a, 1.0, mode="constant", truncate=4.0)
        mxx, mxy, myy = g(ix * ix), g(ix * iy), g(iy * iy)
        return mxx * myy - mxy ** 2 - 0.05 * (mxx + myy) ** 2

    np.testing.assert_allclose(R, by_hand("constant"), rtol=0, atol=1e-12 * np.abs(R).max())
    assert np.abs(R - by_hand("reflect")).max() > 1e-3 * np.abs(R).max()
    np.testing.assert_allclose(harris_response(data.camera()[::8, ::8]), R, rtol=0, atol=1e-12 * np.abs(R).max())


def test_opencv_harris_is_a_box_window_with_sobel_over_4_block():
    photo = data.camera()[100:140, 200:240].astype(np.float32) / 255
    for block in (2, 3, 5):
        ix = cv2.Sobel(photo, cv2.CV_32F, 1, 0, ksize=3) / (4 * block)
        iy = cv2.Sobel(photo, cv2.CV_32F, 0, 1, ksize=3) / (4 * block)
        box = lambda a: cv2.boxFilter(a, -1, (block, block), normalize=False)
        sxx, syy, sxy = box(ix * ix), box(iy * iy), box(ix * iy)
        mine = sxx * syy - sxy ** 2 - 0.05 * (sxx + syy) ** 2
        theirs = cv2.cornerHarris(photo, block, 3, 0.05)
        assert np.abs(mine - theirs).max() < 1e-5 * np.abs(theirs).max()


def test_the_tile_corner_of_the_corner_page():
    tile = np.kron([[0, 1], [1, 0]], np.ones((8, 8)))
    R = feature.corner_harris(tile, method="k", k=0.05, sigma=1)
    assert feature.corner_peaks(R, min_distance=2, threshold_rel=0.1).tolist() == [[7, 7]]
    assert R[7, 7] == R[8, 8] == R[7, 8] == R[8, 7] == R.max()   # four tied pixels round the meeting point


def test_skimage_hough_line_conventions_and_the_fold():
    params = inspect.signature(transform.hough_line_peaks).parameters
    assert params["min_distance"].default == 9 and params["min_angle"].default == 10
    image = np.zeros((10, 7), dtype=bool)
    image[3, 4] = True
    h, angles, dists = transform.hough_line(image)
    assert h.dtype == np.uint64 and angles.size == 180
    assert angles[0] == -np.pi / 2 and np.isclose(angles[-1], np.pi / 2 - np.pi / 180)
    assert dists.tolist() == list(range(-13, 14))   # ceil(sqrt(10^2 + 7^2)) = 13
    # The page's y = x + 10: -45 degrees and rho -7 in scikit-image, 135 degrees and +7 in the notes' range.
    diagonal = np.zeros((40, 40), dtype=bool)
    cols = np.arange(0, 30)
    diagonal[cols + 10, cols] = True
    votes, theta, rho = transform.hough_line_peaks(*transform.hough_line(diagonal), num_peaks=1)
    assert np.isclose(theta[0], -np.pi / 4) and rho[0] == -7.0 and votes[0] == 30
    assert np.allclose(to_notes_range(float(theta[0]), float(rho[0])), (3 * np.pi / 4, 7.0))
    assert all(np.array_equal(a, b) for a, b in zip(hough_lines(diagonal), transform.hough_line(diagonal)))


def test_opencv_hough_lines_uses_the_notes_range():
    # The page: cv2.HoughLines reports theta in [0, pi); the same diagonal comes out at 135 degrees.
    diagonal = np.zeros((40, 40), dtype=np.uint8)
    cols = np.arange(0, 30)
    diagonal[cols + 10, cols] = 255
    lines = cv2.HoughLines(diagonal, 1, np.pi / 180, 20)
    rho, theta = lines[0, 0]
    assert np.isclose(np.degrees(theta), 135.0, atol=1.0) and rho > 0
    for edges in (diagonal, np.ascontiguousarray(diagonal.T), np.rot90(diagonal).copy()):
        found = cv2.HoughLines(edges, 1, np.pi / 180, 20)
        assert np.all((found[:, 0, 1] >= 0) & (found[:, 0, 1] < np.pi))


def test_the_circle_figure_finds_both_centres():
    rings = np.zeros((80, 100), dtype=bool)
    for (r, c), radius in (((30, 30), 14), ((48, 68), 20)):
        rr, cc = draw.circle_perimeter(r, c, radius, shape=rings.shape)
        rings[rr, cc] = True
    radii = np.arange(8, 26)
    theirs = transform.hough_circle(rings, radii)
    for (r, c), radius in (((30, 30), 14), ((48, 68), 20)):
        i = list(radii).index(radius)
        assert np.unravel_index(theirs[i].argmax(), theirs[i].shape) == (r, c)


def test_skimage_rounds_rho_ties_away_from_zero_at_the_default_minus_30_degrees():
    # The hough page and the hough_lines statement: sin(-30 degrees) is exactly -0.5 among the
    # default angles, so (x, y) = (0, 7) has rho = -3.5 exactly, which scikit-image puts at -4 (half up: -3).
    angles = np.linspace(-np.pi / 2, np.pi / 2, 180, endpoint=False)
    assert np.sin(angles[60]) == -0.5
    one = np.zeros((10, 10), dtype=bool)
    one[7, 0] = True
    h, _, dists = transform.hough_line(one)
    assert dists[h[:, 60].argmax()] == -4.0
    assert np.array_equal(hough_lines(one)[0], h)


def test_the_corner_page_alternatives_to_r_in_skimage():
    noise = np.random.default_rng(1).random((20, 20))
    a_rr, a_rc, a_cc = feature.structure_tensor(noise, sigma=1.5, order="rc")
    det, trace = a_rr * a_cc - a_rc ** 2, a_rr + a_cc
    lam2 = trace / 2 - np.sqrt((a_rr - a_cc) ** 2 / 4 + a_rc ** 2)
    assert np.allclose(feature.corner_shi_tomasi(noise, sigma=1.5), lam2)
    assert np.allclose(feature.corner_harris(noise, method="eps", eps=1e-6, sigma=1.5), 2 * det / (trace + 1e-6))
    # corner_peaks drops maxima within min_distance of the border by default
    r2 = np.zeros((9, 9))
    r2[1, 4], r2[4, 4] = 5.0, 3.0
    assert feature.corner_peaks(r2, min_distance=2).tolist() == [[4, 4]]
    assert feature.corner_peaks(r2, min_distance=2, exclude_border=False).tolist() == [[1, 4], [4, 4]]
