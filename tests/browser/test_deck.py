"""The deck served by Voilà, as ``make demo`` serves it.

At 1920x1080 with nothing focused, PageDown steps through every step of the nine
scenes and PageUp goes back; B blanks the canvas; Home returns to the first scene as it
was left. The canvas paints one canvas pixel per device pixel at 720p, 1080p and at
device scale 2. Screenshots of every scene at 1280x720, and at quarter size (the back
of the hall), go to ``artifacts/screenshots/``.

Pixels are compared on a small copy of the canvas (``drawImage`` into a small canvas,
then ``getImageData``: :func:`harness.canvas_digest`), after they have stopped changing.
"""

from __future__ import annotations

import time

import pytest

from . import harness

pytestmark = pytest.mark.browser

DEMO = "06_lecture_demo.ipynb"
CANVAS = "canvas.p2-deck-figure"

# what the canvas is shown at, against what it paints: one canvas pixel per device pixel
CANVAS_JS = """sel => {
    const c = document.querySelector(sel), r = c.getBoundingClientRect();
    const se = document.scrollingElement;
    return {cssWidth: r.width, cssHeight: r.height, bottom: r.bottom, left: r.left,
            width: c.width, height: c.height, dpr: devicePixelRatio,
            innerWidth, innerHeight, scrollHeight: se.scrollHeight, scrollWidth: se.scrollWidth};
}"""
# how dark the canvas is: the brightest channel of a small copy (0 = black)
BRIGHTEST_JS = """c => {
    const s = document.createElement('canvas'); s.width = 200; s.height = 100;
    const x = s.getContext('2d'); x.drawImage(c, 0, 0, 200, 100);
    const d = x.getImageData(0, 0, 200, 100).data;
    let m = 0;
    for (let i = 0; i < d.length; i += 4) m = Math.max(m, d[i], d[i + 1], d[i + 2]);
    return m;
}"""


@pytest.fixture(scope="module")
def server(browser):
    s = harness.Server("voila", harness.notebooks_dir(), notebook=DEMO)
    try:
        s.start()
        print(f"\nvoila up in {s.started_in:.1f}s: {' '.join(s.command())}")
        yield s
    finally:
        s.cleanup()


@pytest.fixture(scope="module")
def steps():
    """How many steps each scene has (the deck, built here as the page builds it)."""
    from polar2d.apps.deck import deck

    return [len(s.steps) for s in deck().model.slides]


