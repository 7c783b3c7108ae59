"""The lecture demo served by Voilà (as ``make demo`` serves it): an app, no code."""

from __future__ import annotations

import urllib.request

import pytest

from . import harness
from .conftest import skip_or_fail

pytestmark = pytest.mark.browser

DEMO = "06_lecture_demo.ipynb"


@pytest.fixture(scope="module")
def voila_server(browser):
    if not (harness.notebooks_dir() / DEMO).exists():
        skip_or_fail(f"{harness.notebooks_dir() / DEMO} does not exist")
    server = harness.Server("voila", harness.notebooks_dir(), notebook=DEMO)
    try:
        server.start()
        print(f"\nvoila up in {server.started_in:.1f}s: {' '.join(server.command())}")
        yield server
    finally:
        server.cleanup()


def test_voila_token_is_required(voila_server):
    """Without the token Voilà sends the browser to its login page, not the app."""
    with urllib.request.urlopen(voila_server.base + "/", timeout=10) as r:
        assert "/login" in r.url, r.url


def test_lecture_demo_in_voila(browser, voila_server, shots):
    # tall: Voilà's lab template scrolls inside its own panel, so a full-page
    # screenshot is only as tall as the viewport
    context = browser.new_context(viewport={"width": 1400, "height": 1800})
    page = context.new_page()
    page.set_default_timeout(30_000)
    console = harness.ConsoleLog(page)
    try:
        harness.open_voila(page, voila_server)
        problems = harness.page_problems(page)
        path = shots / "voila-lecture-demo.png"
        page.screenshot(path=str(path), full_page=True)
        print(f"screenshot: {path}")
        assert not problems, "; ".join(problems)
        # no code: no input areas, no editors, no prompts
        # (markdown cells render inside .jp-InputArea too: only code cells count)
        code = page.locator(
            ".jp-CodeCell .jp-InputArea, .jp-CodeCell .jp-InputPrompt, .cm-editor, .CodeMirror"
        )
        visible = [code.nth(i) for i in range(code.count()) if code.nth(i).is_visible()]
        assert not visible, f"{len(visible)} code inputs visible in the Voilà app"
        assert "import " not in page.inner_text("body"), "source code text shown in Voilà"
        assert page.locator(".jupyter-matplotlib canvas").count() >= 1
        moved = harness.check_every_slider(page)
        assert moved >= 1, "the lecture demo has no θ/t slider (.p2-theta / .p2-t) to move"
        path = shots / "voila-lecture-demo-moved.png"
        page.screenshot(path=str(path), full_page=True)
        print(f"{moved} sliders moved their figures; screenshot: {path}")
        assert not harness.page_problems(page, grace=1)
        if console.errors:
            print("console errors:\n  " + "\n  ".join(console.errors))
        assert not console.widget_errors(), console.widget_errors()
    finally:
        context.close()
