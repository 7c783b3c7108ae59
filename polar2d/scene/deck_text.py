"""How the deck's captions write numbers and matrices, and the area's zeros they name.

Every number a caption states is computed from the slide's own model at the moment the
caption is written (:mod:`polar2d.scene.slides`): the same functions give the readouts
beside it. This module only writes those numbers down (:func:`num`, :func:`matrix_name`)
and finds where a blend's area vanishes or peaks from three of its values
(:func:`blend_zeros`, :func:`blend_least`): the area of a 2x2 blend, naive or polar, is a
quadratic in t, so its values at t = 0, 1/2 and 1 fix it.
"""

import numpy as np
import numpy.typing as npt

from ..polar import is_rotation, polar
from ..rotation import angle
from .ticks import short_number

__all__ = ["num", "matrix_name", "turn_of", "blend_zeros", "blend_least", "MINUS"]

#: the minus sign the captions write (U+2212), as the lecture's notes do
MINUS = "\N{MINUS SIGN}"


def num(x: float, digits: int = 3) -> str:
    """``x`` to ``digits`` decimals, trailing zeros dropped, with a true minus sign.

    >>> num(0.5), num(-0.96), num(1.0154), num(-0.0001), num(26.565051, 2), num(2e6)
    ('0.5', '−0.96', '1.015', '0', '26.57', '2e6')
    """
    x = float(x)
    if abs(x) >= 1e4:
        text = short_number(x, digits, strip=True)
    else:
        text = f"{x:.{digits}f}"
        if "." in text:
            text = text.rstrip("0").rstrip(".")
        if text in ("-0", ""):
            text = "0"
    return text.replace("-", MINUS)


def turn_of(M: npt.ArrayLike) -> tuple[float, float] | None:
    """``(c, degrees)`` where ``M = c R(phi)`` with ``c > 0`` (a 2x2 scaled turn, by
    :func:`polar2d.is_rotation` of ``M / c``), else None.

    >>> turn_of([[0, -2], [2, 0]]), turn_of([[1, 1], [0, 1]])
    ((2.0, 90.0), None)
    """
    A = np.asarray(M, dtype=float)
    if A.shape != (2, 2):
        return None
    c = float(np.hypot(A[0, 0], A[1, 0]))
    if not (np.isfinite(c) and c > 0) or not is_rotation(A / c):
        return None
    return c, float(np.degrees(angle(A / c)))


def _is_one(x: float) -> bool:
    return abs(x - 1.0) < 1e-12


def matrix_name(M: npt.ArrayLike, fallback: str | None = None) -> str:
    """A short name of a 2x2 matrix for a caption: ``I``, ``R(90°)``, ``2·R(90°)``,
    ``R(60°) diag(1.5, 0.6)`` (its polar S diagonal), or its entries; ``fallback``
    (``"M1"``) instead of entries longer than 20 characters.

    >>> matrix_name(np.eye(2)), matrix_name([[0, -2], [2, 0]]), matrix_name([[1, 1], [0, 1]])
    ('I', '2·R(90°)', '[[1, 1], [0, 1]]')
    """
    A = np.asarray(M, dtype=float)
    turn = turn_of(A)
    if turn is not None:
        c, phi = turn
        if abs(phi) < 1e-9:
            return "I" if _is_one(c) else f"{num(c)} I"
        rot = f"R({num(phi, 2)}°)"
        return rot if _is_one(c) else f"{num(c)}·{rot}"
    R, S = polar(A)
    if abs(S[0, 1]) <= 1e-12 * float(np.abs(S).max()):
        phi = float(np.degrees(angle(R)))
        diag = f"diag({num(S[0, 0])}, {num(S[1, 1])})"
        return diag if abs(phi) < 1e-9 else f"R({num(phi, 2)}°) {diag}"
    text = "[[{}, {}], [{}, {}]]".format(*(num(v) for v in A.ravel()))
    return fallback if fallback and len(text) > 20 else text


def _quadratic(f0: float, fh: float, f1: float) -> tuple[float, float, float]:
    """``(a, b, c)`` of ``a t² + b t + c`` through ``(0, f0), (1/2, fh), (1, f1)``."""
    return 2.0 * f1 - 4.0 * fh + 2.0 * f0, 4.0 * fh - f1 - 3.0 * f0, float(f0)


def blend_zeros(f0: float, fh: float, f1: float) -> list[float]:
    """The t in [0, 1] where a blend's area vanishes, from its areas at t = 0, 1/2, 1.

    >>> blend_zeros(1.0, 0.0, 1.0)  # half a turn: (1 - 2t)^2
    [0.5]
    >>> blend_zeros(1.0, 0.5, 1.0)  # a quarter turn never vanishes
    []
    """
    a, b, c = _quadratic(f0, fh, f1)
    scale = max(abs(f0), abs(fh), abs(f1), 1e-300)
    if abs(a) <= 1e-12 * scale:
        roots = [] if abs(b) <= 1e-12 * scale else [-c / b]
    else:
        disc = b * b - 4.0 * a * c
        if -1e-12 * max(b * b, abs(4.0 * a * c)) < disc < 0:
            disc = 0.0  # a double root, rounded below 0
        if disc < 0:
            return []
        r = float(np.sqrt(disc))
        roots = sorted({(-b - r) / (2.0 * a), (-b + r) / (2.0 * a)})
    return [min(max(float(t), 0.0), 1.0) for t in roots if -1e-12 <= t <= 1.0 + 1e-12]


def blend_least(f0: float, fh: float, f1: float) -> float:
    """The t in [0, 1] where a blend's area is least (see :func:`blend_zeros`).

    >>> blend_least(1.0, 0.5, 1.0), blend_least(1.0, 2.0, 4.0)
    (0.5, 0.0)
    """
    a, b, c = _quadratic(f0, fh, f1)
    ts = [0.0, 1.0]
    if a > 0 and 0.0 < -b / (2.0 * a) < 1.0:
        ts.append(-b / (2.0 * a))
    return float(min(ts, key=lambda s: a * s * s + b * s + c))
