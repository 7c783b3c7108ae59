"""``python -m polar2d page APP``: an app's self-contained HTML page, from the command line.

Every app of the registry (:data:`polar2d.apps.APPS`) has one: its scene at each step
of its own sweep (t, or theta for the knob), a slider that scrubs, a Play button, and
nothing loaded from the network (:meth:`polar2d.apps.base.App.save_html`).
``python -m polar2d page --list`` lists the apps.
"""

from __future__ import annotations

import argparse
import errno
import sys
from pathlib import Path

from polar2d.cli import (
    add_command,
    add_force_option,
    check_output,
    frame_count,
    number_in,
    shown,
)
from polar2d.export import MAX_FPS, MIN_FPS

__all__ = ["add_page_command"]


def add_page_command(sub) -> None:
    """Add ``page APP [-o FILE] [--frames N] [--fps F] [--force] [--list]``."""
    page = add_command(
        sub,
        "page",
        _cmd_page,
        help="write one app's self-contained HTML page (a slider and Play, no kernel)",
        description=(
            "Write the HTML page of one app: its picture at each step of its own sweep "
            "(t from 0 to 1, or θ for the knob explorer), a slider that scrubs and a Play "
            "button (an app with nothing to sweep gets its one picture). The page needs no "
            "kernel and loads nothing from the network. '--list' lists the apps."
        ),
    )
    page.add_argument("app", nargs="?", metavar="APP", help="the app's name (see --list)")
    page.add_argument("--list", action="store_true", help="list the apps and stop")
    page.add_argument("--output", "-o", type=Path, help="the page to write (default: APP.html)")
    page.add_argument(
        "--frames",
        type=frame_count,
        default=41,
        help="how many steps of the sweep (an even count is drawn with one more); 41",
    )
    page.add_argument(
        "--fps",
        type=number_in(MIN_FPS, MAX_FPS),
        default=20.0,
        help=f"frames per second when playing, from {MIN_FPS:g} to {MAX_FPS:g}; 20",
    )
    add_force_option(page, "overwrite the page")


def _cmd_page(args: argparse.Namespace) -> int:
    error = args.subparser.error
    from polar2d.apps import APPS  # the widget stack, only when a page is asked for

    if args.list:
        width = max(map(len, APPS))
        for name, cls in APPS.items():
            print(f"  {name:{width}}  {cls.title}: sweeps {cls.sweep_what}")
        return 0
    if args.app is None:
        error(f"name an app: one of {', '.join(APPS)}")
    if args.app not in APPS:
        error(f"no app {shown(args.app)}; the apps are {', '.join(APPS)}")
    out = args.output if args.output is not None else Path(f"{args.app}.html")
    check_output(out, args.force, error, extensions=".html")
    app = APPS[args.app].factory_function()()
    try:
        app.save_html(out, frames=args.frames, fps=args.fps)
    except OSError as exc:
        reason = exc.strerror or errno.errorcode.get(exc.errno or 0) or str(exc)
        print(
            f"polar2d page: error: cannot write {shown(str(out), 80)}: {reason}", file=sys.stderr
        )
        return 1
    n = len(app.sweep_frames(args.frames))
    if n == 1:  # nothing to sweep: the page is the picture, with no slider and no Play
        print(f"wrote {out} ({app.title}: one picture, it has nothing to sweep)")
    else:
        print(f"wrote {out} ({app.title}, {n} frames over {app.sweep_what})")
    return 0
