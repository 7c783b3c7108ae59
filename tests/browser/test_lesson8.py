"""Lesson 8 in JupyterLab, in headless Chromium: it runs, the explorer hides its curves
until they are ticked, and folding the arm collapses the linear elbow on screen.

Screenshots of the explorer at its start, with the curves, and folded, at a 1280x800
window, go to ``artifacts/screenshots/lab-lesson8-*.png``.
"""

from __future__ import annotations

import pytest

from . import harness
from .test_lab import assert_clean, run_notebook, shooter
from .test_lesson7 import changed_fraction, small, wait_change, wait_painted

pytestmark = pytest.mark.browser

NAME = "08_skinning.ipynb"
APP = ".p2-skin-explorer"
CANVAS = "canvas.p2-skin-figure"


def test_lesson8_explorer_reveals_its_curves_and_folds(browser, lab_server, shots):
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    page = context.new_page()
    page.set_default_timeout(60_000)
    page.console = harness.ConsoleLog(page)
    try:
        took = run_notebook(page, lab_server, NAME)
        print(f"{NAME}: opened and ran in {took:.1f}s")
        assert_clean(page, NAME, console=False)
        app = page.locator(APP).first
        app.evaluate("a => a.scrollIntoView({block: 'start'})")
        canvas = app.locator(CANVAS).first
        start = wait_painted(canvas)
        shoot = shooter(page, shots, "lab-lesson8")
        shoot("start")
        assert not app.locator(".p2-curves input").first.is_checked()

        # the curves appear when ticked
        app.locator(".p2-curves input").first.check()
        curves, seconds = wait_change(canvas, start)
        assert seconds < 10, "ticking the curves changed nothing on the canvas"
        harness.wait_kernel_quiet(page, quiet=0.8)
        shoot("curves")

        # F over the app folds the arm: the linear elbow collapses, the readout says so
        # (the ticked box keeps the focus, and a focused input keeps its keys: leave it)
        page.evaluate("() => document.activeElement.blur()")
        canvas.hover()
        page.keyboard.press("f")
        folded, seconds = wait_change(canvas, curves)
        assert seconds < 10 and changed_fraction(folded, curves) > 0.002
        readout = app.locator(".p2-readout").first
        page.wait_for_function(
            """() => /collapsed the elbow to a point/.test(
                document.querySelector('.p2-skin-explorer .p2-readout').innerText)"""
        )
        assert "elbow det = 0.000" in readout.inner_text()
        harness.wait_kernel_quiet(page, quiet=0.8)
        app.evaluate("a => a.scrollIntoView({block: 'start'})")
        shoot("folded")
        assert small(canvas) != start
        assert_clean(page, NAME)
    finally:
        context.close()
        try:
            lab_server.shutdown_kernels()
        except OSError:
            pass
