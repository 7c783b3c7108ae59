"""The lecture plan walked through in the browser: the deck served by Voilà, as ``make
demo`` serves it, at 1920x1080 and 1280x720.

Every **Keys** line of ``course/lecture_plan.md`` is pressed in order with nothing
focused (the scene menu picked with the mouse where the plan says "menu"), and after
each the scene menu, the preset menu and the blank screen say where the plan says the
deck is. Each key's picture is timed (press to pixels still) and each landing is
photographed (``artifacts/screenshots/plan-*.png``).
"""

from __future__ import annotations

import statistics
import time

import pytest

from ..test_lecture_plan import KEY_NAMES, TARGET, key_lines, plan_text
from . import harness

pytestmark = pytest.mark.browser

DEMO = "06_lecture_demo.ipynb"
CANVAS = "canvas.p2-deck-figure"
KNOWN_CONSOLE = ("Failed to load resource: net::ERR_NAME_NOT_RESOLVED",)


@pytest.fixture(scope="module")
def server(browser):
    s = harness.Server("voila", harness.notebooks_dir(), notebook=DEMO)
    try:
        s.start()
        yield s
    finally:
        s.cleanup()


def _open(page, server):
    harness.open_voila(page, server)
    canvas = page.locator(CANVAS).first
    page.wait_for_function(
        """sel => { const c = document.querySelector(sel);
                    const w = Math.round(c.getBoundingClientRect().width * devicePixelRatio);
                    return Math.abs(c.width - w) <= 1; }""",
        arg=CANVAS,
        timeout=60_000,
        polling=200,
    )
    harness.wait_pixels_stable(canvas, quiet=0.4)
    return canvas


def _where(page):
    return page.evaluate(
        """() => ({scene: document.querySelector('.p2-scene select').selectedIndex,
                   preset: (s => s.options[s.selectedIndex]?.text.replace(/\u00a0/g, ' '))(
                       document.querySelector('.p2-preset select')),
                   blank: document.querySelector('.p2-deck').classList.contains('p2-blank')})"""
    )


@pytest.mark.parametrize("size", [(1920, 1080), (1280, 720)], ids=["1080p", "720p"])
def test_the_plan_walked_through_in_voila(browser, server, shots, size):
    context, page, console = harness.screen_page(browser, *size)
    times, label, errors = [], f"{size[0]}x{size[1]}", []
    try:
        canvas = _open(page, server)
        for number, moves in key_lines(plan_text()):
            for k, (new_page, keys, target) in enumerate(moves):
                if new_page:  # class 2: the deck opened again, in a page of its own
                    errors += console.errors
                    context.close()
                    context, page, console = harness.screen_page(browser, *size)
                    canvas = _open(page, server)
                for key in keys:
                    before = harness.canvas_digest(canvas)
                    t0 = time.perf_counter()
                    if key.startswith("menu "):
                        page.select_option(".p2-scene select", index=int(key.split()[1]) - 1)
                    else:
                        page.evaluate(
                            "() => document.activeElement && document.activeElement.blur()"
                        )
                        page.keyboard.press(KEY_NAMES.get(key, key))
                    harness.wait_pixels_change(canvas, before)
                    harness.wait_pixels_stable(canvas, quiet=0.3)
                    times.append(time.perf_counter() - t0 - 0.3)
                now = _where(page)
                said = f"line {number}: {keys} → {target}; the page shows {now}"
                if target == "blank":
                    assert now["blank"], said
                    continue
                scene, _step, _steps, preset = TARGET.match(target).groups()
                assert not now["blank"] and now["scene"] == int(scene) - 1, said
                if preset:
                    assert now["preset"] == preset, said
                page.screenshot(path=str(shots / f"plan-{label}-line{number}-{k + 1}.png"))
        errors += console.errors
        problems = [e for e in errors if not any(s in e for s in KNOWN_CONSOLE)]
        assert not problems, problems
    finally:
        context.close()
    print(
        f"\n[{label}] {len(times)} keys, picture still after "
        f"p50 {1e3 * statistics.median(times):.0f} ms, max {1e3 * max(times):.0f} ms"
    )
