"""Every sentence of the lessons that names a colour, a line style, a count or a key is
true of the figure or the code it names (``tests/lesson_text.py`` reads and checks them).

Every decimal number in a lesson's text is printed by one of its checked cells (to the
digits the text gives) or computed in this file.

The checks can fail: false sentences planted into copies of the lessons, one of each
kind, are each caught, and caught for what they claim; so is a planted false number.
"""

import copy
import math
import re

import pytest

from . import lesson_text as lt
from .test_notebooks_clean import ALL, NB_DIR, load_expected


@pytest.mark.parametrize("name", ALL)
def test_every_sentence_is_true_of_its_figure(name):
    problems = lt.lesson_problems(lt.read(NB_DIR / name), name, len(ALL))
    assert not problems, "\n".join(problems)


def test_the_lessons_make_claims_of_every_kind():
    # the check is not vacuous: the lessons name colours, styles, counts and keys
    found = {"colour": 0, "style": 0, "count": 0, "key": 0, "of": 0}
    for name in ALL:
        for cell in lt.read(NB_DIR / name).cells:
            if cell.cell_type != "markdown":
                continue
            for s in lt.sentences(cell.source):
                colours, styles = lt.colour_claims(s)
                found["colour"] += len(colours)
                found["style"] += len(styles) + sum(st is not None for _, st, _ in colours)
                found["key"] += len(lt.key_claims(s))
                words = lt._words(s)
                found["count"] += sum(
                    lt._count(a) is not None and b in lt.COUNTS
                    for a, b in zip(words, words[1:], strict=False)
                )
                found["of"] += bool(re.search(r"\bLesson \d+ of \d+\b", s))
    assert all(n >= 3 for n in found.values()), found


# (lesson, text in a markdown cell, the false text put in its place, words of the problem)
PLANTED = [
    (
        "03_polar_interpolation.ipynb",
        "the blue\ncurve the polar one (both solid lines)",
        "the blue dashed curve the polar one",
        "'blue dashed curve'",
    ),
    ("01_the_problem.ipynb", "*Lesson 1 of 8*", "*Lesson 1 of 7*", "lesson 1 of 8"),
    ("08_skinning.ipynb", "press F to fold", "press G to fold", "'G' is not a key"),
    (
        "08_skinning.ipynb",
        "the dual blend in green",
        "the dual blend in purple",
        "'purple'",
    ),
    (
        "02_the_knob.ipynb",
        "the orange outline is turned",
        "the purple outline is turned",
        "'purple outline'",
    ),
    (
        "02_the_knob.ipynb",
        "for the matrix in the four boxes",
        "for the matrix in the six boxes",
        "4 boxes, not six",
    ),
    (
        "02_the_knob.ipynb",
        "In the explorer this is the third panel",
        "In the explorer this is the first panel",
        "'green arrow' item in the figure in panel 1",
    ),
    (
        "04_affine_and_trs.ipynb",
        "press ▶ (or Space with",
        "press Q (or Space with",
        "'Q' is not a key",
    ),
    (
        "06_lecture_demo.ipynb",
        "press 2 for *rotation 180°*",
        "press 3 for *rotation 180°*",
        "3 chooses",
    ),
    ("07_polar_in_3d.ipynb", "the 20 corners of the F", "the 24 corners of the F", "20 corners"),
    (
        "07_polar_in_3d.ipynb",
        "the dash-dotted line is that axis",
        "the dotted line is that axis",
        "no dotted line",
    ),
    (
        "04_affine_and_trs.ipynb",
        "The black dot is the translation",
        "The green dot is the translation",
        "'green dot'",
    ),
]


@pytest.mark.parametrize("name, true, false, words", PLANTED, ids=[p[2][:28] for p in PLANTED])
def test_a_planted_false_sentence_is_caught(name, true, false, words):
    nb = lt.read(NB_DIR / name)
    planted = copy.deepcopy(nb)
    cells = [c for c in planted.cells if c.cell_type == "markdown" and true in c.source]
    assert len(cells) == 1, f"{true!r} is not in {name} (the lesson changed: update PLANTED)"
    cells[0].source = cells[0].source.replace(true, false)
    problems = lt.lesson_problems(planted, name, len(ALL))
    # caught, for what it claims, and nothing else: every problem is the planted sentence's
    assert problems and words in problems[0], problems
    planted_words = lt.sentences(false)[0][:20]
    assert all(planted_words in p for p in problems), problems


