"""Fail one maths call at a time, and see what a failure leaves behind.

:class:`Faults` wraps every public function of the maths modules (the ``MATHS`` of
``tests/test_layers.py``), the public methods of their classes (``PolarKeys.at`` ...)
and the ``numpy.linalg`` routines the scenes call, wherever a scene module or the
package holds them. While it is armed, each call is counted, and the call numbered
``fail_at`` raises :class:`Injected`.

:func:`snapshot` and :func:`assert_unchanged` say whether a model (a scene model, or one
made of others: the lecture slide, a deck's slide, the deck) is exactly as it was: its
state, the frame of every scene model in it (the numbers, by identity), and every
panel of its scenes (axes, titles, and the very same items).
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import importlib
import inspect
import pkgutil

import numpy as np

import polar2d
import polar2d.scene
from polar2d.scene.model import Frame, SceneModel

from .test_layers import MATHS

LINALG = ("eigvalsh", "eigh", "det", "svd", "norm")


class Injected(Exception):
    """The failure a :class:`Faults` raises (no code under test catches it by name)."""


class Faults:
    """Count the maths calls made while armed, and fail the one numbered ``fail_at``."""

    def __init__(self, monkeypatch):
        self.calls, self.fail_at, self.armed, self.names = 0, None, False, []
        wrapped = {}  # id(original) -> wrapper: one wrapper per function, wherever it is

        def wrap(fn, where):
            if id(fn) not in wrapped:
                wrapped[id(fn)] = self._wrapper(fn, where)
            return wrapped[id(fn)]

        originals = {}
        for name in sorted(MATHS - {"polar2d"}):
            module = importlib.import_module(name)
            for attr, value in vars(module).items():
                if attr.startswith("_"):
                    continue
                if inspect.isfunction(value) and value.__module__ == name:
                    originals[id(value)] = value
                    monkeypatch.setattr(module, attr, wrap(value, f"{name}.{attr}"))
                elif inspect.isclass(value) and value.__module__ == name:
                    for meth, fn in vars(value).items():
                        if inspect.isfunction(fn) and not meth.startswith("_"):
                            monkeypatch.setattr(value, meth, wrap(fn, f"{attr}.{meth}"))
        for attr in LINALG:
            fn = getattr(np.linalg, attr)
            originals[id(fn)] = fn
            monkeypatch.setattr(np.linalg, attr, wrap(fn, f"numpy.linalg.{attr}"))
        # where a scene module (or the package) holds a maths function by its own name
        holders = [polar2d] + [
            importlib.import_module(f"polar2d.scene.{m.name}")
            for m in pkgutil.iter_modules(polar2d.scene.__path__)
        ]
        for module in holders:
            for attr, value in list(vars(module).items()):
                if callable(value) and id(value) in originals:
                    monkeypatch.setattr(module, attr, wrapped[id(value)])

    def _wrapper(self, fn, where):
        @functools.wraps(fn)
        def call(*args, **kwargs):
            if self.armed:
                self.calls += 1
                self.names.append(where)
                if self.calls == self.fail_at:
                    raise Injected(f"injected failure in {where} (call {self.calls})")
            return fn(*args, **kwargs)

        return call

    @contextlib.contextmanager
    def arm(self, fail_at=None):
        """Count (and with ``fail_at``, fail) the maths calls made in the block."""
        self.calls, self.fail_at, self.names, self.armed = 0, fail_at, [], True
        try:
            yield self
        finally:
            self.armed = False


# --------------------------------------------------------------------------- snapshots
def scenes_of(model):
    """Every Scene a model draws on (a deck: each slide's, and its black screen)."""
    out = []
    for s in [getattr(model, "scene", None), getattr(model, "black", None)]:
        if s is not None and s not in out:
            out.append(s)
    for slide in getattr(model, "slides", ()):
        if slide.scene not in out:
            out.append(slide.scene)
    return out


def panel_snapshot(p):
    return (p.xlim, p.ylim, p.xticks, p.yticks, p.title, p.zero_line, p.static_token,
            tuple(p.static), tuple(p.live))  # fmt: skip


def snapshot(model):
    """What a model shows now: its state, its frame, and every panel of its scenes."""
    scenes = scenes_of(model)
    return {
        "state": model.state(),
        "frame": model.frame,
        "panels": [
            (id(s), name, panel_snapshot(p)) for s in scenes for name, p in s.panels.items()
        ],
        "static": [s.static_key() for s in scenes],
    }


def same_frame(a, b):
    """Whether two frames are the same: a scene model's by identity, a model made of
    others part by part (its parts' frames by identity, its own values by equality)."""
    if isinstance(a, Frame) or isinstance(b, Frame):
        return a is b
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        return type(a) is type(b) and all(
            same_frame(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a)
        )
    if isinstance(a, tuple):
        return len(a) == len(b) and all(same_frame(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, (str, int, float, bool, type(None))):
        return a == b
    return a is b  # a panel's view, a mapping of presets: the very same object


def assert_unchanged(model, before):
    now = snapshot(model)
    assert_same_state(now["state"], before["state"])
    assert same_frame(now["frame"], before["frame"]), "the model's frame changed"
    assert len(now["panels"]) == len(before["panels"])
    for (sa, na, pa), (sb, nb, pb) in zip(now["panels"], before["panels"], strict=True):
        assert (sa, na) == (sb, nb)
        assert pa[:7] == pb[:7], f"panel {na}: axes, title or static picture changed"
        for k, what in ((7, "static"), (8, "live")):
            assert len(pa[k]) == len(pb[k]) and all(
                x is y for x, y in zip(pa[k], pb[k], strict=True)
            ), f"panel {na}: its {what} items changed"
    assert now["static"] == before["static"]


def assert_same_state(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if isinstance(a[k], np.ndarray) or isinstance(b[k], np.ndarray):
            assert np.array_equal(a[k], b[k]), k
        else:
            assert a[k] == b[k], k


def scene_models(model):
    """The scene models a model is made of (itself, if it is one)."""
    if isinstance(model, SceneModel):
        return [model]
    out = []
    for part in ("interp", "knob", "forms", "area", "model"):
        child = getattr(model, part, None)
        if child is not None and child is not model:
            out += scene_models(child)
    for slide in getattr(model, "slides", ()):
        out += scene_models(slide)
    return out
