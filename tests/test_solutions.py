"""The self-checks' worked solutions agree with the checkers and the lessons.

``course/solutions/self_checks.md`` states, for every self-check of the lessons, the
answers a student may type and the usual wrong answers with the reply each one gets.
This test reads that file and runs the lesson's own cell (from the notebook) with each
stated literal in place of the placeholder's ``...``:

- every ``Answer:`` is accepted; every stated mistake is refused with the reply quoted
  (a quote ending in "…" is the beginning of the reply, otherwise the whole reply);
- every literal agrees with the numpy / polar2d expression written beside it, to the
  decimals it is typed with (so no number in the file is typed by hand alone);
- every self-check of the lessons has a section, in lesson order, and every reply a
  checker can give on the lesson's question is quoted somewhere in its section;
- a planted wrong answer, and a checker that changes its answer, make it fail.
"""

import ast
import contextlib
import importlib.util
import inspect
import io
import json
import re
import sys
from pathlib import Path

import numpy as np
import pytest

import polar2d as p2
from polar2d import exercises
from polar2d.entry import parse_entry
from polar2d.exercises import lesson3

ROOT = Path(__file__).resolve().parents[1]
SOLUTIONS = ROOT / "course" / "solutions" / "self_checks.md"
NOTEBOOKS = ROOT / "notebooks"

# The file is read by the course site too (it folds each solution under its question),
# with the same reader: site/_ext/self_checks.py
_spec = importlib.util.spec_from_file_location(
    "self_checks", ROOT / "site" / "_ext" / "self_checks.py"
)
self_checks = sys.modules.setdefault("self_checks", importlib.util.module_from_spec(_spec))
_spec.loader.exec_module(self_checks)
Entry, Section, parse = self_checks.Entry, self_checks.Section, self_checks.parse
assert self_checks.SOLUTIONS == SOLUTIONS

# Replies a checker has that its lesson's question cannot reach, with the reason.
UNREACHABLE = {
    ("check_knob_angle", "this M is a degenerate case"): "the lesson's M is not degenerate",
    ("check_knob_angle", "Check the formula"): "a symmetric R(θ)ᵀM is θ* or θ* + π",
    ("check_knob_function", "my_knob must be a function"): "the cell defines my_knob",
    ("check_knob_function", "Return two numbers: return c, s"): "the cell returns c, s",
    ("check_knob_function", "Return two numbers (c, s); got "): "the cell returns c, s",
    ("check_column_angle", "the columns are orthogonal"): "the lesson's matrix is a shear",
}
ROUNDED = "agrees with the answer when both are rounded"


# -- running the lesson's cell


def _notebook_cells(name):
    nb = json.loads((NOTEBOOKS / name).read_text(encoding="utf-8"))
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]


def _checker_call(src):
    """The name of the checker a self-check cell ends by calling, or None."""
    tree = ast.parse(src)
    last = tree.body[-1] if tree.body else None
    call = last.value if isinstance(last, ast.Expr) else None
    if isinstance(call, ast.Call) and ast.unparse(call.func).startswith("check_"):
        return ast.unparse(call.func)
    return None


def _lesson_cell(section):
    """What runs before the self-check's cell, and that cell.

    Before it: the notebook's imports of numpy, polar2d and the checkers, and the
    earlier self-check cells as committed (question 2 may use question 1's matrix).
    """
    cells = _notebook_cells(section.notebook)
    found = [k for k, src in enumerate(cells) if section.placeholder in src]
    assert len(found) == 1, f"{section.notebook}: {section.placeholder!r} in {len(found)} cells"
    before = []
    for src in cells[: found[0]]:
        if _checker_call(src):
            before.append(src)
            continue
        for node in ast.parse(src).body:
            if isinstance(node, ast.Import | ast.ImportFrom):
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else []
                module = getattr(node, "module", None) or ""
                if module.startswith("polar2d.exercises") or {"numpy", "polar2d"} & set(names):
                    before.append(ast.unparse(node))
    return "\n".join(before), cells[found[0]]


