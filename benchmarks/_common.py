"""Small helpers shared by the benchmark scripts: timing statistics and a text table.

A benchmark's ``run()`` returns *rows*: dicts whose keys become the table's columns
(the first row's keys first, in order; later rows may add keys). Values that are
floats are printed with three significant digits.
"""

from __future__ import annotations

import math
import os
import statistics
import time
from collections.abc import Callable, Iterable, Sequence


def percentile(values: Sequence[float], q: float) -> float:
    """The q-th percentile (0..100) of ``values``, linear between order statistics."""
    xs = sorted(values)
    if not xs:
        return math.nan
    pos = (len(xs) - 1) * q / 100.0
    lo, hi = math.floor(pos), math.ceil(pos)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


def summary_ms(samples_s: Sequence[float]) -> dict[str, float]:
    """Median and 95th percentile of timings in seconds, as milliseconds."""
    return {
        "median_ms": 1e3 * statistics.median(samples_s),
        "p95_ms": 1e3 * percentile(samples_s, 95),
    }


def time_repeats(fn: Callable[[], object], repeats: int, warmup: int = 1) -> list[float]:
    """Call ``fn`` ``warmup`` times untimed, then ``repeats`` times; seconds per call."""
    for _ in range(warmup):
        fn()
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def _fmt(v: object) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "-"
        if v == 0 or 0.01 <= abs(v) < 1e5:
            return f"{v:.3g}" if abs(v) < 100 else f"{v:.0f}"
        return f"{v:.3g}"
    return str(v)


def format_table(rows: Iterable[dict | Sequence], title: str | None = None) -> str:
    """Render rows (dicts, or sequences printed as they are) as an aligned text table."""
    rows = list(rows)
    dict_rows = [r for r in rows if isinstance(r, dict)]
    cols: list[str] = []
    for r in dict_rows:
        cols.extend(k for k in r if k not in cols)
    body = []
    for r in rows:
        if isinstance(r, dict):
            body.append([_fmt(r.get(c)) for c in cols])
        else:
            body.append([_fmt(v) for v in r])
    width = max([len(cols)] + [len(b) for b in body])
    header = cols + [""] * (width - len(cols))
    body = [b + [""] * (width - len(b)) for b in body]
    widths = [max(len(x) for x in col) for col in zip(header, *body, strict=True)]
    lines = []
    if title:
        lines.append(title)
    if cols:
        lines.append("  ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)).rstrip())
        lines.append("  ".join("-" * w for w in widths))
    for b in body:
        lines.append(
            "  ".join(
                x.rjust(w) if _numeric(x) else x.ljust(w) for x, w in zip(b, widths, strict=True)
            ).rstrip()
        )
    return "\n".join(lines)


def _numeric(s: str) -> bool:
    try:
        float(s.rstrip("x×"))
    except ValueError:
        return False
    return True


def _positive(v: object) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and v == v and v > 0


def missing_rows(
    rows: Iterable[dict], key: str, want: Iterable[str], measure: str, where: str = ""
) -> list[str]:
    """What is not a measurement: each of ``want`` needs a row whose ``key`` is it and
    whose ``measure`` is a positive number (not NaN, not missing).

    >>> missing_rows([{"app": "knob", "ms": 1.5}, {"app": "trs", "note": "failed"}],
    ...              "app", ["knob", "trs", "deck"], "ms")
    ['trs: no ms (failed)', 'deck: no row']
    """
    rows = [r for r in rows if isinstance(r, dict)]
    out = []
    for name in want:
        mine = [r for r in rows if r.get(key) == name]
        if not mine:
            out.append(f"{where}{name}: no row")
        elif not any(_positive(r.get(measure)) for r in mine):
            note = "; ".join(str(r["note"]) for r in mine if r.get("note"))
            out.append(f"{where}{name}: no {measure}" + (f" ({note})" if note else ""))
    return out


def load() -> str:
    """The load average (1, 5, 15 min) as a row writes it: ``"0.6, 2.5, 6.0"``."""
    return ", ".join(f"{x:.1f}" for x in os.getloadavg())
