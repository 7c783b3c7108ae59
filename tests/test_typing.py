"""What the ``py.typed`` marker promises, checked: the types cover the whole package.

- mypy's configured files (``[tool.mypy]`` in pyproject.toml, which ``make check``
  runs) take in every module of polar2d, so a new module is type-checked without
  anyone remembering to list it;
- every public function and method of the view layer (``scene``, ``paint``, ``apps``),
  the exercises and the hand-in says the types of its arguments and of what it
  returns (mypy checks the bodies against them);
- the scenes' layouts are typed, frozen records, not dicts of string keys;
- the items that are made from array-likes (``Poly``, ``Path``, ``Dots``, ``Arrow``)
  tell mypy the constructor they really have (array-like points in, read-only arrays
  kept): the typed signature is the dataclass's own, name for name, default for default.
"""

import ast
import dataclasses
import importlib
import inspect
import re
import sys
from pathlib import Path

import pytest

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10: the tomli package (in the test extra)
    import tomli as tomllib

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "polar2d"
#: the packages whose public functions must be annotated
ANNOTATED = ("scene", "paint", "apps", "exercises", "handin")


def mypy_config() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["mypy"]


def modules() -> list[Path]:
    return sorted(p for p in PKG.rglob("*.py") if "__pycache__" not in p.parts)


def checked_by_mypy(path: Path, files: list[str], exclude: str | None) -> bool:
    """Whether mypy, given ``files`` and ``exclude`` (a regex, as mypy reads it), checks
    the module at ``path``: it is one of the files, or lies in one of the folders."""
    rel = path.relative_to(ROOT).as_posix()
    if exclude and re.search(exclude, rel):
        return False
    return any(rel == f.rstrip("/") or rel.startswith(f.rstrip("/") + "/") for f in files)


def test_mypy_checks_every_module_of_the_package():
    config = mypy_config()
    files = config.get("files")
    assert files, "[tool.mypy] names no files: make check would check nothing"
    files = [files] if isinstance(files, str) else list(files)
    exclude = config.get("exclude")
    exclude = "|".join(exclude) if isinstance(exclude, list) else exclude
    left_out = [p.relative_to(ROOT).as_posix() for p in modules()
                if not checked_by_mypy(p, files, exclude)]  # fmt: skip
    assert not left_out, f"mypy's files leave out {len(left_out)} modules: {left_out}"
    assert config.get("check_untyped_defs") is True
    assert config.get("python_version") == "3.10"  # the oldest Python the package runs on


def test_the_coverage_check_sees_a_module_left_out():
    # the check itself can fail: the maths-only list mypy had, or a folder excluded
    some = PKG / "scene" / "knob.py"
    assert not checked_by_mypy(some, ["polar2d/__init__.py", "polar2d/polar.py"], None)
    assert not checked_by_mypy(some, ["polar2d"], r"polar2d/scene/")
    assert not checked_by_mypy(PKG / "polarity.py", ["polar2d/polar.py"], None)
    assert checked_by_mypy(some, ["polar2d/"], None)


def unannotated(path: Path) -> list[str]:
    """The public functions and methods in ``path`` with an argument or a return that
    says no type (``self`` and ``cls`` aside); a private class's methods are private."""
    found = []

    def visit(body, cls=None):
        for node in body:
            if isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
                visit(node.body, node)
            elif isinstance(node, ast.If):  # if TYPE_CHECKING: ... (and the like)
                visit(node.body, cls)
            elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                if node.name.startswith("_") and node.name != "__init__":
                    continue
                a = node.args
                params = [*a.posonlyargs, *a.args, *a.kwonlyargs]
                static = any(getattr(d, "id", "") == "staticmethod" for d in node.decorator_list)
                if cls is not None and params and not static:
                    params = params[1:]  # self, cls
                bare = [p.arg for p in params if p.annotation is None]
                bare += [v.arg for v in (a.vararg, a.kwarg) if v is not None and not v.annotation]
                if node.returns is None:
                    bare.append("the return")
                if bare:
                    where = f"{cls.name}." if cls is not None else ""
                    found.append(f"{where}{node.name} ({', '.join(bare)}) line {node.lineno}")

    visit(ast.parse(path.read_text(encoding="utf-8")).body)
    return found


