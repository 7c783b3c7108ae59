"""The demo's Voila kernel manager (etc/voila.py) culls a kernel only after its page went.

Measured under load (docs/performance.md): with plain culling, a kernel whose page had
not connected yet -- ten pages opened at once, or a preheated kernel just handed out --
was culled before its page connected, and that slide never painted.
"""

import asyncio
import concurrent.futures
from datetime import timedelta
from pathlib import Path
from types import SimpleNamespace

import pytest

pytest.importorskip("jupyter_server")
from jupyter_server._tz import utcnow  # noqa: E402
from traitlets.config.loader import PyFileConfigLoader  # noqa: E402

ETC = Path(__file__).resolve().parents[1] / "etc"


@pytest.fixture
def manager():
    config = PyFileConfigLoader("voila.py", path=str(ETC)).load_config()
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


def test_the_demo_uses_it_with_the_culling_of_voila_json():
    import json

    conf = json.loads((ETC / "voila.json").read_text(encoding="utf-8"))
    assert conf["MappingKernelManager"]["cull_idle_timeout"] > 0
    config = PyFileConfigLoader("voila.py", path=str(ETC)).load_config()
    cls = config.VoilaConfiguration.multi_kernel_manager_class
    assert cls.__name__ == "DemoKernelManager" and cls.first_page_timeout.default_value >= 60
