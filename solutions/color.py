"""Colour models (chapter 2, section 2.7): mixing, RGB/CMY/CMYK, HSI and chromaticity.

Conventions. Colour images are ``(M, N, 3)`` arrays (or any ``(..., 3)``
array) with the channels on the **last** axis, in the order R, G, B (C, M, Y
and H, S, I likewise). Values are fractions in ``[0, 1]``: a ``uint8`` or
``uint16`` image is read as a fraction of its dtype's maximum (``uint8`` 255
-> 1.0), as scikit-image does, and then gives float64; a floating image keeps
its dtype. Other integer dtypes are refused with a ``TypeError``: a list of
Python ints becomes int64, whose "fractions of 2**63 - 1" would be all but
zero, a silent trap.
Hue is an angle in **degrees**, in ``[0, 360)``, measured from red towards
green.
"""
import numpy as np

from ._validate import as_channels, as_real_array, check_fraction_dtype, check_within

# --- input handling ---------------------------------------------------------------


def _result_dtype(array):
    return array.dtype if array.dtype.kind == "f" else np.dtype(np.float64)


def _to_fractions(array):
    """Float64 fractions in [0, 1]: an integer array divided by its dtype's maximum."""
    if array.dtype.kind in "iu":
        return array.astype(np.float64) / np.iinfo(array.dtype).max
    return array.astype(np.float64)


def _fractions_in(value, name, channels=3):
    """A finite real ``(..., channels)`` array, values in [0, 1] (or a uint8/uint16 image)."""
    array = as_channels(value, name, channels=channels)
    check_fraction_dtype(array, name)
    if array.dtype.kind == "f":
        check_within(array, 0.0, 1.0, name)
    return array


# --- mixing (2.7.1) -----------------------------------------------------------------


def _mix_additive(lights):
    return np.minimum(lights.sum(axis=0), 1.0)


def mix_additive(lights):
    """Additive mixing: the RGB colour of several lights shone on one spot.

    Light adds up channel by channel; a display cannot exceed its full
    intensity, so each channel saturates at 1.

    Parameters
    ----------
    lights : (K, 3) array_like
        K lights as RGB fractions in ``[0, 1]`` (uint8 or uint16: fractions of the
        dtype's maximum).

    Returns
    -------
    rgb : (3,) ndarray of float64 (or the lights' float dtype)
        ``min(sum of the lights, 1)`` per channel.

    See Also
    --------
    mix_subtractive : Mixing inks or filters, which multiply.

    References
    ----------
    .. [1] Lecture notes, section 2.7.1 and Figure 2.24 (a).

    Examples
    --------
    >>> mix_additive([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).tolist()      # red + green = yellow
    [1.0, 1.0, 0.0]
    """
    lights = as_real_array(lights, "lights", (2,), kinds="iuf", finite=True)
    if lights.shape[1] != 3:
        raise ValueError(f"lights must have shape (K, 3), got {lights.shape}")
    lights = _fractions_in(lights, "lights")
    return _mix_additive(_to_fractions(lights)).astype(_result_dtype(lights))


def _mix_subtractive(inks):
    return np.prod(1.0 - inks, axis=0)


def mix_subtractive(inks):
    """Subtractive mixing: the RGB light reflected by white paper under layers of ideal ink.

    An ink of CMY amounts ``(c, m, y)`` passes the fractions ``1 - c`` of red,
    ``1 - m`` of green and ``1 - y`` of blue (2.10); layers multiply, so the
    reflected light is the product of these transmittances over the inks.

    Parameters
    ----------
    inks : (K, 3) array_like
        K inks as CMY amounts in ``[0, 1]`` (uint8 or uint16: fractions of the dtype's
        maximum).

    Returns
    -------
    rgb : (3,) ndarray of float64 (or the inks' float dtype)
        The RGB fractions of the light that comes back.

    See Also
    --------
    mix_additive : Mixing lights, which add.
    rgb_to_cmy : The one-ink relation (2.10).

    References
    ----------
    .. [1] Lecture notes, section 2.7.1 and Figure 2.24 (b).

    Examples
    --------
    >>> mix_subtractive([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).tolist()   # cyan + magenta = blue
    [0.0, 0.0, 1.0]
    """
    inks = as_real_array(inks, "inks", (2,), kinds="iuf", finite=True)
    if inks.shape[1] != 3:
        raise ValueError(f"inks must have shape (K, 3), got {inks.shape}")
    inks = _fractions_in(inks, "inks")
    return _mix_subtractive(_to_fractions(inks)).astype(_result_dtype(inks))


