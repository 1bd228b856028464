"""solutions.matching against scikit-image and OpenCV.

Tolerances. skimage's ``match_template`` computes the numerator with an FFT
correlation and the window sums with cumulative sums, so on float64 data
it agrees with our direct sums to about 1e-9 absolute (the scores lie in
[-1, 1]); we allow ``atol=1e-8``. OpenCV's ``matchTemplate`` works in float32
(its DFT and its integral images), hence ``atol=1e-4`` there, as in the book.
"""
import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from skimage import data
from skimage.feature import match_template as sk_match_template

from solutions.matching import best_match, match_template


def test_score_is_the_cosine_of_the_zero_mean_vectors_at_every_position():
    rng = np.random.default_rng(1)
    image, template = rng.normal(size=(9, 11)), rng.normal(size=(3, 4))
    score = match_template(image, template)
    assert score.shape == (7, 8) and score.dtype == np.float64
    t = (template - template.mean()).ravel()
    for r, c in [(0, 0), (6, 7), (3, 2)]:
        p = image[r:r + 3, c:c + 4].ravel()
        p = p - p.mean()
        assert score[r, c] == pytest.approx(p @ t / np.sqrt((p @ p) * (t @ t)), abs=1e-12)


@pytest.mark.parametrize("dtype", [np.uint8, np.int16, np.float32, np.float64])
@pytest.mark.parametrize("tshape", [(1, 2), (3, 3), (4, 2), (5, 7)])
def test_matches_skimage(dtype, tshape):
    rng = np.random.default_rng(2)
    image = rng.integers(0, 200, size=(17, 15)).astype(dtype)
    template = rng.integers(0, 200, size=tshape).astype(dtype)
    ours = match_template(image, template)
    theirs = sk_match_template(image.astype(np.float64), template.astype(np.float64))
    assert ours.dtype == np.float64
    np.testing.assert_allclose(ours, theirs, atol=1e-8, rtol=0)


def test_matches_opencv_tm_ccoeff_normed_on_a_photograph():
    photo = data.camera()[::4, ::4].astype(np.float32) / 255
    template = photo[20:36, 40:52]
    ours = match_template(photo, template)
    theirs = cv2.matchTemplate(photo, template, cv2.TM_CCOEFF_NORMED)
    np.testing.assert_allclose(ours, theirs, atol=1e-4, rtol=0)
    assert best_match(photo, template) == (20, 40)


def test_constant_windows_and_templates_score_zero_like_skimage():
    image = np.zeros((8, 9))
    image[4:, 5:] = np.arange(16).reshape(4, 4)  # a flat region and a textured corner
    template = np.array([[1.0, 2.0], [3.0, 5.0]])
    ours = match_template(image, template)
    assert np.all(ours[:3, :4] == 0) and np.isfinite(ours).all()
    np.testing.assert_allclose(ours, sk_match_template(image, template), atol=1e-8)
    assert np.all(match_template(image, np.full((2, 2), 7.0)) == 0)


def test_brightness_and_contrast_do_not_change_the_score():
    rng = np.random.default_rng(3)
    image = rng.random((12, 12))
    template = image[3:7, 5:10].copy()
    assert match_template(image, 2.5 * template + 40)[3, 5] == pytest.approx(1.0, abs=1e-12)
    assert match_template(image, -template)[3, 5] == pytest.approx(-1.0, abs=1e-12)
    assert best_match(image, 3 * template - 1) == (3, 5)


def test_template_as_big_as_the_image_gives_one_score():
    image = np.array([[1, 2], [3, 4]])
    assert match_template(image, image).tolist() == [[1.0]]


def test_ties_go_to_the_first_position_in_row_major_order():
    assert best_match(np.full((6, 5), 3), [[1, 2], [3, 4]]) == (0, 0)
    result = best_match(np.eye(6), np.eye(2))
    assert result == (0, 0) and all(type(v) is int for v in result)


@settings(deadline=None, max_examples=25)
@given(st.integers(3, 12), st.integers(3, 12), st.integers(1, 3), st.integers(1, 3), st.integers(0, 2**32 - 1))
def test_scores_lie_in_minus_one_to_one_and_a_cut_template_is_found(hh, ww, h, w, seed):
    rng = np.random.default_rng(seed)
    image = rng.normal(size=(hh, ww))
    r, c = rng.integers(0, hh - h + 1), rng.integers(0, ww - w + 1)
    template = image[r:r + h, c:c + w]
    score = match_template(image, template)
    assert np.all(np.abs(score) <= 1 + 1e-12)
    if template.size > 1:
        assert score[r, c] == pytest.approx(1.0, abs=1e-9)


@pytest.mark.parametrize("image, template, error, word", [
    (np.zeros((3, 3)), np.zeros((4, 1)), ValueError, "template"),
    (np.zeros((3, 3)), np.zeros((1, 4)), ValueError, "template"),
    (np.zeros(5), np.zeros(2), ValueError, "image"),
    (np.zeros((3, 3)), np.zeros(2), ValueError, "template"),
    (np.zeros((3, 3), dtype=complex), np.zeros((2, 2)), TypeError, "image"),
    (np.zeros((3, 3)), np.zeros((0, 2)), ValueError, "template"),
])
def test_errors_name_the_argument(image, template, error, word):
    with pytest.raises(error, match=word):
        match_template(image, template)
    with pytest.raises(error, match=word):
        best_match(image, template)
