"""What a benchmark presses and waits for, read from the product, never a copy.

A benchmark that names a canvas class, an app or a notebook by hand goes stale the day
the product moves on (the load benchmark waited for the round-2 slide's canvas long
after ``make demo`` served the deck). Everything here is looked up where the product
itself keeps it:

- :func:`demo_notebook` -- the notebook ``make demo`` serves (the Makefile's ``demo``
  target), and :func:`demo_app` -- the registered app that notebook shows;
- :func:`canvas_selector` -- an app's canvas (its ``canvas_class``);
- :func:`press` -- the control a person presses to move an app along its sweep, and the
  keys (``App.press``).
"""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MAKEFILE = REPO / "Makefile"


def demo_notebook(makefile: Path = MAKEFILE) -> Path:
    """The notebook that ``make demo`` hands to Voila.

    >>> demo_notebook().parent.name
    'notebooks'
    """
    text = makefile.read_text(encoding="utf-8")
    block = re.search(r"^demo:.*?(?=^\S|\Z)", text, flags=re.M | re.S)
    if block is None:
        raise LookupError(f"{makefile} has no demo target")
    found = re.findall(r"voila\s+(\S+\.ipynb)", block.group(0))
    if len(found) != 1:
        raise LookupError(f"the demo target of {makefile} names {found or 'no'} notebooks")
    return REPO / found[0]


def _called_names(source: str) -> set[str]:
    """Names of the functions a code cell calls (``widgets.deck()`` gives ``deck``)."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return set()
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            if isinstance(f, ast.Attribute):
                names.add(f.attr)
            elif isinstance(f, ast.Name):
                names.add(f.id)
    return names


def notebook_code(path: Path) -> list[str]:
    """The sources of a notebook's code cells."""
    nb = json.loads(Path(path).read_text(encoding="utf-8"))
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]


def apps_shown(path: Path) -> list[type]:
    """The registered apps whose factory a notebook's code calls, in registry order."""
    from polar2d.apps import APPS

    called = set().union(*(_called_names(src) for src in notebook_code(path)))
    return [cls for cls in APPS.values() if cls.factory in called]


def demo_app(path: Path | None = None) -> type:
    """The app that ``make demo`` shows (one, or a LookupError says what was found).

    >>> demo_app().name in __import__("polar2d.apps").apps.APPS
    True
    """
    path = demo_notebook() if path is None else path
    shown = apps_shown(path)
    if len(shown) != 1:
        names = [cls.name for cls in shown]
        raise LookupError(f"{path.name} shows {names or 'no'} registered apps, not one")
    return shown[0]


def canvas_selector(cls: type) -> str:
    """The CSS selector of an app's canvas (``canvas.p2-deck-figure``)."""
    return f"canvas.{cls.canvas_class}"


def press(cls: type) -> tuple[str, tuple[str, str] | None]:
    """``(selector, keys)``: the control inside the app a key press moves, and the two
    keys that step it forth and back (None: a box to fill and Enter)."""
    selector, keys = cls.press
    return selector, None if keys is None else tuple(keys)
