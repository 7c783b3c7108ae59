"""The skinning explorer: one elbow, three blends -- linear, polar and dual.

A two-bone arm (a strip of vertices whose weights fall off across the elbow over a
width the student sets) is bent by phi and skinned three ways side by side; beside
them, the elbow's area and the centreline's length against phi. Controls: phi (0 to
180 degrees) with Play, the falloff width, poses to jump to (folded at 180 degrees
among them), where the polar blend blends its angles about (the shoulder or the
elbow), the curves shown or hidden, and the hand of the arm, dragged in any panel.
Keys while the pointer is over the app: Space plays or pauses, Left/Right bend by
5 degrees, F folds the arm to 180 degrees, O moves the polar blend's origin, C shows
or hides the curves, R resets. Read it with ``polar2d.apps.skin??``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import replace
from typing import Any

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import Player, ink, steady_slider
from ..scene.common import fmt
from ..scene.shown import READOUT, Declared, Shown
from ..scene.skin import BLENDS, ORIGINS, WIDTH_RANGE, SkinScene, SkinState
from ..style import NOTEBOOK
from .base import App
from .checks import Step, setting
from .drag import PointDrag

__all__ = ["SkinExplorer", "skin_explorer", "POSES"]

#: name -> (phi in degrees, falloff width): the poses of the menu
POSES = {
    "straight": (0.0, 0.8),
    "right angle (90°)": (90.0, 0.8),
    "folded (180°)": (180.0, 0.8),
    "folded, hard weights": (180.0, 0.0),
    "folded, wide falloff": (180.0, 2.0),
}
_CUSTOM = "custom"


def _menu(options: list[str], value: str, description: str, css: str, width: str) -> W.Dropdown:
    """A Dropdown of class ``css`` with its label whole."""
    menu = W.Dropdown(
        options=options,
        value=value,
        description=description,
        style={"description_width": "initial"},
        layout=W.Layout(width=width),
    )
    menu.add_class(css)
    return menu


class SkinExplorer(App):
    """The arm skinned by the three blends (see :func:`skin_explorer`).

    Attributes
    ----------
    phi : ipywidgets.FloatSlider
        The bend in degrees, 0 to 180 (class ``p2-phi``); ``player`` sweeps it, ``play``
        is its Play (class ``p2-play``).
    width : ipywidgets.FloatSlider
        The falloff width of the weights across the elbow, 0 to 2 (class ``p2-width``).
    pose : ipywidgets.Dropdown
        Poses to jump to (class ``p2-pose``): "custom" when the sliders match none.
    origin : ipywidgets.Dropdown
        Where the polar blend blends its angles about (class ``p2-origin``).
    curves : ipywidgets.Checkbox
        Show the curves against phi (class ``p2-curves``).
    readout : ipywidgets.HTML
        For each blend: det at the elbow (class ``p2-det-linear`` ...), the elbow's
        area, the centreline's length and how far the elbow's vertex moved.
    model : polar2d.scene.skin.SkinScene
        Painted live on ``live.widget`` (class ``p2-skin-figure``).
    """

    model: SkinScene
    drag: PointDrag
    name = "skin"
    title = "Skinning explorer"
    lessons = (8,)
    sweep = ("phi", 0.0, np.pi)
    sweep_what = "φ from 0° to 180°"

    def _build(
        self, phi: float = 90.0, width: float = 0.8, origin: str = "shoulder", curves: bool = True
    ) -> None:
        # phi keeps the value the kernel sets (Play, keys, the drag), as theta does
        self.phi = steady_slider(phi, 0.0, 180.0, 0.5, "φ (degrees)", ".1f", "p2-phi", "24em")
        self.player = Player(self.phi, self._say, steps=90, span=(0.0, 180.0))
        self.play = self.player.widget
        lo, hi = WIDTH_RANGE
        self.width = steady_slider(width, lo, hi, 0.05, "falloff width", ".2f", "p2-width", "20em")
        self.pose = _menu([_CUSTOM, *POSES], _CUSTOM, "pose", "p2-pose", "17em")
        self.origin = _menu(list(ORIGINS), origin, "polar blend about the", "p2-origin", "20.5em")
        self.curves = W.Checkbox(
            value=bool(curves), description="curves", indent=False, layout=W.Layout(width="auto")
        )
        self.curves.add_class("p2-curves")
        self._make_readout()
        self.model = SkinScene(
            NOTEBOOK, phi=np.radians(float(phi)), width=width, origin=origin, curves=curves
        )

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        return {
            "Space": self.player.toggle,
            "ArrowLeft": lambda: self.bend(-5.0),
            "ArrowRight": lambda: self.bend(5.0),
            "f": lambda: self.go_to_pose("folded (180°)"),
            "o": self.toggle_origin,
            "c": lambda: setattr(self.curves, "value", not self.curves.value),
            "r": self.reset,
        }, (
            "keys (pointer over the app): Space play/pause · ←/→ φ ∓5° · F fold · O origin · "
            "C curves · R reset · drag the hand"
        )

    def _wire(self) -> None:
        self.on_change(self.phi, lambda d: self.apply(phi=np.radians(d)))
        self.on_change(self.width, lambda w: self.apply(width=w))
        self.on_change(self.pose, self.go_to_pose)
        self.on_change(self.origin, lambda o: self.apply(origin=o))
        self.on_change(self.curves, lambda on: self.apply(curves=on))
        self.drag = PointDrag(self.live, self.model.hand_at, self.guard(self._dragged))
        for key in ("phi", "width", "origin"):  # no input makes a bad one: apply refuses it
            self.refuse(key, _state_refusal(key))

    def _layout(self) -> list[W.Widget]:
        row = dict(align_items="center", grid_gap="12px", flex_flow="row wrap")
        return [
            W.HBox([self.play, self.phi, self.width], layout=W.Layout(**row)),
            W.HBox([self.pose, self.origin, self.curves], layout=W.Layout(**row)),
            self.readout,
            self.message,
            self.picture,
            self.hotkey_widget,
        ]

    def sweep_label(self, value: float) -> str:
        return f"φ = {np.degrees(value):.1f}°"

    def sweep_frames(self, frames: int = 41) -> list[tuple[str, dict[str, Any]]]:
        """The page's frames over φ, with the curves and the numbers shown: a page has
        no box to tick, so nothing on it waits for a question."""
        return [(label, {**changes, "curves": True, "numbers": True})
                for label, changes in super().sweep_frames(frames)]  # fmt: skip

    # -- actions
    def bend(self, degrees: float) -> None:
        """Bend the elbow by ``degrees``, within 0 to 180."""
        self.phi.value = float(np.clip(round(self.phi.value + degrees, 6), 0.0, 180.0))

    def go_to_pose(self, name: str) -> bool:
        """Jump to the pose ``name`` of :data:`POSES` ("custom" keeps the sliders)."""
        if name == _CUSTOM:
            return True
        if self.play.playing:
            self.play.playing = False
        deg, width = POSES[name]
        self.quietly(self.phi, deg)
        self.quietly(self.width, width)
        return self.apply(phi=np.radians(deg), width=width)

    def toggle_origin(self) -> None:
        """Blend the polar blend's angles about the other point (shoulder or elbow)."""
        names = list(ORIGINS)
        self.origin.value = names[(names.index(self.origin.value) + 1) % len(names)]

    def _dragged(self, point: npt.ArrayLike) -> None:
        """The hand dragged to ``point``: the bend that points the forearm there."""
        deg = round(float(np.degrees(self.model.phi_towards(point))), 1)
        if deg != self.phi.value:
            self.phi.value = deg

    # -- text
    def _refresh(self) -> None:
        s, n = self.model.s, self.model.n
        match = [k for k, (d, w) in POSES.items()
                 if np.isclose(np.radians(d), s.phi) and np.isclose(w, s.width)]  # fmt: skip
        self.quietly(self.pose, match[0] if match else _CUSTOM)
        rows = []
        for name, (color, _) in BLENDS.items():
            rows.append(
                f"<span {ink(color)}><b>{name}</b></span>: elbow det = "
                f"<b class='p2-det-{name}'>{fmt(n.det_elbow[name], 3)}</b>, "
                f"elbow area = {fmt(n.area[name], 3)}, length = {fmt(n.length[name], 3)}, "
                f"elbow moved {fmt(n.moved[name], 2)}"
            )
        collapsed = (
            " &nbsp; <b class='p2-collapsed'>the linear blend collapsed the elbow to a point</b>"
        )
        self.readout.value = (
            "<div style='line-height:1.6'>"
            f"φ = {np.degrees(s.phi):.1f}°, falloff width {s.width:.2f}, polar blend "
            f"about the {s.origin}{collapsed if n.collapsed else ''}<br>"
            + " &nbsp;|&nbsp; ".join(rows)
            + "</div>"
        )

    def summary(self) -> str:
        return f"φ = {np.degrees(self.model.s.phi):.1f}°"

    # -- what the checks of every app read (polar2d.apps.checks)
    def readouts(self) -> list[Declared]:
        s, n = self.model.s, self.model.n
        out = [Shown(READOUT, "φ = NUM°, falloff width NUM", [np.degrees(s.phi), s.width])]
        for name in BLENDS:
            numbers = [n.det_elbow[name], n.area[name], n.length[name], n.moved[name]]
            said = f"{name} : elbow det = NUM , elbow area = NUM, length = NUM, elbow moved NUM"
            out.append(Shown(READOUT, said, numbers))
        return out + self.model.shown()

    def extremes(self) -> Iterator[Step]:
        # sliders within their ranges, menus: no refusal; no fixed-size reference: no note
        return (replace(step, notes=None, says=None) for step in self._extreme_steps())

    def _extreme_steps(self) -> Iterator[Step]:
        for pose in self.pose.options[1:]:
            yield Step(pose, setting(self.pose, pose))
        for width in (self.width.min, self.width.max):
            for deg in (self.phi.min, self.phi.max, 179.5):

                def bend(w: float = width, d: float = deg) -> None:
                    self.width.value, self.phi.value = w, d

                yield Step(f"width {width:g}, phi {deg:g}", bend)
        yield Step("origin: elbow", lambda: setattr(self.origin, "value", "elbow"))
        yield Step("curves off", lambda: setattr(self.curves, "value", False))
        for corner in ("top left", "bottom right", "far away"):

            def drag(corner: str = corner) -> None:
                p = self.model.panels["dual"]
                x, y = p.to_pixels(self.model.n.hand)
                self.drag.down(x, y)
                if not self.drag.active:
                    raise AssertionError("the drag did not find the hand")
                x0, y0, w, h = p.rect
                to = {"top left": (x0 + 2, y0 + 2), "bottom right": (x0 + w - 2, y0 + h - 2),
                      "far away": (1e6, -1e6)}[corner]  # fmt: skip
                self.drag.move(*to)
                self.drag.up(*to)

            yield Step(f"drag the hand: {corner}", drag)

    def layout_states(self) -> Iterator[str]:
        yield "as built"
        for origin in ("shoulder", "elbow"):
            self.origin.value = origin
            for pose in self.pose.options[1:]:
                self.pose.value = pose
                yield f"{pose}, polar about the {origin}"
        for deg in (0.0, 45.0, 135.0, 179.0):
            self.phi.value = deg
            self.curves.value = deg != 45.0
            yield f"phi = {deg}"

    def _describe(self) -> str:
        s, n = self.model.s, self.model.n
        head = (
            f"φ = {np.degrees(s.phi):.1f}°, falloff width {s.width:.2f}, polar blend about "
            f"the {s.origin}; the arm skinned by the {', '.join(BLENDS)} blends."
        )
        if not s.numbers:
            return head + " Their numbers are hidden (?)."
        rows = "; ".join(
            f"{name}: elbow det {fmt(n.det_elbow[name], 3)}, elbow area "
            f"{fmt(n.area[name], 3)}, length {fmt(n.length[name], 3)}, elbow moved "
            f"{fmt(n.moved[name], 2)}"
            for name in BLENDS
        )
        collapsed = " The linear blend collapsed the elbow to a point." if n.collapsed else ""
        curves = "" if s.curves else " The curves against φ are hidden."
        return f"{head} {rows}.{collapsed}{curves}"


