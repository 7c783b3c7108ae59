"""``make bench``: run the benchmarks of issues 2, 5, 8 and 17 and print one combined table.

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
6. ``voila_load`` -- the lecture demo with 1, 5, 10 and 20 viewers opening it at once,
                    cold and with preheated kernels, and a storm of 200 arrow keys
                    (bench_voila_load.py; heavy: run it alone)
7. ``memory``    -- every registered app stepped 10,000 times under tracemalloc: the
                    end within 256 KiB of the start, or the section fails (bench_memory.py)

A section that fails (or whose script is missing) prints one error line and the others
still run. The exit status is 0 when every section printed its table, 1 otherwise.

Run: ``MPLBACKEND=Agg .venv/bin/python benchmarks/run_all.py [--only polar,widgets]
[--quick]``.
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

from _common import format_table  # noqa: E402

SECTIONS = {
    # name: (module, title, kwargs for run(), kwargs for run() with --quick)
    "polar": ("bench_polar", "Batch polar decomposition (10⁶ 2x2 matrices)", {}, {"n": 200_000}),
    "widgets": ("bench_widgets", "Kernel side: one slider step -> canvas commands", {}, {"n": 20}),
    "browser": (
        "bench_browser",
        "JupyterLab: key press -> canvas pixels change, every app, scale 1 and 2",
        {"n_moves": 30},
        {"n_moves": 10},
    ),
    "lecture": (
        "bench_lecture",
        "Lecture slide and deck in Voilà: fit, hotkey -> pixels at three screens",
        {"n_moves": 30},
        {"n_moves": 10},
    ),
    "notebooks": ("bench_notebooks", "Notebook execution, fresh kernel", {}, {}),
    "voila_load": (
        "bench_voila_load",
        "Lecture demo in Voila: 1-20 viewers at once, cold and preheated; a key storm",
        {},
        {"viewers": (1, 5), "pools": (0, 5)},
    ),
    "memory": (
        "bench_memory",
        "Memory over 10,000 steps of every app (tracemalloc): flat",
        {},
        {"steps": 1000},
    ),
}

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
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    return (
        f"{os.cpu_count()} CPUs, {cpu}; Python {platform.python_version()}, "
        f"numpy {numpy.__version__}, matplotlib {matplotlib.__version__}"
        + (f"; {blas}" if blas else "")
        + f"; load average {load} at start"
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--only",
        default=",".join(SECTIONS),
        help=f"comma-separated sections to run (default: all of {','.join(SECTIONS)})",
    )
    ap.add_argument("--quick", action="store_true", help="smaller sizes, for a quick look")
    args = ap.parse_args(argv)
    wanted = [s.strip() for s in args.only.split(",") if s.strip()]
    unknown = [s for s in wanted if s not in SECTIONS]
    if unknown:
        ap.error(f"unknown section(s) {unknown}; choose from {list(SECTIONS)}")
    os.environ.setdefault("MPLBACKEND", "Agg")

    print(f"polar2d benchmarks -- {machine()}", flush=True)
    combined: list[dict] = []
    ok = True
    t_all = time.perf_counter()
    for name in wanted:
        module, title, kwargs, quick = SECTIONS[name]
        print(f"\n== {name}: {title}", flush=True)
        t0 = time.perf_counter()
        try:
            mod = importlib.import_module(module)
        except ImportError as exc:
            ok = False
            msg = f"{module}.py not available ({exc})"
            print(f"SKIPPED: {msg}", flush=True)
            combined.append({"section": name, "case": "(skipped)", "note": msg})
            continue
        try:
            rows = list(mod.run(**(quick if args.quick else kwargs)))
        except Exception as exc:
            ok = False
            where = traceback.extract_tb(exc.__traceback__)[-1]
            msg = f"{type(exc).__name__}: {exc} ({Path(where.filename).name}:{where.lineno})"
            msg = msg.splitlines()[0][:200]
            print(f"FAILED: {msg}", flush=True)
            combined.append({"section": name, "case": "(failed)", "note": msg})
            continue
        print(format_table(rows), flush=True)
        print(f"({time.perf_counter() - t0:.1f} s)", flush=True)
        combined.extend(combined_row(name, r) for r in rows)

    print(f"\n== all sections ({time.perf_counter() - t_all:.0f} s)")
    print(format_table(combined))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