def _with_answer(section, cell, entry):
    """The cell's source with the placeholder replaced by what the entry types."""
    lines = cell.splitlines()
    at = [k for k, line in enumerate(lines) if section.placeholder in line]
    assert len(at) == 1, f"{section.placeholder!r} on {len(at)} lines of the cell"
    line = lines[at[0]]
    if entry.code:  # a code block stands for the whole placeholder line
        indent = line[: len(line) - len(line.lstrip())]
        new = [indent + code for code in entry.typed.splitlines()]
    else:  # a literal stands for the right-hand side, the ``...``
        lhs = section.placeholder.split(" = ")[0]
        new = [line.replace(section.placeholder, f"{lhs} = {entry.typed}")]
    return "\n".join(lines[: at[0]] + new + lines[at[0] + 1 :])


def run(section, entry):
    """Run the lesson's cell with the entry typed in: (the checker's Feedback, namespace)."""
    before, cell = _lesson_cell(section)
    ns = {}
    with contextlib.redirect_stdout(io.StringIO()):
        exec(before, ns)  # the lesson's own code
    tree = ast.parse(_with_answer(section, cell, entry))
    last = tree.body.pop()
    assert isinstance(last, ast.Expr), "a self-check cell ends with the checker's call"
    assert isinstance(last.value, ast.Call) and ast.unparse(last.value.func) == section.checker
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(tree, section.notebook, "exec"), ns)
        feedback = eval(compile(ast.Expression(last.value), section.notebook, "eval"), ns)
    return feedback, ns


# -- the typed literal against the expression it was computed with


def _typed_values(typed):
    """The numbers of a literal, each with half a unit of its last typed decimal."""
    value = eval(typed, {})  # a literal from the solutions file
    if isinstance(value, str):
        number, problem = parse_entry(value)
        assert problem is None, f"{typed} is not a number"
        return np.array([float(number)]), np.array([1e-12])
    tokens = re.findall(r"\d+(?:\.(\d+))?", typed)
    values = np.asarray(value, dtype=float).ravel()
    assert len(tokens) == values.size, f"could not read the decimals of {typed}"
    return values, np.array([0.5 * 10.0 ** -len(d) for d in tokens])


def _agrees(entry, ns):
    values, half = _typed_values(entry.typed)
    env = {"np": np, "p2": p2, **{k: v for k, v in ns.items() if not k.startswith("__")}}
    computed = np.asarray(eval(entry.computed, env), dtype=float).ravel()
    return computed.shape == values.shape and bool(
        np.all(np.abs(values - computed) <= half + 1e-9 * np.maximum(1, np.abs(computed)))
    )


def problems(section, entry):
    """What is wrong with one stated answer or mistake (an empty list: nothing)."""
    where = f"line {entry.line} ({section.checker}, {entry.typed!r})"
    if entry.kind == "computed":  # the cell as committed gives the names (M_quiz, ...)
        _, ns = run(section, Entry("computed", "...", False, entry.line))
        ok = _agrees(entry, ns)
        return [] if ok else [f"{where}: does not agree with `{entry.computed}` to its decimals"]
    feedback, ns = run(section, entry)
    found = []
    if not feedback.answered:
        found.append(f"{where}: the checker says it is not answered: {feedback}")
    elif entry.kind == "answer" and not feedback.ok:
        found.append(f"{where}: stated as an answer, but the checker says: {feedback}")
    elif entry.kind == "mistake":
        says = entry.says
        right = (
            feedback.message.startswith(says[:-1])
            if says.endswith("…")
            else feedback.message == says
        )
        if feedback.ok:
            found.append(f"{where}: stated as a mistake, but the checker accepts it")
        elif not right:
            found.append(
                f"{where}: the file quotes “{says}”, the checker says “{feedback.message}”"
            )
    if entry.computed is not None and not _agrees(entry, ns):
        found.append(f"{where}: does not agree with `{entry.computed}` to its decimals")
    return found


def all_problems(text):
    return [p for s in parse(text) for e in s.entries for p in problems(s, e)]


# -- the tests

SECTIONS = parse(SOLUTIONS.read_text(encoding="utf-8"))
ENTRIES = [(s, e) for s in SECTIONS for e in s.entries]


@pytest.mark.parametrize(
    "section, entry",
    ENTRIES,
    ids=[f"{s.checker}-{e.kind}-line{e.line}" for s, e in ENTRIES],
)
def test_stated_answer_or_mistake(section, entry):
    assert problems(section, entry) == []


