"""Sections 2.4-2.6 of the book: structure, numbering, the numbers stated, and the library claims.

The pages are executed by the book build (tests/book/test_book.py); here their
sources are read, and every number and library behaviour the text states is
recomputed.
"""
import math
import re
import sys

import cv2
import numpy as np
import pytest
from skimage.measure import block_reduce

from autograder.paths import REPO
from solutions import sampling, sensor

CH2 = REPO / "book" / "ch2"
PAGES = {name: (CH2 / f"{name}.md").read_text() for name in ("acquisition", "digital-camera", "sampling-aliasing")}
EXERCISES = REPO / "exercises" / "ch2-sensing"


def test_titles_and_headings_carry_the_notes_numbers():
    expected = {
        "acquisition": ("# 2.4 Image Sensing and Acquisition",
                        ["2.4.1 Image Acquisition Using a Single Sensing Element",
                         "2.4.2 Image Acquisition Using Sensor Strips", "2.4.3 Image Acquisition Using Sensor Arrays"]),
        "digital-camera": ("# 2.5 The Digital Camera",
                           ["2.5.1 The Image Sensing Pipeline", "2.5.2 Sensor Technology: CCD vs. CMOS",
                            "2.5.3 Key Factors Affecting Image Quality"]),
        "sampling-aliasing": ("# 2.6 Sampling and Aliasing",
                              ["2.6.1 Basic Concepts in Sampling and Quantization", "2.6.2 What is Aliasing?",
                               "2.6.3 Aliasing in Real Images: Moiré Patterns"]),
    }
    for name, (title, headings) in expected.items():
        text = PAGES[name]
        assert next(line for line in text.splitlines() if line.startswith("# ")) == title
        for heading in headings:
            assert f"\n## {heading}\n" in text, heading


def test_every_captioned_figure_is_regenerated_with_its_number():
    captions = {name: re.findall(r'caption: "Figure (2\.\d+): ', text) for name, text in PAGES.items()}
    assert captions == {"acquisition": ["2.14", "2.15", "2.16", "2.17"], "digital-camera": ["2.18", "2.19"],
                        "sampling-aliasing": ["2.20", "2.21", "2.22", "2.23"]}
    for name, numbers in captions.items():
        for number in numbers:
            assert f"name: fig-{number.replace('.', '-')}" in PAGES[name]


def test_pages_link_the_assignment_and_carry_no_extraction_remarks():
    for name, text in PAGES.items():
        assert "../../course/release/ch2-sensing.zip" in text, name
        lower = text.lower()
        for phrase in ("extraction", "were lost", "was lost", "lost in", "lost the", "the notes lost"):
            assert phrase not in lower, (name, phrase)
    review = (CH2 / "review.md").read_text()
    assert review.count("ch2-sensing.zip") >= 2 and "`sampling.ipynb`" in review and "`camera.ipynb`" in review
    assert (EXERCISES / "assignment.json").is_file()


def test_toc_places_the_pages_after_lenses():
    toc = (REPO / "_toc.yml").read_text()
    order = [toc.index(f"book/ch2/{name}\n") for name in ("lenses", "acquisition", "digital-camera",
                                                           "sampling-aliasing")]
    assert order == sorted(order)


# --- the numbers the text states -----------------------------------------------------------

def test_quantiser_numbers_of_2_6_1():
    text = PAGES["sampling-aliasing"]
    assert "a step of $1/255$" in text and "$1/510 \\approx 0.002$" in text
    assert 1 / 510 == pytest.approx(0.002, abs=5e-5)
    # Each extra bit halves the step (for large L, (L - 1) doubles roughly).
    ramp = np.linspace(0, 1, 1001)
    error8 = np.abs(sampling.digitize_scan_line(ramp, samples=1001, bits=8) / 255 - ramp).max()
    assert error8 <= 1 / 510 + 1e-12


