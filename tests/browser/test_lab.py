"""Every lesson notebook in JupyterLab, in headless Chromium, as a student sees it.

nbval runs the kernel side only; these tests catch what only a browser shows: an
"Error displaying widget" box, a figure stuck on "Loading widget...", a slider shown
as the text ``FloatSlider(value=0.0)``, a widget-manager error in the console.
"""

from __future__ import annotations

import re
import time
import urllib.error
import urllib.request

import pytest

from . import harness
from .conftest import require_widgets, skip_or_fail

pytestmark = pytest.mark.browser

NOTEBOOKS = harness.notebook_names()


def stem(name: str) -> str:
    return re.sub(r"\.ipynb$", "", name)


def shooter(page, shots, prefix: str, element=None):
    """A function ``shoot(label)`` that saves a screenshot and prints its path."""

    def shoot(label: str) -> None:
        path = shots / f"{prefix}-{label}.png"
        target = element if element is not None else page
        if element is not None:
            element.scroll_into_view_if_needed()
        target.screenshot(path=str(path))
        print(f"screenshot: {path}")

    return shoot


def run_notebook(page, server, name: str) -> float:
    t0 = time.perf_counter()
    harness.open_lab_notebook(page, server, name)
    harness.run_all_cells(page)
    return time.perf_counter() - t0


def assert_clean(page, name: str, console: bool = True) -> None:
    """No visible problem on the page; with ``console``, none in the console either.

    (The console is checked last in each test, so that a console error does not hide
    what the rest of the test would find.)
    """
    problems = harness.page_problems(page)
    assert not problems, f"{name}: " + "; ".join(problems)
    if not console:
        return
    widget_console = page.console.widget_errors()
    if page.console.errors:
        print(f"{name}: console errors:\n  " + "\n  ".join(page.console.errors))
    assert not widget_console, f"{name}: widget-manager errors in the browser console: " + (
        "; ".join(widget_console)
    )


def test_there_are_notebooks():
    if not NOTEBOOKS:
        skip_or_fail(f"no notebooks in {harness.notebooks_dir()}")


def test_lab_token_is_required(lab_server):
    """Token auth is on: the API refuses a request without it."""
    with pytest.raises(urllib.error.HTTPError) as err:
        urllib.request.urlopen(f"{lab_server.base}/api/contents", timeout=10)
    assert err.value.code in (401, 403)
    with urllib.request.urlopen(lab_server.url("/api/contents"), timeout=10) as r:
        assert r.status == 200


def test_harness_sees_broken_widgets(lab_page, lab_server):
    """The checks can fail: a notebook with the three failures must show all three."""
    page = lab_page
    run_notebook(page, lab_server, "zz_browser_broken.ipynb")
    harness.press_slider(page, "p2-t", "ArrowRight", 2)  # its callback raises
    # the kernel's report of the failed callback reaches Lab's log console; on a busy
    # machine that takes more than a second or two
    harness.wait_log_console_count(page, timeout=20)
    problems = " | ".join(harness.page_problems(page, grace=3))
    assert "widget shown as text: 'FloatSlider(value=0.5" in problems
    assert "Click to show javascript error" in problems
    assert "ZeroDivisionError" in problems
    assert "p2 callback failed" in problems
    assert page.console.widget_errors(), page.console.errors


@pytest.mark.asks_another_machine
def test_harness_sees_a_request_leave_the_machine(browser, tmp_path):
    """Every page of the tests is watched: conftest.stays_on_this_machine fails a test
    on any request that leaves the machine (this one is marked as meaning to)."""
    before = len(harness.OUTSIDE)
    page = tmp_path / "leaky.html"
    page.write_text('<!DOCTYPE html><link rel="stylesheet" href="https://cdn.example.org/a.css">')
    context = browser.new_context()
    try:
        context.new_page().goto(page.as_uri())
        assert harness.wait_for(lambda: len(harness.OUTSIDE) > before, 5.0)
    finally:
        context.close()
    assert harness.OUTSIDE[before].endswith("<- https://cdn.example.org/a.css")


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_renders_in_lab(lab_page, lab_server, shots, name):
    page = lab_page
    took = run_notebook(page, lab_server, name)
    print(f"{name}: opened and ran in {took:.1f}s")
    assert_clean(page, name, console=False)
    # one screenshot per figure output, so a person can look at every app
    figures = page.locator(
        ".jp-OutputArea-output:has(canvas.p2-canvas), "
        ".jp-OutputArea-output[data-mime-type='image/png']"
    )
    for i in range(figures.count()):
        shooter(page, shots, f"lab-{stem(name)}", figures.nth(i))(f"figure{i + 1}")
    shooter(page, shots, f"lab-{stem(name)}")("page")
    moved = harness.check_every_slider(page)
    print(f"{name}: {figures.count()} figures, {moved} θ/t sliders moved their figures")
    assert_clean(page, name)


APPS = {
    "knob": ("zz_browser_knob.ipynb", "p2-knob-figure", harness.check_knob_app),
    "interp": ("zz_browser_interp.ipynb", "p2-interp-figure", harness.check_interp_app),
}


@pytest.mark.parametrize("app_name", sorted(APPS))
def test_explorer_in_lab(lab_page, lab_server, shots, app_name):
    """θ / t move the figure and the readout, snap zeroes the residual, a bad entry
    shows a message and leaves the figure alone."""
    require_widgets()
    notebook, figure_cls, check = APPS[app_name]
    page = lab_page
    run_notebook(page, lab_server, notebook)
    assert_clean(page, f"{app_name} explorer", console=False)
    app = harness.app_root(page, figure_cls)
    result = check(page, app, shooter(page, shots, f"lab-{app_name}-explorer", app))
    print(f"{app_name} explorer: {result}")
    assert_clean(page, f"{app_name} explorer")