def _self_checks():
    """(notebook, checker) of every self-check cell of the lessons, in lesson order."""
    found = []
    for path in sorted(NOTEBOOKS.glob("*.ipynb")):
        for src in _notebook_cells(path.name):
            if checker := _checker_call(src):
                assert "= ..." in src, f"{path.name}: a self-check cell with no placeholder"
                found.append((path.name, checker))
    return found


def test_every_self_check_has_a_section_in_lesson_order():
    assert [(s.notebook, s.checker) for s in SECTIONS] == _self_checks()
    assert {s.checker for s in SECTIONS} == {
        n for n in exercises.__all__ if n.startswith("check_")
    }


def test_a_line_the_test_cannot_read_fails():
    with pytest.raises(AssertionError, match="line 2"):
        parse("Cell: `a.ipynb` · `x = ...` · `check_x`\n- Answer: 0.5 (no backticks)\n")


def test_every_section_states_an_answer_and_mistakes():
    for s in SECTIONS:
        kinds = [e.kind for e in s.entries]
        assert "answer" in kinds and kinds.count("mistake") >= 3, s.checker


def _message_text(node, globals_):
    """The literal texts a message expression can produce (the longest piece of each)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return [node.value]
    if isinstance(node, ast.JoinedStr):
        pieces = [v.value for v in node.values if isinstance(v, ast.Constant)]
        return [max(pieces, key=len)] if pieces else []
    if isinstance(node, ast.Call) and ast.unparse(node.func) == "rounded_text":
        return [ROUNDED]
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):  # "...".format()
        return _message_text(node.func.value, globals_)
    if isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name):  # TABLE[key]
        table = globals_[node.value.id]
        return [max(re.split(r"\{[^}]*\}", v), key=len) for v in table.values()]
    return []


def checker_replies(name):
    """Every reply of checker ``name``: its Feedback messages and its table of mistakes."""
    fn = getattr(exercises, name)
    tree = ast.parse(inspect.getsource(fn))
    texts = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and ast.unparse(node.func) == "Feedback":
            texts += _message_text(node.args[1], fn.__globals__)
        if isinstance(node, ast.Call) and ast.unparse(node.func) == "check_answer":
            texts += _message_text(node.args[2], fn.__globals__)  # the general hint
        if isinstance(node, ast.Tuple) and len(node.elts) == 3:  # (test, ok, message)
            texts += _message_text(node.elts[2], fn.__globals__)
    return sorted(set(texts))


@pytest.mark.parametrize("section", SECTIONS, ids=[s.checker for s in SECTIONS])
def test_every_reply_of_the_checker_is_quoted(section):
    replies = checker_replies(section.checker)
    assert len(replies) >= 4
    seen = [run(section, e)[0].message for e in section.entries if e.kind != "computed"]
    missing = [
        text
        for text in replies
        if not any(text in message for message in seen)
        and not any(section.checker == c and text.startswith(t) for c, t in UNREACHABLE)
    ]
    assert missing == []


def _plant(text, old, new):
    assert text.count(old) == 1
    return text.replace(old, new)


def test_a_planted_wrong_answer_fails(tmp_path):
    text = SOLUTIONS.read_text(encoding="utf-8")
    planted = tmp_path / "self_checks.md"
    text_planted = _plant(text, "- Answer: `1.190`", "- Answer: `1.290`")
    text_planted = _plant(text_planted, '- Answer: `"c"`', '- Answer: `"b"`')
    text_planted = _plant(text_planted, "- Computed: `-3.15`", "- Computed: `-3.25`")
    planted.write_text(text_planted, encoding="utf-8")
    found = set(all_problems(planted.read_text(encoding="utf-8"))) - set(all_problems(text))
    assert any("'1.290'" in p and "the checker says" in p for p in found)
    assert any("'1.290'" in p and "does not agree" in p for p in found)
    assert any("'\"b\"'" in p and "the checker says" in p for p in found)
    assert any("'-3.25'" in p and "does not agree" in p for p in found)
    assert len(found) == 4


def test_a_checker_that_changes_its_answer_fails(monkeypatch):
    (section,) = [s for s in SECTIONS if s.checker == "check_why_lerp_s"]
    assert [p for e in section.entries for p in problems(section, e)] == []
    monkeypatch.setattr(lesson3, "WHY_LERP_S_RIGHT", "b")
    found = [p for e in section.entries for p in problems(section, e)]
    assert any("stated as an answer" in p for p in found)
    assert any("stated as a mistake, but the checker accepts it" in p for p in found)
