"""Typed matrices: four (or six) entry boxes and a preset menu.

Entries accept decimals, a decimal comma and fractions (:func:`polar2d.entry.parse_entry`).
A bad entry shows a one-line message under the boxes and the input keeps its last
good matrix; a matrix the pictures cannot take (:func:`polar2d.entry.matrix_message`)
is refused the same way, and so is one that a ``validate`` function refuses (e.g. a
singular end). :meth:`MatrixInput.refusal` says what the input would say of a matrix:
``App.apply`` asks it too. Entry boxes report a change when the student presses Enter
or leaves the box.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import ipywidgets as W
import numpy as np
import numpy.typing as npt

from ..controls import font, ink
from ..entry import entry_message, matrix_message, parse_entry
from ..linalg2 import SINGULAR_RTOL, det2, singular_kind, singular_ratio
from ..presets import PRESETS, TRS_PRESETS
from ..style import ROLE

__all__ = ["MatrixInput", "AffineInput", "singular_message", "matrix_refusal", "KEEPS"]

#: what an input says after refusing a matrix
KEEPS = "Still using the last good matrix."


def _num(x: float, digits: int = 6) -> str:
    """A float for an entry box: short, exact for simple numbers, no ``-0``."""
    x = float(x)
    if abs(x) < 1e-12:
        return "0"
    return f"{x:.{digits}g}"


def _menu_width(presets: Iterable[str]) -> str:
    """A preset menu wide enough for its longest name, beside the word "preset"."""
    longest = max(len("custom"), *(len(name) for name in presets))
    return f"{max(14.0, 6.0 + 0.6 * longest):.1f}em"


def matrix_refusal(
    key: str, shape: tuple[int, ...] = (2, 2)
) -> Callable[[npt.ArrayLike], str | None]:
    """``check(M)`` for :meth:`App.refuse <polar2d.apps.base.App.refuse>`: what a matrix
    input says of a matrix ``M`` for state ``key`` that is not a ``shape`` matrix the
    pictures take (:func:`polar2d.entry.matrix_message`; a 3x3 is any map of space), or
    None.

    >>> check = matrix_refusal("M")
    >>> check(np.eye(2)) is None, check([[1e7, 0], [0, 1]])[:36]
    (True, 'M has an entry of 1e+07, larger than')
    """

    def check(M: npt.ArrayLike) -> str | None:
        msg = matrix_message(M, key, [shape], affine=False)
        return None if msg is None else f"{msg} {KEEPS}"

    return check


def singular_message(M: npt.ArrayLike, name: str = "M") -> str | None:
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
    A = np.asarray(M, dtype=float)
    too_large = entry_message(A, name)  # what the command line refuses, too
    if too_large:
        return too_large
    kind = singular_kind(A)
    if kind == "zero":
        return f"{name} is the zero matrix: it squashes the F to a point. Try another matrix."
    if kind == "singular":
        L = A[..., :2, :2]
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

    _names: tuple[str, ...] = ("m11", "m12", "m21", "m22")
    _shape: tuple[int, int] = (2, 2)

    def __init__(
        self,
        value: npt.ArrayLike | None = None,
        description: str = "M",
        validate: Callable[[np.ndarray], str | None] | None = None,
        presets: Mapping[str, npt.ArrayLike] | None = None,
        big: bool = False,
        **kwargs: Any,
    ) -> None:
        preset_below = kwargs.pop("preset_below", False)
        super().__init__(**kwargs)
        self._big = bool(big)
        self.description = description
        self._validate = validate
        presets = PRESETS if presets is None else presets
        # the menu: the presets, and the identity (a natural start for interpolation)
        self._presets = {"identity": np.eye(self._shape[0]), **presets}
        self._callbacks: list[Callable[[np.ndarray], object]] = []
        self._quiet = False
        rows, cols = self._shape
        big = self._big
        width = "6.5em" if big else "4.8em"
        self.entries: list[W.Text] = []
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

    def _extra_cells(self, width: str) -> list[W.Widget]:
        return []

    def _to_matrix(self, M: npt.ArrayLike) -> np.ndarray:
        A = np.array(M, dtype=float)
        if A.shape != self._shape:
            raise ValueError(_said(matrix_message(A, self.description, [self._shape])))
        return A

    def _flat(self, M: npt.ArrayLike) -> np.ndarray:
        return np.asarray(M, dtype=float).ravel()

    def _from_flat(self, vals: Iterable[float | None]) -> np.ndarray:
        return np.array(list(vals), dtype=float).reshape(self._shape)

    # -- public
    @property
    def value(self) -> np.ndarray:
        return self._value.copy()

    def observe_value(self, callback: Callable[[np.ndarray], object]) -> None:
        """Call ``callback(M)`` with every new good matrix."""
        self._callbacks.append(callback)

    def set_value(self, M: npt.ArrayLike) -> bool:
        """Set the matrix (boxes and value); refused matrices give the message instead.

        Returns True when accepted.
        """
        refused = self.refusal(M)
        if refused:
            self._say(refused)
            return False
        A = self._to_matrix(M)
        self._parsed = list(self._flat(A))
        self._show(A)
        self._accept(A)
        self._sync_preset()
        return True

    def show_value(self, M: npt.ArrayLike) -> None:
        """Show ``M`` in the boxes and the menu as the value, without calling anyone back.

        What an app does when it puts its last good matrix back.
        """
        A = self._to_matrix(M)
        self._value = A
        self._parsed = list(self._flat(A))
        self._show(A)
        self._sync_preset()

    # -- internals
    def _say(self, text: str) -> None:
        self.message.value = html.escape(text, quote=False)

    def _check(self, M: npt.ArrayLike) -> str | None:
        A = np.asarray(M, dtype=float)
        msg = matrix_message(A, self.description, shapes=[self._shape])
        if msg is None and self._validate is not None:
            msg = self._validate(A)
        return msg

    def refusal(self, M: npt.ArrayLike) -> str | None:
        """The line this input shows when it refuses ``M`` (a matrix the pictures cannot
        take, or one its ``validate`` refuses), or None when it takes it."""
        try:
            A = self._to_matrix(M)
        except (ValueError, TypeError) as err:
            return f"{err}. {KEEPS}"
        msg = self._check(A)
        return None if msg is None else f"{msg} {KEEPS}"

    def _show(self, M: npt.ArrayLike) -> None:
        self._quiet = True
        try:
            for e, x in zip(self.entries, self._flat(M), strict=True):
                e.value = _num(x, 4)
        finally:
            self._quiet = False

    def _accept(self, M: npt.ArrayLike) -> bool:
        old = self._value
        self._value = np.array(M, dtype=float)
        self.message.value = ""
        for cb in list(self._callbacks):
            try:
                cb(self.value)
            except Exception as err:  # noqa: BLE001 - never a traceback in the app
                self._value = old
                self._say(f"Could not use this matrix ({type(err).__name__}: {err}). {KEEPS}")
                return False
        return True

    def _sync_preset(self) -> None:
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

    def _on_entry(self, change: dict[str, Any]) -> None:
        if self._quiet:
            return
        try:
            i = self.entries.index(change["owner"])
            value, err = parse_entry(change["new"], self._names[i])
            self._parsed[i] = value
            if err:
                self._say(f"{err} {KEEPS}")
                return
            bad = [n for n, v in zip(self._names, self._parsed, strict=True) if v is None]
            if bad:
                self._say(f"{', '.join(bad)} still not a number. {KEEPS}")
                return
            M = self._from_flat(self._parsed)
            msg = self._check(M)
            if msg:
                self._say(f"{msg} {KEEPS}")
                return
            self._accept(M)
            self._sync_preset()
        except Exception as err:  # noqa: BLE001
            self._say(f"Could not read the entries ({err}). {KEEPS}")

    def _on_preset(self, change: dict[str, Any]) -> None:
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

    def _extra_cells(self, width: str) -> list[W.Widget]:
        cells = []
        for _ in range(3):
            c = W.HTML(
                f"<span {ink(ROLE['muted'])}>0</span>",
                layout=W.Layout(width=width, justify_content="center"),
            )
            cells.append(c)
        cells[-1].value = f"<span {ink(ROLE['muted'])}>1</span>"
        return cells

    def __init__(
        self,
        value: npt.ArrayLike | None = None,
        description: str = "A",
        validate: Callable[[np.ndarray], str | None] | None = None,
        presets: Mapping[str, npt.ArrayLike] | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(
            value=np.eye(3) if value is None else value,
            description=description,
            validate=validate,
            presets=TRS_PRESETS if presets is None else presets,
            **kwargs,
        )

    def _to_matrix(self, M: npt.ArrayLike) -> np.ndarray:
        A = np.array(M, dtype=float)
        if A.shape == (2, 2):
            B = np.eye(3)
            B[:2, :2] = A
            A = B
        if A.shape != (3, 3):
            raise ValueError(_said(matrix_message(A, self.description, [(3, 3)])))
        if np.isfinite(A).all():  # not affine? (a non-finite entry is _check's to say)
            msg = matrix_message(A, self.description, [(3, 3)], max_entry=None)
            if msg:
                raise ValueError(msg)
        return A

    def _flat(self, M: npt.ArrayLike) -> np.ndarray:
        return np.asarray(M, dtype=float)[:2, :].ravel()

    def _from_flat(self, vals: Iterable[float | None]) -> np.ndarray:
        A = np.eye(3)
        A[:2, :] = np.array(list(vals), dtype=float).reshape(2, 3)
        return A


def _said(message: str | None) -> str:
    """A refusal's message without its full stop (a ValueError's text)."""
    return (message or "").rstrip(".")
