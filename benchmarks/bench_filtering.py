"""Correlation and convolution against scipy.ndimage (goal: ≤ 3×)."""
import numpy as np
from scipy import ndimage

from solutions.filtering import convolve, correlate

from .harness import Row


def rows(size):
    rng = np.random.default_rng(0)
    image = rng.random((size, size))
    result = []
    for k in (3, 5, 9):
        kernel = rng.normal(size=(k, k))
        result.append(Row(f"correlate {k}x{k}", lambda kernel=kernel: correlate(image, kernel),
                          lambda kernel=kernel: ndimage.correlate(image, kernel, mode="constant"),
                          "scipy.ndimage.correlate", 3.0))
        result.append(Row(f"convolve {k}x{k}", lambda kernel=kernel: convolve(image, kernel),
                          lambda kernel=kernel: ndimage.convolve(image, kernel, mode="constant"),
                          "scipy.ndimage.convolve", 3.0))
    return result
