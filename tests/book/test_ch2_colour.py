"""Sections 2.7-2.8 of the book: structure, numbering, the numbers stated, and the library claims.

The pages themselves are executed by the book build (tests/book/test_book.py);
here their sources are read, and every number and library behaviour the text
states is recomputed.
"""
import math
import re

import cv2
import numpy as np
import pytest
from skimage import color, data, metrics

from autograder.paths import REPO
from solutions.color import cmy_to_cmyk, hsi_to_rgb, rgb_to_cmy, rgb_to_hsi, rgb_to_xyz, trichromatic_coefficients
from solutions.compression import jpeg_round_trip, quality_table, subsample_420
from solutions.metrics import mse, psnr, rmse

COLOUR = REPO / "book" / "ch2" / "colour.md"
COMPRESSION = REPO / "book" / "ch2" / "compression.md"
REVIEW = REPO / "book" / "ch2" / "review.md"
ZIP = "../../course/release/ch2-colour-compression.zip"


def source(path):
    return path.read_text()


def test_titles_and_headings_carry_the_notes_numbers():
    colour, compression = source(COLOUR), source(COMPRESSION)
    assert colour.splitlines()[next(i for i, l in enumerate(colour.splitlines()) if l.startswith("# "))] == "# 2.7 Color"
    assert "\n## 2.7.1 Additive and Subtractive Color Models\n" in colour
    assert "\n# 2.8 Compression\n" in compression
    assert "\n## 2.8.1 Measuring Compression Quality\n" in compression


def test_equations_are_tagged_once_with_targets():
    colour, compression = source(COLOUR), source(COMPRESSION)
    for number in ("2.10", "2.11", "2.12", "2.13", "2.14"):
        assert colour.count(f"\\tag{{{number}}}") == 1 and f"(eq-{number.replace('.', '-')})=" in colour
    for number in ("2.15", "2.16", "2.17"):
        assert compression.count(f"\\tag{{{number}}}") == 1 and f"(eq-{number.replace('.', '-')})=" in compression
    assert colour.count("\\tag{") == 5 and compression.count("\\tag{") == 3
    # (2.10) is CMY = 1 - RGB; the CMYK and HSI formulas are unnumbered.
    cmy = colour[colour.index("(eq-2-10)="):colour.index("\\tag{2.10}")]
    assert "C \\\\ M \\\\ Y" in cmy and "R \\\\ G \\\\ B" in cmy


def test_every_captioned_figure_is_regenerated_with_its_number():
    captions = re.findall(r'caption: "Figure (2\.\d+): ', source(COLOUR))
    assert captions == ["2.24", "2.25", "2.26"]
    for number in captions:
        assert f"name: fig-{number.replace('.', '-')}" in source(COLOUR)
    assert not re.findall(r'caption: "Figure', source(COMPRESSION))     # the notes caption none in 2.8


def test_pages_link_the_assignment_and_carry_no_extraction_remarks():
    for path in (COLOUR, COMPRESSION, REVIEW):
        text = source(path)
        assert ZIP in text, path.name
        for phrase in ("extraction", "were lost", "was lost", "lost in", "figure ??", "reconstruct"):
            assert phrase not in text.lower(), (path.name, phrase)
    review = source(REVIEW)
    section = review[review.index("## Colour and compression"):]
    assert len(re.findall(r"^\d+\. \*\*", section, flags=re.M)) == 2
    assert "colour_models.ipynb" in section and "quality.ipynb" in section


def test_solutions_only_in_hidden_cells():
    for path in (COLOUR, COMPRESSION):
        cells = re.split(r"```\{code-cell\}", source(path))[1:]
        for cell in cells:
            head = cell[:cell.index("\n---", 1) + 4] if cell.startswith(" ipython3\n---") else cell[:40]
            if "solutions" in cell:
                assert "remove-input" in head or "remove-cell" in head, cell[:200]


# --- the numbers the text states --------------------------------------------------------

