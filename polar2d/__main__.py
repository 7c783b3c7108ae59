"""Command line for polar2d: export an animation, or copy the lessons into a folder.

``python -m polar2d animate`` exports a GIF or an HTML page. The animation shows the
naive entrywise interpolation ``(1 - t) M0 + t M1`` next to the polar interpolation
(angle on the shortest arc, stretch lerped) of the same two matrices, one frame per
value of ``t``. The frames are drawn and written by :mod:`polar2d.export`; this module
reads the command line and reports. ``python -m polar2d lessons DIR`` copies the
notebooks into DIR (:mod:`polar2d.cli`).

Every refusal is one line on stderr and a non-zero exit status: 2 for a usage error
(found before anything is drawn), 1 when the file cannot be written, 128 + the
signal number when interrupted (130 for Ctrl-C, 143 for SIGTERM); an interrupted
export leaves no file behind, and existing lessons are overwritten only with --force.

Examples
--------
.. code-block:: console

    $ python -m polar2d animate                       # rotation 90° preset
    $ python -m polar2d animate --preset rot180 --frames 61 --fps 30
    $ python -m polar2d animate --from "1,0;0,1" --to "0,-1;1,0" -o quarter_turn.gif
    $ python -m polar2d animate --to "2,-1,3;1,2,0;0,0,1" --force   # 3x3 affine
    $ python -m polar2d animate --preset rot180 -o half_turn.html     # a web page
    $ python -m polar2d lessons my-lessons && jupyter lab my-lessons
"""

from __future__ import annotations

import argparse
import errno
import functools
import signal
import sys
import textwrap
from pathlib import Path

import numpy as np

from polar2d import __version__, export
from polar2d.affine import to_homogeneous
from polar2d.cli import (
    MATRIX_FORMAT,
    PRESET_ALIASES,
    SIGNALS,
    Interrupted,
    add_command,
    add_force_option,
    check_output,
    frame_count,
    join_negative_matrices,
    number_in,
    on_signal,
    parse_matrix,
    presets,
    resolve_preset,
    shown,
    terminal_safe_output,
)
from polar2d.cli_lessons import add_lessons_command
from polar2d.cli_page import add_page_command

__all__ = ["PRESET_ALIASES", "build_parser", "main", "parse_matrix", "resolve_preset"]

DEFAULT_PRESET = "rotation 90°"
DEFAULT_OUTPUT = "polar2d_interpolation.gif"
DEFAULT_FRAMES = 41  # odd, so that t = 0.5 is a frame

