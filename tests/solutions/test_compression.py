"""solutions.compression: YCbCr vs OpenCV, the DCT vs scipy.fft, IJG tables, and the round trip vs libjpeg.

Tolerances.
* ``cv2.cvtColor(RGB2YCrCb)`` on uint8 works in fixed point and rounds: our unrounded values, rounded
  half up, are at most 1 level away. On float32 it uses 0.564 and 0.713 for the chroma factors
  (ours 0.5 / 0.886 and 0.5 / 0.701) and offsets chroma by 0.5 whatever the scale: at most 0.06 levels
  apart after subtracting 127.5.
* ``scipy.fft.dctn(norm='ortho')`` is the same orthonormal DCT-II: agreement to 1e-9 on values of a few
  hundred (float64 rounding of two matrix products).
* libjpeg (``cv2.imencode``) uses the same IJG tables and scaling; its integer DCTs differ from the
  exact one by a fraction of a level, so on a gray photograph the PSNR of the two decodings agree to
  0.05 dB. In colour its decoder upsamples the chroma smoothly where we repeat it: within 1 dB.
"""
import cv2
import numpy as np
import pytest
import scipy.fft
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from skimage import data

from solutions.compression import (CHROMINANCE_TABLE, LUMINANCE_TABLE, dct2, dct_matrix, dequantize_coefficients,
                                   energy_compaction, idct2, jpeg_round_trip, quality_table,
                                   quantize_coefficients, rgb_to_ycbcr, subsample_420, to_blocks, upsample_420,
                                   ycbcr_to_rgb, zigzag_indices)
from solutions.metrics import psnr


# --- YCbCr -------------------------------------------------------------------------------

def test_ycbcr_of_white_black_and_the_primaries():
    out = rgb_to_ycbcr(np.array([[255, 255, 255], [0, 0, 0], [255, 0, 0], [0, 0, 255]], dtype=np.uint8))
    assert out.dtype == np.float64
    assert np.allclose(out[0], [255, 128, 128], atol=1e-9) and np.allclose(out[1], [0, 128, 128])
    assert np.allclose(out[2], [76.245, 84.97232, 255.5], atol=1e-4)
    assert np.allclose(out[3], [29.07, 255.5, 107.26544], atol=1e-4)


def test_ycbcr_matches_opencv_uint8_with_its_channel_order():
    rgb = np.random.default_rng(0).integers(0, 256, (16, 16, 3)).astype(np.uint8)
    theirs = cv2.cvtColor(rgb, cv2.COLOR_RGB2YCrCb)[..., [0, 2, 1]]    # OpenCV stores Y, Cr, Cb
    assert np.abs(np.floor(rgb_to_ycbcr(rgb) + 0.5) - theirs).max() <= 1


def test_opencv_float_offsets_chroma_by_one_half():
    rgb = np.random.default_rng(1).uniform(0, 255, (8, 8, 3)).astype(np.float32)
    theirs = cv2.cvtColor(rgb, cv2.COLOR_RGB2YCrCb)[..., [0, 2, 1]].astype(np.float64)
    ours = rgb_to_ycbcr(rgb.astype(np.float64))
    assert np.allclose(theirs[..., 0], ours[..., 0], atol=1e-3)
    assert np.allclose(theirs[..., 1:], ours[..., 1:] - 127.5, atol=0.06)


@settings(deadline=None, max_examples=30)
@given(arrays(np.float64, (5, 3), elements=st.floats(0, 255)))
def test_ycbcr_round_trip(rgb):
    assert np.allclose(ycbcr_to_rgb(rgb_to_ycbcr(rgb)), rgb, atol=1e-9)


# --- 4:2:0 --------------------------------------------------------------------------------

def test_subsampling_averages_2x2_and_repeats_the_odd_edge():
    assert subsample_420([[0, 2, 4], [2, 4, 6], [8, 8, 8]]).tolist() == [[2.0, 5.0], [8.0, 8.0]]
    chroma = np.random.default_rng(2).uniform(0, 255, (7, 10))
    small = subsample_420(chroma)
    assert small.shape == (4, 5)
    assert small[0, 0] == pytest.approx(chroma[:2, :2].mean())
    back = upsample_420(small, chroma.shape)
    assert back.shape == chroma.shape and back[6, 9] == small[3, 4]


