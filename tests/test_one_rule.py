"""One definition per rule, and the views that show it agree.

- The TRS explorer's table and picture give one verdict on the column read-off.
- "Singular" (and the degenerate knob) is SINGULAR_RTOL wherever it is asked: the
  jump explorer's Q, the 3D view's flat F, the inputs' refusal.
- One grammar for a matrix typed as text, in the command line, the slide and the deck,
  with one wording for each refusal, that never echoes a huge text back.
- And scans of the source that fail when a second definition appears: the knob angle
  by atan2, a matrix parser, a matrix validator, a literal tolerance in a view.
"""

import argparse
import ast
import functools
import re
from pathlib import Path

import numpy as np
import pytest

import polar2d as p2
from polar2d import cli, entry
from polar2d.apps import lecture
from polar2d.apps.deck import deck
from polar2d.apps.inputs import singular_message
from polar2d.apps.lecture import lecture_demo
from polar2d.apps.trs import trs_explorer
from polar2d.linalg2 import SINGULAR_RTOL, is_singular, singular_kind
from polar2d.scene.core import Text
from polar2d.scene.jump import JumpScene
from polar2d.scene.solid import solid_faces
from polar2d.shapes3d import block_f
from polar2d.style import NOTEBOOK, ROLE

PKG = Path(p2.__file__).parent


# --------------------------------------------------------------------------- TRS
def shear(s, mirror=False):
    A = np.eye(3)
    A[0, 1] = s
    if mirror:
        A[1, 1] = -1.0
    return A


@pytest.mark.parametrize(
    "A1", [shear(0.0), shear(5e-11), shear(5e-9), shear(1e-6), shear(1.0), shear(0.0, True)]
)
def test_the_table_and_the_picture_give_one_verdict_on_the_read_off(A1):
    app = trs_explorer(A=A1)
    app.model.update(show_readoff=True)
    app._refresh()
    table = "read-off is a rotation" in app.readout.value
    marks = [it for it in app.model.p_parts.live if isinstance(it, Text) and "apart" in it.text]
    assert len(marks) == 1
    picture = marks[0].text.endswith("✓")
    assert marks[0].color == (ROLE["good"] if picture else ROLE["bad"])
    assert table == picture == bool(p2.is_rotation(app.model.R_trs))


def test_a_shear_of_5e_9_is_no_rotation_in_either():
    app = trs_explorer(A=shear(5e-9))
    app.model.update(show_readoff=True)
    app._refresh()
    assert "not</b> a rotation" in app.readout.value
    texts = [it.text for it in app.model.p_parts.live if isinstance(it, Text)]
    assert "90.0° apart ✗" in texts and "normalised: no rotation" in texts


# --------------------------------------------------------------------------- singular
def thin(ratio):
    """diag(1, ratio): sigma2 / sigma1 = ratio."""
    return np.diag([1.0, ratio])


@pytest.mark.parametrize(
    "ratio, singular", [(0.5 * SINGULAR_RTOL, True), (2 * SINGULAR_RTOL, False)]
)
def test_singular_means_one_thing_everywhere(ratio, singular):
    M = thin(ratio)
    assert (singular_kind(M) == "singular") == singular
    assert bool(is_singular(M)) == singular
    assert (singular_message(M, "M") is not None) == singular  # the inputs refuse it
    assert JumpScene(M, NOTEBOOK).q_unique == (not singular)  # Q is not unique
    M3 = np.diag([1.0, 1.0, ratio])
    assert bool(is_singular(M3)) == singular
    # the 3D view: a flat F has no inside, so no face is culled
    faces, _ = solid_faces(block_f(), M3, ROLE["polar"])
    all_faces, _ = solid_faces(block_f(), np.diag([1.0, 1.0, 0.0]), ROLE["polar"])
    assert (len(faces) == len(all_faces)) == singular


