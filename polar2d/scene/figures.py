"""Pictures that stand still, as scenes: a chord under an arc, a stretch, Newton.

- :class:`ChordArcScene` -- one point's path between two rotations: a chord under
  the naive blend, an arc under polar interpolation (lesson 1);
- :class:`StretchEllipseScene` -- a symmetric 2x2 ``S`` as the image of the unit
  circle, with its principal axes (lesson 3);
- :class:`NewtonScene` -- how fast ``X <- (X + X^-T) / 2`` reaches the orthogonal
  factor, on a log scale (lesson 5).

Everything is a static item: nothing here moves. :mod:`polar2d.figures` paints them
with matplotlib and shows them as pictures in a notebook.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from ..entry import checked_matrix
from ..interpolate import interp_polar, lerp
from ..newton import newton_errors
from ..rotation import rotation
from ..style import ROLE
from .common import UNIT_CIRCLE, fmt, nice_limit, tick_step
from .core import Dots, Layout, Panel, Path, Rect, Scene, Text
from .interp import ellipse_items
from .labels import legend
from .ticks import ticks

if TYPE_CHECKING:
    from ..style import Style

__all__ = ["ChordArcScene", "StretchEllipseScene", "NewtonScene", "FigureLayout"]


@dataclass(frozen=True, kw_only=True)
class FigureLayout(Layout):
    """A picture of one ``panel`` (pixels)."""

    panel: Rect


#: the size of the picture and the panel inside it (pixels), for each scene
CHORD_LAYOUT = FigureLayout(size=(760, 860), panel=(110, 60, 600, 600))
ELLIPSE_LAYOUT = FigureLayout(size=(760, 820), panel=(120, 60, 600, 600))
NEWTON_LAYOUT = FigureLayout(size=(1000, 720), panel=(150, 60, 810, 480))

#: the bottom of the log axis: exact zeros (and anything below) are drawn here
LOG_FLOOR = -17.0


def _subscript(k: int) -> str:
    return str(k).translate(str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉"))


class ChordArcScene:
    """One point's path from ``R(0)`` to ``R(phi)``: a chord under lerp, an arc under polar.

    The point ``p = (1, 0)`` is moved by the naive blend ``(1 - t) I + t R(phi)`` and
    by polar interpolation (:func:`polar2d.interp_polar`), both computed by the
    package; dots mark t = 0, 1/4, 1/2, 3/4, 1. The naive point runs along the straight
    chord, inside the unit circle; the polar point along the arc, on it. Halfway
    the chord's point is ``cos(phi / 2)`` from the origin (drawn and labelled),
    the arc's still 1.

    Parameters
    ----------
    phi : float
        The turn between the two keyframes (radians), at most a half turn.
    style : Style

    Attributes
    ----------
    scene : Scene
    chord, arc : ndarray, shape (101, 2)
        The point's positions under each method, t from 0 to 1.
    halfway : tuple of float
        Distances from the origin at t = 1/2: ``(chord, arc)``.

    Examples
    --------
    >>> from polar2d.style import NOTEBOOK
    >>> view = ChordArcScene(np.pi / 2, NOTEBOOK)
    >>> [round(d, 4) for d in view.halfway]  # cos(45°) on the chord, 1 on the arc
    [0.7071, 1.0]
    """

    def __init__(self, phi: float, style: Style, layout: FigureLayout = CHORD_LAYOUT) -> None:
        phi = float(phi)
        if not (np.isfinite(phi) and 0.0 < abs(phi) <= np.pi):
            raise ValueError(f"phi must be a turn in (0, pi] radians (or negative), got {phi!r}")
        self.phi, self.style = phi, style
        self.scene = Scene(*layout.size, style)
        st = style
        ts = np.linspace(0.0, 1.0, 101)
        I, R = np.eye(2), rotation(phi)
        p0 = np.array([1.0, 0.0])
        self.chord = lerp(I, R, ts) @ p0  # the naive blend moves the point ...
        self.arc = interp_polar(I, R, ts) @ p0  # ... and the polar one
        half = 50  # the index of t = 1/2
        self.halfway = (float(np.hypot(*self.chord[half])), float(np.hypot(*self.arc[half])))
        deg = np.degrees(phi)
        p = self.scene.add(
            "path", Panel(layout.panel, title=f"one point, from R(0°) to R({deg:.0f}°)")
        )
        p.square(1.3, center=(0.0, 0.3 if abs(phi) <= np.pi / 2 else 0.0), step=0.5)
        p.static.append(Path(UNIT_CIRCLE, ROLE["ref"], st.lw_ref, dash=(12, 8)))
        quarters = slice(0, None, 25)
        for P, color, marker in ((self.arc, ROLE["polar"], "o"), (self.chord, ROLE["lerp"], "D")):
            p.static.append(Path(P, color, st.lw))
            p.static.append(Dots(P[quarters], color, 0.8 * st.dot, marker=marker))
        # halfway: how far each path's point is from the origin (dashed), with the number
        c, a = self.chord[half], self.arc[half]
        u = a / np.hypot(*a)  # the halfway direction (the chord's point lies on it too)
        v = np.array([-u[1], u[0]])
        at = 0.5 * c + 0.13 * v if self.halfway[0] > 0.3 else c - 0.15 * u
        p.static += [
            Path(np.array([[0.0, 0.0], c]), ROLE["lerp"], 0.6 * st.lw, dash=(6, 6)),
            Path(np.array([c, a]), ROLE["polar"], 0.6 * st.lw, dash=(6, 6)),
            Text(at[0], at[1], fmt(self.halfway[0]), ROLE["lerp"], st.label, ha="center",
                 bold=True),
            Text(1.13 * a[0], 1.13 * a[1], fmt(self.halfway[1]), ROLE["polar"], st.label,
                 ha="center", bold=True),
        ]  # fmt: skip
        p.static.append(Dots([[0.0, 0.0]], "black", 0.6 * st.dot))
        for P, text in ((self.arc[0], "t = 0"), (self.arc[-1], "t = 1")):  # outside the ends
            p.static.append(Text(1.2 * P[0], 1.2 * P[1], text, ROLE["text"], st.label,
                                 ha="center"))  # fmt: skip
        legend(
            p,
            [("● polar: along the arc", ROLE["polar"]), ("◆ lerp: the chord", ROLE["lerp"])],
            st.label,
            y=-0.08,
        )
        for y, text in (
            (-0.15, "dots: t = 0, ¼, ½, ¾, 1;  dashed: the unit circle"),
            (-0.22, "the numbers: distance from the origin at t = ½"),
        ):
            legend(p, [(text, ROLE["ref"])], st.label, y=y)

    def describe(self) -> str:
        """One line that says what the picture shows."""
        chord, arc = self.halfway
        return (
            f"One point's path from R(0°) to R({np.degrees(self.phi):.0f}°): the naive blend "
            f"runs along the chord ({fmt(chord)} from the origin halfway), polar "
            f"interpolation along the arc ({fmt(arc)})"
        )


class StretchEllipseScene:
    """A symmetric ``S`` as an ellipse: where ``S`` takes the unit circle.

    The ellipse's axes are the eigenvectors ``v_i`` of S, drawn from ``-|lambda_i| v_i``
    to ``|lambda_i| v_i`` and labelled with ``lambda_i``; an axis with a negative
    eigenvalue (S flips along it) is dashed. The unit circle is the grey reference.

    Parameters
    ----------
    S : array_like, shape (2, 2)
        Symmetric (its symmetric part is drawn).
    style : Style
        Sizes (:data:`polar2d.style.NOTEBOOK` for a lesson).

    Attributes
    ----------
    scene : Scene
    S : ndarray, shape (2, 2)
    eigenvalues : ndarray, shape (2,)
        Largest ``|lambda|`` first, as labelled.

    Examples
    --------
    >>> from polar2d.style import NOTEBOOK
    >>> view = StretchEllipseScene([[2.0, 1.0], [1.0, 2.0]], NOTEBOOK)
    >>> view.eigenvalues
    array([3., 1.])
    >>> [float(v) for v in view.scene["S"].xlim]  # 3 and some room, equal in y
    [-3.5, 3.5]
    """

    def __init__(
        self, S: npt.ArrayLike, style: Style, layout: FigureLayout = ELLIPSE_LAYOUT
    ) -> None:
        self.S = checked_matrix(S, "S", [(2, 2)], max_entry=None)
        self.style = style
        self.scene = Scene(*layout.size, style)
        st = style
        items, lam = ellipse_items(self.S, ROLE["stretch"], st.lw)
        order = np.argsort(-np.abs(lam), kind="stable")
        self.eigenvalues = lam[order]
        half = nice_limit(max(float(np.abs(lam).max()), 1.0))
        p = self.scene.add("S", Panel(layout.panel, title="the stretch S", xlabel="x", ylabel="y"))
        p.square(half, step=tick_step(half))
        p.static.append(Path(UNIT_CIRCLE, ROLE["ref"], st.lw_ref, dash=(12, 8)))
        p.static += items
        for n, k in enumerate(order, start=1):
            p.static.append(self._axis_label(items[1 + k].points, n))
        legend(
            p,
            [("— S applied to the circle", ROLE["stretch"]), ("- - unit circle", ROLE["ref"])],
            st.label,
            y=-0.12,
        )
        values = "    ".join(
            f"λ{_subscript(n)} = {fmt(v)}" for n, v in enumerate(self.eigenvalues, start=1)
        )
        if (lam < 0).any():
            values += "    (dashed: λ < 0, S flips)"
        p.static.append(
            Text(0.0, -0.19, values, ROLE["stretch"], st.label, va="top", bold=True, frame=True)
        )

    def _axis_label(self, ends: np.ndarray, n: int) -> Text:
        """``lambda_n`` just outside the right (or upper) end of a principal axis."""
        a, b = ends
        tip = b if (b[0], b[1]) > (a[0], a[1]) else a
        u = tip - 0.5 * (a + b)
        length = float(np.hypot(*u))
        u = u / length if length > 1e-12 else np.array([1.0, 0.0])
        ha = "left" if u[0] > 0.3 else "right" if u[0] < -0.3 else "center"
        va = "bottom" if u[1] > 0.3 else "top" if u[1] < -0.3 else "middle"
        st = self.style
        return Text(
            tip[0],
            tip[1],
            f"λ{_subscript(n)}",
            ROLE["stretch"],
            st.label,
            ha=ha,
            va=va,
            bold=True,
            offset=(10.0 * u[0], 10.0 * u[1]),
        )

    def describe(self) -> str:
        """One line that says what the picture shows."""
        l1, l2 = self.eigenvalues
        return (
            f"Ellipse of the symmetric S = {np.round(0.5 * (self.S + self.S.T), 3).tolist()}: "
            f"the unit circle stretched by the eigenvalues {fmt(l1)} and {fmt(l2)}"
        )


class NewtonScene:
    """How Newton's iteration ``X <- (X + X^-T) / 2`` converges, step by step.

    Two curves against the step ``k`` on a log scale (the panel's y is ``log10`` of
    the error; its ticks read ``10^-16 ... 10^0``): the distance to the limit
    ``|X_k - R|_F`` and the orthogonality defect ``|X_k^T X_k - I|_F``. Quadratic
    convergence shows as a curve that bends down ever more steeply (the number of
    correct digits doubles at each step). The distance at the last step is 0 by
    definition (R is the last iterate) and is not drawn; other values below
    ``10^-17`` sit on the bottom edge. A dotted line marks machine precision.

    Parameters
    ----------
    history : array_like, shape (k + 1, n, n)
        ``X_0 = M, ..., X_k = R``, as ``polar_newton(M, history=True)`` returns them.
    style : Style

    Attributes
    ----------
    scene : Scene
    distance, defect : ndarray, shape (k + 1,)
        From :func:`polar2d.newton.newton_errors`.
    steps : int
        ``k``.

    Examples
    --------
    >>> import polar2d as p2
    >>> from polar2d.style import NOTEBOOK
    >>> R, S, H = p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)
    >>> view = NewtonScene(H, NOTEBOOK)
    >>> bool(view.defect[-1] < 1e-12 < view.defect[0])
    True
    >>> view.scene["newton"].yticks[0], view.scene["newton"].ytick_format.format(-16.0)
    (-16.0, '$10^{-16}$')
    """

    def __init__(
        self, history: npt.ArrayLike, style: Style, layout: FigureLayout = NEWTON_LAYOUT
    ) -> None:
        self.distance, self.defect = newton_errors(history)
        self.style = style
        self.steps = len(self.distance) - 1
        self.scene = Scene(*layout.size, style)
        st, k = style, np.arange(self.steps + 1)
        top = np.ceil(np.log10(max(float(self.distance.max()), float(self.defect.max()), 1.0)))
        p = self.scene.add(
            "newton",
            Panel(
                layout.panel,
                xlim=(-0.4, max(self.steps, 1) + 0.4),
                ylim=(LOG_FLOOR, top + 0.7),
                title="Newton: X ← (X + X⁻ᵀ)/2",
                xlabel="step k",
                ylabel="error (log scale)",
                xticks=ticks((0, self.steps), 1.0),
                yticks=ticks((-16.0, top + 0.5), 4.0 if top < 4 else 8.0, most=8),
            ),
        )
        p.ytick_format = "$10^{{{:.0f}}}$"
        eps = np.log10(np.finfo(float).eps)
        p.static.append(
            Path(np.array([[p.xlim[0], eps], [p.xlim[1], eps]]), ROLE["ref"], st.lw_ref,
                 dash=(4, 8))
        )  # fmt: skip
        p.static.append(
            Text(p.xlim[0], eps, "machine precision", ROLE["ref"], st.tick, va="bottom",
                 offset=(8, 4))
        )  # fmt: skip
        shown = slice(0, max(self.steps, 1))  # the last distance is 0: not drawn
        # the defect first, the distance on top: near the limit the two curves meet
        for values, keep, color, dash, marker, size in (
            (self.defect, slice(None), ROLE["lerp"], (16, 10), "D", st.dot),
            (self.distance, shown, ROLE["polar"], None, "o", 0.8 * st.dot),
        ):
            P = np.column_stack([k, np.log10(np.maximum(values, 10.0**LOG_FLOOR))])[keep]
            p.static.append(Path(P, color, st.lw, dash=dash))
            p.static.append(Dots(P, color, size, marker=marker))
        for y, entry in (
            (-0.15, ("●— |Xₖ − R|: the distance to the limit R", ROLE["polar"])),
            (-0.23, ("◆- - |XₖᵀXₖ − I|: how far Xₖ is from orthogonal", ROLE["lerp"])),
        ):
            legend(p, [entry], st.label, y=y)

    def describe(self) -> str:
        """One line that says what the picture shows."""
        return (
            f"Newton convergence over {self.steps} steps: |X_k^T X_k - I| from "
            f"{self.defect[0]:.1e} to {self.defect[-1]:.1e} (log scale)"
        )
