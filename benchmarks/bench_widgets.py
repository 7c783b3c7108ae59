"""Kernel side: from setting a slider's value to the end of the figure's draw.

Issue 5, benchmark 1. For the knob explorer (``theta``) and the interpolation explorer
(``t``) of :mod:`polar2d.widgets`, in the same run:

* **ours** -- ``app.theta.value = v`` (or ``app.t.value``): the observer updates the
  artists in place; then the figure is drawn (``fig.canvas.draw()``; nothing more when
  the callback already drew synchronously). Timed on the canvas the notebooks get in a
  kernel, ipympl's (its ``draw`` renders with Agg and encodes the changed pixels as a
  PNG for the browser), and on the plain Agg canvas used outside a kernel.
* **the common way** -- an ``ipywidgets.interact``-style function under the inline
  backend: a new pyplot figure of the same size, the same panels and artists
  (drawn from scratch by the same plotting code), rendered to PNG the way the inline
  backend does (``bbox_inches="tight"``), then closed.

Median and 95th percentile over ``n`` changes (a drag across the slider's range).
Target: ours at most a third of the common way's median.

Run: ``MPLBACKEND=Agg .venv/bin/python benchmarks/bench_widgets.py [--n 60]``.
"""

from __future__ import annotations

import argparse
import io
import os
import statistics
import sys
import time

import numpy as np

try:
    from _common import format_table, summary_ms
except ImportError:  # imported as benchmarks.bench_widgets
    from benchmarks._common import format_table, summary_ms

TARGET = 1 / 3  # ours / common way, medians
N_DEFAULT = 60
COMMON = "common: interact + inline PNG"


def _values(app: str, n: int) -> np.ndarray:
    """A drag across the slider: ``n`` distinct values, none equal to the start value."""
    if app == "knob":
        return np.linspace(-175.0, 175.0, n) + 0.37  # degrees
    return np.linspace(0.0, 1.0, n + 1)[1:] - 0.5 / n  # t


# --------------------------------------------------------------------------- ours


def _explorer(app: str):
    """(widget app, its slider, figure view) from polar2d.widgets, built as in a lesson."""
    from polar2d import widgets

    if app == "knob":
        ex = widgets.knob_explorer()
        return ex, ex.theta, ex.figure
    ex = widgets.interp_explorer()
    return ex, ex.t, ex.figure


def ours_stepper(app: str, canvas: str):
    """A function ``step(v) -> seconds``: set the slider to v, until the end of the draw."""
    old = os.environ.get("POLAR2D_CANVAS")
    os.environ["POLAR2D_CANVAS"] = canvas
    try:
        ex, slider, view = _explorer(app)
    finally:
        if old is None:
            os.environ.pop("POLAR2D_CANVAS", None)
        else:
            os.environ["POLAR2D_CANVAS"] = old
    fig = view.fig
    got = type(fig.canvas).__module__
    if canvas == "ipympl" and "ipympl" not in got:
        raise RuntimeError(f"asked for an ipympl canvas, got {type(fig.canvas).__name__}")
    draws = [0]
    fig.canvas.mpl_connect("draw_event", lambda _e: draws.__setitem__(0, draws[0] + 1))
    fig.canvas.draw()  # the first draw (fonts, caches), as the page load does

    def step(v: float) -> float:
        before = draws[0]
        t0 = time.perf_counter()
        slider.value = float(v)
        if draws[0] == before:  # draw_idle only asked for a draw (ipympl): draw now
            fig.canvas.draw()
        dt = time.perf_counter() - t0
        if draws[0] == before:
            raise RuntimeError("setting the slider did not lead to a draw")
        _check_moved(app, ex, v)
        return dt

    return step


def _check_moved(app: str, ex, v: float) -> None:
    """Guard: the figure really followed the slider (else we timed nothing)."""
    view = ex.figure
    if app == "knob":
        assert abs(np.degrees(view.theta) - v) < 1e-6, (view.theta, v)
    else:
        assert abs(view.t - v) < 1e-9, (view.t, v)


# --------------------------------------------------------------------------- common way


def _print_png_inline(fig) -> bytes:
    """Render as the inline backend does after each interact call (tight bbox PNG)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight", facecolor="white")
    return buf.getvalue()


def common_stepper(app: str):
    """A function ``step(v) -> seconds`` of an interact-style callback that rebuilds."""
    import matplotlib.pyplot as plt

    from polar2d import plotting, widgets

    if app == "knob":
        M = widgets.knob_explorer().matrix.value

        def draw(fig, theta_deg):
            plotting.KnobFigure(M, np.radians(theta_deg), fig=fig)

    else:
        ex = widgets.interp_explorer()
        M0, M1 = ex.start.value, ex.end.value

        def draw(fig, t):
            plotting.InterpFigure(M0, M1, t, fig=fig)

    def f(v):
        fig = plt.figure(figsize=(8, 3.6), dpi=100)
        draw(fig, v)
        png = _print_png_inline(fig)
        plt.close(fig)
        return png

    f(_values(app, 2)[0])  # warm-up: imports, fonts

    def step(v: float) -> float:
        t0 = time.perf_counter()
        png = f(float(v))
        dt = time.perf_counter() - t0
        assert png[:8] == b"\x89PNG\r\n\x1a\n"
        return dt

    return step


# --------------------------------------------------------------------------- run


def run(n: int = N_DEFAULT) -> list[dict]:
    """Rows: the common way and ours (ipympl canvas, Agg canvas), for both apps.

    The ways are timed interleaved, one change of each in turn, so that load from other
    processes falls on all of them alike.
    """
    import matplotlib

    if matplotlib.get_backend().lower() != "agg":
        matplotlib.use("Agg")
    rows: list[dict] = []
    for app, label in (("knob", "knob explorer (θ)"), ("interp", "interp explorer (t)")):
        steppers = {}
        for way, make in (
            (COMMON, lambda app=app: common_stepper(app)),
            ("ours, ipympl canvas", lambda app=app: ours_stepper(app, "ipympl")),
            ("ours, agg canvas", lambda app=app: ours_stepper(app, "agg")),
        ):
            try:
                steppers[way] = make()
            except Exception as exc:
                rows.append({"app": label, "way": way, "note": f"failed: {exc!r}"[:140]})
        samples: dict[str, list[float]] = {way: [] for way in steppers}
        failed: dict[str, str] = {}
        for v in _values(app, n):
            for way, step in steppers.items():
                if way in failed:
                    continue
                try:
                    samples[way].append(step(float(v)))
                except Exception as exc:
                    failed[way] = f"failed: {exc!r}"[:140]
        common = samples.get(COMMON) if COMMON not in failed else None
        for way, ts in samples.items():
            if way in failed:
                rows.append({"app": label, "way": way, "note": failed[way]})
                continue
            row = {"app": label, "way": way, **summary_ms(ts), "n": len(ts)}
            if common:
                ratio = statistics.median(ts) / statistics.median(common)
                row["vs common"] = ratio
                if way != COMMON:
                    row["note"] = f"target <= {TARGET:.2f}: " + (
                        "met" if ratio <= TARGET else "MISSED"
                    )
            rows.append(row)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=N_DEFAULT, help="slider changes per case (60)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    rows = run(args.n)
    print(
        format_table(
            rows, "Kernel side: slider set -> end of figure draw (ms; vs common = medians)"
        )
    )
    print(f"({time.perf_counter() - t0:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
