"""solutions.corners against scikit-image and the notes (section 3.12).

Tolerances. Our Sobel and Gaussian sums are scikit-image's terms added in
another order (one 3x3 sum of products and two 1-D passes of this package's
filters, against scipy's separable C loops), so the second-moment entries agree
to a few ulps of their size: rtol 1e-12 of the largest |entry| in float64.
R = det - k trace^2 subtracts products of those entries, so its error is
relative to trace^2, not to R: atol 1e-12 * max(trace)^2. float32 images are
worked in float32 by scikit-image and in float64 (then cast) here: 1e-5 of the
same scale.
"""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import feature

from solutions.corners import (classify_eigenvalues, corner_peaks, gradient_ellipse, harris_from_eigenvalues,
                               harris_response, patch_second_moment, second_moment_eigenvalues,
                               second_moment_matrix)

DTYPES = [np.uint8, np.uint16, np.int8, np.int16, np.float32, np.float64, bool]


def _image(dtype, shape, seed):
    rng = np.random.default_rng(seed)
    if dtype is bool:
        return rng.random(shape) < 0.4
    if np.dtype(dtype).kind in "iu":
        info = np.iinfo(dtype)
        return rng.integers(info.min, info.max, shape, endpoint=True).astype(dtype)
    return rng.random(shape).astype(dtype)


def _scale(image, sigma):
    mxx, _, myy = second_moment_matrix(image, sigma=sigma)
    return max(1e-300, float(np.max(mxx + myy)) ** 2)


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("sigma", [0.6, 1.0, 2.5])
def test_harris_matches_skimage_for_every_dtype(dtype, sigma):
    image = _image(dtype, (23, 31), seed=int(sigma * 10))
    ours = harris_response(image, sigma=sigma, k=0.05)
    theirs = feature.corner_harris(image, method="k", k=0.05, sigma=sigma)
    assert ours.dtype == theirs.dtype
    assert ours.shape == image.shape
    tol = (1e-5 if ours.dtype == np.float32 else 1e-12) * _scale(image, sigma)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=tol)


def test_float16_is_worked_in_float32_as_skimage():
    image = _image(np.float32, (12, 13), 3).astype(np.float16)
    ours, theirs = harris_response(image), feature.corner_harris(image)
    assert ours.dtype == theirs.dtype == np.float32
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-5 * _scale(image, 1.0))


@given(arrays(np.float64, st.tuples(st.integers(2, 14), st.integers(2, 14)), elements=st.floats(-4, 4)),  # skimage squeezes 1-wide
       st.floats(0.3, 3.0), st.floats(0.0, 0.25))
@settings(deadline=None, max_examples=30)
def test_harris_equals_skimage_on_any_image_sigma_and_k(image, sigma, k):
    ours = harris_response(image, sigma=sigma, k=k)
    theirs = feature.corner_harris(image, k=k, sigma=sigma)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-12 * _scale(image, sigma) + 1e-300)


def test_the_entries_are_skimage_structure_tensor_with_x_the_column():
    image = _image(np.float64, (17, 19), 5)
    mxx, mxy, myy = second_moment_matrix(image, sigma=1.5)
    arr, arc, acc = feature.structure_tensor(image, sigma=1.5, order="rc")
    for ours, theirs in ((mxx, acc), (mxy, arc), (myy, arr)):
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-12 * np.abs(theirs).max())


def test_r_is_det_minus_k_trace_squared_and_the_eigenvalue_form():
    # The notes: R = lambda1 lambda2 - k (lambda1 + lambda2)^2 = det M - k trace(M)^2.
    image = _image(np.float64, (15, 15), 7)
    mxx, mxy, myy = second_moment_matrix(image, sigma=1.0)
    lam1, lam2 = second_moment_eigenvalues(mxx, mxy, myy)
    R = harris_response(image, sigma=1.0, k=0.04)
    np.testing.assert_allclose(harris_from_eigenvalues(lam1, lam2, k=0.04), R, rtol=0, atol=1e-12 * _scale(image, 1))
    np.testing.assert_allclose(lam1 * lam2, mxx * myy - mxy ** 2, rtol=0, atol=1e-12 * _scale(image, 1))


def test_eigenvalues_match_numpy_and_skimage():
    image = _image(np.float64, (11, 12), 8)
    mxx, mxy, myy = second_moment_matrix(image, sigma=1.2)
    lam1, lam2 = second_moment_eigenvalues(mxx, mxy, myy)
    assert np.all(lam1 >= lam2)
    theirs = feature.structure_tensor_eigenvalues(feature.structure_tensor(image, sigma=1.2, order="rc"))
    np.testing.assert_allclose(lam1, theirs[0], rtol=0, atol=1e-11 * lam1.max())
    np.testing.assert_allclose(lam2, theirs[1], rtol=0, atol=1e-11 * lam1.max())
    stacked = np.stack([np.stack([mxx, mxy], -1), np.stack([mxy, myy], -1)], -2)
    w = np.linalg.eigvalsh(stacked)
    np.testing.assert_allclose(lam1, w[..., 1], rtol=0, atol=1e-11 * lam1.max())
    assert lam2.min() > -1e-12 * lam1.max()  # M is a sum of outer products: positive semi-definite


