"""The apps the lessons display: ipywidgets layouts around the figures of plotting.

- :class:`MatrixInput` -- four number boxes and a preset menu; bad input shows a plain
  message and keeps the last good matrix.
- :func:`knob_explorer` -- turn theta until ``R(theta)^T M`` is symmetric; snap to
  ``atan2(m21 - m12, m11 + m22)``.
- :func:`interp_explorer` -- slide (or play) t: naive lerp against polar
  interpolation, with the area (det) of both.
- :func:`trs_explorer` -- lesson 4: translation from the last column; the column-norm
  read-off against the polar rotation on a shear.
- :func:`lecture_demo` -- one screen for a projector: presets, theta and t.
- :func:`presentation` -- large fonts and thick lines for apps built afterwards.

Every app is built once. A widget event calls the mathematics in :mod:`polar2d`,
moves the figure's artists in place and asks for a redraw; nothing is rebuilt. Every
callback is guarded: an unexpected error becomes a one-line message in the app, never
a traceback, and the app keeps its last good state.

What input is usable
--------------------
- Entries: a number such as ``0.5``, ``-2``, ``1e-3``, ``1/3`` or ``0,5`` (decimal
  comma). Empty, non-numeric, NaN or infinite entries are refused with a message, and
  so are entries beyond ``1e6`` in size (the figure could not show them).
- Knob explorer: any finite matrix. The degenerate knob (``m11 + m22 = m21 - m12 = 0``,
  e.g. the zero matrix or ``[[1, 0], [0, -1]]``) is a lesson, not an error: a note
  explains that every theta makes ``R(theta)^T M`` symmetric.
- Interpolation explorer: each end must be invertible -- refused when
  ``|det M| <= 1e-6 |M|_F^2`` (the F would be squashed onto a line and the
  rotation of that end is not determined by the shape). The last good end is kept.
- TRS explorer: any finite affine matrix whose linear part is invertible (same rule).

Entry boxes report a change when the student presses Enter or leaves the box.
Read the source with ``polar2d.widgets.knob_explorer??`` in a notebook.
"""

import functools
import html

import ipywidgets as W
import numpy as np

import polar2d as p2

from . import plotting
from .entry import parse_entry
from .presets import PRESETS, TRS_PRESETS

__all__ = [
    "PRESETS",
    "TRS_PRESETS",
    "parse_entry",
    "MatrixInput",
    "KnobExplorer",
    "knob_explorer",
    "InterpExplorer",
    "interp_explorer",
    "TRSExplorer",
    "trs_explorer",
    "LectureDemo",
    "lecture_demo",
    "presentation",
]


_SINGULAR_RTOL = 1e-6
_MAX_ENTRY = 1e6
_COL = plotting.COLORS


def presentation(on=True):
    """Large fonts and thick lines for the apps and figures built afterwards.

    Returns the previous setting. The lecture demo turns it on for itself.

    Examples
    --------
    >>> old = presentation(True)
    >>> _ = presentation(old)
    """
    return plotting.set_presentation(on)


# --------------------------------------------------------------------------- plumbing


