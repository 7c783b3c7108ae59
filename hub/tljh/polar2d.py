"""The polar2d course on The Littlest JupyterHub (docs/hub.md, "A course of 30").

With the repository at /srv/polar2d and polar2d installed in TLJH's user environment
(``sudo /opt/tljh/user/bin/pip install -e "/srv/polar2d[lab,hub]"``), link this file
into /opt/tljh/config/jupyterhub_config.d/ and run ``sudo tljh-config reload``. Every
user's server then starts as on ``make hub``: the lessons synced into
~/polar2d-lessons, the lecturer's ~/course, nbgrader's exchange in /srv/nbgrader/exchange.
TLJH's own settings do the rest: the login (``tljh-config set auth.type ...``), the
memory limit per user (``tljh-config set limits.memory 1G``, enforced by systemd), the
idle culler (``services.cull.timeout``).
"""

import sys
from pathlib import Path

REPO = Path("/srv/polar2d")
USER_PYTHON = "/opt/tljh/user/bin/python"
EXCHANGE = "/srv/nbgrader/exchange"

sys.path.insert(0, str(REPO / "hub"))
import polar2d_hub  # noqa: E402

c = get_config()  # noqa: F821 (JupyterHub provides it)

c.Spawner.cmd = [USER_PYTHON, str(REPO / "hub" / "singleuser.py")]
c.Spawner.default_url = "/lab/tree/polar2d-lessons"


def course_environment(spawner):
    env = polar2d_hub.course_env(spawner.user.name, EXCHANGE, REPO / "hub", REPO / "course")
    spawner.environment = {**spawner.environment, **env}


c.Spawner.pre_spawn_hook = course_environment
