"""solutions.intensity: the notes' worked example, input checks, properties, oracles."""
import cv2
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import data, exposure

from solutions.intensity import equalization_table, equalize_histogram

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
