"""What every app is: one construction path, one way to change, three ways to display.

An app is an ``ipywidgets.VBox`` of class ``p2-app``. :class:`App` builds it in one
fixed order (a template method); a subclass fills in the hooks:

1. :meth:`App._build` -- make the controls and ``self.model``, the scene model
   (:mod:`polar2d.scene`): it holds what the picture shows and the numbers behind it;
2. :meth:`App._keys` -- the hotkeys and their one-line legend;
3. :meth:`App._wire` -- connect the controls with :meth:`App.on_change` and
   :meth:`App.on_matrix`, which call :meth:`App.apply`;
4. :meth:`App._layout` -- the children, with ``self.picture`` (the canvas in its box)
   and ``self.hotkey_widget``;
5. :meth:`App._refresh` -- the readouts, read from ``self.model``.

:meth:`App.apply` is the one way the state changes: the model updates (all or
nothing: it builds its whole next frame, then shows it), the readouts follow, the
canvas paints. When anything fails on the way, the app shows its last good frame again
(model, readouts and every input) and the message line says so: the picture, the
numbers and the inputs always describe one state.

Every app shows itself three ways from its one scene: live on the canvas; as a PNG in
its display bundle, beside a one-line ``text/plain`` (GitHub, nbconvert, a book, a
screen reader: :meth:`App._repr_mimebundle_`); and as a self-contained HTML page over
its own sweep (:meth:`App.save_html`). One description says what the picture shows in
its state (:meth:`App.describe`: the matrices, the numbers, the verdict, read from the
model as the readouts are): it is the PNG's ``alt`` (in the bundle's metadata and in
the PNG itself), the ``text/plain``, the canvas's accessible name and each frame's
``alt`` on the HTML page.

The controls that several apps share (the t row, the theta keys, dragging a matrix)
are methods of every app too, from :mod:`polar2d.apps.pieces`.

Each subclass with a ``name`` is registered in :data:`APPS` when its module is
imported (:mod:`polar2d.apps` imports them all).
"""

from __future__ import annotations

import io
import os
import sys
from collections.abc import Callable
from typing import IO, TYPE_CHECKING, Any

import ipywidgets as W
import numpy as np
from numpy.typing import ArrayLike

from ..controls import APP_CSS, PICTURE_MIN_WIDTH, AccessibleNames, message_line, say
from ..figures import described_picture, png_text
from ..hotkeys import Hotkeys
from ..paint import mpl
from ..paint.canvas import LiveCanvas
from ..scene.common import fmt
from .checks import AppChecks
from .drag import MatrixDrag
from .inputs import matrix_refusal
from .pieces import AppPieces

if TYPE_CHECKING:
    from pathlib import Path

    from .inputs import MatrixInput

__all__ = ["APPS", "App", "MatrixDrag", "PICTURE_MIN_WIDTH", "matrix_words"]

#: name -> App subclass, in the order the modules register them
APPS: dict[str, type[App]] = {}

#: what going back puts back: the model's frame and the value of every input
Snapshot = tuple[Any, list[Any]]


