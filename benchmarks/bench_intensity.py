"""Point operations and histograms against scikit-image (goal: ≤ 1.0×)."""
import numpy as np
from skimage import exposure

from solutions.intensity import equalize_histogram

from .harness import Row


def rows(size):
    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, size=(size, size), dtype=np.uint8)
    return [
        Row("equalize_histogram", lambda: equalize_histogram(image, levels=256),
            lambda: exposure.equalize_hist(image, nbins=256), "skimage.exposure.equalize_hist", 1.0),
    ]
