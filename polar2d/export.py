"""Export the lerp-vs-polar animation to a file: a GIF, or one self-contained HTML page.

Both formats show the same frames: on the left the naive entrywise interpolation
``(1 - t) M0 + t M1``, on the right the polar interpolation of the same two matrices,
and the area scale ``det M(t)`` of both. Frames are drawn one at a time and written
to the file as they are drawn (never all held in memory), into a temporary file next
to the output that replaces the output only once it is complete.

All drawing goes through :func:`render_frame_figure`: the interpolation explorer's
scene painted by the matplotlib painter (:mod:`polar2d.paint.mpl`).

Examples
--------
>>> frame_times(5).tolist()
[0.0, 0.25, 0.5, 0.75, 1.0]
>>> len(frame_times(4)), 0.5 in frame_times(4)  # an even count gets one more frame
(5, True)
"""

from __future__ import annotations

import base64
import contextlib
import io
import os
import signal
import tempfile
from collections.abc import Callable, Generator, Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from polar2d._html_player import html_page
from polar2d.entry import entry_message  # the rules of what is drawn

if TYPE_CHECKING:
    from polar2d.paint.mpl import SceneFigure

# Bounds of what an export may ask for: a few minutes of drawing and a file that
# still opens on a course page. The picture is FIGURE_WIDTH inches wide (aspect 2.5).
FIGURE_WIDTH = 8.0
MAX_FRAMES = 600  # frames asked for (an even count is drawn with one more, see frame_times)
MIN_DPI, MAX_DPI = 30.0, 300.0  # 240 x 96 px .. 2400 x 960 px
MIN_FPS, MAX_FPS = 0.1, 50.0  # a GIF frame lasts a whole number of 1/100 s: 2 .. 1000
MAX_HOLD = 10.0  # seconds the first and the last frame stay up

#: an app's HTML page shows its scene at this fraction of its pixels (1800 -> 1200 wide)
APP_PAGE_SCALE = 2.0 / 3.0

# Output format by file extension.
FORMATS = {".gif": "gif", ".html": "html", ".htm": "html"}


def frame_times(frames: int) -> np.ndarray:
    """The values of ``t`` drawn: evenly spaced from 0 to 1, always including 0.5.

    An even ``frames`` cannot hit ``t = 0.5`` (the collapse of the half turn), so it
    is drawn with one frame more.
    """
    n = int(frames) + (int(frames) % 2 == 0)
    return np.linspace(0.0, 1.0, n)


def render_frame_figure(
    M0: np.ndarray,
    M1: np.ndarray,
    shape: str = "letter",
    presentation: bool = False,
    dpi: float = 100.0,
) -> tuple[SceneFigure, Callable[[float], None]]:
    """The side-by-side picture on an Agg figure, and ``update(t)`` that moves it to t.

    It is the interpolation explorer's scene (:class:`polar2d.scene.interp.InterpScene`)
    painted by the matplotlib painter, so a file shows what the live app shows. The
    picture is ``FIGURE_WIDTH`` inches wide at ``dpi``; ``presentation`` uses the
    lecture slide's larger text and thicker lines.
    """
    from polar2d.paint import mpl
    from polar2d.scene.interp import InterpScene
    from polar2d.style import NOTEBOOK, SLIDE

    scene = InterpScene(
        M0, M1, 0.0, SLIDE if presentation else NOTEBOOK, shape=shape, handles=False
    )
    fig = mpl.figure(scene.scene, live=True)
    fig.set_dpi(dpi * FIGURE_WIDTH / (scene.scene.width / mpl.DPI))

    def update(t: float) -> None:
        scene.update(t=float(t))
        mpl.paint_live(fig, scene.scene)

    return fig, update


def render_frames(
    M0: np.ndarray,
    M1: np.ndarray,
    times: Iterable[float],
    shape: str = "letter",
    presentation: bool = False,
    dpi: float = 100.0,
) -> Generator[Any, None, None]:
    """Yield one RGB ``PIL.Image`` per ``t``, drawn only when it is asked for."""
    from PIL import Image

    from polar2d.paint import mpl

    fig, update = render_frame_figure(M0, M1, shape, presentation, dpi)
    for t in times:
        update(t)
        rgba = mpl.pixels(fig)
        yield Image.fromarray(rgba[..., :3].copy(), "RGB")


def _palette_image(im, fast=False):
    """``im`` with an adaptive palette of 256 colours (the GIF and the PNG frames).

    ``fast`` takes the fast octree palette (app pages: many large frames) instead of
    median cut, a little less exact.
    """
    from PIL import Image

    method = Image.Quantize.FASTOCTREE if fast else Image.Quantize.MEDIANCUT
    return im.quantize(colors=256, method=method)


