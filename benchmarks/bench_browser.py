"""JupyterLab in headless Chromium: key press on an app's control -> its canvas pixels.

Issue 8 ("The JupyterLab section measures every app at device scale 1 and 2, against
the same floor"); round 1 of this benchmark (issue 5) measured the ipympl apps.

One JupyterLab server, one notebook per case, each in its own kernel and its own tab
of one browser context (viewport 1400 x 1000), first at device scale 1, then at 2:

* ``floor`` -- a one-line ipympl figure (800 x 360) with a FloatSlider whose observer
  moves the line (``_browser.FLOOR_CELLS``): ipympl's round trip;
* every app of the registry (:data:`polar2d.apps.APPS`), made by its own factory: the
  control its ``App.press`` names (the sweep's slider handle, pressed with its two
  keys alternately, or a typed entry whose Enter is the key press, the entry
  alternating between two values) and its canvas (``App.canvas_class``). Nothing is
  named here by hand (:mod:`_product`): a new app is measured, and a renamed class
  fails the run instead of timing out on a canvas that is not there.

The apps' hotkeys leave a focused slider alone. The cases are measured round-robin,
one move of each in turn. Latency: see ``_browser.py``. A case whose page does not
open (twice) gets a row that says why.

Run: ``.venv/bin/python benchmarks/bench_browser.py [--n-moves 30] [--scales 1,2]
[--cases floor,knob]``; ``run(n_moves=30)`` returns the rows (used by ``run_all.py``).
"""

from __future__ import annotations

import argparse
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
import _product as P  # noqa: E402
from _common import format_table, missing_rows  # noqa: E402

from tests.browser import harness  # noqa: E402

N_MOVES = 30
WARMUP = 3
SCALES = (1, 2)
TARGET_RATIO = 0.5  # the lecture section's target, printed here for comparison


def _app_cells(cls) -> list[str]:
    return [f"from polar2d.apps import APPS\napp = APPS[{cls.name!r}].factory_function()()\napp"]


def case_table() -> dict[str, dict]:
    """The floor, then every registered app: its canvas and the control its ``press``
    names (read from the product, :mod:`_product`), so a new app is measured too."""
    from polar2d.apps import APPS

    out = {
        "floor": {
            "label": "floor: one-line ipympl figure",
            "cells": B.FLOOR_CELLS,
            "target": B.FLOOR_TARGET,
            "control": B.FLOOR_SLIDER,
            "keys": ("ArrowRight", "ArrowLeft"),
        }
    }
    for name, cls in APPS.items():
        control, keys = P.press(cls)
        how = "Enter in a typed entry" if keys is None else f"{'/'.join(keys)} on {control}"
        out[name] = {
            "label": f"{cls.title}, {how}",
            "cells": _app_cells(cls),
            "target": P.canvas_selector(cls),
            "control": f".{cls.css_class} {control}",
            "keys": keys,
        }
    return out


def _open(page, server, case: dict, nb: str) -> dict:
    harness.open_lab_notebook(page, server, nb)
    harness.run_all_cells(page)
    problems = harness.page_problems(page)
    if problems:
        raise RuntimeError(f"{nb}: " + "; ".join(problems))
    B.wait_painted(page, case["target"])
    page.wait_for_timeout(500)
    control = page.locator(case["control"]).first
    if control.count() == 0:
        raise RuntimeError(f"{nb}: no {case['control']} on the page")
    state = {"control": control}
    if case["keys"] is None:
        v = float(control.input_value())
        state["values"] = (f"{v + 0.25:g}", f"{v:g}")
    return state


def _presser(case: dict, state: dict, i: int):
    control = state["control"]
    if case["keys"] is None:
        value = state["values"][i % 2]

        def press():
            control.fill(value)  # typing is not timed; the Enter is the key press
            control.press("Enter")

        return press
    key = case["keys"][i % 2]
    return lambda: control.press(key)


def measure(n_moves: int = N_MOVES, warmup: int = WARMUP, scales=SCALES, names=None) -> dict:
    """``{scale: {case: {"samples": [...], "timeouts": k} or {"note": ...}}}``."""
    problem = harness.chromium_problem()
    if problem:
        raise RuntimeError(problem)
    from playwright.sync_api import sync_playwright

    table = case_table()
    names = list(names or table)
    unknown = [n for n in names if n not in table]
    if unknown:
        raise ValueError(f"unknown cases {unknown}; choose from {list(table)}")
    out: dict = {}
    with tempfile.TemporaryDirectory(prefix="polar2d-bench-") as tmp:
        tmp = Path(tmp)
        for n in names:
            harness.write_notebook(tmp / f"{n}_bench.ipynb", table[n]["cells"])
        server = harness.Server("lab", tmp)
        try:
            server.start()
            with sync_playwright() as pw:
                browser = harness.launch_browser(pw)
                try:
                    for scale in scales:
                        res = out[scale] = {}
                        ctx = B.new_context(browser, 1400, 1000, scale)
                        pages, states, live = {}, {}, []
                        try:
                            for n in names:
                                for attempt in (1, 2):  # a busy machine may miss a page load
                                    page = ctx.new_page()
                                    try:
                                        nb = f"{n}_bench.ipynb"
                                        states[n] = _open(page, server, table[n], nb)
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
                                        table[n]["target"],
                                        _presser(table[n], states[n], i),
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


def run(n_moves: int = N_MOVES, scales=SCALES, cases=None, warmup: int = WARMUP) -> list[dict]:
    """Rows: per device scale, the floor and every app, medians and ratios to the floor."""
    t0 = time.perf_counter()
    load0 = os.getloadavg()
    table = case_table()
    names = list(cases or table)
    results = measure(n_moves, warmup=warmup, scales=scales, names=names)
    rows: list[dict] = []
    for scale, res in results.items():
        floor = res.get("floor", {}).get("samples")
        floor_med = statistics.median(floor) if floor else None
        for n in names:
            r = res.get(n, {})
            row = {"scale": f"{scale}x", "case": table[n]["label"], "app": n}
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


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: at each scale, the floor and every registered app
    need timed moves (a canvas that never changed, or a page that did not open, has
    none)."""
    from polar2d.apps import APPS

    scales = sorted({r["scale"] for r in rows if "scale" in r}) or ["(none)"]
    out = []
    for scale in scales:
        mine = [r for r in rows if r.get("scale") == scale]
        out += missing_rows(mine, "app", ["floor", *APPS], "p50_ms", f"{scale}: ")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-moves", type=int, default=N_MOVES, help="key presses per case (30)")
    ap.add_argument("--scales", default="1,2", help="device scales (1,2)")
    ap.add_argument("--cases", default="", help="comma-separated: floor and app names (all)")
    args = ap.parse_args(argv)
    scales = tuple(float(s) if "." in s else int(s) for s in args.scales.split(","))
    cases = [c.strip() for c in args.cases.split(",") if c.strip()]
    print(f"load average {', '.join(f'{x:.1f}' for x in os.getloadavg())} at start")
    rows = run(args.n_moves, scales=scales, cases=cases)
    print(format_table(rows, "JupyterLab: key press -> canvas pixels change (ms)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
