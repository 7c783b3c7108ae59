"""A mirror image (det M < 0), as a scene: the rotation form against the classical one.

Two ways to factor a matrix that flips the F:

- the rotation form ``M = R S`` (:func:`polar2d.polar`): ``R`` is a rotation
  (det +1), and the flip goes into the symmetric ``S``, which has one negative
  eigenvalue -- its ellipse has one axis dashed;
- the classical form ``M = Q P`` (``polar(M, allow_reflection=True)``): ``Q`` is a
  reflection (det -1) and ``P`` is positive semidefinite, a pure stretch.

Each form shows the F under its orthogonal factor and under the whole M, the
symmetric factor as an ellipse with its axes, and the determinant and
eigenvalues read out. For det M > 0 the two forms agree, and the scene says so.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np
import numpy.typing as npt

from ..polar import polar
from ..rotation import angle
from ..style import ROLE
from .common import (
    ShapeLike,
    circle_reference,
    det2,
    factor_items,
    finite_2x2,
    fmt,
    nice_limit,
    shape_extent,
    shape_items,
    shape_reference,
    tick_step,
)
from .core import Layout, Panel, Path, Rect, Scene, Text
from .interp import ellipse_items
from .labels import legend
from .model import Frame, SceneModel, changed_fields, frozen_array
from .shown import Declared, Shown, drawn_shape

if TYPE_CHECKING:
    from ..style import Style

_ReflectionSceneT = TypeVar("_ReflectionSceneT", bound="ReflectionScene")

__all__ = ["ReflectionScene", "ReflectionState", "ReflectionNumbers", "REFLECTION_LAYOUT"]
__all__ += ["ReflectionLayout"]


@dataclass(frozen=True, kw_only=True)
class ReflectionLayout(Layout):
    """Where the mirror picture's panels sit (pixels): each form's F panel and (None:
    left out) its symmetric factor's ellipse, and the picture pixels where each form's
    readout lines start. ``short`` writes two short lines per form instead of five."""

    rot: Rect
    refl: Rect
    rot_text: tuple[float, float]
    refl_text: tuple[float, float]
    S: Rect | None = None
    P: Rect | None = None
    short: bool = False


#: panel rectangles (pixels) of the explorer, 1800 x 720; ``*_text`` are text anchors
REFLECTION_LAYOUT = ReflectionLayout(
    size=(1800, 720),
    rot=(75, 60, 480, 480),
    S=(615, 60, 260, 260),
    rot_text=(605, 365),
    refl=(975, 60, 480, 480),
    P=(1515, 60, 260, 260),
    refl_text=(1505, 365),
)


@dataclass(frozen=True, slots=True, eq=False)
class ReflectionState:
    """The matrix ``M``, and whether the eigenvalues of S and P are shown."""

    M: np.ndarray
    show_factors: bool = True


@dataclass(frozen=True, slots=True, eq=False)
class ReflectionNumbers:
    """Both factorisations of a :class:`ReflectionState`'s M (see :class:`ReflectionScene`)."""

    R: np.ndarray
    S: np.ndarray
    Q: np.ndarray
    P: np.ndarray
    det_M: float
    det_R: float
    det_Q: float
    eig_S: np.ndarray
    eig_P: np.ndarray
    theta_R: float
    mirror_deg: float | None
    ref_scale: float
    want_half: float
    want_shalf: float
    want_circle: float


@dataclass(frozen=True, slots=True)
class ReflectionFit:
    """The axes in force: the F panels' half-width, the ellipses' half-width, and the
    power of ten of the unit circle behind the ellipses."""

    half: float | None = None
    shalf: float | None = None
    circle: float | None = None