@pytest.mark.parametrize("k, degenerate", [(0.9, True), (1.1, False)])
def test_the_degenerate_knob_has_the_same_threshold(k, degenerate):
    M = np.array([[1.0, 0.0], [0.0, -1.0]])
    M[1, 1] += k * SINGULAR_RTOL * np.sqrt(2.0)  # |v| against the size of M
    assert bool(p2.is_degenerate_knob(M)) == degenerate
    assert (p2.knob_verdict(M, 0.3) == "degenerate") == degenerate


# --------------------------------------------------------------------------- the grammar
TAKEN = {
    "1/2, 0; 0, 1": [[0.5, 0.0], [0.0, 1.0]],
    "0 -1; 1 0": [[0.0, -1.0], [1.0, 0.0]],
    "[[0, -1], [1, 0]]": [[0.0, -1.0], [1.0, 0.0]],
    "−2, 0; 0, 1;": [[-2.0, 0.0], [0.0, 1.0]],
    "1e-3 0; 0 3/4": [[1e-3, 0.0], [0.0, 0.75]],
}
REFUSED = [
    "1_000, 0; 0, 1",
    "1, 2; 3",
    "nan, 0; 0, 1",
    "1, 0;; 0, 1",
    "",
    "x",
    "1e7, 0; 0, 1",
    "1," * 50_000 + "1",
]


def app_refusal(text):
    try:
        lecture.parse_matrix(text, "M1")
    except ValueError as err:
        return str(err)
    return None


def cli_refusal(text):
    try:
        cli.parse_matrix(text, "M1")
    except argparse.ArgumentTypeError as err:
        return str(err)
    return None


def test_the_command_line_the_slide_and_the_deck_take_the_same_texts():
    d = deck()
    for text, want in TAKEN.items():
        assert np.array_equal(cli.parse_matrix(text), want)
        assert np.array_equal(lecture.parse_matrix(text, "M1"), want)
        d.custom_m1.value = text
        assert d.message.value == "" or "scenes" in d.message.value, d.message.value
        assert np.array_equal(d.model.slides[0].state()["M1"], want)


def test_they_refuse_the_same_texts_in_the_same_words():
    demo = lecture_demo()
    for text in REFUSED:
        said = cli_refusal(text)
        assert said is not None and said == app_refusal(text)
        assert "\n" not in said and len(said) < 240  # one line; a huge text is not echoed
        demo.custom_m1.value = text
        assert said in demo.message.value  # the slide says it, and keeps its matrices
        assert "last good" in demo.message.value
        demo.custom_m1.value = "0, -1; 1, 0"


def test_the_slide_says_why_it_refuses_a_3x3():
    text = "1, 0, 2; 0, 1, 1; 0, 0, 1"
    assert cli.parse_matrix(text).shape == (3, 3)  # the command line animates it
    said = app_refusal(text)
    assert "3x3" in said and "2x2" in said and "TRS explorer" in said


def test_a_huge_text_is_refused_unread_and_cut_in_the_message():
    said = cli_refusal("7" * 100_000)
    assert said == f"M1 is too long (100000 characters): type at most {entry.MAX_MATRIX_TEXT}."


# --------------------------------------------------------------------------- one definition
@functools.cache
def parsed():
    """``(relative path, tree, text)`` of every module of the package, parsed once."""
    out = []
    for path in sorted(PKG.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        out.append((path.relative_to(PKG).as_posix(), ast.parse(text), text))
    return out


def sources(where=("",), skip=()):
    """``(relative path, tree, text)`` of the package's modules under ``where``."""
    return [
        (rel, tree, text)
        for rel, tree, text in parsed()
        if any(rel.startswith(w) for w in where) and not any(rel.startswith(s) for s in skip)
    ]


# The lessons' self-checks (exercises/) compute what they expect on their own, from the
# student's numbers, and are left out of these scans.
EXERCISES = ("exercises/",)
# every atan2 in the package, and what it is the angle of
ATAN2 = {
    "knob.py": "theta*: knob_theta, the one formula of the knob angle",
    "rotation.py": "the angle of a rotation matrix R",
    "scene/reflection.py": "the direction of the mirror line (an eigenvector of Q)",
    "scene/skin.py": "the direction from the elbow to the dragged hand",
}


def test_the_knob_angle_has_one_formula():
    found = {}
    for rel, tree, _ in sources(skip=EXERCISES):
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                name = getattr(node.func, "attr", getattr(node.func, "id", ""))
                if name in ("arctan2", "atan2"):
                    found.setdefault(rel, []).append(node.lineno)
    assert set(found) == set(ATAN2), found  # a new one: is it theta* again? use knob_theta
    assert len(found["knob.py"]) == 1


def test_one_parser_of_matrix_text():
    # rows are split on ";" in one place; entries are parsed where they are typed
    for rel, tree, text in sources(skip=EXERCISES):
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Call)
                and getattr(node.func, "attr", "") in ("split", "partition")
                and any(isinstance(a, ast.Constant) and ";" in str(a.value) for a in node.args)
            ):
                assert rel == "entry.py", (
                    f"{rel}:{node.lineno} splits rows: use entry.parse_matrix"
                )
        if rel not in ("entry.py", "apps/inputs.py"):
            assert not re.search(r"\bparse_entry\(", text), f"{rel} parses entries itself"