def write_gif(frames: Iterable, fp, fps: float, hold: float = 0.5) -> int:
    """Write ``frames`` (RGB images of one size) to the binary file ``fp`` as a looping GIF.

    Frames are encoded as they come. Each after the first is stored as the rectangle
    that changed since the frame before, with its own palette, and the pixels in it
    that did not change are transparent (they compress to almost nothing). The first
    and the last frame stay up ``hold`` seconds longer. Returns the number of frames.
    """
    from PIL import GifImagePlugin

    step = 1000.0 / fps  # milliseconds; GIF keeps hundredths of a second
    n = 0
    # the last RGB frame; the last encoded one (image, offset, transparency, duration),
    # not yet written
    previous: Any = None
    pending: tuple[Any, ...] | None = None
    for im in frames:
        patch: tuple[Any, ...]
        if previous is None or pending is None:  # the header (size, loop forever) first
            patch = (_palette_image(im), (0, 0), None)
            info = {"loop": 0, "duration": step}
            fp.write(b"".join(GifImagePlugin.getheader(patch[0], info=info)[0]))
            duration = step + 1000.0 * hold
        else:
            _write_gif_frame(fp, *pending)
            patch, duration = _changed_patch(previous, im), step
        previous, pending, n = im, (*patch, duration), n + 1
    if pending is not None:
        im, offset, transparency, duration = pending
        _write_gif_frame(
            fp, im, offset, transparency, duration + (1000.0 * hold if n > 1 else 0.0)
        )
    fp.write(b";")
    return n


_TRANSPARENT = 255  # the palette index of "as in the frame before" (patches use 0..254)


def _changed_patch(previous, im):
    """(palette image, offset, transparent index) of what changed from ``previous``."""
    from PIL import ImageChops

    delta = ImageChops.difference(previous, im)
    box = delta.getbbox() or (0, 0, 1, 1)  # an unchanged frame: one unchanged pixel
    patch = im.crop(box).quantize(colors=_TRANSPARENT)
    r, g, b = delta.crop(box).split()
    changed = ImageChops.lighter(ImageChops.lighter(r, g), b)  # 0 where all bands equal
    patch.paste(_TRANSPARENT, mask=changed.point([255] + [0] * 255, "1"))
    return patch, box[:2], _TRANSPARENT


def _write_gif_frame(fp, im, offset, transparency, duration: float) -> None:
    from PIL import GifImagePlugin

    params = {"duration": round(duration), "include_color_table": True, "disposal": 1}
    if transparency is not None:
        params["transparency"] = transparency
    fp.write(b"".join(GifImagePlugin.getdata(im, offset, **params)))


def _png_data_url(im, fast=False) -> str:
    buf = io.BytesIO()
    _palette_image(im, fast).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def write_html(
    frames: Iterable,
    times: np.ndarray,
    fp,
    fps: float,
    hold: float = 0.5,
    title: str = "polar2d",
    caption: str = "",
) -> int:
    """Write one self-contained HTML page that plays ``frames`` to the text file ``fp``.

    The frames are embedded as base64 PNG ``data:`` URLs, the player is a few lines
    of inline JavaScript: a slider scrubs ``t``, a button plays and pauses. Nothing
    is fetched from anywhere. Returns the number of frames.
    """
    n = 0
    tail = ""
    for im in frames:
        if n == 0:  # the page around the frames, sized by the first frame
            head, tail = html_page(title, caption, times, fps, hold, size=im.size)
            fp.write(head)
        fp.write(f'{"," if n else ""}\n"{_png_data_url(im)}"')
        n += 1
    fp.write(tail)
    return n


def output_format(path: Path) -> str | None:
    """``"gif"`` or ``"html"`` by the extension of ``path``; None for anything else."""
    return FORMATS.get(Path(path).suffix.lower())


def export_animation(
    M0: np.ndarray,
    M1: np.ndarray,
    output: Path,
    frames: int = 41,
    fps: float = 20.0,
    shape: str = "letter",
    dpi: float = 100.0,
    presentation: bool = False,
    hold: float = 0.5,
    title: str = "polar2d: naive lerp vs polar interpolation",
    caption: str = "",
) -> int:
    """Write the lerp-vs-polar animation of ``M0 -> M1`` to ``output`` (replacing it).

    The format follows the extension (``.gif``, ``.html``). The file is written to a
    hidden temporary name next to ``output`` and moved into place when complete, so a
    failure or an interruption never leaves a half-written file behind. Returns the
    number of frames written. ``title`` and ``caption`` head the HTML page.

    Raises
    ------
    ValueError
        An unknown extension, or bounds exceeded (frames, fps, dpi, hold, an entry
        of M0 or M1 beyond ``MAX_ENTRY``).
    OSError
        When the file cannot be written.
    """
    output = Path(output)
    fmt = output_format(output)
    if fmt is None:
        raise ValueError(f"{str(output)!r}: the extension must be one of {', '.join(FORMATS)}")
    _check_bounds(frames, fps, dpi, hold)
    for name, M in (("M0", M0), ("M1", M1)):
        msg = entry_message(M, name)
        if msg:
            raise ValueError(msg)
    times = frame_times(frames)
    images = render_frames(M0, M1, times, shape, presentation, dpi)
    try:
        if fmt == "gif":
            with _replacing(output, "wb") as fp:
                return write_gif(images, fp, fps, hold)
        with _replacing(output, "w") as fp:
            return write_html(images, times, fp, fps, hold, title, caption)
    finally:
        images.close()


