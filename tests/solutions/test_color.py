"""solutions.color: the notes' mixing rules, CMY/CMYK, HSI both ways, chromaticity; skimage as oracle.

Tolerances. Everything is computed in float64 from closed forms, so closed-form
comparisons use ``atol=1e-12``. The HSI round trip goes through arccos, whose
derivative blows up at +-1 (hues near a primary), so it is compared to 1e-9.
``skimage.color.rgb2xyz`` applies the same sRGB decoding and the same matrix
(to six decimals), hence 1e-12 as well.
"""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import color as skcolor

from solutions.color import (cmy_to_cmyk, cmy_to_rgb, cmyk_to_cmy, hsi_to_rgb, mix_additive, mix_subtractive,
                             rgb_to_cmy, rgb_to_hsi, rgb_to_xyz, trichromatic_coefficients)

R, G, B = [1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]
C, M, Y = [1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]     # as CMY amounts
fractions = arrays(np.float64, st.tuples(st.integers(1, 6), st.just(3)), elements=st.floats(0, 1))


# --- the notes' statements ------------------------------------------------------------

def test_additive_mixing_as_the_notes_list_it():
    assert mix_additive([R, G]).tolist() == [1, 1, 0]          # yellow
    assert mix_additive([G, B]).tolist() == [0, 1, 1]          # cyan
    assert mix_additive([B, R]).tolist() == [1, 0, 1]          # magenta
    assert mix_additive([R, G, B]).tolist() == [1, 1, 1]       # white
    assert mix_additive([[0.0, 0, 0]]).tolist() == [0, 0, 0]   # it starts with black


def test_subtractive_mixing_as_the_notes_list_it():
    assert mix_subtractive([C, M]).tolist() == [0, 0, 1]       # blue
    assert mix_subtractive([M, Y]).tolist() == [1, 0, 0]       # red
    assert mix_subtractive([Y, C]).tolist() == [0, 1, 0]       # green
    assert mix_subtractive([C, M, Y]).tolist() == [0, 0, 0]    # black, in theory
    assert mix_subtractive([[0.0, 0, 0]]).tolist() == [1, 1, 1]  # it starts with white paper
    # Real inks absorb only ~90 %: the three together leave a dark grey-brown, not black.
    assert np.all(mix_subtractive([[0.9, 0.1, 0.05], [0.1, 0.85, 0.1], [0.05, 0.15, 0.8]]) > 0.005)


def test_secondaries_of_one_model_are_primaries_of_the_other():
    for light, ink in [(mix_additive([G, B]), C), (mix_additive([B, R]), M), (mix_additive([R, G]), Y)]:
        assert rgb_to_cmy(light).tolist() == ink      # cyan light needs exactly the cyan ink


def test_cmy_is_one_minus_rgb_and_back():
    assert rgb_to_cmy([0.2, 0.5, 1.0]).tolist() == pytest.approx([0.8, 0.5, 0.0])
    assert rgb_to_cmy(np.array([255, 0, 51], dtype=np.uint8)).tolist() == pytest.approx([0.0, 1.0, 0.8])
    assert cmy_to_rgb(rgb_to_cmy([0.25, 0.5, 0.75])).tolist() == [0.25, 0.5, 0.75]


def test_cmyk_takes_the_common_grey_as_black():
    assert cmy_to_cmyk([0.5, 0.75, 0.5]).tolist() == [0.0, 0.5, 0.0, 0.5]
    assert cmy_to_cmyk([1.0, 1.0, 1.0]).tolist() == [0.0, 0.0, 0.0, 1.0]   # pure black: K only
    assert cmy_to_cmyk([0.0, 0.0, 0.0]).tolist() == [0.0, 0.0, 0.0, 0.0]   # white paper
    assert cmy_to_cmyk([0.6, 0.6, 0.6]).tolist() == pytest.approx([0, 0, 0, 0.6])  # any grey: K only


