import importlib.util
import os

import numpy as np
import pytest

os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.fixture
def rng():
    return np.random.default_rng(20141113)


def needs_ipympl():
    """Skip a test that needs ipympl's canvas when ipympl is not installed."""
    if importlib.util.find_spec("ipympl") is None:
        pytest.skip("ipympl is not installed")


@pytest.fixture
def agg_canvas(monkeypatch):
    """Figures on the Agg canvas (no front end needed), presentation style off."""
    from polar2d import plotting

    monkeypatch.setenv("POLAR2D_CANVAS", "agg")
    old = plotting.set_presentation(False)
    yield
    plotting.set_presentation(old)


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
