import os

import numpy as np
import pytest

os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.fixture
def rng():
    return np.random.default_rng(20141113)


def fail_once(monkeypatch, module, name, message="flaky"):
    """Make ``module.name`` raise ``RuntimeError(message)`` on its first call only."""
    real = getattr(module, name)
    calls = []

    def flaky(*args, **kw):
        calls.append(1)
        if len(calls) == 1:
            raise RuntimeError(message)
        return real(*args, **kw)

    monkeypatch.setattr(module, name, flaky)
    return calls


@pytest.fixture
def quick_backgrounds(monkeypatch):
    """The canvas's static layers as one small PNG, for tests that check a scene's items
    (matplotlib painting every axis of every step would take most of their time)."""
    from polar2d.paint import mpl
    from polar2d.scene.core import Scene
    from polar2d.style import DECK

    png = mpl.background_png(Scene(64, 32, DECK), scale=1.0)
    monkeypatch.setattr(mpl, "background_png", lambda scene, scale=1.0, palette=None: png)


@pytest.fixture(scope="module", autouse=True)
def close_the_modules_widgets():
    """Close the widgets a test module made, once it is done with them.

    ipywidgets keeps every open widget in a registry until it is closed, so without
    this every app of every test stays alive to the end of the run: the heap grows to
    about 900,000 objects, and each of Python's full garbage collections (two dozen in
    a worker) walks all of them -- 9 s of a worker's 50 in the last measurement.
    """
    from ipywidgets.widgets.widget import _instances

    before = set(_instances)
    yield
    for key in [k for k in _instances if k not in before]:
        widget = _instances.get(key)
        if widget is not None:
            widget.close()


def pytest_collection_finish(session):
    import gc

    gc.collect()
    gc.freeze()
