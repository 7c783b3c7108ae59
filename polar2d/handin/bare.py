"""The grader's side of the bare Python (``_bare.py``): replay a notebook's statements
there, call its functions, and stop a statement or a call that runs too long.

A statement that does not finish in time, runs out of memory or kills the process is
left out: the process is started again and every statement that had finished is run
again, in order.
"""

from __future__ import annotations

import glob
import itertools
import json
import os
import queue
import subprocess
import sys
import threading
from collections.abc import Iterable
from pathlib import Path
from typing import IO, Any

import numpy as np

from . import sandbox

BARE = Path(__file__).resolve().parent / "_bare.py"


def numpy_alone(folder: Path) -> tuple[Path, list[str]]:
    """A folder that holds numpy and nothing else (links to its installed files), and the
    real folders those links lead to."""
    import numpy

    site_dir = Path(numpy.__file__).resolve().parent.parent
    names = [p for p in site_dir.iterdir() if p.name in ("numpy", "numpy.libs")]
    names += list(site_dir.glob("numpy-*.dist-info"))
    folder.mkdir()
    for path in names:
        (folder / path.name).symlink_to(path, target_is_directory=path.is_dir())
    return folder, [str(p) for p in names]


def _stdlib_roots() -> list[str]:
    """What a Python started with ``-I -S`` reads: the interpreter, its shared library,
    the standard library (with its compiled modules), and the script it runs."""
    roots = {os.path.dirname(os.path.realpath(os.__file__)), os.path.realpath(_interpreter())}
    for prefix in {sys.base_prefix, sys.base_exec_prefix}:
        roots.update(glob.glob(os.path.join(prefix, "lib", "libpython*")))
    return sorted(roots) + [str(BARE)]


def _interpreter() -> str:
    return getattr(sys, "_base_executable", None) or sys.executable


