"""JPEG-style compression (chapter 2, section 2.8): YCbCr, 4:2:0, the 8 x 8 DCT and quantisation.

Conventions. Colour images are ``(M, N, 3)`` with R, G, B on the last axis,
in **8-bit units** (0 .. 255, as ``uint8`` or as floats); arrays are indexed
``(row, col)``. Rounding to integers is half up, ``floor(x + 0.5)``, as
everywhere in the book (libjpeg rounds ties away from zero; a tie is an exact
.5, which almost never happens to a DCT coefficient).
"""
import numpy as np

from ._rounding import round_half_up
from ._validate import as_channels, as_real_array, as_square_blocks, check_bool, check_int

# JPEG (JFIF) full-range YCbCr: ITU-R BT.601 luma weights, chroma offset 128.
RGB_TO_YCBCR = np.array([[0.299, 0.587, 0.114],
                         [-0.168736, -0.331264, 0.5],
                         [0.5, -0.418688, -0.081312]])
YCBCR_OFFSET = np.array([0.0, 128.0, 128.0])

# ITU-T T.81 (JPEG), Annex K, Tables K.1 and K.2: quality 50.
LUMINANCE_TABLE = np.array([
    [16, 11, 10, 16, 24, 40, 51, 61],
    [12, 12, 14, 19, 26, 58, 60, 55],
    [14, 13, 16, 24, 40, 57, 69, 56],
    [14, 17, 22, 29, 51, 87, 80, 62],
    [18, 22, 37, 56, 68, 109, 103, 77],
    [24, 35, 55, 64, 81, 104, 113, 92],
    [49, 64, 78, 87, 103, 121, 120, 101],
    [72, 92, 95, 98, 112, 100, 103, 99]])
CHROMINANCE_TABLE = np.array([
    [17, 18, 24, 47, 99, 99, 99, 99],
    [18, 21, 26, 66, 99, 99, 99, 99],
    [24, 26, 56, 99, 99, 99, 99, 99],
    [47, 66, 99, 99, 99, 99, 99, 99],
    [99, 99, 99, 99, 99, 99, 99, 99],
    [99, 99, 99, 99, 99, 99, 99, 99],
    [99, 99, 99, 99, 99, 99, 99, 99],
    [99, 99, 99, 99, 99, 99, 99, 99]])


def _result_dtype(array):
    return array.dtype if array.dtype.kind == "f" else np.dtype(np.float64)


# --- colour space (step 1) -------------------------------------------------------------


def rgb_to_ycbcr(rgb):
    """JPEG's full-range YCbCr from RGB, in 8-bit units.

    ``Y = 0.299 R + 0.587 G + 0.114 B``,
    ``Cb = 128 - 0.168736 R - 0.331264 G + 0.5 B``,
    ``Cr = 128 + 0.5 R - 0.418688 G - 0.081312 B``: Y spans 0 .. 255 and the
    chroma channels are centred on 128. Nothing is rounded.

    Parameters
    ----------
    rgb : (..., 3) array_like
        R, G, B in 0 .. 255 (any integer or float dtype).

    Returns
    -------
    ycbcr : (..., 3) ndarray
        ``(Y, Cb, Cr)`` on the last axis; float64 for integer input, a float
        input keeps its dtype.

    See Also
    --------
    ycbcr_to_rgb : The inverse.

    Notes
    -----
    OpenCV's ``cv2.COLOR_RGB2YCrCb`` stores the channels as (Y, Cr, Cb).

    References
    ----------
    .. [1] Lecture notes, section 2.8, step 1.
    .. [2] E. Hamilton, *JPEG File Interchange Format*, version 1.02 (1992).

    Examples
    --------
    >>> rgb_to_ycbcr([255, 255, 255]).round(6).tolist()
    [255.0, 128.0, 128.0]
    """
    rgb = as_channels(rgb, "rgb")
    values = rgb.astype(np.float64) @ RGB_TO_YCBCR.T + YCBCR_OFFSET
    return values.astype(_result_dtype(rgb))


def ycbcr_to_rgb(ycbcr):
    """RGB from JPEG's full-range YCbCr: the exact inverse of :func:`rgb_to_ycbcr` (not clipped).

    Parameters
    ----------
    ycbcr : (..., 3) array_like
        ``(Y, Cb, Cr)`` in 8-bit units.

    Returns
    -------
    rgb : (..., 3) ndarray
        Float64 for integer input, a float input keeps its dtype; values may
        leave 0 .. 255 for YCbCr triples outside the RGB cube.

    Examples
    --------
    >>> (ycbcr_to_rgb(rgb_to_ycbcr([255, 0, 0])).round(9) + 0.0).tolist()
    [255.0, 0.0, 0.0]
    """
    ycbcr = as_channels(ycbcr, "ycbcr")
    values = (ycbcr.astype(np.float64) - YCBCR_OFFSET) @ np.linalg.inv(RGB_TO_YCBCR).T
    return values.astype(_result_dtype(ycbcr))


