"""Lesson 7's 3D view: the naive blend beside the polar one, on a block letter F.

The live path is one way, as in the 2D apps: a t step → the two matrices
(:func:`polar2d.lerp`, :func:`polar2d.interp_polar3`) → the scene's live items, the
F's faces projected, culled, sorted and shaded (:mod:`polar2d.scene.solid`) → the
browser paints them (:class:`polar2d.paint.canvas.LiveCanvas`: a slider step is a
handful of vertex arrays, no image). The view can be orbited: drag on the picture, or
J/L (turn) and I/K (tip) while the pointer is over the app; the view angle is part of
the model's state, so R (reset) turns it back. What stands still -- the titles -- is
painted once by matplotlib as the picture behind. :meth:`Interp3DView.savefig` paints
the same scene with matplotlib (:func:`polar2d.paint.mpl.savefig`), so a file and the
live view agree.

Read the source with ``polar2d.view3d.Interp3DView??`` in a notebook.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import replace
from typing import TYPE_CHECKING

import ipywidgets as W
import numpy.typing as npt

from ..controls import ink
from ..entry import matrix_message
from ..scene.shown import READOUT, Declared, Shown
from ..scene.solid import PRESETS_3D, Interp3DScene
from ..style import ROLE
from .base import App
from .checks import Step, setting

if TYPE_CHECKING:
    from ..paint.canvas import LiveCanvas

__all__ = ["PRESETS_3D", "Interp3DView", "interp3d_view", "Orbit"]

#: degrees of view angle per key press (J/L, I/K) and per picture pixel dragged
KEY_STEP, DRAG_STEP = 10.0, 0.2


class Interp3DView(App):
    """The 3D view of lesson 7 (see :func:`interp3d_view`).

    Attributes
    ----------
    t : ipywidgets.FloatSlider
        0 to 1 (class ``p2-t``).
    player : controls.Player
        Its ``widget`` (also ``play``) runs t from 0 to 1 with a hold at each end
        (class ``p2-play``).
    preset : ipywidgets.Dropdown
        The key frame pairs of :data:`PRESETS_3D` (class ``p2-preset``).
    model : scene.solid.Interp3DScene
        What the view shows; ``model.scene`` is the scene both painters read.
    live : paint.canvas.LiveCanvas
        Its ``widget`` is the canvas, 1600 x 700 pixels shown at the page width
        (classes ``p2-canvas`` and ``p2-view3d-canvas``).
    readout : ipywidgets.HTML
        Both determinants at t (class ``p2-readout``; the numbers in spans of class
        ``p2-det-lerp`` and ``p2-det-polar``).
    """

    model: Interp3DScene
    name = "view3d"
    title = "3D view"
    factory = "interp3d_view"
    css_class = "p2-view3d"
    canvas_class = "p2-view3d-canvas"
    lessons = (7,)

    def _build(self, preset: str = "120° about a tilted axis", t: float = 0.0) -> None:
        if preset not in PRESETS_3D:
            raise ValueError(f"preset must be one of {list(PRESETS_3D)}, got {preset!r}")
        M0, M1, axis = PRESETS_3D[preset]
        self.model = Interp3DScene(M0, M1, t, axis=axis)
        self._make_t_controls(t, "24em", ghosts=False)
        self.preset = W.Dropdown(
            options=list(PRESETS_3D),
            value=preset,
            description="key frames",
            layout=W.Layout(width="auto"),
        )
        self.preset.add_class("p2-preset")
        self._make_readout()

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        keys = {
            **self._t_keys(),
            "j": lambda: self.orbit_by(-KEY_STEP, 0.0),
            "l": lambda: self.orbit_by(KEY_STEP, 0.0),
            "i": lambda: self.orbit_by(0.0, KEY_STEP),
            "k": lambda: self.orbit_by(0.0, -KEY_STEP),
            "r": self.reset,
        }
        return keys, (
            "keys (pointer over the app): Space play/pause · ←/→ t ∓0.05 · "
            "J/L turn, I/K tip the view (or drag it) · R reset"
        )

    def _wire(self) -> None:
        self._wire_t()
        self.on_change(self.preset, self._on_preset)
        for key in ("M0", "M1"):  # the menu gives none of these: apply refuses them
            self.refuse(key, _key_frame_refusal(key))
        self.orbit = Orbit(self.live, self.view_angle, self.guard(self.orbit_to))

    # -- the view angle
    def view_angle(self) -> tuple[float, float]:
        """``(azimuth, elevation)`` in degrees."""
        s = self.model.frame.state
        return s.azimuth, s.elevation

    def orbit_to(self, azimuth: float, elevation: float) -> bool:
        """Look from this view angle (degrees); the model keeps it in range."""
        return self.apply(azimuth=azimuth, elevation=elevation)

    def orbit_by(self, d_azimuth: float, d_elevation: float) -> bool:
        """Turn the view by these angles (degrees): what J/L and I/K do."""
        az, el = self.view_angle()
        return self.orbit_to(az + d_azimuth, el + d_elevation)

    def _layout(self) -> list[W.Widget]:
        return [
            self._t_row(self.preset, flex_flow="row wrap"),
            self.readout,
            self.message,
            self.picture,
            self.hotkey_widget,
        ]

    # -- what the checks of every app read (polar2d.apps.checks)
    def readouts(self) -> list[Declared]:
        s, n = self.model.frame.state, self.model.frame.numbers
        said = "at t = NUM: naive det = NUM , polar det = NUM"
        return [Shown(READOUT, said, [s.t, n.det_lerp, n.det_polar]), *self.model.shown()]

    def extremes(self) -> Iterator[Step]:
        for preset in self.preset.options:  # menus, and t in its range: nothing refused
            yield Step(preset, setting(self.preset, preset), None, None)
            for step in self.t_steps(preset):
                yield replace(step, notes=None, says=None)

    def layout_states(self) -> Iterator[str]:
        yield "as built"
        for preset in PRESETS_3D:
            self.preset.value = preset
            for t in (0.0, 0.5, 1.0):
                self.t.value = t
                yield f"{preset}, t = {t}"
        for az, el in ((90.0, 0.0), (180.0, 60.0), (-120.0, -85.0)):
            self.orbit_to(az, el)
            yield f"view {az}, {el}"

    def _on_preset(self, name: str) -> None:
        M0, M1, axis = PRESETS_3D[name]
        self.apply(M0=M0, M1=M1, axis=axis)

    def _describe(self) -> str:
        s, m = self.model.frame.state, self.model.frame.numbers
        return (
            f"key frames {self.preset.value}, t = {s.t:.2f}, seen from azimuth "
            f"{s.azimuth:.0f}°, elevation {s.elevation:.0f}°: naive det = "
            f"{m.det_lerp + 0.0:.3f}, polar det = {m.det_polar + 0.0:.3f}."
        )

    def _refresh(self) -> None:
        s, m = self.model.frame.state, self.model.frame.numbers
        self.readout.value = (
            f"at t = {s.t:.2f}: "
            f"<span {ink(ROLE['lerp'])}>naive det = "
            f"<b class='p2-det-lerp'>{m.det_lerp + 0.0:.3f}</b></span>, "
            f"<span {ink(ROLE['polar'])}>polar det = "
            f"<b class='p2-det-polar'>{m.det_polar + 0.0:.3f}</b></span>"
        )


def _key_frame_refusal(name: str) -> Callable[[npt.ArrayLike], str | None]:
    """``check(M)`` for :meth:`App.refuse`: a key frame is a 3x3 map of space with
    entries up to 1e6, as the matrix inputs of the 2D apps take."""

    def check(M: npt.ArrayLike) -> str | None:
        msg = matrix_message(M, name, [(3, 3)], affine=False)
        return None if msg is None else f"{msg} The view keeps its last good key frames."

    return check


class Orbit:
    """Drag on a live canvas to turn the view: right turns the front right, down tips it.

    ``get()`` gives the view angle at mouse-down and ``set(azimuth, elevation)``
    takes the new one; each picture pixel dragged is :data:`DRAG_STEP` degrees.
    """

    def __init__(
        self,
        live: LiveCanvas,
        get: Callable[[], tuple[float, float]],
        set: Callable[[float, float], object],
        step: float = DRAG_STEP,
    ) -> None:
        self.get, self.set, self.step = get, set, float(step)
        self.start: tuple[float, float, float, float] | None = None
        live.on_mouse(down=self.down, move=self.move, up=self.up)

    def down(self, x: float, y: float) -> None:
        self.start = (float(x), float(y), *self.get())

    def move(self, x: float, y: float) -> None:
        if self.start is None:
            return
        x0, y0, az, el = self.start
        self.set(az + self.step * (x - x0), el + self.step * (y - y0))

    def up(self, x: float | None = None, y: float | None = None) -> None:
        if self.start is not None and x is not None and y is not None:
            self.move(x, y)
        self.start = None


def interp3d_view(preset: str = "120° about a tilted axis", t: float = 0.0) -> Interp3DView:
    """The lesson 7 view: naive lerp beside polar interpolation of a 3D block F.

    A t slider and Play, and a menu of key frame pairs. Each panel shows its
    determinant (the volume scale): the naive blend shrinks, the polar one keeps 1
    between two rotations. Drag the picture (or press J/L, I/K) to orbit the view.

    Examples
    --------
    >>> view = interp3d_view()
    >>> view.t.value = 0.5
    >>> round(float(view.readout.value.split("p2-det-polar'>")[1][:5]), 3)
    1.0
    >>> view.hotkey_widget.press("l")  # turn the view by 10 degrees
    >>> view.view_angle()
    (-18.0, 18.0)
    """
    return Interp3DView(preset=preset, t=t)