def test_numbers_of_the_colour_page():
    text = source(COLOUR)
    # Pure cyan light needs cyan ink only.
    assert "RGB (0, 1, 1), needs the ink (1, 0, 0)" in text
    assert rgb_to_cmy([0.0, 1.0, 1.0]).tolist() == [1.0, 0.0, 0.0]
    # The brownish red of the CMYK table loses its cyan entirely.
    cmyk = cmy_to_cmyk(rgb_to_cmy([0.45, 0.2, 0.1]))
    assert cmyk[0] == 0.0 and "Cyan drops out entirely" in text
    # D65 white at (0.3127, 0.3290).
    white = trichromatic_coefficients(rgb_to_xyz([1.0, 1.0, 1.0]))
    assert "(x, y) = (0.3127, 0.3290)" in text and white[:2] == pytest.approx([0.3127, 0.3290], abs=5e-5)
    # Only the primaries reach full saturation at intensity 1/3.
    assert rgb_to_hsi([1.0, 0.0, 0.0]).tolist() == pytest.approx([0.0, 1.0, 1 / 3])
    assert rgb_to_hsi([0.5, 0.5, 0.0])[1] == pytest.approx(1.0) and rgb_to_hsi([0.5, 0.5, 0.0])[2] == pytest.approx(1 / 3)
    assert "yellow on\nthe rim is (0.5, 0.5, 0)" in text and "would need R = 1.5" in text
    assert hsi_to_rgb([[60.0, 1.0, 1 / 3]]) == pytest.approx(np.array([[0.5, 0.5, 0.0]]))
    assert hsi_to_rgb([[0.0, 1.0, 0.5]])[0, 0] == pytest.approx(1.5)
    # The whole disc of Figure 2.26 lies in the cube at I = 1/3.
    hues, sats = np.meshgrid(np.linspace(0, 359, 200), np.linspace(0, 1, 50))
    disc = hsi_to_rgb(np.stack([hues, sats, np.full_like(hues, 1 / 3)], axis=-1))
    assert disc.min() > -1e-9 and disc.max() < 1 + 1e-9


def test_hsv_claims_of_the_colour_page():
    text = source(COLOUR)
    assert "never more than about 1.1° apart" in text and "max(R, G, B)" in text
    rgb = np.random.default_rng(9).uniform(0, 1, (2000, 3))
    t = np.linspace(0, 1, 2001)
    rgb = np.concatenate([rgb, np.stack([np.ones_like(t), t, 0 * t], axis=-1)])   # the cube's edge red-yellow
    hsv = color.rgb2hsv(rgb[np.newaxis])[0]
    assert np.allclose(hsv[:, 2], rgb.max(axis=1))
    hsi_hue = rgb_to_hsi(rgb)[:, 0]
    gap = np.abs((hsi_hue - hsv[:, 0] * 360 + 180) % 360 - 180)
    assert 1.05 < gap.max() < 1.15
    assert np.array_equal(hsi_hue // 60, np.floor(hsv[:, 0] * 6 + 1e-9).clip(max=5))   # the same 60° sector


def test_astronaut_saturation_as_stated():
    assert "about 0.7, against under 0.3 for\nthe beige backdrop and the face" in source(COLOUR)
    saturation = color.rgb2hsv(data.astronaut())[..., 1]
    assert saturation[350:450, 50:150].mean() == pytest.approx(0.7, abs=0.05)       # the suit
    assert saturation[20:80, 120:220].mean() < 0.3 and saturation[100:160, 170:230].mean() < 0.3


def test_skimage_rgb2xyz_undoes_the_gamma():
    assert "first undoes the sRGB gamma curve" in source(COLOUR)
    mid = np.array([[[0.5, 0.5, 0.5]]])
    assert color.rgb2xyz(mid)[0, 0, 1] == pytest.approx(((0.5 + 0.055) / 1.055) ** 2.4, rel=1e-4)


@pytest.fixture(scope="module")
def astronaut_files():
    photo = data.astronaut()
    bgr = cv2.cvtColor(photo, cv2.COLOR_RGB2BGR)
    sizes = {q: cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, q])[1] for q in (75, 90, 95, 100)}
    png = cv2.imencode(".png", bgr, [cv2.IMWRITE_PNG_COMPRESSION, 9])[1]
    return photo, sizes, png


