"""Read the lessons' sentences that name a colour, a line style, a count or a key, and
check each against the figure or the code it names (used by ``test_lesson_text.py``).

A sentence's figure is the app of its section: the first app built in a code cell after
it, before the next ``##`` heading, or else the last app built above it. The apps are
built by running the lesson's code cells in order (magics left out), as a student
would, and their scenes are read in a few states (as built, after Snap, with ghost
frames, at t = 0.5, and at every key frame pair of a preset menu), so that a sentence
about any of these finds its items.

- A colour word (style.py's Okabe-Ito names, as a reader says them) must be a colour
  of an item of that scene; with a line style next to it ("blue dashed curve") an item
  of that colour and style; with a noun after it ("green arrow") an item of that kind;
  in a sentence naming "the third panel", an item of that panel.
- A line style alone ("the dashed outlines") must be the style of some item of its kind.
- "Lesson N of M" must give the lesson's number and the number of lessons; "four boxes",
  "20 corners", "seven presets", "three panels" the count of the thing in the app.
- "press S", "Space", "press 3 for *rotation + stretch*" must be keys of the app's hotkey
  map (``app.hotkey_widget.key_names``); a number key with a preset after it must choose
  that preset when pressed.
"""

import json
import re
from pathlib import Path

from polar2d.presets import PRESETS
from polar2d.style import COLORS, ROLE

from .lesson_figures import app_features, build_apps, hex_colour, is_app_cell, scene_of

# -- words -------------------------------------------------------------------------------

#: what a reader calls each colour of the palette (style.COLORS, ROLE)
COLOUR_WORDS = {
    "orange-red": {COLORS["vermillion"]},
    "vermillion": {COLORS["vermillion"]},
    "red": {COLORS["vermillion"]},
    "orange": {COLORS["orange"]},
    "blue": {COLORS["blue"]},
    "light blue": {COLORS["sky"]},
    "sky blue": {COLORS["sky"]},
    "green": {COLORS["green"]},
    "yellow": {COLORS["yellow"]},
    "purple": {COLORS["purple"]},
    "pink": {COLORS["purple"]},
    "grey": {COLORS["grey"], ROLE["muted"], ROLE["grid"]},
    "gray": {COLORS["grey"], ROLE["muted"], ROLE["grid"]},
    "dark grey": {ROLE["ink"]},
    "black": {COLORS["black"]},
    "white": {"#ffffff"},
}
STYLE_WORDS = ("dash-dotted", "dashed", "dotted", "solid")
#: nouns after a colour or a style, and the kinds of item they may be
NOUN_KINDS = {
    "arrow": {"arrow"},
    "direction": {"arrow"},
    "dot": {"dots"},
    "diamond": {"dots"},
    "marker": {"dots"},
    "curve": {"path"},
    "line": {"path"},
    "axis": {"path"},
    "arc": {"path"},
    "ellipse": {"path"},
    "outline": {"outline", "path"},
    "f": {"filled", "outline"},
    "label": {"text"},
    "text": {"text"},
}
NUMBER_WORDS = {
    w: i
    for i, w in enumerate(
        "zero one two three four five six seven eight nine ten eleven twelve".split()
    )
}
ORDINALS = {w: i for i, w in enumerate("first second third fourth fifth sixth".split())}


# -- the text ----------------------------------------------------------------------------


def plain(markdown):
    """Markdown as the words a reader reads: no LaTeX, no emphasis marks, no tags."""
    text = re.sub(r"\$\$.*?\$\$", " ", markdown, flags=re.S)
    text = re.sub(r"\$[^$]*\$", " FORMULA ", text)
    text = re.sub(r"<[^>]+>", " ", text)
    text = re.sub(r"`[^`]*`", " CODE ", text)
    text = text.replace("**", "").replace("*", "")
    text = re.sub(r"^\s*>\s?", "", text, flags=re.M)
    return text