def test_one_validator_of_matrices():
    # a refusal of a matrix's shape or entries comes from entry.matrix_message
    wording = re.compile(r"finite \dx\d|must be \dx\d|\dx\d matrix|too large to draw")
    for rel, tree, _ in sources(where=("scene/", "apps/", "paint/", "cli", "export", "__main__")):
        for node in ast.walk(tree):
            if isinstance(node, (ast.Raise, ast.Return, ast.Call)):
                for sub in ast.walk(node):
                    if isinstance(sub, ast.Constant) and isinstance(sub.value, str):
                        assert not wording.search(sub.value), (rel, sub.lineno, sub.value)


# literal tolerances in the views, each a drawing epsilon: a rule (singular, a rotation,
# a verdict) lives in the maths layer and the views ask it
EPSILONS = {
    ("apps/checks.py", "1e-06"): "not a tolerance: the smallest entry an app's extremes type",
    ("apps/deck.py", "1e-09"): "the theta and phi sliders' echo, to rounding",
    ("apps/knob.py", "1e-09"): "a page's frame already at a zero of the residual",
    ("apps/inputs.py", "1e-12"): "an entry box shows 0, not -0 or 1e-17",
    ("paint/canvas.py", "1e-06"): "the canvas resolution did not change",
    ("scene/deck_text.py", "1e-09"): "a caption writes a turn of 0 degrees as I",
    ("scene/deck_text.py", "1e-12"): "a caption's 1, 0 or t in [0, 1], to rounding",
    ("scene/figures.py", "1e-12"): "a drawn direction of length 0",
    ("scene/interp.py", "1e-09"): "theta_t's arc has a tip only when it has a length",
    ("scene/interp.py", "1e-300"): "a division by the area of the ends",
    ("scene/primitives.py", "1e-09"): "a zero-length arrow",
    ("scene/primitives.py", "1e-12"): "parallel dash segments",
    ("scene/skin.py", "1e-12"): "the skin's columns at the elbow, to rounding",
    ("scene/solid.py", "1e-12"): "a face normal of length 0",
    ("scene/ticks.py", "1e-09"): "rounding a tick to its step",
    ("scene/ticks.py", "1e-100"): "the smallest range a panel's axis is drawn for",
}


def test_no_tolerance_in_the_views_but_drawing_epsilons():
    found = set()
    for rel, tree, _ in sources(where=("scene/", "apps/", "paint/", "controls", "export")):
        # a comparison with a tiny number, or a tiny number given a name of its own
        places = [n for n in ast.walk(tree) if isinstance(n, ast.Compare)]
        places += [n.value for n in tree.body if isinstance(n, (ast.Assign, ast.AnnAssign))]
        for node in places:
            for sub in ast.walk(node):
                if isinstance(sub, ast.Constant) and isinstance(sub.value, float):
                    if 0 < sub.value <= 1e-5:
                        found.add((rel, repr(sub.value)))
    assert found == set(EPSILONS), sorted(found ^ set(EPSILONS))
