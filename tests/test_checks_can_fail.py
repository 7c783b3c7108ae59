"""No check in the tests that cannot fail.

An AST scan of every test file for the shapes of a check that never runs or never
fails, e.g. ``assert_allclose(a, b) and flag`` (the helper returns None, so ``flag`` is
never looked at), ``assert (x == y, "message")`` (a non-empty tuple is always true) or
a comparison written as a statement without ``assert``. The scanner is itself tested
on examples of each shape.
"""

import ast
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent

# functions whose result is the check: calling one as a statement throws it away
PREDICATES = {
    "allclose",
    "isclose",
    "array_equal",
    "array_equiv",
    "approx",
    "is_rotation",
    "is_symmetric",
    "isfinite",
    "all",
    "any",
    "issubset",
    "issuperset",
    "startswith",
    "endswith",
}


def _name(func):
    """The called name: ``f`` for ``f(...)``, ``g`` for ``a.b.g(...)``."""
    if isinstance(func, ast.Name):
        return func.id
    if isinstance(func, ast.Attribute):
        return func.attr
    return ""


def _is_assert_call(node):
    """A call to an assert helper: ``assert_allclose``, ``self.assertEqual``, ..."""
    return isinstance(node, ast.Call) and _name(node.func).lower().startswith("assert")


def _expecting_an_error(tree):
    """The statements directly inside ``with pytest.raises(...)`` (or ``warns``): there a
    call made for its error is the check."""
    inside = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.With) and any(
            isinstance(item.context_expr, ast.Call)
            and _name(item.context_expr.func) in ("raises", "warns", "deprecated_call")
            for item in node.items
        ):
            inside.update(id(stmt) for stmt in node.body)
    return inside


def problems(source, filename="<test>"):
    """``(line, what)`` for each check in ``source`` that cannot fail, or never runs."""
    found = []
    tree = ast.parse(source, filename)
    expecting_an_error = _expecting_an_error(tree)
    for node in ast.walk(tree):
        if isinstance(node, ast.BoolOp):
            for operand in node.values:
                if _is_assert_call(operand):
                    found.append((operand.lineno, "an assert helper as an operand of and/or"))
        elif isinstance(node, (ast.Compare, ast.UnaryOp)):
            parts = [node.left, *node.comparators] if isinstance(node, ast.Compare) else []
            parts += [node.operand] if isinstance(node, ast.UnaryOp) else []
            if any(_is_assert_call(p) for p in parts):
                found.append((node.lineno, "an assert helper's result (None) compared"))
        elif isinstance(node, ast.Assert):
            test = node.test
            if isinstance(test, ast.Tuple) and test.elts:
                found.append((node.lineno, "assert of a tuple (always true)"))
            elif isinstance(test, ast.Constant) and test.value:
                found.append((node.lineno, "assert of a true constant"))
            elif isinstance(test, (ast.JoinedStr, ast.List, ast.Dict, ast.Set)) and (
                not isinstance(test, ast.JoinedStr) or test.values
            ):
                found.append((node.lineno, "assert of a literal (always true)"))
            elif _is_assert_call(test):
                found.append((node.lineno, "assert of an assert helper (None: always fails)"))
        elif isinstance(node, ast.Expr) and id(node) not in expecting_an_error:
            value = node.value
            if isinstance(value, ast.Compare):
                found.append((node.lineno, "a comparison as a statement, without assert"))
            elif isinstance(value, ast.BoolOp) and any(
                isinstance(v, ast.Compare) for v in value.values
            ):
                found.append((node.lineno, "a comparison in and/or as a statement"))
            elif isinstance(value, ast.Call) and _name(value.func) in PREDICATES:
                found.append((node.lineno, f"{_name(value.func)}(...) as a statement"))
            elif (
                isinstance(value, ast.Call)
                and _name(value.func) in ("raises", "warns")
                and len(value.args) <= 1
            ):
                found.append((node.lineno, f"pytest.{_name(value.func)}(...) outside a with"))
    return sorted(found)


TEST_FILES = sorted(TESTS.rglob("*.py"))


@pytest.mark.parametrize("path", TEST_FILES, ids=lambda p: str(p.relative_to(TESTS)))
def test_every_check_can_fail(path):
    found = problems(path.read_text(encoding="utf-8"), str(path))
    assert not found, "\n".join(f"{path.name}:{line}: {what}" for line, what in found)


BAD = {
    "assert_allclose(a, b) and flag": "operand of and/or",
    "np.testing.assert_array_equal(a, b) or x": "operand of and/or",
    "assert (x == 1, 'x must be 1')": "tuple",
    "assert 'always'": "true constant",
    "assert f'{x}'": "literal",
    "assert [x]": "literal",
    "assert np.testing.assert_allclose(a, b)": "always fails",
    "x == 1": "comparison as a statement",
    "x == 1 and y == 2": "comparison in and/or",
    "np.allclose(a, b)": "allclose(...) as a statement",
    "p2.is_rotation(R)": "is_rotation(...) as a statement",
    "pytest.raises(ValueError)": "outside a with",
    "assert assert_allclose(a, b) is None": "compared",
    "not self.assertTrue(x)": "compared",
}


@pytest.mark.parametrize("code", BAD)
def test_the_scan_finds_each_shape(code):
    found = problems(code)
    assert len(found) == 1, found
    assert BAD[code] in found[0][1], found


def test_the_scan_passes_real_checks():
    good = """
assert_allclose(a, b)
assert x == 1, "x must be 1"
assert np.allclose(a, b) and flag
assert all(v > 0 for v in values)
with pytest.raises(ValueError):
    f()
with pytest.raises(ValueError, match="atol"):
    p2.is_rotation(R, atol=-1)
pytest.raises(ValueError, f, 1)
ok = np.allclose(a, b)
assert f"{x}" == "1"
assert ()  # an empty tuple is false: this one fails, loudly
"""
    assert problems(good) == []
