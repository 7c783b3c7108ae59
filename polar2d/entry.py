"""Parsing what a student types into a matrix entry box (no widgets here).

Every entry is parsed with a bounded amount of work: an entry longer than
:data:`MAX_ENTRY_LENGTH` is refused unread, and a decimal exponent such as the one in
``1e100000000`` is handled as an integer instead of being expanded digit by digit.
"""

import re
from fractions import Fraction

__all__ = ["parse_entry", "MAX_ENTRY_LENGTH"]

#: Longer entries are refused: no matrix entry a lesson asks for needs more.
MAX_ENTRY_LENGTH = 64
# A message quotes at most this many characters of what was typed.
_ECHO_LENGTH = 24
# a decimal number: sign, digits with an optional point, optional exponent
_DECIMAL = re.compile(r"([+-]?)(\d+\.?\d*|\.\d+)(?:[eE]([+-]?\d+))?")
# |value| >= 10^_TOO_LARGE_EXP is beyond float64 (1.8e308) whatever the digits
_TOO_LARGE_EXP = 310
_NON_FINITE = {"nan", "inf", "infinity"}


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
    >>> parse_entry("1e400/1", "m22")
    (None, 'm22: "1e400/1" is too large: floats end near 1.8e308.')
    >>> parse_entry("7" * 1000, "m11")
    (None, 'm11 is too long (1000 characters): type at most 64.')
    """
    raw = "" if text is None else str(text)
    if len(raw) > 4 * MAX_ENTRY_LENGTH:  # refused before any work on it
        return (
            None,
            f"{name} is too long ({len(raw)} characters): type at most {MAX_ENTRY_LENGTH}.",
        )
    s = raw.strip().replace("−", "-").replace(" ", "")
    if not s:
        return None, f"{name} is empty: type a number such as 0.5."
    if len(s) > MAX_ENTRY_LENGTH:
        return None, f"{name} is too long ({len(s)} characters): type at most {MAX_ENTRY_LENGTH}."
    quoted = f'"{_echo(raw.strip())}"'
    if s.count(",") == 1 and "." not in s:
        s = s.replace(",", ".")
    parts = s.split("/")
    if len(parts) > 2:
        return None, f"{name}: {quoted} is not a number."
    if any(p.lower().lstrip("+-") in _NON_FINITE for p in parts):
        return None, f"{name}: {quoted} is not a finite number."
    numbers = [_decimal(p) for p in parts]
    if None in numbers:
        return None, f"{name}: {quoted} is not a number."
    (m, e) = numbers[0]
    if len(numbers) == 2:
        m2, e2 = numbers[1]
        if m2 == 0:
            return None, f"{name}: {quoted} divides by zero."
        m, e = m / m2, e - e2
    if m == 0:
        return 0.0, None
    # |m| is between 10^-128 and 10^128 (at most 64 digits each side of the slash), so
    # the exponent alone says when the value is surely out of range
    if e > _TOO_LARGE_EXP + 128:
        return None, f"{name}: {quoted} is too large: floats end near 1.8e308."
    if e < -(_TOO_LARGE_EXP + 128 + 330):
        return 0.0, None  # below the smallest float (5e-324): rounds to zero, as float() does
    try:
        value = float(m * Fraction(10) ** e)
    except OverflowError:
        return None, f"{name}: {quoted} is too large: floats end near 1.8e308."
    return value, None


def _decimal(text):
    """``(mantissa, exponent)`` with ``value = mantissa * 10**exponent``, or None."""
    match = _DECIMAL.fullmatch(text)
    if match is None:
        return None
    sign, digits, exponent = match.groups()
    mantissa = Fraction(digits)  # at most MAX_ENTRY_LENGTH digits: cheap
    return (-mantissa if sign == "-" else mantissa), int(exponent or 0)


def _echo(text):
    """`text` as quoted in a message: cut to _ECHO_LENGTH characters."""
    return text if len(text) <= _ECHO_LENGTH else text[: _ECHO_LENGTH - 1] + "…"
