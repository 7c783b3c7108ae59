"""The class hub's settings; ``jupyterhub_config.py`` calls :func:`configure`.

Standard library only (``make hub`` checks the settings with the system's Python before
it installs anything); the spawner is in ``class_spawner.py``.

Everything a lecturer sets comes from the environment (``make hub`` passes it on):

==================  ====================================================================
``HUB_PASSWORD``    the class's shared password (required, at least 8 characters)
``HUB_PORT``        the port on 127.0.0.1 the class opens (default 8000); the proxy's
                    API listens on ``HUB_PORT + 1`` and the hub itself on ``HUB_PORT + 2``
``HUB_CLASS``       the class list, one user name a line (default ``hub/class.txt``);
                    ``lecturer`` is always added
``HUB_DIR``         the hub's own state: database, cookie secret, homes, the exchange
                    (default ``.hub`` in the repository, ignored by git)
``HUB_LESSONS``     a folder of notebooks to hand out instead of the lessons that come
                    with polar2d
``HUB_CULL_IDLE``   seconds a server may sit idle before the culler stops it (default
                    3600; 0 turns the culler off)
``HUB_MEM_LIMIT``   the memory a student's process may take, e.g. ``2G`` (default); see
                    ``class_spawner.py`` for what that limits here
==================  ====================================================================
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

HUB = Path(__file__).resolve().parent
REPO = HUB.parent
LECTURER = "lecturer"
COURSE_ID = "polar2d"  # the course id of course/nbgrader_config.py
PROXY = HUB / "node_modules" / ".bin" / "configurable-http-proxy"
MIN_PASSWORD = 8  # what JupyterHub's shared-password authenticator asks for
# JupyterHub lower-cases names; keep to what is safe in a path and a URL
NAME = re.compile(r"[a-z0-9][a-z0-9._-]{0,63}")
SIZE = re.compile(r"(\d+(?:\.\d+)?)\s*([KMGT]?)B?", re.I)


class HubConfigError(ValueError):
    """A setting the hub cannot start with; the message is one line for the lecturer."""


def parse_size(text: str) -> int:
    """``"2G"`` -> bytes (K, M, G, T are powers of 1024).

    >>> parse_size("2G"), parse_size("512M"), parse_size("1.5g")
    (2147483648, 536870912, 1610612736)
    """
    m = SIZE.fullmatch(text.strip())
    if not m:
        raise HubConfigError(f"HUB_MEM_LIMIT must be a size such as 2G or 512M, not {text!r}")
    return int(float(m.group(1)) * 1024 ** " KMGT".index(m.group(2).upper() or " "))


def read_class_list(path: Path) -> list[str]:
    """The user names of a class list: one a line; blank lines and ``#`` comments skipped.

    Names are lower-cased (as JupyterHub does); a name it could not use is refused
    with its line number. Duplicates count once.
    """
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as exc:
        raise HubConfigError(f"cannot read the class list {path}: {exc}") from None
    names: list[str] = []
    for number, line in enumerate(lines, 1):
        name = line.split("#", 1)[0].strip().lower()
        if not name:
            continue
        if not NAME.fullmatch(name):
            raise HubConfigError(
                f"{path}, line {number}: {name[:40]!r} is not a user name (letters, digits, "
                "'.', '_' or '-', starting with a letter or digit, at most 64)"
            )
        if name not in names:
            names.append(name)
    return names


@dataclass
class Settings:
    password: str
    port: int = 8000
    class_list: Path = HUB / "class.txt"
    hub_dir: Path = REPO / ".hub"
    lessons: Path | None = None
    cull_idle: int = 3600
    mem_limit: int = 2 * 1024**3
    students: list[str] = field(default_factory=list)

    @property
    def users(self) -> list[str]:
        return [*self.students, LECTURER] if LECTURER not in self.students else self.students

    @property
    def homes(self) -> Path:
        return self.hub_dir / "home"

    @property
    def exchange(self) -> Path:
        return self.hub_dir / "exchange"

    @property
    def ports(self) -> dict[str, int]:
        return {
            "HUB_PORT": self.port,
            "the proxy's API (HUB_PORT + 1)": self.port + 1,
            "the hub (HUB_PORT + 2)": self.port + 2,
        }

    @classmethod
    def from_environ(cls, env: dict[str, str] | None = None) -> Settings:
        env = os.environ if env is None else env
        password = env.get("HUB_PASSWORD", "")
        if not password:
            raise HubConfigError(
                "set HUB_PASSWORD to the class's shared password, e.g. "
                "HUB_PASSWORD='some words only the class knows' make hub"
            )
        if len(password) < MIN_PASSWORD:
            raise HubConfigError(f"HUB_PASSWORD must have at least {MIN_PASSWORD} characters")
        port = _int(env, "HUB_PORT", 8000, 1, 65533)
        class_list = Path(env.get("HUB_CLASS") or HUB / "class.txt")
        lessons = Path(env["HUB_LESSONS"]) if env.get("HUB_LESSONS") else None
        if lessons is not None and not lessons.is_dir():
            raise HubConfigError(f"HUB_LESSONS={lessons} is not a folder")
        return cls(
            password=password,
            port=port,
            class_list=class_list,
            hub_dir=Path(env.get("HUB_DIR") or REPO / ".hub").resolve(),
            lessons=lessons.resolve() if lessons else None,
            cull_idle=_int(env, "HUB_CULL_IDLE", 3600, 0, 10**7),
            mem_limit=parse_size(env.get("HUB_MEM_LIMIT") or "2G"),
            students=read_class_list(class_list),
        )


def _int(env, name: str, default: int, low: int, high: int) -> int:
    text = env.get(name) or str(default)
    try:
        value = int(text)
    except ValueError:
        value = low - 1
    if not low <= value <= high:
        raise HubConfigError(f"{name} must be a whole number from {low} to {high}, not {text!r}")
    return value


def role(name: str) -> str:
    return "lecturer" if name == LECTURER else "student"


def course_env(name: str, exchange: str, hub: Path = HUB, course: Path = REPO / "course"):
    """What a user's server must know of the course, as environment variables: the hub
    configuration of ``hub/jupyter`` (and ``hub/jupyter/student`` for a student), the
    role, nbgrader's exchange, and for the lecturer the course folder to copy.

    The same on every hub: ``class_spawner.py`` here, ``hub/tljh/polar2d.py`` on The
    Littlest JupyterHub, the hook in ``hub/z2jh/values.yaml`` on Kubernetes.

    >>> course_env("ada", "/x", Path("/r/hub"))["JUPYTER_CONFIG_PATH"]
    '/r/hub/jupyter/student:/r/hub/jupyter'
    """
    who = role(name)
    config = [hub / "jupyter" / "student"] if who == "student" else []
    env = {
        "JUPYTER_CONFIG_PATH": os.pathsep.join(map(str, [*config, hub / "jupyter"])),
        "POLAR2D_ROLE": who,
        "POLAR2D_EXCHANGE": str(exchange),
    }
    if who == "lecturer":
        env["POLAR2D_COURSE"] = str(course)
    return env


def configure(c, s: Settings) -> None:
    """Fill JupyterHub's config ``c`` for the class ``s``."""
    hub_dir = s.hub_dir
    c.JupyterHub.ip = "127.0.0.1"
    c.JupyterHub.port = s.port
    c.JupyterHub.hub_ip = "127.0.0.1"
    c.JupyterHub.hub_port = s.port + 2
    c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{s.port + 1}"
    c.ConfigurableHTTPProxy.command = [str(PROXY)]
    c.ConfigurableHTTPProxy.pid_file = str(hub_dir / "proxy.pid")
    # the hub's database and cookie secret live with its state, outside the tracked files
    c.JupyterHub.db_url = f"sqlite:///{hub_dir / 'jupyterhub.sqlite'}"
    c.JupyterHub.cookie_secret_file = str(hub_dir / "jupyterhub_cookie_secret")
    c.JupyterHub.pid_file = str(hub_dir / "jupyterhub.pid")
    # "Your server is starting up" reloads itself, in case its scripts missed "ready"
    c.JupyterHub.template_paths = [str(HUB / "templates")]
    # Ctrl-C stops every server and the proxy (JupyterHub's defaults, said aloud)
    c.JupyterHub.cleanup_servers = True
    c.JupyterHub.cleanup_proxy = True

    # who may log in: the class list and the lecturer, with the one shared password
    c.JupyterHub.authenticator_class = "shared-password"
    c.SharedPasswordAuthenticator.user_password = s.password
    c.Authenticator.allowed_users = set(s.users)

    c.JupyterHub.spawner_class = "class_spawner.ClassSpawner"  # hub/class_spawner.py
    c.ClassSpawner.home_dir_template = str(s.homes / "{username}")
    c.ClassSpawner.hub_dir = str(hub_dir)
    c.ClassSpawner.lessons = str(s.lessons or "")
    c.ClassSpawner.popen_kwargs = {"stdin": subprocess.DEVNULL}
    c.Spawner.cmd = [sys.executable, str(HUB / "singleuser.py")]
    c.Spawner.args = ["--allow-root"] if os.geteuid() == 0 else []
    c.Spawner.default_url = "/lab/tree/polar2d-lessons"
    c.Spawner.mem_limit = s.mem_limit
    # twenty students logging in at once on two cores start their servers slowly
    c.Spawner.start_timeout = 300
    c.Spawner.http_timeout = 300

    # a server nobody has used for HUB_CULL_IDLE seconds is stopped (its files stay)
    if s.cull_idle:
        c.JupyterHub.services = [
            {
                "name": "idle-culler",
                "command": [
                    sys.executable,
                    "-m",
                    "jupyterhub_idle_culler",
                    f"--timeout={s.cull_idle}",
                    f"--cull-every={max(10, min(600, s.cull_idle // 6))}",
                ],
            }
        ]
        c.JupyterHub.load_roles = [
            {
                "name": "idle-culler",
                "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
                "services": ["idle-culler"],
            }
        ]