@settings(deadline=None, max_examples=30)
@given(fractions)
def test_cmyk_round_trip_and_one_ink_is_always_zero(cmy):
    cmyk = cmy_to_cmyk(cmy)
    assert np.allclose(cmyk_to_cmy(cmyk), cmy, atol=1e-12)
    assert np.all(cmyk[:, :3].min(axis=1) <= 1e-12)
    assert np.all((cmyk >= -1e-12) & (cmyk <= 1 + 1e-12))


# --- HSI ---------------------------------------------------------------------------------

def test_hsi_of_primaries_secondaries_and_greys():
    hsi = rgb_to_hsi([R, [1.0, 1, 0], G, [0, 1.0, 1], B, [1.0, 0, 1]])
    assert np.allclose(hsi[:, 0], [0, 60, 120, 180, 240, 300], atol=1e-9)
    assert np.allclose(hsi[:, 1], 1.0)
    assert np.allclose(hsi[:, 2], [1 / 3, 2 / 3, 1 / 3, 2 / 3, 1 / 3, 2 / 3])
    greys = rgb_to_hsi([[0.0, 0, 0], [0.5, 0.5, 0.5], [1.0, 1, 1]])
    assert greys.tolist() == [[0, 0, 0], [0, 0, 0.5], [0, 0, 1]]


def test_hue_is_the_angle_in_the_opponent_plane():
    # An independent form of the hue: atan2(sqrt(3) (G - B), 2R - G - B).
    rgb = np.random.default_rng(1).uniform(0, 1, (500, 3))
    r, g, b = rgb.T
    angle = np.degrees(np.arctan2(np.sqrt(3) * (g - b), 2 * r - g - b)) % 360
    assert np.allclose(rgb_to_hsi(rgb)[:, 0], angle, atol=1e-8)


def test_hue_agrees_with_skimage_hsv_in_its_sector():
    # skimage has no HSI; its HSV hue is the hexagonal version of the same angle: equal at the six
    # primaries and secondaries, in the same 60-degree sector everywhere, and at most ~4 degrees apart.
    rgb = np.random.default_rng(2).uniform(0, 1, (1000, 3))
    ours = rgb_to_hsi(rgb)[:, 0]
    theirs = skcolor.rgb2hsv(rgb[np.newaxis])[0, :, 0] * 360
    assert np.array_equal(np.floor(ours / 60), np.floor(theirs / 60))
    gap = np.abs((ours - theirs + 180) % 360 - 180)
    assert gap.max() < 4.5
    assert np.allclose(rgb_to_hsi(np.eye(3))[:, 0], skcolor.rgb2hsv(np.eye(3)[np.newaxis])[0, :, 0] * 360)


@settings(deadline=None, max_examples=30)
@given(fractions)
def test_hsi_round_trip(rgb):
    assert np.allclose(hsi_to_rgb(rgb_to_hsi(rgb)), rgb, atol=1e-9)


def test_saturation_measures_the_white_mixed_in():
    pure = rgb_to_hsi([0.8, 0.0, 0.0])
    washed = rgb_to_hsi([0.8, 0.4, 0.4])      # red plus white light
    assert pure[1] == 1.0 and washed[1] == pytest.approx(0.25) and washed[0] == pytest.approx(0.0)


def test_hsi_to_rgb_sectors():
    assert np.allclose(hsi_to_rgb([[0.0, 1.0, 1 / 3], [120.0, 1.0, 1 / 3], [240.0, 1.0, 1 / 3], [360.0, 1, 1 / 3]]),
                       [R, G, B, R], atol=1e-12)
    assert np.allclose(hsi_to_rgb([[60.0, 1.0, 2 / 3]]), [[1, 1, 0]], atol=1e-12)


# --- chromaticity ---------------------------------------------------------------------------

