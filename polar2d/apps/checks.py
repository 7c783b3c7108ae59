"""What an app declares for the checks that every app goes through.

The test suite runs the same checks on every app of :data:`polar2d.apps.APPS`, and
reads what each one needs from the app itself, the way pytest reads a plugin's hooks:

- :meth:`AppChecks.readouts` -- what its readout line and picture show
  (:mod:`polar2d.scene.shown`), read back and compared with the model's numbers;
- :meth:`AppChecks.moves` -- the moves of a student that change what its inputs show:
  each is failed at every maths call it makes, and the app must stay as it was;
- :meth:`AppChecks.extremes` -- its inputs driven through the ends of what they take
  (:class:`Step`), in a child process with a time and a memory limit;
- :meth:`AppChecks.layout_states` -- the states a student reaches, in which no text of
  the picture may be cut off or overlap another;
- :attr:`AppChecks.full_window` -- whether its picture fills a window (the slide, the
  deck) rather than a notebook column.

Every hook has a default read off the app's own inputs (the controls :meth:`App.on_change`
and :meth:`App.on_matrix` track) and its ``sweep``, so a new app is checked as soon as
its file exists; an app overrides a hook where it can say more (drags, presets, the
messages its extremes must give).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Union

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..entry import MAX_ENTRY
from .drag import MatrixDrag

if TYPE_CHECKING:
    from ..scene.core import Panel
    from ..scene.shown import Declared
    from .drag import PointDrag
    from .inputs import AffineInput, MatrixInput

    #: a matrix input of an app: typed 2x2 boxes, or the six of an affine map
    Boxes = Union[MatrixInput, AffineInput]

__all__ = ["AppChecks", "Step", "affine_of", "setting", "to_end"]
__all__ += ["BIG", "SMALL", "EXTREMES", "FINE_STRETCH"]

BIG = MAX_ENTRY  # the largest entry the matrix inputs take
SMALL = 1e-6
#: name -> 2x2 matrix at the ends of the inputs' range (all taken by every input)
EXTREMES: dict[str, list[list[float]]] = {
    "±1e6": [[BIG, -BIG], [BIG, BIG]],
    "-1e6 I": [[-BIG, 0.0], [0.0, -BIG]],
    "1e-6 I": [[SMALL, 0.0], [0.0, SMALL]],
    "mixed 1e6/1e-6": [[BIG, SMALL], [-SMALL, 0.1]],
}
#: just beyond the range: refused as too large to draw
TOO_LARGE = [[1.5 * BIG, 0.0], [0.0, 1.0]]
#: det 1, a fine stretch: not singular, and drawn 1000 wide and 0.001 high
FINE_STRETCH = [[1000.0, 0.0], [0.0, 0.001]]
#: what a matrix input says of :data:`TOO_LARGE`
TOO_LARGE_SAYS = "too large to draw"


@dataclass(frozen=True)
class Step:
    """One step of an app's extremes: what a student does, and what must show after it.

    ``notes`` are texts that the picture's notes of a reference drawn rescaled
    ("F, R(θ)F drawn ×1e6 to be seen") must hold; ``says`` texts that the message lines
    must hold (a refusal). ``()`` asks nothing; ``None``: there must be none at all (the
    value is taken as it is).
    """

    label: str
    do: Callable[[], object]
    notes: tuple[str, ...] | None = ()
    says: tuple[str, ...] | None = ()


def affine_of(M: npt.ArrayLike, t: npt.ArrayLike = (0.0, 0.0)) -> np.ndarray:
    """The affine matrix of the plane with linear part ``M``, moved by ``t``."""
    A = np.eye(3)
    A[:2, :2] = M
    A[:2, 2] = t
    return A


def setting(widget: W.Widget, value: object) -> Callable[[], None]:
    """A step's move: the ``value`` of ``widget`` set to ``value`` (what a student does)."""
    return functools.partial(setattr, widget, "value", value)


def to_end(slider: W.FloatSlider, end: str) -> Callable[[], None]:
    """A step's move: ``slider`` to its ``end`` (``"min"`` or ``"max"``), as it is then."""
    return lambda: setattr(slider, "value", getattr(slider, end))


def _options(menu: W.Dropdown) -> list[Any]:
    return [o[1] if isinstance(o, tuple) else o for o in menu.options]