class Deck:
    """One Voilà page of the deck at one screen size (a kernel of its own)."""

    def __init__(self, browser, server, width, height, scale=1):
        self.name = f"{width}x{height}" + (f"@{scale}" if scale != 1 else "")
        self.context, self.page, self.console = harness.screen_page(browser, width, height, scale)
        t0 = time.perf_counter()
        harness.open_voila(self.page, server)
        self.canvas = self.page.locator(CANVAS).first
        # the kernel hears the canvas's size and paints at one pixel per device pixel
        self.page.wait_for_function(
            """sel => { const c = document.querySelector(sel);
                        const w = Math.round(c.getBoundingClientRect().width * devicePixelRatio);
                        return Math.abs(c.width - w) <= 1; }""",
            arg=CANVAS,
            timeout=60_000,
            polling=200,
        )
        self.opened_in = time.perf_counter() - t0
        self.digest()

    def scene(self) -> int:
        return self.page.locator(".p2-scene select").first.evaluate("s => s.selectedIndex")

    def digest(self) -> str:
        return harness.wait_pixels_stable(self.canvas, quiet=0.4)

    def key(self, key: str) -> str:
        """Press ``key`` with nothing focused; the canvas's pixels once they changed."""
        before = harness.canvas_digest(self.canvas)
        self.page.evaluate("() => document.activeElement && document.activeElement.blur()")
        self.page.keyboard.press(key)
        harness.wait_pixels_change(self.canvas, before)
        return self.digest()

    def measure(self) -> dict:
        return self.page.evaluate(CANVAS_JS, CANVAS)

    def shoot(self, shots, label: str):
        from PIL import Image

        path = shots / f"voila-deck-{self.name}-{label}.png"
        self.page.screenshot(path=str(path))
        small = shots / f"voila-deck-{self.name}-{label}-quarter.png"
        w, h = self.page.viewport_size["width"], self.page.viewport_size["height"]
        with Image.open(path) as im:
            im.resize((w // 4, h // 4), Image.LANCZOS).save(small)
        print(f"screenshot: {path} (quarter: {small})")

    def console_problems(self) -> list[str]:
        return list(self.console.errors)  # a request to another machine is one, too

    def close(self):
        self.context.close()


@pytest.fixture(scope="module")
def hd(browser, server):
    d = Deck(browser, server, 1920, 1080)
    print(f"\n[{d.name}] deck opened in {d.opened_in:.1f}s: {d.measure()}")
    try:
        yield d
    finally:
        d.close()


def test_one_canvas_pixel_per_device_pixel_at_1080p(hd):
    m = hd.measure()
    print(f"[{hd.name}] {m}")
    assert abs(m["width"] - m["cssWidth"] * m["dpr"]) <= 1, m
    assert m["cssWidth"] >= 0.95 * m["innerWidth"], f"the canvas is narrow: {m}"
    assert m["bottom"] <= m["innerHeight"] and m["scrollHeight"] <= m["innerHeight"] + 1, m
    assert not hd.console_problems(), hd.console_problems()


def test_page_down_steps_through_nine_scenes_and_page_up_goes_back(hd, steps, shots):
    assert hd.scene() == 0
    seen = {(0, 0): hd.digest()}  # (scene, step) -> pixels
    first = {0: seen[(0, 0)]}  # scene -> pixels when it first appears
    for index, n in enumerate(steps):
        for step in range(n):
            if (index, step) == (0, 0):
                continue
            seen[(index, step)] = pixels = hd.key("PageDown")
            if step == 0:
                assert hd.scene() == index, f"PageDown did not bring scene {index + 1}"
                first[index] = pixels
    distinct = set(first.values())
    print(f"[{hd.name}] {len(seen)} steps, {len(distinct)} distinct scenes")
    assert len(first) == len(steps) == 9, "a scene never came"
    assert len(distinct) == len(steps), "the scenes do not all look different"
    assert len(set(seen.values())) == len(seen), "two steps look the same"
    hd.shoot(shots, "last-step")
    # PageUp goes back a step, then into the scene before, at the step it was left on
    k = len(steps) - 1
    last = (k, steps[k] - 1)
    for back in [(k, j) for j in range(steps[k] - 2, -1, -1)] + [(k - 1, steps[k - 1] - 1)]:
        pixels = hd.key("PageUp")
        assert pixels == seen[back], f"PageUp from {last} did not show {back} again"
        last = back
    assert hd.scene() == k - 1
    assert not hd.console_problems(), hd.console_problems()


def test_b_blanks_and_home_returns(hd, steps):
    before = hd.digest()
    hd.key("b")
    brightest = hd.canvas.evaluate(BRIGHTEST_JS)
    assert brightest <= 8, f"B: the canvas is not black (brightest channel {brightest})"
    legend = hd.page.locator(".p2-keys-legend").first
    assert not legend.is_visible() or legend.evaluate(
        "e => getComputedStyle(e).visibility === 'hidden'"
    ), "B left the key legend on the screen"
    assert hd.key("b") == before, "B again did not bring the same picture back"
    hd.key("Home")
    assert hd.scene() == 0
    assert not hd.console_problems(), hd.console_problems()


@pytest.mark.parametrize("size", [(1280, 720, 1), (1440, 900, 2)], ids=["720p", "hidpi"])
def test_every_scene_on_a_small_screen_and_from_the_back(browser, server, steps, shots, size):
    """Each scene with its first answer shown, at 720p (and at quarter size) and on a
    HiDPI laptop: one canvas pixel per device pixel, nothing cut off."""
    d = Deck(browser, server, *size)
    try:
        m = d.measure()
        print(f"[{d.name}] {m}")
        assert abs(m["width"] - m["cssWidth"] * m["dpr"]) <= 1, m
        assert m["bottom"] <= m["innerHeight"], f"the canvas is cut off: {m}"
        px = 0.035 * m["cssHeight"] * m["dpr"]
        print(f"[{d.name}] 3.5 % of the picture's height: {px:.1f} device px")
        for index, n in enumerate(steps):
            d.key("PageDown")  # the answer to the scene's first question
            assert d.scene() == index
            d.shoot(shots, f"scene{index + 1}")
            if index < len(steps) - 1:
                for _ in range(n - 1):
                    d.key("PageDown")
        assert not d.console_problems(), d.console_problems()
    finally:
        d.close()


def test_axe_finds_nothing_critical_or_serious_on_the_deck(hd):
    """Every control of the deck has a name (the menus, Play's buttons, the sliders'
    handles); axe-core finds nothing critical or serious on the Voilà page, on the
    first scene and with the pair-of-your-own row open."""
    from .conftest import skip_or_fail

    problem = harness.axe_problem()
    if problem:
        skip_or_fail(problem)
    page = hd.page
    select = page.locator(".p2-preset select").first
    preset = select.evaluate("s => s.options[s.selectedIndex].text")
    try:
        for when in ("the scene shown", "the pair-of-your-own row open"):
            if when != "the scene shown":
                select.select_option(label="custom…")
                page.locator(".p2-custom-m0 input").first.wait_for(state="visible")
            found = harness.axe_violations(page)
            ours, _ = harness.blocking(found)
            print(f"[{hd.name}] {when}: {sorted({v['impact'] + ' ' + v['id'] for v in found})}")
            assert not ours, f"the deck ({when}):\n" + harness.axe_report(ours)
    finally:
        select.select_option(label=preset)  # the deck as the other tests left it
