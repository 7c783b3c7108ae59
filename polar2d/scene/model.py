"""A scene model's state as a value, and an update that is all or nothing.

A scene model (the knob's, the blends', the mirror's, the 3D solid's) keeps what its
picture shows as one finished :class:`Frame`: the state (a frozen dataclass: matrices,
``t`` or ``theta``, on/off flags), the numbers the maths layer computes from it
(``theta*``, the areas, the parts at ``t`` ...), how its axes are fitted, and a
:class:`~polar2d.scene.core.PanelView` of each panel it draws. An update has three
steps:

1. ``new = dataclasses.replace(old, **changes)`` -- the next state, checked
   (:meth:`SceneModel._next`);
2. :meth:`SceneModel.derive` ``(new)`` -- the numbers, then the axes and the items,
   built in drafts of the panels (:meth:`~polar2d.scene.core.Panel.draft`);
3. :meth:`SceneModel.commit` -- the finished frame is swapped in: assignments only.

Nothing is assigned to the model before the last maths call has returned, so a
failure anywhere leaves the scene exactly as it was (numbers, state, items). Going back
to an earlier frame is :meth:`~SceneModel.commit` of it, which does no maths and so
cannot fail: it is the one way back, for the apps (:meth:`polar2d.apps.base.App.apply`),
the exports and the deck alike.

The frame is typed: ``model.frame.state`` is the scene's state record (a
:class:`~polar2d.scene.knob.KnobState` ...), ``model.frame.numbers`` its numbers, each
field with its type, and the package reads them there. In a notebook they may also be
read as attributes of the model (``model.M``, ``model.theta_star``), looked up in the
frame shown now; a type checker does not see those.
"""

from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, Generic, TypeVar

import numpy as np
import numpy.typing as npt

from .common import Shape, ShapeLike, as_shape
from .core import Layout, Panel, PanelView, Scene

if TYPE_CHECKING:
    from ..style import Style
    from .shown import Declared

_ModelT = TypeVar("_ModelT", bound="Model")
_SceneModelT = TypeVar("_SceneModelT", bound="SceneModel")

__all__ = ["Frame", "Model", "SceneModel", "frozen_array", "changed_fields"]

S = TypeVar("S")  # a scene model's state record
N = TypeVar("N")  # its numbers
F = TypeVar("F")  # its fit: the axes in force
FrameT = TypeVar("FrameT")
# a frame is a value: the frame of a subclass (a JumpScene's numbers) is the base's too
_S = TypeVar("_S", covariant=True)
_N = TypeVar("_N", covariant=True)
_F = TypeVar("_F", covariant=True)


@dataclass(frozen=True, slots=True, eq=False)
class Frame(Generic[_S, _N, _F]):
    """One finished picture of a scene model: state, numbers, fit and panel views."""

    state: _S
    numbers: _N
    fit: _F
    panels: MappingProxyType[str, PanelView]


def frozen_array(a: npt.ArrayLike) -> np.ndarray:
    """A read-only float copy of ``a``: a frame's arrays do not change after it is made."""
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


def changed_fields(record: object, changes: dict[str, Any], what: str) -> dict[str, Any]:
    """``changes`` without the None values (None keeps what is there); a TypeError for
    a name that is not a field of ``record``'s dataclass."""
    names = _field_names(record)
    unknown = sorted(set(changes) - names)
    if unknown:
        raise TypeError(f"unknown {what} {unknown}; the state is {sorted(names)}")
    return {k: v for k, v in changes.items() if v is not None}


class Model(Generic[FrameT]):
    """What every model of a picture has: the ``frame`` it shows, and how it changes.

    ``prepare(base=None, **changes)`` computes the next frame from ``base`` (default
    the frame shown) without changing anything; ``commit(frame)`` shows it, with
    assignments only. A model made of others (the lecture slide, a deck's slide, the
    deck) prepares each part's next frame and commits them all together.
    """

    if TYPE_CHECKING:  # attributes of some models, properties of others

        @property
        def frame(self) -> FrameT: ...

        @property
        def scene(self) -> Scene: ...

    def update(self: _ModelT, *args: Any, **changes: Any) -> _ModelT:
        """Move to a new state (None keeps a value): all or nothing."""
        self.commit(self.prepare(*args, **changes))
        return self

    # each model says which changes it takes
    def prepare(self, *args: Any, **changes: Any) -> FrameT:  # pragma: no cover
        raise NotImplementedError

    def commit(self, frame: FrameT) -> None:  # pragma: no cover - every model has its own
        raise NotImplementedError

    def shown(self) -> list[Declared]:
        """What the picture shows, declared (:mod:`polar2d.scene.shown`): the numbers
        its texts show, the shapes it draws. The test suite reads the picture back and
        compares. A model of a picture overrides this; by default it declares nothing."""
        return []

    def state(self) -> dict[str, Any]:  # pragma: no cover - every model has its own
        raise NotImplementedError

    def at(self: _ModelT, frame: FrameT) -> _ModelT:  # pragma: no cover - the models a deck reads
        """The model as it would be with ``frame`` shown, to read numbers from (a text
        panel filled before the frame is shown)."""
        raise NotImplementedError


