"""Benchmarks that cannot rot: every benchmark's smoke run, in the test suite.

Each section of ``benchmarks/run_all.py`` has a smoke size (one viewer, a few frames, a
small batch) that runs the same code path end to end. Here each one runs, and its own
``problems(rows)`` must find nothing: every app of the registry has rows, every time is
a positive number, every page painted. No time is compared with a limit (the machines
are noisy): a smoke run fails when a selector, an app name or an API it uses has gone,
not when it is slow.

What a benchmark presses and waits for comes from the product (``benchmarks/_product``):
those lookups, and the checkers themselves, are tested here too, each with a case
where it must fail.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "benchmarks"
if str(BENCH) not in sys.path:
    sys.path.insert(0, str(BENCH))

import _common  # noqa: E402
import _product  # noqa: E402
import run_all  # noqa: E402


def smoke(name: str) -> dict:
    rec = run_all.run_section(name, "smoke")
    assert rec["problems"] == [], f"{name}'s smoke run measured nothing: {rec['problems']}"
    assert rec["rows"], f"{name}: no rows"
    return rec


#: the longest a browser benchmark's smoke run may take before it counts as hung (s)
SMOKE_TIME_LIMIT = 900


def smoke_in_child(name: str, tmp_path: Path) -> dict:
    """The smoke run of ``name`` as ``run_all.py --smoke --only NAME`` runs it, in a
    child process with a time limit: it drives a browser with Playwright's sync API,
    which cannot start inside a process whose browser tests hold one open already, and
    a hung page must fail the test, not stop the suite."""
    try:
        proc = subprocess.run(
            [sys.executable, str(BENCH / "run_all.py"), "--smoke", "--only", name,
             "--out", str(tmp_path)],
            capture_output=True, text=True, timeout=SMOKE_TIME_LIMIT, cwd=ROOT,
        )  # fmt: skip
    except subprocess.TimeoutExpired as exc:
        pytest.fail(f"{name}'s smoke run took over {SMOKE_TIME_LIMIT} s: {exc.stdout!r:.2000}")
    (path,) = tmp_path.glob("*.json")
    (rec,) = json.loads(path.read_text())["sections"]
    out = proc.stdout[-3000:] + proc.stderr[-3000:]
    assert rec["problems"] == [], f"{name}'s smoke run measured nothing: {rec['problems']}\n{out}"
    assert proc.returncode == 0 and rec["rows"], out
    return rec


# -- what the benchmarks read from the product
def test_the_demo_is_read_from_the_makefile_and_its_notebook():
    from polar2d.apps import APPS

    nb = _product.demo_notebook()
    assert nb.is_file() and nb.name in (ROOT / "Makefile").read_text()
    cls = _product.demo_app()
    assert APPS[cls.name] is cls
    assert _product.canvas_selector(cls) == f"canvas.{cls.canvas_class}"


def test_demo_app_refuses_a_notebook_with_no_app_or_two(tmp_path):
    def notebook(*sources):
        cells = [{"cell_type": "code", "source": s, "metadata": {}} for s in sources]
        path = tmp_path / "nb.ipynb"
        path.write_text(json.dumps({"cells": cells}))
        return path

    with pytest.raises(LookupError, match="no"):
        _product.demo_app(notebook("print(1)"))
    with pytest.raises(LookupError, match="not one"):
        _product.demo_app(
            notebook("from polar2d import widgets\nwidgets.deck()", "knob_explorer()")
        )
    assert (
        _product.demo_app(notebook("from polar2d import widgets\nwidgets.deck()")).name == "deck"
    )


def test_demo_notebook_fails_when_the_makefile_has_none(tmp_path):
    mk = tmp_path / "Makefile"
    mk.write_text("lab:\n\tjupyter lab\n")
    with pytest.raises(LookupError, match="no demo target"):
        _product.demo_notebook(mk)


def _classes(widget, seen=None) -> list[tuple[set[str], object]]:
    """(DOM classes, widget) of ``widget`` and everything under it."""
    seen = set() if seen is None else seen
    if id(widget) in seen:
        return []
    seen.add(id(widget))
    out = [(set(getattr(widget, "_dom_classes", ())), widget)]
    for child in getattr(widget, "children", ()):
        out += _classes(child, seen)
    return out


@pytest.mark.parametrize("name", sorted(__import__("polar2d.apps").apps.APPS))
def test_every_apps_press_control_exists_in_the_app(name):
    """The control an app's ``press`` names is a slider (keys) or a text box (Enter) of
    that app: the browser benchmark and tests press it."""
    import ipywidgets as W

    from polar2d.apps import APPS

    cls = APPS[name]
    app = cls.factory_function()()
    selector, keys = _product.press(cls)
    first = selector.split()[0].lstrip(".")
    found = [w for classes, w in _classes(app) if first in classes]
    assert found, f"{name}: no widget of class {first!r} (App.press = {cls.press})"
    if keys is None:
        assert any(isinstance(w, (W.Text, W.Box)) for w in found), found
    else:
        assert any(isinstance(w, W.FloatSlider) for w in found), found
        assert len(keys) == 2 and keys[0] != keys[1]


# -- the checkers can fail
def test_missing_rows_finds_a_missing_app_and_a_nan():
    rows = [{"app": "knob", "p50_ms": 3.0}, {"app": "trs", "p50_ms": float("nan")}]
    assert _common.missing_rows(rows, "app", ["knob", "trs", "deck"], "p50_ms") == [
        "trs: no p50_ms",
        "deck: no row",
    ]


def test_each_sections_problems_refuse_what_is_not_a_measurement():
    import bench_browser
    import bench_memory
    import bench_notebooks
    import bench_polar
    import bench_voila_load

    from polar2d.apps import APPS

    # a browser row whose page never opened
    rows = [{"scale": "1x", "app": n, "p50_ms": 40.0} for n in ["floor", *APPS]]
    assert bench_browser.problems(rows) == []
    rows[3] = {"scale": "1x", "app": rows[3]["app"], "note": "failed to open: timeout"}
    assert bench_browser.problems(rows) == [
        f"1x: {rows[3]['app']}: no p50_ms (failed to open: timeout)"
    ]
    # a viewer that never painted
    row = {"way": "cold", "viewers": 2, "painted": 1, "p50_s": 4.0}
    assert bench_voila_load.problems([row]) == ["cold, 2 viewers: 1 painted"]
    assert bench_voila_load.problems([]) == ["no rounds ran"]
    never = {**row, "painted": 2, "way": "preheat 1", "pool_ready_s": float("nan")}
    assert bench_voila_load.problems([never]) == ["preheat 1, 2 viewers: the pool never filled"]
    # a failed notebook, a failed step, a missing way
    assert bench_notebooks.problems([{"notebook": "a", "seconds": float("nan"), "note": "FAILED"}])
    assert bench_memory.problems([{"app": "knob", "steps": 30, "failed_steps": 2}])
    assert bench_polar.problems([{"case": bench_polar.OURS, "median_ms": 1.0}])


def test_every_section_has_a_smoke_size():
    for name, (module, _title, _full, _quick, smoke_kwargs) in run_all.SECTIONS.items():
        mod = __import__(module)
        assert callable(mod.run) and callable(mod.problems), name
        assert isinstance(smoke_kwargs, dict) and smoke_kwargs, f"{name}: no smoke size"


# -- the smoke runs
@pytest.mark.slow
@pytest.mark.parametrize("name", ["polar", "widgets", "memory", "deck_first_paint"])
def test_kernel_side_benchmark_smoke(name):
    smoke(name)


@pytest.mark.notebook
def test_notebooks_benchmark_smoke():
    rec = smoke("notebooks")
    assert len(rec["rows"]) == 1 and rec["rows"][0]["seconds"] > 0


@pytest.mark.browser
@pytest.mark.parametrize("name", ["browser", "lecture", "voila_load", "hub"])
def test_browser_benchmark_smoke(name, tmp_path):
    from tests.browser import harness, hub_harness

    problem = harness.chromium_problem() or (name == "hub" and hub_harness.hub_problem())
    if problem:
        from tests.browser.conftest import skip_or_fail

        skip_or_fail(problem)
    smoke_in_child(name, tmp_path)


@pytest.mark.slow
def test_run_all_records_the_run_with_its_commit_and_machine(tmp_path):
    """``run_all.py --smoke`` writes its rows where docs/performance.md says, with the
    commit, the machine and the load, so a figure can be traced to its run."""
    proc = subprocess.run(
        [
            sys.executable,
            str(BENCH / "run_all.py"),
            "--smoke",
            "--only",
            "polar",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    (path,) = tmp_path.glob("*.json")
    doc = json.loads(path.read_text())
    sha, _dirty = run_all.git_commit()
    assert doc["commit"] == sha and path.name.endswith(f"-{sha[:10]}.json")
    assert "CPUs" in doc["machine"] and doc["cpus"] >= 1
    (sec,) = doc["sections"]
    assert sec["section"] == "polar" and sec["problems"] == [] and sec["size"] == "smoke"
    assert len(sec["load_before"]) == 3 and len(sec["load_after"]) == 3
    assert any(
        r.get("case") == "polar2d polar() (atan2)" and r["median_ms"] > 0 for r in sec["rows"]
    )
    assert "docs/runs" in (ROOT / "docs" / "performance.md").read_text()


def test_run_all_exits_1_when_a_section_measures_nothing(monkeypatch, tmp_path):
    import bench_polar

    monkeypatch.setattr(bench_polar, "run", lambda **kw: [{"case": bench_polar.OURS, "note": "x"}])
    assert run_all.main(["--smoke", "--only", "polar", "--out", str(tmp_path)]) == 1
    (path,) = tmp_path.glob("*.json")
    assert json.loads(path.read_text())["sections"][0]["problems"]
