"""What a matrix may be, and how it is typed: the one set of rules (no widgets here).

- :func:`parse_entry` -- one number typed into an entry box;
- :func:`parse_matrix` -- a whole matrix typed as text (``"0, -1; 1, 0"``), the one
  grammar of the command line, the lecture slide and the deck (:data:`MATRIX_GRAMMAR`);
- :func:`matrix_message` -- why a matrix cannot be drawn (its shape, a non-finite
  entry, an entry beyond :data:`MAX_ENTRY`, a 3x3 that is not affine), or None; the
  apps' inputs, ``App.apply``, the scenes and the command line all ask it
  (:func:`checked_matrix` raises its message).

Every text is parsed with a bounded amount of work: an entry longer than
:data:`MAX_ENTRY_LENGTH`, or a matrix longer than :data:`MAX_MATRIX_TEXT`, is refused
unread, and a decimal exponent such as the one in ``1e100000000`` is handled as an
integer instead of being expanded digit by digit. A message quotes at most a few
dozen characters of what was typed.
"""

import re
from fractions import Fraction

import numpy as np

from ._validate import as_affine

__all__ = ["parse_entry", "parse_matrix", "matrix_message", "checked_matrix", "entry_message"]
__all__ += ["MAX_ENTRY_LENGTH", "MAX_MATRIX_TEXT", "MAX_ENTRY", "MATRIX_GRAMMAR"]

#: Longer entries are refused: no matrix entry a lesson asks for needs more.
MAX_ENTRY_LENGTH = 64
#: Longer matrix texts are refused unread: nine entries of the longest kind fit.
MAX_MATRIX_TEXT = 9 * (MAX_ENTRY_LENGTH + 4)
#: The largest matrix entry drawn (the apps' inputs, the command line, ``App.apply``).
MAX_ENTRY = 1e6
#: How a matrix is typed, in one line (the command line's help says it too).
MATRIX_GRAMMAR = (
    'rows separated by ";", entries by "," or spaces, e.g. "0, -1; 1, 0"; numpy style '
    '"[[0, -1], [1, 0]]" works too; an entry is a decimal (0.5, -2, 1e-3) or a '
    "fraction (1/2)"
)
_EXAMPLE = {(2, 2): '"0, -1; 1, 0"', (3, 3): '"1, 0, 2; 0, 1, 1; 0, 0, 1"'}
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


# --------------------------------------------------------------------------- matrices
def _shape_words(shapes):
    """``((2, 2), (3, 3))`` as ``"2x2 or 3x3 (affine)"``."""
    words = [f"{r}x{c}" + (" (affine)" if (r, c) == (3, 3) else "") for r, c in shapes]
    return " or ".join(words)


def _wrong_shape(name, shape, shapes, why):
    got = "x".join(str(n) for n in shape) if len(shape) == 2 else f"of shape {shape}"
    example = " or ".join(_EXAMPLE[s] for s in shapes if s in _EXAMPLE)
    reason = f" ({why})" if why else ""
    return f"{name} is {got}, but it must be {_shape_words(shapes)}{reason}: e.g. {example}."


def matrix_message(
    M, name="M", shapes=((2, 2), (3, 3)), max_entry=MAX_ENTRY, why=None, affine=True
):
    """Why ``M`` is not a matrix the pictures take, in one line; None when it is.

    Parameters
    ----------
    M : array_like
    name : str
        What the message calls it (``"M1"``).
    shapes : sequence of (int, int)
        The shapes taken; a 3x3 must be affine (last row ``0, 0, 1``).
    max_entry : float or None
        The largest entry taken (:data:`MAX_ENTRY`); None: any finite entry.
    why : str, optional
        Why only these shapes (said when the shape is wrong).
    affine : bool
        A 3x3 is a homogeneous affine matrix of the plane (last row ``0, 0, 1``);
        False: a linear map of space (the 3D view), any last row.

    Examples
    --------
    >>> matrix_message([[1, 0], [0, 1]]) is None
    True
    >>> matrix_message([[1e7, 0], [0, 1]], "M1")[:62]
    'M1 has an entry of 1e+07, larger than 1e+06: too large to draw'
    >>> matrix_message(np.eye(3), "M1", shapes=[(2, 2)], why="the slide blends 2x2 matrices")
    'M1 is 3x3, but it must be 2x2 (the slide blends 2x2 matrices): e.g. "0, -1; 1, 0".'
    >>> matrix_message([[1, 0, 0], [0, 1, 0], [1, 0, 1]], "A")
    'A must be affine: its last row must be [0, 0, 1], got [1.0, 0.0, 1.0]'
    """
    shapes = tuple(tuple(s) for s in shapes)
    try:
        A = np.asarray(M, dtype=float)
    except (TypeError, ValueError):
        return f"{name} must be a matrix of numbers, e.g. {_EXAMPLE[shapes[0]]}."
    if A.shape not in shapes:
        return _wrong_shape(name, A.shape, shapes, why)
    if not np.isfinite(A).all():
        return f"{name} has an entry that is not a finite number."
    big = float(np.abs(A).max(initial=0.0))
    if max_entry is not None and big > max_entry:
        return (
            f"{name} has an entry of {big:.3g}, larger than {max_entry:g}: too large to "
            f"draw (the pictures take entries up to {max_entry:g}). Scale the matrix down."
        )
    if A.shape == (3, 3) and affine:
        try:
            as_affine(A, name)
        except ValueError as err:
            return str(err)
    return None


