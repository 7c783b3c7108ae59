"""The JupyterLite site of the lessons (``make lite``) in headless Chromium.

The site is built as ``make lite`` builds it (tests/test_lite.py) and served over HTTP
from 127.0.0.1; every request to another address is refused and recorded. JupyterLab
itself must come up from the site alone, list the lessons, offer the Pyodide
kernel and open a lesson on its install cell. The kernel would then fetch Pyodide from
its CDN, which this machine cannot reach: that part is not tested here
(docs/jupyterlite.md).
"""

from __future__ import annotations

import functools
import http.server
import threading

import pytest

from ..test_lite import LESSONS, lite_site  # noqa: F401  (the fixture)
from . import harness

pytestmark = [pytest.mark.browser, pytest.mark.slow]


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # no line per request
        pass


@pytest.fixture(scope="module")
def served(lite_site):  # noqa: F811
    handler = functools.partial(Quiet, directory=str(lite_site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", harness.free_port()), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()


@pytest.mark.asks_another_machine  # Pyodide's CDN, refused: the one host it may ask
def test_the_site_opens_a_lesson_from_itself(browser, served, shots):
    from playwright.sync_api import Error as PlaywrightError

    context = browser.new_context(viewport={"width": 1280, "height": 800})
    outside: list[str] = []

    def route(r):
        try:
            if r.request.url.startswith(served):
                r.continue_()
            else:
                outside.append(r.request.url)
                r.abort()
        except PlaywrightError:  # its page or worker went first (the kernel's, often)
            pass

    context.route("**/*", route)
    page = context.new_page()
    page.set_default_timeout(60_000)
    page.console = harness.ConsoleLog(page)
    try:
        page.goto(f"{served}/lab/index.html")
        items = page.locator(".jp-DirListing-item")
        harness.wait_for(lambda: items.count() == len(LESSONS), 90.0)
        names = page.locator(".jp-DirListing-item .jp-DirListing-itemText").all_inner_texts()
        assert sorted(n.strip() for n in names) == LESSONS
        page.locator(".jp-LauncherCard", has_text="Python (Pyodide)").first.wait_for()
        page.locator(".jp-DirListing-item", has_text="02_the_knob").dblclick()
        first = page.locator(".jp-Notebook .jp-Cell").first
        first.wait_for()
        install = "%pip install -q polar2d"
        assert harness.wait_for(lambda: install in first.inner_text(), 30.0), first.inner_text()
        page.locator(".jp-Notebook .jp-MarkdownCell", has_text="Lesson 2").first.wait_for()
        page.wait_for_timeout(5_000)  # the kernel starts, and asks for Pyodide
        page.screenshot(path=str(shots / "lite_lesson.png"))
        # the one address outside the site is Pyodide's CDN, which the kernel loads
        hosts = {url.split("/")[2] for url in outside}
        assert hosts <= {"cdn.jsdelivr.net"}, sorted(outside)[:5]
        print(f"\nrequests outside the site (refused): {sorted(set(outside))[:3]}")
    finally:
        context.close()