class AppChecks:
    """The hooks (mixed into :class:`~polar2d.apps.base.App`, so ``self`` is the app)."""

    #: the picture fills a window (the lecture slide, the deck), not a notebook column
    full_window = False

    if TYPE_CHECKING:  # what the checks use of the app (polar2d.apps.base.App has them)
        model: Any  # the scene model each app declares (KnobScene ...)
        _inputs: list[tuple[Any, Callable[[], Any], Callable[[Any], object]]]
        sweep: tuple[str, float, float] | None
        t: W.FloatSlider
        drag: MatrixDrag | PointDrag

        def apply(self, **changes: Any) -> bool: ...
        def sweep_frames(self, frames: int = 41) -> list[tuple[str, dict[str, Any]]]: ...

    # -- what the app's inputs are
    def tracked(self, kind: str) -> list[W.Widget]:
        """The inputs of ``kind`` that set the state: ``"matrix"`` (typed boxes),
        ``"slider"``, ``"menu"`` or ``"box"`` (a checkbox), in the order they were wired."""
        test = {
            "matrix": lambda w: hasattr(w, "entries") and hasattr(w, "set_value"),
            "slider": lambda w: isinstance(w, W.FloatSlider),
            "menu": lambda w: isinstance(w, W.Dropdown),
            "box": lambda w: isinstance(w, W.Checkbox),
        }[kind]
        found: list[W.Widget] = []
        for w, _, _ in self._inputs:
            if test(w) and all(w is not f for f in found):
                found.append(w)
        return found

    # -- the hooks
    def readouts(self) -> list[Declared]:
        """What the readout line and the picture show, as records of
        :mod:`polar2d.scene.shown`: by default what the model's picture shows
        (``model.shown()``). An app with a readout line adds what it shows."""
        return self.model.shown()

    def moves(self) -> dict[str, Callable[[], object]]:
        """``{what: move}``: moves of a student that change what an input shows.

        By default: a new number typed in the first box of the first matrix input, and
        another entry of the first menu; with neither, the first slider moved.
        """
        out: dict[str, Callable[[], object]] = {}
        boxes, menus, sliders = (self.tracked(kind) for kind in ("matrix", "menu", "slider"))
        if boxes:
            out[f"{boxes[0].description} typed"] = functools.partial(_type_other, boxes[0])
        if menus:
            out[f"{menus[0].description or 'menu'} picked"] = functools.partial(
                _pick_other, menus[0]
            )
        if sliders and not out:
            out[f"{sliders[0].description or 'slider'} moved"] = functools.partial(
                _slide, sliders[0]
            )
        return out

    def extremes(self) -> Iterator[Step]:
        """The inputs through the ends of what they take (:class:`Step`).

        By default: each matrix input typed at :data:`EXTREMES` and just beyond them;
        each slider at its ends and its middle; each menu at each entry; each checkbox
        flipped and back; the ``sweep`` key at both ends.
        """
        for box in self.tracked("matrix"):
            for name, M in EXTREMES.items():
                yield from self.typed(name, box, M)
            yield from self.too_large(box)
        for slider in self.tracked("slider"):
            for end in ("min", "max"):
                yield Step(
                    f"{slider.description} at its {end}",
                    to_end(slider, end),
                    says=None,
                )
        for menu in self.tracked("menu"):
            for option in _options(menu):
                yield Step(f"{menu.description}: {option}", setting(menu, option), says=None)
        for box in self.tracked("box"):
            for on in (not box.value, box.value):
                yield Step(
                    f"{box.description} {'on' if on else 'off'}", setting(box, on), says=None
                )
        if self.sweep is not None:
            key, lo, hi = self.sweep
            for v in (lo, hi):
                yield Step(f"{key} = {v:g}", functools.partial(self.apply, **{key: v}), says=None)

    def layout_states(self) -> Iterator[str]:
        """The app moved, in place, through the states a student reaches; yields a
        label of each (the picture is then laid out as it is).

        By default: as built; each menu at each entry; each slider at its ends and its
        middle (the last one's value stays for the next); the sweep key across its range.
        """
        yield "as built"
        for menu in self.tracked("menu"):
            for option in _options(menu):
                menu.value = option
                yield f"{menu.description}: {option}"
        for slider in self.tracked("slider"):
            for v in (slider.min, 0.5 * (slider.min + slider.max), slider.max):
                slider.value = v
                yield f"{slider.description} = {v:g}"
        if self.sweep is not None:
            for _label, changes in self.sweep_frames(5):
                self.apply(**changes)
                yield _label

    # -- pieces for the hooks' overrides
    @staticmethod
    def typed(
        case: str,
        matrix_input: Boxes,
        M: npt.ArrayLike,
        notes: tuple[str, ...] | None = (),
        says: tuple[str, ...] | None = (),
        at: int = -1,
    ) -> Iterator[Step]:
        """Steps that type ``M`` into the boxes of ``matrix_input``, one box a step (what a
        student does); the step of box ``at`` (the last) asks for ``notes`` and ``says``."""
        M = np.asarray(M, dtype=float)
        if len(matrix_input.entries) == 6 and M.shape == (2, 2):
            M = affine_of(M)
        flat = M.ravel() if M.shape == (2, 2) else M[:2, :].ravel()
        boxes = list(zip(matrix_input._names, matrix_input.entries, flat, strict=True))
        at = at % len(boxes)
        for k, (name, box, x) in enumerate(boxes):
            last = k == at
            yield Step(
                f"{case}: {matrix_input.description}.{name} = {x:g}",
                setting(box, f"{x:g}"),
                notes=notes if last else (),
                says=says if last else (),
            )

    def too_large(self, matrix_input: Boxes) -> Iterator[Step]:
        """Typed just beyond the range: refused (at its first entry) as too large to draw."""
        return self.typed("too large", matrix_input, TOO_LARGE, says=(TOO_LARGE_SAYS,), at=0)

    def t_steps(self, case: str) -> Iterator[Step]:
        """t to 0.5, 1 and 0 (an app with a t slider)."""
        for t in (0.5, 1.0, 0.0):
            yield Step(f"{case}: t = {t}", setting(self.t, t))

    def drag_steps(
        self,
        case: str,
        panel: Callable[[], Panel | None],
        matrix: Callable[[], npt.ArrayLike],
        n: int = 4,
    ) -> Iterator[Step]:
        """``n`` drags of the first column's tip to the top right corner of ``panel()``.

        The axes fit the new matrix when the button is let go, so each drag reaches
        further, until the input refuses an entry beyond 1e6.
        """
        for k in range(n):

            def drag() -> None:
                p, drags = panel(), self.drag
                if p is None or not isinstance(drags, MatrixDrag):
                    raise AssertionError("no matrix to drag by its columns in this picture")
                M = np.asarray(matrix(), dtype=float)
                o = M[:2, 2] if M.shape == (3, 3) else np.zeros(2)
                x, y = p.to_pixels(o + M[:2, 0])
                drags.down(x, y)
                if drags.column != 0:
                    raise AssertionError("the drag did not find the tip")
                corner = (p.rect[0] + p.rect[2] - 2, p.rect[1] + 2)
                drags.move(*corner)
                drags.up(*corner)

            yield Step(f"{case}: drag {k + 1} to the corner", drag)

    def drag_series(
        self,
        preset: Callable[[], object],
        big: Callable[[], object],
        panel: Callable[[], Panel | None],
        matrix: Callable[[], npt.ArrayLike],
    ) -> Iterator[Step]:
        """Four drags from a preset (``preset()`` shows it), then four from 5e5 I (``big()``)."""
        yield Step("preset", preset)
        yield from self.drag_steps("preset", panel, matrix)
        yield Step("5e5", big)
        yield from self.drag_steps("5e5", panel, matrix)


def _type_other(box: Boxes) -> None:
    """A new number in the first box of a matrix input (Enter: what a student does)."""
    entry = box.entries[0]
    entry.value = "1.25" if entry.value != "1.25" else "1.5"


def _slide(slider: W.FloatSlider) -> None:
    """The slider to 37 % of its range (or, already there, to 63 %)."""
    lo, hi = slider.min, slider.max
    value = round(lo + 0.37 * (hi - lo), 3)
    slider.value = value if slider.value != value else round(lo + 0.63 * (hi - lo), 3)


def _pick_other(menu: W.Dropdown) -> None:
    """The last entry of ``menu`` other than the one shown (and other than "custom")."""
    others = [o for o in _options(menu) if o != menu.value and not str(o).startswith("custom")]
    menu.value = others[-1]