# --- chroma subsampling (step 2) ------------------------------------------------------------


def _subsample_420(channel):
    rows, cols = channel.shape
    padded = np.pad(channel.astype(np.float64), ((0, rows % 2), (0, cols % 2)), mode="edge")
    return padded.reshape(padded.shape[0] // 2, 2, padded.shape[1] // 2, 2).mean(axis=(1, 3))


def subsample_420(channel):
    """4:2:0 chroma subsampling: the mean of every 2 x 2 block of a chroma channel.

    An odd number of rows or columns is first completed by repeating the last
    row or column (as libjpeg does), so the result has ``ceil(M / 2)`` by
    ``ceil(N / 2)`` samples: a quarter of the samples.

    Parameters
    ----------
    channel : (M, N) array_like of int or float
        One chroma channel (Cb or Cr).

    Returns
    -------
    subsampled : (ceil(M / 2), ceil(N / 2)) ndarray
        Float64 for integer input; a float input keeps its dtype.

    See Also
    --------
    upsample_420 : Back to full size, by repeating each sample.

    References
    ----------
    .. [1] Lecture notes, section 2.8, step 2.

    Examples
    --------
    >>> subsample_420([[0, 2, 4], [2, 4, 6], [8, 8, 8]]).tolist()
    [[2.0, 5.0], [8.0, 8.0]]
    """
    channel = as_real_array(channel, "channel", (2,), kinds="iuf", finite=True)
    return _subsample_420(channel).astype(_result_dtype(channel))


def upsample_420(subsampled, shape):
    """Each subsampled chroma value repeated over its 2 x 2 block, cut to ``shape``.

    Parameters
    ----------
    subsampled : (m, n) array_like of int or float
    shape : (M, N) pair of ints
        The full size, with ``ceil(M / 2) == m`` and ``ceil(N / 2) == n``.

    Returns
    -------
    channel : (M, N) ndarray, float64 for integer input, a float input keeps its dtype.

    Examples
    --------
    >>> upsample_420([[1.0, 2.0]], (2, 3)).tolist()
    [[1.0, 1.0, 2.0], [1.0, 1.0, 2.0]]
    """
    subsampled = as_real_array(subsampled, "subsampled", (2,), kinds="iuf", finite=True)
    if not isinstance(shape, (tuple, list)) or len(shape) != 2:
        raise TypeError(f"shape must be a pair (M, N), got {shape!r}")
    rows, cols = (check_int(n, "shape", minimum=1) for n in shape)
    if ((rows + 1) // 2, (cols + 1) // 2) != subsampled.shape:
        raise ValueError(f"shape {(rows, cols)} does not match subsampled of shape {subsampled.shape}")
    full = np.repeat(np.repeat(subsampled.astype(np.float64), 2, axis=0), 2, axis=1)[:rows, :cols]
    return full.astype(_result_dtype(subsampled))


# --- the 8 x 8 DCT (step 3) --------------------------------------------------------------------


def _dct_matrix(n):
    k = np.arange(n)[:, np.newaxis]
    i = np.arange(n)[np.newaxis, :]
    matrix = np.sqrt(2.0 / n) * np.cos(np.pi * (2 * i + 1) * k / (2 * n))
    matrix[0] = np.sqrt(1.0 / n)
    return matrix


def dct_matrix(n=8):
    """The orthonormal DCT-II matrix C: ``C[k, i] = a(k) cos(pi (2 i + 1) k / (2 n))``.

    ``a(0) = sqrt(1 / n)`` and ``a(k) = sqrt(2 / n)`` otherwise, so that
    ``C @ C.T`` is the identity. Row k is the k-th cosine basis vector.

    Parameters
    ----------
    n : int, optional
        The block size, at least 1; 8 for JPEG.

    Returns
    -------
    matrix : (n, n) ndarray of float64

    Examples
    --------
    >>> C = dct_matrix(8)
    >>> bool(np.allclose(C @ C.T, np.eye(8)))
    True
    """
    return _dct_matrix(check_int(n, "n", minimum=1))


def _dct2(blocks):
    matrix = _dct_matrix(blocks.shape[-1])
    return matrix @ blocks @ matrix.T


def dct2(blocks):
    """The 2-D DCT of square blocks, written with the DCT matrix: ``C @ B @ C.T``.

    The same as ``scipy.fft.dctn(block, type=2, norm='ortho')`` on each block.
    Coefficient ``[u, v]`` is the weight of the basis image whose rows vary
    as cosine ``u`` and whose columns vary as cosine ``v``; ``[0, 0]`` (DC) is
    ``n`` times the block's mean.

    Parameters
    ----------
    blocks : (..., n, n) array_like of int or float
        One block, or a stack of blocks on the last two axes (JPEG: n = 8,
        values level-shifted by -128).

    Returns
    -------
    coefficients : (..., n, n) ndarray
        Float64 for integer input; a float input keeps its dtype.

    See Also
    --------
    idct2 : The inverse, ``C.T @ D @ C``.
    dct_matrix : The matrix C.

    References
    ----------
    .. [1] Lecture notes, section 2.8, step 3.
    .. [2] N. Ahmed, T. Natarajan and K. R. Rao, "Discrete cosine transform",
           IEEE Trans. Computers, C-23 (1974) 90-93.

    Examples
    --------
    >>> dct2(np.full((8, 8), 10.0))[0, 0].round(9).item()    # a flat block: DC only
    80.0
    """
    blocks = as_square_blocks(blocks, "blocks")
    return _dct2(blocks.astype(np.float64)).astype(_result_dtype(blocks))


def _idct2(coefficients):
    matrix = _dct_matrix(coefficients.shape[-1])
    return matrix.T @ coefficients @ matrix


def idct2(coefficients):
    """The inverse 2-D DCT of square blocks: ``C.T @ D @ C``.

    Parameters
    ----------
    coefficients : (..., n, n) array_like of int or float

    Returns
    -------
    blocks : (..., n, n) ndarray, float64 for integer input, a float input keeps its dtype.

    Examples
    --------
    >>> block = np.arange(64.0).reshape(8, 8)
    >>> bool(np.allclose(idct2(dct2(block)), block))
    True
    """
    coefficients = as_square_blocks(coefficients, "coefficients")
    return _idct2(coefficients.astype(np.float64)).astype(_result_dtype(coefficients))


def _to_blocks(channel, size):
    rows, cols = channel.shape
    padded = np.pad(channel, ((0, -rows % size), (0, -cols % size)), mode="edge")
    m, n = padded.shape[0] // size, padded.shape[1] // size
    return padded.reshape(m, size, n, size).swapaxes(1, 2)


def _from_blocks(blocks, shape):
    m, n, size, _ = blocks.shape
    return blocks.swapaxes(1, 2).reshape(m * size, n * size)[:shape[0], :shape[1]]


def to_blocks(channel, size=8):
    """Cut a channel into ``size x size`` blocks, completing the last ones by repeating the edge.

    Parameters
    ----------
    channel : (M, N) array_like of int or float
    size : int, optional
        The block size, 8 for JPEG.

    Returns
    -------
    blocks : (ceil(M / size), ceil(N / size), size, size) ndarray
        ``blocks[i, j]`` is the block whose top-left pixel is
        ``(i * size, j * size)``; the input's dtype.

    Examples
    --------
    >>> to_blocks(np.arange(16).reshape(4, 4), size=2)[0, 1].tolist()
    [[2, 3], [6, 7]]
    """
    channel = as_real_array(channel, "channel", (2,), kinds="iuf", finite=True)
    return _to_blocks(channel, check_int(size, "size", minimum=1))


def _zigzag(n):
    order = sorted(((u, v) for u in range(n) for v in range(n)),
                   key=lambda uv: (uv[0] + uv[1], uv[1] if (uv[0] + uv[1]) % 2 == 0 else uv[0]))
    return np.array(order).T


def zigzag_indices(n=8):
    """JPEG's zig-zag scan of an ``n x n`` block: the rows and the columns, from low to high frequency.

    The scan runs along the anti-diagonals ``u + v = 0, 1, 2, ...``, upwards
    (row decreasing) on even ones and downwards on odd ones:
    ``(0, 0), (0, 1), (1, 0), (2, 0), (1, 1), (0, 2), ...``.

    Parameters
    ----------
    n : int, optional

    Returns
    -------
    rows, cols : (n * n,) ndarrays of int
        Index a block as ``block[rows, cols]``.

    Examples
    --------
    >>> rows, cols = zigzag_indices(8)
    >>> list(zip(rows[:6].tolist(), cols[:6].tolist()))
    [(0, 0), (0, 1), (1, 0), (2, 0), (1, 1), (0, 2)]
    """
    rows, cols = _zigzag(check_int(n, "n", minimum=1))
    return rows, cols


def _energy_compaction(coefficients, count):
    rows, cols = _zigzag(coefficients.shape[-1])
    energy = coefficients.astype(np.float64) ** 2
    total = energy.sum()
    if total == 0:
        return 1.0
    return float(energy[..., rows[:count], cols[:count]].sum() / total)


def energy_compaction(coefficients, count):
    """The share of the energy (sum of squares) held by the first ``count`` zig-zag coefficients.

    Summed over every block given; the DC coefficient counts. An all-zero
    input has nothing to compact and gives 1.0.

    Parameters
    ----------
    coefficients : (..., n, n) array_like of int or float
        DCT coefficients of one block or a stack of blocks.
    count : int
        How many coefficients of each block, in zig-zag order, from 0 to n * n.

    Returns
    -------
    share : float
        In ``[0, 1]``.

    See Also
    --------
    zigzag_indices : The order.

    Examples
    --------
    >>> energy_compaction(dct2(np.full((8, 8), 3.0)), 1)
    1.0
    """
    coefficients = as_square_blocks(coefficients, "coefficients")
    n = coefficients.shape[-1]
    count = check_int(count, "count", minimum=0)
    if count > n * n:
        raise ValueError(f"count must be at most {n * n} for {n} x {n} blocks, got {count}")
    return _energy_compaction(coefficients, count)


# --- quantisation (step 4) --------------------------------------------------------------------


def _quality_table(base, quality):
    scale = 5000 // quality if quality < 50 else 200 - 2 * quality
    return np.clip((base * scale + 50) // 100, 1, 255).astype(np.int64)


def quality_table(quality, *, table="luminance"):
    """JPEG's quantisation table for a quality from 1 to 100, scaled as libjpeg (IJG) does.

    ``scale = 5000 / quality`` (integer division) below 50 and
    ``200 - 2 quality`` from 50 on; each entry of the standard table becomes
    ``(entry * scale + 50) // 100``, kept within 1 .. 255. Quality 50 is the
    standard table itself, 100 is all ones.

    Parameters
    ----------
    quality : int
        1 (smallest file) .. 100 (best).
    table : {'luminance', 'chrominance'}, optional
        Annex K's Table K.1 (for Y) or K.2 (for Cb, Cr).

    Returns
    -------
    q : (8, 8) ndarray of int64

    References
    ----------
    .. [1] ITU-T Recommendation T.81 (JPEG), Annex K.1.
    .. [2] Independent JPEG Group, libjpeg, ``jpeg_quality_scaling``.

    Examples
    --------
    >>> quality_table(75)[0].tolist()
    [8, 6, 5, 8, 12, 20, 26, 31]
    """
    quality = check_int(quality, "quality", minimum=1)
    if quality > 100:
        raise ValueError(f"quality must be at most 100, got {quality}")
    if table not in ("luminance", "chrominance"):
        raise ValueError(f"table must be one of ['luminance', 'chrominance'], got {table!r}")
    base = LUMINANCE_TABLE if table == "luminance" else CHROMINANCE_TABLE
    return _quality_table(base, quality)


def _quantize_coefficients(coefficients, table):
    return round_half_up(coefficients / table).astype(np.int64)


def quantize_coefficients(coefficients, table):
    """Quantise DCT coefficients: each divided by its table entry and rounded half up.

    Parameters
    ----------
    coefficients : (..., 8, 8) array_like of float
        DCT coefficients of one block or a stack of blocks.
    table : (8, 8) array_like of positive numbers
        The quantisation table, e.g. :func:`quality_table`.

    Returns
    -------
    levels : (..., 8, 8) ndarray of int64
        ``floor(D / Q + 0.5)``.

    See Also
    --------
    dequantize_coefficients : Back to coefficients, ``levels * Q``.

    Examples
    --------
    >>> quantize_coefficients(np.full((8, 8), 24.0), np.full((8, 8), 16))[0, :2].tolist()
    [2, 2]
    """
    coefficients = as_square_blocks(coefficients, "coefficients")
    table = np.asarray(table)
    if table.shape != coefficients.shape[-2:]:
        raise ValueError(f"table must have shape {coefficients.shape[-2:]}, got {table.shape}")
    if table.dtype.kind not in "iuf" or not np.all(table > 0):
        raise ValueError("table must hold positive numbers")
    return _quantize_coefficients(coefficients.astype(np.float64), table.astype(np.float64))


def dequantize_coefficients(levels, table):
    """DCT coefficients back from quantised levels: ``levels * table`` (float64).

    Examples
    --------
    >>> dequantize_coefficients(np.full((8, 8), 2), np.full((8, 8), 16))[0, 0].item()
    32.0
    """
    levels = as_square_blocks(levels, "levels")
    table = np.asarray(table)
    if table.shape != levels.shape[-2:]:
        raise ValueError(f"table must have shape {levels.shape[-2:]}, got {table.shape}")
    return levels.astype(np.float64) * table.astype(np.float64)


# --- a simplified JPEG ---------------------------------------------------------------------------


def _code_channel(channel, table):
    """Level shift, 8 x 8 DCT, quantise, dequantise, inverse DCT, shift back; and the nonzero count."""
    blocks = _to_blocks(channel - 128.0, 8)
    levels = _quantize_coefficients(_dct2(blocks), table)
    decoded = _idct2(levels * table.astype(np.float64)) + 128.0
    return _from_blocks(decoded, channel.shape), int(np.count_nonzero(levels))


def _jpeg_round_trip(image, quality, subsampling):
    luma_table = _quality_table(LUMINANCE_TABLE, quality)
    if image.ndim == 2:
        decoded, nonzero = _code_channel(image.astype(np.float64), luma_table)
        return np.clip(round_half_up(decoded), 0, 255).astype(np.uint8), nonzero
    chroma_table = _quality_table(CHROMINANCE_TABLE, quality)
    ycc = image.astype(np.float64) @ RGB_TO_YCBCR.T + YCBCR_OFFSET
    y, nonzero = _code_channel(ycc[..., 0], luma_table)
    channels = [y]
    for index in (1, 2):
        chroma = ycc[..., index]
        if subsampling:
            small, count = _code_channel(_subsample_420(chroma), chroma_table)
            rows, cols = chroma.shape
            chroma = np.repeat(np.repeat(small, 2, axis=0), 2, axis=1)[:rows, :cols]
        else:
            chroma, count = _code_channel(chroma, chroma_table)
        channels.append(chroma)
        nonzero += count
    rgb = (np.stack(channels, axis=-1) - YCBCR_OFFSET) @ np.linalg.inv(RGB_TO_YCBCR).T
    return np.clip(round_half_up(rgb), 0, 255).astype(np.uint8), nonzero


def jpeg_round_trip(image, *, quality=75, subsampling=True):
    """Compress and decompress an 8-bit image the JPEG way, leaving out only the entropy coding.

    Colour images go to YCbCr (:func:`rgb_to_ycbcr`); with ``subsampling``
    the chroma channels are averaged to 4:2:0. Every channel is level-shifted
    by -128, cut into 8 x 8 blocks (the last ones completed by repeating the
    edge), transformed by :func:`dct2`, quantised with :func:`quality_table`
    (luminance table for Y, chrominance for Cb and Cr), then everything is
    undone in reverse order. The result is rounded half up and clipped to
    0 .. 255.

    Parameters
    ----------
    image : (M, N) or (M, N, 3) array_like of uint8
        A gray or RGB image.
    quality : int, optional
        1 .. 100, as :func:`quality_table`.
    subsampling : bool, optional
        4:2:0 chroma subsampling (colour images only).

    Returns
    -------
    decoded : ndarray of uint8, the shape of ``image``
    nonzero : int
        How many quantised coefficients are not 0: what the entropy coder
        would have to store.

    References
    ----------
    .. [1] Lecture notes, section 2.8, steps 1-4.
    .. [2] G. K. Wallace, "The JPEG still picture compression standard",
           Communications of the ACM 34 (1991) 30-44.

    Examples
    --------
    >>> decoded, nonzero = jpeg_round_trip(np.full((8, 8), 200, dtype=np.uint8), quality=50)
    >>> int(decoded[0, 0]), nonzero
    (200, 1)
    """
    image = as_real_array(image, "image", (2, 3), kinds="u", finite=True)
    if image.dtype != np.uint8:
        raise TypeError(f"image must have dtype uint8, got {image.dtype}")
    if image.ndim == 3 and image.shape[-1] != 3:
        raise ValueError(f"a colour image must have 3 channels, got an array of shape {image.shape}")
    quality = check_int(quality, "quality", minimum=1)
    if quality > 100:
        raise ValueError(f"quality must be at most 100, got {quality}")
    return _jpeg_round_trip(image, quality, check_bool(subsampling, "subsampling"))