def _guarded(report):
    """Decorate a callback so any exception becomes a message via ``report(text)``."""

    def deco(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            try:
                return fn(*args, **kwargs)
            except Exception as err:  # noqa: BLE001 - the app must never show a traceback
                report(
                    f"Something went wrong ({type(err).__name__}: {err}). "
                    "The app keeps its last good state."
                )
                return None

        return wrapper

    return deco


def _link_play(play, slider, steps, report):
    """Drive ``slider`` (0..1) from ``play`` (0..steps) and keep play where t is dragged."""
    busy = [False]

    def from_play(change):
        if not busy[0]:
            busy[0] = True
            try:
                slider.value = change["new"] / steps
            finally:
                busy[0] = False

    def from_slider(change):
        if not busy[0]:
            busy[0] = True
            try:
                play.value = int(round(change["new"] * steps))
            finally:
                busy[0] = False

    play.observe(_guarded(report)(from_play), names="value")
    slider.observe(_guarded(report)(from_slider), names="value")


class _ExactAngle:
    """Keep a snapped angle exact although the browser's slider rounds it to its step.

    A FloatSlider in the browser rounds a value set from Python to its step and sends
    the rounded value back: snapping to ``atan2(-1, 2) = -26.565`` degrees would come
    back as -26.6 and leave a residual. A value within half a step of the snapped
    angle is taken to mean that angle; anything farther is a move of the slider.
    """

    def __init__(self, slider):
        self.slider = slider
        self.exact = None

    def snap(self, degrees):
        self.exact = float(degrees)
        self.slider.value = self.exact

    def degrees(self, value):
        if self.exact is not None and abs(value - self.exact) <= 0.5 * self.slider.step + 1e-9:
            return self.exact
        self.exact = None
        return float(value)


def _font(widget, size):
    """Set a widget's font size where its style supports it (ipywidgets 8)."""
    style = getattr(widget, "style", None)
    if style is not None and "font_size" in style.keys:
        style.font_size = size


def _num(x, digits=6):
    """A float for an entry box: short, exact for simple numbers, no ``-0``."""
    x = float(x)
    if abs(x) < 1e-12:
        return "0"
    return f"{x:.{digits}g}"


def singular_message(M, name="M"):
    """A plain message when the linear part of M is (numerically) singular, else None.

    Examples
    --------
    >>> singular_message([[1, 2], [2, 4]], "M1")[:32]
    'M1 is singular (det = 0): it squ'
    >>> singular_message(np.eye(2)) is None
    True
    """
    L = np.asarray(M, dtype=float)[:2, :2]
    scale = float(np.sum(L * L))
    det = float(np.linalg.det(L))
    if scale == 0.0:
        return f"{name} is the zero matrix: it squashes the F to a point. Try another matrix."
    if abs(det) <= _SINGULAR_RTOL * scale:
        return (
            f"{name} is singular (det = {det:.2g}): it squashes the F onto a line, and "
            "the rotation of that end is not determined. Change an entry so that "
            "det is not 0."
        )
    return None


# --------------------------------------------------------------------------- matrix input


class MatrixInput(W.VBox):
    """Four number boxes and a preset menu for a 2x2 matrix.

    Parameters
    ----------
    value : array_like, shape (2, 2), optional
        The start matrix (default the identity).
    description : str
        Name shown before the boxes and used in messages (``"M"``, ``"M0"``).
    validate : callable, optional
        ``validate(M)`` returns a message (str) to refuse M, or None to accept it.
    presets : dict, optional
        Name -> matrix for the menu (default :data:`PRESETS`).

    Attributes
    ----------
    entries : list of ipywidgets.Text
        ``m11, m12, m21, m22`` (class ``p2-matrix-entry``).
    preset : ipywidgets.Dropdown
        Class ``p2-preset``: "custom", "identity" and the presets; shows "custom" when
        the boxes match no preset.
    message : ipywidgets.HTML
        Class ``p2-message``; a plain message after bad input, ``""`` when fine.
    value : ndarray, shape (2, 2)
        The last good matrix (read-only; use :meth:`set_value`).

    Examples
    --------
    >>> box = MatrixInput([[1, 2], [3, 4]])
    >>> box.entries[1].value = "1.5x"
    >>> box.message.value
    'm12: "1.5x" is not a number. Still using the last good matrix.'
    >>> box.value
    array([[1., 2.],
           [3., 4.]])
    >>> box.entries[1].value = "-2"
    >>> box.value[0, 1], box.message.value
    (np.float64(-2.0), '')
    """

    _names = ("m11", "m12", "m21", "m22")
    _shape = (2, 2)

    def __init__(self, value=None, description="M", validate=None, presets=None, **kwargs):
        super().__init__(**kwargs)
        self.description = description
        self._validate = validate
        presets = PRESETS if presets is None else presets
        # the menu: the presets, and the identity (a natural start for interpolation)
        self._presets = {"identity": np.eye(self._shape[0]), **presets}
        self._callbacks = []
        self._quiet = False
        rows, cols = self._shape
        big = plotting.presentation_on()
        width = "6.5em" if big else "5.2em"
        self.entries = []
        for name in self._names:
            e = W.Text(
                value="0",
                continuous_update=False,
                placeholder=name,
                tooltip=f"{description}: {name}",
                layout=W.Layout(width=width),
            )
            e.add_class("p2-matrix-entry")
            e.add_class(f"p2-entry-{name}")
            if big:
                _font(e, "18px")
            e.observe(self._on_entry, names="value")
            self.entries.append(e)
        self.preset = W.Dropdown(
            options=["custom", *self._presets],
            value="custom",
            description="preset",
            layout=W.Layout(width="16em" if big else "14em"),
            style={"description_width": "initial"},
        )
        self.preset.add_class("p2-preset")
        self.preset.observe(self._on_preset, names="value")
        self.message = W.HTML(value="", layout=W.Layout(min_height="1.5em"))
        self.message.add_class("p2-message")
        self.message.style.text_color = "#A34100"  # dark vermillion: readable on white
        label = W.HTML(
            f"<b>{html.escape(description)}</b> =",
            layout=W.Layout(width="auto", margin="0 4px 0 0"),
        )
        if big:
            _font(label, "20px")
        grid = W.GridBox(
            self.entries + self._extra_cells(width),
            layout=W.Layout(
                grid_template_columns=f"repeat({cols + self._extra_cols}, auto)",
                grid_gap="2px 4px",
                width="auto",
            ),
        )
        self.children = [
            W.HBox([label, grid, self.preset], layout=W.Layout(align_items="center")),
            self.message,
        ]
        self.add_class("p2-matrix-input")
        start = np.eye(2) if value is None else value
        msg = self._check(start)
        if msg:
            raise ValueError(msg)
        self._value = self._to_matrix(start)
        self._parsed = list(self._flat(self._value))
        self._show(self._value)
        self._sync_preset()

    # subclasses (the affine input) add fixed cells and map entries <-> matrix
    _extra_cols = 0

    def _extra_cells(self, width):
        return []

    def _to_matrix(self, M):
        M = np.array(M, dtype=float)
        if M.shape != self._shape:
            raise ValueError(
                f"{self.description} must be {self._shape[0]}x{self._shape[1]}, "
                f"got shape {M.shape}"
            )
        return M

    def _flat(self, M):
        return np.asarray(M, dtype=float).ravel()

    def _from_flat(self, vals):
        return np.array(vals, dtype=float).reshape(self._shape)

    # -- public
    @property
    def value(self):
        return self._value.copy()

    def observe_value(self, callback):
        """Call ``callback(M)`` with every new good matrix."""
        self._callbacks.append(callback)

    def set_value(self, M):
        """Set the matrix (boxes and value); refused matrices give the message instead.

        Returns True when accepted.
        """
        try:
            M = self._to_matrix(M)
        except (ValueError, TypeError) as err:
            self._say(f"{err}. Still using the last good matrix.")
            return False
        msg = self._check(M)
        if msg:
            self._say(msg + " Still using the last good matrix.")
            return False
        self._parsed = list(self._flat(M))
        self._show(M)
        self._accept(M)
        self._sync_preset()
        return True

    # -- internals
    def _say(self, text):
        self.message.value = html.escape(text, quote=False)

    def _check(self, M):
        M = np.asarray(M, dtype=float)
        if not np.isfinite(M).all():
            return f"{self.description} has an entry that is not a finite number."
        if np.abs(M).max() > _MAX_ENTRY:
            return (
                f"{self.description} has an entry larger than {_MAX_ENTRY:g}: too large to "
                "draw. Scale the matrix down."
            )
        if self._validate is not None:
            return self._validate(M)
        return None

    def _show(self, M):
        self._quiet = True
        try:
            for e, x in zip(self.entries, self._flat(M), strict=True):
                e.value = _num(x, 4)
        finally:
            self._quiet = False

    def _accept(self, M):
        old = self._value
        self._value = np.array(M, dtype=float)
        self.message.value = ""
        for cb in list(self._callbacks):
            try:
                cb(self.value)
            except Exception as err:  # noqa: BLE001 - never a traceback in the app
                self._value = old
                self._say(
                    f"Could not use this matrix ({type(err).__name__}: {err}). "
                    "Still using the last good matrix."
                )
                return False
        return True

    def _sync_preset(self):
        match = "custom"
        for name, P in self._presets.items():
            if np.asarray(P).shape == self._value.shape and np.allclose(
                P, self._value, atol=1e-12
            ):
                match = name
                break
        self._quiet = True
        try:
            self.preset.value = match
        finally:
            self._quiet = False

    def _on_entry(self, change):
        if self._quiet:
            return
        try:
            i = self.entries.index(change["owner"])
            value, err = parse_entry(change["new"], self._names[i])
            self._parsed[i] = value
            if err:
                self._say(err + " Still using the last good matrix.")
                return
            bad = [n for n, v in zip(self._names, self._parsed, strict=True) if v is None]
            if bad:
                self._say(
                    f"{', '.join(bad)} still not a number. Still using the last good matrix."
                )
                return
            M = self._from_flat(self._parsed)
            msg = self._check(M)
            if msg:
                self._say(msg + " Still using the last good matrix.")
                return
            self._accept(M)
            self._sync_preset()
        except Exception as err:  # noqa: BLE001
            self._say(f"Could not read the entries ({err}). Still using the last good matrix.")

    def _on_preset(self, change):
        if self._quiet or change["new"] not in self._presets:
            return
        try:
            self.set_value(self._presets[change["new"]])
        except Exception as err:  # noqa: BLE001
            self._say(f"Could not use the preset ({err}).")


class AffineInput(MatrixInput):
    """Six number boxes for a 3x3 affine matrix ``[[a, b, tx], [c, d, ty], [0, 0, 1]]``.

    The last row is fixed and shown greyed; ``.value`` is the 3x3 matrix.
    """

    _names = ("m11", "m12", "tx", "m21", "m22", "ty")
    _shape = (3, 3)

    def _extra_cells(self, width):
        cells = []
        for _ in range(3):
            c = W.HTML(
                "<span style='color:#777'>0</span>",
                layout=W.Layout(width=width, justify_content="center"),
            )
            cells.append(c)
        cells[-1].value = "<span style='color:#777'>1</span>"
        return cells

    def __init__(self, value=None, description="A", validate=None, presets=None, **kwargs):
        super().__init__(
            value=np.eye(3) if value is None else value,
            description=description,
            validate=validate,
            presets=TRS_PRESETS if presets is None else presets,
            **kwargs,
        )

    def _to_matrix(self, M):
        M = np.array(M, dtype=float)
        if M.shape == (2, 2):
            A = np.eye(3)
            A[:2, :2] = M
            M = A
        if M.shape != (3, 3):
            raise ValueError(f"{self.description} must be 3x3 affine, got shape {M.shape}")
        if not np.allclose(M[2], [0.0, 0.0, 1.0]):
            raise ValueError(f"{self.description}'s last row must be [0, 0, 1]")
        return M

    def _flat(self, M):
        return np.asarray(M, dtype=float)[:2, :].ravel()

    def _from_flat(self, vals):
        A = np.eye(3)
        A[:2, :] = np.array(vals, dtype=float).reshape(2, 3)
        return A


# --------------------------------------------------------------------------- knob explorer


def _cell(x, bg=None, bold=False):
    style = "padding:2px 10px;text-align:right;font-family:monospace;"
    if bg:
        style += f"background:{bg};"
    if bold:
        style += "font-weight:bold;"
    return f"<td style='{style}'>{plotting._fmt(x, 3)}</td>"


def _matrix_html(A, highlight=None, cls="p2-table"):
    """A small matrix as an HTML table; ``highlight`` maps (i, j) -> background."""
    highlight = highlight or {}
    rows = []
    for i, row in enumerate(np.asarray(A)):
        cells = "".join(
            _cell(x, highlight.get((i, j)), (i, j) in highlight) for j, x in enumerate(row)
        )
        rows.append(f"<tr>{cells}</tr>")
    return (
        f"<table class='{cls}' style='border-left:2px solid #444;"
        f"border-right:2px solid #444;border-collapse:separate;display:inline-table;"
        f"vertical-align:middle'>{''.join(rows)}</table>"
    )


def _theta_slider(value, width):
    """The θ slider of the knob apps, in degrees over a full turn (class "p2-theta")."""
    slider = W.FloatSlider(
        value=float(value),
        min=-180.0,
        max=180.0,
        step=0.1,
        description="θ (degrees)",
        continuous_update=True,
        readout_format=".1f",
        layout=W.Layout(width=width),
        style={"description_width": "initial"},
    )
    slider.add_class("p2-theta")
    return slider


def _t_slider(value, width):
    """The t slider of the interpolation apps, from 0 to 1 (class "p2-t")."""
    slider = W.FloatSlider(
        value=float(value),
        min=0.0,
        max=1.0,
        step=0.01,
        description="t",
        style={"description_width": "initial"},
        continuous_update=True,
        readout_format=".2f",
        layout=W.Layout(width=width),
    )
    slider.add_class("p2-t")
    return slider


class KnobExplorer(W.VBox):
    """Turn theta until ``R(theta)^T M`` is symmetric (see :func:`knob_explorer`).

    Attributes
    ----------
    matrix : MatrixInput
    theta : ipywidgets.FloatSlider
        Degrees, -180 to 180 (class ``p2-theta``).
    snap : ipywidgets.Button
        Sets theta to ``degrees(atan2(m21 - m12, m11 + m22))`` (class ``p2-snap``).
    readout : ipywidgets.HTML
        ``R(theta)^T M`` with its off-diagonal entries highlighted, ``r(theta)`` (in a
        span of class ``p2-residual``) and ``theta*`` (class ``p2-readout``).
    note : ipywidgets.HTML
        Class ``p2-note``: explains the degenerate knob when it happens.
    figure : plotting.KnobFigure
        Its ``fig.canvas`` has class ``p2-knob-figure``.
    """

    def __init__(self, M=None, theta=0.0, show_answer=True, **kwargs):
        super().__init__(**kwargs)
        big = plotting.presentation_on()
        self.show_answer = bool(show_answer)
        M = PRESETS["rotation + stretch"] if M is None else M
        self.matrix = MatrixInput(M, description="M")
        self.theta = _theta_slider(theta, "28em" if big else "24em")
        self.snap = W.Button(
            description="Snap to atan2",
            button_style="info",
            tooltip="θ = atan2(m21 − m12, m11 + m22)",
            layout=W.Layout(width="auto"),
        )
        self.snap.add_class("p2-snap")
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        self.note = W.HTML(layout=W.Layout(min_height="1.2em"))
        self.note.add_class("p2-note")
        self.message = self.matrix.message
        self.figure = plotting.KnobFigure(
            self.matrix.value, np.radians(self.theta.value), show_answer=self.show_answer
        )
        canvas = plotting.figure_widget(self.figure.fig)
        canvas.add_class("p2-knob-figure")
        if big:
            for w in (self.snap, self.readout, self.note):
                _font(w, "18px")

        say = self.matrix._say
        self._angle = _ExactAngle(self.theta)
        self.theta.observe(_guarded(say)(self._on_theta), names="value")
        self.snap.on_click(_guarded(say)(self._on_snap))
        self.matrix.observe_value(self._on_matrix)

        self.children = [
            W.HBox(
                [self.matrix, self.readout],
                layout=W.Layout(align_items="flex-start", grid_gap="24px"),
            ),
            W.HBox([self.theta, self.snap], layout=W.Layout(align_items="center")),
            self.note,
            canvas,
        ]
        self.add_class("p2-knob-explorer")
        self._refresh_text()

    # -- callbacks
    def _on_theta(self, change):
        self.figure.update(theta=np.radians(self._angle.degrees(change["new"])))
        self._refresh_text()

    def _on_matrix(self, M):
        self.figure.update(M=M)
        self._refresh_text()

    def _on_snap(self, _button=None):
        if not self.show_answer:  # snapping gives the answer away: show it all now
            self.show_answer = True
            self.figure.set_show_answer(True)
        star = float(np.degrees(p2.knob_angle(self.matrix.value)))
        self._angle.snap(star)
        self.figure.update(theta=np.radians(star))  # also when the slider did not move
        self._refresh_text()

    def snap_to_atan2(self):
        """What the button does: theta <- atan2(m21 - m12, m11 + m22), in degrees."""
        self._on_snap()

    # -- text
    def _refresh_text(self):
        M = self.matrix.value
        th = self.figure.theta
        A = p2.rotation(th).T @ M
        r = float(p2.knob_residual(M, th))
        scale = max(np.abs(M).max(), 1e-300)
        sym = abs(r) <= 5e-4 * scale
        # how far theta is from the nearer of the two zeros theta*, theta* + 180
        off = abs((np.degrees(th - p2.knob_angle(M)) + 90.0) % 180.0 - 90.0)
        hl = {(0, 1): "#fbe3b0", (1, 0): "#c9e6f7"}
        star = np.degrees(p2.knob_angle(M))
        m11, m12, m21, m22 = M.ravel()
        if sym:
            verdict = "<b style='color:#00795a'>symmetric ✓</b>"
        elif off <= 2.0 and not self.figure.degenerate:
            verdict = "<span style='color:#00795a'>almost: within 2° of a zero</span>"
        else:
            verdict = "<span style='color:#A34100'>not symmetric yet</span>"
        answer = (
            f"θ* = atan2(m21 − m12, m11 + m22) = atan2({plotting._fmt(m21 - m12)}, "
            f"{plotting._fmt(m11 + m22)}) = <b class='p2-theta-star'>{star:.1f}°</b>"
            if self.show_answer
            else "θ* = atan2(m21 − m12, m11 + m22) = ? &nbsp;(turn θ to find it, or Snap)"
        )
        self.readout.value = (
            "<div style='line-height:1.6'>"
            f"R(θ)ᵀM = {_matrix_html(A, hl)}<br>"
            f"r(θ) = <span style='background:#fbe3b0'>{plotting._fmt(A[0, 1], 3)}</span> − "
            f"<span style='background:#c9e6f7'>{plotting._fmt(A[1, 0], 3)}</span> = "
            f"<b class='p2-residual'>{plotting._fmt(r, 3)}</b> &nbsp; {verdict}<br>"
            f"{answer}</div>"
        )
        if self.figure.degenerate:
            self.note.value = (
                "<b>Degenerate knob.</b> Here m11 + m22 = 0 and m21 − m12 = 0, so "
                "R(θ)ᵀM is symmetric for <i>every</i> θ: the residual is 0 all the way "
                "round. atan2(0, 0) = 0 gives the convention θ* = 0, R = I."
            )
        else:
            self.note.value = ""


def knob_explorer(M=None, show_answer=True):
    """The knob explorer: a theta slider, live ``R(theta)^T M``, residual and snap.

    Parameters
    ----------
    M : array_like, shape (2, 2), optional
        Start matrix (default the "rotation + stretch" preset).
    show_answer : bool
        Show ``theta*`` (its value and marks). ``False`` for an exercise: the student
        turns theta to find the zero; pressing Snap reveals it.

    Returns
    -------
    KnobExplorer
        An ``ipywidgets.VBox``; display it (last line of a cell).

    Examples
    --------
    >>> app = knob_explorer([[0.0, -2.0], [2.0, 0.0]])
    >>> app.snap.click()
    >>> app.theta.value
    90.0
    >>> abs(app.figure.residual) < 1e-12
    True
    """
    return KnobExplorer(M, show_answer=show_answer)


# --------------------------------------------------------------------------- interpolation


class InterpExplorer(W.VBox):
    """Naive lerp against polar interpolation (see :func:`interp_explorer`).

    Attributes
    ----------
    start, end : MatrixInput
        ``M0`` and ``M1``; singular ends are refused with a message.
    t : ipywidgets.FloatSlider
        0 to 1 (class ``p2-t``).
    play : ipywidgets.Play
        Runs t from 0 to 1 (class ``p2-play``).
    ghosts : ipywidgets.Checkbox
        Ghost frames at t = 0.25, 0.5, 0.75 (class ``p2-ghosts``).
    readout : ipywidgets.HTML
        det of both ends and of both interpolations at t (class ``p2-readout``; the
        numbers in spans of class ``p2-det-lerp`` and ``p2-det-polar``).
    figure : plotting.InterpFigure
        Its ``fig.canvas`` has class ``p2-interp-figure``.
    """

    _steps = 100

    def __init__(self, M0=None, M1=None, t=0.0, shape=None, **kwargs):
        super().__init__(**kwargs)
        big = plotting.presentation_on()
        M0 = np.eye(2) if M0 is None else M0
        M1 = PRESETS["rotation 90°"] if M1 is None else M1
        self.start = MatrixInput(M0, "M0", validate=functools.partial(singular_message, name="M0"))
        self.end = MatrixInput(M1, "M1", validate=functools.partial(singular_message, name="M1"))
        self.t = _t_slider(t, "26em" if big else "22em")
        self.play = W.Play(
            value=int(round(float(t) * self._steps)),
            min=0,
            max=self._steps,
            step=1,
            interval=40,
            description="play",
            repeat=False,
        )
        self.play.add_class("p2-play")
        self.ghosts = W.Checkbox(
            value=False, description="ghost frames", indent=False, layout=W.Layout(width="auto")
        )
        self.ghosts.add_class("p2-ghosts")
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        self.message = W.HTML(layout=W.Layout(min_height="0"))
        self.message.add_class("p2-message")
        self.message.style.text_color = "#A34100"
        self.figure = plotting.InterpFigure(
            self.start.value, self.end.value, self.t.value, shape=shape
        )
        canvas = plotting.figure_widget(self.figure.fig)
        canvas.add_class("p2-interp-figure")
        if big:
            _font(self.readout, "18px")

        say = self._say
        self.t.observe(_guarded(say)(self._on_t), names="value")
        _link_play(self.play, self.t, self._steps, say)
        self.ghosts.observe(_guarded(say)(self._on_ghosts), names="value")
        self.start.observe_value(lambda M: self._on_ends(M0=M))
        self.end.observe_value(lambda M: self._on_ends(M1=M))

        self.children = [
            W.HBox([self.start, self.end], layout=W.Layout(grid_gap="28px")),
            W.HBox(
                [self.play, self.t, self.ghosts],
                layout=W.Layout(align_items="center", grid_gap="8px"),
            ),
            self.readout,
            self.message,
            canvas,
        ]
        self.add_class("p2-interp-explorer")
        self._refresh_text()

    def _say(self, text):
        self.message.value = html.escape(text, quote=False)

    def _on_t(self, change):
        self.figure.update(t=change["new"])
        self._refresh_text()

    def _on_ghosts(self, change):
        self.figure.update(ghosts=change["new"])

    def _on_ends(self, M0=None, M1=None):
        self.figure.update(M0=M0, M1=M1)
        self._refresh_text()

    def _refresh_text(self):
        f = self.figure
        d0, d1 = _det2(f.M0), _det2(f.M1)
        fmt = plotting._fmt
        self.readout.value = (
            "<div style='line-height:1.6'>"
            f"det M0 = {fmt(d0)}, det M1 = {fmt(d1)} &nbsp;|&nbsp; at t = {f.t:.2f}: "
            f"<span style='color:{_COL['vermillion']}'>lerp det = "
            f"<b class='p2-det-lerp'>{fmt(f.det_lerp, 3)}</b></span>, "
            f"<span style='color:{_COL['blue']}'>polar det = "
            f"<b class='p2-det-polar'>{fmt(f.det_polar, 3)}</b></span>"
            "</div>"
        )


def _det2(A):
    return float(np.linalg.det(np.asarray(A, dtype=float)[:2, :2]))


def interp_explorer(M0=None, M1=None):
    """The interpolation explorer: t slider, Play, ghosts, both ends editable.

    Parameters
    ----------
    M0, M1 : array_like, shape (2, 2), optional
        The ends (default the identity and a quarter turn).

    Returns
    -------
    InterpExplorer

    Examples
    --------
    >>> app = interp_explorer()
    >>> app.t.value = 0.5
    >>> round(app.figure.det_lerp, 3), round(app.figure.det_polar, 3)
    (0.5, 1.0)
    >>> app.end.entries[0].value = "0"; app.end.entries[1].value = "0"
    >>> app.end.message.value[:24]
    'M1 is singular (det = 0)'
    """
    return InterpExplorer(M0, M1)


# --------------------------------------------------------------------------- TRS (lesson 4)


class TRSExplorer(W.VBox):
    """Lesson 4: read T, R, S off an affine matrix by column norms, and by polar.

    Attributes
    ----------
    matrix : AffineInput
        Six boxes (class ``p2-matrix-entry``) and presets (:data:`TRS_PRESETS`).
    readout : ipywidgets.HTML
        t, the scales, ``R_trs``, ``R_trs^T R_trs`` (off-diagonal highlighted when it is
        not 0), the polar ``R`` and ``S`` (class ``p2-readout``).
    figure : plotting.TRSFigure
        Its ``fig.canvas`` has class ``p2-trs-figure``.
    """

    def __init__(self, A=None, **kwargs):
        super().__init__(**kwargs)
        A = TRS_PRESETS["shear + translation"] if A is None else A
        self.matrix = AffineInput(A, "A", validate=functools.partial(singular_message, name="A"))
        self.message = self.matrix.message
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        self.figure = plotting.TRSFigure(self.matrix.value)
        canvas = plotting.figure_widget(self.figure.fig)
        canvas.add_class("p2-trs-figure")
        self.matrix.observe_value(self._on_matrix)
        self.children = [self.matrix, self.readout, canvas]
        self.add_class("p2-trs-explorer")
        self._refresh_text()

    def _on_matrix(self, A):
        self.figure.update(A)
        self._refresh_text()

    def _refresh_text(self):
        f = self.figure
        fmt = plotting._fmt
        G = f.R_trs.T @ f.R_trs
        bad = abs(G[0, 1]) > 1e-9
        hl = (
            {(0, 1): "#f6c7a8", (1, 0): "#f6c7a8"}
            if bad
            else {(0, 1): "#c8ecd9", (1, 0): "#c8ecd9"}
        )
        verdict = (
            "≠ I: <b>not</b> a rotation (the columns are not perpendicular)"
            if bad
            else "= I: here the read-off is a rotation"
        )
        t = f.A[:2, 2]
        td = "<td style='padding:4px 14px;vertical-align:middle'>"
        th = "<th style='padding:4px 14px;text-align:left'>"
        angle = np.degrees(p2.angle(f.R_polar))
        self.readout.value = (
            f"<div>translation (the last column): t = ({fmt(t[0])}, {fmt(t[1])}), the same "
            "for both read-offs</div>"
            "<table class='p2-trs-table' style='border-collapse:collapse'>"
            f"<tr>{th}</th>{th}column norms (TRS read-off)</th>{th}polar decomposition</th></tr>"
            f"<tr>{td}rotation</td>{td}R_trs = {_matrix_html(f.R_trs)}</td>"
            f"{td}R = {_matrix_html(f.R_polar)} ({angle:.1f}°)</td></tr>"
            f"<tr>{td}is it a rotation?</td>{td}R_trsᵀR_trs = {_matrix_html(G, hl)}"
            f"<br>{verdict}</td>{td}RᵀR = I always</td></tr>"
            f"<tr>{td}stretch</td>{td}scales = ({fmt(f.scales[0], 3)}, "
            f"{fmt(f.scales[1], 3)})</td>{td}S = {_matrix_html(f.S_polar)}</td></tr>"
            "</table>"
        )


def trs_explorer(A=None):
    """Lesson 4: translation, column-norm read-off and polar form of a 3x3 affine.

    Parameters
    ----------
    A : array_like, shape (3, 3), optional
        Default: a shear with a translation, where the read-off fails.

    Returns
    -------
    TRSExplorer

    Examples
    --------
    >>> app = trs_explorer()
    >>> bool(abs((app.figure.R_trs.T @ app.figure.R_trs)[0, 1]) > 0.5)   # a shear
    True
    >>> app.matrix.preset.value = "true TRS"
    >>> bool(abs((app.figure.R_trs.T @ app.figure.R_trs)[0, 1]) < 1e-12)
    True
    """
    return TRSExplorer(A)


# --------------------------------------------------------------------------- lecture demo


_LECTURE_CSS = """
<style>
.p2-lecture .widget-label, .p2-lecture .widget-readout, .p2-lecture label,
.p2-lecture .widget-dropdown select, .p2-lecture button, .p2-lecture .widget-html-content
{ font-size: 20px !important; }
.p2-lecture .widget-dropdown select { height: 36px; }
.p2-lecture button { height: 38px; }
.p2-lecture .widget-slider .slider-container { margin-top: 6px; }
</style>
"""


class LectureDemo(W.VBox):
    """One screen for a projector: a preset, t and theta (see :func:`lecture_demo`).

    Attributes
    ----------
    preset : ipywidgets.Dropdown
        The end matrix M (class ``p2-preset``): interpolation from I to M, and the
        knob of M.
    t, play, theta, snap : the controls (classes ``p2-t``, ``p2-play``, ``p2-theta``,
        ``p2-snap``)
    readout : ipywidgets.HTML
        det of lerp and polar at t, and r(theta) (class ``p2-readout``).
    message : ipywidgets.HTML
        Class ``p2-message``.
    interp, knob : plotting.InterpFigure, plotting.KnobFigure
        Canvases with classes ``p2-interp-figure`` and ``p2-knob-figure``.
    """

    _steps = 100

    def __init__(self, preset="rotation 180°", **kwargs):
        super().__init__(**kwargs)
        old = presentation(True)
        try:
            self._build(preset)
        finally:
            presentation(old)

    def _build(self, preset):
        self.preset = W.Dropdown(
            options=list(PRESETS), value=preset, description="M =", layout=W.Layout(width="22em")
        )
        self.preset.add_class("p2-preset")
        self.t = _t_slider(0.0, "30em")
        self.play = W.Play(value=0, min=0, max=self._steps, step=1, interval=40, repeat=False)
        self.play.add_class("p2-play")
        self.theta = _theta_slider(0.0, "30em")
        self.snap = W.Button(
            description="Snap to atan2", button_style="info", layout=W.Layout(width="auto")
        )
        self.snap.add_class("p2-snap")
        self.readout = W.HTML()
        self.readout.add_class("p2-readout")
        self.message = W.HTML()
        self.message.add_class("p2-message")
        M = PRESETS[preset]
        self.interp = plotting.InterpFigure(np.eye(2), M, 0.0, ghosts=False)
        self.knob = plotting.KnobFigure(M, 0.0)
        self._angle = _ExactAngle(self.theta)
        c1 = plotting.figure_widget(self.interp.fig)
        c1.add_class("p2-interp-figure")
        c2 = plotting.figure_widget(self.knob.fig)
        c2.add_class("p2-knob-figure")

        say = self._say
        self.preset.observe(_guarded(say)(self._on_preset), names="value")
        self.t.observe(_guarded(say)(self._on_t), names="value")
        _link_play(self.play, self.t, self._steps, say)
        self.theta.observe(_guarded(say)(self._on_theta), names="value")
        self.snap.on_click(_guarded(say)(self._on_snap))

        self.help = W.HTML(
            "Pick a matrix <b>M</b>. Slide <b>t</b> (or press ▶): entrywise lerp from I to M "
            "shrinks the F, polar interpolation keeps its size. Turn <b>θ</b> (or press Snap): "
            "the residual r(θ) is 0 where R(θ)ᵀM is symmetric."
        )
        self.help.add_class("p2-help")
        self.children = [
            W.HTML(_LECTURE_CSS),
            self.help,
            W.HBox(
                [self.preset, self.play, self.t],
                layout=W.Layout(align_items="center", grid_gap="12px"),
            ),
            self.readout,
            self.message,
            c1,
            W.HBox(
                [self.theta, self.snap], layout=W.Layout(align_items="center", grid_gap="12px")
            ),
            c2,
        ]
        self.add_class("p2-lecture")
        self._refresh_text()

    def _say(self, text):
        self.message.value = html.escape(text, quote=False)

    @property
    def M(self):
        return PRESETS[self.preset.value]

    def _on_preset(self, change):
        M = PRESETS[change["new"]]
        self.interp.update(M1=M)
        self.knob.update(M=M)
        self._refresh_text()

    def _on_t(self, change):
        self.interp.update(t=change["new"])
        self._refresh_text()

    def _on_theta(self, change):
        self.knob.update(theta=np.radians(self._angle.degrees(change["new"])))
        self._refresh_text()

    def _on_snap(self, _button=None):
        star = float(np.degrees(p2.knob_angle(self.M)))
        self._angle.snap(star)
        self.knob.update(theta=np.radians(star))
        self._refresh_text()

    def _refresh_text(self):
        fmt = plotting._fmt
        k = self.knob
        self.readout.value = (
            "<div style='font-size:20px;line-height:1.6'>"
            f"<span style='color:{_COL['vermillion']}'>lerp det = "
            f"<b class='p2-det-lerp'>{fmt(self.interp.det_lerp)}</b></span> &nbsp; "
            f"<span style='color:{_COL['blue']}'>polar det = "
            f"<b class='p2-det-polar'>{fmt(self.interp.det_polar)}</b></span> &nbsp;|&nbsp; "
            f"r(θ) = <b class='p2-residual'>{fmt(k.residual, 3)}</b>"
            + (" &nbsp; degenerate knob: every θ works" if k.degenerate else "")
            + "</div>"
        )


def lecture_demo(preset="rotation 180°"):
    """The lecture demo: one screen, large fonts and thick lines, no code needed.

    Pick a matrix M from the menu; slide t (or press play) to interpolate from the
    identity to M, lerp against polar; turn theta (or snap) to find the knob of M.

    Returns
    -------
    LectureDemo
    """
    return LectureDemo(preset)
