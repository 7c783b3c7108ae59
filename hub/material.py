"""The course material in a user's home: copied at the first spawn, kept up to date after.

Every time a user's server starts (``hub/singleuser.py``, as that user, before Jupyter
starts), :func:`sync` brings a folder of the home up to date with the course:

- a file the course has and the folder lacks is copied in (the first spawn copies them
  all; a lesson added to the course appears at the next spawn; a lesson the user deleted
  comes back, as nbgitpuller does it);
- a file the user has not changed since it was copied is replaced by the course's newer
  version;
- a file the user has changed (or made, under a course file's name) is never touched;
  neither is a symlink or a folder in a course file's place.

What was copied is remembered in a manifest in the folder (``.polar2d-sync.json``: each
file's SHA-256 as written), which is how "not changed since it was copied" is told apart
from "edited". Each file is written to a temporary name first and then renamed, so a
failure leaves no half notebook.

Standard library only: this runs in the user's environment, whatever the hub runs.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

MANIFEST = ".polar2d-sync.json"
# what nbgrader makes in a course folder, and caches: never part of the material
NOT_MATERIAL = {
    "release",
    "submitted",
    "autograded",
    "feedback",
    "gradebook.db",
    "__pycache__",
    ".ipynb_checkpoints",
    ".pytest_cache",
}


@dataclass
class Report:
    """What one :func:`sync` did, file by file (relative POSIX paths)."""

    copied: list[str] = field(default_factory=list)  # new to the folder
    updated: list[str] = field(default_factory=list)  # unchanged by the user, newer course
    kept: list[str] = field(default_factory=list)  # the user's own version, left alone
    current: list[str] = field(default_factory=list)  # already the course's version

    def summary(self, where: str) -> str:
        """One line for the server's log.

        >>> Report(copied=["a"], kept=["b", "c"]).summary("~/l")
        '~/l: 1 copied, 2 left as the user changed them (b, c)'
        """
        parts = [
            f"{len(names)} {what}"
            for names, what in (
                (self.copied, "copied"),
                (self.updated, "updated to the course's newer version"),
                (self.current, "already current"),
            )
            if names
        ]
        if self.kept:
            names = ", ".join(self.kept)
            parts.append(f"{len(self.kept)} left as the user changed them ({names})")
        return f"{where}: " + (", ".join(parts) or "no material")


def digest(data: bytes) -> str:
    """SHA-256 of ``data``, as hex.

    >>> digest(b"")[:12]
    'e3b0c44298fc'
    """
    return hashlib.sha256(data).hexdigest()


def folder_files(root: Path) -> dict[str, bytes]:
    """Every file under ``root`` as ``{relative posix path: bytes}``, leaving out what
    nbgrader makes (:data:`NOT_MATERIAL`), hidden files and symlinks."""
    files = {}
    for path in sorted(Path(root).rglob("*")):
        rel = path.relative_to(root)
        if any(p in NOT_MATERIAL or p.startswith(".") for p in rel.parts):
            continue
        if path.is_file() and not path.is_symlink():
            files[rel.as_posix()] = path.read_bytes()
    return files


def _safe_relative(name: str) -> PurePosixPath:
    rel = PurePosixPath(name)
    if rel.is_absolute() or not rel.parts or ".." in rel.parts:
        raise ValueError(f"a material file must have a relative path inside the folder: {name!r}")
    return rel


def _load_manifest(target: Path) -> dict[str, str]:
    try:
        data = json.loads((target / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    files = data.get("files") if isinstance(data, dict) else None
    return {k: v for k, v in (files or {}).items() if isinstance(v, str)}


def _write_atomic(dest: Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(prefix=".polar2d-sync-", dir=dest.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, dest)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _blocked(target: Path, rel: PurePosixPath) -> bool:
    """Whether a folder between ``target`` and ``rel`` is a symlink or not a folder."""
    here = target
    for part in rel.parts[:-1]:
        here = here / part
        if here.is_symlink() or (here.exists() and not here.is_dir()):
            return True
    return False


def sync(target: Path, material: dict[str, bytes]) -> Report:
    """Bring folder ``target`` up to date with ``material`` (``{relative path: bytes}``),
    never over a file the user changed; see the module docstring. Returns a :class:`Report`.

    >>> import tempfile; d = Path(tempfile.mkdtemp()) / "lessons"
    >>> sync(d, {"a.ipynb": b"1"}).copied
    ['a.ipynb']
    >>> _ = (d / "a.ipynb").write_bytes(b"mine")
    >>> r = sync(d, {"a.ipynb": b"2", "b.ipynb": b"3"}); r.kept, r.copied
    (['a.ipynb'], ['b.ipynb'])
    >>> (d / "a.ipynb").read_bytes()
    b'mine'
    """
    target = Path(target)
    target.mkdir(parents=True, exist_ok=True)
    written = _load_manifest(target)
    report = Report()
    for name in sorted(material):
        data = material[name]
        rel = _safe_relative(name)
        dest = target.joinpath(*rel.parts)
        want = digest(data)
        if dest.is_symlink() or (dest.exists() and not dest.is_file()):
            report.kept.append(name)  # the user's link or folder: theirs
            continue
        if dest.exists():
            have = digest(dest.read_bytes())
            if have == want:
                written[name] = want
                report.current.append(name)
                continue
            if written.get(name) != have:
                report.kept.append(name)  # changed since we wrote it, or never ours
                continue
            report.updated.append(name)
        else:
            if _blocked(target, rel):
                report.kept.append(name)  # a folder on its way is the user's link or file
                continue
            dest.parent.mkdir(parents=True, exist_ok=True)
            report.copied.append(name)
        _write_atomic(dest, data)
        written[name] = want
    manifest = json.dumps({"files": written}, indent=1, sort_keys=True) + "\n"
    _write_atomic(target / MANIFEST, manifest.encode("utf-8"))
    return report
