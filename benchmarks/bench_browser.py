"""JupyterLab in headless Chromium: key press on an app's control -> its canvas pixels.

Issue 8 ("The JupyterLab section measures every app at device scale 1 and 2, against
the same floor"); round 1 of this benchmark (issue 5) measured the ipympl apps.

One JupyterLab server, one notebook per case, each in its own kernel and its own tab
of one browser context (viewport 1400 x 1000), first at device scale 1, then at 2:

* ``floor``      -- a one-line ipympl figure (800 x 360) with a FloatSlider whose
  observer moves the line (``_browser.FLOOR_CELLS``): ipympl's round trip;
* ``knob``       -- ``knob_explorer()``, its θ slider (``.p2-theta``), 0.1° a key;
* ``interp``     -- ``interp_explorer()``, its t slider (``.p2-t``), 0.01 a key;
* ``lecture``    -- ``lecture_demo()`` in Lab, its t slider (``.p2-t``);
* ``trs``        -- ``trs_explorer()``, its t slider (``.p2-t``);
* ``reflection`` -- ``reflection_explorer()`` has no slider: Enter in its m11 box, the
  entry alternating between two values (the key press is the Enter).

The slider handle (``.noUi-handle``) is focused and ArrowRight / ArrowLeft are
pressed alternately (the apps' hotkeys leave a focused slider alone). The watched
canvas is the app's one ``<canvas class="p2-canvas p2-...-figure">`` (ipycanvas
MultiCanvas), or the floor figure's ipympl canvas. The cases are measured round-robin,
one move of each in turn. Latency: see ``_browser.py``. An app whose module does not
import yet is skipped with a note.

Run: ``.venv/bin/python benchmarks/bench_browser.py [--n-moves 30] [--scales 1,2]
[--cases floor,knob]``; ``run(n_moves=30)`` returns the rows (used by ``run_all.py``).
"""

from __future__ import annotations

import argparse
import importlib
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
for p in (str(HERE), str(REPO)):
    if p not in sys.path:
        sys.path.insert(0, p)

import _browser as B  # noqa: E402
from _common import format_table  # noqa: E402

from tests.browser import harness  # noqa: E402

N_MOVES = 30
WARMUP = 3
SCALES = (1, 2)
TARGET_RATIO = 0.5  # the lecture section's target, printed here for comparison

CSS = ".p2-{}-figure"


def _app_cells(module: str, factory: str) -> list[str]:
    return [f"from polar2d.apps.{module} import {factory}\napp = {factory}()\napp"]


CASES = {
    "floor": {
        "label": "floor: one-line ipympl figure",
        "module": None,
        "cells": B.FLOOR_CELLS,
        "target": B.FLOOR_TARGET,
        "control": B.FLOOR_SLIDER,
    },
    "knob": {
        "label": "knob explorer, θ slider",
        "module": ("knob", "knob_explorer"),
        "target": "canvas.p2-knob-figure",
        "control": ".p2-theta .noUi-handle",
    },
    "interp": {
        "label": "interp explorer, t slider",
        "module": ("interp", "interp_explorer"),
        "target": "canvas.p2-interp-figure",
        "control": ".p2-t .noUi-handle",
    },
    "lecture": {
        "label": "lecture demo (in Lab), t slider",
        "module": ("lecture", "lecture_demo"),
        "target": "canvas.p2-lecture-figure",
        "control": ".p2-t .noUi-handle",
    },
    "trs": {
        "label": "TRS explorer, t slider",
        "module": ("trs", "trs_explorer"),
        "target": "canvas.p2-trs-figure",
        "control": ".p2-t .noUi-handle",
    },
    "reflection": {
        "label": "reflection explorer, Enter in m11",
        "module": ("reflection", "reflection_explorer"),
        "target": "canvas.p2-reflection-figure",
        "control": ".p2-matrix-entry input",
        "entry": True,
    },
}


def _available(name: str) -> str | None:
    mod = CASES[name]["module"]
    if mod is None:
        return None
    try:
        m = importlib.import_module(f"polar2d.apps.{mod[0]}")
    except Exception as exc:  # noqa: BLE001 - any import failure skips the case
        return f"polar2d.apps.{mod[0]} does not import ({type(exc).__name__}: {exc})"[:160]
    if not hasattr(m, mod[1]):
        return f"polar2d.apps.{mod[0]}.{mod[1]} does not exist"
    return None


def _cells(name: str) -> list[str]:
    case = CASES[name]
    return case.get("cells") or _app_cells(*case["module"])


def _open(page, server, name: str) -> dict:
    case = CASES[name]
    nb = f"{name}_bench.ipynb"
    harness.open_lab_notebook(page, server, nb)
    harness.run_all_cells(page)
    problems = harness.page_problems(page)
    if problems:
        raise RuntimeError(f"{nb}: " + "; ".join(problems))
    B.wait_painted(page, case["target"])
    page.wait_for_timeout(500)
    control = page.locator(case["control"]).first
    state = {"control": control}
    if case.get("entry"):
        v = float(control.input_value())
        state["values"] = (f"{v + 0.25:g}", f"{v:g}")
    return state