def test_trichromatic_coefficients_sum_to_one():
    assert trichromatic_coefficients([2.0, 1.0, 1.0]).tolist() == [0.5, 0.25, 0.25]
    xyz = np.random.default_rng(3).uniform(0, 5, (20, 3))
    assert np.allclose(trichromatic_coefficients(xyz).sum(axis=-1), 1.0)      # (2.14)
    assert trichromatic_coefficients([0, 0, 0]).tolist() == pytest.approx([1 / 3] * 3)
    # Chromaticity ignores brightness: scaling the light keeps x, y, z.
    assert np.allclose(trichromatic_coefficients(xyz * 7), trichromatic_coefficients(xyz))


def test_rgb_to_xyz_matches_skimage_and_white_point():
    rgb = np.random.default_rng(4).uniform(0, 1, (4, 5, 3))
    assert np.allclose(rgb_to_xyz(rgb), skcolor.rgb2xyz(rgb), atol=1e-12)
    white = trichromatic_coefficients(rgb_to_xyz([1.0, 1.0, 1.0]))
    assert white[:2] == pytest.approx([0.3127, 0.3290], abs=1e-4)              # D65
    red = trichromatic_coefficients(rgb_to_xyz([1.0, 0.0, 0.0]))
    assert red[:2] == pytest.approx([0.64, 0.33], abs=1e-3)                    # the sRGB red primary


# --- dtypes and errors ---------------------------------------------------------------------

@pytest.mark.parametrize("dtype, expected", [(np.uint8, np.float64), (np.uint16, np.float64),
                                             (np.float32, np.float32), (np.float64, np.float64)])
def test_dtype_grid(dtype, expected):
    top = np.iinfo(dtype).max if np.dtype(dtype).kind in "iu" else 1.0
    rgb = (np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 1.0]]) * top).astype(dtype)
    for function in (rgb_to_cmy, rgb_to_hsi, rgb_to_xyz, cmy_to_rgb, cmy_to_cmyk, trichromatic_coefficients):
        assert function(rgb).dtype == expected, function.__name__
    assert mix_additive(rgb).dtype == expected and mix_subtractive(rgb).dtype == expected
    assert np.allclose(rgb_to_hsi(rgb)[:, 0], [0, 180], atol=1e-4)
    assert np.allclose(rgb_to_cmy(rgb), [[0, 1, 1], [1, 0, 0]])


@pytest.mark.parametrize("dtype", [np.int8, np.int16, np.int32, np.int64, np.uint32, np.uint64])
def test_ambiguous_integers_are_refused(dtype):
    # A list of Python ints is int64: read as fractions of 2**63 - 1 it would be all but zero.
    rgb = np.array([[100, 0, 0]], dtype=dtype)
    for function in (rgb_to_cmy, rgb_to_hsi, rgb_to_xyz, cmy_to_rgb, cmy_to_cmyk, mix_additive, mix_subtractive):
        with pytest.raises(TypeError, match=r"(rgb|cmy|lights|inks) must be .*uint8"):
            function(rgb)
    with pytest.raises(TypeError, match="cmyk"):
        cmyk_to_cmy(np.array([0, 0, 0, 100], dtype=dtype))
    with pytest.raises(TypeError, match="int64"):
        rgb_to_hsi([[255, 0, 0]])
    assert trichromatic_coefficients(rgb).dtype == np.float64     # tristimulus values are not fractions


def test_errors_name_the_argument():
    with pytest.raises(ValueError, match="rgb"):
        rgb_to_hsi([0.5, 1.5, 0.0])
    with pytest.raises(ValueError, match="3 channels"):
        rgb_to_cmy(np.zeros((2, 4)))
    with pytest.raises(ValueError, match="saturation"):
        hsi_to_rgb([10.0, 2.0, 0.5])
    with pytest.raises(ValueError, match="tristimulus"):
        trichromatic_coefficients([-1.0, 1.0, 1.0])
    with pytest.raises(TypeError, match="lights"):
        mix_additive([["a", "b", "c"]])
    with pytest.raises(ValueError, match="cmyk"):
        cmyk_to_cmy([0.5, 0.5, 0.5])
