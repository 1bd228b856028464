"""SIFT keypoints and descriptors against skimage.feature.SIFT (goal: ≤ 1×; skimage's SIFT is itself Python).

Both run with skimage's defaults (upsampling 2, 3 scales per octave) on the camera
photograph, cropped about its centre. The image is at least 64 × 64 even in the
--smoke size, so that skimage finds a feature (it raises on an image without any).
"""
import numpy as np
from skimage import data
from skimage.feature import SIFT

from solutions.sift import detect_and_describe

from .harness import Row


def _skimage(image, upsampling):
    sift = SIFT(upsampling=upsampling)
    sift.detect_and_extract(image)
    return sift.descriptors


def rows(size):
    size = max(size, 64)
    camera = data.camera()
    tiled = np.tile(camera, (size // camera.shape[0] + 2, size // camera.shape[1] + 2))
    start = max(0, (camera.shape[0] - size) // 2)      # the centre of the photograph (the corners are sky)
    image = tiled[start:start + size, start:start + size]
    return [Row(f"detect_and_describe (uint8, upsampling {u})",
                lambda u=u: detect_and_describe(image, upsampling=u), lambda u=u: _skimage(image, u),
                "skimage.feature.SIFT.detect_and_extract", 1.0) for u in (2, 1)]
