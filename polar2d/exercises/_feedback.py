"""Shared machinery of the self-checks: the :class:`Feedback` box and readers that turn
whatever a student typed into a number or an array without ever raising.

Every lesson module (``lesson1`` ... ``lesson5``) builds its checkers from these.
Numbers may also be typed as text, as in the apps' entry boxes (``"1/2"``, ``"0,5"``):
:func:`polar2d.entry.parse_entry` reads them.
"""

from __future__ import annotations

import html
import math
import numbers
import re
from collections.abc import Sequence
from typing import Any, Union

import numpy as np
import numpy.typing as npt

from ..entry import parse_entry
from ..style import ROLE

__all__ = [
    "Feedback",
    "without_lead_in",
    "not_answered",
    "is_placeholder",
    "contains_placeholder",
    "Number",
    "typed_decimals",
    "read_number",
    "read_array",
    "read_matrix",
    "rot",
    "close",
    "angle_close",
    "half_unit",
    "rounded_text",
    "Reading",
    "Case",
]


class Feedback:
    """The result of a self-check.

    Attributes
    ----------
    ok : bool
        True when the answer is right.
    answered : bool
        False while the placeholder (``...``) is still in place.
    message : str
        The feedback text shown to the student.

    ``bool(feedback)`` is ``feedback.ok``; in a notebook the object displays as its
    message (plain text, or a coloured box in JupyterLab).
    """

    _MARK = {"ok": "✔ Correct:", "wrong": "✘ Not yet:", "todo": "…"}
    _COLOUR = {"ok": ROLE["polar"], "wrong": ROLE["lerp"], "todo": ROLE["muted"]}  # Okabe-Ito

    def __init__(self, ok: object, message: object, answered: bool = True) -> None:
        self.ok = bool(ok)
        self.answered = bool(answered)
        self.message = str(message)
        if answered and not ok:  # the mark already says "Not yet"
            self.message = without_lead_in(self.message)

    @property
    def _kind(self) -> str:
        if not self.answered:
            return "todo"
        return "ok" if self.ok else "wrong"

    def __bool__(self) -> bool:
        return self.ok

    def __str__(self) -> str:
        return f"{self._MARK[self._kind]} {self.message}"

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        colour = self._COLOUR[self._kind]
        return (
            f'<div class="p2-feedback" style="border-left: 6px solid {colour}; '
            f'padding: 4px 10px; margin: 4px 0;">{html.escape(str(self))}</div>'
        )


#: a verdict a message may open with, which the mark "✘ Not yet:" already gives
_LEAD_IN = re.compile(
    r"(?:not quite|not there|not yet|not so|no|wrong|incorrect)\s*[.:;,!]\s*", re.I
)


def without_lead_in(message: str) -> str:
    """A wrong answer's message without a verdict that repeats its mark.

    The mark of a wrong answer is "✘ Not yet:"; a message that opens with "Not quite."
    (or "Not there.", "No,", "Wrong:" ...) would read "Not yet: Not quite." The opening
    verdict goes, and the sentence after it starts with a capital letter.

    Examples
    --------
    >>> without_lead_in("Not quite. Take the length of each column.")
    'Take the length of each column.'
    >>> without_lead_in("Not quite: check the formula.")
    'Check the formula.'
    >>> without_lead_in("No negative eigenvalue here.")  # a sentence, not a verdict
    'No negative eigenvalue here.'
    >>> without_lead_in("Not quite.")  # nothing after it: kept
    'Not quite.'
    """
    m = _LEAD_IN.match(message)
    rest = message[m.end() :] if m else ""
    if not rest:
        return message
    return rest[0].upper() + rest[1:]


# ---------------------------------------------------------------------------
# helpers: reading what a student typed, without ever raising
# ---------------------------------------------------------------------------


#: what a reader returns: ``(value, None)``, or ``(None, the Feedback that says why not)``
Reading = tuple[Any, Union[Feedback, None]]
#: one mistake (or the right answer) a checker knows: ``(test, ok, message)``, where
#: ``test`` is a value (met within a tolerance) or a predicate of the answer
Case = tuple[Any, bool, str]


def not_answered(what: str, placeholder: str) -> Feedback:
    return Feedback(
        False,
        f"Not answered yet: replace the ... in `{placeholder}` with {what}, "
        "then run the cell again.",
        answered=False,
    )


def is_placeholder(x: object) -> bool:
    return x is Ellipsis or x is None


