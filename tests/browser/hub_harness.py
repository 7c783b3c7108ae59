"""A class hub for the browser tests (``test_hub.py``) and ``benchmarks/bench_hub.py``.

:class:`ClassHub` runs what ``make hub`` runs (``hub/launch.py``), on three free ports of
127.0.0.1, over a temporary state folder (database, cookie secret, homes, exchange) and
a class list of its own. It stops the hub as Ctrl-C in a terminal does (SIGINT to the
launcher's process group) and says which of the processes the hub had started are
still running after it.

The rest is what a user does, with a logged-in browser context: log in at the hub's
login form; call their own server's REST API with the context's session cookies
(``server_api``); run a shell command in a terminal of their own server
(``run_in_terminal``: the terminal REST API and its websocket, as JupyterLab's terminal
uses them), so that nbgrader runs as that user's server runs it, in that user's home,
with that user's environment. Nothing here imports playwright.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
HUB = REPO / "hub"
sys.path.insert(0, str(HUB))

import launch  # noqa: E402 - hub/launch.py: the process helpers the launcher uses
import polar2d_hub  # noqa: E402


def hub_problem() -> str | None:
    """Why a class hub cannot start here, or None when it can."""
    if importlib.util.find_spec("jupyterhub") is None:
        return "JupyterHub is not installed: pip install -e '.[hub]' (make hub does it)"
    if importlib.util.find_spec("nbgrader") is None:
        return "nbgrader is not installed: pip install -e '.[hub]' (make hub does it)"
    if not polar2d_hub.PROXY.exists():
        return (
            "configurable-http-proxy is not installed in hub/node_modules: "
            "`make hub-proxy` (npm ci in hub/; needs Node.js 20+ and npm)"
        )
    return None


def free_ports(n: int = 3, tries: int = 200) -> int:
    """A port ``p`` of 127.0.0.1 such that ``p .. p + n - 1`` are all free now."""
    for _ in range(tries):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            base = s.getsockname()[1]
        if base + n < 65536 and not any(launch.port_taken(base + k) for k in range(n)):
            return base
    raise RuntimeError(f"found no {n} free ports in a row")


class ClassHub:
    """``hub/launch.py`` for ``students`` (plus the lecturer), with its own state folder."""

    def __init__(self, students: list[str], env: dict[str, str] | None = None):
        self.dir = Path(tempfile.mkdtemp(prefix="polar2d-hub-"))
        self.state = self.dir / "state"
        self.class_list = self.dir / "class.txt"
        self.class_list.write_text("\n".join(students) + "\n", encoding="utf-8")
        self.students = list(students)
        self.password = "class-" + secrets.token_hex(8)
        self.port = free_ports(3)
        self.base = f"http://127.0.0.1:{self.port}"
        self.log_path = self.dir / "hub.log"
        self.env = dict(os.environ)
        self.env.pop("MPLBACKEND", None)
        self.env.update(
            HUB_PASSWORD=self.password,
            HUB_PORT=str(self.port),
            HUB_DIR=str(self.state),
            HUB_CLASS=str(self.class_list),
            **(env or {}),
        )
        self.proc: subprocess.Popen | None = None
        self.started_in = float("nan")

    def command(self) -> list[str]:
        return [sys.executable, str(HUB / "launch.py")]

    def start(self, timeout: float = 120.0) -> ClassHub:
        t0 = time.perf_counter()
        self._log = open(self.log_path, "wb")  # noqa: SIM115 - closed in cleanup()
        self.proc = subprocess.Popen(
            self.command(),
            cwd=REPO,
            env=self.env,
            stdin=subprocess.DEVNULL,
            stdout=self._log,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # a terminal's foreground job: Ctrl-C reaches the group
        )
        deadline = time.monotonic() + timeout
        while True:
            if self.proc.poll() is not None:
                code = self.proc.returncode
                raise RuntimeError(f"the hub exited with {code}:\n{self.log_tail()}")
            try:
                with urllib.request.urlopen(self.base + "/hub/health", timeout=5) as r:
                    if r.status == 200:
                        break
            except (urllib.error.URLError, OSError):
                pass
            if time.monotonic() > deadline:
                self.cleanup()
                raise TimeoutError(f"the hub did not answer in {timeout:.0f}s:\n{self.log_tail()}")
            time.sleep(0.3)
        self.started_in = time.perf_counter() - t0
        return self

    def processes(self) -> dict[int, int]:
        """The launcher and every process below it, ``{pid: start time}``."""
        if self.proc is None or self.proc.poll() is not None:
            return {}
        return {self.proc.pid: launch._stat(self.proc.pid)[1], **launch.descendants(self.proc.pid)}

    def interrupt(self, timeout: float = 150.0) -> tuple[dict[int, str], dict[int, str]]:
        """Ctrl-C: SIGINT to the launcher's process group, as a terminal sends it.

        Returns ``(before, left)``, each ``{pid: command line}``: the processes running
        just before, and those of them still running once the launcher has exited (and
        5 s more).
        """
        before = self.processes()
        names = {pid: command_line(pid) for pid in before}
        os.killpg(self.proc.pid, signal.SIGINT)
        self.proc.wait(timeout=timeout)
        left = launch.wait_gone(before, 5.0)
        return names, {pid: names[pid] for pid in left}

    def cleanup(self) -> None:
        """Stop the hub (Ctrl-C, then force) and remove its folder."""
        if self.proc is not None and self.proc.poll() is None:
            seen = self.processes()
            try:
                self.interrupt()
            except subprocess.TimeoutExpired:
                seen.update(self.processes())
            launch.kill_all(seen, signal.SIGKILL)
            launch.wait_gone(seen, 10.0)
        log = getattr(self, "_log", None)
        if log is not None and not log.closed:
            log.close()
        shutil.rmtree(self.dir, ignore_errors=True)

    def home(self, user: str) -> Path:
        return self.state / "home" / user

    def log_text(self) -> str:
        try:
            return self.log_path.read_text(errors="replace")
        except OSError:
            return ""

    def log_tail(self, n: int = 60) -> str:
        return "\n".join(self.log_text().splitlines()[-n:]) or "(no log)"

    def server(self, user: str) -> UserServer:
        return UserServer(self, user)

    def __enter__(self) -> ClassHub:
        return self.start()

    def __exit__(self, *exc) -> None:
        self.cleanup()


class UserServer:
    """One user's server behind the hub, as ``harness.open_lab_notebook`` takes a server:
    ``url(path)`` (no token: the page's hub login cookie is what lets it in)."""

    def __init__(self, hub: ClassHub, user: str):
        self.user = user
        self.prefix = f"/user/{user}/"
        self.base = hub.base + self.prefix.rstrip("/")

    def url(self, path: str = "/") -> str:
        return self.base + path


# -- in the browser --------------------------------------------------------------------


def login(page, hub: ClassHub, user: str, password: str | None = None, timeout=300_000):
    """Log ``user`` in at the hub's login page and wait for their JupyterLab.

    Returns the seconds from the login click to JupyterLab's file browser listing
    ``~/polar2d-lessons`` (the hub's default URL).
    """
    page.goto(hub.base + "/hub/login", wait_until="domcontentloaded")
    page.fill("#username_input", user)
    page.fill("#password_input", password or hub.password)
    t0 = time.perf_counter()
    page.click("#login_submit")
    page.wait_for_url(f"**/user/{user}/lab**", timeout=timeout)
    page.wait_for_selector(".jp-DirListing-item", timeout=timeout)
    return time.perf_counter() - t0


def _cookies(context, user: str) -> tuple[str, str]:
    """The ``Cookie`` header a browser context sends to ``user``'s server, and the
    XSRF token among those cookies (jupyter_server wants it back in a header)."""
    prefix = f"/user/{user}/"
    jar = [c for c in context.cookies() if prefix.startswith(c.get("path") or "/")]
    header = "; ".join(f"{c['name']}={c['value']}" for c in jar)
    xsrf = next((c["value"] for c in jar if c["name"] == "_xsrf" and c["path"] != "/hub/"), "")
    return header, xsrf


def server_api(context, hub: ClassHub, user: str, method: str, path: str, body=None):
    """``method`` ``/user/<user>/<path>`` with the cookies of a logged-in browser
    ``context`` (the page's own session, whatever page it shows). Returns the decoded
    JSON (None for an empty body); raises on a status >= 400."""
    _, xsrf = _cookies(context, user)
    url = f"{hub.base}/user/{user}/{path.lstrip('/')}"
    r = context.request.fetch(
        url,
        method=method,
        headers={"X-XSRFToken": xsrf, "Content-Type": "application/json"},
        data=None if body is None else json.dumps(body),
        max_redirects=0,
    )
    if r.status >= 300:
        raise RuntimeError(f"{method} {url}: HTTP {r.status}: {r.text()[:300]}")
    text = r.text()
    return json.loads(text) if text else None


def run_in_terminal(
    context, hub: ClassHub, user: str, command: str, timeout: float = 180.0
) -> tuple[int, str]:
    """Run ``command`` in a new terminal of ``user``'s server; ``(exit status, output)``.

    As JupyterLab's terminal does it: ``POST api/terminals``, then the terminal's
    websocket, with the browser ``context``'s session cookies. The terminal is a shell
    of the user's server, in the user's home; it is closed afterwards.
    """
    import websocket  # websocket-client, which jupyter_server depends on

    name = server_api(context, hub, user, "POST", "api/terminals")["name"]
    header, _ = _cookies(context, user)
    marker = "P2DONE" + secrets.token_hex(4)
    # the marker is printed with a space and the status; the echoed command line shows
    # "$?" there instead, so only the real end matches
    done = re.compile(marker + r" (\d+)")
    ws = websocket.create_connection(
        f"ws://127.0.0.1:{hub.port}/user/{user}/terminals/websocket/{name}",
        header=[f"Cookie: {header}"],
        origin=hub.base,
        timeout=5,
    )
    out = ""
    try:
        ws.send(json.dumps(["stdin", f"{command}; echo {marker} $?\r"]))
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                kind, *rest = json.loads(ws.recv())
            except websocket.WebSocketTimeoutException:
                continue
            if kind == "stdout":
                out += rest[0]
                m = done.search(out)
                if m:
                    return int(m.group(1)), out
        raise TimeoutError(f"{user}$ {command}: no end after {timeout:.0f}s:\n{out[-3000:]}")
    finally:
        ws.close()
        server_api(context, hub, user, "DELETE", f"api/terminals/{name}")


def command_line(pid: int) -> str:
    """A process's command line, as ``ps`` shows it ("" once it has gone)."""
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode().strip()
    except OSError:
        return ""


# -- over HTTP, without a browser --------------------------------------------------------


def http_login(hub: ClassHub, user: str):
    """A ``requests`` session logged in as ``user`` at the hub's login form (which
    starts the user's server)."""
    import requests

    s = requests.Session()
    s.get(hub.base + "/hub/login", timeout=30)
    r = s.post(
        hub.base + "/hub/login",
        data={"username": user, "password": hub.password, "_xsrf": s.cookies.get("_xsrf")},
        timeout=300,
    )
    r.raise_for_status()
    return s


def server_state(session, hub: ClassHub, user: str) -> dict:
    """The hub's model of ``user``'s default server ({} when it is not running)."""
    r = session.get(
        f"{hub.base}/hub/api/users/{user}",
        headers={"X-XSRFToken": session.cookies.get("_xsrf", path="/hub/") or ""},
        timeout=30,
    )
    r.raise_for_status()
    return r.json().get("servers", {}).get("", {})