def sentences(markdown):
    """The sentences of a markdown cell, each on one line."""
    text = plain(markdown)
    out = []
    for block in re.split(r"\n\s*\n|\n\s*[-|]", text):
        block = " ".join(block.split())
        out += [s for s in re.split(r"(?<=[.!?:;])\s+(?=[A-Z(])", block) if s]
    return out


# -- the checks --------------------------------------------------------------------------


def _words(sentence):
    return re.findall(r"[a-z0-9]+(?:-[a-z]+)*", sentence.lower())


def colour_claims(sentence):
    """``[(colour, style or None, noun or None)]`` and ``[(style, noun or None)]``."""
    words = _words(sentence)
    colours, styles, used = [], [], set()
    i = 0
    while i < len(words):
        two = " ".join(words[i : i + 2])
        word = two if two in COLOUR_WORDS else words[i]
        if word in COLOUR_WORDS:
            n = len(word.split())
            style = None
            if i > 0 and words[i - 1] in STYLE_WORDS:
                style = words[i - 1]
                used.add(i - 1)
            j = i + n
            if j < len(words) and words[j] in STYLE_WORDS:
                style = words[j]
                used.add(j)
                j += 1
            noun = _noun(words[j : j + 2])
            colours.append((word, style, noun))
            i = j
            continue
        i += 1
    for k, w in enumerate(words):
        if w in STYLE_WORDS and k not in used:
            styles.append((w, _noun(words[k + 1 : k + 3])))
    return colours, styles


def _noun(words):
    for w in words:
        w = w[:-1] if w.endswith("s") and w[:-1] in NOUN_KINDS else w
        if w in NOUN_KINDS:
            return w
    return None


def _count(word):
    if word.isdigit():
        return int(word)
    return NUMBER_WORDS.get(word)


#: countable things in an app, and how many it has
COUNTS = {
    "boxes": lambda app: len((getattr(app, "matrix", None) or app.start).entries),
    "corners": lambda app: len(app.model.solid.vertices),
    "presets": lambda app: len(PRESETS),
    "panels": lambda app: len(scene_of(app).panels),
}

KEY_WORDS = {
    "space": "Space",
    "←": "ArrowLeft",
    "→": "ArrowRight",
    "↑": "ArrowUp",
    "↓": "ArrowDown",
}


def key_claims(sentence):
    """``[(key name, preset named after it or None)]`` of "press X" and "Space"."""
    out = []
    pattern = r"\bpress (Space|[A-Z0-9←→↑↓])\b(?!\s*\+)(?: for ([^;,.]+?)(?= and |[;,.]|$))?"
    for m in re.finditer(pattern, sentence):
        out.append((m.group(1), (m.group(2) or "").strip() or None))
    for m in re.finditer(r"\band ([A-Z0-9]) to \w", sentence):
        out.append((m.group(1), None))
    for m in re.finditer(r"\bSpace\b", sentence):
        if not re.search(r"\bpress Space\b", sentence[max(0, m.start() - 6) : m.end()]):
            out.append(("Space", None))
    return out


def key_name(word):
    return KEY_WORDS.get(word.lower(), word.lower() if len(word) == 1 else word)


