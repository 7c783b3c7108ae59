"""The TRS explorer: the notes' pipeline, animated, and the column-norm read-off.

Each keyframe ``A0``, ``A1`` (3x3 affine ``[[L, t], [0, 0, 1]]``) is decomposed as
``T R S``; the translation is blended linearly, the angle along the shorter arc and
``S`` entrywise; the parts are composed again. Beside it, the naive affine blend
``(1 - t) A0 + t A1``. Controls: the end keyframe ``A1`` (and the start ``A0``,
the identity by default), t with Play, ghost frames; keys while the pointer is over
the app: Space plays or pauses, Left/Right move t by 0.05, R resets.

The readout compares two ways of reading R and S off ``A1``: the column norms (a
rotation only when ``A1`` really is ``T R diag(s)``) and the polar decomposition
(always a rotation).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import matrix_html
from ..presets import TRS_PRESETS
from ..scene.common import fmt
from ..scene.shown import READOUT, Declared, Said, Shown, entries
from ..scene.trs import TRSScene
from ..style import NOTEBOOK, ROLE
from .base import App, matrix_words
from .checks import BIG, EXTREMES, SMALL, Step, affine_of
from .inputs import AffineInput, singular_message

__all__ = ["TRSExplorer", "trs_explorer"]

_BAD = {(0, 1): ROLE["tint_bad"], (1, 0): ROLE["tint_bad"]}
_GOOD = {(0, 1): ROLE["tint_good"], (1, 0): ROLE["tint_good"]}


class TRSExplorer(App):
    """Decompose, interpolate the parts, compose (see :func:`trs_explorer`).

    Attributes
    ----------
    matrix : AffineInput
        The end keyframe ``A1`` (presets :data:`polar2d.presets.TRS_PRESETS`).
    start : AffineInput
        The start keyframe ``A0`` (default the identity).
    t : ipywidgets.FloatSlider
        0 to 1 (class ``p2-t``); ``player`` is its Play (class ``p2-play``).
    ghosts : ipywidgets.Checkbox
        Ghost frames at t = 0.25, 0.5, 0.75 (class ``p2-ghosts``).
    readout : ipywidgets.HTML
        The column-norm read-off of ``A1`` against its polar factors (class
        ``p2-readout``).
    model : polar2d.scene.trs.TRSScene
        The F under both TRS blends at t and the straight path of the translation; painted
        live on ``live.widget`` (class ``p2-trs-figure``).
    """

    model: TRSScene
    name = "trs"
    title = "TRS explorer"
    lessons = (4,)

    def _build(
        self, A: npt.ArrayLike | None = None, A0: npt.ArrayLike | None = None, t: float = 0.0
    ) -> None:
        A = TRS_PRESETS["shear + translation"] if A is None else A
        A0 = np.eye(3) if A0 is None else A0
        self.matrix = AffineInput(
            A, "A1", validate=functools.partial(singular_message, name="A1"), preset_below=True
        )
        self.start = AffineInput(
            A0, "A0", validate=functools.partial(singular_message, name="A0"), preset_below=True
        )
        self.message = self.matrix.message
        self._make_t_controls(t)
        self._make_readout()
        self.model = TRSScene(self.start.value, self.matrix.value, float(t), NOTEBOOK)

    # -- what the checks of every app read (polar2d.apps.checks)
    def readouts(self) -> list[Declared]:
        f = self.model.frame.numbers
        t = f.A[:2, 2]
        polar = [*f.R_polar.ravel(), np.degrees(f.theta_polar), *f.S_polar.ravel()]
        return [
            Shown(READOUT, "(TRS read-off) (NUM, NUM)", t),
            Shown(READOUT, "polar decomposition (NUM, NUM)", t),
            Shown(
                READOUT,
                f"R_trs = {entries(4)} R_trsᵀR_trs = {entries(4)}",
                [*f.R_trs.ravel(), *f.gram_trs.ravel()],
            ),  # fmt: skip
            Said(READOUT, "read-off is a rotation", f.trs_is_rotation),
            Shown(READOUT, "scales (NUM, NUM)", f.scales),
            Shown(READOUT, f"R = {entries(4)} (NUM°) RᵀR = I always S = {entries(4)}", polar),
            *self.model.shown(),
        ]

    def extremes(self) -> Iterator[Step]:
        cases = {
            "±1e6 moved 1e6": (affine_of(EXTREMES["±1e6"], (BIG, -BIG)), ("circle ×1e6",), None),
            "1e-6 moved 1e6": (affine_of(EXTREMES["1e-6 I"], (BIG, BIG)), (), None),
            "mixed moved 1e-6": (affine_of(EXTREMES["mixed 1e6/1e-6"], (SMALL, 0.0)), (), ()),
        }
        for name, (A, notes, says) in cases.items():
            yield from self.typed(name, self.matrix, A, notes=notes, says=says)
            yield from self.t_steps(name)
        yield from self.typed("A0 1e-6 I", self.start, affine_of(EXTREMES["1e-6 I"]))
        yield from self.t_steps("A0 1e-6 I")
        yield from self.too_large(self.matrix)

    def layout_states(self) -> Iterator[str]:
        yield "as built"
        for preset, A in TRS_PRESETS.items():
            self.matrix.set_value(A)
            for t in (0.0, 0.5):
                self.t.value = t
                yield f"{preset}, t = {t}"

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        return {**self._t_keys(), "r": self.reset}, (
            "keys (pointer over the app): Space play/pause · ←/→ t by 0.05 · R reset"
        )

    def _wire(self) -> None:
        self._wire_t()
        self.on_matrix(self.matrix, "A1")
        self.on_matrix(self.start, "A0")

    def _layout(self) -> list[W.Widget]:
        # start and end side by side, in the order of t: A0, then A1
        return [
            W.HBox(
                [self.start, self.matrix],
                layout=W.Layout(align_items="flex-start", grid_gap="32px", flex_flow="row wrap"),
            ),
            self._t_row(self.ghosts, gap="12px"),
            self.picture,
            self.hotkey_widget,
            self.readout,
        ]

    def _css(self) -> str:
        # lower entry rows and no empty message lines: the whole app fits one screen
        return super()._css() + (
            "<style>"
            ".p2-trs-explorer .p2-matrix-input .widget-text { height: 26px; }"
            ".p2-trs-explorer .p2-matrix-input .widget-gridbox .widget-html {"
            " height: 18px; line-height: 18px; }"
            ".p2-trs-explorer .p2-matrix-input .p2-message { min-height: 0 !important; }"
            ".p2-trs-table { line-height: 1.3; }"
            ".p2-trs-table td, .p2-trs-table th { padding: 1px 8px; }"
            ".p2-trs-table th { white-space: nowrap; }"
            ".p2-trs-table .p2-table td { padding: 1px 6px !important; }"
            "</style>"
        )

    # -- text
    def _describe(self) -> str:
        s, f = self.model.frame.state, self.model.frame.numbers
        if f.trs_is_rotation:
            verdict = "a rotation"
        elif f.trs_mirror:
            verdict = "not a rotation (det R_trs < 0: a mirror)"
        else:
            verdict = "not a rotation (its columns are not perpendicular)"
        return (
            f"A0 = {matrix_words(s.A0, 2)}, A1 = {matrix_words(f.A, 2)}, t = {s.t:.2f}: "
            f"lerp det = {fmt(f.det_lerp, 3)}, TRS det = {fmt(f.det_polar, 3)}. "
            f"A1 read off by column norms: R_trs = {matrix_words(f.R_trs)}, "
            f"R_trsᵀR_trs = {matrix_words(f.gram_trs)}, {verdict}, "
            f"scales ({fmt(f.scales[0], 3)}, {fmt(f.scales[1], 3)}). By the polar "
            f"decomposition: R = {matrix_words(f.R_polar)} "
            f"({np.degrees(f.theta_polar):.1f}°), S = {matrix_words(f.S_polar)}."
        )

    def _refresh(self) -> None:
        """The read-off table: one row per way of reading T, R and S off ``A1``."""
        f = self.model.frame.numbers
        bad = not f.trs_is_rotation  # the picture's verdict too: one rule
        if not bad:
            verdict = "= I: here the read-off is a rotation"
        elif f.trs_mirror:
            verdict = "<b>not</b> a rotation<br>(det R_trs &lt; 0: a mirror)"
        else:
            verdict = "≠ I: <b>not</b> a rotation<br>(the columns are not perpendicular)"
        t = f"({fmt(f.A[0, 2])}, {fmt(f.A[1, 2])})"
        td = "<td style='vertical-align:middle'>"
        deg = np.degrees(f.theta_polar)
        head = "".join(
            f"<th style='text-align:left;font-weight:normal'>{h}</th>"
            for h in ("<b>A1 read off by</b>", "translation", "rotation", "a rotation?", "stretch")
        )
        self.readout.value = (
            "<table class='p2-trs-table' style='border-collapse:collapse'>"
            f"<tr>{head}</tr>"
            f"<tr>{td}column norms<br>(TRS read-off)</td>{td}{t}</td>"
            f"{td}R_trs = {matrix_html(f.R_trs)}</td>"
            f"{td}R_trsᵀR_trs = {matrix_html(f.gram_trs, _BAD if bad else _GOOD)}"
            f"<br>{verdict}</td>"
            f"{td}scales ({fmt(f.scales[0], 3)}, {fmt(f.scales[1], 3)})</td></tr>"
            f"<tr>{td}polar<br>decomposition</td>{td}{t}</td>"
            f"{td}R = {matrix_html(f.R_polar)} ({deg:.1f}°)</td>"
            f"{td}RᵀR = I always</td>{td}S = {matrix_html(f.S_polar)}</td></tr>"
            "</table>"
        )


def trs_explorer(A: npt.ArrayLike | None = None, A0: npt.ArrayLike | None = None) -> TRSExplorer:
    """Lesson 4: decompose T, R, S, interpolate each part, compose -- animated.

    Returns a :class:`TRSExplorer`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    A : array_like, shape (3, 3), optional
        The end keyframe ``A1``. Default: a shear with a translation, where the
        column-norm read-off fails.
    A0 : array_like, shape (3, 3), optional
        The start keyframe (default the identity).

    Examples
    --------
    >>> app = trs_explorer()
    >>> bool(abs((app.model.R_trs.T @ app.model.R_trs)[0, 1]) > 0.5)   # a shear
    True
    >>> app.matrix.preset.value = "true TRS"
    >>> bool(abs((app.model.R_trs.T @ app.model.R_trs)[0, 1]) < 1e-12)
    True
    >>> app.matrix.preset.value = "rotation 90° + translation"
    >>> app.t.value = 0.5
    >>> round(app.model.det_lerp, 3), round(app.model.det_polar, 3)
    (0.5, 1.0)
    """
    return TRSExplorer(A, A0)
