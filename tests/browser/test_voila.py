"""The lecture slide served by Voilà, as an app with no code (``make demo`` serves the
deck now, ``tests/browser/test_deck.py``; the slide is served here from a notebook of
one cell, ``lecture_demo()``, with the same Voilà flags).

At the three screens of a lecture hall (issue "A lecture demo for a real hall"):
1280x720 and 1920x1080 at device scale 1, and a HiDPI laptop (1440x900 at scale 2),
the slide fits with no scrolling and uses most of the width, the keys work with
nothing focused, Play advances, a typed M0/M1 shows, and the console stays clean.
The readouts are painted on the canvas, so the tests compare canvas pixels and read
t from the slider's readout.
"""

from __future__ import annotations

import time
import urllib.request
from pathlib import Path

import pytest

from . import harness

pytestmark = pytest.mark.browser

DEMO = "zz_lecture_slide.ipynb"
DEMO_CELLS = ["from polar2d import widgets\n\nwidgets.lecture_demo()"]
CANVAS = "canvas.p2-lecture-figure"
# (width, height, device scale factor)
SCREENS = {
    "720p": (1280, 720, 1),
    "1080p": (1920, 1080, 1),
    "hidpi": (1440, 900, 2),
}


@pytest.fixture(scope="module")
def voila_server(browser):
    server = harness.Server("voila", Path("/nonexistent"), notebook=DEMO, extra={DEMO: DEMO_CELLS})
    try:
        server.start()
        print(f"\nvoila up in {server.started_in:.1f}s: {' '.join(server.command())}")
        yield server
    finally:
        server.cleanup()


