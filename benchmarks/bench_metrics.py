"""PSNR (2.17) against skimage.metrics.peak_signal_noise_ratio (goal: ≤ 1×)."""
import numpy as np
from skimage import data, metrics

from solutions.metrics import psnr

from .harness import Row


def rows(size):
    # The camera photograph tiled to size x size (uint8), and a noisy copy of it; the same pair in [0, 1] floats.
    camera = data.camera()
    image = np.tile(camera, (size // camera.shape[0] + 1, size // camera.shape[1] + 1))[:size, :size]
    noisy = np.clip(image + np.random.default_rng(0).normal(0, 8, image.shape), 0, 255).astype(np.uint8)
    image_f, noisy_f = image / 255.0, noisy / 255.0
    return [
        Row("psnr (uint8)", lambda: psnr(image, noisy), lambda: metrics.peak_signal_noise_ratio(image, noisy),
            "skimage.metrics.peak_signal_noise_ratio", 1.0),
        Row("psnr (float64)", lambda: psnr(image_f, noisy_f),
            lambda: metrics.peak_signal_noise_ratio(image_f, noisy_f), "skimage.metrics.peak_signal_noise_ratio", 1.0),
    ]
