"""The layers of ``docs/architecture.md``, checked on the source (AST) rather than promised.

maths < scene < paint < apps < widgets and the command line, with ``style`` (the
palette) beside the maths, ``controls`` and ``export`` between paint and the apps,
``exercises`` on the maths alone, and ``handin`` (the hand-in's grader) on nothing
else. The document's table of the layers is read here and must say what these rules
say. A module may import its own layer and the layers its rule names, nothing above:
every ``import`` counts, also one inside a function. The maths modules import numpy and
the standard library only, the scenes nothing that draws. A top-level module that no
rule names fails the test until it is given a layer here. And ``import polar2d`` loads
neither matplotlib nor ipywidgets (a fresh interpreter, so nothing else imported them
first).
"""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "polar2d"
DESIGN = PKG.parent / "docs" / "architecture.md"

# top-level modules by layer; subpackages go by their name (see layer_of)
MATHS = {
    "polar2d",
    "polar2d._polar_fast",
    "polar2d._validate",
    "polar2d.affine",
    "polar2d.arm",
    "polar2d.entry",
    "polar2d.interpolate",
    "polar2d.knob",
    "polar2d.linalg2",
    "polar2d.newton",
    "polar2d.polar",
    "polar2d.presets",
    "polar2d.quaternion",
    "polar2d.rigid",
    "polar2d.rotation",
    "polar2d.shapes",
    "polar2d.shapes3d",
    "polar2d.skinning",
    "polar2d.space",
}
TOP_LEVEL = {
    "polar2d.style": "style",
    "polar2d.controls": "controls",
    "polar2d.hotkeys": "controls",
    "polar2d._html_player": "paint",
    "polar2d.export": "export",
    "polar2d.figures": "export",  # still pictures as PNG, painted by paint.mpl
    "polar2d.widgets": "top",
    "polar2d.cli": "top",
    "polar2d.cli_page": "top",
    "polar2d.cli_lessons": "top",
    "polar2d.__main__": "top",
}
SUBPACKAGES = {
    "scene": "scene",
    "paint": "paint",
    "apps": "apps",
    "exercises": "exercises",
    "handin": "handin",  # the course hand-in's grader: nbgrader's side, none of the rest
}

# layer -> the layers it may import (besides itself)
MAY_IMPORT = {
    "maths": set(),
    "style": set(),
    "scene": {"maths", "style"},
    "paint": {"scene", "style"},
    "controls": {"maths", "style", "scene"},
    "export": {"maths", "style", "scene", "paint"},
    "exercises": {"maths", "style"},
    "handin": set(),
    "apps": {"maths", "style", "scene", "paint", "controls", "export"},
    "top": {"maths", "style", "scene", "paint", "controls", "export", "exercises", "apps"},
}
# third-party packages a layer may import (the standard library is always fine)
THIRD_PARTY = {
    "maths": {"numpy"},
    "style": set(),
    "scene": {"numpy"},
    "exercises": {"numpy"},
}
# known cycles, each with the reason it is still here (none: the round-1 figure stack,
# plotting <-> _figure_canvas, is gone)
ALLOWED_CYCLES: set = set()