def _presser(page, name: str, state: dict, i: int):
    control = state["control"]
    if CASES[name].get("entry"):
        value = state["values"][i % 2]

        def press():
            control.fill(value)  # typing is not timed; the Enter is the key press
            control.press("Enter")

        return press
    key = ("ArrowRight", "ArrowLeft")[i % 2]
    return lambda: control.press(key)


def measure(n_moves: int = N_MOVES, warmup: int = WARMUP, scales=SCALES, cases=None) -> dict:
    """``{scale: {case: {"samples": [...], "timeouts": k} or {"note": ...}}}``."""
    problem = harness.chromium_problem()
    if problem:
        raise RuntimeError(problem)
    from playwright.sync_api import sync_playwright

    names = list(cases or CASES)
    skipped = {n: why for n in names if (why := _available(n))}
    runnable = [n for n in names if n not in skipped]
    out: dict = {}
    with tempfile.TemporaryDirectory(prefix="polar2d-bench-") as tmp:
        tmp = Path(tmp)
        for n in runnable:
            harness.write_notebook(tmp / f"{n}_bench.ipynb", _cells(n))
        server = harness.Server("lab", tmp)
        try:
            server.start()
            with sync_playwright() as pw:
                browser = harness.launch_browser(pw)
                try:
                    for scale in scales:
                        res = out[scale] = {
                            n: {"note": f"skipped: {w}"} for n, w in skipped.items()
                        }
                        ctx = B.new_context(browser, 1400, 1000, scale)
                        pages, states, live = {}, {}, []
                        try:
                            for n in runnable:
                                for attempt in (1, 2):  # a busy machine may miss a page load
                                    page = ctx.new_page()
                                    try:
                                        states[n] = _open(page, server, n)
                                    except Exception as exc:  # noqa: BLE001
                                        page.close()
                                        server.shutdown_kernels_of(f"{n}_bench.ipynb")
                                        if attempt == 2:
                                            res[n] = {"note": f"failed to open: {exc}"[:200]}
                                        continue
                                    pages[n] = page
                                    res[n] = {"samples": [], "trips": [], "timeouts": 0}
                                    live.append(n)
                                    break
                            for i in range(warmup + n_moves):
                                for n in live:
                                    got = B.one_move_split(
                                        pages[n],
                                        CASES[n]["target"],
                                        _presser(pages[n], n, states[n], i),
                                    )
                                    if i < warmup:
                                        continue
                                    if got is None:
                                        res[n]["timeouts"] += 1
                                    else:
                                        res[n]["samples"].append(got[0])
                                        res[n]["trips"].append(got[1])
                        finally:
                            ctx.close()
                            server.shutdown_kernels()
                finally:
                    browser.close()
        finally:
            server.cleanup()
    return out


def run(n_moves: int = N_MOVES, scales=SCALES, cases=None) -> list[dict]:
    """Rows: per device scale, the floor and every app, medians and ratios to the floor."""
    t0 = time.perf_counter()
    load0 = os.getloadavg()
    results = measure(n_moves, scales=scales, cases=cases)
    rows: list[dict] = []
    for scale, res in results.items():
        floor = res.get("floor", {}).get("samples")
        floor_med = statistics.median(floor) if floor else None
        for n in list(cases or CASES):
            r = res.get(n, {})
            row = {"scale": f"{scale}x", "case": CASES[n]["label"]}
            if r.get("samples"):
                s = r["samples"]
                row.update(B.stats(s))
                row["vs floor"] = statistics.median(s) / floor_med if floor_med else None
                row.update(B.split_p50(s, r["trips"]))
                row["n"] = len(s)
                row["timeouts"] = r["timeouts"]
                if n != "floor" and floor_med:
                    ok = row["vs floor"] <= TARGET_RATIO
                    row["note"] = f"≤ {TARGET_RATIO}x floor: {'met' if ok else 'MISSED'}"
            else:
                row["note"] = r.get("note", "no samples")
            rows.append(row)
    load1 = os.getloadavg()
    rows.append(
        {
            "case": f"(whole run {time.perf_counter() - t0:.0f} s; load average "
            f"{load0[0]:.1f} at start, {load1[0]:.1f} at end)",
        }
    )
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-moves", type=int, default=N_MOVES, help="key presses per case (30)")
    ap.add_argument("--scales", default="1,2", help="device scales (1,2)")
    ap.add_argument("--cases", default=",".join(CASES), help=f"any of {','.join(CASES)}")
    args = ap.parse_args(argv)
    scales = tuple(float(s) if "." in s else int(s) for s in args.scales.split(","))
    cases = [c.strip() for c in args.cases.split(",") if c.strip()]
    print(f"load average {', '.join(f'{x:.1f}' for x in os.getloadavg())} at start")
    rows = run(args.n_moves, scales=scales, cases=cases)
    print(format_table(rows, "JupyterLab: key press -> canvas pixels change (ms)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
