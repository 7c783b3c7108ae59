"""What the two browser benchmarks share: the pixel monitor, the ipympl floor, one move.

A *move* is one key press and the wait for the first animation frame whose pixels
differ from those before the press. Both stamps are ``performance.now()`` in the page:

* the key press: a capturing ``keydown`` listener on ``window``, installed by an init
  script before any page script runs (so it is the first listener of all, and the apps'
  own page-wide hotkeys, which stop the event there, cannot hide it from us);
* the pixels: a ``requestAnimationFrame`` loop that draws the watched ``<canvas>`` into
  a small offscreen canvas (200 x 100, high-quality downscaling, i.e. averaged) and
  compares ``getImageData`` with the picture taken just before the press. The cost per
  frame is one downscale of the canvas and 80 kB compared, the same for every case,
  instead of hashing the full picture (11 MB at 2560 x 1120).

The loop runs only while a move is armed. ``wait(ms)`` resolves when the change is
seen (or gives up), so Python does not poll the page.

A split of each move: the init script also wraps ``WebSocket`` and stamps every
message that arrives from the server between the key press and the changed frame.
The largest of them is the picture (the canvas commands, or ipympl's image), so
"round trip" = its arrival - key press (browser -> kernel -> browser, the kernel's
work included) and "in browser" = changed frame - its arrival (decode and paint).
"""

from __future__ import annotations

import math
import statistics

try:
    from _common import percentile
except ImportError:  # imported as benchmarks._browser
    from benchmarks._common import percentile

OFF_W, OFF_H = 200, 100
TIMEOUT_MS = 5000
SETTLE_MS = 300  # after a move: let the kernel finish (a follow-up message, a redraw)

MONITOR_INIT_JS = f"""
(() => {{
  const W = {OFF_W}, H = {OFF_H};
  const st = {{armed: false, t0: null, t1: null, key: null, frames: 0, sel: null,
              base: null, resolve: null, msgs: []}};
  const NativeWS = window.WebSocket;
  class StampedWS extends NativeWS {{
    constructor(...args) {{
      super(...args);
      this.addEventListener('message', (ev) => {{
        if (!st.armed || st.t0 === null || st.t1 !== null) return;
        const d = ev.data;
        const n = typeof d === 'string' ? d.length : (d.byteLength ?? d.size ?? 0);
        st.msgs.push([performance.now(), n]);
      }});
    }}
  }}
  window.WebSocket = StampedWS;
  let off = null, ctx = null;
  function grab() {{
    const c = document.querySelector(st.sel);
    if (!c || !c.width || !c.height) return null;
    if (!off) {{
      off = document.createElement('canvas');
      off.width = W; off.height = H;
      ctx = off.getContext('2d', {{willReadFrequently: true}});
      ctx.imageSmoothingEnabled = true;
      ctx.imageSmoothingQuality = 'high';
    }}
    ctx.clearRect(0, 0, W, H);
    ctx.drawImage(c, 0, 0, W, H);
    return ctx.getImageData(0, 0, W, H).data;
  }}
  function differs(a, b) {{
    if (a === null || b === null) return false;
    for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return true;
    return false;
  }}
  function finish() {{
    st.armed = false;
    if (st.resolve) {{ const r = st.resolve; st.resolve = null; r(result()); }}
  }}
  function result() {{
    return {{t0: st.t0, t1: st.t1, key: st.key, frames: st.frames, msgs: st.msgs}};
  }}
  function loop() {{
    if (!st.armed) return;
    if (st.t0 !== null) {{
      st.frames += 1;
      if (differs(grab(), st.base)) {{ st.t1 = performance.now(); finish(); return; }}
    }}
    requestAnimationFrame(loop);
  }}
  window.addEventListener('keydown', (e) => {{
    if (st.armed && st.t0 === null) {{ st.t0 = performance.now(); st.key = e.key; }}
  }}, true);
  window.__p2bench = {{
    // take the "before" picture at a frame boundary, then start watching
    arm(sel) {{
      return new Promise((ok) => requestAnimationFrame(() => {{
        Object.assign(st, {{sel, t0: null, t1: null, key: null, frames: 0, msgs: []}});
        st.base = grab();
        st.armed = st.base !== null;
        if (st.armed) requestAnimationFrame(loop);
        ok(st.armed);
      }}));
    }},
    wait(ms) {{
      if (!st.armed) return Promise.resolve(result());
      return new Promise((ok) => {{
        st.resolve = ok;
        setTimeout(() => {{ if (st.resolve === ok) finish(); }}, ms);
      }});
    }},
    blank(sel) {{  // true while the canvas is one flat colour (not painted yet)
      const d = (Object.assign(st, {{sel}}), grab());
      if (d === null) return true;
      for (let i = 4; i < d.length; i++) if (d[i] !== d[i % 4]) return false;
      return true;
    }},
  }};
}})();
"""