def module_name(path):
    parts = list(path.relative_to(PKG.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {module_name(p): p for p in sorted(PKG.rglob("*.py"))}


def layer_of(name):
    if name in MATHS:
        return "maths"
    if name in TOP_LEVEL:
        return TOP_LEVEL[name]
    parts = name.split(".")
    if len(parts) >= 2 and parts[1] in SUBPACKAGES:
        return SUBPACKAGES[parts[1]]
    return None


def imports(name):
    """``(line, imported)`` for every import in module ``name``: polar2d modules by
    their full name, anything else by its top-level package."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                base = ".".join(base + ([node.module] if node.module else []))
            else:
                base = node.module
            for alias in node.names:  # "from . import mpl" imports a module
                sub = f"{base}.{alias.name}"
                found.append((node.lineno, sub if sub in MODULES else base))
    out = []
    for line, target in found:
        if target.split(".")[0] == "polar2d":
            while target not in MODULES:  # polar2d.x.Name -> polar2d.x
                target = target.rpartition(".")[0]
        else:
            target = target.split(".")[0]
        out.append((line, target))
    return out


def _names(cell):
    return {x.strip() for x in cell.split(",")}


def design_table(text):
    """``{layer: (may import, third-party or None for any)}`` from the design document's
    table of the layers."""
    section = text.split("## The layers", 1)[1].split("\n## ", 1)[0]
    rows = [r for r in section.splitlines() if r.startswith("| ") and not r.startswith("| layer")]
    table = {}
    for row in rows:
        layer, _, may, third = (c.strip() for c in row.strip("|").split("|"))
        may = set() if may == "nothing else" else _names(may)
        third = None if third == "any" else set() if third == "none" else _names(third)
        table[layer] = (may, third)
    return table


def test_the_design_document_states_these_rules():
    table = design_table(DESIGN.read_text(encoding="utf-8"))
    assert {layer: may for layer, (may, _) in table.items()} == MAY_IMPORT
    assert {layer: t for layer, (_, t) in table.items() if t is not None} == THIRD_PARTY


def test_a_table_that_says_otherwise_is_read_as_it_says():
    text = DESIGN.read_text(encoding="utf-8")
    row = "as data | maths, style | numpy |"  # the scene's row
    assert text.count(row) == 1
    wrong = design_table(text.replace(row, "as data | maths, style, paint | numpy, matplotlib |"))
    assert wrong["scene"] == ({"maths", "style", "paint"}, {"numpy", "matplotlib"})
    assert wrong["scene"][0] != MAY_IMPORT["scene"]


def test_every_module_has_a_layer():
    missing = [name for name in MODULES if layer_of(name) is None]
    assert not missing, f"give these modules a layer in tests/test_layers.py: {missing}"


def test_the_rules_name_known_modules():
    # a rule about a module that is gone is a rule that checks nothing
    named = MATHS | set(TOP_LEVEL) | {m for c in ALLOWED_CYCLES for m in c}
    stale = sorted(n for n in named if n not in MODULES)
    assert not stale, stale


def violations(name, found):
    """What, of the imports ``found`` (``(line, target)``), module ``name`` may not import."""
    layer = layer_of(name)
    wrong = []
    for line, target in found:
        if target in MODULES:
            other = layer_of(target)
            if other != layer and other not in MAY_IMPORT[layer]:
                wrong.append(f"line {line}: {target} ({other})")
        elif layer in THIRD_PARTY and target not in sys.stdlib_module_names:
            if target not in THIRD_PARTY[layer] and target != "__future__":
                wrong.append(f"line {line}: {target} (third-party)")
    return wrong


@pytest.mark.parametrize("name", sorted(MODULES))
def test_imports_follow_the_layers(name):
    if layer_of(name) is None:
        pytest.skip("no layer (see test_every_module_has_a_layer)")
    wrong = violations(name, imports(name))
    assert not wrong, f"{name} ({layer_of(name)}) may not import: " + "; ".join(wrong)


def import_graph():
    return {name: {t for _, t in imports(name) if t in MODULES and t != name} for name in MODULES}


def cycles(graph):
    """The strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(frozenset(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycle():
    found = [c for c in cycles(import_graph()) if c not in ALLOWED_CYCLES]
    assert not found, [sorted(c) for c in found]


def test_the_checks_see_a_violation():
    # the rules are not vacuous: maths that draws or styles, a painter that reaches up
    # into the apps, a scene with widgets, a cycle
    bad = {
        "polar2d.polar": [(1, "matplotlib"), (2, "polar2d.style"), (3, "math")],
        "polar2d.paint.mpl": [(1, "polar2d.apps.base"), (2, "polar2d.controls")],
        "polar2d.scene.core": [(1, "ipywidgets"), (2, "polar2d.paint.mpl")],
        "polar2d.apps.knob": [(1, "polar2d.widgets"), (2, "polar2d.scene.knob")],
    }
    counts = {name: len(violations(name, found)) for name, found in bad.items()}
    assert counts == {
        "polar2d.polar": 2,
        "polar2d.paint.mpl": 2,
        "polar2d.scene.core": 2,
        "polar2d.apps.knob": 1,
    }
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [{"a", "b", "c"}]
    assert cycles({"a": {"b"}, "b": set()}) == []
    # and the scan reads real imports, relative ones included
    assert {"polar2d.paint.mpl", "polar2d.style", "ipycanvas"} <= {
        t for _, t in imports("polar2d.paint.canvas")
    }


def test_import_polar2d_loads_the_maths_alone():
    code = (
        "import sys, polar2d\n"
        "print(sorted(m for m in ('matplotlib', 'ipywidgets', 'ipycanvas', 'anywidget',"
        " 'PIL', 'IPython') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    )
    assert out.stdout.strip() == "[]", out.stdout