# --- RGB, CMY, CMYK (2.10) ------------------------------------------------------------


def rgb_to_cmy(rgb):
    """CMY from RGB, (2.10): ``(C, M, Y) = (1, 1, 1) - (R, G, B)``.

    Parameters
    ----------
    rgb : (..., 3) array_like
        RGB fractions in ``[0, 1]``; uint8 or uint16 are fractions of the dtype's maximum (other integers: TypeError).

    Returns
    -------
    cmy : (..., 3) ndarray
        Float64 for integer input; a float input keeps its dtype.

    See Also
    --------
    cmy_to_rgb : The inverse, the same formula.
    cmy_to_cmyk : Adding the black ink.

    References
    ----------
    .. [1] Lecture notes, section 2.7.1 (the relation numbered (2.10) in the book).

    Examples
    --------
    >>> rgb_to_cmy([1.0, 0.25, 0.0]).tolist()
    [0.0, 0.75, 1.0]
    """
    rgb = _fractions_in(rgb, "rgb")
    return (1.0 - _to_fractions(rgb)).astype(_result_dtype(rgb))


def cmy_to_rgb(cmy):
    """RGB from CMY, (2.10) read backwards: ``(R, G, B) = (1, 1, 1) - (C, M, Y)``.

    Parameters
    ----------
    cmy : (..., 3) array_like
        CMY amounts in ``[0, 1]``; uint8 or uint16 are fractions of the dtype's maximum (other integers: TypeError).

    Returns
    -------
    rgb : (..., 3) ndarray
        Float64 for integer input; a float input keeps its dtype.

    Examples
    --------
    >>> cmy_to_rgb([0.0, 0.75, 1.0]).tolist()
    [1.0, 0.25, 0.0]
    """
    cmy = _fractions_in(cmy, "cmy")
    return (1.0 - _to_fractions(cmy)).astype(_result_dtype(cmy))


def _cmy_to_cmyk(cmy):
    k = cmy.min(axis=-1, keepdims=True)
    rest = 1.0 - k
    safe = np.where(rest > 0, rest, 1.0)
    cmy_left = np.where(rest > 0, (cmy - k) / safe, 0.0)
    return np.concatenate([cmy_left, k], axis=-1)


def cmy_to_cmyk(cmy):
    """CMYK from CMY: the grey part common to the three inks is printed in black.

    ``K = min(C, M, Y)``; the coloured inks keep what is left, rescaled to the
    part of the paper that the black does not cover:
    ``C' = (C - K) / (1 - K)`` (M', Y' likewise), and ``C' = M' = Y' = 0``
    where ``K = 1`` (pure black).

    Parameters
    ----------
    cmy : (..., 3) array_like
        CMY amounts in ``[0, 1]``; uint8 or uint16 are fractions of the dtype's maximum (other integers: TypeError).

    Returns
    -------
    cmyk : (..., 4) ndarray
        ``(C', M', Y', K)``; at least one of C', M', Y' is 0. Float64 for
        integer input; a float input keeps its dtype.

    See Also
    --------
    cmyk_to_cmy : The inverse, ``C = C' (1 - K) + K``.

    References
    ----------
    .. [1] Lecture notes, section 2.7.1 (CMYK).
    .. [2] R. C. Gonzalez and R. E. Woods, *Digital Image Processing*, 4th ed.,
           section 6.2 (CMY to CMYK).

    Examples
    --------
    >>> cmy_to_cmyk([0.5, 0.75, 0.5]).tolist()
    [0.0, 0.5, 0.0, 0.5]
    """
    cmy = _fractions_in(cmy, "cmy")
    return _cmy_to_cmyk(_to_fractions(cmy)).astype(_result_dtype(cmy))


def cmyk_to_cmy(cmyk):
    """CMY from CMYK: ``C = C' (1 - K) + K`` (M, Y likewise), the inverse of :func:`cmy_to_cmyk`.

    Parameters
    ----------
    cmyk : (..., 4) array_like of float
        ``(C', M', Y', K)`` amounts in ``[0, 1]``.

    Returns
    -------
    cmy : (..., 3) ndarray, the input's float dtype (float64 for integers).

    Examples
    --------
    >>> cmyk_to_cmy([0.0, 0.5, 0.0, 0.5]).tolist()
    [0.5, 0.75, 0.5]
    """
    cmyk = _fractions_in(cmyk, "cmyk", channels=4)
    values = _to_fractions(cmyk)
    k = values[..., 3:]
    return (values[..., :3] * (1.0 - k) + k).astype(_result_dtype(cmyk))