def test_alias_numbers_of_2_6_2():
    assert sampling.alias_frequency(9.0, 10.0) == 1.0            # Figure 2.22
    assert [sampling.alias_frequency(f, 10.0) for f in (2.0, 4.9, 5.0, 7.5, 10.0, 12.0, 23.0)] == pytest.approx(
        [2.0, 4.9, 5.0, 2.5, 0.0, 2.0, 3.0])
    # ... and "with the phase reversed": cos(2 pi (fs - f) n / fs + p) = cos(2 pi f n / fs - p).
    n = np.arange(10)
    assert np.allclose(np.cos(2 * np.pi * 9 * n / 10 + 0.6), np.cos(2 * np.pi * 1 * n / 10 - 0.6))
    # The table's grating: 0.4 cycles/px kept every 2nd pixel aliases to 0.1 cycles per original pixel.
    assert sampling.alias_frequency(0.4, 0.5) == pytest.approx(0.1)


def test_gamma_and_acquisition_numbers():
    text = PAGES["digital-camera"]
    assert "$(128/255)^{2.2} \\approx 0.22$" in text and (128 / 255) ** 2.2 == pytest.approx(0.22, abs=0.005)
    acquisition = PAGES["acquisition"]
    assert "needs 100\ns for 2000 lines" in acquisition and 2000 / 20 == 100
    assert "needs 4 s for\nthe same lines" in acquisition and 2000 * 2e-3 == 4
    assert "4000 × 4000" in acquisition


def test_rolling_shutter_and_shutter_speed_captions():
    text = PAGES["digital-camera"]
    line_time = (1 / 150) / 300
    assert f"{line_time * 1e6:.1f} µs" == "22.2 µs" and "22.2 µs" in text
    assert f"{2000 * line_time:.3f}" == "0.044" and "0.044 pixels per row" in text
    skew = sensor.rolling_shutter_skew(velocity=2000.0, line_time=line_time, rows=300)
    assert f"{skew:.1f}" == "13.3" and "13.3 pixels between the first and the last row" in text
    assert [f"{600 * t:.1f}" for t in (1 / 1000, 1 / 250, 1 / 30)] == ["0.6", "2.4", "20.0"]
    assert "0.6 px at 1/1000 s, 2.4 px at 1/250 s and 20 px at 1/30 s" in text


def test_the_chip_size_table_claims():
    text = PAGES["digital-camera"]
    pitch = {name: width / px * 1000 for name, width, px in [("full", 36.0, 6000), ("phone", 7.0, 4080)]}
    light = (pitch["phone"] / pitch["full"]) ** 2
    assert pitch["phone"] / pitch["full"] < 1 / 3 and round(1 / light) == 12
    snr = {k: sensor.sensor_snr(600.0 * p ** 2, exposure=1 / 100, fill_factor=0.9, read_noise=2.5)
           for k, p in pitch.items()}
    assert snr["phone"] / snr["full"] == pytest.approx(0.25, abs=0.02)
    assert "about a\ntwelfth of the light and have about a quarter of the SNR" in text.replace("  ", " ") or \
        "twelfth of the light and have about a quarter of the SNR" in text


def test_snr_claims_of_2_5_3():
    # SNR <= sqrt(S); gain helps only against post-gain noise; the ISO trade at constant G t loses SNR.
    assert sensor.sensor_snr(20000.0, exposure=0.01, read_noise=3, adc_noise=12) < math.sqrt(200)
    base = sensor.sensor_snr(20000.0, exposure=1 / 50, gain=1.0, read_noise=3, adc_noise=12)
    pushed = [sensor.sensor_snr(20000.0, exposure=(1 / 50) / g, gain=g, read_noise=3, adc_noise=12)
              for g in 2.0 ** np.arange(1, 7)]
    assert all(b < a for a, b in zip([base] + pushed, pushed))
    # Halving the pitch quarters the electrons and halves the shot-limited SNR.
    assert sensor.sensor_snr(4e4 / 4, exposure=1.0) == pytest.approx(sensor.sensor_snr(4e4, exposure=1.0) / 2)