class BarePython:
    """One bare Python process for one submission.

    Parameters
    ----------
    folder : path
        The submission's folder (copied; the copy is what the process sees).
    limits : sandbox.Limits
    statement_timeout : float
        Seconds a statement of the notebook may take.
    """

    def __init__(
        self,
        folder: str | os.PathLike[str],
        name: str,
        limits: sandbox.Limits,
        statement_timeout: float,
        skip: Iterable[str] = (),
    ) -> None:
        self.limits, self.statement_timeout = limits, statement_timeout
        self._copy = sandbox.private_copy(folder, name, skip)
        self.work, self.home = self._copy.__enter__()
        self._numpy, self._numpy_real = numpy_alone(self.home / "numpy-only")
        self._kept: list[tuple[str, str]] = []  # (source, name) of every statement finished
        self._ids = itertools.count(1)
        self._process: subprocess.Popen[str] | None = None
        self.restarts = 0
        self._start()

    # -- the process -----------------------------------------------------------------
    def _start(self) -> None:
        bare = [_interpreter(), "-I", "-S", "-B", str(BARE), str(self.work), str(self._numpy)]
        read: list[str | os.PathLike[str]] = [
            *_stdlib_roots(),
            *self._numpy_real,
            self._numpy,
            *sandbox.SYSTEM_READ,
        ]
        command = sandbox.confined(bare, read, [self.work], self.limits, network=False)
        self._process = subprocess.Popen(
            command,
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            cwd=self.work,
            env=sandbox.clean_environment(self.home),
            text=True,
            encoding="utf-8",
            start_new_session=True,
        )
        self._replies: queue.Queue[str | None] = queue.Queue()
        threading.Thread(
            target=_read_lines, args=(self._process.stdout, self._replies), daemon=True
        ).start()

    def _stop(self) -> None:
        process, self._process = self._process, None
        if process is None:
            return
        try:
            if hasattr(os, "killpg"):
                os.killpg(process.pid, 9)
            else:
                process.kill()
        except OSError:
            pass
        process.wait()
        for stream in (process.stdin, process.stdout):
            try:
                if stream is not None:
                    stream.close()
            except OSError:
                pass

    def _restart(self) -> None:
        """Start again, and run again every statement that had finished."""
        self.restarts += 1
        for _attempt in range(3):
            self._stop()
            self._start()
            for index, (source, name) in enumerate(self._kept):
                if self._ask({"run": source, "name": name}, self.statement_timeout) is None:
                    del self._kept[index]  # it finished before, not now: leave it out
                    break
            else:
                return

    def _ask(self, request: dict[str, Any], timeout: float) -> dict[str, Any] | None:
        """Send `request`; its reply, or None when none came within `timeout` seconds."""
        request["id"] = next(self._ids)
        process = self._process
        if process is None or process.stdin is None:  # pragma: no cover - started in __init__
            return None
        try:
            process.stdin.write(json.dumps(request) + "\n")
            process.stdin.flush()
        except (OSError, ValueError):
            return None
        while True:
            try:
                line = self._replies.get(timeout=timeout)
            except queue.Empty:
                return None
            if line is None:  # the process ended
                return None
            try:
                reply = json.loads(line)
            except ValueError:
                continue
            if isinstance(reply, dict) and reply.get("id") == request["id"]:
                return reply

    # -- what the grader asks ---------------------------------------------------------
    def run(self, source: str, name: str) -> str | None:
        """Run one statement; None if it finished, else what stopped it."""
        reply = self._ask({"run": source, "name": name}, self.statement_timeout)
        if reply is None:
            self._restart()
            return f"stopped: it did not finish within {self.statement_timeout:g} s"
        if "error" in reply:
            if reply["error"].startswith("MemoryError"):
                self._restart()  # whatever it holds, the statements after it need memory
            return reply["error"]
        self._kept.append((source, name))
        return None

    def call(self, name: str, args: list[Any]) -> dict[str, Any]:
        """Call the notebook's function `name`; the reply (``value`` or ``error``,
        ``refused``, ``missing``)."""
        reply = self._ask({"call": name, "args": args}, self.limits.call_timeout)
        if reply is None:
            self._restart()
            seconds = self.limits.call_timeout
            return {"error": f"it did not return within {seconds:g} s (or ran out of memory)"}
        return reply

    def close(self) -> None:
        self._stop()
        self._copy.__exit__(None, None, None)

    def __enter__(self) -> BarePython:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class BareFunction:
    """A function of the notebook, as the hidden tests see it: each call runs in the
    bare Python, and a failure there is an AssertionError that says why."""

    def __init__(self, bare: BarePython, name: str) -> None:
        self._bare, self.__name__ = bare, name

    def __repr__(self) -> str:
        return f"<{self.__name__}, as the grader calls it>"

    def __call__(self, *args: Any) -> np.ndarray:
        name = self.__name__
        try:
            sent = [np.asarray(a, dtype=float).tolist() for a in args]
        except (TypeError, ValueError):
            raise AssertionError(f"{name} is called with numbers only") from None
        reply = self._bare.call(name, sent)
        if "value" in reply:
            return np.array(reply["value"], dtype=float)
        if reply.get("missing"):
            raise AssertionError(
                f"{name} could not be defined where the grader calls it, with polar2d, "
                "scipy and numpy's decompositions unavailable: its cell needs them."
            )
        if reply.get("refused"):
            raise AssertionError(
                f"{name} calls {', '.join(reply['refused'])}. This question asks for the "
                "derivation, so the grader calls it where polar2d, scipy and numpy's "
                "decompositions (svd, eig) fail."
            )
        raise AssertionError(f"{name} raised {reply.get('error', 'an error')}")


MAX_REPLY = 2**20  # characters of one reply (10,000 numbers fit many times over)


def _read_lines(stream: IO[str], into: queue.Queue[str | None]) -> None:
    """Put each line of `stream` into `into`, then None; a line too long ends it too
    (the process can write anything there, and the grader's memory is not its own)."""
    try:
        while (line := stream.readline(MAX_REPLY)).endswith("\n"):
            into.put(line)
    except (OSError, ValueError):
        pass
    into.put(None)
