"""Execute every lesson notebook from a fresh kernel and report the seconds each takes.

Target (issue 5, benchmark 3): under 10 s per notebook. The time is the wall clock of
``nbclient`` executing all cells, kernel start-up included, in a temporary copy of
``notebooks/`` (so nothing is written next to the lessons), with ``MPLBACKEND=Agg``.

Run: ``.venv/bin/python benchmarks/bench_notebooks.py [NOTEBOOK ...]``.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

try:
    from _common import format_table
except ImportError:  # imported as benchmarks.bench_notebooks
    from benchmarks._common import format_table

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = ROOT / "notebooks"
TARGET_S = 10.0
_ANSI = re.compile(r"\x1b\[[0-9;]*m")  # colours in tracebacks from the kernel


def execute(path: Path, workdir: Path, timeout: int = 300) -> float:
    """Run ``path`` top to bottom in a new kernel with ``workdir`` as cwd; seconds."""
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(
        nb,
        timeout=timeout,
        kernel_name="python3",
        resources={"metadata": {"path": str(workdir)}},
    )
    t0 = time.perf_counter()
    client.execute()
    return time.perf_counter() - t0


def run(paths: list[Path] | None = None, limit: int | None = None) -> list[dict]:
    """One row per notebook (the first ``limit`` lessons when no ``paths`` are given):
    seconds, and whether it met the target or what failed."""
    paths = sorted(NOTEBOOKS.glob("*.ipynb"))[:limit] if paths is None else list(paths)
    if not paths:
        return [{"notebook": "(none)", "note": f"no notebooks in {NOTEBOOKS}"}]
    os.environ.setdefault("MPLBACKEND", "Agg")  # inherited by the kernels
    rows = []
    with tempfile.TemporaryDirectory(prefix="polar2d-nb-") as tmp:
        work = Path(tmp) / "notebooks"  # a copy of the folder: lessons may read files beside them
        shutil.copytree(NOTEBOOKS, work, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
        for p in paths:
            if not (work / p.name).exists():
                shutil.copy(p, work / p.name)
            try:
                seconds = execute(work / p.name, work)
            except Exception as exc:
                first = _ANSI.sub("", str(exc)).strip().splitlines()
                rows.append(
                    {
                        "notebook": p.name,
                        "seconds": float("nan"),
                        "note": f"FAILED: {type(exc).__name__}: {first[-1] if first else ''}"[
                            :140
                        ],
                    }
                )
                continue
            rows.append(
                {
                    "notebook": p.name,
                    "seconds": seconds,
                    "note": f"met (< {TARGET_S:g} s)" if seconds < TARGET_S else "MISSED",
                }
            )
    return rows


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: a notebook that failed, or no notebook at all."""
    if not rows:
        return ["no notebook ran"]
    return [
        f"{r.get('notebook')}: {r.get('note')}"
        for r in rows
        if not (isinstance(r.get("seconds"), float) and r["seconds"] > 0)
    ]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="*", type=Path, help="default: notebooks/*.ipynb")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    rows = run(args.notebooks or None)
    print(format_table(rows, "Notebook execution from a fresh kernel (nbclient)"))
    print(f"({time.perf_counter() - t0:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
