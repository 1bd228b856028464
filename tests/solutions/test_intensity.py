"""solutions.intensity: the notes' worked example, point operations, histograms, costs; oracles."""
import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import data, exposure, util

from solutions.intensity import (adjust_gain_bias, blend, classify_histogram, equalization_table,
                                 equalize_histogram, gamma_correct, global_cost, gray_histogram,
                                 inverse_log_transform, invert_contrast, log_transform,
                                 neighbourhood_cost, stretch_contrast)

NOTES_IMAGE = np.array([[4, 4, 4, 4, 4],
                        [3, 4, 5, 4, 3],
                        [3, 5, 5, 5, 3],
                        [3, 4, 5, 4, 3],
                        [4, 4, 4, 4, 4]])


def test_notes_table_every_row():
    table = equalization_table(NOTES_IMAGE)
    assert table.levels == 8
    assert table.counts.tolist() == [0, 0, 0, 6, 14, 5, 0, 0]
    assert table.running_sum.tolist() == [0, 0, 0, 6, 20, 25, 25, 25]
    assert table.fraction.tolist() == [v / 25 for v in [0, 0, 0, 6, 20, 25, 25, 25]]
    assert table.mapped.tolist() == [0, 0, 0, 2, 6, 7, 7, 7]


def test_notes_equalised_image():
    assert equalize_histogram(NOTES_IMAGE, levels=8).tolist() == [
        [6, 6, 6, 6, 6], [2, 6, 7, 6, 2], [2, 7, 7, 7, 2], [2, 6, 7, 6, 2], [6, 6, 6, 6, 6]]


@pytest.mark.parametrize("maximum, levels", [(0, 2), (1, 2), (2, 4), (5, 8), (7, 8), (8, 16), (255, 256)])
def test_default_levels_from_bit_depth(maximum, levels):
    assert equalization_table(np.array([[0, maximum]])).levels == levels


def test_half_up_on_a_tie():
    # 1/2 * 5 = 2.5: half up gives 3 where np.round would give 2.
    assert equalize_histogram(np.array([[0, 5]]), levels=6).tolist() == [[3, 5]]


def test_constant_image_maps_to_top_level():
    assert (equalize_histogram(np.full((3, 4), 2), levels=8) == 7).all()


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.int16, np.int32, np.int64, np.uint32])
def test_dtype_grid_keeps_dtype(dtype):
    out = equalize_histogram(NOTES_IMAGE.astype(dtype), levels=8)
    assert out.dtype == dtype
    assert out.tolist() == equalize_histogram(NOTES_IMAGE, levels=8).tolist()


@pytest.mark.parametrize("bad, kwargs, error, name", [
    (np.zeros(5, int), {}, ValueError, "image"),
    (np.zeros((2, 2, 2), int), {}, ValueError, "image"),
    (np.zeros((2, 2)), {}, TypeError, "image"),
    (np.array([[0, 9]]), {"levels": 8}, ValueError, "levels"),
    (np.array([[0, 1]]), {"levels": 1}, ValueError, "levels"),
    (np.array([[0, 1]]), {"levels": 2.0}, TypeError, "levels"),
    (np.array([[0, -1]]), {}, ValueError, "image"),
])
def test_bad_input_names_the_argument(bad, kwargs, error, name):
    with pytest.raises(error, match=name):
        equalize_histogram(bad, **kwargs)
    with pytest.raises(error, match=name):
        equalization_table(bad, **kwargs)


images = st.integers(2, 64).flatmap(lambda levels: st.tuples(
    st.just(levels),
    arrays(np.int64, st.tuples(st.integers(1, 12), st.integers(1, 12)), elements=st.integers(0, levels - 1))))


@given(images)
def test_properties_monotone_and_in_range(case):
    levels, image = case
    table = equalization_table(image, levels=levels)
    assert (np.diff(table.mapped) >= 0).all()
    assert table.mapped.min() >= 0 and table.mapped.max() == levels - 1
    assert table.running_sum[-1] == image.size
    out = equalize_histogram(image, levels=levels)
    # The order of pixels is kept: a darker pixel never ends up brighter.
    a, b = image.ravel()[:, None], image.ravel()[None, :]
    oa, ob = out.ravel()[:, None], out.ravel()[None, :]
    assert not ((a < b) & (oa > ob)).any()


