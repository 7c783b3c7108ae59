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
