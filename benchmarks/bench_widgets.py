"""Kernel side: one slider step of each app, from setting the value to the last message.

Round 2 (issue 8): the apps of :mod:`polar2d.apps` paint on an ipycanvas MultiCanvas.
A step is ``app.theta.value = v`` (or ``app.t.value``): the observer runs the
mathematics, updates the scene and generates the canvas commands for the live layer
(one ``hold_canvas`` message of binary point arrays). That is what is timed here, in
this process, with no kernel: every message the widgets would send is serialised as
the kernel would (``json.dumps`` of the message, buffers counted) and dropped, so the
time includes serialising and the bytes column says what would cross to the browser.

Cases, timed interleaved (one step of each in turn, so that load from other processes
falls on all alike), over ``n`` steps (a drag across the slider's range):

* every app of the registry (:data:`polar2d.apps.APPS`) along its own sweep
  (``app.apply`` of each step of ``app.sweep_frames``; an app with one matrix gets it
  nudged), and the knob's θ, the interp's t and the slide's θ sliders set as the
  browser sets them;
* **the old ipympl figures**, from ``polar2d/plotting.py`` as of ``OLD_PLOTTING_COMMIT``:
  ``KnobFigure.update(theta=...)`` / ``InterpFigure.update(t=...)`` on an ipympl canvas,
  then ``canvas.draw()`` -- round 1's blitting draw, Agg render and PNG diff included
  (round 1's "ours, ipympl canvas").

Run: ``MPLBACKEND=Agg .venv/bin/python benchmarks/bench_widgets.py [--n 60]``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

try:
    from _common import format_table, missing_rows, summary_ms
except ImportError:  # imported as benchmarks.bench_widgets
    from benchmarks._common import format_table, missing_rows, summary_ms

N_DEFAULT = 60


class Wire:
    """Counts what ``ipywidgets.Widget._send`` would put on the wire (and serialises it)."""

    def __init__(self):
        import ipywidgets

        self.bytes = 0
        self.messages = 0
        self._orig = ipywidgets.Widget._send
        wire = self

        def _send(widget, msg, buffers=None):
            wire.messages += 1
            wire.bytes += len(json.dumps(msg, default=str))
            for b in buffers or ():
                wire.bytes += memoryview(b).nbytes
            return wire._orig(widget, msg, buffers)

        ipywidgets.Widget._send = _send

    def close(self):
        import ipywidgets

        ipywidgets.Widget._send = self._orig


def _degrees(n):
    return np.linspace(-175.0, 175.0, n) + 0.37


def _ts(n):
    return np.linspace(0.0, 1.0, n + 1)[1:] - 0.5 / n


def _app(name):
    from polar2d.apps import APPS

    return APPS[name].factory_function()()


def _slider_case(name, slider, values, check):
    """A ``step(i)`` that sets ``app.<slider>.value`` to ``values[i]`` (and checks it)."""
    app = _app(name)
    widget = getattr(app, slider)

    def step(i):
        v = float(values[i])
        before = app.live.paints["live"]
        t0 = time.perf_counter()
        widget.value = v
        dt = time.perf_counter() - t0
        if app.live.paints["live"] == before:
            raise RuntimeError("the step did not paint")
        check(app, v)
        return dt

    return step


def _sweep_case(name, n):
    """A ``step(i)`` that moves a registered app along its own sweep (``app.apply``).

    An app with no sweep (one matrix) gets its first matrix of the state nudged instead.
    """
    app = _app(name)
    frames = [changes for _, changes in app.sweep_frames(n)]
    if frames == [{}]:
        key = next(k for k, v in app.state().items() if np.ndim(v) == 2)
        M = np.array(app.state()[key], dtype=float)
        frames = [
            {key: M + np.array([[0.3 * np.sin(a), 0.0], [0.0, 0.2 * np.cos(a)]])}
            for a in np.linspace(0, 2 * np.pi, n, endpoint=False) + 0.1
        ]

    def step(i):
        changes = frames[i % len(frames)]
        before = app.live.paints["live"]
        t0 = time.perf_counter()
        ok = app.apply(**changes)
        dt = time.perf_counter() - t0
        if not ok or app.live.paints["live"] == before:
            raise RuntimeError(f"the step did not paint: {app.message.value}")
        return dt

    return step


# The last commit whose polar2d/plotting.py has round 1's KnobFigure and InterpFigure
# (the view-layer rewrite kept them for a while; the file is gone since issue 14): read
# with ``git show``.
OLD_PLOTTING_COMMIT = "436e36d147b57947897dd1e2a86ffdd6e38cba1a"
_OLD = {}


def _old_plotting():
    """(module with KnobFigure and InterpFigure, where it came from)."""
    if "mod" not in _OLD:
        import importlib.util
        import subprocess
        from pathlib import Path

        repo = Path(__file__).resolve().parents[1]
        src = subprocess.run(
            ["git", "show", f"{OLD_PLOTTING_COMMIT}:polar2d/plotting.py"],
            cwd=repo,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        name = "polar2d._bench_round1_plotting"
        spec = importlib.util.spec_from_loader(name, loader=None)
        mod = importlib.util.module_from_spec(spec)
        mod.__package__ = "polar2d"
        sys.modules[name] = mod
        exec(
            compile(src, f"<{OLD_PLOTTING_COMMIT[:7]}:polar2d/plotting.py>", "exec"), mod.__dict__
        )
        _OLD["mod"] = mod
    return _OLD["mod"], f"plotting.py at {OLD_PLOTTING_COMMIT[:7]}"


def _old_case(kind, n):
    """Round 1's figure on an ipympl canvas: update the artists, then draw (blitting)."""
    plotting, _where = _old_plotting()
    from polar2d.presets import PRESETS

    if kind == "knob":
        fig = plotting.KnobFigure(PRESETS["rotation + stretch"], 0.0, canvas="ipympl")
        values = _degrees(n)

        def update(i):
            fig.update(theta=np.radians(values[i]))
    else:
        fig = plotting.InterpFigure(np.eye(2), PRESETS["rotation 90°"], 0.0, canvas="ipympl")
        values = _ts(n)

        def update(i):
            fig.update(t=float(values[i]))

    canvas = fig.fig.canvas
    if "ipympl" not in type(canvas).__module__:
        raise RuntimeError(f"asked for an ipympl canvas, got {type(canvas).__name__}")
    draws = [0]
    canvas.mpl_connect("draw_event", lambda _e: draws.__setitem__(0, draws[0] + 1))
    canvas.draw()  # the first, full draw, as the page load does

    def step(i):
        before = draws[0]
        t0 = time.perf_counter()
        update(i)
        if draws[0] == before:
            canvas.draw()
        dt = time.perf_counter() - t0
        if draws[0] == before:
            raise RuntimeError("no draw happened")
        return dt

    return step