class ReflectionScene(SceneModel[ReflectionState, ReflectionNumbers, ReflectionFit]):
    """Both factorisations of a 2x2 ``M``, side by side.

    Attributes
    ----------
    scene : Scene
    frame : polar2d.scene.model.Frame
        What the picture shows now: a :class:`ReflectionState` (``frame.state``) and
        :class:`ReflectionNumbers` (``frame.numbers``).
    M : ndarray
    R, S : ndarray
        The rotation form ``M = R S`` (det R = +1; S has a negative eigenvalue when
        det M < 0).
    Q, P : ndarray
        The classical form ``M = Q P`` (det Q = sign(det M), P positive semidefinite).
    det_M, det_R, det_Q : float
    eig_S, eig_P : ndarray
        Eigenvalues, largest first.
    theta_R : float
        The angle of R (degrees); ``mirror_deg`` the direction of Q's mirror line
        (degrees in [0, 180)), or None when Q is a rotation.
    ref_scale : float
        1, or the power of ten that F, R F and Q F are drawn at where M F is more than
        100 times larger or smaller than the F (the panels say so).
    show_factors : bool
        Show the eigenvalues of S and P and what Q is (False: "?", no mirror line, no
        Q F, a title that does not say "reflection": until the hall has answered).

    A layout without an ``S`` or a ``P`` leaves that panel out; ``short=True`` in it writes
    two short lines per form instead of five (the deck). ``scene`` adds the panels to
    a scene of the caller's.
    """

    layout: ReflectionLayout

    def __init__(
        self,
        M: npt.ArrayLike,
        style: Style,
        layout: ReflectionLayout = REFLECTION_LAYOUT,
        shape: ShapeLike | None = None,
        scene: Scene | None = None,
    ) -> None:
        self._start(style, layout, shape, scene)
        st = style
        self.p_rot = self._add("refl_rot", Panel(layout.rot, title="M = R S, R a rotation"))
        self.p_S: Panel | None = None
        self.p_P: Panel | None = None
        if layout.S is not None:
            self.p_S = self._add("refl_S", Panel(layout.S, title="S (symmetric)"))
        self.p_refl = self._add("refl_refl", Panel(layout.refl, title="M = Q P, Q a reflection"))
        if layout.P is not None:
            self.p_P = self._add("refl_P", Panel(layout.P, title="P (symmetric, ≥ 0)"))
        for p, name in ((self.p_rot, "R F"), (self.p_refl, "Q F")):
            legend(
                p,
                [("■ F", ROLE["ref"]), (f"□ {name}", ROLE["rot"]), ("■ M F", ROLE["M"])],
                st.label,
                y=-0.1,
            )
        self.commit(self.derive(ReflectionState(frozen_array(finite_2x2(M)))))

    def update(
        self: _ReflectionSceneT, M: npt.ArrayLike | None = None, show_factors: bool | None = None
    ) -> _ReflectionSceneT:
        """Move to a new ``M`` or ``show_factors`` (None keeps it): computed first, kept last."""
        return super().update(M=M, show_factors=show_factors)

    def _next(self, old: ReflectionState | None, changes: dict[str, Any]) -> ReflectionState:
        assert old is not None  # the first state is made in __init__
        changes = changed_fields(old, changes, "change")
        if "M" in changes:
            changes["M"] = frozen_array(finite_2x2(changes["M"]))
        if "show_factors" in changes:
            changes["show_factors"] = bool(changes["show_factors"])
        return replace(old, **changes)

    def set_matrix(self: _ReflectionSceneT, M: npt.ArrayLike) -> _ReflectionSceneT:
        return self.update(M=M)

    def _numbers(self, s: ReflectionState, old: Frame | None = None) -> ReflectionNumbers:
        if old is not None and old.state.M is s.M:  # only a flag changed
            return old.numbers
        M = s.M
        R, S = polar(M)
        Q, P = polar(M, allow_reflection=True)
        det_Q = float(det2(Q))
        mirror_deg = None
        if det_Q < 0:  # the mirror line: the eigenvector of Q with eigenvalue +1
            w, V = np.linalg.eigh(0.5 * (Q + Q.T))
            v = V[:, int(np.argmax(w))]
            mirror_deg = float(np.degrees(np.arctan2(v[1], v[0])) % 180.0)
        eig_S = np.linalg.eigvalsh(0.5 * (S + S.T))[::-1]
        eig_P = np.linalg.eigvalsh(0.5 * (P + P.T))[::-1]
        # the F, R F and Q F drawn at this power of ten where M F is far larger or smaller
        size, _, k = shape_reference(self.shape, M)
        ext = max(k * shape_extent(self.shape, A) for A in (R, Q, np.eye(2)))
        ev = float(np.abs(np.concatenate([eig_S, eig_P])).max())
        return ReflectionNumbers(
            R=R,
            S=S,
            Q=Q,
            P=P,
            det_M=float(det2(M)),
            det_R=float(det2(R)),
            det_Q=det_Q,
            eig_S=eig_S,
            eig_P=eig_P,
            theta_R=float(np.degrees(angle(R))),
            mirror_deg=mirror_deg,
            ref_scale=k,
            want_half=nice_limit(max(size, ext)),
            want_shalf=nice_limit(ev, minimum=1.1),
            want_circle=ev,
        )

    def _fit_axes(
        self,
        s: ReflectionState,
        n: ReflectionNumbers,
        fit: ReflectionFit | None,
        P: dict[str, Panel],
        hold: bool,
    ) -> ReflectionFit:
        fit = fit or ReflectionFit()
        half, shalf, circle = fit.half, fit.shalf, fit.circle
        if n.want_half != half:
            half = n.want_half
            for name in ("refl_rot", "refl_refl"):
                P[name].square(half, step=tick_step(half))
        ellipses = [P[name] for name in ("refl_S", "refl_P") if name in P]
        if n.want_shalf != shalf:
            shalf = n.want_shalf
            for p in ellipses:
                p.square(shalf)
        items, k = circle_reference(n.want_circle, self.style)
        if k != circle:  # the unit circle behind both ellipses, maybe rescaled
            circle = k
            for p in ellipses:
                p.set_static(items)
        return ReflectionFit(half, shalf, circle)

    # -- items
    def _build_live(
        self, s: ReflectionState, n: ReflectionNumbers, fit: ReflectionFit, P: dict[str, Panel]
    ) -> None:
        st, k = self.style, n.ref_scale
        rot, refl = P["refl_rot"], P["refl_refl"]
        rot.live[:] = factor_items(self.shape, s.M, n.R, k, "R F", st)
        show = s.show_factors  # what Q is, is an answer: hidden, the F and M F only
        refl.live[:] = factor_items(self.shape, s.M, n.Q if show else None, k, "Q F", st)
        if n.mirror_deg is not None and show and fit.half is not None:
            a = np.radians(n.mirror_deg)
            u = 2 * fit.half * np.array([np.cos(a), np.sin(a)])
            refl.live.insert(0, Path(np.array([-u, u]), ROLE["rot"], 0.5 * st.lw, dash=(10, 8)))
        for name, X in (("refl_S", n.S), ("refl_P", n.P)):
            if name not in P:
                continue
            # the F under the stretch, faint: a flip in S shows as a mirrored F
            P[name].live[:] = [
                *shape_items(self.shape, X, ROLE["stretch"], 0.4 * st.lw, fill_alpha=0.12),
                *ellipse_items(X, ROLE["stretch"], 0.7 * st.lw)[0],
            ]
        flip = n.det_M < 0
        rot_host, refl_host = P.get("refl_S", rot), P.get("refl_P", refl)
        if self.layout.short:
            self._short_rows(rot_host, refl_host, s, n)
        else:
            self._long_rows(rot_host, refl_host, rot, refl, n, flip)
        refl.title = "M = Q P, Q a reflection" if flip and show else "M = Q P, Q orthogonal"

    def shown(self) -> list[Declared]:
        """What the picture shows (:mod:`polar2d.scene.shown`): the F under M in both
        panels, under R and (when it is shown) under Q; each form's numbers."""
        s, n = self.frame.state, self.frame.numbers
        show = s.show_factors
        out = []
        for panel, U in ((self.p_rot, n.R), (self.p_refl, n.Q if show else None)):
            out += drawn_shape(panel, self.shape, s.M, ROLE["M"], 0.35)
            if U is not None:
                out += drawn_shape(panel, self.shape, n.ref_scale * U, ROLE["rot"])
        rot, refl = self.p_S or self.p_rot, self.p_P or self.p_refl
        if self.layout.short:
            out.append(Shown(rot, "det R = NUM, a rotation", [n.det_R]))
            if show:
                out += [
                    Shown(rot, "S: λ = NUM, NUM", n.eig_S),
                    Shown(refl, "det Q = NUM,", [n.det_Q]),
                    Shown(refl, "P: λ = NUM, NUM", n.eig_P),
                ]
            return out
        out += [
            Shown(rot, "det R = NUM", [n.det_R]),
            Shown(rot, "rotation by NUM°", [n.theta_R]),
            Shown(rot, "eigenvalues of S: NUM, NUM", n.eig_S),
            Shown(refl, "det Q = NUM", [n.det_Q]),
            Shown(refl, "eigenvalues of P: NUM, NUM", n.eig_P),
        ]
        if n.mirror_deg is not None:
            out.append(Shown(refl, "mirror line: NUM°", [n.mirror_deg]))
        return out

    def _short_rows(
        self, rot_host: Panel, refl_host: Panel, s: ReflectionState, n: ReflectionNumbers
    ) -> None:
        """Two lines per form: the orthogonal factor's det, the symmetric one's eigenvalues."""
        show = s.show_factors
        rot_rows = [
            (f"det R = {fmt(n.det_R, 0)}, a rotation", ROLE["rot"], True),
            (f"S: λ = {_pair(n.eig_S, 2) if show else '?, ?'}", ROLE["stretch"], True),
        ]
        what = ("a mirror" if n.det_Q < 0 else "a rotation") if show else "?"
        refl_rows = [
            (f"det Q = {fmt(n.det_Q, 0) if show else '?'}, {what}", ROLE["rot"], True),
            (f"P: λ = {_pair(n.eig_P, 2) if show else '?, ?'}", ROLE["stretch"], True),
        ]
        self._rows(rot_host, self.layout.rot_text, rot_rows)
        self._rows(refl_host, self.layout.refl_text, refl_rows)

    def _long_rows(
        self,
        rot_host: Panel,
        refl_host: Panel,
        rot: Panel,
        refl: Panel,
        n: ReflectionNumbers,
        flip: bool,
    ) -> None:
        st = self.style
        rot_rows = [
            (f"det R = {fmt(n.det_R, 3)}", ROLE["rot"], True),
            (f"rotation by {n.theta_R:.1f}°", ROLE["rot"], False),
            ("eigenvalues of S:", ROLE["stretch"], True),
            (_pair(n.eig_S), ROLE["stretch"], False),
            ("one < 0: S flips" if flip else "both ≥ 0: no flip", ROLE["stretch"], False),
        ]
        if n.mirror_deg is not None:
            what = f"mirror line: {n.mirror_deg:.1f}°"
        else:
            what = "a rotation (det M > 0)"
        refl_rows = [
            (f"det Q = {fmt(n.det_Q, 3)}", ROLE["rot"], True),
            (what, ROLE["rot"], False),
            ("eigenvalues of P:", ROLE["stretch"], True),
            (_pair(n.eig_P), ROLE["stretch"], False),
            ("both ≥ 0: no flip", ROLE["stretch"], False),
        ]
        self._rows(rot_host, self.layout.rot_text, rot_rows)
        self._rows(refl_host, self.layout.refl_text, refl_rows)
        if flip:
            left = "M F = R (S F): S stretches and flips, R turns"
            right = "M F = Q (P F): P stretches, Q mirrors"
        else:
            left = "M F = R (S F): S stretches, R turns"
            right = "det M > 0: Q = R and P = S, one factorisation"
        for p, text in ((rot, left), (refl, right)):
            p.live.append(Text(0.0, -0.2, text, ROLE["text"], st.label, va="top", frame=True))

    def _rows(
        self, panel: Panel, anchor: tuple[float, float], rows: list[tuple[str, str, bool]]
    ) -> None:
        """Readout lines placed at picture pixel ``anchor``, as text of ``panel``."""
        size = self.style.readout
        x, y, w, h = panel.rect
        for k, (text, color, bold) in enumerate(rows):
            px, py = anchor[0], anchor[1] + k * 1.45 * size
            panel.live.append(
                Text(
                    (px - x) / w,
                    1.0 - (py - y) / h,
                    text,
                    color,
                    size,
                    va="top",
                    bold=bold,
                    frame=True,
                )
            )


def _pair(ev: np.ndarray, digits: int = 3) -> str:
    return f"{fmt(ev[0], digits)}, {fmt(ev[1], digits)}"
