"""The class hub's spawner: ``c.JupyterHub.spawner_class = "class_spawner.ClassSpawner"``."""

from __future__ import annotations

import os
import resource
import sys
from pathlib import Path

from jupyterhub.spawner import SimpleLocalProcessSpawner
from polar2d_hub import course_env
from traitlets import Unicode


class ClassSpawner(SimpleLocalProcessSpawner):
    """Each user's server as a local process with its own home (JupyterHub's
    ``SimpleLocalProcessSpawner``: every server runs as the Unix user who started the
    hub, so it isolates nobody; it is for one machine and a first try).

    On top of it:

    - ``mem_limit`` is enforced, which LocalProcessSpawner leaves to others: each process
      of the server (the server, each kernel, each terminal) may map at most
      ``mem_limit`` of address space (``RLIMIT_AS``); a cell that asks for more gets a
      ``MemoryError``. That is a limit per process, not per user: a student with three
      kernels may use three times it. A limit per user needs a spawner that puts the
      server in a cgroup (The Littlest JupyterHub's systemd spawner, Kubernetes;
      ``docs/hub.md``).
    - the server reads nothing from the terminal the hub runs in (Jupyter would ask
      "Shutdown this Jupyter server (y/[n])?" there on Ctrl-C): ``popen_kwargs``.
    - the environment says where the course lives (the ``hub/jupyter`` config, the
      exchange, the lessons, and for the lecturer the course folder).
    """

    hub_dir = Unicode(config=True, help="The hub's state folder (HUB_DIR).")
    lessons = Unicode("", config=True, help="A folder of notebooks to hand out.")

    def make_preexec_fn(self, name):
        home_preexec = super().make_preexec_fn(name)
        limit = int(self.mem_limit or 0)

        def preexec():
            home_preexec()
            if limit:
                resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

        return preexec

    def get_env(self):
        env = super().get_env()
        env.pop("MPLBACKEND", None)
        bindir = str(Path(sys.executable).parent)
        env["PATH"] = os.pathsep.join([bindir, env.get("PATH", os.defpath)])
        env.update(course_env(self.user.name, str(Path(self.hub_dir) / "exchange")))
        if self.lessons:
            env["POLAR2D_LESSONS"] = self.lessons
        return env
