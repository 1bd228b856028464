"""Deliberately wrong solutions: single edits of the inlined references of sections 2.7-2.8.1.

Each must be rejected by the hidden cases. ``passes_visible`` marks the ones
that also pass the notebook's visible check (caught by hidden cases only).
"""
from autograder.qa.mutants import Mutant

MUTANTS = [
    # rgb_to_hsi
    Mutant("hsi-no-flip", "rgb-to-hsi", "_rgb_to_hsi",
           "np.where(b <= g, theta, 360.0 - theta)", "theta", passes_visible=False,
           note="forgets H = 360 - theta when B > G: violet comes out as a yellow-green hue"),
    Mutant("hsi-saturation-no-3", "rgb-to-hsi", "_rgb_to_hsi",
           "1.0 - 3.0 * np.minimum", "1.0 - np.minimum", passes_visible=False,
           note="S = 1 - min / (R + G + B): the factor 3 dropped"),
    Mutant("hsi-float32-to-float64", "rgb-to-hsi", "rgb_to_hsi",
           "return _rgb_to_hsi(_to_fractions(rgb)).astype(_result_dtype(rgb))",
           "return _rgb_to_hsi(_to_fractions(rgb))", passes_visible=True,
           note="a float32 image comes back as float64; the visible image is uint8"),
    # cmy_to_cmyk
    Mutant("cmyk-no-rescale", "cmy-to-cmyk", "_cmy_to_cmyk",
           "(cmy - k) / safe", "(cmy - k)", passes_visible=False,
           note="C' = C - K without dividing by 1 - K"),
    Mutant("cmyk-integers-unscaled", "cmy-to-cmyk", "_to_fractions",
           "array.astype(np.float64) / np.iinfo(array.dtype).max", "array.astype(np.float64)", passes_visible=True,
           note="reads uint8 amounts as 0..255 instead of fractions: the visible amounts are floats"),
    # rgb_to_ycbcr
    Mutant("ycc-opencv-order", "rgb-to-ycbcr", "rgb_to_ycbcr",
           "values = rgb.astype(np.float64) @ RGB_TO_YCBCR.T + YCBCR_OFFSET",
           "values = (rgb.astype(np.float64) @ RGB_TO_YCBCR.T + YCBCR_OFFSET)[..., [0, 2, 1]]",
           passes_visible=False, note="OpenCV's channel order Y, Cr, Cb"),
    Mutant("ycc-no-offset", "rgb-to-ycbcr", "rgb_to_ycbcr",
           "@ RGB_TO_YCBCR.T + YCBCR_OFFSET", "@ RGB_TO_YCBCR.T", passes_visible=False,
           note="forgets the 128 of the chroma channels"),
    Mutant("ycc-float32-to-float64", "rgb-to-ycbcr", "rgb_to_ycbcr",
           "return values.astype(_result_dtype(rgb))", "return values", passes_visible=True,
           note="a float32 image comes back as float64; the visible image is uint8"),
    # subsample_420
    Mutant("sub-odd-rows-ignored", "subsample-420", "_subsample_420",
           "((0, rows % 2), (0, cols % 2))", "((0, 0), (0, cols % 2))", passes_visible=True,
           note="completes odd columns only: the visible channel has 4 rows, the hidden ones odd rows too"),
    Mutant("sub-zero-padding", "subsample-420", "_subsample_420",
           'mode="edge"', 'mode="constant"', passes_visible=False,
           note="averages a lone edge pixel with zeros instead of itself"),
    # dct2
    Mutant("dct-transposed", "dct2", "_dct2",
           "return matrix @ blocks @ matrix.T", "return matrix.T @ blocks @ matrix", passes_visible=False,
           note="C^T B C, the inverse transform"),
    Mutant("dct-no-dc-weight", "dct2", "_dct_matrix",
           "matrix[0] = np.sqrt(1.0 / n)", "matrix[0] = np.sqrt(2.0 / n)", passes_visible=False,
           note="a(0) = sqrt(2/n) like the other rows: the DC row is sqrt(2) too large"),
    Mutant("dct-float32-to-float64", "dct2", "dct2",
           "return _dct2(blocks.astype(np.float64)).astype(_result_dtype(blocks))",
           "return _dct2(blocks.astype(np.float64))", passes_visible=True,
           note="a float32 block comes back as float64; the visible blocks are float64"),
    # quality_table
    Mutant("qt-float-division", "quality-table", "_quality_table",
           "5000 // quality", "5000 / quality", passes_visible=False,
           note="the scale 5000 / quality not truncated to an integer"),
    Mutant("qt-zero-entries", "quality-table", "_quality_table",
           "np.clip((base * scale + 50) // 100, 1, 255)", "np.clip((base * scale + 50) // 100, 0, 255)",
           passes_visible=True, note="lets quality 100 give a table of zeros (a division by 0 in quantisation)"),
    # psnr
    Mutant("psnr-float-peak-one", "psnr", "_default_data_range",
           "float(high) if true_min >= 0 else float(high) - float(low)", "float(high)", passes_visible=True,
           note="always I_max = 1 for floats (and the dtype max for signed integers), negatives or not"),
    Mutant("psnr-wraps", "psnr", "_mse",
           "np.subtract(image_true, image_test, dtype=np.float64)", "np.subtract(image_true, image_test)",
           passes_visible=False, note="uint8 differences wrap around"),
    Mutant("psnr-rms-in-10log", "psnr", "_psnr",
           "10.0 * np.log10(data_range ** 2 / error)", "10.0 * np.log10(data_range / error)",
           passes_visible=False, note="I_max instead of I_max squared"),
]