def contains_placeholder(x: object) -> bool:
    """True for ``...`` or ``None`` anywhere in nested lists/tuples, e.g. ``[..., ...]``."""
    if is_placeholder(x):
        return True
    if isinstance(x, (list, tuple)):
        return any(contains_placeholder(v) for v in x)
    return False


class Number(float):
    """A number a student typed, with the decimals it was typed with.

    ``decimals`` is how many digits follow the decimal point as typed (``1.2`` -> 1,
    ``68`` -> 0), or None for an exact fraction (``"1/2"``) or a computed value with
    many digits: then the value is taken as precise. A checker uses it to tell a
    rounded answer from a wrong one.
    """

    decimals: int | None = None

    def __new__(cls, value: float, decimals: int | None = None) -> Number:
        obj = super().__new__(cls, value)
        obj.decimals = decimals
        return obj


# a plain decimal as typed: digits, an optional point (or comma) and more digits
_PLAIN = re.compile(r"[+-]?\d*(?:[.,](\d*))?")
# more decimals than this: computed in a cell, not typed by hand
_COMPUTED = 10


def typed_decimals(x: object) -> int | None:
    """How many decimals ``x`` was typed with (see :class:`Number`), or None.

    Examples
    --------
    >>> typed_decimals(1.2), typed_decimals(68), typed_decimals("0,25"), typed_decimals("1/3")
    (1, 0, 2, None)
    >>> typed_decimals(68.0), typed_decimals(1.1902899496825317)
    (0, None)
    """
    if isinstance(x, str):
        s = x.strip().replace("−", "-").replace(" ", "")
        m = _PLAIN.fullmatch(s)
        if m is None or not any(ch.isdigit() for ch in s):
            return None  # a fraction or an exponent: exact as typed
        return len(m.group(1) or "")
    if isinstance(x, (numbers.Integral, np.integer)):
        return 0
    try:
        text = repr(float(x))  # type: ignore[arg-type]  # whatever was typed: tried
    except (TypeError, ValueError):
        return None
    if "e" in text or "n" in text:  # 1e-05, inf, nan
        return None
    digits = text.split(".")[1] if "." in text else ""
    if digits == "0":
        return 0
    return None if len(digits) > _COMPUTED else len(digits)


def half_unit(v: object) -> float:
    """Half a unit in the last typed decimal of ``v`` (0 for a precise value)."""
    d = getattr(v, "decimals", None)
    return 0.0 if d is None else 0.5 * 10.0**-d


def rounded_text(v: Number, atol: float) -> str:
    """The message for an answer that is right only to the decimals it was typed with."""
    d = 0 if v.decimals is None else v.decimals  # (a rounded answer has its decimals)
    places = "a whole number" if d == 0 else f"{d} decimal{'s' if d > 1 else ''}"
    need = max(1, int(math.ceil(-math.log10(atol))))
    return (
        f"{_short(v)} agrees with the answer when both are rounded to {places}, but the "
        f"check wants it within ±{atol:g}: give {need} decimal{'s' if need > 1 else ''}, or "
        "compute it in a cell."
    )


def _short(v: Number) -> str:
    return f"{float(v):.{v.decimals}f}" if v.decimals is not None else f"{float(v):g}"


def read_number(x: Any, placeholder: str) -> Reading:
    """Return ``(value, None)`` or ``(None, Feedback)`` explaining what is wrong.

    The value is a :class:`Number`: it remembers the decimals it was typed with.
    """
    if is_placeholder(x):
        return None, not_answered("a number", placeholder)
    if isinstance(x, bool) or isinstance(x, np.bool_):
        return None, Feedback(False, "That is True/False; this question wants a number.")
    decimals = typed_decimals(x)
    if isinstance(x, str):  # as typed into an app's entry box: "1/2", "0,5", "-3"
        x, problem = _parse_text(x)
        if problem is not None:
            return None, problem
    if isinstance(x, numbers.Complex) and not isinstance(x, numbers.Real):
        return None, Feedback(False, "That is a complex number; the answer is a real number.")
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None, Feedback(False, f"Could not read {type(x).__name__} as a number.")
    if a.size != 1:
        return None, Feedback(
            False, f"That has {a.size} numbers (shape {a.shape}); the answer is one number."
        )
    v = float(a.reshape(()))
    if not math.isfinite(v):
        return None, Feedback(False, "That is NaN or infinite; the answer is a finite number.")
    return Number(v, decimals), None