# --- HSI ---------------------------------------------------------------------------------


def _rgb_to_hsi(rgb):
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    numerator = 0.5 * ((r - g) + (r - b))
    denominator = np.sqrt((r - g) ** 2 + (r - b) * (g - b))
    grey = denominator <= 1e-12
    cosine = np.clip(numerator / np.where(grey, 1.0, denominator), -1.0, 1.0)
    theta = np.degrees(np.arccos(cosine))
    hue = np.where(grey, 0.0, np.where(b <= g, theta, 360.0 - theta))
    hue = np.where(hue >= 360.0, 0.0, hue)
    total = r + g + b
    saturation = np.where(total > 0, 1.0 - 3.0 * np.minimum(np.minimum(r, g), b) / np.where(total > 0, total, 1.0),
                          0.0)
    return np.stack([hue, saturation, total / 3.0], axis=-1)


def rgb_to_hsi(rgb):
    """Hue, saturation and intensity of RGB colours (the HSI model, Figure 2.26).

    With R, G, B fractions in ``[0, 1]``:

    * ``I = (R + G + B) / 3``;
    * ``S = 1 - 3 min(R, G, B) / (R + G + B)`` (0 for black);
    * ``H = theta`` if ``B <= G`` else ``360 - theta``, where
      ``cos theta = ((R - G) + (R - B)) / 2 / sqrt((R - G)^2 + (R - B)(G - B))``;
      grey colours (R = G = B) have no hue and get ``H = 0``.

    Parameters
    ----------
    rgb : (..., 3) array_like
        RGB fractions in ``[0, 1]``; uint8 or uint16 are fractions of the dtype's maximum (other integers: TypeError).

    Returns
    -------
    hsi : (..., 3) ndarray
        ``(H, S, I)``: H in degrees in ``[0, 360)``, S and I in ``[0, 1]``.
        Float64 for integer input; a float input keeps its dtype.

    See Also
    --------
    hsi_to_rgb : The inverse.

    References
    ----------
    .. [1] Lecture notes, section 2.7.1 (hue, saturation) and Figure 2.26.
    .. [2] R. C. Gonzalez and R. E. Woods, *Digital Image Processing*, 4th ed.,
           section 6.2 (the HSI colour model).

    Examples
    --------
    >>> rgb_to_hsi([[0.0, 1.0, 1.0], [0.5, 0.5, 0.5]]).round(6).tolist()
    [[180.0, 1.0, 0.666667], [0.0, 0.0, 0.5]]
    """
    rgb = _fractions_in(rgb, "rgb")
    return _rgb_to_hsi(_to_fractions(rgb)).astype(_result_dtype(rgb))


def _hsi_sector(hue, saturation, intensity):
    """The (low, high, rest) channels of one 120-degree sector, hue measured from its start."""
    low = intensity * (1.0 - saturation)
    high = intensity * (1.0 + saturation * np.cos(np.radians(hue)) / np.cos(np.radians(60.0 - hue)))
    return low, high, 3.0 * intensity - (low + high)


