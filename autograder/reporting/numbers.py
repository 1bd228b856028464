"""How points are printed: rounded to hundredths, without float noise.

>>> points(4.640000000000001)
'4.64'
>>> points(10.0), points(0.5), points(-0.0), points(None)
('10', '0.5', '0', '-')
"""
from __future__ import annotations


def points(value: float | None) -> str:
    """``value`` rounded to two decimals, trailing zeros dropped ('-' for no value)."""
    if value is None:
        return "-"
    text = f"{round(float(value), 2):.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text
