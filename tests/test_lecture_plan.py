"""The lecture plan (``course/lecture_plan.md``) walked against the deck.

Each **Keys** line of the plan says what to press and where the deck then is: scene
k, step s of n, and the preset (or a blank screen). The keys are pressed in the order
the plan gives them, on the deck's kernel side (its hotkey handler and scene menu, as
the clicker's key presses arrive from the browser), and each landing is checked. The
plan's timing tables are checked too: the questions per scene are the deck's, the
minutes add up to the class, and nothing a lecturer reads cites internal notes.
"""

import json
import re
from pathlib import Path

import pytest

from polar2d.apps.deck import deck

COURSE = Path(__file__).resolve().parent.parent / "course"
PLAN = COURSE / "lecture_plan.md"
HAND_IN = COURSE / "source" / "polar_handin" / "polar_handin.ipynb"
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
    [("### Class 1", [1, 2, 3, 4]), ("### Class 2", [5, 6, 7, 8, 9])],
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


def _numbers(text):
    """The numbers a phrase names: "1–4" is 1, 2, 3, 4; "4, 7 and 8" is 4, 7, 8."""
    found = set()
    for a, b in re.findall(r"(\d+)(?:–(\d+))?", text):
        found |= set(range(int(a), int(b or a) + 1))
    return found


def _lessons(text):
    """The lessons a text names: "lesson 4 (...), lesson 7" and "lessons 2 and 3"."""
    lists = re.findall(r"\blessons? (\d+(?:–\d+)?(?:(?:, | and )\d+(?:–\d+)?)*)", text)
    return set().union(*map(_numbers, lists))


def test_the_hand_in_is_due_after_the_lessons_its_questions_need():
    """Every lesson a question of the hand-in names is read by the time it is due, and
    the plan says where every question belongs."""
    text = plan_text()
    bullets = [" ".join(p.split()) for p in text.split("\n- ")]
    hand_in = next(p for p in bullets if p.startswith("**Hand-in:**"))
    assert "end of class 2" in hand_in, hand_in
    needs = {}  # question -> the lesson it names, from the hand-in's own headings
    for cell in json.loads(HAND_IN.read_text(encoding="utf-8"))["cells"]:
        found = re.match(r"## Question (\d+) · .*\(lesson (\d+)\)", "".join(cell["source"]))
        if cell["cell_type"] == "markdown" and found:
            needs[int(found.group(1))] = int(found.group(2))
    assert len(needs) >= 7, needs
    read = set().union(*(_lessons(p) for p in bullets if p.startswith("**Reading")))
    after = _lessons(next(p for p in bullets if p.startswith("**Reading after class 2:**")))
    due = re.search(r"when (lessons [\d, and]+) have been read", hand_in)
    assert due, hand_in
    assert read == set(range(1, 9)) - {6}, read  # lesson 6 is the lecture demo itself
    assert set(needs.values()) <= read, (needs, read)
    assert set(needs.values()) & after <= _lessons(due.group(1)), (needs, due.group(1))
    placed = set()
    for first in re.findall(r"[Qq]uestions? (\d+(?:–\d+)?)", hand_in):
        placed |= _numbers(first)
    assert placed == set(needs), (placed, hand_in)


def test_no_internal_notes_in_what_a_lecturer_reads():
    for path in (PLAN, PLAN.parent / "README.md"):
        text = path.read_text(encoding="utf-8")
        found = re.findall(r"\b(?:issues? \d+|items? \d+|round[- ]\d+)\b", text, flags=re.I)
        assert not found, (path.name, found)
