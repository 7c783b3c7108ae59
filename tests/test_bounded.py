"""Every matrix an input or the command line accepts draws in bounded time and memory.

Each app's extremes (``App.extremes``, run by ``tests/bounded_child.py``) and each
command line below run in a child process with a wall-clock limit and an address-space
limit of 3 GB: a regression (a tick every few units of a 1e6 axis, a 33 GiB grid)
fails here instead of hanging the suite or the machine. The child measures every step; the table is
printed (``pytest -s``). On a quiet machine a step takes well under 1 s; the bound
asserted is generous, as the machine may be shared, and the time limit is the guard.
"""

import functools
import json
import os
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from polar2d.apps import APPS
from polar2d.apps.checks import BIG
from polar2d.scene.ticks import (
    MAX_TICKS,
    nice_at_least,
    nice_limit,
    reference_scale,
    tick_labels,
    tick_step,
    ticks,
)

ROOT = Path(__file__).resolve().parents[1]
MEMORY = 3 << 30  # bytes of address space a child may map
APP_TIMEOUT = 300.0  # seconds for one app's whole run (a few dozen steps)
CLI_TIMEOUT = 120.0  # seconds for one export of five frames
STEP_SECONDS = 5.0  # generous: a step takes well under 1 s on a quiet machine
LABEL_CHARS = 7  # the longest tick label ("-1.5e-6")


def _limits():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def run_child(*args, timeout):
    """``python -m tests.bounded_child ARGS`` under the limits: (its JSON, its stderr)."""
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=str(ROOT))
    try:
        proc = subprocess.run(
            [sys.executable, "-m", "tests.bounded_child", *args],
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
            timeout=timeout,
            preexec_fn=_limits,
        )
    except subprocess.TimeoutExpired:
        pytest.fail(f"{' '.join(args)} did not finish within {timeout:g} s")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1]), proc.stderr


@functools.cache
def run_app(name):
    """One app's run of its extremes (each app runs once, whatever tests read it)."""
    return run_child(name, timeout=APP_TIMEOUT)[0]


def _table(title, rows):
    print(f"\n{title}")
    for label, seconds, extra in rows:
        print(f"  {seconds:7.3f} s  {label}  {extra}")


def _step(steps, label):
    found = [s for s in steps if s["step"] == label]
    assert found, f"no step {label!r}"
    return found[0]


def test_every_registered_app_declares_its_extremes():
    """Each app's extremes (``App.extremes``): enough steps, each named once, each asking
    for texts or for none."""
    for name, cls in APPS.items():
        steps = list(cls().extremes())
        labels = [s.label for s in steps]
        assert len(steps) >= 6, name
        assert len(set(labels)) == len(labels), [x for x in labels if labels.count(x) > 1]
        for s in steps:
            assert callable(s.do), s.label
            for asked in (s.notes, s.says):
                assert asked is None or all(isinstance(t, str) and t for t in asked), s


def _holds(found, wanted, label, what):
    """``found`` (the notes, or the messages, after a step) holds each text ``wanted``
    asks for; ``wanted`` None: there are none."""
    if wanted is None:
        assert found == [], (label, what, found)
        return
    for text in wanted:
        assert any(text in item for item in found), (label, what, text, found)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(APPS))
def test_the_extremes_of_every_input_draw_in_bounded_time(name):
    result = run_app(name)
    steps = result["steps"]
    _table(
        f"{name}: built in {result['build']:.3f} s; each step",
        [(s["step"], s["seconds"], f"ticks {s['ticks']} {s['notes']}") for s in steps],
    )
    times = np.array([s["seconds"] for s in steps])
    print(
        f"  {name}: {len(steps)} steps, median {np.median(times):.3f} s, max {times.max():.3f} s"
    )
    assert len(steps) >= 6
    assert [s["step"] for s in steps if s["seconds"] > STEP_SECONDS] == []
    # tick locators with a bounded count, labels that stay short
    assert max(s["ticks"] for s in steps) <= MAX_TICKS
    assert max(s["label"] for s in steps) <= LABEL_CHARS
    # nothing beyond the inputs' range is ever shown: it is refused, with a message
    for s in steps:
        if s["matrix"] is not None:
            assert np.abs(s["matrix"]).max() <= BIG, s["step"]
        _holds(s["notes"], s["want_notes"], s["step"], "notes")
        _holds(s["messages"], s["want_says"], s["step"], "messages")


@pytest.mark.slow
def test_drags_to_the_corner_grow_the_matrix_until_the_input_refuses_it():
    """Four drags from 5e5: the axes refit after each, and the entry beyond 1e6 is refused."""
    result = run_app("knob")
    drags = [_step(result["steps"], f"5e5: drag {k} to the corner") for k in range(1, 5)]
    m11 = [d["matrix"][0][0] for d in drags]
    assert m11[0] > 5e5 and all(v <= BIG for v in m11)
    refused = [d for d in drags if any("too large" in m for m in d["messages"])]
    assert refused, [d["messages"] for d in drags]


