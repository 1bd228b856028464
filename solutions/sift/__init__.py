"""SIFT (chapter 3, section 3.14): blobs and scale, the DoG detector, the descriptor, matching, panoramas.

One module per step; everything public is re-exported here, so
``solutions.sift.detect_and_describe`` and ``solutions.sift.match_descriptors``
are the entry points the book and the exercises name. "DoG" in this package is
the **difference of Gaussians**, never the derivative of Gaussian of section 3.9.1.
"""
from .blobs import (DISC_SCALE_RATIO, characteristic_scale, disc_centre_response, disc_characteristic_scale,
                    normalized_log, normalized_log_stack)
from .scale_space import (difference_of_gaussians, dog_log_gap, gaussian_scale_space, n_octaves_for,
                          octave_from_seed, scale_space_sigmas)
from .detector import keypoint_mask, local_extrema, refine_extrema

__all__ = ["DISC_SCALE_RATIO", "characteristic_scale", "disc_centre_response", "disc_characteristic_scale",
           "normalized_log", "normalized_log_stack", "difference_of_gaussians", "dog_log_gap",
           "gaussian_scale_space", "n_octaves_for", "octave_from_seed", "scale_space_sigmas",
           "keypoint_mask", "local_extrema", "refine_extrema"]
from .descriptor import orientation_histogram, principal_orientations, sift_descriptor
from .pipeline import detect_and_describe
from .matching import descriptor_distances, match_descriptors
from .homography import apply_homography, fit_homography, ransac_homography, stitch, warp_image

__all__ += ["orientation_histogram", "principal_orientations", "sift_descriptor", "detect_and_describe",
            "descriptor_distances", "match_descriptors", "apply_homography", "fit_homography",
            "ransac_homography", "stitch", "warp_image"]
