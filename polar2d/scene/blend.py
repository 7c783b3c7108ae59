"""What the two blend scenes (interpolation, TRS) share: the state and its numbers at t.

A blend's state is its two ends (named by ``END_NAMES``), ``t`` and on/off flags (a
frozen dataclass of the scene's). Its numbers (:class:`BlendAtT` and what a scene adds)
come in two parts: what the ends alone decide -- factored once by
:func:`polar2d.interpolate.polar_keys` -- and the blends at t, read off those keys. A
move of t alone keeps the ends' part of the frame shown now.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any, ClassVar, Protocol, TypeVar

import numpy as np
import numpy.typing as npt

from ..interpolate import PolarKeys, lerp
from ..style import ROLE
from .common import BLEND_TS, GHOSTS, collapse_kind, det2, shape_items
from .core import Panel, Path, Poly
from .model import Frame, SceneModel, changed_fields, frozen_array
from .shown import Declared, drawn_shape

_BlendSceneT = TypeVar("_BlendSceneT", bound="BlendScene")

__all__ = ["BlendScene", "BlendAtT", "BlendNumbers", "BlendState"]


class BlendState(Protocol):
    """What every blend's state has (besides its two ends): ``t`` and ``ghosts``."""

    __dataclass_fields__: ClassVar[dict[str, Any]]  # a dataclass

    @property
    def t(self) -> float: ...

    @property
    def ghosts(self) -> bool: ...


BS = TypeVar("BS", bound=BlendState)
BN = TypeVar("BN", bound="BlendNumbers")
BF = TypeVar("BF")


@dataclass(frozen=True, slots=True, eq=False)
class BlendAtT:
    """Both blends at t, and the parts the readouts show.

    ``M_lerp``, ``M_polar`` the naive blend and the polar one (``det_lerp``,
    ``det_polar`` their areas); ``T_t``, ``theta_t`` (radians), ``S_t`` the parts
    (:meth:`polar2d.interpolate.PolarKeys.at`) and ``det_S_t``; ``collapsed``: what the
    naive blend squashes the F to ("point", "line" or None).
    """

    M_lerp: np.ndarray
    M_polar: np.ndarray
    det_lerp: float
    det_polar: float
    T_t: np.ndarray
    theta_t: float
    S_t: np.ndarray
    det_S_t: float
    collapsed: str | None


@dataclass(frozen=True, slots=True, eq=False)
class BlendNumbers(BlendAtT):
    """The blends at t and the ends factored once (``keys``): what every blend's
    numbers have; a scene adds what its ends decide."""

    keys: PolarKeys