def lesson_problems(nb, name, lessons):
    """Every sentence of ``nb`` that names a colour, style, count or key wrongly."""
    problems = []
    cells = nb.cells
    number = int(name[:2])
    wanted = {}
    for i, cell in enumerate(cells):
        if cell.cell_type != "markdown":
            continue
        for s in sentences(cell.source):
            m = re.search(r"\bLesson (\d+) of (\d+)\b", s)
            if m and (int(m.group(1)), int(m.group(2))) != (number, lessons):
                problems.append(f"{name}: {s!r}: this is lesson {number} of {lessons}")
            colours, styles = colour_claims(s)
            counts = [
                (w, noun)
                for w, noun in zip(_words(s), _words(s)[1:], strict=False)
                if _count(w) is not None and noun in COUNTS
            ]
            keys = key_claims(s)
            if colours or styles or counts or keys:
                wanted.setdefault(_figure_cell(cells, i), []).append(
                    (s, colours, styles, counts, keys)
                )
    if not wanted:
        return problems
    if None in wanted:
        for s, *_ in wanted.pop(None):
            problems.append(f"{name}: {s!r} names a figure, but no app is built near it")
    apps = build_apps(nb, wanted)
    for cell_index, claims in wanted.items():
        app = apps[cell_index]
        seen = app_features(app)
        keys = set(getattr(getattr(app, "hotkey_widget", None), "key_names", ()))
        for claim in claims:
            problems += _check_sentence(name, app, seen, keys, *claim)
    return problems


def _figure_cell(cells, i):
    """The index of the app cell that markdown cell ``i`` talks about, or None."""
    for j in range(i + 1, len(cells)):
        c = cells[j]
        if c.cell_type == "markdown" and re.match(r"\s*## ", c.source):
            break
        if is_app_cell(c):
            return j
    for j in range(i - 1, -1, -1):
        if is_app_cell(cells[j]):
            return j
    return None


def _check_sentence(name, app, seen, keys, s, colours, styles, counts, key_list):
    out = []
    where = f"{name}: {s!r}"
    m = re.search(r"\b(" + "|".join(ORDINALS) + r") panel\b", s.lower())
    panel = ORDINALS[m.group(1)] if m else None
    if panel is not None and panel >= len(scene_of(app).panels):
        out.append(f"{where}: the figure has {len(scene_of(app).panels)} panels")
    for word, style, noun in colours:
        hexes = {hex_colour(h) for h in COLOUR_WORDS[word]}
        ok = any(
            c in hexes
            and (style is None or st == style)
            and (noun is None or kind in NOUN_KINDS[noun])
            and (panel is None or k == panel)
            for k, c, st, kind in seen
        )
        if not ok:
            what = " ".join(x for x in (word, style, noun) if x)
            at = f" in panel {panel + 1}" if panel is not None else ""
            out.append(f"{where}: no {what!r} item in the figure{at}")
    for style, noun in styles:
        if not any(
            st == style and (noun is None or kind in NOUN_KINDS[noun]) for _, _, st, kind in seen
        ):
            out.append(f"{where}: no {style} {noun or 'item'} in the figure")
    for word, noun in counts:
        real = COUNTS[noun](app)
        if _count(word) != real:
            out.append(f"{where}: the app has {real} {noun}, not {word}")
    for key, preset in key_list:
        k = key_name(key)
        if k not in keys:
            out.append(f"{where}: {key!r} is not a key of the app ({sorted(keys)})")
        elif preset is not None and hasattr(app, "preset"):
            app.hotkey_widget.press(k)
            if app.preset.value != preset:
                out.append(f"{where}: {key} chooses {app.preset.value!r}, not {preset!r}")
    return out


class _Node(dict):
    """A notebook's JSON object with attribute access, as nbformat gives it."""

    def __getattr__(self, key):
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key) from None

    def __setattr__(self, key, value):
        self[key] = value


def read(path):
    """The lesson at ``path`` (nbformat 4), its cells' sources joined into one string.

    Plain JSON, not nbformat: importing nbformat imports jsonschema, whose URI format
    checks compile their grammars at import (about 5 s, for each pytest worker).
    """
    nb = json.loads(Path(path).read_text(encoding="utf-8"), object_hook=_Node)
    assert nb.nbformat == 4, f"{path}: nbformat {nb.nbformat}"
    for cell in nb.cells:
        if isinstance(cell.source, list):
            cell.source = "".join(cell.source)
    return nb


def all_problems(paths):
    lessons = len(paths)
    out = []
    for p in paths:
        out += lesson_problems(read(p), p.name, lessons)
    return out
