"""The demo's Voila settings (etc/voila.py): its kernel manager and its page template.

Measured under load (docs/performance.md): with plain culling, a kernel whose page had
not connected yet -- ten pages opened at once, or a preheated kernel just handed out --
was culled before its page connected, and that slide never painted. So a kernel is
culled only after its page went, or ``first_page_timeout`` after it came without one;
and since every page load starts a kernel, at most ``max_kernels`` run at once. The
page template loads nothing from another machine.
"""

import asyncio
import concurrent.futures
import re
import time
import urllib.error
import urllib.request
from datetime import timedelta
from pathlib import Path
from types import SimpleNamespace

import pytest

pytest.importorskip("jupyter_server")
from jupyter_server._tz import utcnow  # noqa: E402
from traitlets.config.loader import PyFileConfigLoader  # noqa: E402

ETC = Path(__file__).resolve().parents[1] / "etc"


def demo_config(monkeypatch):
    """etc/voila.py's config (the JUPYTER_PATH it sets is put back after the test)."""
    monkeypatch.delenv("JUPYTER_PATH", raising=False)
    return PyFileConfigLoader("voila.py", path=str(ETC)).load_config()


@pytest.fixture
def manager(monkeypatch):
    config = demo_config(monkeypatch)
    cls = config.VoilaConfiguration.multi_kernel_manager_class
    km = cls(cull_idle_timeout=10, cull_interval=5)
    km.culled = []

    async def shutdown_kernel(kernel_id, *args, **kwargs):
        km.culled.append(kernel_id)

    km.shutdown_kernel = shutdown_kernel
    return km


def idle_kernel(km, kid="k1", idle_s=3600):
    km._kernels[kid] = SimpleNamespace(
        execution_state="idle",
        last_activity=utcnow() - timedelta(seconds=idle_s),
        kernel_spec=SimpleNamespace(metadata={}),
        kernel_name="python3",
    )
    km._kernel_connections[kid] = 0
    return kid


def cull(km, kid):
    # a loop of its own, in a thread: an earlier test (Playwright's sync API) may have
    # left an event loop running in this one
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        pool.submit(asyncio.run, km.cull_kernel_if_idle(kid)).result(timeout=60)
    return kid in km.culled


def test_a_kernel_whose_page_has_not_connected_yet_stays(manager):
    kid = idle_kernel(manager)  # its notebook ran an hour ago; no page yet
    assert not cull(manager, kid)
    assert not cull(manager, kid)


def test_a_kernel_whose_page_has_gone_is_culled(manager):
    kid = idle_kernel(manager)
    manager.notify_connect(kid)
    assert not cull(manager, kid)  # the page is open: never culled (cull_connected false)
    manager.notify_disconnect(kid)
    assert cull(manager, kid)


def test_a_kernel_no_page_ever_reaches_goes_after_first_page_timeout(manager):
    manager.first_page_timeout = 0
    assert cull(manager, idle_kernel(manager))


def test_the_demo_uses_it_with_the_culling_of_voila_json(monkeypatch):
    import json

    conf = json.loads((ETC / "voila.json").read_text(encoding="utf-8"))
    assert conf["MappingKernelManager"]["cull_idle_timeout"] > 0
    config = demo_config(monkeypatch)
    cls = config.VoilaConfiguration.multi_kernel_manager_class
    assert cls.__name__ == "DemoKernelManager" and cls.first_page_timeout.default_value >= 60
    assert 0 < cls.max_kernels.default_value <= 40


def test_the_demo_page_is_the_lab_template_without_its_cdn_links(monkeypatch):
    import json
    import os

    config = demo_config(monkeypatch)
    name = config.VoilaConfiguration.template
    data = os.environ["JUPYTER_PATH"].split(os.pathsep)[0]  # where Voila looks first
    template = Path(data) / "voila" / "templates" / name
    assert json.loads((template / "conf.json").read_text())["base_template"] == "lab"
    for page in ("index.html.j2", "page.html"):
        text = (template / page).read_text(encoding="utf-8")
        assert not OUTSIDE.findall(text), (page, OUTSIDE.findall(text))


def test_a_page_beyond_max_kernels_is_refused_with_a_message(manager):
    from tornado import web

    manager.max_kernels = 2
    idle_kernel(manager, "k1")
    idle_kernel(manager, "k2")
    with pytest.raises(web.HTTPError) as refused:
        start(manager)
    assert refused.value.status_code == 503
    reason = refused.value.reason
    assert "already runs 2 kernels" in reason and "reload this page" in reason, reason
    assert reason.isascii() and "\n" not in reason  # an HTTP status line
    # a kernel that goes frees its place, and is forgotten
    manager.notify_connect("k1")
    manager.remove_kernel("k1")
    assert "k1" not in manager._paged and "k1" not in manager._kernels


def start(km):
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        return pool.submit(asyncio.run, km.start_kernel(kernel_name="python3")).result(60)


# The bound, on a real Voila server with short times: two kernels at most, a page that
# never connects (urllib runs no JavaScript) culled after 3 s without a page.
BOUND = (
    "--DemoKernelManager.max_kernels=2",
    "--DemoKernelManager.first_page_timeout=3",
    "--MappingKernelManager.cull_idle_timeout=2",
    "--MappingKernelManager.cull_interval=1",
)
# a reference from the page to another machine: src=, href=, import(), url()
OUTSIDE = re.compile(
    r"""(?:src|href)\s*=\s*["']?(?:https?:)?//|import\(\s*["']https?://|url\(\s*["']?https?://"""
)


def get(server, timeout=120):
    """(status, body) of the Voila page, as a browser that runs no script gets it."""
    try:
        with urllib.request.urlopen(server.url("/"), timeout=timeout) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as err:
        return err.code, err.read().decode()


@pytest.mark.slow
def test_pages_that_never_connect_hold_few_kernels_for_a_short_time():
    from .browser import harness

    notebook = "zz_bound.ipynb"
    server = harness.Server(
        "voila", Path("/nonexistent"), notebook=notebook, extra={notebook: ["1 + 1"]}, flags=BOUND
    )
    try:
        server.start(timeout=120)
        kernels = lambda: len(server._children(server.proc.pid))  # noqa: E731
        pages = [get(server) for _ in range(4)]  # a page reloaded in a loop
        statuses = [status for status, _ in pages]
        print(f"4 loads: {statuses}, {kernels()} kernels")
        assert statuses == [200, 200, 503, 503], statuses
        assert kernels() == 2
        refused = pages[2][1]
        assert "already runs 2 kernels" in refused and "reload this page" in refused
        for status, body in pages[1:3]:  # neither the slide nor the refusal asks another machine
            assert not OUTSIDE.findall(body), (status, OUTSIDE.findall(body))
        t0 = time.monotonic()
        while kernels() and time.monotonic() - t0 < 60:
            time.sleep(0.5)
        gone = time.monotonic() - t0
        print(f"the never-connected kernels were gone {gone:.1f} s later")
        assert kernels() == 0, "pages that never connected kept their kernels"
        assert get(server)[0] == 200, "no room again once they were gone"
    finally:
        server.cleanup()
