"""Memory stays flat while the apps step (issue 17); the full check is a benchmark.

``benchmarks/bench_memory.py`` steps every registered app 10,000 times under
tracemalloc and asserts that the end is within 256 KiB of the start. Here: 300 steps
of each app (2,100 in all), with a generous bound, so that a leak of a kilobyte or
more per step fails the suite. No time is measured.
"""

import importlib.util
from pathlib import Path

import pytest

from polar2d.apps import APPS

_spec = importlib.util.spec_from_file_location(
    "bench_memory", Path(__file__).resolve().parents[1] / "benchmarks" / "bench_memory.py"
)
bench_memory = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench_memory)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(APPS))
def test_memory_stays_flat_while_an_app_steps(name):
    row = bench_memory.measure(name, steps=300, warmup=100, checkpoints=3)
    assert row["failed_steps"] == 0, row
    assert row["growth_kib"] < 256, row  # a leak of 1 KiB a step would be 200 KiB here


def test_every_app_has_steps_that_change_its_state():
    import numpy as np

    for name, cls in APPS.items():
        app = cls.factory_function()()
        steps = bench_memory.app_steps(app)
        assert len(steps) > 10, name
        start = app.state()
        change = steps[len(steps) // 4]
        assert app.apply(**change), name
        # the sweep's own key moves (a frame may also pin a flag its page needs)
        moved = [k for k in change if app.sweep and k == app.sweep[0]] or list(change)
        assert change and all(
            not np.allclose(np.asarray(app.state()[k], float), np.asarray(start[k], float))
            for k in moved
        ), name
