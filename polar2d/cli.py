"""What the command line accepts, and its ``lessons`` command.

The argument types of ``python -m polar2d animate`` (see :mod:`polar2d.__main__`):
presets by name or alias, typed matrices, bounded numbers. Each refuses bad text with
an ``argparse.ArgumentTypeError`` whose message is one line and never echoes a huge
argument back.

The subcommands' shared pieces (:func:`add_command`, :func:`add_force_option`,
:func:`check_output`), and the text a terminal of any encoding can show
(:func:`terminal_safe_output`).
"""

from __future__ import annotations

import argparse
import codecs
import contextlib
import io
import os
import re
import signal
import sys
from pathlib import Path

import numpy as np

from polar2d import entry, export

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
    f"Matrix format: {entry.MATRIX_GRAMMAR}. A 3x3 matrix is a homogeneous affine "
    '[[L, t], [0, 0, 1]]: "1,0,2;0,1,1;0,0,1" translates by (2, 1); its last row must be '
    f"0,0,1. Entries are at most {entry.MAX_ENTRY:g} in size, as in the apps."
)

# --------------------------------------------------------------------------- presets


def presets() -> dict[str, np.ndarray]:
    """The presets of the apps, ``polar2d.presets.PRESETS`` (name -> 2x2 end matrix)."""
    from polar2d.presets import PRESETS

    return {name: np.asarray(M, dtype=float) for name, M in PRESETS.items()}


def _normalise_name(name: str) -> str:
    # "rotation 90°", "Rotation_90", and "rotation 90deg" (what a terminal that cannot
    # show "°" prints, see terminal_safe_output) are one name
    name = re.sub(r"(?<=\d)\s*deg\b", "", name.lower())
    return re.sub(r"[\s_+°-]+", "", name)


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


def parse_matrix(text: str, name: str = "M") -> np.ndarray:
    """The type of ``--from`` and ``--to``: :func:`polar2d.entry.parse_matrix`, the one
    grammar of the command line, the apps and the deck (2x2, or 3x3 affine).

    Examples
    --------
    >>> parse_matrix("1,0;0,1")
    array([[1., 0.],
           [0., 1.]])
    >>> parse_matrix("[[0, -1], [1, 0]]").tolist()
    [[0.0, -1.0], [1.0, 0.0]]
    >>> parse_matrix("1/2 0; 0 1").tolist()
    [[0.5, 0.0], [0.0, 1.0]]
    >>> parse_matrix("1 2; 3", "M1")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: M1: row 2 has 1 entry and row 1 has 2; every row needs as many.
    """
    try:
        return entry.parse_matrix(text, name)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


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


# --------------------------------------------------------------------------- signals


class Interrupted(BaseException):
    """Raised by the SIGINT/SIGTERM handler; a BaseException, as KeyboardInterrupt is,
    so that no ``except Exception`` on the way swallows it."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def on_signal(signum, frame):
    # one interruption is enough: let the clean-up after it run undisturbed
    for s in SIGNALS:
        signal.signal(s, signal.SIG_IGN)
    raise Interrupted(signum)


SIGNALS = tuple(
    getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name)
)


# --------------------------------------------------------------------------- output

# What polar2d's own messages and help print, in ASCII for a terminal that cannot show
# it (PYTHONIOENCODING=ascii, a Windows pipe, a latin-1 console). Anything else, a file
# name for one, is printed as Python escapes it ("\\xfc" for "ü"): exact, if not pretty.
ASCII_SPELLING = {
    "°": "deg",
    "θ": "theta",
    "Θ": "Theta",
    "π": "pi",
    "−": "-",
    "–": "-",
    "—": "--",
    "…": "...",
    "×": "x",
    "·": "*",
    "→": "->",
    "≤": "<=",
    "≥": ">=",
    "≈": "~",
    "‘": "'",
    "’": "'",
    "“": '"',
    "”": '"',
    "ᵀ": "^T",
    "⁻": "^-",
    "¹": "1",
    "²": "^2",
    "à": "a",
    "é": "e",
    "✓": "ok",
    "✗": "x",
}
OUTPUT_ERRORS = "polar2d.spell"


def _spell(exc: UnicodeError):
    """The codec error handler ``polar2d.spell``: ASCII_SPELLING, else an escape."""
    if not isinstance(exc, UnicodeEncodeError):
        raise exc
    text = exc.object[exc.start : exc.end]
    out = "".join(
        ASCII_SPELLING.get(c) or c.encode("ascii", "backslashreplace").decode() for c in text
    )
    return out, exc.end


codecs.register_error(OUTPUT_ERRORS, _spell)


@contextlib.contextmanager
def terminal_safe_output():
    """While it lasts, what cannot be encoded on stdout and stderr is spelt out.

    A terminal that is not UTF-8 gets "rotation 90deg" for "rotation 90°" and "theta"
    for "θ" instead of a ``UnicodeEncodeError``; the streams' error handling is put back
    afterwards (the command line may run inside another program, a notebook say).
    """
    changed = []
    for stream in (sys.stdout, sys.stderr):
        if isinstance(stream, io.TextIOWrapper) and stream.errors != OUTPUT_ERRORS:
            with contextlib.suppress(ValueError, OSError):  # e.g. a closed stream
                changed.append((stream, stream.errors))
                stream.reconfigure(errors=OUTPUT_ERRORS)
    try:
        yield
    finally:
        for stream, errors in changed:
            with contextlib.suppress(ValueError, OSError):
                stream.reconfigure(errors=errors)


# --------------------------------------------------------------------------- subcommands


def add_command(sub, name: str, handler, **kwargs) -> argparse.ArgumentParser:
    """Add subcommand ``name``, run by ``handler(args)``, to the subcommands ``sub``.

    ``kwargs`` go to ``add_parser`` (``help``, ``description``...). The handler finds
    the subcommand's own parser in ``args.subparser``: its ``error`` names the command.
    """
    parser = sub.add_parser(name, **kwargs)
    parser.set_defaults(handler=handler, subparser=parser)
    return parser


def add_force_option(parser: argparse.ArgumentParser, help: str) -> None:
    """``--force`` / ``-f``: write over what is there."""
    parser.add_argument("--force", "-f", action="store_true", help=help)


def check_output(out: Path, force: bool, error, extensions=".gif or .html") -> None:
    """Refuse (through ``error``, one line) an output path that cannot be written."""
    where = shown(str(out), 80)
    if export.output_format(out) is None or (
        extensions == ".html" and export.output_format(out) != "html"
    ):
        error(f"--output {where} must end in {extensions} (the extension chooses the format)")
    try:
        name_max = os.pathconf(out.parent, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):
        name_max = 255
    if len(os.fsencode(out.name)) > name_max:
        error(f"the file name of --output {where} is too long (at most {name_max} bytes)")
    try:
        if out.is_dir():
            error(f"--output {where} is a directory")
        if not out.parent.is_dir():
            error(f"the folder of --output {where} does not exist")
        if out.exists() and not force:
            error(f"{where} exists; pass --force to overwrite it")
    except OSError as exc:
        error(f"cannot use --output {where}: {exc.strerror or exc}")
    if not os.access(out.parent, os.W_OK | os.X_OK):
        error(f"cannot write to the folder of --output {where} (permission denied)")
