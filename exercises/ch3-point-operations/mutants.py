"""Deliberately wrong solutions: single edits of the inlined references.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
Every exercise's hidden cases are fed inputs, never another exercise's
results. Each inlined reference carries its own copy of the helpers it needs,
nested inside it, and a mutant edits the one function named by its third
field (the reference or one of those helpers), so an edit of a shared helper
such as ``round_half_up`` or ``_nearest_levels`` reaches only its own cell.
quantize keeps a notebook of its own, apart from stretch_contrast, which
calls it: the two exercises are graded apart.
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # quantize
    Mutant("quantize-round-half-even", "quantize", "_nearest_levels", "round_half_up(scaled)", "np.round(scaled)",
           passes_visible=False, note="the visible L = 3 ties 0.5 and 1.5 show it"),
    Mutant("quantize-no-clip", "quantize", "_nearest_levels", "np.clip(values.astype(np.float64), low, high)",
           "values.astype(np.float64)", passes_visible=True,
           note="values outside the range wrap around instead of saturating"),
    Mutant("quantize-scale-by-L", "quantize", "_nearest_levels", "* (levels - 1)", "* levels",
           passes_visible=False, note="L instead of L - 1"),
    # adjust_gain_bias
    Mutant("gain-bias-round-half-even", "gain-bias", "_gain_bias_kernel", "round_half_up(result)",
           "np.round(result)", passes_visible=False, note="the visible 2.5 goes to 2"),
    Mutant("gain-bias-clip-fixed-255", "gain-bias", "_gain_bias_kernel", "np.clip(result, low, high)",
           "np.clip(result, low, 255)", passes_visible=True, note="ignores out_range's upper end"),
    Mutant("gain-bias-bias-times-gain", "gain-bias", "_gain_bias_kernel", "gain * image + bias",
           "gain * (image + bias)", passes_visible=False, note="applies the bias before the gain"),
    # invert_contrast
    Mutant("invert-minus-i-min", "invert", "invert_contrast", "negative += image.dtype.type(low)",
           "negative -= image.dtype.type(low)", passes_visible=True, note="only visible when i_min != 0"),
    # log_transform
    Mutant("log-ignores-c", "log-transform", "log_transform", 'if c is None else check_positive(c, "c")',
           'if True else check_positive(c, "c")', passes_visible=True, note="always the default c"),
    Mutant("log-c-from-L-minus-1", "log-transform", "_full_range_log_constant", "(levels - 1) / np.log(levels)",
           "(levels - 1) / np.log(levels - 1)", passes_visible=False, note="log(L - 1) instead of log(1 + r_max)"),
    Mutant("log-float-dtype-lost", "log-transform", "_on_levels",
           "return curve(image).astype(image.dtype, copy=False)", "return curve(image)", passes_visible=False,
           note="float32 images come back as float64 (the visible float32 example shows it)"),
    # stretch_contrast
    Mutant("stretch-round-half-even", "stretch", "_nearest_levels", "round_half_up(scaled)", "np.round(scaled)",
           passes_visible=False, note="the visible tie 2.5 goes to 2"),
    Mutant("stretch-constant-forgotten", "stretch", "stretch_contrast", "if low == high:", "if low > high:",
           passes_visible=True,
           note="no case for a constant image: quantize gets an empty range and raises ValueError"),
    Mutant("stretch-zero-based", "stretch", "stretch_contrast", "low, high = float(image.min()), float(image.max())",
           "low, high = 0.0, float(image.max())", passes_visible=False, note="stretches from 0, not r_min"),
    # blend
    Mutant("blend-weights-swapped", "blend", "blend", "(1 - alpha) * image0 + alpha * image1",
           "alpha * image0 + (1 - alpha) * image1", passes_visible=True, note="symmetric at alpha = 0.5"),
    # gamma_correct
    Mutant("gamma-round-half-even", "gamma", "gamma_correct",
           "round_half_up(top * (np.arange(levels) / top) ** (1 / gamma))",
           "np.round(top * (np.arange(levels) / top) ** (1 / gamma))",
           passes_visible=False, note="the visible ties 0.5 and 4.5 show it"),
    Mutant("gamma-float-exponent-gamma", "gamma", "gamma_correct", "image.dtype.type(1 / gamma)",
           "image.dtype.type(gamma)", passes_visible=True, note="float images raised to gamma, not 1 / gamma"),
    Mutant("gamma-int-exponent-gamma", "gamma", "gamma_correct", "(np.arange(levels) / top) ** (1 / gamma)",
           "(np.arange(levels) / top) ** gamma", passes_visible=False, note="darkens instead of correcting"),
    # gray_histogram
    Mutant("histogram-normalise-by-L", "histogram", "gray_histogram", "counts / image.size", "counts / levels",
           passes_visible=True, note="the visible check shows counts only"),
    Mutant("histogram-reversed", "histogram", "gray_histogram", "if normalize else counts",
           "if normalize else counts[::-1]", passes_visible=False, note="levels listed from L-1 down to 0"),
    # classify_histogram (the thresholds are constants nested in the inlined function itself)
    Mutant("classify-variance-not-spread", "classify", "classify_histogram", "np.sqrt(np.sum((r - mean) ** 2 * p))",
           "np.sum((r - mean) ** 2 * p)", passes_visible=True, note="variance in level^2 is never 'narrow'"),
    Mutant("classify-threshold-flat-histogram", "classify", "classify_histogram", "1 / (4 * np.sqrt(3))",
           "1 / (2 * np.sqrt(3))", passes_visible=False,
           note="the spread of a flat full-range histogram as the low-contrast threshold (the visible "
                "L = 4 example, spread 0.24, shows it)"),
    Mutant("classify-dark-inclusive", "classify", "classify_histogram", "if mean < _DARK_BELOW * top:",
           "if mean <= _DARK_BELOW * top:", passes_visible=False,
           note="the visible mean exactly at (L-1)/3 shows it"),
]

# --- issue 8: inverse_log_transform -----------------------------------------------
MUTANTS += [
    Mutant("inv-log-ignores-c", "inverse-log", "inverse_log_transform", 'if c is None else check_positive(c, "c")',
           'if True else check_positive(c, "c")', passes_visible=True, note="always the default c"),
    Mutant("inv-log-no-minus-one", "inverse-log", "inverse_log_transform", "np.expm1(s / c)", "np.exp(s / c)",
           passes_visible=False, note="exp(s / c) without the - 1: 0 maps to 1"),
    Mutant("inv-log-c-from-L-minus-1", "inverse-log", "_full_range_log_constant", "(levels - 1) / np.log(levels)",
           "(levels - 1) / np.log(levels - 1)", passes_visible=False, note="log(L - 1) instead of log(1 + r_max)"),
]