def _cases(n):
    """Every registered app along its own sweep, the slider cases that round 2 measured
    (a value set on the widget, the way the browser sets it), and round 1's figures."""
    from polar2d.apps import APPS

    deg, ts = _degrees(n), _ts(n)

    def knob_ok(app, v):
        assert abs(np.degrees(app.model.theta) - v) < 1e-6

    def t_ok(app, v):
        assert abs(app.model.t - v) < 1e-9

    def lec_theta_ok(app, v):
        assert abs(np.degrees(app.model.knob.theta) - v) < 1e-6

    cases = {
        "knob explorer θ slider": lambda: _slider_case("knob", "theta", deg, knob_ok),
        "knob: old KnobFigure, ipympl draw": lambda: _old_case("knob", n),
        "interp explorer t slider": lambda: _slider_case("interp", "t", ts, t_ok),
        "interp: old InterpFigure, ipympl draw": lambda: _old_case("interp", n),
        "lecture demo θ slider": lambda: _slider_case("lecture", "theta", deg, lec_theta_ok),
    }
    for name, cls in APPS.items():
        cases[sweep_case_name(name, cls)] = lambda name=name: _sweep_case(name, n)
    return cases


def sweep_case_name(name: str, cls) -> str:
    return f"{name} sweep ({cls.sweep_what})"


def run(n: int = N_DEFAULT) -> list[dict]:
    """Rows: per case, median and p95 ms per step and the bytes sent per step."""
    import matplotlib

    if matplotlib.get_backend().lower() != "agg":
        matplotlib.use("Agg")
    load0 = os.getloadavg()
    rows: list[dict] = []
    steppers, notes = {}, {}
    for name, make in _cases(n).items():
        try:
            steppers[name] = make()
        except Exception as exc:  # noqa: BLE001 - a missing app skips its row
            notes[name] = f"skipped: {type(exc).__name__}: {exc}"[:150]
    wire = Wire()
    samples = {k: [] for k in steppers}
    sent = {k: [0, 0] for k in steppers}
    try:
        for i in range(n):
            for name, step in list(steppers.items()):
                if name in notes:
                    continue
                b0, m0 = wire.bytes, wire.messages
                try:
                    samples[name].append(step(i))
                except Exception as exc:  # noqa: BLE001
                    notes[name] = f"failed: {type(exc).__name__}: {exc}"[:150]
                    continue
                sent[name][0] += wire.bytes - b0
                sent[name][1] += wire.messages - m0
    finally:
        wire.close()
    for name in _cases(n):
        if samples.get(name) and name not in notes:
            k = len(samples[name])
            rows.append(
                {
                    "case": name,
                    **summary_ms(samples[name]),
                    "kB/step": sent[name][0] / k / 1e3,
                    "msgs/step": sent[name][1] / k,
                    "n": k,
                }
            )
        else:
            rows.append({"case": name, "note": notes.get(name, "no samples")})
    old = {
        r["case"].split(":")[0]: r["median_ms"]
        for r in rows
        if "old" in r["case"] and "median_ms" in r
    }
    for r in rows:
        app = r["case"].split()[0].rstrip(":")
        if "median_ms" in r and "old" not in r["case"] and app in old:
            r["vs old ipympl"] = r["median_ms"] / old[app]
    rows.append(
        {"case": f"(load average {load0[0]:.1f} at start, {os.getloadavg()[0]:.1f} at end)"}
    )
    return rows


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: every registered app stepped, with canvas commands
    sent on every step, and round 1's ipympl figures drawn where ipympl is installed."""
    import importlib.util

    from polar2d.apps import APPS

    want = [sweep_case_name(n, c) for n, c in APPS.items()]
    want += ["knob explorer θ slider", "interp explorer t slider", "lecture demo θ slider"]
    if importlib.util.find_spec("ipympl") is not None:
        want += ["knob: old KnobFigure, ipympl draw", "interp: old InterpFigure, ipympl draw"]
    out = missing_rows(rows, "case", want, "median_ms")
    return out + missing_rows(rows, "case", want[: len(APPS)], "kB/step", "sent nothing: ")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=N_DEFAULT, help="steps per case (60)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    rows = run(args.n)
    print(format_table(rows, "Kernel side: one slider step -> canvas commands sent (ms per step)"))
    print(f"({time.perf_counter() - t0:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
