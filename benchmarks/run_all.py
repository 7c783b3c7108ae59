"""``make bench``: run every benchmark and print one combined table; record the run.

Sections, in this order (each one's own table is printed as soon as it finishes):

1. ``polar``     -- batch polar decomposition of 10⁶ matrices (bench_polar.py)
2. ``widgets``   -- kernel side, one slider step of each app -> canvas commands sent,
                    against round 1's ipympl figure draw (bench_widgets.py)
3. ``browser``   -- JupyterLab in headless Chromium, every app at device scale 1 and 2,
                    key press -> canvas pixels, against a one-line ipympl floor
                    (bench_browser.py)
4. ``lecture``   -- the lecture slide and the deck under Voilà at 1280x720, 1920x1080
                    and 1440x900 @2x: fit, width share, canvas px per device px, hotkey
                    press -> pixels (the slide's t and θ, each deck scene's own key,
                    PageDown steps, scene switches) against the ipympl floor served the
                    same way (bench_lecture.py)
5. ``notebooks`` -- each lesson executed from a fresh kernel (bench_notebooks.py)
6. ``voila_load`` -- what ``make demo`` serves, with 1, 5, 10 and 20 viewers opening it
                    at once, cold and with preheated kernels, and a storm of 200 arrow
                    keys (bench_voila_load.py; heavy: run it alone)
7. ``hub``       -- the class hub (``make hub``): 1, 5, 10 and 20 students at once log
                    in, spawn, open lesson 1, paint, move its slider (bench_hub.py;
                    heavy: run it alone)
8. ``deck_first_paint`` -- the deck's kernel side up to its first paint, cold (a fresh
                    process, as a Voilà kernel) and warm, built lazily against every
                    scene first (bench_deck_first_paint.py)
9. ``memory``    -- every registered app stepped 10,000 times under tracemalloc: the
                    end within 256 KiB of the start, or the section fails (bench_memory.py)

Three sizes: the full one (the figures in ``docs/performance.md``), ``--quick`` (a
quick look) and ``--smoke`` (one viewer, a few frames, a small batch: the same code
path end to end, in a minute or two; the test suite runs it, ``tests/test_benchmarks.py``).
Every section also says what in its rows is not a measurement (a page that never
painted, an app without rows, a NaN where a time should be: its ``problems(rows)``);
such a row fails the section, as an exception does, and the others still run. The
exit status is 0 when every section measured what it should, 1 otherwise.

Each run is recorded in ``docs/runs/`` (``--out`` elsewhere; ``--no-record`` not at
all): one JSON file named by its time and commit, with the commit (and whether the
tree had changes), the machine, the load average before and after each section, the
arguments, and every row; ``docs/performance.md`` names the file each figure came from.

Run: ``MPLBACKEND=Agg .venv/bin/python benchmarks/run_all.py [--only polar,widgets]
[--quick | --smoke] [--out DIR]``.
"""

from __future__ import annotations

import argparse
import importlib
import os
import platform
import sys
import time
import traceback
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

from _common import format_table, load  # noqa: E402