def test_reading_claims():
    colours, styles = lt.colour_claims("the blue dashed curve and the orange-red lerp curve")
    assert colours == [("blue", "dashed", "curve"), ("orange-red", None, "curve")]
    assert styles == []
    assert lt.colour_claims("the dashed outlines stand still") == ([], [("dashed", "outline")])
    assert lt.key_claims("press Space to play; press 3 for rotation + stretch and S to snap") == [
        ("Space", None),
        ("3", "rotation + stretch"),
        ("S", None),
    ]
    assert lt.key_claims("Run the cells (Shift + Enter).") == []
    # formulas and code are not read as words
    assert lt.sentences("The $\\det$ of `np.linalg.det` is 1.") == ["The FORMULA of CODE is 1."]


# -- numbers: every decimal in a lesson's text is printed by one of its checked cells
# (tests/notebook_outputs.json, to the digits the text gives), or is computed here

GOLDEN = (1 + 5**0.5) / 2  # the shear's larger stretch factor; the smaller is 1 / GOLDEN
EXPLAINED = {
    "01_the_problem.ipynb": {"0.3": 0.3},  # the t of the cells, an input
    "03_polar_interpolation.ipynb": {
        # the shear: its knob angle, and (1 + 0.618 t)(1 - 0.382 t) = 1 + 0.236 t (1 - t)
        "-26.6": math.degrees(math.atan2(0.0 - 1.0, 1.0 + 1.0)),
        "0.382": 1 - 1 / GOLDEN,
        "0.236": (GOLDEN - 1) * (1 - 1 / GOLDEN),
        "1.309": (1 + GOLDEN) / 2,
        "0.809": (1 + 1 / GOLDEN) / 2,
        # the rotation + stretch: (1 + 0.5 t)(1 - 0.4 t) = 1 + 0.1 t - 0.2 t^2
        "0.4": 1 - 0.6,
        "0.1": 0.5 - 0.4,
    },
    "05_edge_cases_and_3d.ipynb": {"0.002": 1.001 - 0.999, "1.1": 1.1},  # inputs
    # inputs: the falloff width and the x of self-check 1 (and weights summing to 0.9),
    # the vertex and weights of self-check 2, the elbow's half width and the ring's radius
    "08_skinning.ipynb": {
        "0.4": 0.4,
        "0.9": 0.9,
        "1.2": 1.2,
        "0.1": 0.1,
        "0.3": 0.3,
        "0.7": 0.7,
        "0.2": 0.2,
    },  # fmt: skip
}


