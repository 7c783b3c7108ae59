"""Typed matrices: four (or six) entry boxes and a preset menu.

Entries accept decimals, a decimal comma and fractions (:func:`polar2d.entry.parse_entry`).
A bad entry shows a one-line message under the boxes and the input keeps its last
good matrix; a ``validate`` function can refuse a matrix (e.g. a singular end) the
same way. Entry boxes report a change when the student presses Enter or leaves the box.
"""

import html

import ipywidgets as W
import numpy as np

from ..controls import font, ink
from ..entry import parse_entry
from ..export import MAX_ENTRY, entry_message
from ..linalg2 import SINGULAR_RTOL, det2, singular_kind, singular_ratio
from ..presets import PRESETS, TRS_PRESETS
from ..style import ROLE

__all__ = ["MatrixInput", "AffineInput", "singular_message"]

_MAX_ENTRY = MAX_ENTRY


def _num(x, digits=6):
    """A float for an entry box: short, exact for simple numbers, no ``-0``."""
    x = float(x)
    if abs(x) < 1e-12:
        return "0"
    return f"{x:.{digits}g}"


def _menu_width(presets):
    """A preset menu wide enough for its longest name, beside the word "preset"."""
    longest = max(len("custom"), *(len(name) for name in presets))
    return f"{max(14.0, 6.0 + 0.6 * longest):.1f}em"


def singular_message(M, name="M"):
    """A plain message when M cannot be drawn or its linear part is singular, else None.

    Singular means what :func:`polar2d.linalg2.singular_kind` says: the singular
    values of the linear part have ``sigma2 / sigma1 <= SINGULAR_RTOL`` (about 1.5e-8),
    which does not depend on the size of M. Entries beyond the input's range (1e6)
    are refused as too large to draw, which is another matter.

    Examples
    --------
    >>> singular_message([[1, 2], [2, 4]], "M1")[:32]
    'M1 is singular (det = 0): it squ'
    >>> singular_message(np.eye(2)) is None, singular_message([[1000, 0], [0, 0.001]])
    (True, None)
    >>> singular_message([[1e300, 0], [0, 1e300]], "M1")[:40]
    'M1 has an entry of 1e+300, larger than 1'
    """
    M = np.asarray(M, dtype=float)
    too_large = entry_message(M, name)  # what the command line refuses, too
    if too_large:
        return too_large
    kind = singular_kind(M)
    if kind == "zero":
        return f"{name} is the zero matrix: it squashes the F to a point. Try another matrix."
    if kind == "singular":
        L = M[..., :2, :2]
        return (
            f"{name} is singular (det = {float(det2(L)):.2g}): it squashes the F onto a "
            f"line. The ratio of its singular values is σ₂/σ₁ = "
            f"{float(singular_ratio(L)):.2g}, and {SINGULAR_RTOL:.2g} or less counts as "
            "singular. Change an entry so that the F keeps some width."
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
    big : bool
        Larger boxes and text (the lecture slide).
    preset_below : bool
        Put the preset menu under the boxes instead of beside them (narrower).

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

    def __init__(
        self, value=None, description="M", validate=None, presets=None, big=False, **kwargs
    ):
        preset_below = kwargs.pop("preset_below", False)
        super().__init__(**kwargs)
        self._big = bool(big)
        self.description = description
        self._validate = validate
        presets = PRESETS if presets is None else presets
        # the menu: the presets, and the identity (a natural start for interpolation)
        self._presets = {"identity": np.eye(self._shape[0]), **presets}
        self._callbacks = []
        self._quiet = False
        rows, cols = self._shape
        big = self._big
        width = "6.5em" if big else "4.8em"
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
                font(e, "18px")
            e.observe(self._on_entry, names="value")
            self.entries.append(e)
        self.preset = W.Dropdown(
            options=["custom", *self._presets],
            value="custom",
            description="preset",
            layout=W.Layout(width="16em" if big else _menu_width(self._presets)),
            style={"description_width": "initial"},
        )
        self.preset.add_class("p2-preset")
        self.preset.observe(self._on_preset, names="value")
        self.message = W.HTML(value="", layout=W.Layout(min_height="1.5em"))
        self.message.add_class("p2-message")
        self.message.style.text_color = ROLE["message"]
        label = W.HTML(
            f"<b>{html.escape(description)}</b> =",
            layout=W.Layout(width="auto", margin="0 4px 0 0"),
        )
        label.add_class("p2-matrix-label")
        if big:
            font(label, "20px")
        grid = W.GridBox(
            self.entries + self._extra_cells(width),
            layout=W.Layout(
                grid_template_columns=f"repeat({cols + self._extra_cols}, auto)",
                grid_gap="2px 4px",
                width="auto",
            ),
        )
        beside = [] if preset_below else [self.preset]  # or under the boxes: narrower
        row = W.HBox([label, grid, *beside], layout=W.Layout(align_items="center"))
        self.children = [row, *([self.preset] if preset_below else []), self.message]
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

    def show_value(self, M):
        """Show ``M`` in the boxes and the menu as the value, without calling anyone back.

        What an app does when it puts its last good matrix back.
        """
        M = self._to_matrix(M)
        self._value = M
        self._parsed = list(self._flat(M))
        self._show(M)
        self._sync_preset()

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
                f"<span {ink(ROLE['muted'])}>0</span>",
                layout=W.Layout(width=width, justify_content="center"),
            )
            cells.append(c)
        cells[-1].value = f"<span {ink(ROLE['muted'])}>1</span>"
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
