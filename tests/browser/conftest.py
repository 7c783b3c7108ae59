"""Fixtures for the browser tests: one lab server and one Chromium per session.

Locally, without ``/usr/bin/chromium`` or Python playwright, every browser test skips
and says how to install them; under CI (``CI=true``) that is a failure instead.
"""

from __future__ import annotations

import importlib.util
import os

import pytest

from . import harness

IN_CI = os.environ.get("CI", "").lower() in ("1", "true", "yes")


def skip_or_fail(reason: str) -> None:
    """Skip locally; under CI a missing prerequisite must fail, never skip silently."""
    if IN_CI:
        pytest.fail(f"CI=true and the browser tests cannot run: {reason}", pytrace=False)
    pytest.skip(reason)


def widgets_module() -> str:
    """The module the app notebooks import the explorers from.

    ``POLAR2D_BROWSER_WIDGETS`` names another module (developing the harness against
    a stand-in); the default is the package's own ``polar2d.widgets``.
    """
    return os.environ.get("POLAR2D_BROWSER_WIDGETS", "polar2d.widgets")


def require_widgets() -> str:
    name = widgets_module()
    if name == "polar2d.widgets" and importlib.util.find_spec("polar2d.widgets") is None:
        skip_or_fail("polar2d.widgets does not exist yet")
    return name


# The app notebooks the tests add to the server's copy of notebooks/ (never to the repo).
def app_notebooks() -> dict[str, list[str]]:
    mod = widgets_module()
    return {
        "zz_browser_knob.ipynb": [
            f"from {mod} import knob_explorer",
            "app = knob_explorer()\napp",
        ],
        # what the harness must catch: a widget shown as text, a view that cannot be
        # rendered ("Error displaying widget"), an error output
        "zz_browser_broken.ipynb": [
            "import ipywidgets as w\nprint(w.FloatSlider(value=0.5))",
            "from traitlets import Unicode\n\n"
            "class NoView(w.FloatSlider):\n"
            "    _view_name = Unicode('NoSuchView').tag(sync=True)\n\n"
            "NoView()",
            "s = w.FloatSlider()\ns.add_class('p2-t')\n\n"
            "def boom(change):\n"
            "    raise RuntimeError('p2 callback failed')\n\n"
            "s.observe(boom, names='value')\ns",
            "1 / 0",
        ],
        "zz_browser_interp.ipynb": [
            f"from {mod} import interp_explorer",
            "app = interp_explorer()\napp",
        ],
        # the lecture demo in Lab: its keys work while the pointer is over it
        "zz_browser_lecture.ipynb": [
            "from polar2d.apps.lecture import lecture_demo",
            "demo = lecture_demo()\ndemo",
        ],
    }


@pytest.fixture(scope="session")
def browser():
    problem = harness.chromium_problem()
    if problem:
        skip_or_fail(problem)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = harness.launch_browser(pw)
        harness.watch_requests(b)
        try:
            yield b
        finally:
            b.close()
    assert not harness.OUTSIDE[_reported[0] :], (  # after the last test, too
        "requests that left the machine: " + "; ".join(harness.OUTSIDE[_reported[0] :])
    )


_reported = [0]  # how many of harness.OUTSIDE a test has failed on


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "asks_another_machine: a test of the network guards, whose page does"
    )


@pytest.fixture(autouse=True)
def stays_on_this_machine(request):
    """Fail a test whose pages (or its fixtures' pages) asked another machine for
    anything: in a lecture hall with no network, each would be a failed request."""
    yield
    new = harness.OUTSIDE[_reported[0] :]
    _reported[0] = len(harness.OUTSIDE)
    if request.node.get_closest_marker("asks_another_machine") is None:
        assert not new, "requests that left the machine: " + "; ".join(new)


@pytest.fixture(scope="session")
def lab_server(browser):
    server = harness.Server("lab", harness.notebooks_dir(), extra=app_notebooks())
    try:
        server.start()
        print(f"\njupyter lab up in {server.started_in:.1f}s at {server.base} ({server.home})")
        yield server
    finally:
        server.cleanup()


@pytest.fixture
def lab_page(browser, lab_server):
    """A fresh browser context and page; the kernels it started are stopped after."""
    # tall enough that an app (e.g. the lecture demo's two figures) fits in one screenshot
    context = browser.new_context(viewport={"width": 1400, "height": 1500})
    page = context.new_page()
    page.set_default_timeout(30_000)
    page.console = harness.ConsoleLog(page)
    try:
        yield page
    finally:
        context.close()
        try:
            lab_server.shutdown_kernels()
        except OSError:
            pass


@pytest.fixture
def offline_page(browser):
    """A page whose every request other than file: and data: is aborted and recorded."""
    context = browser.new_context(viewport={"width": 1200, "height": 800})
    outside: list[str] = []

    def route(r):
        url = r.request.url
        if url.startswith(("file:", "data:")):
            r.continue_()
        else:
            outside.append(url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.on("request", lambda req: None if req.url.startswith(("file:", "data:"))
            else outside.append(req.url))  # fmt: skip
    page.set_default_timeout(15_000)
    page.console = harness.ConsoleLog(page)
    page.outside = outside
    try:
        yield page
    finally:
        context.close()


@pytest.fixture(scope="session")
def shots():
    d = harness.screenshots_dir()
    print(f"\nscreenshots go to {d}")
    return d
