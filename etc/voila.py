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
page has reached is stopped ``first_page_timeout`` seconds after the culler first saw it
(120 s: twenty pages opened at once on two cores all painted within 90 s).

Every page load starts a kernel (about 140 MB), whether its page ever connects or not: a
page reloaded in a loop would start one per load. So the server runs at most
``max_kernels`` kernels (open pages, pages on their way, and a preheated pool, if any);
a page beyond that gets a short page that says why, and no kernel. With the culling
above, a reload loop holds at most ``max_kernels`` kernels, each for about
``first_page_timeout`` seconds.

Nothing the page loads comes from another machine (a hall may have no network): the
page is Voila's lab template without its CDN links, the template ``polar2d`` in
``jupyter-data/`` beside this file, which Voila finds among Jupyter's data directories
(``JUPYTER_PATH``).
"""

import math
import os
from datetime import timedelta
from pathlib import Path

from jupyter_server._tz import utcnow
from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
from tornado import web
from traitlets import Integer

#: what a page beyond ``max_kernels`` says (the reason of its HTTP status: plain ASCII)
REFUSED = (
    "This demo already runs {n} kernels, the most it starts at once. The kernel of a "
    "page that was closed, reloaded or never finished loading stops within {wait}; "
    "close the tabs you do not need, then reload this page."
)


class DemoKernelManager(AsyncMappingKernelManager):
    """Culls the kernels of pages that have gone, never one whose page is on its way,
    and starts no more than ``max_kernels``."""

    first_page_timeout = Integer(
        120,
        config=True,
        help="Seconds a kernel may wait for its page to connect before it is culled.",
    )
    max_kernels = Integer(
        20,
        config=True,
        help="The most kernels the server runs at once; a page beyond is refused (0: no limit).",
    )

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._paged = set()  # kernels a page has connected to
        self._waiting = {}  # kernel id -> when the culler first saw it without a page

    async def start_kernel(self, *, kernel_id=None, **kwargs):
        if kernel_id is None and self.max_kernels > 0:
            # nothing between this count and the new kernel's entry among the pending
            # ones waits, so pages that arrive together cannot all slip past it
            running = len(set(self._kernels) | set(self._pending_kernels))
            if running >= self.max_kernels:
                reason = REFUSED.format(n=running, wait=self._cull_time())
                self.log.warning("refused a page: %s kernels running", running)
                raise web.HTTPError(503, reason=reason)
        return await super().start_kernel(kernel_id=kernel_id, **kwargs)

    def _cull_time(self):
        """How long a kernel without a page lives at most, in words ("3 minutes")."""
        longest = max(self.first_page_timeout, self.cull_idle_timeout)
        seconds = longest + 2 * max(self.cull_interval, 0)
        return f"{seconds} seconds" if seconds < 120 else f"{math.ceil(seconds / 60)} minutes"

    def remove_kernel(self, kernel_id):
        self._paged.discard(kernel_id)
        self._waiting.pop(kernel_id, None)
        return super().remove_kernel(kernel_id)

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


#: Jupyter data directory of the page template (voila/templates/polar2d)
DATA = Path(__file__).resolve().parent / "jupyter-data"
if str(DATA) not in os.environ.get("JUPYTER_PATH", "").split(os.pathsep):
    os.environ["JUPYTER_PATH"] = os.pathsep.join(
        filter(None, [str(DATA), os.environ.get("JUPYTER_PATH")])
    )

c = get_config()  # noqa: F821 - traitlets gives the config files get_config
c.VoilaConfiguration.multi_kernel_manager_class = DemoKernelManager
c.VoilaConfiguration.template = "polar2d"
