"""The controls that several apps share, as methods every :class:`~polar2d.apps.base.App` has.

An app makes the ones it shows in ``_build``, wires them in ``_wire`` and lists their
keys in ``_keys``:

- the readout line (:meth:`AppPieces._make_readout`);
- the t controls: the slider, Play and the ghost-frames box
  (:meth:`~AppPieces._make_t_controls`, :meth:`~AppPieces._wire_t`,
  :meth:`~AppPieces._t_keys`, and the row that shows them, :meth:`~AppPieces._t_row`);
- the theta slider's wiring, keys and snap to ``theta*`` (:meth:`~AppPieces._wire_theta`,
  :meth:`~AppPieces._theta_keys`, :meth:`~AppPieces._snap_theta`);
- dragging a matrix by the tips of its column arrows (:meth:`~AppPieces._drag_input`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import Player, t_slider
from ..knob import knob_angle
from .drag import MatrixDrag, PointDrag

if TYPE_CHECKING:
    from ..paint.canvas import LiveCanvas
    from .inputs import MatrixInput

__all__ = ["AppPieces"]


class AppPieces:
    """The pieces: mixed into :class:`~polar2d.apps.base.App`, so ``self`` is the app."""

    if TYPE_CHECKING:  # what the pieces use of the app (polar2d.apps.base.App has them)
        model: Any  # the scene model each app declares (KnobScene ...)
        live: LiveCanvas
        theta: W.FloatSlider
        drag: MatrixDrag | PointDrag

        def apply(self, **changes: Any) -> bool: ...
        def on_change(
            self, widget: W.Widget, handler: Callable[[Any], object], names: str = "value"
        ) -> None: ...
        def quietly(self, widget: W.Widget, value: Any, name: str = "value") -> None: ...
        def guard(self, fn: Callable[..., Any]) -> Callable[..., Any]: ...
        def _say(self, text: str) -> None: ...
        def _keep_good(self) -> None: ...
        def snap_to_atan2(self) -> object: ...

    def _make_readout(self) -> W.HTML:
        """The readout line ``self.readout`` (class ``p2-readout``, announced when it changes)."""
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        return self.readout

    # -- t
    def _make_t_controls(
        self, t: float, width: str = "24em", repeat: bool = False, ghosts: bool = True
    ) -> None:
        """The t slider ``self.t``, its ``player`` (``play`` its widget), and ``ghosts``.

        ``ghosts`` is the ghost-frames checkbox (class ``p2-ghosts``); with
        ``ghosts=False`` there is none.
        """
        self.t = t_slider(t, width)
        self.player = Player(self.t, self._say, repeat=repeat)
        self.play = self.player.widget
        if ghosts:
            self.ghosts = self._make_box("ghost frames", "p2-ghosts")

    def _make_box(self, description: str, css_class: str, value: bool = False) -> W.Checkbox:
        """A checkbox that shows something in the picture (ghost frames, a hidden curve)."""
        box = W.Checkbox(
            value=bool(value), description=description, indent=False, layout=W.Layout(width="auto")
        )
        box.add_class(css_class)
        return box

    def _wire_t(self) -> None:
        """t and the ghosts checkbox (when there is one) set the model's t and ghosts."""
        self.on_change(self.t, lambda t: self.apply(t=t))
        if getattr(self, "ghosts", None) is not None:
            self.on_change(self.ghosts, lambda on: self.apply(ghosts=on))

    def _t_keys(self) -> dict[str, Callable[[], object]]:
        """The keys of the t controls: Space plays or pauses, Left/Right step t by 0.05."""
        return {
            "Space": self.player.toggle,
            "ArrowLeft": lambda: self.step(-0.05),
            "ArrowRight": lambda: self.step(0.05),
        }

    def _t_row(self, *extras: W.Widget, gap: str = "8px", **layout: str) -> W.HBox:
        """Play, the t slider and ``extras``, in one row (``layout``: more of its Layout)."""
        return W.HBox(
            [self.play, self.t, *extras],
            layout=W.Layout(align_items="center", grid_gap=gap, **layout),
        )

    def step(self, dt: float) -> None:
        """Move t by ``dt``, staying in [0, 1] (apps with a t slider)."""
        self.t.value = float(np.clip(round(self.t.value + dt, 6), 0.0, 1.0))

    # -- theta
    def _wire_theta(self) -> None:
        """The theta slider (degrees) sets the model's theta (radians)."""
        self.on_change(self.theta, lambda d: self.apply(theta=np.radians(d)))

    def _theta_keys(self) -> dict[str, Callable[[], object]]:
        """The keys of the theta controls: Up/Down turn theta by 5 degrees, S snaps it."""
        return {
            "ArrowUp": lambda: self.turn(5.0),
            "ArrowDown": lambda: self.turn(-5.0),
            "s": self.snap_to_atan2,
        }

    def turn(self, degrees: float) -> None:
        """Turn theta by ``degrees``, wrapping round at +-180 (apps with a theta slider)."""
        value = self.theta.value + degrees
        self.theta.value = (value + 180.0) % 360.0 - 180.0 if abs(value) > 180 else value

    def _snap_theta(self, M: npt.ArrayLike, **changes: Any) -> bool:
        """Theta to ``theta* = atan2(m21 - m12, m11 + m22)`` of ``M``, with ``changes``."""
        star = float(np.degrees(knob_angle(M)))
        self.quietly(self.theta, star)  # the steady slider keeps it exact
        return self.apply(theta=np.radians(star), **changes)

    # -- dragging
    def _drag_input(self, panel: str, matrix_input: MatrixInput) -> None:
        """Dragging the column tips in the model's panel ``panel`` (a name) sets the input.

        The scene's axes hold still during a drag (see :class:`MatrixDrag`).
        """
        self.drag = MatrixDrag(
            self.live,
            self.model.handle_at,
            lambda: getattr(self.model, panel),
            lambda: matrix_input.value,
            self.guard(matrix_input.set_value),
            scenes=[self.model],
            released=self._keep_good,
        )
