"""Image processing operations on gray levels (chapter 3, section 3.2): one import for all.

The code lives in three modules, split as ``skimage.exposure`` is split by
topic; this module re-exports them, so that every dotted path
``solutions.intensity.<name>`` (solution cells, the book, tests, benchmarks)
keeps working:

* :mod:`solutions.point_ops`: point operations of section 3.2.1, gain and
  bias (3.5), contrast reversal (3.6), log and inverse log (3.7), contrast
  stretching (3.8)-(3.9), linear blending (3.10) and gamma correction;
* :mod:`solutions.histogram`: histograms and the four basic image types
  (section 3.2.2), histogram equalisation (section 3.2.3);
* :mod:`solutions.costs`: the cost of local and global operations
  (sections 3.2.4-3.2.5).

Rounding is half up, ``floor(x + 0.5)``, everywhere
(:func:`solutions._rounding.round_half_up`).
"""
from .costs import global_cost, neighbourhood_cost
from .histogram import (EqualizationTable, classify_histogram, equalization_table, equalize_histogram,
                        gray_histogram)
from .point_ops import (_full_range_log_constant, adjust_gain_bias, blend, gamma_correct,
                        inverse_log_transform, invert_contrast, log_transform, stretch_contrast)

__all__ = [
    "EqualizationTable", "adjust_gain_bias", "blend", "classify_histogram", "equalization_table",
    "equalize_histogram", "gamma_correct", "global_cost", "gray_histogram", "inverse_log_transform",
    "invert_contrast", "log_transform", "neighbourhood_cost", "stretch_contrast",
]
