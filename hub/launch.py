"""``make hub``: check the settings, start JupyterHub, and on Ctrl-C stop all of it.

Refuses to start, in one line, without ``HUB_PASSWORD``, without the proxy (``make hub``
installs it), or when a port it needs is taken. Then JupyterHub runs in a session of its
own, so that one Ctrl-C reaches it once, from here (JupyterHub begins its cleanup again
on a second signal). On Ctrl-C (or SIGTERM, SIGHUP) this notes every process the hub has
started (the proxy, the idle culler, each user's server, their kernels and terminals),
asks the hub to stop, waits for it, and then stops whatever of those is still running,
saying so. A second Ctrl-C stops everything at once.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import polar2d_hub  # noqa: E402

STOP_TIMEOUT = 90.0  # seconds the hub may take to stop its servers (each may take 10+ s)


def port_taken(port: int) -> bool:
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return True
    return False


def check(settings: polar2d_hub.Settings) -> None:
    """Raise HubConfigError for what would stop the hub from starting."""
    if not polar2d_hub.PROXY.exists():
        raise polar2d_hub.HubConfigError(
            f"the proxy is not installed ({polar2d_hub.PROXY.relative_to(polar2d_hub.REPO)}):"
            " run `make hub`, which installs it with npm (Node.js 20 or newer)"
        )
    for what, port in settings.ports.items():
        if port_taken(port):
            raise polar2d_hub.HubConfigError(
                f"port {port} ({what}) is in use on 127.0.0.1: stop what runs there, "
                "or choose another HUB_PORT"
            )


# -- processes ---------------------------------------------------------------------------


def _stat(pid: int) -> tuple[int, int] | None:
    """``(parent pid, start time)`` of a live process, from /proc; None when it is gone."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    if fields[0] in ("Z", "X"):  # a zombie has stopped; only its parent's wait is left
        return None
    return int(fields[1]), int(fields[19])


def descendants(root: int) -> dict[int, int]:
    """Every live process below ``root`` (Linux /proc), as ``{pid: start time}``.

    The hub's servers and kernels each run in a session of their own, but they are
    still its children and grandchildren.
    """
    parents: dict[int, list[int]] = {}
    started: dict[int, int] = {}
    for entry in Path("/proc").glob("[0-9]*"):
        st = _stat(int(entry.name))
        if st is not None:
            parents.setdefault(st[0], []).append(int(entry.name))
            started[int(entry.name)] = st[1]
    found: dict[int, int] = {}
    todo = [root]
    while todo:
        for kid in parents.get(todo.pop(), []):
            if kid not in found:
                found[kid] = started[kid]
                todo.append(kid)
    return found


def alive(procs: dict[int, int]) -> dict[int, int]:
    """Those of ``procs`` still running (same pid, same start time: not a reused pid)."""
    out = {}
    for pid, start in procs.items():
        st = _stat(pid)
        if st is not None and st[1] == start:
            out[pid] = start
    return out


def kill_all(procs: dict[int, int], sig: int) -> None:
    for pid in alive(procs):
        try:
            os.kill(pid, sig)
        except (ProcessLookupError, PermissionError):
            pass


def wait_gone(procs: dict[int, int], timeout: float) -> dict[int, int]:
    deadline = time.monotonic() + timeout
    left = alive(procs)
    while left and time.monotonic() < deadline:
        time.sleep(0.2)
        left = alive(left)
    return left


class Hub:
    """The JupyterHub process and the signals that stop it."""

    def __init__(self, settings: polar2d_hub.Settings, command: list[str] | None = None):
        self.settings = settings
        self.command = command or [
            sys.executable,
            "-m",
            "jupyterhub",
            "-f",
            str(HERE / "jupyterhub_config.py"),
        ]
        self.proc: subprocess.Popen | None = None
        self.seen: dict[int, int] = {}  # every process of the hub's, noted at the stop
        self.stopping = False
        self.grace = 5.0  # seconds its processes have to end on their own after the hub

    def start(self) -> None:
        s = self.settings
        for folder in (s.hub_dir, s.homes, s.exchange):
            folder.mkdir(parents=True, exist_ok=True)
        os.chmod(s.hub_dir, 0o700)  # the database and the cookie secret are in here
        self.proc = subprocess.Popen(
            self.command,
            cwd=s.hub_dir,
            stdin=subprocess.DEVNULL,
            start_new_session=True,
        )

    def on_signal(self, signum, frame) -> None:
        if self.proc is None:
            return
        self.seen.update(descendants(self.proc.pid))
        if not self.stopping:
            self.stopping = True
            print(
                "\nmake hub: stopping the hub, its proxy and every user's server "
                "(Ctrl-C again to stop them all at once)",
                file=sys.stderr,
                flush=True,
            )
            try:
                self.proc.send_signal(signal.SIGINT)
            except ProcessLookupError:
                pass
        else:
            self.proc.kill()
            kill_all(self.seen, signal.SIGKILL)

    def wait(self) -> int:
        """Wait for the hub to end, noting its processes as it runs; then stop what is
        left of them. The exit status: 0 after a stop asked for, else the hub's."""
        deadline = None
        while self.proc.poll() is None:
            self.seen = {**alive(self.seen), **descendants(self.proc.pid)}
            if self.stopping and deadline is None:
                deadline = time.monotonic() + STOP_TIMEOUT
            if deadline is not None and time.monotonic() > deadline:
                print("make hub: the hub did not stop in time; stopping it", file=sys.stderr)
                self.proc.kill()
            try:
                self.proc.wait(timeout=2)
            except subprocess.TimeoutExpired:
                pass
        left = wait_gone(self.seen, self.grace)
        if left:
            kill_all(left, signal.SIGTERM)
            kill_all(wait_gone(left, 10.0), signal.SIGKILL)
            wait_gone(left, 5.0)
            what = "process" if len(left) == 1 else "processes"
            print(f"make hub: stopped {len(left)} {what} the hub left running", file=sys.stderr)
        return 0 if self.stopping else self.proc.returncode


def main(argv: list[str]) -> int:
    """``launch.py``: start the hub; ``launch.py --check-settings``: only read the
    settings (any Python 3, before anything is installed), and say what is wrong."""
    try:
        settings = polar2d_hub.Settings.from_environ()
        if argv == ["--check-settings"]:
            return 0
        check(settings)
    except polar2d_hub.HubConfigError as exc:
        print(f"make hub: {exc}", file=sys.stderr)
        return 2
    hub = Hub(settings)
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, hub.on_signal)
    base = f"http://127.0.0.1:{settings.port}/"
    print(
        f"Class hub: open {base} and log in as {polar2d_hub.LECTURER} or a name from "
        f"{settings.class_list} ({len(settings.students)} students), with the password "
        f"in HUB_PASSWORD. The deck: {base}user/{polar2d_hub.LECTURER}/voila/render/"
        "polar2d-lessons/06_lecture_demo.ipynb (the lecturer only). Ctrl-C stops the hub.",
        flush=True,
    )
    hub.start()
    return hub.wait()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
