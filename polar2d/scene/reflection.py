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

import numpy as np

from ..polar import polar
from ..rotation import angle
from ..style import ROLE
from .common import (
    SceneModel,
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
from .core import Panel, Path, Text
from .interp import ellipse_items
from .labels import legend

__all__ = ["ReflectionScene", "REFLECTION_LAYOUT"]

#: panel rectangles (pixels) of the explorer, 1800 x 720; ``*_text`` are text anchors
REFLECTION_LAYOUT = {
    "size": (1800, 720),
    "rot": (75, 60, 480, 480),
    "S": (615, 60, 260, 260),
    "rot_text": (605, 365),
    "refl": (975, 60, 480, 480),
    "P": (1515, 60, 260, 260),
    "refl_text": (1505, 365),
}


class ReflectionScene(SceneModel):
    """Both factorisations of a 2x2 ``M``, side by side.

    Attributes
    ----------
    scene : Scene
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

    A layout without ``S`` or ``P`` leaves that panel out; ``short=True`` in it writes
    two short lines per form instead of five (the deck). ``scene`` adds the panels to
    a scene of the caller's.
    """

    def __init__(self, M, style, layout=REFLECTION_LAYOUT, shape=None, scene=None):
        s = self._start(style, layout, shape, scene)
        st = style
        self.p_rot = s.add("refl_rot", Panel(layout["rot"], title="M = R S, R a rotation"))
        self.p_S = self.p_P = None
        if "S" in layout:
            self.p_S = s.add("refl_S", Panel(layout["S"], title="S (symmetric)"))
        self.p_refl = s.add("refl_refl", Panel(layout["refl"], title="M = Q P, Q a reflection"))
        if "P" in layout:
            self.p_P = s.add("refl_P", Panel(layout["P"], title="P (symmetric, ≥ 0)"))
        for p, name in ((self.p_rot, "R F"), (self.p_refl, "Q F")):
            legend(
                p,
                [("■ F", ROLE["ref"]), (f"□ {name}", ROLE["rot"]), ("■ M F", ROLE["M"])],
                st.label,
                y=-0.1,
            )
        self._half = self._shalf = self._circle = None
        self.show_factors = True
        self.update(M=M)

    FLAGS = ("show_factors",)

    def update(self, M=None, show_factors=None):
        """Move to a new ``M`` or ``show_factors`` (None keeps it): computed first, kept last."""
        if M is None and show_factors is None:
            return self
        new = {} if M is None else self._compute(M)
        return self._commit(new, {"show_factors": show_factors}, fit=M is not None)

    def set_matrix(self, M):
        return self.update(M=M)

    def _compute(self, M):
        M = finite_2x2(M)
        R, S = polar(M)
        Q, P = polar(M, allow_reflection=True)
        new = dict(M=M, R=R, S=S, Q=Q, P=P, det_M=float(det2(M)))
        new["det_R"], new["det_Q"] = float(det2(R)), float(det2(Q))
        new["eig_S"] = np.linalg.eigvalsh(0.5 * (S + S.T))[::-1]
        new["eig_P"] = np.linalg.eigvalsh(0.5 * (P + P.T))[::-1]
        new["theta_R"] = float(np.degrees(angle(R)))
        new["mirror_deg"] = None
        if new["det_Q"] < 0:  # the mirror line: the eigenvector of Q with eigenvalue +1
            w, V = np.linalg.eigh(0.5 * (Q + Q.T))
            v = V[:, int(np.argmax(w))]
            new["mirror_deg"] = float(np.degrees(np.arctan2(v[1], v[0])) % 180.0)
        # the F, R F and Q F drawn at this power of ten where M F is far larger or smaller
        size, _, k = shape_reference(self.shape, M)
        new["ref_scale"] = k
        ext = max(k * shape_extent(self.shape, A) for A in (R, Q, np.eye(2)))
        new["_want_half"] = nice_limit(max(size, ext))
        ev = float(np.abs(np.concatenate([new["eig_S"], new["eig_P"]])).max())
        new["_want_shalf"] = nice_limit(ev, minimum=1.1)
        new["_want_circle"] = ev
        return new

    def _fit_axes(self):
        if self._want_half != self._half:
            self._half = self._want_half
            for p in (self.p_rot, self.p_refl):
                p.square(self._half, step=tick_step(self._half))
        if self._want_shalf != self._shalf:
            self._shalf = self._want_shalf
            for p in (self.p_S, self.p_P):
                if p is not None:
                    p.square(self._shalf)
        items, k = circle_reference(self._want_circle, self.style)
        if k != self._circle:  # the unit circle behind both ellipses, maybe rescaled
            self._circle = k
            for p in (self.p_S, self.p_P):
                if p is not None:
                    p.static[:] = list(items)
            self.scene.restatic()

    # -- items
    def _build_live(self):
        st, k = self.style, self.ref_scale
        self.p_rot.live[:] = factor_items(self.shape, self.M, self.R, k, "R F", st)
        show = self.show_factors  # what Q is, is an answer: hidden, the F and M F only
        Q = self.Q if show else None
        self.p_refl.live[:] = factor_items(self.shape, self.M, Q, k, "Q F", st)
        if self.mirror_deg is not None and show:
            a = np.radians(self.mirror_deg)
            u = 2 * self._half * np.array([np.cos(a), np.sin(a)])
            self.p_refl.live.insert(
                0, Path(np.array([-u, u]), ROLE["rot"], 0.5 * st.lw, dash=(10, 8))
            )
        for p, X in ((self.p_S, self.S), (self.p_P, self.P)):
            if p is None:
                continue
            # the F under the stretch, faint: a flip in S shows as a mirrored F
            items = shape_items(self.shape, X, ROLE["stretch"], 0.4 * st.lw, fill_alpha=0.12)
            p.live[:] = items + ellipse_items(X, ROLE["stretch"], 0.7 * st.lw)[0]
        flip = self.det_M < 0
        if self.layout.get("short"):
            self._short_rows(flip)
        else:
            self._long_rows(flip)
        title = "M = Q P, Q a reflection" if flip and show else "M = Q P, Q orthogonal"
        if title != self.p_refl.title:
            self.p_refl.title = title

    def _short_rows(self, flip):
        """Two lines per form: the orthogonal factor's det, the symmetric one's eigenvalues."""
        show = self.show_factors
        rot_rows = [
            (f"det R = {fmt(self.det_R, 0)}, a rotation", ROLE["rot"], True),
            (f"S: λ = {_pair(self.eig_S, 2) if show else '?, ?'}", ROLE["stretch"], True),
        ]
        what = ("a mirror" if self.det_Q < 0 else "a rotation") if show else "?"
        refl_rows = [
            (f"det Q = {fmt(self.det_Q, 0) if show else '?'}, {what}", ROLE["rot"], True),
            (f"P: λ = {_pair(self.eig_P, 2) if show else '?, ?'}", ROLE["stretch"], True),
        ]
        self._rows(self.p_S or self.p_rot, self.layout["rot_text"], rot_rows)
        self._rows(self.p_P or self.p_refl, self.layout["refl_text"], refl_rows)

    def _long_rows(self, flip):
        st = self.style
        rot_rows = [
            (f"det R = {fmt(self.det_R, 3)}", ROLE["rot"], True),
            (f"rotation by {self.theta_R:.1f}°", ROLE["rot"], False),
            ("eigenvalues of S:", ROLE["stretch"], True),
            (_pair(self.eig_S), ROLE["stretch"], False),
            ("one < 0: S flips" if flip else "both ≥ 0: no flip", ROLE["stretch"], False),
        ]
        if self.mirror_deg is not None:
            what = f"mirror line: {self.mirror_deg:.1f}°"
        else:
            what = "a rotation (det M > 0)"
        refl_rows = [
            (f"det Q = {fmt(self.det_Q, 3)}", ROLE["rot"], True),
            (what, ROLE["rot"], False),
            ("eigenvalues of P:", ROLE["stretch"], True),
            (_pair(self.eig_P), ROLE["stretch"], False),
            ("both ≥ 0: no flip", ROLE["stretch"], False),
        ]
        self._rows(self.p_S or self.p_rot, self.layout["rot_text"], rot_rows)
        self._rows(self.p_P or self.p_refl, self.layout["refl_text"], refl_rows)
        if flip:
            left = "M F = R (S F): S stretches and flips, R turns"
            right = "M F = Q (P F): P stretches, Q mirrors"
        else:
            left = "M F = R (S F): S stretches, R turns"
            right = "det M > 0: Q = R and P = S, one factorisation"
        for p, text in ((self.p_rot, left), (self.p_refl, right)):
            p.live.append(Text(0.0, -0.2, text, ROLE["text"], st.label, va="top", frame=True))

    def _rows(self, panel, anchor, rows):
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


def _pair(ev, digits=3):
    return f"{fmt(ev[0], digits)}, {fmt(ev[1], digits)}"