EPILOG = """\
examples:
  python -m polar2d animate
      rotation 90° preset (identity -> quarter turn), 41 frames at 20 fps,
      written to polar2d_interpolation.gif
  python -m polar2d animate --preset rot180 --frames 61 --fps 30 -o half_turn.gif
      a half turn: the lerp side collapses to a point halfway (t = 0.5, the
      middle frame)
  python -m polar2d animate --preset rot180 -o half_turn.html
      the same as one web page (slider and play button) that opens in any
      browser, with no Python and no network
  python -m polar2d animate --from "1,0;0,1" --to "0,-1;1,0" --force
      two matrices typed out (overwrites an existing GIF)
  python -m polar2d animate --to "0,-2,3;2,0,1;0,0,1" --shape grid
      a 3x3 affine end (rotate, scale by 2, translate), drawn on a grid

presets (use the quoted name or the ASCII alias):
{presets}

exit status: 0 when the file is written; 2 for a usage error; 1 when the file
cannot be written; 130 (Ctrl-C) or 143 (SIGTERM) when interrupted. A failed or
interrupted export leaves no file behind and an existing file untouched.
"""


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are a single line on stderr (exit status 2)."""

    def error(self, message: str):  # noqa: D401 - argparse API
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


# --------------------------------------------------------------------------- parser


def _range_option(parser, flag, lo, hi, default, what, more):
    """An option that takes a number from ``lo`` to ``hi``; its help says so after ``what``."""
    parser.add_argument(
        flag,
        type=number_in(lo, hi),
        default=default,
        help=f"{what}, from {lo:g} to {hi:g}{more}",
    )


def build_parser() -> argparse.ArgumentParser:
    """The ``polar2d`` argument parser (subcommand ``animate``)."""
    parser = _Parser(
        prog="polar2d",
        description=textwrap.fill(
            "polar2d: lessons on the 2D polar decomposition. The command line exports "
            "animations for slides, and copies the lessons (Jupyter notebooks) into a "
            "folder of yours.",
            79,
        ),
        epilog=(
            "examples: python -m polar2d animate --preset rot90 -o quarter_turn.gif\n"
            "          python -m polar2d lessons my-lessons\n"
            "Run 'python -m polar2d animate --help' for every option, the matrix format "
            "and the presets."
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--version",
        action="version",
        version=f"polar2d {__version__}",
        help="print the version of polar2d and stop",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    try:
        preset_lines = "\n".join(
            f"  {name!r:24} " + ", ".join(a for a, n in PRESET_ALIASES.items() if n == name)
            for name in presets()
        )
    except Exception as exc:  # a broken presets module: the help still works
        preset_lines = f"  (presets unavailable: {exc})"
    animate = add_command(
        sub,
        "animate",
        _cmd_animate,
        help="write a GIF or an HTML page of naive lerp vs polar interpolation",
        description="\n\n".join(
            textwrap.fill(par, 79)
            for par in (
                "Write a GIF, or one self-contained HTML page with a t slider and a "
                "play button (chosen by the extension of --output): on the left the "
                "naive entrywise interpolation "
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
        type=functools.partial(parse_matrix, name="M1"),
        metavar="MATRIX",
        help='end matrix M1, e.g. "0,-1;1,0" (2x2) or "0,-1,2;1,0,0;0,0,1" (3x3 affine)',
    )
    animate.add_argument(
        "--from",
        dest="M0",
        type=functools.partial(parse_matrix, name="M0"),
        metavar="MATRIX",
        help='start matrix M0, used with --to (default: the identity), e.g. "1,0;0,1"',
    )
    animate.add_argument(
        "--frames",
        "-n",
        type=frame_count,
        default=DEFAULT_FRAMES,
        help=(
            "number of frames, t evenly spaced from 0 to 1 inclusive, from 2 to "
            f"{export.MAX_FRAMES}; an even number gets one frame more, so that t = 0.5 "
            f"is drawn (default: {DEFAULT_FRAMES})"
        ),
    )
    _range_option(
        animate,
        "--fps",
        export.MIN_FPS,
        export.MAX_FPS,
        20.0,
        "frames per second",
        f" (default: 20, so {DEFAULT_FRAMES} frames last about 2 s)",
    )
    animate.add_argument(
        "--hold",
        type=number_in(0.0, export.MAX_HOLD, " seconds"),
        default=0.5,
        metavar="SECONDS",
        help=(
            "how long the first and the last frame stay up, so that a looping "
            f"animation does not jump, from 0 to {export.MAX_HOLD:g} (default: 0.5)"
        ),
    )
    animate.add_argument(
        "--output",
        "-o",
        type=Path,
        default=Path(DEFAULT_OUTPUT),
        metavar="PATH",
        help=(
            f"file to write (default: {DEFAULT_OUTPUT}); the extension picks the format: "
            ".gif, or .html for one self-contained web page with a t slider and a play "
            "button that needs no Python and no network"
        ),
    )
    add_force_option(
        animate, "overwrite PATH if it exists (without it, an existing file is left alone)"
    )
    animate.add_argument(
        "--shape",
        choices=("letter", "grid", "circle"),
        default="letter",
        help="what the matrices act on: the letter F, a grid or a circle (default: letter)",
    )
    _range_option(
        animate,
        "--dpi",
        export.MIN_DPI,
        export.MAX_DPI,
        100.0,
        "resolution in dots per inch",
        "; the picture is 8 x 3.2 inches (default: 100)",
    )
    animate.add_argument(
        "--presentation",
        action="store_true",
        help="large fonts and thick lines, as in the lecture demo (for projected slides)",
    )
    add_lessons_command(sub)
    add_page_command(sub)
    return parser


# --------------------------------------------------------------------------- animate


def _ends(args: argparse.Namespace, error) -> tuple[np.ndarray, np.ndarray, str]:
    """The two end matrices the arguments ask for, and how to say where they came from."""
    if args.M0 is not None and args.M1 is None:
        error("--from needs --to (the end matrix)")
    if args.M1 is not None:
        M0 = np.eye(args.M1.shape[0]) if args.M0 is None else args.M0
        return M0, args.M1, "the matrices given"
    name = DEFAULT_PRESET if args.preset is None else args.preset
    known_presets = presets()
    try:
        name = resolve_preset(name)
    except KeyError:
        alias = {n: a for a, n in reversed(PRESET_ALIASES.items())}
        known = ", ".join(
            f"{n!r} ({alias[n]})" if alias.get(n, n) != n else repr(n) for n in known_presets
        )
        error(f"unknown preset {shown(args.preset)}; choose one of {known}")
    return np.eye(2), known_presets[name], f"preset {name!r}"


def _caption(M0: np.ndarray, M1: np.ndarray, what: str) -> str:
    def rows(M):
        return "; ".join(", ".join(f"{v:g}" for v in row) for row in M)

    return (
        f"From M0 = [{rows(M0)}] to M1 = [{rows(M1)}] ({what}). Left: the naive "
        "entrywise interpolation (1−t) M0 + t M1, which shrinks the shape. Right: the "
        "polar interpolation (rotation angle on the shortest arc, stretch S lerped), "
        "which keeps its size. Far right: the area scale det M(t) of both."
    )


def _cmd_animate(args: argparse.Namespace) -> int:
    error = args.subparser.error
    M0, M1, what = _ends(args, error)
    if M0.shape != M1.shape:  # one 2x2 linear map and one 3x3 affine: compare as affine
        M0, M1 = (M if M.shape == (3, 3) else to_homogeneous(M) for M in (M0, M1))
    out = args.output
    check_output(out, args.force, error)
    try:
        n = export.export_animation(
            M0,
            M1,
            out,
            frames=args.frames,
            fps=args.fps,
            shape=args.shape,
            dpi=args.dpi,
            presentation=args.presentation,
            hold=args.hold,
            title=f"Naive lerp vs polar interpolation: {what}",
            caption=_caption(M0, M1, what),
        )
    except ValueError as exc:  # polar2d's validation, e.g. a bad affine matrix
        error(str(exc).splitlines()[0])
    except OSError as exc:
        reason = exc.strerror or errno.errorcode.get(exc.errno or 0) or str(exc)
        _fail(f"cannot write {shown(str(out), 80)}: {reason}")
        return 1
    except MemoryError:
        _fail("out of memory; ask for fewer frames (--frames) or a lower --dpi")
        return 1
    more = ", one more than asked so that t = 0.5 is drawn" if n != args.frames else ""
    print(f"wrote {out} ({n} frames{more}, at {args.fps:g} fps, {what})")
    return 0


def _fail(message: str) -> None:
    print(f"polar2d animate: error: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m polar2d`` and the ``polar2d`` console script.

    Returns the exit status (0 on success); usage errors exit with status 2 through
    argparse.
    """
    old = {}
    try:
        for s in SIGNALS:
            if signal.getsignal(s) is not signal.SIG_IGN:  # e.g. nohup: leave it ignored
                old[s] = signal.signal(s, on_signal)
    except ValueError:  # not the main thread: leave the signals alone
        pass
    try:
        with terminal_safe_output():  # no UnicodeEncodeError on a terminal that is not UTF-8
            parser = build_parser()
            argv = sys.argv[1:] if argv is None else list(argv)
            args = parser.parse_args(join_negative_matrices(argv))
            if args.command is None:
                parser.print_help(sys.stderr)
                return 2
            return args.handler(args)
    except (Interrupted, KeyboardInterrupt) as exc:
        signum = getattr(exc, "signum", signal.SIGINT)
        print(
            f"polar2d: interrupted ({signal.Signals(signum).name}); nothing written",
            file=sys.stderr,
        )
        return 128 + signum
    finally:
        for s, handler in old.items():
            signal.signal(s, handler)


if __name__ == "__main__":
    sys.exit(main())
