"""The demo's Voilà server leaves no kernel behind, and loads only the extensions it needs.

Issue 17: Voilà's shutdown beacon on page close gets ``403 '_xsrf' argument missing``
(voila-dashboards/voila#1458, open), so every closed tab or reload kept its kernel
(~120 MB). ``etc/voila.json`` culls kernels that have no page connected and have been
idle for ``cull_idle_timeout`` seconds, checked every ``cull_interval``; here both are
short (10 s and 5 s) so that the test takes seconds, not minutes. A page left open is
never culled (``cull_connected`` is false).

The same file allows only the lab extensions the slide needs: a broken extension
installed beside them (as nbgrader's can be, in a student's environment) does not
load, and the console stays clean; with every extension allowed, it does break.
"""

from __future__ import annotations

import json
import time

import pytest

from . import harness
from .test_voila import CANVAS, DEMO, DEMO_CELLS, Demo

pytestmark = pytest.mark.browser

IDLE, INTERVAL = 10, 5
SHORT_CULL = (
    f"--MappingKernelManager.cull_idle_timeout={IDLE}",
    f"--MappingKernelManager.cull_interval={INTERVAL}",
)


def kernels(server) -> list[int]:
    """The kernel processes of the server (its ipykernel children)."""
    return server._children(server.proc.pid)


def wait_kernels(server, want: int, timeout: float) -> tuple[int, float]:
    """Poll until the server has ``want`` kernels; (how many, seconds waited)."""
    t0 = time.monotonic()
    n = len(kernels(server))
    while n != want and time.monotonic() - t0 < timeout:
        time.sleep(0.5)
        n = len(kernels(server))
    return n, time.monotonic() - t0


@pytest.fixture
def server(browser):
    s = harness.Server(
        "voila", harness.notebooks_dir(), notebook=DEMO, flags=SHORT_CULL, extra={DEMO: DEMO_CELLS}
    )
    try:
        s.start()
        yield s
    finally:
        s.cleanup()


def test_closed_and_reloaded_viewers_leave_no_kernel(browser, server):
    kept = Demo(browser, server, "720p")
    viewers = [Demo(browser, server, "720p") for _ in range(3)]
    try:
        assert len(kernels(server)) == 4, "one kernel per open page"
        for v in viewers:  # as a tab closes: beforeunload sends Voila's beacon
            v.page.close(run_before_unload=True)
            v.close()
        for _ in range(2):  # a reload is a new page, and a new kernel
            kept.page.reload(wait_until="domcontentloaded")
            harness.wait_canvases_painted(kept.page, CANVAS, timeout=90_000)
        print(f"after 3 closed and 2 reloads: {len(kernels(server))} kernels")
        n, waited = wait_kernels(server, 1, timeout=IDLE + 2 * INTERVAL + 30)
        refused = server.log_path.read_text().count("'_xsrf' argument missing")
        print(f"{n} kernel(s) left {waited:.1f} s later (cull {IDLE} s idle, every {INTERVAL} s);")
        print(f"the shutdown beacon was refused {refused} times (voila#1458)")
        assert n == 1, f"{n} kernels alive; only the open page's should be"
        # the page left open, idle for longer than the cull time, still answers
        time.sleep(IDLE + INTERVAL)
        assert len(kernels(server)) == 1, "the kernel of the open page was culled"
        kept.unfocus()
        kept.key("ArrowRight")
        assert kept.wait_t(0.05) == pytest.approx(0.05), "the open slide stopped answering"
    finally:
        for v in (kept, *viewers):
            try:
                v.close()
            except Exception:  # noqa: BLE001 - closed already
                pass


def page_extensions(page) -> list[str]:
    data = page.evaluate("() => document.getElementById('jupyter-config-data').textContent")
    return sorted(e["name"] for e in json.loads(data)["federated_extensions"])


def broken_extension(root) -> str:
    """A lab extension whose code throws when it loads; returns its labextensions dir."""
    ext = root / "labextensions" / "p2-broken-extension"
    (ext / "static").mkdir(parents=True)
    (ext / "package.json").write_text(
        json.dumps(
            {
                "name": "p2-broken-extension",
                "version": "0.1.0",
                "jupyterlab": {"_build": {"load": "static/remoteEntry.js", "extension": "./x"}},
            }
        )
    )
    (ext / "static" / "remoteEntry.js").write_text('throw new Error("p2 broken extension");\n')
    return str(root / "labextensions")


@pytest.mark.parametrize("allow", ["etc", "all"])
def test_only_the_allowed_extensions_load(browser, tmp_path, allow):
    flags = [f"--VoilaConfiguration.extra_labextensions_path={broken_extension(tmp_path)}"]
    if allow == "all":  # Voila's default: every extension found
        flags.append("--VoilaConfiguration.extension_allowlist=[]")
    s = harness.Server(
        "voila",
        harness.notebooks_dir(),
        notebook=DEMO,
        flags=tuple(flags),
        extra={DEMO: DEMO_CELLS},
    )
    try:
        s.start()
        if allow == "all":
            context = browser.new_context()
            page = context.new_page()
            console = harness.ConsoleLog(page)
            page.goto(s.url("/"), wait_until="load")
            page.wait_for_timeout(3000)
            loaded = page_extensions(page)
            context.close()
            assert "p2-broken-extension" in loaded, loaded
            assert any("p2 broken extension" in e for e in console.errors), console.errors
            return
        d = Demo(browser, s, "1080p")
        try:
            loaded = page_extensions(d.page)
            print(f"extensions the page loads: {loaded}")
            conf = json.loads((harness.VOILA_CONFIG / "voila.json").read_text())
            assert set(loaded) <= set(conf["VoilaConfiguration"]["extension_allowlist"])
            assert "p2-broken-extension" not in loaded and "jupyter-matplotlib" not in loaded
            d.reset()  # the slide works: R, then → moves t
            d.key("ArrowRight")
            assert d.wait_t(0.05) == pytest.approx(0.05)
            assert not d.console_problems(), d.console_problems()
        finally:
            d.close()
    finally:
        s.cleanup()