class Demo:
    """One Voilà page of the demo at one screen size (its own kernel)."""

    def __init__(self, browser, server, screen: str, size: tuple | None = None):
        width, height, scale = SCREENS[screen] if size is None else size
        self.screen = screen
        self.context, self.page, self.console = harness.screen_page(browser, width, height, scale)
        t0 = time.perf_counter()
        harness.open_voila(self.page, server)
        self.opened_in = time.perf_counter() - t0
        self.canvas = self.page.locator(CANVAS).first
        self.readout = self.page.locator(".p2-t .widget-readout").first

    # -- what the audience sees
    def t_shown(self) -> float:
        return float(self.readout.inner_text().strip())

    def wait_t(self, want: float, timeout: float = 5.0) -> float:
        deadline = time.monotonic() + timeout
        t = self.t_shown()
        while time.monotonic() < deadline and abs(t - want) > 1e-9:
            time.sleep(0.05)
            t = self.t_shown()
        return t

    def preset_shown(self) -> str:
        # (ipywidgets shows the spaces of an option as no-break spaces)
        return self.page.locator(".p2-preset select").first.evaluate(
            "s => s.options[s.selectedIndex].text.replace(/\\u00a0/g, ' ')"
        )

    def digest(self) -> str:
        return harness.wait_pixels_stable(self.canvas)

    # -- what the lecturer does
    def unfocus(self) -> None:
        """Nothing focused: the keys go to the page (document.body)."""
        self.page.evaluate("() => document.activeElement && document.activeElement.blur()")
        assert self.page.evaluate("() => document.activeElement === document.body")

    def key(self, key: str, times: int = 1) -> None:
        for _ in range(times):
            self.page.keyboard.press(key)

    def reset(self) -> None:
        """R (the demo's reset key), and wait until t shows 0."""
        self.unfocus()
        self.key("r")
        assert self.wait_t(0.0) == 0.0, f"R did not reset t: {self.t_shown()}"
        harness.settle(self.page, 0.3)

    def shoot(self, shots, label: str):
        """A screenshot of the window, and a quarter-size copy: the back of the hall."""
        from PIL import Image

        path = shots / f"voila-lecture-{self.screen}-{label}.png"
        self.page.screenshot(path=str(path))
        small = shots / f"voila-lecture-{self.screen}-{label}-quarter.png"
        with Image.open(path) as im:
            w, h = self.page.viewport_size["width"], self.page.viewport_size["height"]
            im.resize((w // 4, h // 4), Image.LANCZOS).save(small)
        print(f"screenshot: {path} (quarter: {small})")
        return path

    def console_problems(self) -> list[str]:
        return list(self.console.errors)  # a request to another machine is one, too

    def close(self) -> None:
        self.context.close()


@pytest.fixture(scope="module", params=sorted(SCREENS))
def demo(request, browser, voila_server):
    d = Demo(browser, voila_server, request.param)
    print(f"\n[{d.screen}] demo opened in {d.opened_in:.1f}s")
    try:
        yield d
    finally:
        d.close()


def assert_console_clean(demo: Demo) -> None:
    bad = demo.console_problems()
    assert not bad, f"[{demo.screen}] console errors: " + " | ".join(bad)


def layout(page) -> dict:
    return page.evaluate(
        f"""() => {{
        const c = document.querySelector('{CANVAS}').getBoundingClientRect();
        const app = document.querySelector('.p2-lecture').getBoundingClientRect();
        const legend = document.querySelector('.p2-keys-legend');
        const l = legend ? legend.getBoundingClientRect() : null;
        const se = document.scrollingElement;
        // anything that scrolls inside the page (Voilà's templates scroll in a panel)
        const inner = [...document.querySelectorAll('body *')].filter(e => {{
            const s = getComputedStyle(e);
            return /(auto|scroll)/.test(s.overflowY) && e.scrollHeight > e.clientHeight + 1;
        }}).map(e => e.className || e.tagName);
        return {{
            innerWidth, innerHeight, scrollHeight: se.scrollHeight,
            canvasLeft: c.left, canvasRight: c.right, canvasTop: c.top,
            canvasBottom: c.bottom, canvasWidth: c.width, appBottom: app.bottom,
            legendBottom: l ? l.bottom : null, legendRight: l ? l.right : null,
            legendOverflows: legend ? legend.scrollWidth > legend.clientWidth + 1 : null,
            inner,
        }};
    }}"""
    )


def assert_fits(demo: Demo, what: str = "") -> dict:
    m = layout(demo.page)
    tag = f"[{demo.screen}{' ' + what if what else ''}]"
    print(f"{tag} layout: {m}")
    assert m["scrollHeight"] <= m["innerHeight"] + 1, f"{tag} the page scrolls: {m}"
    assert not m["inner"], f"{tag} something scrolls inside the page: {m['inner']}"
    assert m["canvasBottom"] <= m["innerHeight"], f"{tag} the slide is cut off: {m}"
    assert m["canvasTop"] >= 0 and m["canvasLeft"] >= 0, f"{tag} slide off-screen: {m}"
    assert m["appBottom"] <= m["innerHeight"] + 1, f"{tag} the controls are cut off: {m}"
    if m["legendBottom"] is not None:
        assert m["legendBottom"] <= m["innerHeight"], f"{tag} the key legend is cut off: {m}"
    share = m["canvasWidth"] / m["innerWidth"]
    assert share >= 0.75, f"{tag} the slide uses {share:.0%} of the width (< 75%): {m}"
    return m


# -- the page --------------------------------------------------------------------------------


def test_voila_token_is_required(voila_server):
    """Without the token Voilà sends the browser to its login page, not the app."""
    with urllib.request.urlopen(voila_server.base + "/", timeout=10) as r:
        assert "/login" in r.url, r.url


def test_demo_shows_no_code(demo, shots):
    page = demo.page
    problems = harness.page_problems(page)
    demo.shoot(shots, "start")
    assert not problems, "; ".join(problems)
    # no code: no input areas, no editors, no prompts
    # (markdown cells render inside .jp-InputArea too: only code cells count)
    code = page.locator(
        ".jp-CodeCell .jp-InputArea, .jp-CodeCell .jp-InputPrompt, .cm-editor, .CodeMirror"
    )
    visible = [code.nth(i) for i in range(code.count()) if code.nth(i).is_visible()]
    assert not visible, f"{len(visible)} code inputs visible in the Voilà app"
    text = page.inner_text("body")
    assert "import " not in text, "source code text shown in Voilà"
    assert "make demo" not in text and "Run All" not in text, "instructions for the operator"
    assert harness.canvas_ink(demo.canvas) > 0, "the slide is blank"
    assert_console_clean(demo)


def test_demo_fits_the_window(demo):
    """No scrolling, nothing cut off, the slide uses >= 75% of the width."""
    m = assert_fits(demo)
    print(f"[{demo.screen}] slide uses {m['canvasWidth'] / m['innerWidth']:.0%} of the width")
    # the slide is painted at a fixed 2560x1120 and scaled down: crisp at scale 2
    size = demo.canvas.evaluate("c => [c.width, c.height]")
    assert size == [2560, 1120], size
    assert_console_clean(demo)


@pytest.mark.parametrize(
    "width,height,scale", [(3840, 2160, 1), (1280, 1024, 1)], ids=["4k", "5to4"]
)
def test_demo_fits_other_screens(browser, voila_server, shots, width, height, scale):
    """From 1280x720 up to 4K, at any aspect ratio: a 4K screen and a 5:4 projector."""
    name = f"{width}x{height}"
    d = Demo(browser, voila_server, name, (width, height, scale))
    try:
        m = assert_fits(d)
        print(f"[{name}] slide uses {m['canvasWidth'] / m['innerWidth']:.0%} of the width")
        d.shoot(shots, "start")
        assert_console_clean(d)
    finally:
        d.close()


# -- the keys ---------------------------------------------------------------------------------


def test_hotkey_moves_t_with_nothing_focused(demo, shots):
    demo.reset()
    demo.unfocus()
    before = demo.digest()
    demo.key("ArrowRight", 2)
    t = demo.wait_t(0.10)
    assert t == pytest.approx(0.10), f"→ → with nothing focused: t shows {t}, not 0.10"
    after = harness.wait_pixels_change(demo.canvas, before)
    assert after != before, "→ moved t but the slide did not change"
    demo.key("ArrowLeft")
    assert demo.wait_t(0.05) == pytest.approx(0.05), "← did not step t back by 0.05"
    demo.shoot(shots, "t-moved")
    assert_console_clean(demo)


def test_play_advances_and_pauses(demo):
    demo.reset()
    demo.unfocus()
    t0 = demo.t_shown()
    demo.key("Space")
    deadline = time.monotonic() + 2.0  # Play holds ~0.5 s at t = 0, then 25 frames/s
    t = t0
    while time.monotonic() < deadline and t <= t0:
        time.sleep(0.05)
        t = demo.t_shown()
    assert t > t0, f"Space did not start Play: t stayed {t0} for 2 s"
    # how fast t runs (printed, not asserted: this is a busy 2-core test machine);
    # 25 frames per second of 0.02 each is 0.5 per second
    t1, s1 = demo.t_shown(), time.monotonic()
    harness.settle(demo.page, 0.6)
    t2, s2 = demo.t_shown(), time.monotonic()
    print(f"[{demo.screen}] Play runs t at {(t2 - t1) / (s2 - s1):.2f}/s (25 fps: 0.50/s)")
    demo.key("Space")
    harness.settle(demo.page, 0.4)  # frames already on their way land
    paused = demo.t_shown()
    harness.settle(demo.page, 0.8)
    assert demo.t_shown() == paused, f"Space again did not pause: {paused} -> {demo.t_shown()}"
    assert_console_clean(demo)


def test_preset_key_changes_the_picture(demo, shots):
    from polar2d.presets import PRESETS

    demo.reset()
    demo.unfocus()
    before = demo.digest()
    demo.key("3")
    want = list(PRESETS)[2]
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and demo.preset_shown() != want:
        time.sleep(0.05)
    assert demo.preset_shown() == want, f"3 chose {demo.preset_shown()!r}, not {want!r}"
    assert harness.wait_pixels_change(demo.canvas, before) != before, "3 did not redraw"
    # S snaps θ: the picture changes again
    snapped_from = demo.digest()
    demo.key("s")
    assert harness.wait_pixels_change(demo.canvas, snapped_from) != snapped_from, "S: no redraw"
    demo.shoot(shots, "preset3-snapped")
    assert_console_clean(demo)


def test_custom_matrices_show(demo, shots):
    page = demo.page
    demo.reset()
    page.locator(".p2-preset select").first.select_option(label="custom…")
    box = page.locator(".p2-custom-m1 input").first
    box.wait_for(state="visible")
    harness.settle(page, 0.5)
    assert_fits(demo, "custom row open")
    before = demo.digest()
    # typed key by key: the demo's keys (Space, 2, 0...) must stay in the entry box
    box.click()
    box.press("Control+a")
    box.press_sequentially("0, -2; 2, 0")
    box.press("Enter")
    after = harness.wait_pixels_change(demo.canvas, before)
    assert after != before, "a custom M1 = [[0, -2], [2, 0]] did not change the slide"
    assert demo.preset_shown() == "custom…", f"typing in the box chose {demo.preset_shown()!r}"
    assert demo.t_shown() == 0.0, "typing a space in the entry box started Play"
    assert not page.locator(".p2-message").first.inner_text().strip()
    demo.shoot(shots, "custom")
    good = demo.digest()
    box.fill("1, x; 0, 1")
    box.press("Enter")
    text = harness.wait_message(page)
    assert text, 'a bad custom M1 "1, x; 0, 1" showed no .p2-message'
    print(f"[{demo.screen}] bad custom M1 says: {text!r}")
    harness.settle(page, 0.8)
    assert demo.digest() == good, "a bad custom M1 changed the slide"
    demo.shoot(shots, "custom-bad")
    assert_console_clean(demo)


def test_drag_me1_on_the_slide(demo, shots):
    """Hands on the picture: drag the tip of Me₁ (F under M and R(θ)); M1 follows.

    The slide's M1 is not shown as entries, but the custom M1 box follows a drag, so
    choosing "custom…" afterwards shows the dragged matrix."""
    import numpy as np

    from polar2d.presets import PRESETS
    from polar2d.scene.lecture import LectureScene

    page = demo.page
    demo.reset()
    M1 = np.array(PRESETS[demo.preset_shown()], dtype=float)
    knob = LectureScene(np.eye(2), M1).knob  # the same slide, in Python: where the tips are
    tip, target = M1[:, 0], np.array([-0.5, 0.5])
    start = knob.p_shape.to_pixels(tip)
    assert knob.handle_at(*start) == 0
    before = demo.digest()
    box = page.locator(".p2-custom-m1 input").first
    start_text = box.input_value()
    harness.drag_on_canvas(page, demo.canvas, start, knob.p_shape.to_pixels(target))
    assert harness.wait_pixels_change(demo.canvas, before) != before, "the drag changed nothing"

    def matrix(text):
        return np.array(harness.numbers_in(text)).reshape(2, 2)

    # the drag rounds to steps of 0.05; the drop point may round to the next step
    def dropped(text):
        return np.allclose(matrix(text)[:, 0], target, atol=0.051)

    t0 = time.monotonic()
    shown = harness.wait_until(box.input_value, dropped)
    took = time.monotonic() - t0
    print(f"[{demo.screen}] dragged Me₁ from {tip} to {target}: M1 = {shown!r} ({took:.1f}s)")
    assert shown != start_text, "the custom M1 box did not follow the drag"
    got = matrix(shown)
    assert dropped(shown), f"Me₁ dropped at {target.tolist()}: M1 is {shown!r}"
    assert np.allclose(got[:, 1], M1[:, 1]), f"dragging Me₁ changed Me₂: {shown!r}"
    harness.wait_pixels_stable(demo.canvas, quiet=0.6)
    demo.shoot(shots, "dragged")
    assert_console_clean(demo)


def test_sliders_move_the_slide(demo, shots):
    """Every θ / t slider moves the slide (focused sliders keep their own keys)."""
    demo.reset()
    moved = harness.check_every_slider(demo.page)
    assert moved >= 2, f"the lecture demo has {moved} θ/t sliders (.p2-theta / .p2-t) moving it"
    assert not harness.page_problems(demo.page, grace=1)
    assert_fits(demo, "after the sliders")
    demo.shoot(shots, "sliders-moved")
    assert_console_clean(demo)


def test_no_console_errors(demo):
    """Last on each page: nothing but the offline font messages in its console."""
    if demo.console.errors:
        print(f"[{demo.screen}] console errors:\n  " + "\n  ".join(demo.console.errors))
    assert_console_clean(demo)
