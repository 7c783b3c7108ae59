"""Parsing what a student types into a matrix entry box (no widgets here)."""

from fractions import Fraction

import numpy as np

__all__ = ["parse_entry"]


def parse_entry(text, name="entry"):
    """Parse one matrix entry typed by a student.

    Accepts decimals (``0.5``, ``-2``, ``1e-3``, a decimal comma ``0,5``, a Unicode
    minus) and fractions ``p/q``. Returns ``(value, None)`` or ``(None, message)``.

    Examples
    --------
    >>> parse_entry(" 1/4 ")
    (0.25, None)
    >>> parse_entry("0,5")
    (0.5, None)
    >>> parse_entry("1.5x", "m12")
    (None, 'm12: "1.5x" is not a number.')
    >>> parse_entry("nan", "m11")
    (None, 'm11: "nan" is not a finite number.')
    >>> parse_entry("", "m21")
    (None, 'm21 is empty: type a number such as 0.5.')
    """
    raw = "" if text is None else str(text)
    s = raw.strip().replace("−", "-").replace(" ", "")
    if not s:
        return None, f"{name} is empty: type a number such as 0.5."
    if s.count(",") == 1 and "." not in s:
        s = s.replace(",", ".")
    try:
        if "/" in s:
            num, den = s.split("/")
            value = float(Fraction(num)) / float(Fraction(den))
        else:
            value = float(s)
    except (ValueError, ZeroDivisionError, OverflowError):
        if "/" in s and s.split("/")[-1].strip("0.+-") == "":
            return None, f'{name}: "{raw.strip()}" divides by zero.'
        return None, f'{name}: "{raw.strip()}" is not a number.'
    if not np.isfinite(value):
        return None, f'{name}: "{raw.strip()}" is not a finite number.'
    return float(value), None
