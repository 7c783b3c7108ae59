"""Voilà settings of ``make demo`` that need code; the others are in voila.json beside it.

Voilà reads both files from the directory that ``--Voila.config_file_paths`` names.

jupyter_server culls a kernel that has no page connected once it has been idle for
``MappingKernelManager.cull_idle_timeout`` seconds. That is how a closed or reloaded
page's kernel goes (Voilà's own shutdown beacon is refused: voila-dashboards/voila#1458).
But a kernel is idle *before* its page connects, too: with ten pages opened at once on
two cores, pages connected more than ten seconds after their notebook had run, and a
preheated kernel waits idle in its pool for as long as nobody asks. Both were culled
before their page connected, and their slide never painted (docs/performance.md).
So the demo's kernels are culled only after a page has connected to them; one that no
page has reached is stopped ``first_page_timeout`` seconds after the culler first saw it.
"""

from datetime import timedelta

from jupyter_server._tz import utcnow
from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
from traitlets import Integer


class DemoKernelManager(AsyncMappingKernelManager):
    """Culls the kernels of pages that have gone, never one whose page is on its way."""

    first_page_timeout = Integer(
        600,
        config=True,
        help="Seconds a kernel may wait for its page to connect before it is culled.",
    )

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._paged = set()  # kernels a page has connected to
        self._waiting = {}  # kernel id -> when the culler first saw it without a page

    def notify_connect(self, kernel_id):
        super().notify_connect(kernel_id)
        self._paged.add(kernel_id)
        self._waiting.pop(kernel_id, None)

    async def cull_kernel_if_idle(self, kernel_id):
        if kernel_id not in self._paged:
            since = self._waiting.setdefault(kernel_id, utcnow())
            if utcnow() - since < timedelta(seconds=self.first_page_timeout):
                return None
        return await super().cull_kernel_if_idle(kernel_id)


c = get_config()  # noqa: F821 - traitlets gives the config files get_config
c.VoilaConfiguration.multi_kernel_manager_class = DemoKernelManager
