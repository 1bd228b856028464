"""Point operations and histograms against scikit-image (goal: ≤ 1.0×)."""
import numpy as np
from skimage import exposure, util

from solutions.intensity import (equalize_histogram, gamma_correct, gray_histogram, invert_contrast,
                                 log_transform, stretch_contrast)

from .harness import Row


def rows(size):
    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, size=(size, size), dtype=np.uint8)
    narrow = rng.integers(60, 181, size=(size, size), dtype=np.uint8)
    return [
        Row("equalize_histogram", lambda: equalize_histogram(image, levels=256),
            lambda: exposure.equalize_hist(image, nbins=256), "skimage.exposure.equalize_hist", 1.0),
        Row("gamma_correct (uint8, γ = 2.2)", lambda: gamma_correct(image, gamma=2.2),
            lambda: exposure.adjust_gamma(image, 1 / 2.2), "skimage.exposure.adjust_gamma", 1.0),
        Row("log_transform (uint8)", lambda: log_transform(image),
            lambda: exposure.adjust_log(image), "skimage.exposure.adjust_log", 1.0),
        Row("stretch_contrast (uint8, own range)", lambda: stretch_contrast(narrow),
            lambda: exposure.rescale_intensity(narrow), "skimage.exposure.rescale_intensity", 1.0),
        Row("gray_histogram (uint8)", lambda: gray_histogram(image),
            lambda: exposure.histogram(image, source_range="dtype"), "skimage.exposure.histogram", 1.0),
        Row("invert_contrast (uint8)", lambda: invert_contrast(image),
            lambda: util.invert(image), "skimage.util.invert", 1.0),
    ]
