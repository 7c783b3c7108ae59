"""What the two blend scenes (interpolation, TRS) share: the state and its numbers at t.

A blend's state is its two ends (named by ``END_NAMES``), ``t`` and on/off flags (a
frozen dataclass of the scene's). Its numbers (:class:`BlendAtT` and what a scene adds)
come in two parts: what the ends alone decide -- factored once by
:func:`polar2d.interpolate.polar_keys` -- and the blends at t, read off those keys. A
move of t alone keeps the ends' part of the frame shown now.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..interpolate import lerp
from ..style import ROLE
from .common import BLEND_TS, GHOSTS, collapse_kind, det2, shape_items
from .model import SceneModel, changed_fields, frozen_array
from .shown import drawn_shape

__all__ = ["BlendScene", "BlendAtT"]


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


class BlendScene(SceneModel):
    """A scene of two ends blended at t (see the module).

    A subclass gives ``_as_end(E, name)`` (an end, checked), ``_compute_ends(E0, E1)``
    (a dict of the ends' numbers, with ``keys``), its numbers' dataclass (``Numbers``,
    a :class:`BlendAtT` with the ends' fields), ``_fit_axes`` and ``_build_live``.
    """

    END_NAMES = ("M0", "M1")
    Numbers: type = BlendAtT

    def update(self, t=None, **changes):
        """Move to new ends, ``t`` or flags (``ghosts``...); None keeps what is there."""
        return super().update(t=t, **changes)

    def _next(self, old, changes):
        changes = changed_fields(old, changes, "end or flag")
        for name in self.END_NAMES:
            if name in changes:
                changes[name] = frozen_array(self._as_end(changes[name], name))
        if "t" in changes:
            changes["t"] = min(max(float(changes["t"]), 0.0), 1.0)
        flags = {k: bool(v) for k, v in changes.items() if k not in (*self.END_NAMES, "t")}
        return replace(old, **{**changes, **flags})

    def _numbers(self, s, old=None):
        E0, E1 = (getattr(s, n) for n in self.END_NAMES)
        same = old is not None and all(
            getattr(old.state, n) is getattr(s, n) for n in self.END_NAMES
        )
        if same:  # the ends did not move: their numbers are the frame's
            return replace(old.numbers, **self._compute_t(old.numbers.keys, E0, E1, s.t))
        ends = self._compute_ends(E0, E1)
        return self.Numbers(**ends, **self._compute_t(ends["keys"], E0, E1, s.t))

    @staticmethod
    def _compute_t(keys, E0, E1, t):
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

    def blend_at(self, t) -> dict:
        """The numbers of both blends at ``t`` (``det_lerp``, ``det_polar``, ``T_t``,
        ``S_t``, ``collapsed`` ...), computed as the readouts compute them at the scene's
        own ``t``, without moving it (the deck's answers state them)."""
        E0, E1 = (getattr(self, n) for n in self.END_NAMES)
        return self._compute_t(self.keys, E0, E1, min(max(float(t), 0.0), 1.0))

    def set_ends(self, E0=None, E1=None):
        n0, n1 = self.END_NAMES
        return self.update(**{n0: E0, n1: E1})

    def set_t(self, t):
        return self.update(t=t)

    def set_ghosts(self, on=True):
        return self.update(ghosts=on)

    def blends_shown(self, lerp_panel, polar_panel):
        """What both blends' panels show (:mod:`polar2d.scene.shown`): the F under the
        naive blend at t and under the polar one (a panel that is None is left out)."""
        n, out = self.frame.numbers, []
        blends = ((lerp_panel, n.M_lerp, "lerp"), (polar_panel, n.M_polar, "polar"))
        for panel, M, role in blends:
            if panel is not None:
                out += drawn_shape(panel, self.shape, M, ROLE[role], 0.35)
        return out

    def ends_and_ghosts(self, s, ends, frames, color):
        """Both ends dashed grey and, with ghosts on (``s.ghosts``), faint frames of the
        blend."""
        st, items = self.style, []
        for A in ends:
            items += shape_items(self.shape, A, ROLE["ref"], st.lw_ref, dash=(14, 9))
        if s.ghosts:
            for g in GHOSTS:
                A = frames[int(round(g * (len(BLEND_TS) - 1)))]
                items += shape_items(self.shape, A, color, 0.5 * st.lw, fill_alpha=0.06)
        return items