def test_420_keeps_half_the_samples():
    # Y at full size, Cb and Cr at a quarter each: 1 + 1/4 + 1/4 = 1.5 samples per pixel instead of 3.
    rows, cols = 480, 640
    stored = rows * cols + 2 * subsample_420(np.zeros((rows, cols))).size
    assert stored / (3 * rows * cols) == 0.5


# --- the DCT ------------------------------------------------------------------------------

def test_dct_matrix_is_orthonormal_and_its_first_row_is_flat():
    matrix = dct_matrix(8)
    assert np.allclose(matrix @ matrix.T, np.eye(8), atol=1e-12)
    assert np.allclose(matrix[0], 1 / np.sqrt(8))


@settings(deadline=None, max_examples=30)
@given(arrays(np.float64, st.tuples(st.integers(1, 3), st.just(8), st.just(8)), elements=st.floats(-128, 127)))
def test_dct_matches_scipy_dctn_ortho_and_inverts(blocks):
    assert np.allclose(dct2(blocks), scipy.fft.dctn(blocks, type=2, norm="ortho", axes=(-2, -1)), atol=1e-9)
    assert np.allclose(idct2(dct2(blocks)), blocks, atol=1e-9)
    assert np.allclose(idct2(blocks), scipy.fft.idctn(blocks, type=2, norm="ortho", axes=(-2, -1)), atol=1e-9)


def test_dct_of_a_flat_block_is_dc_only_and_energy_is_kept():
    coefficients = dct2(np.full((8, 8), 10.0))
    assert coefficients[0, 0] == pytest.approx(80.0) and np.allclose(coefficients.ravel()[1:], 0, atol=1e-12)
    block = np.random.default_rng(3).uniform(-128, 127, (8, 8))
    assert np.sum(dct2(block) ** 2) == pytest.approx(np.sum(block ** 2))      # Parseval


def test_zigzag_order():
    rows, cols = zigzag_indices(8)
    assert list(zip(rows[:10].tolist(), cols[:10].tolist())) == [(0, 0), (0, 1), (1, 0), (2, 0), (1, 1), (0, 2),
                                                                 (0, 3), (1, 2), (2, 1), (3, 0)]
    assert (rows[-1], cols[-1]) == (7, 7) and len(set(zip(rows.tolist(), cols.tolist()))) == 64


def test_energy_compaction_on_a_photograph():
    camera = data.camera().astype(np.float64) - 128
    coefficients = dct2(to_blocks(camera, 8))
    assert energy_compaction(coefficients, 64) == pytest.approx(1.0)
    # A few low-frequency coefficients carry almost all the energy; the raw pixels do not.
    assert energy_compaction(coefficients, 6) > 0.95
    assert energy_compaction(to_blocks(camera, 8), 6) < 6 / 64 * 1.5


# --- quantisation -----------------------------------------------------------------------

def test_quality_tables_follow_ijg():
    assert np.array_equal(quality_table(50), LUMINANCE_TABLE)
    assert np.array_equal(quality_table(50, table="chrominance"), CHROMINANCE_TABLE)
    assert np.all(quality_table(100) == 1)
    assert quality_table(75)[0].tolist() == [8, 6, 5, 8, 12, 20, 26, 31]
    assert quality_table(10)[0, 0] == 80 and quality_table(1).max() == 255
    assert quality_table(25)[0, 0] == 32        # scale 200: twice the standard table


def test_quality_tables_match_what_opencv_writes():
    # The DQT segment of a baseline JPEG holds the 64 entries in zig-zag order.
    rows, cols = zigzag_indices(8)
    for quality in (5, 30, 50, 80, 97):
        _, buffer = cv2.imencode(".jpg", np.zeros((8, 8), np.uint8), [cv2.IMWRITE_JPEG_QUALITY, quality])
        raw = buffer.tobytes()
        start = raw.index(b"\xff\xdb") + 5
        assert list(raw[start:start + 64]) == quality_table(quality)[rows, cols].tolist(), quality