def test_file_size_claims(astronaut_files):
    photo, jpegs, png = astronaut_files
    text = source(COMPRESSION)
    assert "still needs well over half of\nthe raw size" in text
    assert 0.55 < png.size / photo.nbytes < 1
    assert np.array_equal(cv2.cvtColor(cv2.imdecode(png, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB), photo)
    assert "at quality 75 needs only a few\npercent of it" in text
    assert jpegs[75].size / photo.nbytes < 0.1
    assert "more than doubles" in text and jpegs[100].size > 2 * jpegs[90].size
    assert "quality 100 stays well under the PNG" in text and jpegs[100].size < 0.6 * png.size
    assert "Even at quality 100 the PSNR stays finite" in text
    back = cv2.cvtColor(cv2.imdecode(jpegs[100], cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    assert math.isfinite(psnr(photo, back)) and psnr(photo, back) > 40


def test_opencv_channel_order_and_float_offset_as_stated():
    text = source(COMPRESSION)
    assert "**Y, Cr, Cb**" in text and "centres the chroma on 0.5" in text
    white_red = np.array([[[255, 0, 0]]], dtype=np.uint8)
    y, cr, cb = cv2.cvtColor(white_red, cv2.COLOR_RGB2YCrCb)[0, 0]
    assert (y, cr, cb) == (76, 255, 85)
    grey = cv2.cvtColor(np.full((1, 1, 3), 0.3, np.float32), cv2.COLOR_RGB2YCrCb)[0, 0]
    assert grey[1] == pytest.approx(0.5) and grey[2] == pytest.approx(0.5)


def test_420_halves_the_numbers():
    assert "1.5 numbers per pixel instead\nof 3" in source(COMPRESSION)
    assert (512 * 512 + 2 * subsample_420(np.zeros((512, 512))).size) / (3 * 512 * 512) == 0.5


def test_quality_table_statements():
    text = source(COMPRESSION)
    assert "so quality 100 is a table of ones" in text and np.all(quality_table(100) == 1)
    assert "5000/q percent" in text and "200 − 2q percent" in text


def test_energy_and_round_trip_statements():
    text = source(COMPRESSION)
    assert "carry nearly all of the energy" in text
    camera = data.camera().astype(np.float64) - 128
    from scipy import fft
    blocks = fft.dctn(camera.reshape(64, 8, 64, 8).swapaxes(1, 2), axes=(-2, -1), norm="ortho")
    energy = blocks ** 2
    assert energy[..., 0, 0].sum() / energy.sum() > 0.9
    photo = data.astronaut()[::2, ::2]
    scores = [psnr(photo, jpeg_round_trip(photo, quality=q)[0]) for q in (5, 30, 90)]
    assert scores == sorted(scores)


def test_worked_psnr_example_and_decibel_facts():
    text = source(COMPRESSION)
    original = np.array([[52, 60, 61], [70, 66, 255]], dtype=np.uint8)
    decoded = np.array([[50, 61, 61], [74, 63, 250]], dtype=np.uint8)
    assert "original = np.array([[52, 60, 61], [70, 66, 255]], dtype=np.uint8)" in text
    assert "60 − 61 would wrap around to 255" in text and (np.array([60], np.uint8) - np.array([61], np.uint8))[0] == 255
    assert mse(original, decoded) == pytest.approx(55 / 6)
    assert rmse(original, decoded) == pytest.approx(math.sqrt(55 / 6))
    assert psnr(original, decoded) == pytest.approx(10 * math.log10(255 ** 2 * 6 / 55))
    assert "20 log₁₀ 2 ≈ 6.02 dB" in text and 20 * math.log10(2) == pytest.approx(6.02, abs=5e-3)


def test_skimage_data_range_claims():
    text = source(COMPRESSION)
    assert "or 2 if the image has\nnegative values" in text and "refuses float images with\nvalues beyond it" in text
    gray = data.camera() / 255.0
    noisy = np.clip(gray + np.random.default_rng(1).normal(0, 0.02, gray.shape), 0, 1)
    assert "shifted down by 0.5, with exactly\nthe same errors" in text
    gap = metrics.peak_signal_noise_ratio(gray - 0.5, noisy - 0.5) - metrics.peak_signal_noise_ratio(gray, noisy)
    assert gap == pytest.approx(20 * math.log10(2), abs=1e-9)
    with pytest.raises(ValueError):
        metrics.peak_signal_noise_ratio(gray * 2, noisy)
    assert metrics.peak_signal_noise_ratio(np.array([0, 255], np.uint16), np.array([1, 255], np.uint16)) == \
        pytest.approx(10 * math.log10(65535 ** 2 / 0.5))