SECTIONS = {
    # name: (module, title, kwargs for run(), with --quick, with --smoke)
    "polar": (
        "bench_polar",
        "Batch polar decomposition (10⁶ 2x2 matrices)",
        {},
        {"n": 200_000},
        {"n": 4096, "repeats": 1, "scipy_sample": 16},
    ),
    "widgets": (
        "bench_widgets",
        "Kernel side: one slider step -> canvas commands",
        {},
        {"n": 20},
        {"n": 2},
    ),
    "browser": (
        "bench_browser",
        "JupyterLab: key press -> canvas pixels change, every app, scale 1 and 2",
        {"n_moves": 30},
        {"n_moves": 10},
        {"n_moves": 2, "warmup": 1, "scales": (1,)},
    ),
    "lecture": (
        "bench_lecture",
        "Lecture slide and deck in Voilà: fit, hotkey -> pixels at three screens",
        {"n_moves": 30},
        {"n_moves": 10},
        {
            "n_moves": 1,
            "warmup": 1,
            "deck_moves": 1,
            "sizes": ((1280, 720, 1),),
            "prefetch_ms": 2000,
        },
    ),  # fmt: skip
    "notebooks": (
        "bench_notebooks",
        "Notebook execution, fresh kernel",
        {},
        {},
        {"limit": 1},
    ),
    "voila_load": (
        "bench_voila_load",
        "The demo in Voila: 1-20 viewers at once, cold and preheated; a key storm",
        {},
        {"viewers": (1, 5), "pools": (0, 5)},
        {"viewers": (1,), "pools": (0, 1), "timeout_s": 120.0},
    ),
    "hub": (
        "bench_hub",
        "The class hub: 1-20 students at once log in, open lesson 1, move its slider",
        {},
        {"students": (1, 5)},
        {"students": (1,)},
    ),
    "deck_first_paint": (
        "bench_deck_first_paint",
        "The deck's first paint in the kernel: scenes built when shown, against all first",
        {},
        {"cold_runs": 3, "warm_runs": 8},
        {"cold_runs": 1, "warm_runs": 2},
    ),
    "memory": (
        "bench_memory",
        "Memory over 10,000 steps of every app (tracemalloc): flat",
        {},
        {"steps": 1000},
        {"steps": 30, "warmup": 5, "checkpoints": 3},
    ),
}
RUNS = HERE.parent / "docs" / "runs"

# keys of a row, looked up in this order for the combined table's columns
_MEDIAN = (
    ("median_ms", "ms"),
    ("p50_ms", "ms"),
    ("p50_s", "s"),
    ("median", ""),
    ("seconds", "s"),
    ("median_s", "s"),
)
_P95 = (("p95_ms", "ms"), ("p95", ""), ("p95_s", "s"))
_RATIO = ("ratio", "vs common", "vs floor", "vs old ipympl", "vs_common", "vs_floor", "x polar2d")
_NAMES = ("screen", "scale", "case", "app", "way", "notebook", "name", "figure", "what")


def _first(row: dict, keys) -> str:
    for key, unit in keys:
        v = row.get(key)
        if isinstance(v, (int, float)) and v == v:
            return f"{v:.3g} {unit}".strip() if abs(v) < 100 else f"{v:.0f} {unit}".strip()
    return ""


def combined_row(section: str, row) -> dict:
    """One line of the combined table from a section's row (a dict, or anything else)."""
    if not isinstance(row, dict):
        return {"section": section, "case": " ".join(str(v) for v in row)}
    names = [str(row[k]) for k in _NAMES if row.get(k) not in (None, "")]
    ratio = next(
        (row[k] for k in _RATIO if isinstance(row.get(k), (int, float)) and row[k] == row[k]),
        None,
    )
    return {
        "section": section,
        "case": ", ".join(names),
        "median": _first(row, _MEDIAN),
        "p95": _first(row, _P95),
        "ratio": "" if ratio is None else f"{ratio:.3g}",
        "note": str(row.get("note", "") or row.get("status", "") or ""),
    }


def machine() -> str:
    """One line about this machine and the versions that matter."""
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import matplotlib
    import numpy

    blas = ", ".join(
        f"{k}={os.environ[k]}"
        for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
        if k in os.environ
    )
    load_now = load()
    return (
        f"{os.cpu_count()} CPUs, {cpu}; Python {platform.python_version()}, "
        f"numpy {numpy.__version__}, matplotlib {matplotlib.__version__}"
        + (f"; {blas}" if blas else "")
        + f"; load average {load_now} at start"
    )


def git_commit(repo: Path = HERE.parent) -> tuple[str, bool]:
    """The commit checked out, and whether the tree has changes (``("unknown", True)``
    outside a git checkout)."""
    import subprocess

    try:
        sha = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=repo, capture_output=True, text=True, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=repo,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown", True
    return sha, bool(dirty)