@given(images)
def test_property_matches_exact_rational_rounding(case):
    levels, image = case
    table = equalization_table(image, levels=levels)
    n = image.size
    exact = [(2 * int(r) * (levels - 1) + n) // (2 * n) for r in table.running_sum]
    assert table.mapped.tolist() == exact


PHOTOS = [data.camera(), data.moon(), data.coins()]


def _spread(image, levels=256):
    # Flatness: the largest share of pixels any single cumulative step leaves behind.
    hist = np.bincount(image.ravel(), minlength=levels) / image.size
    return np.abs(np.cumsum(hist) - np.linspace(1 / levels, 1, levels)).max()


@pytest.mark.parametrize("photo", PHOTOS, ids=["camera", "moon", "coins"])
def test_oracles_share_monotonicity_ranking_and_flatness(photo):
    ours = equalize_histogram(photo)
    opencv = cv2.equalizeHist(photo)
    skimage_ = exposure.equalize_hist(photo)
    present = np.unique(photo)
    for other in (opencv, skimage_):
        # Each maps a gray level to one value (a look-up) ...
        lut = {int(v): np.unique(other[photo == v]) for v in present}
        assert all(len(u) == 1 for u in lut.values())
        mapped = np.array([lut[int(v)][0] for v in present])
        ours_mapped = np.array([ours[photo == v][0] for v in present])
        # ... that is monotone, and ranks the levels as ours does.
        assert (np.diff(mapped) >= 0).all() and (np.diff(ours_mapped) >= 0).all()
        assert not ((np.diff(ours_mapped) > 0) & (np.diff(mapped) < 0)).any()
    # All three flatten the cumulative histogram compared with the photo.
    assert _spread(ours) < _spread(photo)
    assert _spread(opencv) < _spread(photo)
    assert _spread(np.round(skimage_ * 255).astype(np.uint8)) < _spread(photo)


# ---------------------------------------------------------------------------
# Point operations (3.5)-(3.10) and gamma correction
# ---------------------------------------------------------------------------

def _away_from_ties(values):
    """True where a value is not within 1e-6 of a half-integer (where rounding rules differ)."""
    return np.abs(values - np.floor(values) - 0.5) > 1e-6


def test_gain_bias_rounds_half_up_and_clips():
    image = np.array([[10, 100, 200, 5]], np.uint8)
    # 1.5*5 - 20 = -12.5 clips to 0; 1.5*10 - 20 = -5 -> 0; 130; 280 -> 255.
    assert adjust_gain_bias(image, gain=1.5, bias=-20).tolist() == [[0, 130, 255, 0]]
    # 0.5*5 = 2.5: half up gives 3.
    assert adjust_gain_bias(np.array([[5]], np.uint8), gain=0.5, bias=0).tolist() == [[3]]


def test_gain_bias_spatially_varying_ramp_darkens_only_the_top():
    image = np.full((4, 3), 200, np.uint8)
    ramp = np.linspace(0.5, 1.0, 4)[:, None]  # a graded filter: dark at the top row
    out = adjust_gain_bias(image, gain=ramp, bias=0)
    assert out[:, 0].tolist() == [100, 133, 167, 200]
    assert (out == out[:, :1]).all()


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.int16, np.int32, np.float32, np.float64])
def test_gain_bias_dtype_grid(dtype):
    image = np.array([[0, 40, 80]]).astype(dtype)
    out = adjust_gain_bias(image, gain=2, bias=10)
    assert out.dtype == dtype and out.tolist() == [[10, 90, 170]]


def test_gain_bias_oracle_opencv_away_from_ties():
    # cv2.convertScaleAbs saturates |a f + b| to uint8 with half-to-even rounding.
    image = np.random.default_rng(2).integers(0, 256, (64, 64), dtype=np.uint8)
    gain, bias = 1.37, 11.0
    ours = adjust_gain_bias(image, gain=gain, bias=bias)
    theirs = cv2.convertScaleAbs(image, alpha=gain, beta=bias)
    keep = _away_from_ties(gain * image.astype(np.float64) + bias)
    assert np.array_equal(ours[keep], theirs[keep])
    assert np.abs(ours.astype(int) - theirs).max() <= 1


