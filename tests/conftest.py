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
def one_module_at_a_time():
    """Keep Python's full garbage collections to what the running test module made.

    ipywidgets keeps every widget in a registry until it is closed, so every app of
    every test stayed alive to the end of the run (about 900,000 objects in a worker),
    and each full collection -- two or three dozen in a worker -- walked all of them:
    8.5-9.9 s of garbage collection in each of the two workers. The widgets a module
    made are closed when it ends; when the next one starts, what is left is collected
    and the survivors (imported modules, caches) are frozen out of later collections.
    Measured with the same run: 2.8-3.6 s of collection a worker.
    """
    import gc

    from ipywidgets.widgets.widget import _instances

    gc.collect()
    gc.freeze()
    before = set(_instances)
    yield
    for key in [k for k in _instances if k not in before]:
        widget = _instances.get(key)
        if widget is not None:
            widget.close()