def test_quantisation_rounds_half_up_and_round_trips_on_multiples():
    table = np.full((8, 8), 10)
    coefficients = np.zeros((8, 8))
    coefficients[0, :4] = [25.0, -25.0, 14.9, -15.1]
    assert quantize_coefficients(coefficients, table)[0, :4].tolist() == [3, -2, 1, -2]
    levels = np.arange(64).reshape(8, 8) - 30
    assert np.array_equal(quantize_coefficients(dequantize_coefficients(levels, LUMINANCE_TABLE),
                                                 LUMINANCE_TABLE), levels)


# --- the round trip ------------------------------------------------------------------------

@pytest.mark.parametrize("quality", [10, 50, 90])
def test_gray_round_trip_matches_libjpeg(quality):
    camera = data.camera()[::2, ::2]
    _, buffer = cv2.imencode(".jpg", camera, [cv2.IMWRITE_JPEG_QUALITY, quality])
    theirs = cv2.imdecode(buffer, cv2.IMREAD_GRAYSCALE)
    ours, nonzero = jpeg_round_trip(camera, quality=quality)
    assert ours.dtype == np.uint8 and ours.shape == camera.shape
    assert abs(psnr(camera, ours) - psnr(camera, theirs)) < 0.05
    assert nonzero < camera.size


def test_colour_round_trip_is_close_to_libjpeg_and_quality_helps():
    rgb = data.astronaut()[::4, ::4]
    _, buffer = cv2.imencode(".jpg", rgb[..., ::-1], [cv2.IMWRITE_JPEG_QUALITY, 50])
    theirs = cv2.imdecode(buffer, cv2.IMREAD_COLOR)[..., ::-1]
    ours, _ = jpeg_round_trip(rgb, quality=50)
    assert abs(psnr(rgb, ours) - psnr(rgb, theirs)) < 1.0
    scores = [psnr(rgb, jpeg_round_trip(rgb, quality=q)[0]) for q in (10, 50, 95)]
    counts = [jpeg_round_trip(rgb, quality=q)[1] for q in (10, 50, 95)]
    assert scores == sorted(scores) and counts == sorted(counts)
    full, _ = jpeg_round_trip(rgb, quality=50, subsampling=False)
    assert psnr(rgb, full) > psnr(rgb, ours)


def test_flat_and_odd_sized_images():
    flat = np.full((9, 13), 77, dtype=np.uint8)
    decoded, nonzero = jpeg_round_trip(flat, quality=30)
    assert np.array_equal(decoded, flat) and nonzero == 4          # one DC per block, 2 x 2 blocks
    colour = np.zeros((5, 7, 3), dtype=np.uint8) + np.array([200, 30, 90], dtype=np.uint8)
    out, _ = jpeg_round_trip(colour, quality=90)
    assert out.shape == colour.shape and np.abs(out.astype(int) - colour).max() <= 2


# --- dtypes and errors -----------------------------------------------------------------

@pytest.mark.parametrize("dtype, expected", [(np.uint8, np.float64), (np.int16, np.float64),
                                             (np.float32, np.float32), (np.float64, np.float64)])
def test_dtype_grid(dtype, expected):
    rgb = np.array([[[10, 20, 30], [40, 50, 60]]]).astype(dtype)
    assert rgb_to_ycbcr(rgb).dtype == expected and ycbcr_to_rgb(rgb).dtype == expected
    block = np.arange(64).reshape(8, 8).astype(dtype)
    assert dct2(block).dtype == expected and idct2(block).dtype == expected
    assert subsample_420(block).dtype == expected
    assert quantize_coefficients(block, LUMINANCE_TABLE).dtype == np.int64


def test_errors_name_the_argument():
    with pytest.raises(ValueError, match="quality"):
        quality_table(0)
    with pytest.raises(ValueError, match="quality"):
        quality_table(101)
    with pytest.raises(TypeError, match="quality"):
        quality_table(50.0)
    with pytest.raises(ValueError, match="blocks"):
        dct2(np.zeros((8, 4)))
    with pytest.raises(TypeError, match="image"):
        jpeg_round_trip(np.zeros((8, 8)))
    with pytest.raises(ValueError, match="rgb"):
        rgb_to_ycbcr(np.zeros((4, 4)))
    with pytest.raises(ValueError, match="shape"):
        upsample_420(np.zeros((2, 2)), (5, 4))
    with pytest.raises(ValueError, match="count"):
        energy_compaction(np.zeros((8, 8)), 65)