def _parse_text(text: str) -> Reading:
    """Read a number typed as text, as the apps' entry boxes do (:func:`parse_entry`).

    Returns ``(value, None)`` or ``(None, Feedback)``.
    """
    if not text.strip():
        return None, Feedback(False, "That is empty text: type a number (no quotes needed).")
    value, problem = parse_entry(text)
    if problem is not None:
        return None, Feedback(
            False,
            f"Could not read {text.strip()!r} as a number: type a decimal such as 0.25 "
            "or a fraction such as 1/4.",
        )
    return value, None


def _parse_strings(x: Any) -> Reading:
    """Replace the text entries of nested lists/tuples by numbers (``"1/2"`` -> 0.5).

    Returns ``(x, None)`` or ``(None, Feedback)``.
    """
    if isinstance(x, str):
        return _parse_text(x)
    if isinstance(x, (list, tuple)):
        out: list[Any] = []
        for v in x:
            v, problem = _parse_strings(v)
            if problem is not None:
                return None, problem
            out.append(v)
        return out, None
    return x, None


def read_array(x: Any, shape: tuple[int, ...], placeholder: str, what: str) -> Reading:
    """Return ``(array, None)`` or ``(None, Feedback)``."""
    if is_placeholder(x):
        return None, not_answered(what, placeholder)
    if contains_placeholder(x):
        return None, not_answered(what, placeholder)
    if isinstance(x, str):
        return None, Feedback(
            False, f"That is one piece of text ({x!r}); type a list of numbers, e.g. {what}."
        )
    x, problem = _parse_strings(x)
    if problem is not None:
        return None, problem
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        return None, Feedback(False, f"Could not read that as numbers; the answer is {what}.")
    if len(shape) == 1 and a.ndim == 2 and 1 in a.shape and a.size == shape[0]:
        a = a.reshape(shape)  # typed as a column [[tx], [ty]] or a row [[tx, ty]]: the same
    if a.shape != shape:
        return None, Feedback(
            False, f"That has shape {a.shape}; the answer is {what} (shape {shape})."
        )
    if not np.isfinite(a).all():
        return None, Feedback(False, "That contains NaN or infinity.")
    return a, None


def read_matrix(M: npt.ArrayLike, name: str = "M") -> np.ndarray:
    a = np.asarray(M, dtype=float)
    if a.shape != (2, 2):
        raise ValueError(f"{name} must be a 2x2 matrix, got shape {a.shape}")
    return a


def rot(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s], [s, c]])


def check_answer(
    read: Reading,
    cases: Sequence[Case],
    otherwise: str,
    atol: float = 5e-3,
    rounding_from: int = 1,
) -> Feedback:
    """The :class:`Feedback` for an answer, from a table of the mistakes it may show.

    ``read`` is what :func:`read_number` or :func:`read_array` returned: a bad answer's
    feedback is passed on. Otherwise the first of ``cases``, ``(test, ok, message)``,
    that the value meets gives the feedback: ``test`` is a value (met within ``atol``:
    :func:`close` for a number, ``np.allclose`` for an array) or a predicate of the
    value. No case met: a number typed with at least ``rounding_from`` decimals that
    rounds like the right answer is told it was rounded too far (:func:`rounded_text`);
    otherwise ``otherwise``, the message of a wrong answer.
    """
    v, bad = read
    if bad is not None:
        return bad
    met = _first_case(v, cases, atol)
    if met is not None:
        return met
    right = [test for test, ok, _ in cases if ok and not callable(test) and np.ndim(test) == 0]
    d = getattr(v, "decimals", None)
    if right and d is not None and d >= rounding_from and close(v, right[0], half_unit(v)):
        return Feedback(False, rounded_text(v, atol))
    return Feedback(False, otherwise)


def _first_case(v: Any, cases: Sequence[Case], atol: float) -> Feedback | None:
    for test, ok, message in cases:
        if callable(test):
            met = test(v)
        elif np.ndim(v) == 0:
            met = close(v, test, atol)
        else:
            met = np.allclose(v, test, atol=atol)
        if met:
            return Feedback(ok, message)
    return None


def close(a: float, b: float, atol: float) -> bool:
    return bool(abs(a - b) <= atol)


def angle_close(a: float, b: float, atol: float) -> bool:
    """Angles equal modulo 2 pi (radians)."""
    d = (a - b + math.pi) % (2 * math.pi) - math.pi
    return bool(abs(d) <= atol)
