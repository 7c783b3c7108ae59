"""The figures of the lessons, for ``lesson_text.py``: the apps a lesson builds, built by
running its own code cells, and what their scenes draw, as (panel, colour, style, kind).
"""

import ast
import contextlib
import io

from polar2d import widgets
from polar2d.scene.core import Arrow, Dots, Path, Poly, Text

_NAMED = {"black": "#000000", "white": "#ffffff"}


def hex_colour(c):
    """A colour as lower-case ``#rrggbb`` (None stays None)."""
    if c is None:
        return None
    c = str(c).lower()
    return _NAMED.get(c, c)


def dash_style(dash):
    """The word for a dash pattern: solid, dashed, dotted or dash-dotted."""
    if not dash:
        return "solid"
    if len(dash) >= 4:
        return "dash-dotted"
    return "dotted" if dash[0] <= dash[1] / 2 else "dashed"


_FACTORIES = {n for n in widgets.__all__ if n[0].islower() and n != "parse_entry"}


def is_app_cell(cell):
    return cell.cell_type == "code" and any(f"widgets.{f}(" in cell.source for f in _FACTORIES)


def _assigned(cell):
    """The names a code cell assigns (or imports, or defines)."""
    names = set()
    for node in ast.walk(ast.parse(_source(cell))):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            names |= {(a.asname or a.name).split(".")[0] for a in node.names}
    return names


def _source(cell):
    return "\n".join(line for line in cell.source.splitlines() if not line.startswith("%"))


def _run(cell, ns, label):
    """Run one cell in ``ns`` quietly; return the value of its last expression."""
    tree = ast.parse(_source(cell))
    last = tree.body.pop() if tree.body and isinstance(tree.body[-1], ast.Expr) else None
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(tree, label, "exec"), ns)  # noqa: S102 - the lesson's own code
        if last is None:
            return None
        return eval(compile(ast.Expression(last.value), label, "eval"), ns)  # noqa: S307


def build_apps(nb, wanted):
    """The apps of the cells ``wanted`` (indices), built as the lesson builds them.

    The setup cell runs first; an app cell that needs a name defined above it (the
    lesson's ``M``, ``A_shear``) gets the cell that last defined that name run first.
    """
    cells = nb.cells
    ns, done, apps = {}, set(), {}
    first = next(i for i, c in enumerate(cells) if c.cell_type == "code")

    def run(i):
        if i not in done:
            done.add(i)
            return _run(cells[i], ns, f"{i}")
        return None

    run(first)
    for i in sorted(wanted):
        while True:
            try:
                apps[i] = _run(cells[i], ns, f"{i}")
                break
            except NameError as err:
                missing = err.name
                above = [
                    j
                    for j in range(i)
                    if cells[j].cell_type == "code" and missing in _assigned(cells[j])
                ]
                if not above or above[-1] in done:
                    raise
                run(above[-1])
    return apps


def scene_of(app):
    for owner in (getattr(app, "figure", None), getattr(app, "model", None)):
        if owner is not None and hasattr(owner, "scene"):
            return owner.scene
    raise AssertionError(f"{type(app).__name__} has no scene")


def features(scene):
    """``{(panel index, colour, style, kind)}`` of every item in the scene."""
    out = set()
    for k, panel in enumerate(scene.panels.values()):
        for it in [*panel.static, *panel.live]:
            if isinstance(it, Poly):
                if it.face is not None:
                    out.add((k, hex_colour(it.face), "solid", "filled"))
                if it.edge is not None and it.lw > 0:
                    out.add((k, hex_colour(it.edge), dash_style(it.dash), "outline"))
            elif isinstance(it, Path):
                out.add((k, hex_colour(it.color), dash_style(it.dash), "path"))
            elif isinstance(it, Dots):
                for c in (it.face, it.edge):
                    if c is not None:
                        out.add((k, hex_colour(c), "solid", "dots"))
            elif isinstance(it, Arrow):
                out.add((k, hex_colour(it.color), "solid", "arrow"))
            elif isinstance(it, Text):
                out.add((k, hex_colour(it.color), "solid", "text"))
    return out


def app_features(app):
    """The features of the app's scene in the states a lesson sends a student to."""
    seen = features(scene_of(app))
    actions = []
    if hasattr(app, "snap_to_atan2"):
        actions.append(app.snap_to_atan2)
    for box in ("ghosts", "area", "curve"):  # what a box shows once it is ticked
        if hasattr(app, box):
            actions.append(lambda b=box: setattr(getattr(app, b), "value", True))
    if hasattr(app, "t"):
        actions.append(lambda: setattr(app.t, "value", 0.5))
    menu = getattr(app, "preset", None)
    for option in getattr(menu, "options", ()):
        actions.append(lambda o=option: setattr(menu, "value", o))
    for act in actions:
        act()
        seen |= features(scene_of(app))
    return seen
