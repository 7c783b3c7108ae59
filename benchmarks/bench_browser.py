"""Browser benchmark: key press on a slider -> the figure's pixels change (issue 5, #2).

JupyterLab runs (token on, localhost) with three notebooks, each in its own kernel and
its own tab of one headless Chromium:

(a) ``ours``   -- ``polar2d.widgets.interp_explorer()``; its t slider (class ``p2-t``),
    its ipympl canvas (class ``p2-interp-figure``);
(b) ``floor``  -- a one-line ipympl figure of the same pixel size with a slider that
    moves the line: ipympl's render-and-send round trip, the least any ipympl app pays;
(c) ``common`` -- the same interpolation figure written the usual way:
    ``ipywidgets.interact`` + ``%matplotlib inline``, the figure rebuilt with pyplot on
    every change and sent as a PNG; the new ``<img>`` is what changes.

A move is one key press (ArrowRight / ArrowLeft, by playwright, on the focused slider
handle). In the page, a capturing ``keydown`` listener stamps ``performance.now()``;
a ``requestAnimationFrame`` loop then hashes the canvas (``getImageData``) or reads the
newest ``<img>``'s ``src`` once per frame and stamps the first frame at which it
differs. The latency is the difference of the two stamps, both in the page's clock, so
the Python side's polling adds nothing. The three cases are measured round-robin (one
move of each in turn) so that drift in machine load hits all of them alike.

Run: ``.venv/bin/python benchmarks/bench_browser.py [--n-moves 30]``;
``run(n_moves=30)`` returns the rows (used by ``benchmarks/run_all.py``).
"""

from __future__ import annotations

import argparse
import importlib.util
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

from _common import format_table, summary_ms  # noqa: E402

from tests.browser import harness  # noqa: E402

N_MOVES = 30
WARMUP = 3
TIMEOUT_S = 5.0
SETTLE_S = 0.25
TARGET_FLOOR = 1.3  # ours within 1.3x of the floor (median)
TARGET_COMMON = 0.5  # ours at most half of the common way (median)

FIGSIZE = "(8.0, 3.6)"  # polar2d.plotting's default figure: 800 x 360 pixels at 100 dpi

CASES = {
    "ours": {
        "label": "ours: interp_explorer (ipympl)",
        "notebook": "a_ours.ipynb",
        "cells": [
            "%matplotlib widget\nfrom polar2d.widgets import interp_explorer",
            "app = interp_explorer()\napp",
        ],
        "kind": "canvas",
        "target": ".p2-interp-figure canvas",
    },
    "floor": {
        "label": "floor: one-line ipympl figure",
        "notebook": "b_floor.ipynb",
        "cells": [
            "%matplotlib widget\n"
            "import ipywidgets as w\nimport matplotlib.pyplot as plt\nimport numpy as np",
            "with plt.ioff():\n"
            f"    fig, ax = plt.subplots(figsize={FIGSIZE}, dpi=100)\n"
            "for attr in ('header_visible', 'footer_visible', 'toolbar_visible', 'resizable'):\n"
            "    setattr(fig.canvas, attr, False)\n"
            "fig.canvas.add_class('p2-floor-figure')\n"
            "x = np.linspace(0, 2 * np.pi, 200)\n"
            "(line,) = ax.plot(x, np.sin(x))\n"
            "t = w.FloatSlider(value=0.0, min=0.0, max=1.0, step=0.01, description='t')\n"
            "t.add_class('p2-t')\n"
            "t.observe(lambda ch: (line.set_ydata(np.sin(x + 2 * np.pi * ch['new'])),"
            " fig.canvas.draw_idle()), names='value')\n"
            "w.VBox([t, fig.canvas])",
        ],
        "kind": "canvas",
        "target": ".p2-floor-figure canvas",
    },
    "common": {
        "label": "common: interact + inline, rebuilt",
        "notebook": "c_common.ipynb",
        "cells": [
            "%matplotlib inline\n"
            "import ipywidgets as w\nimport matplotlib.pyplot as plt\nimport numpy as np\n"
            "from polar2d.plotting import InterpFigure\n"
            "from polar2d.widgets import PRESETS",
            "M0, M1 = np.eye(2), PRESETS['rotation 90°']  # interp_explorer's defaults\n"
            "slider = w.FloatSlider(value=0.0, min=0.0, max=1.0, step=0.01, description='t')\n"
            "slider.add_class('p2-t')\n\n"
            "def draw(t):\n"
            f"    fig = plt.figure(figsize={FIGSIZE}, dpi=100)\n"
            "    InterpFigure(M0, M1, t, fig=fig)\n"
            "    plt.show()\n\n"
            "shown = w.interact(draw, t=slider)\n"
            "shown.widget.add_class('p2-common-figure')",
        ],
        "kind": "img",
        "target": ".p2-common-figure img",
    },
}