CLI_CASES = {
    "default (rotation 90°)": [],
    "1000 I": ["--to", "1000,0;0,1000"],
    "±1e6": ["--to", "1e6,-1e6;1e6,1e6"],
    "1e-6 pair": ["--from", "1e-6,0;0,1e-6", "--to", "0,-1e-6;1e-6,0"],
    "mixed 1e-6 -> 1e6": ["--from", "1e-6,0;0,1e-6", "--to", "1e6,0;0,1e6"],
    "affine, moved 1e6": ["--to", "1e6,0,1e6;0,1e6,-1e6;0,0,1"],
}
FRAMES = 5


@pytest.mark.slow
def test_the_command_line_draws_its_extremes_in_the_usual_time_a_frame(tmp_path):
    per_frame = {}
    for k, (name, args) in enumerate(CLI_CASES.items()):
        for suffix in (".gif", ".html") if k == 2 else (".gif",):
            out = tmp_path / f"case{k}{suffix}"
            argv = ["animate", *args, "--frames", str(FRAMES), "-o", str(out)]
            result, _ = run_child("cli", *argv, timeout=CLI_TIMEOUT)
            assert result["status"] == 0 and out.stat().st_size > 1000, name
            per_frame[f"{name} {suffix}"] = result["seconds"] / FRAMES
    _table("command line: seconds a frame", [(n, s, "") for n, s in per_frame.items()])
    usual = per_frame["default (rotation 90°) .gif"]
    ratios = {name: s / usual for name, s in per_frame.items()}
    assert max(ratios.values()) < 5.0, ratios


def test_the_command_line_refuses_an_entry_it_cannot_draw(tmp_path):
    out = tmp_path / "big.gif"
    for matrix in ("1e7,0;0,1", "1e300,0;0,1e300"):
        result, stderr = run_child("cli", "animate", "--to", matrix, "-o", str(out), timeout=60)
        assert result["status"] == 2 and not out.exists()
        assert "larger than 1e+06: too large to draw" in stderr
        assert result["seconds"] < STEP_SECONDS


# --------------------------------------------------------------------------- the locator


def _evenly_spaced_inside(values, lo, hi):
    ulp = np.spacing(max(abs(lo), abs(hi)))  # far from 0, a few ulp of float noise
    tol = 8 * ulp + 1e-9 * (hi - lo)  # a tick within a billionth of the axis: on it
    assert all(lo - tol <= v <= hi + tol for v in values)
    if len(values) > 2:
        gaps = np.diff(values)
        np.testing.assert_allclose(gaps, gaps[0], rtol=1e-6, atol=8 * ulp)


@settings(max_examples=300, deadline=None)
@given(span=st.floats(1e-6, 2e12), below=st.floats(0.0, 1.0), step=st.floats(1e-9, 1e3))
def test_ticks_are_few_short_multiples_of_a_step_for_any_range(span, below, step):
    """Every axis the scenes draw holds 0 (squares about 0, det from 0, the TRS origin),
    and its step is a nice number, however small (a wider one is taken when too small)."""
    lo, hi = -below * span, (1.0 - below) * span
    values = ticks((lo, hi), nice_at_least(step))
    assert len(values) <= MAX_TICKS
    _evenly_spaced_inside(values, lo, hi)
    labels = tick_labels(values)
    assert all(len(s) <= LABEL_CHARS for s in labels) and len(set(labels)) == len(labels)


@settings(max_examples=100, deadline=None)
@given(lo=st.floats(-1e9, 1e9), span=st.floats(1e-3, 1e3), step=st.floats(1e-6, 1.0))
def test_ticks_far_from_zero_stay_exact_and_their_labels_distinct(lo, span, step):
    values = ticks((lo, lo + span), step)
    assert len(values) <= MAX_TICKS
    _evenly_spaced_inside(values, lo, lo + span)
    labels = tick_labels(values)
    assert len(set(labels)) == len(labels)


@pytest.mark.parametrize("half", [1e-6, 3e-5, 0.004, 0.3, 1.2, 7.0, 24.0, 130.0, 1.12e6, 1e12])
def test_a_square_axis_gets_three_to_nine_ticks_at_any_size(half):
    values = ticks((-half, half), tick_step(half))
    assert 3 <= len(values) <= 9 and 0.0 in values


def test_the_lessons_steps_are_as_they_were():
    old = {1.2: 0.5, 1.6: 0.5, 2.5: 1.0, 4.0: 1.0, 6.0: 2.0, 8.0: 2.0, 12.0: 5.0, 22.5: 5.0}
    assert {h: tick_step(h) for h in old} == old
    # half-widths rounded up to 0.5 below 500, as the pictures have always had them
    assert [float(nice_limit(r)) for r in (0.3, 1.0, 2.9, 10.0, 300.0)] == [
        1.5,
        1.5,
        3.5,
        11.5,
        336.0,
    ]


@pytest.mark.parametrize("size", [1e-6, 1e-3, 0.5, 3.0, 90.0, 2e3, 1e6])
def test_a_reference_is_rescaled_only_when_far_from_the_shapes(size):
    k = reference_scale(size)
    if 0.01 <= size <= 100:
        assert k == 1.0
    else:
        assert k * 1.0 <= size < 10 * k  # a power of ten, never larger than the shapes
        assert np.log10(k) == round(np.log10(k))
    half = nice_limit(max(size, k))
    assert size * 1.12 <= half <= 1.6 * max(size * 1.12, 1.2)  # the shapes fill the view