@pytest.mark.parametrize("kwargs, error, name", [
    ({"gain": np.ones((3, 3)), "bias": 0}, ValueError, "gain"),
    ({"gain": 1, "bias": np.nan}, ValueError, "bias"),
    ({"gain": 1, "bias": 0, "out_range": (0, 300)}, ValueError, "out_range"),
    ({"gain": 1, "bias": 0, "out_range": (10, 5)}, ValueError, "out_range"),
    ({"gain": "2", "bias": 0}, TypeError, "gain"),
])
def test_gain_bias_bad_input(kwargs, error, name):
    with pytest.raises(error, match=name):
        adjust_gain_bias(np.zeros((2, 2), np.uint8), **kwargs)


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16])
def test_invert_matches_skimage_on_the_full_dtype_range(dtype):
    image = np.random.default_rng(3).integers(0, np.iinfo(dtype).max, (16, 16), endpoint=True).astype(dtype)
    out = invert_contrast(image, i_max=int(np.iinfo(dtype).max))
    assert out.dtype == dtype and np.array_equal(out, util.invert(image))


def test_invert_float_and_offset_range():
    image = np.random.default_rng(4).random((8, 8))
    assert np.allclose(invert_contrast(image, i_min=0, i_max=1), util.invert(image), rtol=0, atol=1e-15)
    # (3.6) with I_MIN = 16, I_MAX = 235 (the video range): 16 <-> 235, 100 -> 151.
    out = invert_contrast(np.array([[16, 100, 235]], np.uint8), i_min=16, i_max=235)
    assert out.tolist() == [[235, 151, 16]]


@given(arrays(np.int16, st.tuples(st.integers(1, 6), st.integers(1, 6)), elements=st.integers(-50, 50)))
def test_invert_is_an_involution(image):
    once = invert_contrast(image, i_min=-50, i_max=50)
    assert np.array_equal(invert_contrast(once, i_min=-50, i_max=50), image)


def test_invert_rejects_values_outside_the_range():
    with pytest.raises(ValueError, match="image"):
        invert_contrast(np.array([[0, 300]]), i_max=255)


def test_log_default_c_maps_full_range_onto_itself():
    for levels in (2, 16, 256, 1024):
        out = log_transform(np.array([[0, levels - 1]]), levels=levels)
        assert out.dtype == np.float64
        assert np.allclose(out, [[0, levels - 1]], rtol=1e-12, atol=0)


def test_log_expands_dark_levels_and_has_the_closed_form():
    r = np.arange(256)[None, :]
    s = log_transform(r)
    c = 255 / np.log(256)
    assert np.allclose(s, c * np.log(1 + r), rtol=1e-13, atol=0)
    assert s[0, 10] > 100  # ten dark levels already reach past level 100
    assert np.allclose(log_transform(r, c=2.0), 2.0 * np.log1p(r), rtol=1e-13, atol=0)


@given(arrays(np.float64, st.tuples(st.integers(1, 6), st.integers(1, 6)), elements=st.floats(0, 255)),
       st.floats(1, 100))
