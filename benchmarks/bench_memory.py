"""Memory over many steps of every registered app: it must stay flat (issue 17).

Each app of :data:`polar2d.apps.APPS` is made by its factory and stepped ``steps``
times through ``App.apply``, the one way its state changes: across its own sweep
(``app.sweep_frames``: t, or theta for the knob), or, for an app with nothing to sweep,
its matrix turned back and forth a little. Every step computes, refreshes the readouts and
paints the canvas commands, as a slider step does in a kernel (no browser here: the
widgets' messages go nowhere).

Python's allocations are traced with :mod:`tracemalloc` after a warm-up (the first
paints and caches), read at ``checkpoints`` evenly spaced steps after a garbage
collection. "start" is the first checkpoint, "end" the last; flat means the end is
within ``bound_kib`` of the start; :func:`run` raises AssertionError when an app is not.

Run: ``MPLBACKEND=Agg .venv/bin/python benchmarks/bench_memory.py [--steps 10000]
[--apps knob,lecture]``; ``run(steps=...)`` returns the rows (``benchmarks/run_all.py``).
"""

from __future__ import annotations

import argparse
import gc
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
for p in (str(HERE), str(HERE.parent)):
    if p not in sys.path:
        sys.path.insert(0, p)

STEPS = 10_000
WARMUP = 200
CHECKPOINTS = 10
BOUND_KIB = 256.0  # 9/10 of 10,000 steps: under 30 bytes a step


def app_steps(app, n: int = 41) -> list[dict]:
    """The changes that step ``app`` round its sweep (or turn its matrix to and fro)."""
    if app.sweep is not None:
        return [changes for _, changes in app.sweep_frames(n)]
    from polar2d import rotation

    state = {k: np.asarray(v, dtype=float) for k, v in app.state().items()}
    mats = {k: v for k, v in state.items() if v.shape == (2, 2)}
    if not mats:
        raise ValueError(f"{type(app).__name__}: no sweep and no 2x2 matrix to turn")
    turns = 0.2 * np.sin(2 * np.pi * np.arange(n) / n)  # back and forth, +-11 degrees
    return [{k: M @ rotation(a) for k, M in mats.items()} for a in turns]


def measure(
    name: str, steps: int = STEPS, warmup: int = WARMUP, checkpoints: int = CHECKPOINTS
) -> dict:
    """Step the app ``name`` and trace its memory; one row of the table."""
    from polar2d.apps import APPS

    app = APPS[name].factory_function()()
    changes = app_steps(app)
    failed = 0
    for i in range(warmup):
        failed += not app.apply(**changes[i % len(changes)])
    every = max(1, steps // checkpoints)
    marks = []
    gc.collect()
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        t0 = time.perf_counter()
        for i in range(steps):
            failed += not app.apply(**changes[i % len(changes)])
            if (i + 1) % every == 0:
                gc.collect()
                marks.append(tracemalloc.get_traced_memory()[0] - base)
        took = time.perf_counter() - t0
        peak = tracemalloc.get_traced_memory()[1] - base
    finally:
        tracemalloc.stop()
    return {
        "app": name,
        "steps": steps,
        "start_kib": marks[0] / 1024,
        "end_kib": marks[-1] / 1024,
        "growth_kib": (marks[-1] - marks[0]) / 1024,
        "peak_kib": peak / 1024,
        "ms_per_step_traced": 1e3 * took / steps,
        "failed_steps": failed,
    }


def is_flat(row: dict, bound_kib: float = BOUND_KIB) -> bool:
    return row["failed_steps"] == 0 and abs(row["growth_kib"]) <= bound_kib


def run(
    steps: int = STEPS,
    apps=None,
    bound_kib: float = BOUND_KIB,
    warmup: int = WARMUP,
    checkpoints: int = CHECKPOINTS,
) -> list[dict]:
    from polar2d.apps import APPS

    rows = []
    for name in apps or list(APPS):
        row = measure(name, steps, warmup, checkpoints)
        row["status"] = "flat" if is_flat(row, bound_kib) else "GROWS"
        print(
            f"  {name}: {row['start_kib']:.0f} -> {row['end_kib']:.0f} KiB over {steps} steps"
            f" ({row['growth_kib']:+.1f} KiB, {row['status']})",
            flush=True,
        )
        rows.append(row)
    grows = [r["app"] for r in rows if r["status"] != "flat"]
    assert not grows, f"memory is not flat (> {bound_kib} KiB or failed steps): {grows}"
    return rows


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: every registered app stepped, none of its steps failed."""
    from _common import missing_rows

    from polar2d.apps import APPS

    failed = [f"{r['app']}: {r['failed_steps']} failed steps" for r in rows if r["failed_steps"]]
    return missing_rows(rows, "app", list(APPS), "steps") + failed


def main(argv: list[str] | None = None) -> int:
    from _common import format_table

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=STEPS)
    ap.add_argument("--apps", default="", help="comma-separated app names (default: all)")
    ap.add_argument("--bound-kib", type=float, default=BOUND_KIB)
    args = ap.parse_args(argv)
    apps = [a for a in args.apps.split(",") if a] or None
    rows = run(args.steps, apps, args.bound_kib)
    print(format_table(rows, title=f"tracemalloc over {args.steps} steps of each app"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
