"""Deliberately wrong solutions: single edits of the inlined references.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
Every exercise's hidden cases are fed inputs, never another exercise's
results. A mutant edits code that no later solution cell of the same notebook
defines again (the inlined closures of one notebook share helpers, and the
last definition wins): that is why quantize has a notebook of its own, apart
from stretch_contrast, which calls it.
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # quantize
    Mutant("quantize-round-half-even", "quantize", "np.floor(scaled + 0.5)", "np.round(scaled)",
           passes_visible=True, note="no tie in the visible example; the hidden ties catch it"),
    Mutant("quantize-no-clip", "quantize", "np.clip(values.astype(np.float64), low, high)",
           "values.astype(np.float64)", passes_visible=True,
           note="values outside the range wrap around instead of saturating"),
    Mutant("quantize-scale-by-L", "quantize", "* (levels - 1)", "* levels", passes_visible=False,
           note="L instead of L - 1"),
    # adjust_gain_bias
    Mutant("gain-bias-round-half-even", "gain-bias", "np.floor(values + 0.5)", "np.round(values)",
           passes_visible=True, note="0.5 * 5 = 2.5 goes to 2"),
    Mutant("gain-bias-clip-fixed-255", "gain-bias", "np.clip(result, low, high)", "np.clip(result, low, 255)",
           passes_visible=True, note="ignores out_range's upper end"),
    Mutant("gain-bias-bias-times-gain", "gain-bias", "gain * image + bias", "gain * (image + bias)",
           passes_visible=False, note="applies the bias before the gain"),
    # invert_contrast
    Mutant("invert-minus-i-min", "invert", "negative += image.dtype.type(low)",
           "negative -= image.dtype.type(low)", passes_visible=True, note="only visible when i_min != 0"),
    # log_transform
    Mutant("log-ignores-c", "log-transform", 'if c is None else _check_scale(c, "c")',
           'if True else _check_scale(c, "c")', passes_visible=True, note="always the default c"),
    Mutant("log-c-from-L-minus-1", "log-transform", "(levels - 1) / np.log(levels)",
           "(levels - 1) / np.log(levels - 1)", passes_visible=False, note="log(L - 1) instead of log(1 + r_max)"),
    Mutant("log-float-dtype-lost", "log-transform", "return curve(image).astype(image.dtype, copy=False)",
           "return curve(image)", passes_visible=True, note="float32 images come back as float64"),
    # stretch_contrast
    Mutant("stretch-round-half-even", "stretch", "np.floor(scaled + 0.5)", "np.round(scaled)",
           passes_visible=True, note="the tie 2.5 goes to 2"),
    Mutant("stretch-zero-based", "stretch", "low, high = float(image.min()), float(image.max())",
           "low, high = 0.0, float(image.max())", passes_visible=False, note="stretches from 0, not r_min"),
    # blend
    Mutant("blend-weights-swapped", "blend", "(1 - alpha) * image0 + alpha * image1",
           "alpha * image0 + (1 - alpha) * image1", passes_visible=True, note="symmetric at alpha = 0.5"),
    # gamma_correct
    Mutant("gamma-round-half-even", "gamma", "np.floor(top * (np.arange(levels) / top) ** (1 / gamma) + 0.5)",
           "np.round(top * (np.arange(levels) / top) ** (1 / gamma))",
           passes_visible=True, note="only the hidden tie 2 * (1/2)**2 = 0.5 shows it"),
    Mutant("gamma-float-exponent-gamma", "gamma", "image.dtype.type(1 / gamma)", "image.dtype.type(gamma)",
           passes_visible=True, note="float images raised to gamma, not 1 / gamma"),
    Mutant("gamma-int-exponent-gamma", "gamma", "(np.arange(levels) / top) ** (1 / gamma) + 0.5",
           "(np.arange(levels) / top) ** gamma + 0.5", passes_visible=False, note="darkens instead of correcting"),
    # gray_histogram
    Mutant("histogram-normalise-by-L", "histogram", "counts / image.size", "counts / levels",
           passes_visible=True, note="the visible check shows counts only"),
    Mutant("histogram-reversed", "histogram", "if normalize else counts", "if normalize else counts[::-1]",
           passes_visible=False, note="levels listed from L-1 down to 0"),
    # classify_histogram
    Mutant("classify-variance-not-spread", "classify", "np.sqrt(np.sum((r - mean) ** 2 * p))",
           "np.sum((r - mean) ** 2 * p)", passes_visible=True, note="variance in level^2 is never 'narrow'"),
    Mutant("classify-threshold-flat-histogram", "classify", "1 / (4 * np.sqrt(3))", "1 / (2 * np.sqrt(3))",
           passes_visible=True, note="the spread of a flat full-range histogram as the low-contrast threshold"),
    Mutant("classify-dark-inclusive", "classify", "if mean < _DARK_BELOW * top:", "if mean <= _DARK_BELOW * top:",
           passes_visible=True, note="only a mean exactly at (L-1)/3 shows it"),
]