@pytest.mark.parametrize("package", ANNOTATED)
def test_public_functions_say_their_types(package):
    missing = {
        p.relative_to(ROOT).as_posix(): found
        for p in sorted((PKG / package).rglob("*.py"))
        if (found := unannotated(p))
    }
    assert not missing, f"public functions without types: {missing}"


def test_the_annotation_check_sees_a_missing_type(tmp_path):
    src = tmp_path / "m.py"
    src.write_text(
        "class A:\n    def f(self, x: int) -> int: ...\n    def g(self, y): ...\n"
        "    def _h(self, z): ...\n"
        "def k(*args, **kw) -> None: ...\n"
        "def ok(a: int, *b: int, c: str = '', **d: float) -> None: ...\n"
        "class _P:\n    def q(self, w): ...\n",
        encoding="utf-8",
    )
    found = unannotated(src)
    assert found == ["A.g (y, the return) line 3", "k (args, kw) line 5"], found


def layouts():
    """``(module, name, value)`` of every layout constant of the scene modules."""
    out = []
    for path in sorted((PKG / "scene").glob("*.py")):
        module = importlib.import_module(f"polar2d.scene.{path.stem}")
        for name, value in vars(module).items():
            if name.isupper() and "LAYOUT" in name:
                out.append((path.stem, name, value))
    return out


def test_every_layout_is_a_frozen_record():
    from polar2d.scene.core import Layout

    found = layouts()
    assert {name for _, name, _ in found} >= {"KNOB_LAYOUT", "INTERP_LAYOUT", "LAYOUT_3D"}
    for module, name, value in found:
        assert isinstance(value, Layout), f"{module}.{name} is a {type(value).__name__}"
        assert dataclasses.is_dataclass(value) and type(value).__dataclass_params__.frozen
        with pytest.raises(dataclasses.FrozenInstanceError):
            value.size = (1, 1)
        assert len(value.size) == 2 and all(isinstance(n, int) for n in value.size)


def test_a_layout_refuses_a_key_it_does_not_have():
    from polar2d.scene.knob import KnobLayout

    with pytest.raises(TypeError, match="readout_rows"):
        KnobLayout(size=(10, 10), shape=(0, 0, 5, 5), readout_rows=3)


def typed_constructors() -> dict[str, ast.FunctionDef]:
    """The ``__init__`` each item class declares for mypy (under ``if TYPE_CHECKING``)."""
    tree = ast.parse((PKG / "scene" / "core.py").read_text(encoding="utf-8"))
    out = {}
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef)):
        for node in cls.body:
            if isinstance(node, ast.If) and ast.unparse(node.test) == "TYPE_CHECKING":
                for f in node.body:
                    if isinstance(f, ast.FunctionDef) and f.name == "__init__":
                        out[cls.name] = f
    return out


@pytest.mark.parametrize("name", ["Poly", "Path", "Dots", "Arrow"])
def test_the_typed_constructor_is_the_items_own(name):
    from polar2d.scene import core

    typed = typed_constructors().get(name)
    assert typed is not None, f"{name} declares no typed __init__ for mypy"
    runtime = list(inspect.signature(getattr(core, name)).parameters.values())
    args = typed.args.args[1:]  # after self
    defaults = [None] * (len(args) - len(typed.args.defaults)) + typed.args.defaults
    assert [a.arg for a in args] == [p.name for p in runtime]
    for p, d in zip(runtime, defaults, strict=True):
        if p.default is inspect.Parameter.empty:
            assert d is None, f"{name}.{p.name} has a default only for mypy"
        else:
            assert d is not None and ast.literal_eval(d) == p.default, f"{name}.{p.name}"
