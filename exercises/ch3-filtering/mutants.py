"""Deliberately wrong solutions: single edits of the inlined references of section 3.3.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).

The inlined references of one notebook share module-level helpers
(``_filter``, ``_pad_widths``, ...), and a later solution cell redefines them.
So each notebook holds at most one cell whose closure contains ``_filter``
and is mutated there, except ``kernels``, where ``gaussian_blur`` comes first:
its mutants edit ``gaussian_kernel``/``gaussian_blur``, which the later
``compose_kernels`` cell does not redefine, and the ``_filter`` that cell
redefines is the one ``compose_kernels``' mutants edit.
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # correlate
    Mutant("corr-even-origin", "correlate",
           "widths.append((k // 2, k - 1 - k // 2))", "widths.append(((k - 1) // 2, k // 2))",
           passes_visible=True,
           note="origin at (k - 1) // 2: the same for odd kernels, one tap off for even ones"),
    Mutant("corr-flipped-kernel", "correlate",
           "return _filter(image, kernel, shape, rotate=False)",
           "return _filter(image, kernel, shape, rotate=True)", passes_visible=False,
           note="rotates the kernel: computes convolution instead"),
    Mutant("corr-full-pad-width", "correlate",
           "widths.append((k - 1, k - 1))", "widths.append((k // 2, k // 2))", passes_visible=False,
           note="pads only k // 2 for the full shape: too short"),
    Mutant("corr-int-dtype-kept", "correlate",
           'image.dtype if image.dtype.kind == "f" else np.float64', "image.dtype", passes_visible=False,
           note="keeps an integer image's dtype (and wraps around)"),
    # convolve
    Mutant("conv-even-origin", "convolve",
           "widths.append((k - 1 - k // 2, k // 2))", "widths.append((k // 2, k - 1 - k // 2))",
           passes_visible=True,
           note="pads as for correlation: right for odd kernels, one tap off for even ones"),
    Mutant("conv-missing-rotation", "convolve",
           "weights = np.flip(weights)", "weights = weights", passes_visible=False,
           note="forgets the 180 degree rotation"),
    Mutant("conv-flip-rows-only", "convolve",
           "np.flip(weights)", "np.flip(weights, 0)", passes_visible=False,
           note="a flip about one axis is not a 180 degree rotation of a 2-D kernel"),
    # compose_kernels
    Mutant("compose-flip-rows-only", "compose-kernels",
           "np.flip(weights)", "np.flip(weights, 0)", passes_visible=True,
           note="right for 1-D kernels, a mirror instead of a rotation in 2-D"),
    Mutant("compose-correlation", "compose-kernels",
           'return _filter(first, second, "full", rotate=True)',
           'return _filter(first, second, "full", rotate=False)', passes_visible=False,
           note="correlates the kernels: not the composed filter"),
    Mutant("compose-same-shape", "compose-kernels",
           'return _filter(first, second, "full", rotate=True)',
           'return _filter(first, second, "same", rotate=True)', passes_visible=False,
           note="truncates the composed kernel to the first one's size"),
    # gaussian_blur
    Mutant("blur-radius-truncated", "gaussian-blur",
           "radius = int(truncate * sigma + 0.5)", "radius = int(truncate * sigma)", passes_visible=True,
           note="drops the half-up rounding of the radius: same when truncate * sigma is whole"),
    Mutant("blur-same-axis-twice", "gaussian-blur",
           "profile[np.newaxis, :]", "profile[:, np.newaxis]", passes_visible=False,
           note="both passes down the columns"),
    Mutant("blur-not-normalised", "gaussian-blur",
           "profile /= profile.sum()", "profile /= profile.max()", passes_visible=False,
           note="peak 1 instead of sum 1: brightens the image"),
]
