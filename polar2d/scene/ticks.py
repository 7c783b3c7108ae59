"""Axes that follow the data: limits, a tick locator with a bounded count, short labels.

A matrix input takes entries from 1e-6 to 1e6, so a picture's data range can be
anything from 1e-6 to 1e12 (a determinant). Three rules keep every picture drawn in
bounded time and memory, whatever the range:

- :func:`ticks` places ticks at multiples of a "nice" step (1, 2 or 5 times a power
  of ten, as matplotlib's ``MaxNLocator`` chooses them) and never more than
  :data:`MAX_TICKS` on an axis: a step that would give more is widened;
- :func:`nice_limit` rounds a half-width up to two or three significant digits, and
  lets go of its minimum room when the data is far smaller than it;
- :func:`reference_scale` says by what power of ten a fixed-size reference (the
  unit F, the unit circle) is drawn beside shapes that are more than :data:`RESCALE`
  times larger or smaller than it; the picture says so (:func:`rescaled_text`).

Within the lessons' range (entries up to about 10) these give the limits and ticks
the pictures have always had.

Examples
--------
>>> ticks((-1.2, 1.2), tick_step(1.2))
(-1.0, -0.5, 0.0, 0.5, 1.0)
>>> ticks((-1.12e6, 1.12e6), tick_step(1.12e6))
(-1000000.0, -500000.0, 0.0, 500000.0, 1000000.0)
>>> len(ticks((0.0, 1e12), 1.0))  # a step far too small is widened
11
>>> tick_labels((-1e6, -5e5, 0.0, 5e5, 1e6))
['-1e6', '-5e5', '0', '5e5', '1e6']
>>> tick_labels((-1.5, -1.0, 0.0, 0.5))
['-1.5', '-1', '0', '0.5']
>>> float(nice_limit(1000.0)), float(nice_limit(1e-6))
(1120.0, 1.5e-06)
>>> float(reference_scale(2500.0)), float(reference_scale(50.0)), float(reference_scale(3e-6))
(1000.0, 1.0, 1e-06)
"""

from collections.abc import Iterable

import numpy as np

__all__ = [
    "MAX_TICKS",
    "RESCALE",
    "nice_at_least",
    "tick_step",
    "ticks",
    "tick_labels",
    "short_number",
    "nice_limit",
    "nice_range",
    "reference_scale",
    "rescaled_text",
]

#: the most ticks on one axis
MAX_TICKS = 12
#: shapes this many times larger or smaller than a fixed-size reference: draw it rescaled
RESCALE = 100.0
#: the smallest half-width a picture shows (data below it is a speck, as it should be)
_TINY = 1e-100


def nice_at_least(x: float) -> float:
    """The smallest "nice" number (1, 2 or 5 times a power of ten) that is >= ``x`` > 0."""
    x = float(x)
    base = 10.0 ** np.floor(np.log10(x))
    for m in (1.0, 2.0, 5.0, 10.0):
        if m * base >= x * (1.0 - 1e-9):
            return float(m * base)
    return float(10.0 * base)  # pragma: no cover - 10 * base >= x always


def tick_step(half: float) -> float:
    """The tick step of an axis that spans ``-half .. half``: about four ticks each side.

    The lessons' steps (0.5, 1, 2, 5 up to a half-width of 25) as they have always
    been; beyond them the smallest nice step with at most four ticks on each side,
    or two where the labels are written ``5e5`` (they are longer).
    """
    half = abs(float(half))
    if 0.5 <= half <= 25.0:
        return 0.5 if half <= 1.6 else (1.0 if half <= 4 else 2.0 if half <= 8 else 5.0)
    if not np.isfinite(half) or half == 0.0:
        return 1.0
    return nice_at_least(half / (4.0 if 1e-2 <= half < 1e4 else 2.5))


def _clean(v: float) -> float:
    """A tick value without float noise (0.30000000000000004 -> 0.3) and without -0."""
    return float(f"{v:.12g}") + 0.0


def ticks(lim: Iterable[float], step: float, most: int = MAX_TICKS) -> tuple[float, ...]:
    """Multiples of ``step`` inside ``lim`` = (lo, hi): at most ``most`` of them.

    A step that would put more than ``most`` ticks on the axis is widened to the
    smallest nice step that does not; non-finite limits get no ticks.
    """
    lo, hi = (float(v) for v in lim)
    step = float(step)
    if not (np.isfinite(lo) and np.isfinite(hi) and np.isfinite(step)) or hi < lo or step <= 0:
        return ()
    if (hi - lo) / step >= most:  # too many: the smallest nice step that gives few enough
        step = max(step, nice_at_least((hi - lo) / (most - 1)))
    k0, k1 = int(np.ceil(lo / step - 1e-9)), int(np.floor(hi / step + 1e-9))
    digits = max(0, 12 - int(np.floor(np.log10(step))))  # float noise goes, the step stays
    return tuple(float(round(k * step, digits)) + 0.0 for k in range(k0, k1 + 1))


