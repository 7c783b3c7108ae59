"""What the command line accepts: presets by name or alias, typed matrices, bounded numbers.

The argument types of ``python -m polar2d animate`` (see :mod:`polar2d.__main__`).
Each refuses bad text with an ``argparse.ArgumentTypeError`` whose message is one line
and never echoes a huge argument back.
"""

from __future__ import annotations

import argparse
import re

import numpy as np

from polar2d import export

# ASCII names accepted for the presets of polar2d.presets.PRESETS (whose names contain
# "°" and spaces, awkward to type in a shell).
PRESET_ALIASES = {
    "rot90": "rotation 90°",
    "rotation90": "rotation 90°",
    "rot180": "rotation 180°",
    "rotation180": "rotation 180°",
    "stretch": "rotation + stretch",
    "rotstretch": "rotation + stretch",
    "shear": "shear",
    "reflection": "reflection",
    "reflect": "reflection",
    "degenerate": "degenerate knob",
    "near-singular": "near-singular",
    "nearsingular": "near-singular",
}

MATRIX_FORMAT = (
    "Matrix format: rows separated by ';', entries by ',' or spaces, e.g. "
    '"1,0;0,1" (identity), "0 -1; 1 0" (rotation by 90°), or numpy style '
    '"[[0,-1],[1,0]]". A 3x3 matrix is a homogeneous affine [[L, t], [0, 0, 1]]: '
    '"1,0,2;0,1,1;0,0,1" translates by (2, 1); its last row must be 0,0,1. Entries '
    f"are at most {export.MAX_ENTRY:g} in size, as in the apps."
)

MATRIX_HINT = 'rows separated by ";", entries by ",", e.g. "0,-1;1,0"'

# --------------------------------------------------------------------------- presets


def presets() -> dict[str, np.ndarray]:
    """The presets of the apps, ``polar2d.presets.PRESETS`` (name -> 2x2 end matrix)."""
    from polar2d.presets import PRESETS

    return {name: np.asarray(M, dtype=float) for name, M in PRESETS.items()}


def _normalise_name(name: str) -> str:
    return re.sub(r"[\s_+°-]+", "", name.lower())


def resolve_preset(name: str) -> str:
    """Return the preset name that ``name`` (exact, case-insensitive or alias) means.

    Raises
    ------
    KeyError
        When ``name`` matches no preset.
    """
    known = presets()
    if name in known:
        return name
    by_key = {_normalise_name(n): n for n in known}
    by_key.update({_normalise_name(a): n for a, n in PRESET_ALIASES.items() if n in known})
    try:
        return by_key[_normalise_name(name)]
    except KeyError:
        raise KeyError(name) from None


# --------------------------------------------------------------------------- matrices


def parse_matrix(text: str) -> np.ndarray:
    """Parse ``"a,b;c,d"`` (or 3x3, or ``"[[a,b],[c,d]]"``) into a float array.

    Examples
    --------
    >>> parse_matrix("1,0;0,1")
    array([[1., 0.],
           [0., 1.]])
    >>> parse_matrix("[[0, -1], [1, 0]]").tolist()
    [[0.0, -1.0], [1.0, 0.0]]
    >>> parse_matrix("1 2; 3")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: rows have different lengths in '1 2; 3' (row 2 has 1 ...
    """
    flat = text.replace("],", ";").replace("[", "").replace("]", "").strip()
    rows = [r.strip() for r in flat.split(";")]
    if rows and rows[-1] == "":  # allow a trailing ';'
        rows = rows[:-1]
    if not rows or any(r == "" for r in rows):
        raise argparse.ArgumentTypeError(f"empty row in {text!r}; write {MATRIX_HINT}")
    values = []
    for i, row in enumerate(rows, 1):
        entries = [e for e in re.split(r"[,\s]+", row) if e]
        try:
            values.append([float(e) for e in entries])
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"row {i} of {text!r} has a non-number; write {MATRIX_HINT}"
            ) from None
        if len(values[-1]) != len(values[0]):
            raise argparse.ArgumentTypeError(
                f"rows have different lengths in {text!r} "
                f"(row {i} has {len(values[-1])} entries, row 1 has {len(values[0])})"
            )
    M = np.array(values, dtype=float)
    if M.shape not in ((2, 2), (3, 3)):
        raise argparse.ArgumentTypeError(
            f"{text!r} is {M.shape[0]}x{M.shape[1]}; expected 2x2 or 3x3 ({MATRIX_HINT})"
        )
    if not np.all(np.isfinite(M)):
        raise argparse.ArgumentTypeError(f"{text!r} has a NaN or infinite entry")
    too_large = export.entry_message(M, shown(text))  # what the apps' inputs take, too
    if too_large:
        raise argparse.ArgumentTypeError(too_large)
    if M.shape == (3, 3) and not np.array_equal(M[2], [0.0, 0.0, 1.0]):
        raise argparse.ArgumentTypeError(
            f"{text!r}: the last row of a 3x3 affine matrix must be 0,0,1 "
            f"(got {','.join(f'{v:g}' for v in M[2])})"
        )
    return M


def shown(text: str, limit: int = 40) -> str:
    """``text`` quoted for a message, cut short if long (never echo a huge argument)."""
    return repr(text) if len(text) <= limit else repr(text[:limit]) + f"... ({len(text)} chars)"


def frame_count(text: str) -> int:
    try:
        n = int(text) if len(text) <= 100 else None
    except ValueError:
        n = None
    if n is None:
        raise argparse.ArgumentTypeError(
            f"{shown(text)} is not a whole number from 2 to {export.MAX_FRAMES}"
        )
    if n < 2:
        raise argparse.ArgumentTypeError(f"{n} is too few; need at least 2 frames")
    if n > export.MAX_FRAMES:
        raise argparse.ArgumentTypeError(f"{n} is too many; at most {export.MAX_FRAMES} frames")
    return n


def number_in(low: float, high: float, unit: str = ""):
    """An argparse type: a float from ``low`` to ``high`` inclusive."""

    def parse(text: str) -> float:
        try:
            x = float(text) if len(text) <= 100 else float("nan")
        except ValueError:
            raise argparse.ArgumentTypeError(f"{shown(text)} is not a number") from None
        if not low <= x <= high:  # NaN fails too
            what = "a positive number" if low > 0 else "a number"
            raise argparse.ArgumentTypeError(
                f"{shown(text)} is out of range; must be {what} from {low:g} to {high:g}{unit}"
            )
        return x

    return parse


_MATRIX_OPTIONS = ("--from", "--to")
_SHORT_OPTIONS = ("-h", "-p", "-n", "-o", "-f")


def join_negative_matrices(argv: list[str]) -> list[str]:
    """``--to "-1,0;0,-1"`` -> ``--to=-1,0;0,-1``.

    argparse takes a value that starts with ``-`` (and is not a plain number) for an
    option, so a matrix whose first entry is negative would need the ``=`` form.

    >>> join_negative_matrices(["animate", "--to", "-1,0;0,-1", "--force"])
    ['animate', '--to=-1,0;0,-1', '--force']
    """
    out: list[str] = []
    i = 0
    while i < len(argv):
        arg = argv[i]
        nxt = argv[i + 1] if i + 1 < len(argv) else None
        if (
            arg in _MATRIX_OPTIONS
            and nxt is not None
            and nxt.startswith("-")
            and not nxt.startswith("--")
            and nxt not in _SHORT_OPTIONS
        ):
            out.append(f"{arg}={nxt}")
            i += 2
        else:
            out.append(arg)
            i += 1
    return out