class SceneModel(Model[Frame[S, N, F]]):
    """What every scene model shares: where it draws, its frame, and how it changes.

    A subclass gives

    - ``_next(old, changes)``: the next state, a frozen dataclass (``old`` is None the
      first time), with every change checked;
    - ``_numbers(state, old)``: what the maths layer says about it (``old``, the frame
      shown now, lets a blend reuse the numbers of ends that did not change);
    - ``_fit_axes(state, numbers, fit, panels, hold)``: the axes, fitted in the drafts
      ``panels`` (name -> draft); returns the new fit (what later fits compare with);
    - ``_build_live(state, numbers, fit, panels)``: the items, into the drafts.

    None of them assigns anything to the model.
    """

    hold_limits = False  # True while a drag changes a matrix: the axes stay put
    scene: Scene
    frame: Frame[S, N, F]
    layout: Layout  # each scene's own record of where its panels sit

    def _start(
        self,
        style: Style,
        layout: Layout,
        shape: ShapeLike | None = None,
        scene: Scene | None = None,
    ) -> Scene:
        """Keep ``style``, ``layout`` and ``shape``; the scene is ``scene`` or a new one."""
        self.style, self.layout = style, layout
        self.scene = scene if scene is not None else Scene(*layout.size, style)
        self.shape: Shape = as_shape(shape)
        self._panels: dict[str, Panel] = {}
        return self.scene

    def _add(self, name: str, panel: Panel) -> Panel:
        """Add ``panel`` to the scene as one this model draws."""
        self._panels[name] = panel
        return self.scene.add(name, panel)

    # -- the state
    def state(self) -> dict[str, Any]:
        """What the picture shows: a dict that :meth:`update` takes back."""
        s: Any = self.frame.state  # a dataclass
        out = {f.name: getattr(s, f.name) for f in dataclasses.fields(s)}
        return {k: v.copy() if isinstance(v, np.ndarray) else v for k, v in out.items()}

    # -- what a subclass gives
    def _next(self, old: S | None, changes: dict[str, Any]) -> S:  # pragma: no cover
        raise NotImplementedError

    def _numbers(self, state: S, old: Frame[S, N, F] | None) -> N:  # pragma: no cover
        raise NotImplementedError

    def _fit_axes(
        self, state: S, numbers: N, fit: F | None, panels: dict[str, Panel], hold: bool
    ) -> F:  # pragma: no cover
        raise NotImplementedError

    def _build_live(
        self, state: S, numbers: N, fit: F, panels: dict[str, Panel]
    ) -> None:  # pragma: no cover
        raise NotImplementedError

    def prepare(self, base: Frame[S, N, F] | None = None, **changes: Any) -> Frame[S, N, F]:
        """The frame :meth:`update` would show, computed without changing the model;
        from ``base`` instead of the frame shown, when it is given."""
        old = self.__dict__.get("frame") if base is None else base
        state = self._next(None if old is None else old.state, changes)
        return self.derive(state, old)

    def derive(
        self, state: S, old: Frame[S, N, F] | None = None, hold: bool | None = None
    ) -> Frame[S, N, F]:
        """The whole frame of ``state``: numbers, then axes and items (in drafts of the
        panels as ``old`` shows them)."""
        numbers = self._numbers(state, old)
        drafts = {
            name: p.draft(None if old is None else old.panels[name])
            for name, p in self._panels.items()
        }
        hold = self.hold_limits if hold is None else hold
        fit = self._fit_axes(state, numbers, None if old is None else old.fit, drafts, hold)
        self._build_live(state, numbers, fit, drafts)
        views = {name: d.view() for name, d in drafts.items()}
        return Frame(state, numbers, fit, MappingProxyType(views))

    def commit(self, frame: Frame[S, N, F]) -> None:
        """Show ``frame`` (from :meth:`prepare`, or one shown before): assignments only."""
        for name, view in frame.panels.items():
            self._panels[name].show(view)
        self.frame = frame

    def at(self: _SceneModelT, frame: Frame[S, N, F]) -> _SceneModelT:
        """The model as it would be with ``frame`` shown, to read numbers from (a text
        panel filled before the frame is shown). Its panels are the model's own."""
        other = copy.copy(self)
        other.frame = frame
        return other

    def release_limits(self) -> None:
        """After a drag: fit the axes to the matrices again."""
        frame = self.derive(self.frame.state, self.frame, hold=False)
        self.hold_limits = False
        self.commit(frame)

    if not TYPE_CHECKING:  # the notebook's shortcut; the package reads model.frame

        def __getattr__(self, name):
            # the state, the numbers and the fit of the frame shown now, as attributes
            frame = self.__dict__.get("frame")
            if frame is not None and not name.startswith("__"):
                for part in (frame.state, frame.numbers, frame.fit):
                    if part is not None and name in _field_names(part):
                        return getattr(part, name)
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")


def _field_names(record: object) -> frozenset[str]:
    cls = type(record)
    names = _FIELDS.get(cls)
    if names is None:
        fields = dataclasses.fields(record) if dataclasses.is_dataclass(record) else ()
        names = _FIELDS[cls] = frozenset(f.name for f in fields)
    return names


_FIELDS: dict[type, frozenset[str]] = {}
