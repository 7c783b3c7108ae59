"""Lesson 7 in JupyterLab, in headless Chromium: the 3D view renders and follows t.

The view is an ipycanvas canvas, so the pixels are read from the page: the canvas is
drawn into a small 200 x 88 canvas (``drawImage``) and its grey levels compared, which
is cheap and ignores sub-pixel differences.
"""

from __future__ import annotations

import re
import time

import pytest

from . import harness
from .test_lab import assert_clean, run_notebook, shooter

pytestmark = pytest.mark.browser

NAME = "07_polar_in_3d.ipynb"
VIEW = ".p2-view3d"
CANVAS = "canvas.p2-view3d-canvas, .p2-view3d-canvas canvas"

# the canvas scaled down to 200 x 88: the grey level of every pixel
SMALL_JS = """c => {
    if (!c.width || !c.height) return null;
    const s = document.createElement('canvas');
    s.width = 200; s.height = 88;
    const x = s.getContext('2d');
    x.drawImage(c, 0, 0, 200, 88);
    const d = x.getImageData(0, 0, 200, 88).data;
    const g = new Array(200 * 88);
    for (let i = 0; i < g.length; i++) {
        // a cleared canvas is transparent: count that as white
        const a = d[4 * i + 3] / 255;
        g[i] = Math.round(255 * (1 - a) + a * (d[4*i] + d[4*i + 1] + d[4*i + 2]) / 3);
    }
    return g;
}"""


# Timing in the page: from the keydown to the first animation frame whose canvas differs
# (polling from Python would add a round trip per look).
WATCH_JS = """c => {
    const s = document.createElement('canvas');
    s.width = 200; s.height = 88;
    const x = s.getContext('2d', {willReadFrequently: true});
    const grab = () => {
        x.clearRect(0, 0, 200, 88); x.drawImage(c, 0, 0, 200, 88);
        return x.getImageData(0, 0, 200, 88).data;
    };
    const base = grab();
    const w = {t0: null, t1: null};
    window.__p2watch = w;
    document.addEventListener('keydown', () => { if (w.t0 === null) w.t0 = performance.now(); },
                              {capture: true, once: true});
    const poll = () => {
        if (w.t0 !== null) {
            const d = grab();
            let n = 0;
            for (let i = 0; i < d.length; i += 4)
                if (Math.abs(d[i] - base[i]) + Math.abs(d[i+1] - base[i+1])
                    + Math.abs(d[i+2] - base[i+2]) + Math.abs(d[i+3] - base[i+3]) > 40) n++;
            if (n > 3) { w.t1 = performance.now(); return; }
        }
        requestAnimationFrame(poll);
    };
    requestAnimationFrame(poll);
}"""


def step_latency_ms(page, view, canvas, key="ArrowRight") -> float:
    """Press ``key`` on the t slider; milliseconds until the canvas shows the change."""
    harness.wait_pixels_stable(canvas, quiet=0.2)
    handle = view.locator(".p2-t .noUi-handle").first
    handle.focus()
    canvas.evaluate(WATCH_JS)
    handle.press(key)
    page.wait_for_function("() => window.__p2watch.t1 !== null", timeout=10_000)
    return page.evaluate("() => window.__p2watch.t1 - window.__p2watch.t0")


def small(canvas) -> list[int] | None:
    return canvas.evaluate(SMALL_JS)


def changed_fraction(a, b, level=24) -> float:
    """Fraction of the small pixels whose grey level differs by more than ``level``."""
    return sum(abs(x - y) > level for x, y in zip(a, b, strict=True)) / len(a)


def wait_painted(canvas, timeout=20.0) -> list[int]:
    """Wait until the canvas shows something besides white (the F has been painted)."""
    deadline = time.monotonic() + timeout
    g = None
    while time.monotonic() < deadline:
        g = small(canvas)
        if g and sum(v < 200 for v in g) > 200:
            return g
        time.sleep(0.2)
    raise AssertionError("the 3D view's canvas stayed blank")


def wait_change(canvas, before, timeout=10.0, min_fraction=0.002):
    """Poll until the small image differs from ``before``; returns (image, seconds)."""
    t0 = time.perf_counter()
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        g = small(canvas)
        if g and changed_fraction(g, before) >= min_fraction:
            return g, time.perf_counter() - t0
        time.sleep(0.01)
    return small(canvas), float("inf")


def dets(view) -> tuple[float, float]:
    text = view.locator(".p2-readout").first.inner_text()
    m = re.search(r"naive det = ([-\d.]+).*polar det = ([-\d.]+)", text, re.S)
    assert m, text
    return float(m.group(1)), float(m.group(2))


def set_t(view, value: float) -> None:
    """Type a value into the t slider's readout, as a student can."""
    readout = view.locator(".p2-t .widget-readout").first
    readout.click()
    readout.press("Control+a")
    readout.type(f"{value:.2f}")
    readout.press("Enter")