# In the page: stamp the key press, then find the first animation frame whose pixels
# (canvas) or image (img src) differ from those before the press.
MONITOR_JS = """
() => {
  if (window.__p2bench) return true;
  const st = {armed: false, t0: null, t1: null, base: null, kind: null, sel: null, frames: 0};
  function sig() {
    const els = document.querySelectorAll(st.sel);
    if (!els.length) return null;
    if (st.kind === 'canvas') {
      const c = els[0];
      if (!c.width || !c.height) return null;
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      const u = new Uint32Array(d.buffer);
      let h = 2166136261 >>> 0;
      for (let i = 0; i < u.length; i++) h = Math.imul(h ^ u[i], 16777619) >>> 0;
      return c.width + 'x' + c.height + ':' + h;
    }
    const img = els[els.length - 1];
    if (!img.complete || !img.naturalWidth) return null;
    return img.src;
  }
  function loop() {
    if (!st.armed) return;
    if (st.t0 !== null) {
      st.frames += 1;
      const s = sig();
      if (s !== null && s !== st.base) {
        st.t1 = performance.now();
        st.armed = false;
        return;
      }
    }
    requestAnimationFrame(loop);
  }
  document.addEventListener('keydown', () => {
    if (st.armed && st.t0 === null) st.t0 = performance.now();
  }, true);
  window.__p2bench = {
    arm(kind, sel) {
      Object.assign(st, {kind, sel, t0: null, t1: null, frames: 0});
      st.base = sig();
      st.armed = st.base !== null;
      if (st.armed) requestAnimationFrame(loop);
      return st.armed;
    },
    disarm() { st.armed = false; },
    result() { return {t0: st.t0, t1: st.t1, frames: st.frames}; },
  };
  return true;
}
"""


def _available(case: str) -> str | None:
    """Why a case cannot run (the package part it needs is missing), or None."""
    need = {"ours": "interp_explorer", "common": "PRESETS"}.get(case)
    if need is None:
        return None
    if importlib.util.find_spec("polar2d.widgets") is None:
        return "polar2d.widgets does not exist yet"
    import polar2d.widgets as pw

    if not hasattr(pw, need):
        return f"polar2d.widgets.{need} does not exist yet"
    if case == "common":
        import polar2d.plotting as pp

        if not hasattr(pp, "InterpFigure"):
            return "polar2d.plotting.InterpFigure does not exist yet"
    return None


def _open(page, server, case: dict) -> object:
    harness.open_lab_notebook(page, server, case["notebook"])
    harness.run_all_cells(page)
    problems = harness.page_problems(page)
    if problems:
        raise RuntimeError(f"{case['notebook']}: " + "; ".join(problems))
    page.wait_for_selector(case["target"], timeout=30_000)
    page.evaluate(MONITOR_JS)
    page.wait_for_timeout(500)
    handle = page.locator(".p2-t .noUi-handle").first
    handle.focus()
    return handle


def _one_move(page, handle, case: dict, key: str) -> float | None:
    """Latency in seconds of one key press, or None when nothing changed in time."""
    page.bring_to_front()
    if not page.evaluate("([k, s]) => window.__p2bench.arm(k, s)", [case["kind"], case["target"]]):
        raise RuntimeError(f"nothing to watch at {case['target']!r}")
    handle.press(key)
    try:
        page.wait_for_function(
            "() => window.__p2bench.result().t1 !== null",
            timeout=TIMEOUT_S * 1000,
            polling=20,
        )
    except Exception:
        page.evaluate("() => window.__p2bench.disarm()")
        return None
    r = page.evaluate("() => window.__p2bench.result()")
    page.wait_for_timeout(SETTLE_S * 1000)  # let the kernel finish the move
    if r["t0"] is None:
        return None
    return (r["t1"] - r["t0"]) / 1e3


