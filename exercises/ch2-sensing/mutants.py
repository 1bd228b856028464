"""Deliberately wrong solutions: single edits of the inlined references of sections 2.4-2.6.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # integrate_pixels
    Mutant("int-no-fill-factor", "integrate-pixels", "integrate_pixels",
           "return fill_factor * _integrate_blocks", "return _integrate_blocks", passes_visible=True,
           note="ignores the fill factor: the visible examples use the default 1"),
    Mutant("int-mean", "integrate-pixels", "_integrate_blocks",
           ".sum(axis=(1, 3))", ".mean(axis=(1, 3))", passes_visible=False,
           note="averages the light instead of integrating it"),
    # back_project
    Mutant("bp-clamped-ends", "back-project", "back_project",
           "left=0.0, right=0.0", "left=projection[0], right=projection[-1]", passes_visible=True,
           note="beyond the detectors takes the end detector's value instead of 0: the visible sinograms "
                "that rays overshoot end in zeros"),
    Mutant("bp-sign", "back-project", "back_project",
           "cols * np.cos(angle) - rows * np.sin(angle)", "cols * np.cos(angle) + rows * np.sin(angle)",
           passes_visible=False, note="turns the other way"),
    Mutant("bp-middle-centre", "back-project", "back_project",
           "np.arange(size, dtype=np.float64) - size // 2", "np.arange(size, dtype=np.float64) - (size - 1) / 2",
           passes_visible=False, note="the centre at (N - 1) / 2 instead of N // 2"),
    Mutant("bp-sum", "back-project", "back_project",
           "return total / angles.size", "return total", passes_visible=False,
           note="the sum over the angles, not the mean"),
    # demosaic_bilinear
    Mutant("dm-transposed-pattern", "demosaic", "_channel_masks",
           'masks["RGB".index(letter), k // 2::2, k % 2::2] = True',
           'masks["RGB".index(letter), k % 2::2, k // 2::2] = True', passes_visible=True,
           note="reads the 2x2 block column by column: the same for RGGB and BGGR, wrong for GRBG and GBRG"),
    Mutant("dm-reflect", "demosaic", "_demosaic_kernel",
           'mode="mirror"', 'mode="reflect"', passes_visible=False,
           note="'reflect' repeats the edge pixel and breaks the pattern's parity at the border"),
    Mutant("dm-kernels-swapped", "demosaic", "_demosaic_kernel",
           "(RED_BLUE_KERNEL, GREEN_KERNEL, RED_BLUE_KERNEL)", "(GREEN_KERNEL, RED_BLUE_KERNEL, GREEN_KERNEL)",
           passes_visible=False, note="the green kernel for red and blue, and the other way round"),
    Mutant("dm-float32-to-float64", "demosaic", "demosaic_bilinear",
           "return _demosaic_kernel(mosaic, pattern).astype(_float_dtype(mosaic))",
           "return _demosaic_kernel(mosaic, pattern)", passes_visible=True,
           note="a float32 mosaic comes back as float64; the visible mosaic is uint8"),
    # white_balance_grey_world
    Mutant("gw-to-green", "grey-world", "_grey_world_gains",
           "return means.mean() / means", "return means[1] / means", passes_visible=False,
           note="scales to the green mean instead of the grey of the three means"),
    Mutant("gw-float32-to-float64", "grey-world", "white_balance_grey_world",
           "(image.astype(np.float64) * gains).astype(_float_dtype(image))",
           "image.astype(np.float64) * gains", passes_visible=True,
           note="a float32 image comes back as float64; the visible image is uint8"),
    # motion_blur_kernel
    Mutant("mb-round-radius", "motion-kernel", "_box_weights",
           "int(np.ceil(half - 0.5))", "int(np.round(half))", passes_visible=True,
           note="rounds half the length for the number of taps: the same for the visible lengths 2 and 4, "
                "zero taps at the ends for 3 and 7"),
    Mutant("mb-unnormalised", "motion-kernel", "_box_weights",
           "return overlap / length", "return overlap", passes_visible=False,
           note="the overlaps in pixels, not shares: the taps sum to the length"),
    # capture_moving_scene
    Mutant("cms-nearest", "capture-moving", "capture_moving_scene",
           "order=1", "order=0", passes_visible=True,
           note="nearest neighbour instead of linear interpolation: the visible shifts are whole pixels"),
    Mutant("cms-sign", "capture-moving", "capture_moving_scene",
           "- velocity * times", "+ velocity * times", passes_visible=False,
           note="moves the scene the other way"),
    Mutant("cms-nowrap", "capture-moving", "capture_moving_scene",
           'mode="grid-wrap"', 'mode="nearest"', passes_visible=False,
           note="repeats the edge column instead of wrapping round"),
    # unsharp_mask
    Mutant("us-float32-to-float64", "unsharp", "unsharp_mask",
           ".astype(_float_dtype(image))", "", passes_visible=True,
           note="a float32 image comes back as float64; the visible image is uint8"),
    Mutant("us-constant-border", "unsharp", "unsharp_mask",
           'mode="reflect"', 'mode="constant"', passes_visible=False,
           note="zero padding: the border pixels are over-sharpened against black"),
    Mutant("us-blur-not-detail", "unsharp", "unsharp_mask",
           "work + amount * (work - gaussian_blur", "work - amount * (work - gaussian_blur", passes_visible=False,
           note="subtracts the detail: a softer image, not a sharper one"),
    # alias_frequency
    Mutant("al-vectors-refused", "alias", "alias_frequency",
           "alias.ndim == 0", "alias.ndim <= 1", passes_visible=True,
           note="turns every 1-D result into one float: fine for the visible numbers and 2-D array, raises on "
                "a 1-D array"),
    Mutant("al-no-fold", "alias", "_alias",
           "return np.minimum(folded, rate - folded)", "return folded", passes_visible=False,
           note="forgets that f and fs - f look alike"),
    # aliased_energy
    Mutant("ae-nyquist-doubled", "aliased-energy", "aliased_energy",
           "weights[-1] = 1.0", "weights[-1] = 2.0", passes_visible=True,
           note="counts the Nyquist column of an even width twice: the visible width is odd"),
    Mutant("ae-per-pixel-once", "aliased-energy", "aliased_energy",
           "/ float(image.size) ** 2", "/ float(image.size)", passes_visible=False,
           note="divides by MN once: the energy of the sum, not the mean square"),
    Mutant("ae-at-the-limit", "aliased-energy", "_beyond_nyquist",
           "(2 * factor * rows > shape[0])", "(2 * factor * rows >= shape[0])", passes_visible=False,
           note="counts a component exactly at the limit, as the visible check warns"),
    # downsample
    Mutant("ds-constant-border", "downsample", "downsample",
           'gaussian_blur(image, check_positive(sigma, "sigma"), mode="reflect")',
           'gaussian_blur(image, check_positive(sigma, "sigma"), mode="constant")', passes_visible=False,
           note="zero padding darkens the border pixels"),
    Mutant("ds-float32-to-float64", "downsample", "downsample",
           "return image[::factor, ::factor].astype(dtype)", "return image[::factor, ::factor].astype(np.float64)",
           passes_visible=True, note="a float32 image comes back as float64; the visible image is uint8"),
    Mutant("ds-offset", "downsample", "downsample",
           "image[::factor, ::factor]", "image[factor // 2::factor, factor // 2::factor]", passes_visible=False,
           note="starts at the middle of the first block instead of [0, 0]"),
]