def test_lesson7_view_moves_with_t(lab_page, lab_server, shots):
    page = lab_page
    took = run_notebook(page, lab_server, NAME)
    print(f"{NAME}: opened and ran in {took:.1f}s")
    assert_clean(page, NAME, console=False)

    view = page.locator(VIEW).first
    view.wait_for(state="visible")
    canvas = view.locator(CANVAS).first
    canvas.scroll_into_view_if_needed()
    size = canvas.evaluate("c => [c.width, c.height, c.clientWidth, c.clientHeight]")
    print(f"canvas {size[0]}x{size[1]} shown at {size[2]}x{size[3]} CSS pixels")
    assert size[:2] == [1600, 700]
    assert size[2] >= 600, "the canvas is scaled to the width of the page"
    shoot = shooter(page, shots, "lab-lesson7-view", view)

    start = wait_painted(canvas)
    shoot("t000")
    assert dets(view) == (1.0, 1.0)

    # the t slider by keyboard: focus its handle, press the right arrow a few times
    harness.press_slider(view, "p2-t", "ArrowRight", 5)
    moved, seconds = wait_change(canvas, start)
    assert seconds < 10, "ArrowRight on the t slider did not change the canvas"
    print(f"5 x ArrowRight: canvas changed after {1000 * seconds:.0f} ms")
    naive, polar = dets(view)
    assert naive < 1.0 and polar == pytest.approx(1.0, abs=1e-3)

    # single steps, timed in the page: how fast a slider step is answered
    steps = [step_latency_ms(page, view, canvas) for _ in range(8)]
    print("one ArrowRight step answered in " + ", ".join(f"{s:.0f}" for s in steps) + " ms")
    # the 2D canvas apps answer in 30-46 ms (DESIGN.md); ipympl in 80-155 ms. A shared
    # test machine is slower, so the bound is loose: a rebuilt view would miss it.
    assert sorted(steps)[len(steps) // 2] < 250, steps
    moved = small(canvas)

    # halfway, 120° about a tilted axis: the naive F has a quarter of its volume
    set_t(view, 0.5)
    half, _ = wait_change(canvas, moved)
    harness.wait_pixels_stable(canvas)
    assert dets(view) == (pytest.approx(0.25, abs=1e-3), pytest.approx(1.0, abs=1e-3))
    shoot("120-t050")

    # the half turn: the naive F collapses onto the axis
    view.locator(".p2-preset select").first.select_option("180° about the vertical axis")
    wait_change(canvas, half)
    harness.wait_pixels_stable(canvas)
    assert dets(view) == (pytest.approx(0.0, abs=1e-3), pytest.approx(1.0, abs=1e-3))
    shoot("180-t050")
    collapsed = small(canvas)
    view.locator(".p2-preset select").first.select_option("rotation + stretch")
    wait_change(canvas, collapsed)
    harness.wait_pixels_stable(canvas)
    assert dets(view) == (pytest.approx(0.008, abs=1e-3), pytest.approx(1.057, abs=1e-3))
    shoot("stretch-t050")
    assert view.locator(".p2-message").first.inner_text().strip() == ""

    # Play runs t on to 1, where both blends are back at the end pose
    before = small(canvas)
    view.locator(".p2-play button").first.click()
    page.wait_for_function(
        """() => /at t = 1\\.00/.test(
            document.querySelector('.p2-view3d .p2-readout').innerText)""",
        timeout=30_000,
    )
    after, _ = wait_change(canvas, before)
    assert changed_fraction(after, before) > 0.002
    assert dets(view) == (pytest.approx(1.004, abs=1e-3), pytest.approx(1.004, abs=1e-3))
    shoot("stretch-played")
    shooter(page, shots, "lab-lesson7")("page")
    assert_clean(page, NAME)


def test_lesson7_view_paints_under_voila(browser, shots):
    """Under Voilà the canvas drops what the kernel drew before the browser view existed:
    the view must paint itself again when its client says it is ready."""
    server = harness.Server("voila", harness.notebooks_dir(), notebook=NAME)
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    page.set_default_timeout(30_000)
    console = harness.ConsoleLog(page)
    try:
        server.start()
        page.goto(server.url("/"), wait_until="domcontentloaded")
        view = page.locator(VIEW).first
        view.wait_for(state="visible", timeout=120_000)
        canvas = view.locator(CANVAS).first
        canvas.scroll_into_view_if_needed()
        start = wait_painted(canvas)
        harness.press_slider(view, "p2-t", "ArrowRight", 10)
        _, seconds = wait_change(canvas, start)
        assert seconds < 10, "under Voilà, ArrowRight on t did not change the canvas"
        path = shots / "voila-lesson7-view.png"
        view.screenshot(path=str(path))
        print(f"voila: t moved the canvas after {1000 * seconds:.0f} ms; screenshot: {path}")
        assert not harness.page_problems(page, grace=2)
        assert not console.widget_errors(), console.widget_errors()
    finally:
        context.close()
        server.cleanup()
