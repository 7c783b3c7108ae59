"""A held key and a key storm end where they should, in Voilà and in JupyterLab (issue 17).

The browser's θ slider snaps each value the kernel sends it and sends the snapped float
back, often a key later; before the fix, 60 presses of ↑ at key-repeat speed ended at
−100° instead of −60°, and 200 fast presses anywhere but at −80°. The kernel's state
is read from the canvas's ``aria-label`` (the app's ``describe()``, "t = 0.00, θ = −60.0°"),
the browser's from the sliders' readouts: both must agree with the arithmetic.
"""

from __future__ import annotations

import re
import time

import pytest

from . import harness
from .test_lab import assert_clean, run_notebook
from .test_lab_apps import command_mode
from .test_voila import DEMO, DEMO_CELLS, Demo, assert_console_clean

pytestmark = pytest.mark.browser

STEP = {"ArrowUp": ("θ", 5.0), "ArrowDown": ("θ", -5.0), "ArrowRight": ("t", 0.05)}
STEP["ArrowLeft"] = ("t", -0.05)


def expected(keys) -> tuple[float, float]:
    """(t, θ in degrees) after ``keys`` from t = 0, θ = 0, as the slide computes them."""
    t, theta = 0.0, 0.0
    for key in keys:
        what, d = STEP[key]
        if what == "t":
            t = min(max(round(t + d, 6), 0.0), 1.0)
        else:
            theta += d
            theta = (theta + 180.0) % 360.0 - 180.0 if abs(theta) > 180 else theta
    return t, theta


def storm() -> list[str]:
    """200 arrow keys: mostly ↑, with → and ← among them (t goes up and down)."""
    keys = []
    for i in range(200):
        keys.append(
            "ArrowRight"
            if i % 10 == 3
            else "ArrowLeft"
            if i % 10 == 7 and i > 100
            else "ArrowDown"
            if i % 25 == 24
            else "ArrowUp"
        )
    return keys


def kernel_state(canvas) -> tuple[float, float] | None:
    """(t, θ) as the kernel last described the slide (the canvas's aria-label)."""
    label = canvas.get_attribute("aria-label") or ""
    m = re.search(r"t = ([-\d.]+), θ = ([-−\d.]+)°", label)
    return (float(m[1]), float(m[2].replace("−", "-"))) if m else None


def browser_state(scope) -> tuple[float, float]:
    """(t, θ) as the sliders' readouts show them."""
    read = [scope.locator(f".{c} .widget-readout").first for c in ("p2-t", "p2-theta")]
    return tuple(float(r.inner_text().strip().replace("−", "-")) for r in read)


def settle_at(scope, canvas, want, timeout: float = 60.0, quiet: float = 1.5) -> float:
    """Seconds until the kernel and the sliders show ``want`` and keep showing it for
    ``quiet`` seconds (a late echo would move them again); raises if they do not."""
    t0 = time.monotonic()
    deadline = t0 + timeout
    since, last = None, None
    while time.monotonic() < deadline:
        last = (kernel_state(canvas), browser_state(scope))
        ok = last[0] is not None and all(
            abs(a - b) < 1e-6 for s in last for a, b in zip(s, want, strict=True)
        )
        if ok and since is None:
            since = time.monotonic()
        elif not ok:
            since = None
        if since is not None and time.monotonic() - since >= quiet:
            return since - t0
        time.sleep(0.05)
    raise AssertionError(f"want (t, θ) = {want}; kernel, sliders show {last}")


def hold(page, key: str, n: int, every_ms: float = 33.0) -> None:
    """Hold ``key`` down for ``n`` key-repeat events ``every_ms`` apart, then let go."""
    for _ in range(n):
        page.keyboard.down(key)  # after the first, Playwright marks them repeat=true
        page.wait_for_timeout(every_ms)
    page.keyboard.up(key)


@pytest.fixture(scope="module")
def voila_server(browser):
    server = harness.Server(
        "voila", harness.notebooks_dir(), notebook=DEMO, extra={DEMO: DEMO_CELLS}
    )
    try:
        server.start()
        yield server
    finally:
        server.cleanup()


@pytest.fixture
def demo(browser, voila_server):
    d = Demo(browser, voila_server, "1080p")
    try:
        yield d
    finally:
        d.close()


def test_voila_held_up_key_ends_at_minus_60(demo):
    demo.reset()
    demo.unfocus()
    hold(demo.page, "ArrowUp", 60)  # 60 x 5° = 300°, which wraps to -60°
    took = settle_at(demo.page, demo.canvas, expected(["ArrowUp"] * 60))
    print(f"[voila] 60 held ↑ (33 ms apart): θ = -60 settled {took:.2f} s after the last")
    assert_console_clean(demo)


def test_voila_key_storm_ends_at_the_right_t_and_theta(demo):
    demo.reset()
    demo.unfocus()
    keys = storm()
    want = expected(keys)
    t0 = time.monotonic()
    for key in keys:
        demo.page.keyboard.press(key)
    pressed = time.monotonic() - t0
    took = settle_at(demo.page, demo.canvas, want)
    print(
        f"[voila] 200 presses in {pressed:.2f} s; (t, θ) = {want} settled {took:.2f} s "
        "after the last press"
    )
    assert_console_clean(demo)


def test_lab_held_key_and_storm(lab_page, lab_server):
    page = lab_page
    run_notebook(page, lab_server, "zz_browser_lecture.ipynb")
    app = page.locator(".p2-lecture").first
    canvas = app.locator("canvas.p2-lecture-figure").first
    canvas.scroll_into_view_if_needed()
    harness.wait_canvases_painted(page)
    command_mode(page)  # no cell editor has the focus (it would keep the keys)
    canvas.hover()  # in Lab the demo's keys work while the pointer is over it
    hold(page, "ArrowUp", 60)
    took = settle_at(app, canvas, expected(["ArrowUp"] * 60))
    print(f"[lab] 60 held ↑: θ = -60 settled {took:.2f} s after the last")
    page.keyboard.press("r")
    settle_at(app, canvas, (0.0, 0.0))
    keys = storm()
    for key in keys:
        page.keyboard.press(key)
    took = settle_at(app, canvas, expected(keys))
    print(f"[lab] 200 presses: (t, θ) = {expected(keys)} settled {took:.2f} s after")
    assert_clean(page, "lecture demo in Lab, held keys")