def test_flat_edge_and_corner_patches_as_the_notes_describe():
    # A corner sits where two edges meet: R > 0 there, R < 0 along an edge, R = 0 where flat.
    image = np.zeros((30, 30))
    image[10:, 10:] = 1.0
    R = harris_response(image, sigma=1.0)
    assert R[10, 10] > 0 and R[10, 10] == R.max()
    assert R[20, 10] < 0 and R[10, 20] < 0
    assert R[24, 24] == 0 and R[3, 25] == 0
    mxx, mxy, myy = second_moment_matrix(image, sigma=1.0)
    lam1, lam2 = second_moment_eigenvalues(mxx, mxy, myy)
    t = 0.1 * lam1.max()
    assert classify_eigenvalues(lam1[24, 24], lam2[24, 24], threshold=t) == "flat"
    assert classify_eigenvalues(lam1[20, 10], lam2[20, 10], threshold=t) == "edge"
    assert classify_eigenvalues(lam1[10, 10], lam2[10, 10], threshold=t) == "corner"
    assert classify_eigenvalues(0.1, 6.0, threshold=1.0) == "edge"  # order does not matter


def test_the_square_of_skimage_docs_has_four_corners():
    square = np.zeros((10, 10))
    square[2:8, 2:8] = 1
    ours = corner_peaks(harris_response(square), min_distance=1)
    assert ours.tolist() == [[2, 2], [2, 7], [7, 2], [7, 7]]
    assert np.array_equal(ours, feature.corner_peaks(feature.corner_harris(square), min_distance=1))


@given(arrays(np.int64, st.tuples(st.integers(1, 16), st.integers(1, 16)), elements=st.integers(0, 4)),
       st.integers(1, 3), st.booleans(), st.sampled_from([None, 0.3, 0.8]))
@settings(deadline=None, max_examples=60)
def test_corner_peaks_match_skimage_with_plateaus(response, min_distance, exclude_border, threshold_rel):
    ours = corner_peaks(response, min_distance=min_distance, exclude_border=exclude_border,
                        threshold_rel=threshold_rel)
    theirs = feature.corner_peaks(response, min_distance=min_distance, exclude_border=exclude_border,
                                  threshold_rel=threshold_rel)
    assert ours.dtype == np.int64
    assert ours.tolist() == theirs.tolist()


def test_corner_peaks_on_a_harris_map_of_noise_with_an_absolute_threshold():
    R = harris_response(_image(np.uint8, (64, 64), 11), sigma=1.5)
    for d in (1, 3, 5):
        ours = corner_peaks(R, min_distance=d, threshold_abs=0.01)
        assert ours.tolist() == feature.corner_peaks(R, min_distance=d, threshold_abs=0.01).tolist()


def test_constant_response_has_no_peak():
    assert corner_peaks(np.full((6, 7), 2.0)).shape == (0, 2)


@given(arrays(np.float64, st.tuples(st.integers(3, 12), st.integers(3, 12)), elements=st.floats(0, 1)))
@settings(deadline=None, max_examples=20)
def test_harris_turns_with_the_image(image):
    # Rotating by 90 degrees swaps Ix and Iy (one changes sign): det and trace stay.
    R = harris_response(image)
    np.testing.assert_allclose(harris_response(np.rot90(image)), np.rot90(R), rtol=0,
                               atol=1e-12 * _scale(image, 1.0) + 1e-300)


def test_patch_matrix_is_the_sum_of_outer_products_and_its_ellipse():
    rng = np.random.default_rng(2)
    ix, iy, w = rng.normal(size=20), 0.3 * rng.normal(size=20), rng.random(20)
    m = patch_second_moment(ix, iy, weights=w)
    g = np.stack([ix, iy], axis=1)
    np.testing.assert_allclose(m, (w[:, None, None] * g[:, :, None] * g[:, None, :]).sum(0), rtol=1e-12)
    a, b, angle = gradient_ellipse(m)
    vals, vecs = np.linalg.eigh(m)
    np.testing.assert_allclose([a, b], np.sqrt(vals[::-1]), rtol=1e-12)
    major = vecs[:, 1]
    assert abs(abs(np.cos(angle) * major[0] + np.sin(angle) * major[1]) - 1) < 1e-12
    assert -np.pi / 2 < angle <= np.pi / 2


def test_ellipse_of_an_edge_is_thin_and_across_it():
    # The gradients of a vertical edge all point along x: the ellipse is a needle along x.
    a, b, angle = gradient_ellipse(patch_second_moment([3.0, 2.0, -1.0], [0.0, 0.0, 0.0]))
    assert (a, b, angle) == (np.sqrt(14.0), 0.0, 0.0)
    assert gradient_ellipse([[1.0, 0.0], [0.0, 4.0]])[2] == pytest.approx(np.pi / 2)


def test_validation_names_the_argument():
    with pytest.raises(ValueError, match="image"):
        harris_response(np.zeros((2, 3, 4)))
    with pytest.raises(ValueError, match="sigma"):
        harris_response(np.zeros((4, 4)), sigma=0)
    with pytest.raises(TypeError, match="k"):
        harris_response(np.zeros((4, 4)), k="big")
    with pytest.raises(ValueError, match="image"):
        harris_response(np.array([[np.nan, 1.0]]))
    with pytest.raises(ValueError, match="min_distance"):
        corner_peaks(np.zeros((4, 4)), min_distance=0)
    with pytest.raises(TypeError, match="min_distance"):
        corner_peaks(np.zeros((4, 4)), min_distance=1.5)
    with pytest.raises(ValueError, match="same shape"):
        patch_second_moment([1, 2], [1, 2, 3])
    with pytest.raises(ValueError, match="symmetric"):
        gradient_ellipse([[1, 2], [3, 4]])
    with pytest.raises(ValueError, match="threshold"):
        classify_eigenvalues(1, 2, threshold=-1)


def test_no_silent_cast():
    image = _image(np.float32, (8, 9), 4)
    assert harris_response(image).dtype == np.float32
    assert all(m.dtype == np.float32 for m in second_moment_matrix(image))
    assert harris_response(image.astype(np.uint8)).dtype == np.float64
    assert second_moment_eigenvalues(np.float32([1]), np.float32([0]), np.float32([2]))[0].dtype == np.float32