def _hsi_to_rgb(hsi):
    hue, saturation, intensity = hsi[..., 0] % 360.0, hsi[..., 1], hsi[..., 2]
    sector = np.minimum(hue // 120.0, 2).astype(np.intp)
    low, high, rest = _hsi_sector(hue - 120.0 * sector, saturation, intensity)
    # Sector 0 (RG): B low, R high, G rest; sector 1 (GB): R low, G high, B rest; sector 2 (BR): G low, B high.
    r = np.choose(sector, [high, low, rest])
    g = np.choose(sector, [rest, high, low])
    b = np.choose(sector, [low, rest, high])
    return np.stack([r, g, b], axis=-1)


def hsi_to_rgb(hsi):
    """RGB from hue, saturation and intensity: the inverse of :func:`rgb_to_hsi`.

    The hue circle is cut into three 120-degree sectors. In the RG sector
    (``0 <= H < 120``): ``B = I (1 - S)``, ``R = I (1 + S cos H / cos(60 - H))``
    and ``G = 3 I - (R + B)``; in the GB sector the same with ``H - 120`` and
    the roles R -> G -> B moved on by one, in the BR sector with ``H - 240``.

    Parameters
    ----------
    hsi : (..., 3) array_like of float
        ``(H, S, I)``: H in degrees (any value, taken modulo 360), S and I in
        ``[0, 1]``. Combinations outside the RGB cube give channels outside
        ``[0, 1]``; they are returned, not clipped.

    Returns
    -------
    rgb : (..., 3) ndarray
        Float64 for integer input; a float input keeps its dtype.

    Examples
    --------
    >>> hsi_to_rgb([[120.0, 1.0, 1 / 3]]).round(12).tolist()
    [[0.0, 1.0, 0.0]]
    """
    hsi = as_channels(hsi, "hsi")
    for index, name in ((1, "saturation"), (2, "intensity")):
        channel = hsi[..., index]
        if channel.min() < 0 or channel.max() > 1:
            raise ValueError(f"hsi: the {name} channel must lie in [0, 1], "
                             f"got [{channel.min():g}, {channel.max():g}]")
    return _hsi_to_rgb(hsi.astype(np.float64)).astype(_result_dtype(hsi))


# --- chromaticity (2.11)-(2.14) -------------------------------------------------------------


def _trichromatic(tristimulus):
    total = tristimulus.sum(axis=-1, keepdims=True)
    safe = np.where(total > 0, total, 1.0)
    return np.where(total > 0, tristimulus / safe, 1.0 / 3.0)


def trichromatic_coefficients(tristimulus):
    """The trichromatic coefficients (2.11)-(2.13): each tristimulus value over their sum.

    ``x = X / (X + Y + Z)``, ``y = Y / (X + Y + Z)``, ``z = Z / (X + Y + Z)``,
    so that ``x + y + z = 1`` (2.14). A colour of no light at all
    (``X = Y = Z = 0``) has no chromaticity; it gets the equal-energy point
    ``(1/3, 1/3, 1/3)``.

    Parameters
    ----------
    tristimulus : (..., 3) array_like
        Non-negative tristimulus values ``(X, Y, Z)`` in any unit (the same for
        the three). The same formula gives the rgb chromaticity of ``(R, G, B)``.

    Returns
    -------
    xyz : (..., 3) ndarray
        ``(x, y, z)``; float64 for integer input, a float input keeps its dtype.

    See Also
    --------
    rgb_to_xyz : Tristimulus values of sRGB colours.

    References
    ----------
    .. [1] Lecture notes, section 2.7.1, equations (2.11)-(2.14).

    Examples
    --------
    >>> trichromatic_coefficients([2.0, 1.0, 1.0]).tolist()
    [0.5, 0.25, 0.25]
    """
    values = as_channels(tristimulus, "tristimulus")
    if values.min() < 0:
        raise ValueError(f"tristimulus values must not be negative, got {values.min():g}")
    return _trichromatic(values.astype(np.float64)).astype(_result_dtype(values))


# sRGB (IEC 61966-2-1) primaries and D65 white: linear RGB -> CIE XYZ.
SRGB_TO_XYZ = np.array([[0.412453, 0.357580, 0.180423],
                        [0.212671, 0.715160, 0.072169],
                        [0.019334, 0.119193, 0.950227]])


def _srgb_to_linear(values):
    return np.where(values > 0.04045, ((values + 0.055) / 1.055) ** 2.4, values / 12.92)


def rgb_to_xyz(rgb):
    """CIE XYZ tristimulus values of sRGB colours (D65 white), as ``skimage.color.rgb2xyz``.

    The sRGB gamma is undone first (``((v + 0.055) / 1.055) ** 2.4`` above
    0.04045, ``v / 12.92`` below), then the linear values are mixed by
    :data:`SRGB_TO_XYZ`. White ``(1, 1, 1)`` gives ``Y = 1``.

    Parameters
    ----------
    rgb : (..., 3) array_like
        sRGB fractions in ``[0, 1]``; uint8 or uint16 are fractions of the dtype's maximum (other integers: TypeError).

    Returns
    -------
    xyz : (..., 3) ndarray
        ``(X, Y, Z)``; float64 for integer input, a float input keeps its dtype.

    See Also
    --------
    trichromatic_coefficients : Chromaticity from these values.

    Examples
    --------
    >>> rgb_to_xyz([1.0, 1.0, 1.0]).round(4).tolist()
    [0.9505, 1.0, 1.0888]
    """
    rgb = _fractions_in(rgb, "rgb")
    linear = _srgb_to_linear(_to_fractions(rgb))
    return (linear @ SRGB_TO_XYZ.T).astype(_result_dtype(rgb))