def _state_refusal(key: str) -> Callable[[Any], str | None]:
    """``check(value)`` for :meth:`App.refuse`: what the scene's state refuses of
    ``key`` (:meth:`SkinState.checked`, the one rule), as one line."""

    def check(value: Any) -> str | None:
        try:
            SkinState(**{key: value}).checked()
        except (TypeError, ValueError) as err:
            return f"{err}. The explorer keeps its last good pose."
        return None

    return check


def skin_explorer(
    phi: float = 90.0, width: float = 0.8, origin: str = "shoulder", curves: bool = True
) -> SkinExplorer:
    """The skinning explorer: bend a two-bone arm and compare three blends.

    Returns a :class:`SkinExplorer`, an ``ipywidgets.VBox``: display it last in a cell.

    Parameters
    ----------
    phi : float
        The bend in degrees, 0 (straight) to 180 (folded).
    width : float
        How wide the weights fall off across the elbow, 0 (a hard step) to 2.
    origin : {"shoulder", "elbow"}
        Where the polar blend blends its angles about.
    curves : bool
        Show the curves against phi (False hides them until the box is ticked).

    Examples
    --------
    >>> app = skin_explorer(phi=120)
    >>> round(app.model.n.det_elbow["linear"], 3)            # cos^2(60 degrees)
    0.25
    >>> app.pose.value = "folded (180°)"
    >>> app.model.n.collapsed, round(app.model.n.moved["polar"], 3)
    (True, 1.0)
    """
    return SkinExplorer(phi, width, origin, curves)