class BlendScene(SceneModel[BS, BN, BF]):
    """A scene of two ends blended at t (see the module).

    A subclass gives ``_as_end(E, name)`` (an end, checked), ``_compute_ends(E0, E1)``
    (a dict of the ends' numbers, with ``keys``), its numbers' dataclass (``Numbers``,
    a :class:`BlendNumbers` with the ends' fields), ``_fit_axes`` and ``_build_live``.
    """

    END_NAMES = ("M0", "M1")
    Numbers: type[Any] = BlendNumbers

    def update(self: _BlendSceneT, t: float | None = None, **changes: Any) -> _BlendSceneT:
        """Move to new ends, ``t`` or flags (``ghosts``...); None keeps what is there."""
        return super().update(t=t, **changes)

    @staticmethod
    def _as_end(E: npt.ArrayLike, name: str) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def _compute_ends(self, E0: np.ndarray, E1: np.ndarray) -> dict[str, Any]:  # pragma: no cover
        raise NotImplementedError

    def _next(self, old: BS | None, changes: dict[str, Any]) -> BS:
        assert old is not None  # the first state is made in __init__
        changes = changed_fields(old, changes, "end or flag")
        for name in self.END_NAMES:
            if name in changes:
                changes[name] = frozen_array(self._as_end(changes[name], name))
        if "t" in changes:
            changes["t"] = min(max(float(changes["t"]), 0.0), 1.0)
        flags = {k: bool(v) for k, v in changes.items() if k not in (*self.END_NAMES, "t")}
        return replace(old, **{**changes, **flags})

    def _numbers(self, s: BS, old: Frame[BS, BN, BF] | None = None) -> BN:
        E0, E1 = (getattr(s, n) for n in self.END_NAMES)
        if old is not None and all(  # the ends did not move: their numbers are the frame's
            getattr(old.state, n) is getattr(s, n) for n in self.END_NAMES
        ):
            return replace(old.numbers, **self._compute_t(old.numbers.keys, E0, E1, s.t))
        ends = self._compute_ends(E0, E1)
        numbers: BN = self.Numbers(**ends, **self._compute_t(ends["keys"], E0, E1, s.t))
        return numbers

    @staticmethod
    def _compute_t(keys: PolarKeys, E0: np.ndarray, E1: np.ndarray, t: float) -> dict[str, Any]:
        """The blends at ``t`` (``keys``: the ends factored, new or kept)."""
        M_lerp = lerp(E0, E1, t)
        T_t, theta_t, S_t = keys.at(t)  # the parts the readouts show ...
        M_polar = keys.matrix(t)  # ... composed: the matrix the picture draws
        return dict(
            M_lerp=M_lerp,
            M_polar=M_polar,
            det_lerp=float(det2(M_lerp)),
            det_polar=float(det2(M_polar)),
            T_t=T_t,
            theta_t=float(theta_t),
            S_t=S_t,
            det_S_t=float(det2(S_t)),
            collapsed=collapse_kind(M_lerp),
        )

    def blend_at(self, t: float) -> dict[str, Any]:
        """The numbers of both blends at ``t`` (``det_lerp``, ``det_polar``, ``T_t``,
        ``S_t``, ``collapsed`` ...), computed as the readouts compute them at the scene's
        own ``t``, without moving it (the deck's answers state them)."""
        s, keys = self.frame.state, self.frame.numbers.keys
        E0, E1 = (getattr(s, n) for n in self.END_NAMES)
        return self._compute_t(keys, E0, E1, min(max(float(t), 0.0), 1.0))

    def set_ends(
        self: _BlendSceneT, E0: npt.ArrayLike | None = None, E1: npt.ArrayLike | None = None
    ) -> _BlendSceneT:
        n0, n1 = self.END_NAMES
        ends: dict[str, Any] = {n0: E0, n1: E1}
        return self.update(**ends)

    def set_t(self: _BlendSceneT, t: float) -> _BlendSceneT:
        return self.update(t=t)

    def set_ghosts(self: _BlendSceneT, on: bool = True) -> _BlendSceneT:
        return self.update(ghosts=on)

    def blends_shown(self, lerp_panel: Panel | None, polar_panel: Panel | None) -> list[Declared]:
        """What both blends' panels show (:mod:`polar2d.scene.shown`): the F under the
        naive blend at t and under the polar one (a panel that is None is left out)."""
        n, out = self.frame.numbers, []
        blends = ((lerp_panel, n.M_lerp, "lerp"), (polar_panel, n.M_polar, "polar"))
        for panel, M, role in blends:
            if panel is not None:
                out += drawn_shape(panel, self.shape, M, ROLE[role], 0.35)
        return out

    def ends_and_ghosts(
        self, s: BS, ends: Sequence[np.ndarray], frames: np.ndarray, color: str
    ) -> list[Poly | Path]:
        """Both ends dashed grey and, with ghosts on (``s.ghosts``), faint frames of the
        blend."""
        st = self.style
        items: list[Poly | Path] = []
        for A in ends:
            items += shape_items(self.shape, A, ROLE["ref"], st.lw_ref, dash=(14, 9))
        if s.ghosts:
            for g in GHOSTS:
                A = frames[int(round(g * (len(BLEND_TS) - 1)))]
                items += shape_items(self.shape, A, color, 0.5 * st.lw, fill_alpha=0.06)
        return items