# The floor: a one-line ipympl figure of 800 x 360 pixels (polar2d's round-1 figure
# size), a FloatSlider (class p2-t) whose observer moves the line. Round 1's floor.
FLOOR_FIGSIZE = "(8.0, 3.6)"
FLOOR_CELLS = [
    "%matplotlib widget\n"
    "import ipywidgets as w\nimport matplotlib.pyplot as plt\nimport numpy as np",
    "with plt.ioff():\n"
    f"    fig, ax = plt.subplots(figsize={FLOOR_FIGSIZE}, dpi=100)\n"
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
]
FLOOR_TARGET = ".p2-floor-figure canvas"
FLOOR_SLIDER = ".p2-t .noUi-handle"


def new_context(browser, width: int, height: int, scale: float):
    """A browser context of this viewport and device scale, with the monitor installed."""
    ctx = browser.new_context(
        viewport={"width": width, "height": height}, device_scale_factor=scale
    )
    ctx.add_init_script(MONITOR_INIT_JS)
    return ctx


def wait_painted(page, target: str, timeout_s: float = 60.0) -> None:
    """Wait until the watched canvas exists and is not blank."""
    page.wait_for_selector(target, state="attached", timeout=timeout_s * 1000)
    page.wait_for_function(
        "(sel) => window.__p2bench && !window.__p2bench.blank(sel)",
        arg=target,
        timeout=timeout_s * 1000,
        polling=200,
    )


def one_move(page, target: str, press) -> float | None:
    """Latency (s) of one key press made by ``press()``; None when nothing changed."""
    r = one_move_split(page, target, press)
    return None if r is None else r[0]


def one_move_split(page, target: str, press) -> tuple[float, float | None] | None:
    """``(latency, round trip)`` in s of one key press (see the module's docstring);
    None when nothing changed in time; the round trip is None when no message came."""
    page.bring_to_front()
    if not page.evaluate("(sel) => window.__p2bench.arm(sel)", target):
        raise RuntimeError(f"nothing to watch at {target!r}")
    press()
    r = page.evaluate("(ms) => window.__p2bench.wait(ms)", TIMEOUT_MS)
    page.wait_for_timeout(SETTLE_MS)
    if r["t0"] is None or r["t1"] is None:
        return None
    msgs = r.get("msgs") or []
    trip = None
    if msgs:
        at, _size = max(msgs, key=lambda m: m[1])
        trip = (at - r["t0"]) / 1e3
    return (r["t1"] - r["t0"]) / 1e3, trip


def split_p50(latency: list[float], trips: list[float | None]) -> dict[str, float]:
    """Medians (ms) of the round trip and of the rest (in the browser), per move."""
    pairs = [(d, t) for d, t in zip(latency, trips, strict=True) if t is not None]
    if not pairs:
        return {"trip_p50": math.nan, "browser_p50": math.nan}
    return {
        "trip_p50": 1e3 * statistics.median(t for _d, t in pairs),
        "browser_p50": 1e3 * statistics.median(d - t for d, t in pairs),
    }


def stats(samples: list[float]) -> dict[str, float]:
    """p50 and p95 in ms (NaN when there are none)."""
    if not samples:
        return {"p50_ms": math.nan, "p95_ms": math.nan}
    return {
        "p50_ms": 1e3 * statistics.median(samples),
        "p95_ms": 1e3 * percentile(samples, 95),
    }