def test_inverse_log_undoes_log(image, c):
    back = inverse_log_transform(log_transform(image, c=c, levels=256 * 64), c=c, levels=256 * 64)
    assert np.allclose(back, image, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("dtype", [np.uint8, np.int32, np.float32, np.float64])
def test_log_dtype_grid(dtype):
    out = log_transform(np.array([[0, 3, 255]]).astype(dtype))
    assert out.dtype == (dtype if np.dtype(dtype).kind == "f" else np.float64)
    assert np.allclose(out, 255 / np.log(256) * np.log1p([[0, 3, 255]]), rtol=1e-6)


def test_stretch_matches_rescale_intensity_rounded_half_up():
    image = np.random.default_rng(5).integers(60, 140, (64, 64)).astype(np.uint8)
    ours = stretch_contrast(image)
    theirs = exposure.rescale_intensity(image.astype(np.float64), out_range=(0.0, 255.0))
    assert ours.dtype == np.uint8 and ours.min() == 0 and ours.max() == 255
    assert np.array_equal(ours, np.floor(theirs + 0.5).astype(np.uint8))


def test_stretch_explicit_range_clips_and_ties_round_up():
    image = np.array([[0, 10, 15, 20, 99]])
    # (15 - 10) / 10 * 1 = 0.5 -> 1 (half up); 0 and 99 saturate.
    assert stretch_contrast(image, in_range=(10, 20), levels=2).tolist() == [[0, 0, 1, 1, 1]]


def test_stretch_constant_image_keeps_its_values_like_skimage():
    image = np.full((3, 3), 77, np.uint8)
    assert np.array_equal(stretch_contrast(image), exposure.rescale_intensity(image))
    assert stretch_contrast(np.full((2, 2), 900), levels=256).tolist() == [[255, 255], [255, 255]]


def test_blend_oracle_add_weighted_and_endpoints():
    rng = np.random.default_rng(6)
    f0, f1 = rng.random((32, 32)), rng.random((32, 32))
    for alpha in (0.0, 0.3, 1.0):
        ours = blend(f0, f1, alpha=alpha)
        assert np.allclose(ours, cv2.addWeighted(f0, 1 - alpha, f1, alpha, 0), rtol=1e-12, atol=1e-15)
    assert np.array_equal(blend(f0, f1, alpha=0.0), f0) and np.array_equal(blend(f0, f1, alpha=1.0), f1)


@pytest.mark.parametrize("d0, d1, want", [(np.uint8, np.uint8, np.float64), (np.float32, np.float32, np.float32),
                                          (np.float32, np.float64, np.float64), (np.uint8, np.float32, np.float64)])
def test_blend_dtype_grid(d0, d1, want):
    out = blend(np.zeros((2, 2), d0), np.ones((2, 2), d1), alpha=0.5)
    assert out.dtype == want and (out == 0.5).all()


@pytest.mark.parametrize("kwargs, name", [({"alpha": 1.5}, "alpha"), ({"alpha": -0.1}, "alpha")])
def test_blend_bad_alpha(kwargs, name):
    with pytest.raises(ValueError, match=name):
        blend(np.zeros((2, 2)), np.zeros((2, 2)), **kwargs)
    with pytest.raises(ValueError, match="shape"):
        blend(np.zeros((2, 2)), np.zeros((2, 3)), alpha=0.5)


def test_gamma_float_matches_skimage_adjust_gamma():
    # skimage's gamma is the exponent itself: the notes' f ** (1 / 2.2) is adjust_gamma(f, 1 / 2.2).
    image = np.random.default_rng(7).random((32, 32))
    assert np.allclose(gamma_correct(image), exposure.adjust_gamma(image, 1 / 2.2), rtol=1e-12, atol=0)


def test_gamma_integer_rounds_half_up_and_keeps_dtype():
    image = np.arange(256, dtype=np.uint8)[None, :]
    ours = gamma_correct(image)
    exact = 255 * (np.arange(256) / 255) ** (1 / 2.2)
    assert ours.dtype == np.uint8 and np.array_equal(ours[0], np.floor(exact + 0.5))
    # skimage truncates instead of rounding: never above ours, at most one level below.
    theirs = exposure.adjust_gamma(image, 1 / 2.2)
    assert ((ours.astype(int) - theirs) >= 0).all() and ((ours.astype(int) - theirs) <= 1).all()
    assert gamma_correct(np.array([[0, 7]]), gamma=1.0, levels=8).tolist() == [[0, 7]]


@given(st.floats(0.2, 5))
def test_gamma_inverse_pair_on_floats(gamma):
    image = np.linspace(0, 1, 11)[None, :]
    assert np.allclose(gamma_correct(gamma_correct(image, gamma=gamma), gamma=1 / gamma), image,
                       rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("image, kwargs, error, name", [
    (np.array([[0.0, 1.5]]), {}, ValueError, "image"),
    (np.array([[0, 9]]), {"levels": 8}, ValueError, "image"),
    (np.array([[0, 1]]), {"gamma": 0}, ValueError, "gamma"),
    (np.array([[0, 1]]), {"levels": 70000}, ValueError, "levels"),
])
def test_gamma_bad_input(image, kwargs, error, name):
    with pytest.raises(error, match=name):
        gamma_correct(image, **kwargs)


# ---------------------------------------------------------------------------
# Histograms and the four image types (section 3.2.2)
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("photo", [data.camera(), data.moon()], ids=["camera", "moon"])
def test_histogram_matches_opencv_and_skimage(photo):
    counts = gray_histogram(photo)
    assert counts.dtype == np.int64 and counts.sum() == photo.size
    assert np.array_equal(counts, cv2.calcHist([photo], [0], None, [256], [0, 256]).ravel().astype(int))
    theirs, centres = exposure.histogram(photo, source_range="dtype")
    assert np.array_equal(counts, theirs) and centres.tolist() == list(range(256))
    p = gray_histogram(photo, normalize=True)
    assert p.dtype == np.float64 and np.isclose(p.sum(), 1, rtol=0, atol=1e-12)


@given(st.integers(2, 40).flatmap(lambda L: st.tuples(st.just(L), arrays(
    np.uint16, st.tuples(st.integers(1, 9), st.integers(1, 9)), elements=st.integers(0, L - 1)))))
def test_histogram_property_counts_each_level(case):
    levels, image = case
    counts = gray_histogram(image, levels=levels)
    assert counts.tolist() == [int((image == k).sum()) for k in range(levels)]


def _band(low, high, shape=(64, 64), seed=0):
    return np.random.default_rng(seed).integers(low, high, shape, endpoint=True)


@pytest.mark.parametrize("image, kind", [
    (_band(0, 60), "dark"),
    (_band(200, 255), "light"),
    (_band(100, 150), "low contrast"),
    (_band(0, 255), "high contrast"),
    (data.camera(), "high contrast"),
    (data.moon(), "low contrast"),
])
def test_classify_the_four_basic_types(image, kind):
    assert classify_histogram(image) == kind


def test_classify_thresholds_are_strict():
    # L = 4: mean exactly (L-1)/3 = 1 is not dark; exactly 2 is not light.
    assert classify_histogram(np.array([[1]]), levels=4) == "low contrast"
    assert classify_histogram(np.array([[2]]), levels=4) == "low contrast"
    assert classify_histogram(np.array([[0]]), levels=4) == "dark"
    # Two levels 0 and 1 of L = 2, half each: mean 0.5, spread 0.5 -> high contrast.
    assert classify_histogram(np.array([[0, 1]]), levels=2) == "high contrast"


# ---------------------------------------------------------------------------
# Cost of local and global operations (sections 3.2.4-3.2.5)
# ---------------------------------------------------------------------------

def _counted_mean_filter(shape, p):
    """A naive p x p filter on zeros that counts its multiply-adds one by one."""
    rows, cols = shape
    count = 0
    for _ in range(rows):
        for _ in range(cols):
            for _ in range(p * p):
                count += 1
    return count


@pytest.mark.parametrize("shape, p", [((3, 4), 1), ((5, 7), 3), ((4, 4), 5), ((2, 9), 4)])
def test_neighbourhood_cost_counts_every_multiply_add(shape, p):
    assert neighbourhood_cost(shape, size=p) == _counted_mean_filter(shape, p) == shape[0] * shape[1] * p * p


def test_global_cost_is_the_size_of_the_dft_matrix():
    rows, cols = 3, 5
    # The 2-D DFT as one matrix acting on the flattened image: (MN) x (MN) products.
    u = np.arange(rows)
    v = np.arange(cols)
    matrix = np.kron(np.exp(-2j * np.pi * np.outer(u, u) / rows), np.exp(-2j * np.pi * np.outer(v, v) / cols))
    image = np.random.default_rng(8).random((rows, cols))
    assert np.allclose(matrix @ image.ravel(), np.fft.fft2(image).ravel(), rtol=1e-12, atol=1e-12)
    assert global_cost((rows, cols)) == matrix.size == (rows * cols) ** 2


@pytest.mark.parametrize("args, kwargs, error", [
    (((3,),), {"size": 3}, TypeError), (((3, 0),), {"size": 3}, ValueError),
    (((3, 3),), {"size": 0}, ValueError), (((3, 3),), {"size": 2.0}, ValueError),
])
def test_cost_bad_input(args, kwargs, error):
    with pytest.raises(error, match="shape|size"):
        neighbourhood_cost(*args, **kwargs)