def run_section(name: str, size: str = "full") -> dict:
    """Run one section at ``size`` (``full``, ``quick`` or ``smoke``): its record, with
    ``rows``, ``problems`` (empty when it measured what it should), seconds and load."""
    module, title, full, quick, smoke = SECTIONS[name]
    kwargs = {"full": full, "quick": quick, "smoke": smoke}[size]
    record = {"section": name, "title": title, "size": size, "kwargs": repr(kwargs)}
    record["load_before"] = list(os.getloadavg())
    t0 = time.perf_counter()
    rows: list = []
    try:
        mod = importlib.import_module(module)
        rows = list(mod.run(**kwargs))
        found = mod.problems(rows)
    except Exception as exc:  # noqa: BLE001 - a section that fails is a result
        where = traceback.extract_tb(exc.__traceback__)[-1]
        msg = f"{type(exc).__name__}: {exc} ({Path(where.filename).name}:{where.lineno})"
        found = [msg.splitlines()[0][:300]]
    record.update(
        rows=rows,
        problems=found,
        seconds=time.perf_counter() - t0,
        load_after=list(os.getloadavg()),
    )
    return record


def _jsonable(v):
    if isinstance(v, float) and v != v:
        return None
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_jsonable(x) for x in v]
    if isinstance(v, (str, int, float, bool)) or v is None:
        return v
    return str(v)


def record_run(records: list[dict], out: Path, argv: list[str]) -> Path:
    """Write the run to ``out/<UTC time>-<commit>.json``; its path."""
    import json
    from datetime import datetime, timezone

    sha, dirty = git_commit()
    when = datetime.now(timezone.utc)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{when:%Y%m%dT%H%M%SZ}-{sha[:10]}.json"
    doc = {
        "when": when.isoformat(timespec="seconds"),
        "commit": sha,
        "tree_had_changes": dirty,
        "machine": machine(),
        "cpus": os.cpu_count(),
        "argv": argv,
        "sections": records,
    }
    path.write_text(json.dumps(_jsonable(doc), indent=1, ensure_ascii=False) + "\n")
    return path


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--only",
        default=",".join(SECTIONS),
        help=f"comma-separated sections to run (default: all of {','.join(SECTIONS)})",
    )
    size = ap.add_mutually_exclusive_group()
    size.add_argument("--quick", action="store_true", help="smaller sizes, for a quick look")
    size.add_argument(
        "--smoke", action="store_true", help="the smallest run of each: does it still measure?"
    )
    ap.add_argument("--out", type=Path, default=RUNS, help=f"where the run is recorded ({RUNS})")
    ap.add_argument("--no-record", action="store_true", help="do not write the run's file")
    args = ap.parse_args(argv)
    wanted = [s.strip() for s in args.only.split(",") if s.strip()]
    unknown = [s for s in wanted if s not in SECTIONS]
    if unknown:
        ap.error(f"unknown section(s) {unknown}; choose from {list(SECTIONS)}")
    os.environ.setdefault("MPLBACKEND", "Agg")
    size_name = "smoke" if args.smoke else "quick" if args.quick else "full"

    print(f"polar2d benchmarks ({size_name}) -- {machine()}", flush=True)
    combined: list[dict] = []
    records = []
    t_all = time.perf_counter()
    for name in wanted:
        print(f"\n== {name}: {SECTIONS[name][1]}", flush=True)
        rec = run_section(name, size_name)
        records.append(rec)
        if rec["rows"]:
            print(format_table(rec["rows"]), flush=True)
            combined.extend(combined_row(name, r) for r in rec["rows"])
        for p in rec["problems"]:
            print(f"NOT MEASURED: {p}", flush=True)
            combined.append({"section": name, "case": "(not measured)", "note": p[:200]})
        print(f"({rec['seconds']:.1f} s)", flush=True)

    print(f"\n== all sections ({time.perf_counter() - t_all:.0f} s)")
    print(format_table(combined))
    if not args.no_record:
        print(f"\nrecorded in {record_run(records, args.out, argv)}")
    return 0 if not any(r["problems"] for r in records) else 1


if __name__ == "__main__":
    sys.exit(main())
