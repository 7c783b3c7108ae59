"""Command line for polar2d: ``python -m polar2d animate`` exports a GIF for slides.

The GIF shows the naive entrywise interpolation ``(1 - t) M0 + t M1`` next to the
polar interpolation (angle on the shortest arc, stretch lerped) of the same two
matrices, one frame per value of ``t``.

Examples
--------
.. code-block:: console

    $ python -m polar2d animate                       # rotation 90° preset
    $ python -m polar2d animate --preset rot180 --frames 60 --fps 30
    $ python -m polar2d animate --from "1,0;0,1" --to "0,-1;1,0" -o quarter_turn.gif
    $ python -m polar2d animate --to "2,-1,3;1,2,0;0,0,1" --force   # 3x3 affine
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import tempfile
import textwrap
from pathlib import Path

import numpy as np

DEFAULT_PRESET = "rotation 90°"
DEFAULT_OUTPUT = "polar2d_interpolation.gif"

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
    '"1,0,2;0,1,1;0,0,1" translates by (2, 1); its last row must be 0,0,1.'
)

MATRIX_HINT = 'rows separated by ";", entries by ",", e.g. "0,-1;1,0"'

EPILOG = """\
examples:
  python -m polar2d animate
      rotation 90° preset (identity -> quarter turn), 40 frames at 20 fps,
      written to polar2d_interpolation.gif
  python -m polar2d animate --preset rot180 --frames 60 --fps 30 -o half_turn.gif
      a half turn: the lerp side collapses to a point halfway
  python -m polar2d animate --from "1,0;0,1" --to "0,-1;1,0" --force
      two matrices typed out (overwrites an existing GIF)
  python -m polar2d animate --to "0,-2,3;2,0,1;0,0,1" --shape grid
      a 3x3 affine end (rotate, scale by 2, translate), drawn on a grid

presets (use the quoted name or the ASCII alias):
{presets}
"""


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are a single line on stderr (exit status 2)."""

    def error(self, message: str):  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


# --------------------------------------------------------------------------- presets


def _presets() -> dict[str, np.ndarray]:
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
    presets = _presets()
    if name in presets:
        return name
    by_key = {_normalise_name(n): n for n in presets}
    by_key.update({_normalise_name(a): n for a, n in PRESET_ALIASES.items() if n in presets})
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
    if M.shape == (3, 3) and not np.array_equal(M[2], [0.0, 0.0, 1.0]):
        raise argparse.ArgumentTypeError(
            f"{text!r}: the last row of a 3x3 affine matrix must be 0,0,1 "
            f"(got {','.join(f'{v:g}' for v in M[2])})"
        )
    return M


def _as_affine(M: np.ndarray) -> np.ndarray:
    """Embed a 2x2 linear map in a 3x3 homogeneous matrix (3x3 passes through)."""
    if M.shape == (3, 3):
        return M
    A = np.eye(3)
    A[:2, :2] = M
    return A


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if n < 2:
        raise argparse.ArgumentTypeError(f"{n} is too few; need at least 2 frames")
    return n