# --- library claims ----------------------------------------------------------------------------

def test_opencv_bayer_names_as_the_page_runs_them():
    patch = np.zeros((6, 6), np.uint8)
    patch[0::2, 0::2], patch[0::2, 1::2], patch[1::2, 0::2], patch[1::2, 1::2] = 200, 120, 120, 40
    assert cv2.cvtColor(patch, cv2.COLOR_BayerBG2RGB)[2, 2].tolist() == [200, 120, 40]
    assert cv2.cvtColor(patch, cv2.COLOR_BayerRG2RGB)[2, 2].tolist() == [40, 120, 200]
    assert cv2.COLOR_BayerRGGB2RGB == cv2.COLOR_BayerBG2RGB
    # "Inside a 1-pixel border ... the bilinear result, to its rounding": also on a real picture.
    rgb = (np.random.default_rng(0).random((10, 12, 3)) * 255).astype(np.uint8)
    mosaic = sensor.bayer_mosaic(rgb)
    ours = sensor.demosaic_bilinear(mosaic)
    theirs = cv2.cvtColor(mosaic, cv2.COLOR_BayerBG2RGB).astype(float)
    assert np.abs(ours - theirs)[1:-1, 1:-1].max() <= 0.5 and np.abs(ours - theirs).max() > 1


def test_skimage_block_reduce_is_the_integration_shown():
    light = np.arange(16.0).reshape(4, 4)
    assert np.array_equal(block_reduce(light, (2, 2), np.sum), sensor.integrate_pixels(light, 2))


def test_the_gaussian_table_measured_equals_the_sampled_kernel():
    x = np.arange(250)
    grating = np.tile(0.5 + 0.5 * np.cos(2 * np.pi * 0.4 * x), (50, 1))
    from scipy import ndimage
    for sigma in (0.5, 1.0, 1.5, 2.0):
        taps = np.arange(-int(4 * sigma + 0.5), int(4 * sigma + 0.5) + 1)
        kernel = np.exp(-taps ** 2 / (2 * sigma ** 2))
        kernel /= kernel.sum()
        predicted = 0.125 * (kernel * np.cos(2 * np.pi * 0.4 * taps)).sum() ** 2
        measured = sampling.aliased_energy(ndimage.gaussian_filter(grating, sigma, mode="wrap"), 2)
        assert measured == pytest.approx(predicted, rel=1e-6, abs=1e-16)
    assert sampling.aliased_energy(grating, 2) == pytest.approx(0.125, rel=1e-9)


# --- graded instances are not shown ------------------------------------------------------------

def test_graded_instances_differ_from_the_ones_shown():
    sys.path.insert(0, str(EXERCISES))
    try:
        import cases
    finally:
        sys.path.remove(str(EXERCISES))
    shown = "\n".join(PAGES.values()) + (CH2 / "review.md").read_text()
    answers = {**cases.acquisition_answers(), **cases.camera_answers(), **cases.shutter_answers(),
               **cases.quantiser_answers(), **cases.aliasing_answers(), **cases.moire_energy_answers()}
    for name, value in answers.items():
        for text in {f"{value:g}", f"{value:.2f}", f"{value:.3f}", f"{value:.4f}"}:
            if len(text.strip("0.")) >= 3:          # skip numbers too short to be an instance (e.g. "2")
                assert not re.search(r"(?<![\d.])" + re.escape(text) + r"(?!\d)", shown), (name, text)
    # The data of the numeric questions are not the pages' examples.
    for data in ("52 000", "1/125", "23.5 mm", "2400 rows", "1/90", "0.29", "0.0004", "26 times"):
        assert not re.search(r"(?<![\d.])" + re.escape(data), shown), data
    # The Moire question's grating is not one of Figure 2.23's (0.31 and 0.36 cycles per pixel, kept every 3rd).
    assert cases.ALIAS["grating"] not in (0.31, 0.36)