def short_number(x: float, digits: int = 2, strip: bool = True) -> str:
    """``x`` as a short mantissa and exponent: ``2.5e6``, ``-5e-7``, ``1.41e12``.

    ``digits`` digits after the mantissa's point; ``strip`` drops trailing zeros
    (a tick label), ``strip=False`` keeps them (a readout: ``2.500e5``).
    """
    x = float(x)
    if x == 0.0:
        return "0"
    mantissa, exponent = f"{x:.{digits}e}".split("e")
    if strip and "." in mantissa:
        mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}e{int(exponent)}"


def tick_labels(values: Iterable[float], fmt: str = "{:g}") -> list[str]:
    """The labels of one axis: ``fmt`` of each value, numbers kept short.

    Where ``fmt`` holds ``{:g}`` and the axis reaches 10000 or has a tick below
    0.001, every label is written as :func:`short_number` (``5e5``, not ``500000``):
    they stay short enough to read from the back of a lecture hall. Other formats
    (a log axis's ``$10^{k}$``) are used as they are.
    """
    values = [float(v) + 0.0 for v in values]
    if "{:g}" not in fmt:
        return [fmt.format(v) for v in values]
    big = max((abs(v) for v in values), default=0.0)
    small = min((abs(v) for v in values if v), default=1.0)
    labels = [fmt.format(v) for v in values]
    if big < 1e4 and small >= 1e-3 and len(set(labels)) == len(labels):
        return labels
    for digits in range(2, 16):  # more digits only where two labels would read the same
        labels = [fmt.replace("{:g}", "{}").format(short_number(v, digits)) for v in values]
        if len(set(labels)) == len(labels):
            break
    return labels


def nice_limit(r: float, step: float = 0.5, minimum: float = 1.2) -> float:
    """A half-width with room to spare (12 %), rounded up: limits rarely change.

    Up to ``1000 * step`` it is rounded up to ``step``, as the lessons' pictures have
    always been; beyond, to two or three significant digits. When the data is more
    than :data:`RESCALE` times smaller than ``minimum``, the half-width follows the
    data (a picture of a tiny shape shows the shape, not an empty frame round a speck).
    """
    r = float(r) * 1.12
    if 0.0 < r * RESCALE < minimum:
        minimum = _TINY
    r = max(r, minimum)
    k = int(np.floor(np.log10(r / step)))
    q = step * 10.0 ** (k - 2) if k >= 3 else (step * 10.0**k if k < 0 else step)
    return _clean(q * np.ceil(r / q - 1e-9))


def nice_range(lo: float, hi: float, quantum: float = 0.25) -> tuple[float, float]:
    """``(lo, hi)`` widened to multiples of ``quantum`` and to take in 0 (a plot of det).

    ``quantum`` shrinks by powers of ten when the data is more than :data:`RESCALE`
    times smaller than it, so a range of 1e-12 is not drawn as a flat line.

    >>> nice_range(0.3, 1.9), nice_range(2e-12, 1e-12)
    ((0.0, 2.0), (0.0, 2e-12))
    """
    lo, hi = float(lo), float(hi)
    if not (np.isfinite(lo) and np.isfinite(hi)):
        raise ValueError(f"cannot draw the range {lo:g} .. {hi:g}: it is not finite")
    lo, hi = min(lo, hi), max(lo, hi)
    size = max(abs(lo), abs(hi))
    if 0.0 < size * RESCALE < quantum:
        quantum *= 10.0 ** np.floor(np.log10(max(size, _TINY) / quantum))
    return (
        _clean(min(0.0, np.floor(lo / quantum) * quantum)),
        _clean(max(np.ceil(hi / quantum) * quantum, quantum)),
    )


def reference_scale(size: float, ref: float = 1.0) -> float:
    """The power of ten to draw a reference of size ``ref`` at, beside shapes of ``size``.

    1 while the two are within a factor :data:`RESCALE` of each other (the reference
    is drawn true to size); otherwise the largest power of ten that does not make the
    reference larger than the shapes, so both can be seen.
    """
    size, ref = abs(float(size)), abs(float(ref))
    if not (size > 0.0 and ref > 0.0 and np.isfinite(size / ref)):
        return 1.0
    ratio = max(size, _TINY) / ref
    if 1.0 / RESCALE <= ratio <= RESCALE:
        return 1.0
    return float(10.0 ** np.floor(np.log10(ratio)))


def rescaled_text(what: str, factor: float, why: bool = True) -> str:
    """What a panel says under a reference drawn ``factor`` times its size.

    >>> rescaled_text("F, R(θ)F", 1e6)
    'F, R(θ)F\\ndrawn ×1e6 to be seen'
    >>> rescaled_text("F", 1e-3), rescaled_text("circle", 1e-3, why=False)
    ('F\\ndrawn ×1e-3 to fit', 'circle ×1e-3')
    """
    if not why:
        return f"{what} ×{short_number(factor)}"
    return f"{what}\ndrawn ×{short_number(factor)} {'to be seen' if factor > 1 else 'to fit'}"