def _positive_float(text: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not (np.isfinite(x) and x > 0):
        raise argparse.ArgumentTypeError(f"{text!r} must be a positive number")
    return x


# --------------------------------------------------------------------------- parser


def build_parser() -> argparse.ArgumentParser:
    """The ``polar2d`` argument parser (subcommand ``animate``)."""
    parser = _Parser(
        prog="polar2d",
        description=textwrap.fill(
            "polar2d: lessons on the 2D polar decomposition. The command line exports "
            "animations for slides; the lessons themselves are the notebooks "
            "(make lab).",
            79,
        ),
        epilog=(
            "example: python -m polar2d animate --preset rot90 -o quarter_turn.gif\n"
            "Run 'python -m polar2d animate --help' for every option, the matrix format "
            "and the presets."
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    try:
        preset_lines = "\n".join(
            f"  {name!r:24} " + ", ".join(a for a, n in PRESET_ALIASES.items() if n == name)
            for name in _presets()
        )
    except Exception as exc:  # widgets missing: the help still works
        preset_lines = f"  (presets unavailable: {exc})"
    animate = sub.add_parser(
        "animate",
        help="write a GIF of naive lerp vs polar interpolation, side by side",
        description="\n\n".join(
            textwrap.fill(par, 79)
            for par in (
                "Write a GIF: on the left the naive entrywise interpolation "
                "(1-t) M0 + t M1, on the right the polar interpolation (rotation angle "
                "on the shortest arc, symmetric stretch and translation lerped), and "
                "the area scale det M(t) of both, for t from 0 to 1. The ends are a "
                "preset (from the identity to the preset's matrix) or two matrices "
                "typed with --from/--to.",
                MATRIX_FORMAT,
            )
        ),
        epilog=EPILOG.format(presets=preset_lines),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    ends = animate.add_mutually_exclusive_group()
    ends.add_argument(
        "--preset",
        "-p",
        metavar="NAME",
        help=(
            'animate from the identity to this preset\'s matrix, e.g. "rotation 90°" '
            f"or its alias rot90 (default: {DEFAULT_PRESET!r}); see the list below"
        ),
    )
    ends.add_argument(
        "--to",
        dest="M1",
        type=parse_matrix,
        metavar="MATRIX",
        help='end matrix M1, e.g. "0,-1;1,0" (2x2) or "0,-1,2;1,0,0;0,0,1" (3x3 affine)',
    )
    animate.add_argument(
        "--from",
        dest="M0",
        type=parse_matrix,
        metavar="MATRIX",
        help='start matrix M0, used with --to (default: the identity), e.g. "1,0;0,1"',
    )
    animate.add_argument(
        "--frames",
        "-n",
        type=_positive_int,
        default=40,
        help="number of frames, t evenly spaced from 0 to 1 inclusive (default: 40)",
    )
    animate.add_argument(
        "--fps",
        type=_positive_float,
        default=20.0,
        help="frames per second of the GIF (default: 20, so 40 frames last 2 s)",
    )
    animate.add_argument(
        "--output",
        "-o",
        type=Path,
        default=Path(DEFAULT_OUTPUT),
        metavar="PATH",
        help=f"GIF file to write (default: {DEFAULT_OUTPUT}); must end in .gif",
    )
    animate.add_argument(
        "--force",
        "-f",
        action="store_true",
        help="overwrite PATH if it exists (without it, an existing file is left alone)",
    )
    animate.add_argument(
        "--shape",
        choices=("letter", "grid", "circle"),
        default="letter",
        help="what the matrices act on: the letter F, a grid or a circle (default: letter)",
    )
    animate.add_argument(
        "--dpi",
        type=_positive_float,
        default=100.0,
        help=(
            "resolution in dots per inch; the figure is 8 x 3.6 inches (larger with "
            "--presentation) (default: 100)"
        ),
    )
    animate.add_argument(
        "--presentation",
        action="store_true",
        help="large fonts and thick lines, as in the lecture demo (for projected slides)",
    )
    animate.set_defaults(handler=_cmd_animate, subparser=animate)
    return parser


# --------------------------------------------------------------------------- animate


def _interp_figure(M0: np.ndarray, M1: np.ndarray, shape: str):
    """The interpolation explorer's side-by-side figure, on an Agg canvas."""
    from polar2d.plotting import InterpFigure

    return InterpFigure(M0, M1, 0.0, shape=shape, canvas="agg")


def write_animation(
    M0: np.ndarray,
    M1: np.ndarray,
    output: Path,
    frames: int = 40,
    fps: float = 20.0,
    shape: str = "letter",
    dpi: float = 100.0,
    presentation: bool = False,
) -> Path:
    """Write the lerp-vs-polar GIF of ``M0 -> M1`` to ``output`` (replacing it).

    The file is written to a temporary name next to ``output`` and moved into place
    at the end, so a failure never leaves a half-written GIF behind.
    """
    import matplotlib

    matplotlib.use("Agg", force=True)  # a file export needs no display, whatever MPLBACKEND says
    from matplotlib.animation import PillowWriter

    from polar2d import plotting

    old = plotting.set_presentation(presentation)
    try:
        view = _interp_figure(M0, M1, shape)
    finally:
        plotting.set_presentation(old)
    output = Path(output)
    fd, tmp = tempfile.mkstemp(suffix=".gif", prefix=".polar2d-", dir=output.parent or ".")
    os.close(fd)
    try:
        writer = PillowWriter(fps=fps)
        with writer.saving(view.fig, tmp, dpi=dpi):
            for t in np.linspace(0.0, 1.0, frames):
                view.update(t=float(t))
                writer.grab_frame()
        # mkstemp makes the file private (0600); give it the permissions of a new file
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, output)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return output


def _cmd_animate(args: argparse.Namespace) -> int:
    error = args.subparser.error
    if args.M0 is not None and args.M1 is None:
        error("--from needs --to (the end matrix)")
    if args.M1 is not None:
        M0 = np.eye(args.M1.shape[0]) if args.M0 is None else args.M0
        M1 = args.M1
        what = "the matrices given"
    else:
        name = args.preset or DEFAULT_PRESET
        try:
            presets = _presets()
            name = resolve_preset(name)
        except KeyError:
            alias = {n: a for a, n in reversed(PRESET_ALIASES.items())}
            known = ", ".join(
                f"{n!r} ({alias[n]})" if alias.get(n, n) != n else repr(n) for n in presets
            )
            error(f"unknown preset {args.preset!r}; choose one of {known}")
        M0, M1 = np.eye(2), presets[name]
        what = f"preset {name!r}"
    if M0.shape != M1.shape:  # one 2x2 linear map and one 3x3 affine: compare as affine
        M0, M1 = _as_affine(M0), _as_affine(M1)

    out = args.output
    if out.suffix.lower() != ".gif":
        error(f"--output {str(out)!r} must end in .gif")
    if out.is_dir():
        error(f"--output {str(out)!r} is a directory")
    if not out.parent.is_dir():
        error(f"the folder of --output {str(out)!r} does not exist")
    if out.exists() and not args.force:
        error(f"{str(out)!r} exists; pass --force to overwrite it")

    try:
        write_animation(
            M0, M1, out, args.frames, args.fps, args.shape, args.dpi, args.presentation
        )
    except ValueError as exc:  # polar2d's validation, e.g. a bad affine matrix
        error(str(exc).splitlines()[0])
    print(f"wrote {out} ({args.frames} frames at {args.fps:g} fps, {what})")
    return 0


_MATRIX_OPTIONS = ("--from", "--to")
_SHORT_OPTIONS = ("-h", "-p", "-n", "-o", "-f")


def _join_negative_matrices(argv: list[str]) -> list[str]:
    """``--to "-1,0;0,-1"`` -> ``--to=-1,0;0,-1``.

    argparse takes a value that starts with ``-`` (and is not a plain number) for an
    option, so a matrix whose first entry is negative would need the ``=`` form.

    >>> _join_negative_matrices(["animate", "--to", "-1,0;0,-1", "--force"])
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


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m polar2d`` and the ``polar2d`` console script.

    Returns the exit status (0 on success); usage errors exit with status 2 through
    argparse.
    """
    parser = build_parser()
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parser.parse_args(_join_negative_matrices(argv))
    if args.command is None:
        parser.print_help(sys.stderr)
        return 2
    return args.handler(args)


if __name__ == "__main__":
    sys.exit(main())