def write_app_html(app, path, frames: int = 41, fps: float = 20.0, hold: float = 0.5) -> Path:
    """One self-contained page that sweeps ``app`` over its own sweep (no kernel needed).

    The frames are the app's scene painted by matplotlib at each step of
    :meth:`polar2d.apps.base.App.sweep_frames` (t, or theta for the knob); the app's
    model is put back where it was afterwards. Returns the path written.
    """
    output = Path(path)
    _check_bounds(max(int(frames), 2), fps, 100.0, hold)
    plan = app.sweep_frames(frames)
    labels = [label for label, _ in plan]
    alts = list(_app_states(app, [changes for _, changes in plan], app.describe))
    images = _app_frames(app, [changes for _, changes in plan])
    try:
        with _replacing(output, "w") as fp:
            n = 0
            tail = ""
            for im in images:
                if n == 0:
                    head, tail = html_page(
                        app.title,
                        f"{app.title}: the picture at each step of {app.sweep_what}."
                        if len(plan) > 1
                        else f"{app.title}: its picture.",
                        np.linspace(0.0, 1.0, len(plan)),
                        fps,
                        hold,
                        size=im.size,
                        labels=labels,
                        what=app.sweep_what,
                        alt=alts,
                    )
                    fp.write(head)
                fp.write(f'{"," if n else ""}\n"{_png_data_url(im, fast=True)}"')
                n += 1
            fp.write(tail)
    finally:
        images.close()
    return output


def _app_frames(app, steps, scale=APP_PAGE_SCALE):
    """Yield an RGB image of ``app``'s scene after each change in ``steps``; then restore."""
    from PIL import Image

    from polar2d.paint import mpl

    painter = mpl.FramePainter(app.model.scene, scale)
    for _ in _app_states(app, steps):
        yield Image.fromarray(painter.frame(), "RGB")


def _app_states(app, steps, read=lambda: None):
    """Yield ``read()`` with ``app``'s model moved by each change in ``steps``; then put
    the model back as it was (the frames' pictures, and what each frame says: its alt)."""
    model, good = app.model, app.model.frame
    try:
        for changes in steps:
            model.update(**changes)
            yield read()
    finally:
        model.commit(good)  # the frame shown before: assignments, no maths


@contextlib.contextmanager
def _replacing(output: Path, mode: str):
    """A file object that replaces ``output`` only once the block has written it all.

    It writes to a hidden temporary name next to ``output`` and moves it into place at
    the end, so a failure or an interruption never leaves a half-written file behind.
    """
    tmp = None
    try:
        with _signals_held():
            fd, tmp = tempfile.mkstemp(suffix=output.suffix, prefix=".polar2d-", dir=output.parent)
        encoding = None if "b" in mode else "utf-8"
        with os.fdopen(fd, mode, encoding=encoding) as fp:
            yield fp
        # mkstemp makes the file private (0600); give it the permissions of a new file
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, output)
        tmp = None
    finally:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)


@contextlib.contextmanager
def _signals_held():
    """Hold SIGINT, SIGTERM and SIGHUP back for the block (delivered when it ends).

    Around the creation of the temporary file: a signal handler that raises (as the
    command line's does) then always finds the file's name set, and removes the file.
    """
    if not hasattr(signal, "pthread_sigmask"):  # Windows
        yield
        return
    held = {signal.SIGINT, signal.SIGTERM, signal.SIGHUP}
    old = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _check_bounds(frames: int, fps: float, dpi: float, hold: float) -> None:
    if not 2 <= frames <= MAX_FRAMES:
        raise ValueError(f"frames must be from 2 to {MAX_FRAMES}, not {frames}")
    if not MIN_FPS <= fps <= MAX_FPS:
        raise ValueError(f"fps must be from {MIN_FPS:g} to {MAX_FPS:g}, not {fps:g}")
    if not MIN_DPI <= dpi <= MAX_DPI:
        raise ValueError(f"dpi must be from {MIN_DPI:g} to {MAX_DPI:g}, not {dpi:g}")
    if not 0 <= hold <= MAX_HOLD:
        raise ValueError(f"hold must be from 0 to {MAX_HOLD:g} seconds, not {hold:g}")
