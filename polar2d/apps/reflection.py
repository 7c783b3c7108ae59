"""The reflection explorer: a mirror image (det M < 0) factored two ways.

Left, the rotation form ``M = R S`` that :func:`polar2d.polar` returns: R is always
a rotation, so the flip is in S (one negative eigenvalue, its axis dashed). Right,
the classical form ``M = Q P`` (``polar(M, allow_reflection=True)``): Q is a
reflection and P a pure stretch. Type M or choose a preset; R resets (key).
"""

from __future__ import annotations

import functools
from collections.abc import Iterator

import ipywidgets as W
import numpy.typing as npt

from ..controls import matrix_html
from ..presets import PRESETS
from ..scene.common import fmt
from ..scene.reflection import ReflectionScene
from ..scene.shown import READOUT, Declared, Shown, entries
from ..style import NOTEBOOK
from .base import App, matrix_words
from .checks import BIG, EXTREMES, SMALL, Step
from .inputs import MatrixInput, singular_message

__all__ = ["ReflectionExplorer", "reflection_explorer"]


class ReflectionExplorer(App):
    """The rotation form against the classical form (see :func:`reflection_explorer`).

    Attributes
    ----------
    matrix : MatrixInput
        M, typed or a preset; singular matrices are refused with a message.
    readout : ipywidgets.HTML
        The four factors as matrices (class ``p2-readout``).
    model : polar2d.scene.reflection.ReflectionScene
        Painted live on ``live.widget`` (class ``p2-reflection-figure``).
    """

    model: ReflectionScene
    name = "reflection"
    title = "Reflection explorer"
    sweep = None  # one matrix, nothing to sweep: its page is the picture
    sweep_what = "nothing (one matrix)"

    def _build(self, M: npt.ArrayLike | None = None) -> None:
        M = PRESETS["reflection"] if M is None else M
        self.matrix = MatrixInput(M, "M", validate=functools.partial(singular_message, name="M"))
        self.message = self.matrix.message
        self._make_readout()
        self.model = ReflectionScene(self.matrix.value, NOTEBOOK)

    def _wire(self) -> None:
        self.on_matrix(self.matrix, "M")

    def _layout(self) -> list[W.Widget]:
        return [self.matrix, self.picture, self.hotkey_widget, self.readout]

    # -- what the checks of every app read (polar2d.apps.checks)
    def readouts(self) -> list[Declared]:
        f, four = self.model.frame.numbers, entries(4)
        factors = [*f.R.ravel(), *f.S.ravel(), *f.Q.ravel(), *f.P.ravel()]
        return [Shown(READOUT, f"R = {four} S = {four} … Q = {four} P = {four}", factors),
                *self.model.shown()]  # fmt: skip

    def extremes(self) -> Iterator[Step]:
        big = ("F, R F drawn ×1e6 to be seen", "F, Q F drawn ×1e6 to be seen", "circle ×1e6")
        notes = {"±1e6": big, "1e-6 I": ("F, R F drawn ×1e-6 to fit",)}
        for name, M in [*EXTREMES.items(), ("flip 1e6", [[BIG, 0.0], [0.0, -BIG]])]:
            typed = functools.partial(self.matrix.set_value, M)
            yield Step(name, typed, notes=notes.get(name, ()), says=None)
        yield from self.typed("typed 1e-6", self.matrix, [[-SMALL, SMALL], [SMALL, SMALL]])
        yield from self.too_large(self.matrix)

    def layout_states(self) -> Iterator[str]:
        yield "as built"
        for preset, M in PRESETS.items():
            if self.matrix.set_value(M):
                yield preset

    def summary(self) -> str:
        return f"det M = {self.model.frame.numbers.det_M:.2f}"

    def _describe(self) -> str:
        s, f = self.model.frame.state, self.model.frame.numbers
        if s.show_factors:
            eig_S = f"eigenvalues of S {fmt(f.eig_S[0], 3)} and {fmt(f.eig_S[1], 3)}"
            eig_P = f"eigenvalues of P {fmt(f.eig_P[0], 3)} and {fmt(f.eig_P[1], 3)}"
        else:
            eig_S = eig_P = "eigenvalues hidden (?)"
        mirror = f", mirror line at {f.mirror_deg:.1f}°" if f.mirror_deg is not None else ""
        return (
            f"M = {matrix_words(s.M)}, det M = {f.det_M:.2f}. Rotation form M = R S: "
            f"R = {matrix_words(f.R)}, a rotation by {f.theta_R:.1f}° (det "
            f"{fmt(f.det_R, 3)}), S = {matrix_words(f.S)}, {eig_S}. Classical form "
            f"M = Q P: Q = {matrix_words(f.Q)} (det {fmt(f.det_Q, 3)}{mirror}), "
            f"P = {matrix_words(f.P)}, {eig_P}."
        )

    def _refresh(self) -> None:
        f = self.model.frame.numbers
        td = "<td style='padding:4px 14px;vertical-align:middle'>"
        self.readout.value = (
            "<table class='p2-reflection-table' style='border-collapse:collapse'><tr>"
            f"{td}rotation form: M = R S</td>{td}R = {matrix_html(f.R)}</td>"
            f"{td}S = {matrix_html(f.S)}</td></tr><tr>"
            f"{td}classical form: M = Q P</td>{td}Q = {matrix_html(f.Q)}</td>"
            f"{td}P = {matrix_html(f.P)}</td></tr></table>"
        )


def reflection_explorer(M: npt.ArrayLike | None = None) -> ReflectionExplorer:
    """A matrix with det < 0 as ``R S`` (R a rotation) and as ``Q P`` (Q a reflection).

    Returns a :class:`ReflectionExplorer`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    M : array_like, shape (2, 2), optional
        Default: the "reflection" preset (a mirror, scaled and rotated).

    Examples
    --------
    >>> app = reflection_explorer()
    >>> round(app.model.det_R, 12), round(app.model.det_Q, 12)
    (1.0, -1.0)
    >>> bool(app.model.eig_S[-1] < 0), bool(app.model.eig_P[-1] > 0)
    (True, True)
    """
    return ReflectionExplorer(M)