def checked_matrix(
    M, name="M", shapes=((2, 2), (3, 3)), max_entry=MAX_ENTRY, why=None, affine=True
):
    """``M`` as a new float array, or a ValueError with :func:`matrix_message`'s words."""
    msg = matrix_message(M, name, shapes, max_entry, why, affine)
    if msg:
        raise ValueError(msg)
    return np.array(M, dtype=float)


def entry_message(M, name="M"):
    """Why ``M`` cannot be drawn for its entries (one not finite, or beyond
    :data:`MAX_ENTRY`), or None: :func:`matrix_message` of any shape.

    >>> entry_message([[1e7, 0], [0, 1]], "M1")[:62]
    'M1 has an entry of 1e+07, larger than 1e+06: too large to draw'
    >>> entry_message([[1e-9, 0], [0, 1e6]]) is None
    True
    """
    return matrix_message(M, name, shapes=[np.shape(M)], affine=False)


def parse_matrix(text, name="M", shapes=((2, 2), (3, 3)), why=None):
    """A matrix typed as text (:data:`MATRIX_GRAMMAR`), checked by :func:`matrix_message`.

    Returns a float array; raises ValueError with a one-line message that quotes at
    most a few dozen characters of ``text``.

    Examples
    --------
    >>> parse_matrix("1/2, 0; 0, 1").tolist()
    [[0.5, 0.0], [0.0, 1.0]]
    >>> parse_matrix("[[0, -1], [1, 0]]").tolist()
    [[0.0, -1.0], [1.0, 0.0]]
    >>> parse_matrix("1_000, 0; 0, 1", "M1")
    Traceback (most recent call last):
    ...
    ValueError: M1 m11: "1_000" is not a number.
    >>> parse_matrix("1 2; 3", "M1")
    Traceback (most recent call last):
    ...
    ValueError: M1: row 2 has 1 entry and row 1 has 2; every row needs as many.
    >>> parse_matrix("7" * 100_000, "M1")
    Traceback (most recent call last):
    ...
    ValueError: M1 is too long (100000 characters): type at most 612.
    """
    raw = "" if text is None else str(text)
    if len(raw) > MAX_MATRIX_TEXT:  # refused before any work on it
        raise ValueError(
            f"{name} is too long ({len(raw)} characters): type at most {MAX_MATRIX_TEXT}."
        )
    flat = raw.replace("],", ";").replace("[", " ").replace("]", " ").strip()
    rows = [r.strip() for r in flat.split(";")]
    if rows and rows[-1] == "" and len(rows) > 1:  # a trailing ";"
        rows = rows[:-1]
    if rows == [""]:
        raise ValueError(f"{name} is empty: type {MATRIX_GRAMMAR.split('; numpy')[0]}.")
    values: list[list[float | None]] = []
    for i, row in enumerate(rows, 1):
        cells = [c for c in re.split(r"[,\s]+", row) if c]
        if not cells:
            raise ValueError(f'{name}: row {i} is empty (two ";" in a row?).')
        numbers = []
        for j, cell in enumerate(cells, 1):
            value, err = parse_entry(cell, f"{name} m{i}{j}")
            if err:
                raise ValueError(err)
            numbers.append(value)
        if values and len(numbers) != len(values[0]):
            n, n0 = len(numbers), len(values[0])
            raise ValueError(
                f"{name}: row {i} has {n} entr{'y' if n == 1 else 'ies'} and row 1 has {n0}; "
                "every row needs as many."
            )
        values.append(numbers)
    return checked_matrix(values, name, shapes, why=why)
