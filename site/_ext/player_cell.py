# The course site's player cell (see polar2d_site.py): run at build time in a lesson's
# kernel, after the cell that shows the lesson's main app; its input is hidden.
# show_player(app, path, missing) writes the app's self-contained HTML page to path and
# shows it in an iframe. Every app of polar2d.apps has save_html(path); an object
# without one gets no player: its class name is written to the file `missing`, and the
# site's tests fail on it.
import html as _html
import re as _re
from pathlib import Path as _Path

from IPython.display import HTML as _HTML
from IPython.display import display as _display


def _write_player(app, path):
    save = getattr(app, "save_html", None)
    if callable(save):
        save(path)
        return True
    return False


def _frame_aspect(path):
    """height / width of the player's picture, from its <img id="p2-frame">."""
    head = _Path(path).read_text(encoding="utf-8")[:20_000]
    m = _re.search(r'<img id="p2-frame"[^>]*?width="(\d+)" height="(\d+)"', head, _re.S)
    return int(m.group(2)) / int(m.group(1)) if m else 0.4


def show_player(app, path, missing):
    if not _write_player(app, path):
        _Path(missing).write_text(f"{type(app).__name__} has no save_html(path)\n")
        return
    name = _Path(path).name
    # the iframe is as wide as the text; site.css makes its height from the picture's
    # aspect (height / width) and the room the player's title and controls take
    aspect = f"--p2-aspect: {_frame_aspect(path):.4f}"
    title = f"{type(app).__name__}: a player that needs no kernel"
    _display(
        _HTML(
            '<div class="p2-player">\n'
            "<p><strong>The app above, drawn in advance:</strong> drag the slider or"
            " press Play. This player needs no kernel.</p>\n"
            f'<iframe src="{_html.escape(name)}" title="{_html.escape(title)}"'
            f' style="{aspect}"></iframe>\n'
            f'<p class="p2-player-link"><a href="{_html.escape(name)}">'
            "Open the player on a page of its own</a> · to drag the live app, "
            '<a href="../live.html">run the lesson in JupyterLab</a></p>\n</div>'
        )
    )
