"""Where a submission's code runs while it is graded: a private copy of its folder, a
clean environment, limits on memory and file size, and on Linux a Landlock ruleset that
lets it read the Python environment and write its copy, and nothing else (not the
course folder: its source, release, other submissions, gradebook).

The grader's side only; the confinement itself is applied by ``_confine.py`` in front of
the command, so it holds for the process and everything it starts.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import site
import sys
import sysconfig
import tempfile
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from . import _confine

HERE = Path(__file__).resolve().parent
CONFINE = HERE / "_confine.py"

# what a program needs from the system to start: libraries, their caches, devices
SYSTEM_READ = ("/usr", "/lib", "/lib32", "/lib64", "/libx32", "/bin", "/etc", "/proc", "/sys")
DEVICES = ("/dev",)

# the environment a submission's processes get from the grader's (nothing else:
# no PWD, no PYTHONPATH, no JUPYTER_* paths that would name the course folder)
KEPT_VARIABLES = ("PATH", "LANG", "LANGUAGE", "LC_ALL", "LC_CTYPE", "TZ", "SYSTEMROOT",
                  "WINDIR", "COMSPEC", "PATHEXT", "NBGRADER_EXECUTION")  # fmt: skip


@dataclass(frozen=True)
class Limits:
    """How much a submission may take. Memory is the address space of each process
    (the kernel, the bare Python), not only what it writes into."""

    memory: int = 2 * 2**30
    file_size: int = 64 * 2**20
    call_timeout: float = 10.0  # one call of a function in the bare Python

    def describe(self) -> str:
        """
        >>> Limits().describe()
        '2 GiB of memory'
        """
        return f"{self.memory / 2**30:g} GiB of memory"


def confinement() -> str:
    """How a submission is confined on this machine, in a few words.

    >>> confinement() in ("Landlock", "limits only", "a private copy only")
    True
    """
    if os.name != "posix":
        return "a private copy only"
    return "Landlock" if _confine.landlock_abi() else "limits only"


def confined(
    command: Iterable[str | os.PathLike[str]],
    read: Iterable[str | os.PathLike[str]],
    write: Iterable[str | os.PathLike[str]],
    limits: Limits,
    network: bool = True,
) -> list[str]:
    """`command`, started through ``_confine.py`` (POSIX; elsewhere `command` itself)."""
    if os.name != "posix":
        return [str(c) for c in command]
    args = [sys.executable, "-I", "-S", "-B", str(CONFINE)]
    args += ["--memory", str(limits.memory), "--file-size", str(limits.file_size)]
    for path in read:
        args += ["--read", str(path)]
    for path in write:
        args += ["--write", str(path)]
    for path in DEVICES:
        args += ["--devices", path]
    if not network:
        args.append("--no-network")
    return [*args, "--", *map(str, command)]


def _holds(root: str, path: str) -> bool:
    root, path = os.path.realpath(root), os.path.realpath(path)
    return path == root or path.startswith(root.rstrip(os.sep) + os.sep)


def environment_roots(hidden: Iterable[str | None] = ()) -> list[str]:
    """The folders of the grader's Python: its prefixes, site-packages, and the packages
    it has loaded from elsewhere (an editable polar2d), and the system's libraries; minus
    any folder that holds a path of `hidden` (the course's source, release, submissions,
    gradebook) or lies inside one."""
    roots = {sys.prefix, sys.exec_prefix, sys.base_prefix, sys.base_exec_prefix}
    roots.update(site.getsitepackages() if hasattr(site, "getsitepackages") else ())
    roots.update(sysconfig.get_paths()[k] for k in ("stdlib", "platstdlib", "purelib"))
    for module in list(sys.modules.values()):
        file = getattr(module, "__file__", None)
        name = getattr(module, "__name__", "")
        if file and "." not in name and not any(_holds(r, file) for r in roots):
            init = Path(file)
            roots.add(str(init.parent if init.name == "__init__.py" else init))
    roots.update(p for p in SYSTEM_READ if os.path.exists(p))
    kept = [h for h in hidden if h]
    return sorted(
        os.path.realpath(r) for r in roots if not any(_holds(r, h) or _holds(h, r) for h in kept)
    )


def clean_environment(home: str | os.PathLike[str]) -> dict[str, str]:
    """The environment of a submission's processes: a few of the grader's variables, and
    every place a program writes to (HOME, caches, temporary files) inside `home`."""
    env = {k: os.environ[k] for k in KEPT_VARIABLES if k in os.environ}
    h = str(home)
    env.update(
        HOME=h,
        USERPROFILE=h,
        TMPDIR=h,
        TEMP=h,
        TMP=h,
        IPYTHONDIR=os.path.join(h, ".ipython"),
        MPLCONFIGDIR=os.path.join(h, ".matplotlib"),
        JUPYTER_CONFIG_DIR=os.path.join(h, ".jupyter"),
        JUPYTER_DATA_DIR=os.path.join(h, ".jupyter-data"),
        JUPYTER_RUNTIME_DIR=os.path.join(h, ".jupyter-runtime"),
        MPLBACKEND=os.environ.get("MPLBACKEND", "Agg"),
        PYTHONNOUSERSITE="1",
        PYTHONDONTWRITEBYTECODE="1",
        # one thread each: BLAS thread pools reserve memory the limit would count
        OPENBLAS_NUM_THREADS="1",
        OMP_NUM_THREADS="1",
        MKL_NUM_THREADS="1",
    )
    return env


@contextlib.contextmanager
def private_copy(
    folder: str | os.PathLike[str], name: str, skip: Iterable[str] = ()
) -> Iterator[tuple[Path, Path]]:
    """A copy of `folder` as ``<a new temporary folder>/<name>``, removed afterwards.

    Yields ``(work, home)``: the copy, and a folder beside it for HOME and caches.
    Links are left out, and so are the files named in `skip` (relative to `folder`: the
    files that were links when handed in, which nbgrader copies by following them, so a
    link to the gradebook would arrive as the gradebook). The temporary folder's name is
    random: the copy's path says nothing about the course or whose work it is.
    """
    root = Path(tempfile.mkdtemp(prefix="polar2d-grading-"))
    skipped = {os.path.normpath(s) for s in skip}

    def ignore(where: str, names: list[str]) -> list[str]:
        rel = os.path.relpath(where, folder)
        return [
            n
            for n in names
            if os.path.islink(os.path.join(where, n))
            or os.path.normpath(os.path.join(rel, n)) in skipped
        ]

    try:
        work, home = root / name, root / "home"
        shutil.copytree(folder, work, ignore=ignore)
        home.mkdir()
        yield work, home
    finally:
        shutil.rmtree(root, ignore_errors=True)