class App(AppPieces, AppChecks, W.VBox):
    """Base of the apps: the construction order, the state, the displays.

    Class attributes a registered app sets
    --------------------------------------
    name : str
        Its key in :data:`APPS` (``"knob"``).
    title : str
        What it is called in text (``"Knob explorer"``).
    factory : str
        The name of its factory function in its module (default ``NAME_explorer``).
    css_class, canvas_class : str
        Classes of the app and of its canvas, which tests and styles find (default
        ``p2-NAME-explorer`` and ``p2-NAME-figure``).
    lessons : tuple of int
        The lessons whose main app it is: the first app each shows, and the one the
        course site makes the lesson's player of (default none).
    sweep : (key, start, stop) or None
        What its HTML page sweeps: a state key of the model and its range
        (:meth:`sweep_frames`); ``sweep_what`` says it in words.
    press : (selector, keys)
        Where a person presses keys to move the app along its sweep: a CSS selector
        inside the app and the two keys that step it forth and back, or ``None`` for a
        box to fill and Enter. The benchmarks and the browser tests press it. By
        default the slider of class ``p2-KEY`` for a ``sweep`` of state ``KEY``, or
        the first matrix entry box for an app with nothing to sweep.

    Attributes
    ----------
    model
        The scene model: ``model.scene`` is what both painters paint, and
        ``model.state()`` what :meth:`apply` changes.
    live : polar2d.paint.canvas.LiveCanvas
        ``live.widget`` is ``self.canvas``.
    picture : ipywidgets.Box
        The canvas in a box (class ``p2-picture``) that a layout shows: the canvas is
        as wide as the column and keeps its aspect, also in a narrow one (200 % zoom).
    message : ipywidgets.HTML
        The message line (class ``p2-message``).
    hotkey_widget : polar2d.hotkeys.Hotkeys
        The hotkeys, their legend, and the canvas's accessible name.
    accessible_names : polar2d.controls.AccessibleNames
        Names what ipywidgets leaves unnamed (entry boxes, slider handles, Play's
        buttons, the menus of :meth:`_names`).
    """

    model: Any  # the scene model: each app declares its own (KnobScene ...)
    name = ""
    title = "App"
    factory = ""
    css_class = ""
    canvas_class = "p2-canvas"
    lessons: tuple[int, ...] = ()
    sweep: tuple[str, float, float] | None = ("t", 0.0, 1.0)
    sweep_what = "t from 0 to 1"
    key_scope = "app"
    # read off the sweep: the slider of class p2-KEY, or a typed entry
    press: tuple[str, tuple[str, str] | None] | None = None

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        name = cls.__dict__.get("name")
        if name:  # what an app does not say is read off its name
            for attr, default in (
                ("factory", f"{name}_explorer"),
                ("css_class", f"p2-{name}-explorer"),
                ("canvas_class", f"p2-{name}-figure"),
            ):
                if attr not in cls.__dict__:
                    setattr(cls, attr, default)
            if cls.press is None:
                cls.press = (
                    (f".p2-{cls.sweep[0]} .noUi-handle", ("ArrowRight", "ArrowLeft"))
                    if cls.sweep is not None
                    else (".p2-matrix-entry input", None)
                )
            APPS[name] = cls

    @classmethod
    def factory_function(cls) -> Callable[..., App]:
        """The module-level function that makes this app (``knob_explorer``)."""
        return getattr(sys.modules[cls.__module__], cls.factory)

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__()
        self.add_class("p2-app")
        if self.css_class:
            self.add_class(self.css_class)
        self.message = message_line()
        # (widget, read, write) of every control that sets the state
        self._inputs: list[tuple[Any, Callable[[], Any], Callable[[Any], object]]] = []
        self._quiet = 0  # > 0 while the app itself writes its inputs
        self._failed = False  # the message line holds a failure of the app's own
        # state key -> what the input of that key refuses (refuse)
        self._refusals: dict[str, Callable[[Any], str | None]] = {}
        self._build(*args, **kwargs)
        self.live = LiveCanvas(self.model.scene, css_class=self.canvas_class)
        self.canvas = self.live.widget
        # the canvas in a box of its own, which scrolls when the canvas is wider
        self.picture = W.Box([self.canvas])
        self.picture.add_class("p2-picture")
        keymap, legend = self._keys()
        self.hotkey_widget = Hotkeys(
            {k: self.guard(f) for k, f in keymap.items()},
            legend=legend,
            scope=self.key_scope,
            report=self._say,
        )
        self._wire()
        self._refuse_bad_matrices()
        # invisible helpers: the page's theme reaches the canvas; every control is named
        self.accessible_names = AccessibleNames(names=[list(n) for n in self._names()])
        self.children = [
            W.HTML(self._css()),
            *self._layout(),
            self.live.theme,
            self.accessible_names,
        ]
        self._refresh()
        self._good = self._start = self._snapshot()
        self.repaint()

    # -- hooks
    def _build(self, *args: Any, **kwargs: Any) -> None:  # pragma: no cover - every app's own
        raise NotImplementedError

    def _keys(self) -> tuple[dict[str, Callable[[], object]], str]:
        """``({key: action}, legend)``; the base gives R for reset."""
        return {"r": self.reset}, "keys (pointer over the app): R reset"

    def _wire(self) -> None:
        """Connect the controls (:meth:`on_change`, :meth:`on_matrix`)."""

    def _layout(self) -> list[W.Widget]:  # pragma: no cover - every app has its own
        raise NotImplementedError

    def _names(self) -> list[tuple[str, str]]:
        """``[(CSS selector, name), ...]``: what a screen reader calls the controls that
        have no label of their own (a menu with no description); see
        :class:`~polar2d.controls.AccessibleNames`, which names the rest."""
        return []

    def _refresh(self) -> None:
        """Write the readouts from ``self.model`` (no maths here: read the model)."""

    def summary(self) -> str:
        """The state in a few words (``"θ = 0°"``): by default the value of the
        ``sweep`` key, as the HTML page labels it (:meth:`sweep_label`)."""
        if self.sweep is None:
            return ""
        return self.sweep_label(self.state()[self.sweep[0]])

    def _describe(self) -> str:
        """What the picture shows in this state, in words: the sentences after the
        title in :meth:`describe`. Read from ``self.model`` as :meth:`_refresh` reads
        the readouts (no maths here); what the picture hides stays hidden."""
        return self.summary()

    def reset(self) -> None:
        """Back to the state the app started with, playing stopped."""
        if getattr(self, "play", None) is not None:
            self.play.playing = False
        self._restore(self._start)

    def _css(self) -> str:
        return APP_CSS

    # -- the one way the state changes
    def apply(self, **changes: Any) -> bool:
        """Change the state: the model computes, the readouts follow, the canvas paints.

        What the app's inputs refuse (a matrix too large to draw, a singular end ...),
        ``apply`` refuses too, with the input's own message (:meth:`refuse`), and
        nothing changes. The model's update is all or nothing (it builds its whole next
        frame before it shows it: :mod:`polar2d.scene.model`). When the update or the
        readouts fail, the app shows its last good frame again -- model, readouts and
        inputs; no maths is done on the way back -- and the message line says what went
        wrong. Returns True on success.
        """
        refused = self._refused(changes)
        if refused:
            self._failed = True
            self._say(refused)
            return False
        try:
            self.model.update(**changes)
            self._refresh()
        except Exception as err:  # noqa: BLE001 - the app must never show a traceback
            self._say(self._recover(err))
            return False
        self._good = self._snapshot()
        if self._failed:  # the app's own failure message is stale now
            self._failed = False
            self.message.value = ""
        self.repaint()
        return True

    def refuse(self, key: str, check: Callable[[Any], str | None]) -> None:
        """Make :meth:`apply` refuse a value of state ``key`` that ``check(value)`` gives a
        message for (the line an input shows when it refuses it; None: taken).
        :meth:`on_matrix` does this for the matrix input of ``key``."""
        self._refusals[key] = check

    def _refuse_bad_matrices(self) -> None:
        """A matrix of the state that no input refuses for is refused as an input would
        refuse it (:func:`~polar2d.apps.inputs.matrix_refusal`, of the shape it has now)."""
        for key, value in self.model.state().items():
            if key not in self._refusals and isinstance(value, np.ndarray) and value.ndim == 2:
                self.refuse(key, matrix_refusal(key, value.shape))

    def _refused(self, changes: dict[str, Any]) -> str | None:
        """The message of the first change an input would refuse, or None."""
        for key, value in changes.items():
            check = self._refusals.get(key)
            if check is not None and value is not None:
                said = check(value)
                if said:
                    return said
        return None

    def _recover(self, err: Exception) -> str:
        """Go back to the last good state after ``err``; the message that says so."""
        self._failed = True
        what = f"Something went wrong ({type(err).__name__}: {err})"
        try:
            # the canvas still shows the good frame: it is painted only after a success
            self._restore(self._good, paint=False)
        except Exception as again:  # noqa: BLE001
            return f"{what}, and going back failed too ({type(again).__name__}: {again})."
        return f"{what}. The app keeps its last good state."

    def state(self) -> dict[str, Any]:
        """What the app shows now (the model's state): a dict :meth:`apply` accepts."""
        return self.model.state()

    def _snapshot(self) -> Snapshot:
        """The frame the model shows and the value of every input: what going back
        puts back."""
        return self.model.frame, [read() for _, read, _ in self._inputs]

    def _keep_good(self) -> None:
        """The model changed outside :meth:`apply` (a drag let go refits the axes):
        this is the last good state now."""
        self._good = self._snapshot()

    def _restore(self, snap: Snapshot, paint: bool = True) -> None:
        """Show the snapshot ``snap`` again: the model's frame (assignments, no maths),
        the readouts from it, the inputs' values, and (``paint``) the canvas."""
        frame, values = snap
        self.model.commit(frame)
        self._refresh()
        self._quiet += 1
        try:
            for (_, _, write), value in zip(self._inputs, values, strict=True):
                write(value)
        finally:
            self._quiet -= 1
        if snap is not self._good:  # a reset: this is the new good state
            self._good = self._snapshot()
        if paint:
            self.repaint()

    def on_change(
        self, widget: W.Widget, handler: Callable[[Any], object], names: str = "value"
    ) -> None:
        """Call ``handler(new)`` when ``widget``'s value changes (not while the app writes it).

        ``widget`` counts as an input: a failed update puts its last good value back.
        """

        def observer(change: dict[str, Any]) -> None:
            if not self._quiet:
                self.guard(handler)(change["new"])

        widget.observe(observer, names=names)
        self._track(widget, lambda: getattr(widget, names), lambda v: setattr(widget, names, v))

    def on_matrix(self, matrix_input: MatrixInput, key: str) -> None:
        """A typed matrix (:class:`~polar2d.apps.inputs.MatrixInput`) sets state ``key``."""

        def observer(M: np.ndarray) -> None:
            if not self._quiet:
                self.apply(**{key: M})

        matrix_input.observe_value(observer)
        self._track(matrix_input, lambda: matrix_input.value, lambda M: matrix_input.show_value(M))
        self.refuse(key, matrix_input.refusal)  # apply(key=...) refuses what the boxes do

    def _track(self, widget: Any, read: Callable[[], Any], write: Callable[[Any], object]) -> None:
        self._inputs.append((widget, read, write))

    def quietly(self, widget: W.Widget, value: Any, name: str = "value") -> None:
        """Set an input without its callback (the app already did the work)."""
        self._quiet += 1
        try:
            setattr(widget, name, value)
        finally:
            self._quiet -= 1

    # -- messages and guards
    def _say(self, text: str) -> None:
        say(self.message, text)

    def guard(self, fn: Callable[..., Any]) -> Callable[..., Any]:
        """``fn`` whose errors become a message line (the app keeps its last good state)."""

        def guarded(*args: Any, **kwargs: Any) -> Any:
            try:
                return fn(*args, **kwargs)
            except Exception as err:  # noqa: BLE001 - never a traceback in the app
                self._say(self._recover(err))
                return None

        guarded.__wrapped__ = fn  # type: ignore[attr-defined]  # what it guards, for a reader
        return guarded

    # -- painting and the three displays
    def repaint(self) -> None:
        """Paint the scene as it is now (the live layer; the static one if it changed)."""
        self.live.paint()
        self.hotkey_widget.label = self.describe()

    def describe(self) -> str:
        """What the picture shows now, in one line: the app's title, then its state in
        words (``"Knob explorer: M = [[1.00, ...]], θ = 0.0°: ... not symmetric yet."``).

        The same line is the picture's ``alt`` wherever it goes (the PNG of the display
        bundle, the HTML page's frames), the ``text/plain`` beside it and the live
        canvas's accessible name.
        """
        what = " ".join(self._describe().split())  # one line
        return f"{self.title}: {what}" if what else f"{self.title}."

    def png(self) -> bytes:
        """The picture as it is now, as PNG bytes (the matplotlib painter, light).

        The PNG carries :meth:`describe` as its ``Description`` (a PNG text chunk), so
        a picture saved on its own, or a page built from it, still says what it shows.
        """
        buf = io.BytesIO()
        mpl.savefig(self.model.scene, buf, format="png", metadata=png_text(self.describe()))
        return buf.getvalue()

    def _repr_mimebundle_(self, **kwargs: Any) -> tuple[dict[str, Any], dict[str, Any]]:
        """The live widget, and beside it the picture and a line of text for any other
        front-end: ``(data, metadata)`` of
        :func:`~polar2d.figures.described_picture` (the PNG with :meth:`describe` as its
        ``alt``, the same as an ``<img>`` in ``text/html``, and as ``text/plain``), with
        the widget view."""
        bundle = super()._repr_mimebundle_(**kwargs)
        widget = bundle[0] if isinstance(bundle, tuple) else bundle
        data, metadata = described_picture(self.png(), self.describe())
        return {**widget, **data}, metadata

    def savefig(
        self, path: str | os.PathLike[str] | IO[Any], **kwargs: Any
    ) -> str | os.PathLike[str] | IO[Any]:
        """Write the picture as it is now (the same scene, painted by matplotlib)."""
        return mpl.savefig(self.model.scene, path, **kwargs)

    def sweep_frames(self, frames: int = 41) -> list[tuple[str, dict[str, Any]]]:
        """``[(label, changes), ...]``: the frames of this app's HTML page.

        ``sweep = (key, start, stop)`` moves the model's ``key`` evenly from start to
        stop (an odd number of frames, so the middle is drawn); ``sweep = None`` is one
        frame, the picture as it is.
        """
        if self.sweep is None:
            return [(self.summary(), {})]
        key, lo, hi = self.sweep
        n = int(frames) + (int(frames) % 2 == 0)
        return [(self.sweep_label(v), {key: float(v)}) for v in np.linspace(lo, hi, n)]

    def sweep_label(self, value: float) -> str:
        """The text beside the page's slider at ``value`` of the sweep key."""
        key = "" if self.sweep is None else self.sweep[0]
        return f"{key} = {value:.2f}"

    def save_html(self, path: str | os.PathLike[str], frames: int = 41, fps: float = 20.0) -> Path:
        """One self-contained page that sweeps this app's ``sweep`` key (no kernel needed).

        The app is swept on its own model and put back to where it was.
        """
        from ..export import write_app_html

        return write_app_html(self, path, frames=frames, fps=fps)


def matrix_words(A: ArrayLike, digits: int = 3) -> str:
    """A matrix as the readouts write its numbers (:func:`polar2d.controls.matrix_html`),
    in one line: ``[[1.000, 0.000], ...]``.

    >>> matrix_words([[1.0, -0.5], [0.0, 2.0]])
    '[[1.000, -0.500], [0.000, 2.000]]'
    """
    rows = (", ".join(fmt(x, digits) for x in row) for row in np.asarray(A, dtype=float))
    return "[" + ", ".join(f"[{r}]" for r in rows) + "]"