def number_problems(nb, name, outputs):
    printed = [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?", " ".join(outputs.values()))]
    md = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    out = []
    for text in sorted(set(re.findall(r"(?<![\w.\[])[-−]?\d+\.\d+(?![\w.])", md))):
        value, digits = float(text.replace("−", "-")), len(text.split(".")[1])
        half = 0.5 * 10.0**-digits + 1e-12
        known = EXPLAINED.get(name, {})
        if text in known and abs(known[text] - value) <= half:
            continue
        if not any(abs(p - value) <= half for p in printed):
            out.append(f"{name}: {text} is neither printed by a checked cell nor computed")
    return out


@pytest.mark.parametrize("name", [n for n in ALL if n != "06_lecture_demo.ipynb"])
def test_numbers_in_the_text_are_printed_or_computed(name):
    outputs = load_expected().get(name, {})
    assert not number_problems(lt.read(NB_DIR / name), name, outputs)


def test_a_planted_false_number_is_caught():
    name = "03_polar_interpolation.ipynb"
    nb = copy.deepcopy(lt.read(NB_DIR / name))
    cell = next(c for c in nb.cells if "rises to 1.059" in c.source)
    cell.source = cell.source.replace("rises to 1.059", "rises to 1.095")
    problems = number_problems(nb, name, load_expected()[name])
    assert problems == [f"{name}: 1.095 is neither printed by a checked cell nor computed"]


# -- what the lessons say the package does, against the package


def _markdown(name):
    return "\n".join(c.source for c in lt.read(NB_DIR / name).cells if c.cell_type == "markdown")


def _paragraph(text, words):
    """The one paragraph of ``text`` that holds ``words``."""
    found = [p for p in re.split(r"\n\s*\n", text) if words in p]
    assert len(found) == 1, f"{words!r} is in {len(found)} paragraphs"
    return found[0]


def test_lesson_5_says_what_a_half_turn_does():
    import numpy as np

    import polar2d as p2

    text = _paragraph(_markdown("05_edge_cases_and_3d.ipynb"), "For exactly 180°")
    assert "counter-clockwise" in text
    m = re.search(r"`p2\.HALF_TURN_TOL`\s*\n?\(\$10\^\{(-\d+)\}\$ rad\)", text)
    assert m and 10.0 ** int(m.group(1)) == p2.HALF_TURN_TOL, "the tolerance the text names"
    # and the package does it: every whole-degree start, half a turn either way
    for start in range(-360, 361):
        for other in (start + 180, start - 180):
            R0, R1 = p2.rotation(np.radians(start)), p2.rotation(np.radians(other))
            half = np.degrees(p2.angle(p2.interp_rotation(R0, R1, 0.5)))
            turned = (half - start + 180.0) % 360.0 - 180.0
            assert abs(turned - 90.0) < 1e-9, (start, other, turned)


def test_lesson_5_quotes_what_the_jump_explorer_says_at_det_zero():
    import numpy as np

    import polar2d as p2
    from polar2d.apps.jump import FAMILIES
    from polar2d.widgets import knob_jump_explorer

    text = _paragraph(_markdown("05_edge_cases_and_3d.ipynb"), "At $m_{22} = 0$ exactly")
    (quoted,) = re.findall(r'the explorer says so: "([^"]+)"', text)
    family = next(f for f in FAMILIES if "det M = 0" in f)
    shown = re.sub(r"<[^>]+>", "", knob_jump_explorer(family, 0.0).readout.value)
    assert quoted in shown, shown
    assert "Q = I$" in text  # and what p2.polar returns there
    Q, _ = p2.polar(np.diag([1.0, 0.0]), allow_reflection=True)
    assert np.array_equal(Q + 0.0, np.eye(2))


STRETCH_PROMISE = re.compile(r"honest stretch|turns without shrinking|always a (?:pure )?stretch")


@pytest.mark.parametrize("name", ALL)
def test_a_stretch_is_promised_only_for_keyframes_with_positive_det(name):
    for s in re.split(r"(?<=[.:;])\s+(?=[A-Z$-])", _markdown(name)):
        if STRETCH_PROMISE.search(s):
            assert re.search(r"\\det\s*(?:M\s*)?>\s*0|two rotations", s), s


def test_lesson_3_names_where_the_reflection_blend_flattens():
    import numpy as np

    import polar2d as p2
    from polar2d.presets import PRESETS

    text = _paragraph(_markdown("03_polar_interpolation.ipynb"), "preset **reflection**")
    num, den = map(int, re.search(r"passes through 0\s+at \$t = (\d+)/(\d+)\$", text).groups())
    keys = p2.polar_keys(np.eye(2), PRESETS["reflection"])
    assert abs(np.linalg.det(keys.at(num / den)[2])) < 1e-12
    assert np.linalg.det(keys.at(num / den - 0.01)[2]) > 0 > np.linalg.det(keys.at(0.99)[2])


def test_the_readme_caption_states_the_area_the_picture_shows():
    import numpy as np

    import polar2d as p2
    from polar2d.presets import PRESETS

    readme = (NB_DIR.parent / "README.md").read_text(encoding="utf-8")
    (caption,) = re.findall(r"!\[([^\]]*)\]\(docs/interp_explorer\.png\)", readme)
    m = re.search(
        r"at t = ([\d.]+) .*the preset (.+?): the naive blend \(left\) has lost (\d+) % of its "
        r"area \(det ([\d.]+)\), polar interpolation \(middle\) keeps it \(det ([\d.]+)\)",
        caption,
    )
    assert m, caption
    t, preset, lost, lerp_det, polar_det = m.groups()
    M1 = PRESETS[preset]
    d_lerp = float(np.linalg.det(p2.lerp(np.eye(2), M1, float(t))))
    d_polar = float(np.linalg.det(p2.interp_polar(np.eye(2), M1, float(t))))
    assert int(lost) == round(100 * (1 - d_lerp))
    assert abs(float(lerp_det) - d_lerp) <= 0.0005 + 1e-12
    assert abs(float(polar_det) - d_polar) <= 0.0005
