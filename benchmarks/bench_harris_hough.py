"""Harris against skimage.feature.corner_harris (goal: ≤ 1×) and the line Hough transform
against skimage.transform.hough_line (goal: ≤ 2×)."""
import numpy as np
from skimage import data, feature, transform

from solutions.corners import harris_response
from solutions.hough import hough_lines

from .harness import Row


def rows(size):
    # The camera photograph, cropped (or tiled) to size x size: uint8, as in the Canny rows.
    camera = data.camera()
    image = np.tile(camera, (size // camera.shape[0] + 1, size // camera.shape[1] + 1))[:size, :size]
    # Its Canny edges (about 3 % of the pixels at 512 x 512) are the Hough transform's input.
    edges = feature.canny(image, sigma=2.0)
    return [
        Row("harris_response (uint8, σ = 1, k = 0.05)", lambda: harris_response(image, sigma=1.0, k=0.05),
            lambda: feature.corner_harris(image, method="k", k=0.05, sigma=1.0), "skimage.feature.corner_harris",
            1.0),
        Row("hough_lines (Canny edges, 180 angles)", lambda: hough_lines(edges),
            lambda: transform.hough_line(edges), "skimage.transform.hough_line", 2.0),
    ]
