"""The lecture plan (``course/lecture_plan.md``) walked against the deck.

Each **Keys** line of the plan says what to press and where the deck then is: scene
k, step s of n, and the preset (or a blank screen). The keys are pressed in the order
the plan gives them, on the deck's kernel side (its hotkey handler and scene menu, as
the clicker's key presses arrive from the browser), and each landing is checked. The
plan's timing tables are checked too: the questions per scene are the deck's, the
minutes add up to the class, and nothing a lecturer reads cites internal notes.
"""

import re
from pathlib import Path

import pytest

from polar2d.apps.deck import deck

PLAN = Path(__file__).resolve().parent.parent / "course" / "lecture_plan.md"
KEY_NAMES = {
    "B": "b",
    "R": "r",
    "S": "s",
    "↑": "ArrowUp",
    "↓": "ArrowDown",
    "←": "ArrowLeft",
    "→": "ArrowRight",
    "Space": "Space",
}
SEGMENT = re.compile(r"(\(a new page\)\s*)?((?:`[^`]+`\s*)+)→\s*(.+)")
TARGET = re.compile(r"scene (\d+), step (\d+) of (\d+)(?:, (.+))?$")

pytestmark = pytest.mark.usefixtures("quick_backgrounds")


def plan_text():
    return PLAN.read_text(encoding="utf-8")


def key_lines(text):
    """``[(line number, [(new page?, [keys], target)])]`` of every **Keys** line."""
    out = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip().startswith("**Keys**"):
            continue
        moves = []
        rest = line.strip()[len("**Keys**") :].strip()
        # segments "[(a new page)] `key` `key` → target", joined by " · " (2·R has none)
        for part in re.split(r"\s+·\s+(?=[`(])", rest):
            m = SEGMENT.fullmatch(part)
            assert m, f"line {number}: cannot read {part!r} (keys → where)"
            keys = re.findall(r"`([^`]+)`", m.group(2))
            moves.append((bool(m.group(1)), keys, m.group(3).strip()))
        out.append((number, moves))
    return out


def press(d, key):
    if key.startswith("menu "):
        d.scene_menu.value = int(key.split()[1]) - 1
    else:
        d.hotkey_widget.press(KEY_NAMES.get(key, key))


def where(d):
    s = d.model.slide
    return f"scene {s.number}, step {s.step + 1} of {len(s.steps)}, {s.preset}"


def test_the_plan_has_a_keys_line_for_every_question():
    lines = key_lines(plan_text())
    answers = sum(1 for _, moves in lines for *_, target in moves if target != "blank")
    assert len(lines) >= 20 and answers >= 40


def test_every_key_sequence_of_the_plan_lands_where_the_plan_says():
    d, visited = deck(), set()
    for number, moves in key_lines(plan_text()):
        for new_page, keys, target in moves:
            if new_page:  # class 2 opens the deck again: a fresh page, a fresh kernel
                d = deck()
            for key in keys:
                press(d, key)
            said = f"line {number}: {' '.join(keys)} → {target}; the deck is at {where(d)}"
            if target == "blank":
                assert d.model.blank, said
                continue
            m = TARGET.match(target)
            assert m, f"line {number}: cannot read {target!r}"
            scene, step, steps, preset = m.groups()
            s = d.model.slide
            assert not d.model.blank, said
            assert (s.number, s.step + 1, len(s.steps)) == (int(scene), int(step), int(steps)), (
                said
            )
            if preset:
                assert s.preset == preset, said
            visited.add((s.number, s.step))
    deck_steps = {(s.number, k) for s in deck().model.slides for k in range(len(s.steps))}
    assert visited == deck_steps, f"the plan never shows {sorted(deck_steps - visited)}"


def test_home_for_the_summary_shows_scene_1_as_it_was_left():
    """The summary says Home: scene 1 at its last step, not scene 2."""
    text = plan_text()
    summary = text[text.index("### Summary (5 min)") :]
    assert "Home" in summary.split("## Class 2")[0]
    assert "Home, then PageDown" not in text


def _table(text, heading):
    """The rows of the first table after ``heading``: ``[(scene, questions, minutes, from)]``."""
    part = text[text.index(heading) :]
    rows = []
    for line in part.splitlines()[1:]:
        if line.startswith("### ") or line.startswith("## "):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and cells[2] not in ("questions", "---"):
            rows.append((cells[0], cells[2], int(cells[3]), int(cells[4])))
    return rows


@pytest.mark.parametrize(
    "heading, scenes",
    [("### Class 1", [1, 2, 3, 4]), ("### Class 2", [5, 6, 7, 8])],
    ids=["class 1", "class 2"],
)
def test_each_class_fits_50_minutes_with_the_decks_questions(heading, scenes):
    rows = _table(plan_text(), heading)
    slides = deck().model.slides
    start = 0
    for number, questions, minutes, since in rows:
        assert since == start, (heading, number, since, start)
        start += minutes
        if number != "–":
            assert int(questions) == len(slides[int(number) - 1].questions), (heading, number)
    assert [int(r[0]) for r in rows if r[0] != "–"] == scenes
    assert start <= 50, f"{heading}: {start} minutes"


def test_the_hand_in_is_due_after_the_lesson_its_last_question_needs():
    text = plan_text()
    hand_in = next(p for p in text.split("\n- ") if p.startswith("**Hand-in:**"))
    assert "end of\n  class 2" in hand_in or "end of class 2" in hand_in, hand_in
    assert "lessons 4 and 7 have been read" in hand_in, hand_in
    assert (
        "question 6\n  follows scene 8 (lesson 7)" in hand_in
        or "question 6 follows scene 8" in hand_in
    )


def test_no_internal_notes_in_what_a_lecturer_reads():
    for path in (PLAN, PLAN.parent / "README.md"):
        text = path.read_text(encoding="utf-8")
        found = re.findall(r"\b(?:issues? \d+|items? \d+|round[- ]\d+)\b", text, flags=re.I)
        assert not found, (path.name, found)