def measure(n_moves: int = N_MOVES, warmup: int = WARMUP) -> dict[str, dict]:
    """Latencies (s) per case: ``{case: {"samples": [...], "timeouts": k}}`` or a note."""
    problem = harness.chromium_problem()
    if problem:
        raise RuntimeError(problem)
    from playwright.sync_api import sync_playwright

    results: dict[str, dict] = {}
    runnable = []
    for name in CASES:
        why = _available(name)
        if why:
            results[name] = {"note": f"skipped: {why}"}
        else:
            runnable.append(name)
    with tempfile.TemporaryDirectory(prefix="polar2d-bench-") as tmp:
        tmp = Path(tmp)
        for name in runnable:
            harness.write_notebook(tmp / CASES[name]["notebook"], CASES[name]["cells"])
        server = harness.Server("lab", tmp)
        try:
            server.start()
            with sync_playwright() as pw:
                browser = harness.launch_browser(pw)
                try:
                    context = browser.new_context(viewport={"width": 1400, "height": 1000})
                    pages, handles = {}, {}
                    for name in list(runnable):
                        for attempt in (1, 2):  # a busy machine may miss one page load
                            page = context.new_page()
                            try:
                                handles[name] = _open(page, server, CASES[name])
                            except Exception as exc:
                                page.close()
                                server.shutdown_kernels_of(CASES[name]["notebook"])
                                if attempt == 2:
                                    results[name] = {"note": f"failed to open: {exc}"[:200]}
                                    runnable.remove(name)
                                continue
                            pages[name] = page
                            results[name] = {"samples": [], "timeouts": 0}
                            break
                    # right 15 steps, left 15, ... : never runs into the slider's ends
                    for i in range(warmup + n_moves):
                        key = "ArrowRight" if (i // 15) % 2 == 0 else "ArrowLeft"
                        for name in runnable:
                            dt = _one_move(pages[name], handles[name], CASES[name], key)
                            if i < warmup:
                                continue
                            if dt is None:
                                results[name]["timeouts"] += 1
                            else:
                                results[name]["samples"].append(dt)
                finally:
                    browser.close()
        finally:
            server.cleanup()
    return results


def run(n_moves: int = N_MOVES) -> list[dict]:
    """Rows of the table: one per case, with medians, 95th percentiles and ratios."""
    t0 = time.perf_counter()
    results = measure(n_moves)
    med = {k: statistics.median(v["samples"]) for k, v in results.items() if v.get("samples")}
    rows = []
    for name in ("floor", "ours", "common"):
        case, res = CASES[name], results.get(name, {})
        row: dict = {"case": case["label"]}
        if res.get("samples"):
            row.update(summary_ms(res["samples"]))
            row["n"] = len(res["samples"])
            row["timeouts"] = res["timeouts"]
            if "floor" in med:
                row["vs floor"] = med[name] / med["floor"]
            if "common" in med:
                row["vs common"] = med[name] / med["common"]
        note = res.get("note", "")
        if name == "ours" and name in med:
            parts = []
            if "floor" in med:
                ok = med["ours"] <= TARGET_FLOOR * med["floor"]
                parts.append(f"<= {TARGET_FLOOR}x floor: " + ("met" if ok else "MISSED"))
            if "common" in med:
                ok = med["ours"] <= TARGET_COMMON * med["common"]
                parts.append(f"<= {TARGET_COMMON}x common: " + ("met" if ok else "MISSED"))
            note = "; ".join(parts)
        row["note"] = note
        rows.append(row)
    rows.append({"case": f"(whole run {time.perf_counter() - t0:.0f} s)", "note": ""})
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-moves", type=int, default=N_MOVES, help="key presses per case (30)")
    args = ap.parse_args(argv)
    rows = run(args.n_moves)
    print(
        format_table(
            rows,
            "Browser: key press -> figure pixels change (ms; ratios of medians)",
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
