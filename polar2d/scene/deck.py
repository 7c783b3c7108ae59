"""A deck for the hall: scenes of the apps, one idea each, with questions inside them.

A :class:`Slide` is one scene of the deck. It holds a scene model that an app already
has (:class:`~polar2d.scene.interp.InterpScene`, :class:`~polar2d.scene.knob.KnobScene`
...), built on a 1920 x 1000 picture with a layout for the hall (three panels at most,
every text at least 3.5 % of the height: :data:`polar2d.style.DECK`); the presets that a
number key picks; and its steps. A step asks a :class:`Question` before the hall sees
the answer ("What will the area be at t = 1/2?"), and the next step reveals it (the lerp
curve is drawn). What a step shows or hides is state of the scene model (``show_lerp``,
``show_answer``, ``t`` ...), never a second way of drawing.

A strip along the top of every slide (the panel ``deck_caption``) says the scene's name,
"k / N", and the question or its answer.

:class:`DeckModel` is the model of the deck app: the slides, which one is shown, and a
black picture for a blank screen. Its state is the index of the slide shown and that
slide's state, so an update that fails can be undone. The eight slides of the lecture
are in :mod:`polar2d.scene.slides`. The deck holds them as :class:`Slides`: each is
built the first time it is shown (or painted ahead), so the first one paints without
waiting for the other seven; the scene menu needs only their names
(:class:`SlideSpec`).
"""

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..style import DECK, ROLE
from .core import Panel, Scene, Text

__all__ = ["DECK_SIZE", "CAPTION", "PANEL_TOP", "CUSTOM", "Question", "Slide", "DeckModel"]
__all__ += ["SlideSpec", "Slides"]
__all__ += ["deck_scene", "slide_layout", "text_panel", "text_rows"]

#: the picture of every slide (pixels); the canvas shows it 1:1 with the device pixels
DECK_SIZE = (1920, 1000)
#: the strip along the top: the name, k / N, the question or its answer
CAPTION = (0, 0, DECK_SIZE[0], 128)
#: where the panels start (their titles sit above them, under the caption)
PANEL_TOP = 190
#: the preset name of a pair of the lecturer's own (the deck's entry row)
CUSTOM = "custom…"
#: how many characters of the caption's second line fit the strip at the readout size
_LINE_CHARS = 76


def deck_scene():
    """An empty slide picture: 1920 x 1000, the deck's style."""
    return Scene(*DECK_SIZE, DECK)


def slide_layout(panels, **more):
    """A slide's layout: ``panels`` maps a panel's key to ``(x, width, height)`` or
    ``(x, width, height, title)``, the panel's top at :data:`PANEL_TOP`; ``more`` (text
    anchors, flags) goes in as it is.

    >>> slide_layout({"det": (1560, 330, 300, "area (det)")}, readout=(1500, 610))
    {'size': (1920, 1000), 'det': (1560, 190, 330, 300), 'title_det': 'area (det)',
     'readout': (1500, 610)}
    """
    layout = {"size": DECK_SIZE}
    for key, (x, width, height, *title) in panels.items():
        layout[key] = (x, PANEL_TOP, width, height)
        if title:
            layout["title_" + key] = title[0]
    return {**layout, **more}


def text_panel(scene, rect, fill):
    """A panel of readout text at ``rect``, written by ``fill(model, panel)``."""
    panel = scene.add(f"deck_text_{len(scene.panels)}", Panel(rect, frame=False))

    def items(model):
        scratch = Panel(panel.rect, frame=False)
        fill(model, scratch)
        return scratch.live

    return panel, items


def text_rows(panel, rows, y0=0.0, size=None):
    """Lines of text from the panel's top (``y0`` pixels down), 1.45 lines apart."""
    size = size or DECK.readout
    h = panel.rect[3]
    for k, (text, color, bold) in enumerate(rows):
        y = 1.0 - (y0 + k * 1.45 * size) / h
        panel.live.append(Text(0.0, y, text, color, size, va="top", bold=bold, frame=True))
    return y0 + len(rows) * 1.45 * size


class Question:
    """One step pair of a slide: ask, then reveal.

    Parameters
    ----------
    ask, answer : str or callable
        What the caption says before and after the reveal (one line each); a callable
        ``f(slide)`` writes it from what the slide shows now, so that every number in
        it is one of the slide's own (a preset's, or a pair of the lecturer's own).
    before : dict
        State changes made when the question is asked (what is hidden, a preset, t).
    reveal : dict
        State changes that answer it (PageDown): ``{"show_lerp": True}``. A value may be
        a callable ``f(model)``, read off the model once the other changes are made
        (``{"t": where the area vanishes}``).
    general : bool
        The question is about any pair the slide shows: while the slide shows the
        lecturer's own pair (:data:`CUSTOM`), asking it keeps that pair instead of
        switching to the preset in ``before``.
    """

    def __init__(self, ask, answer, before=None, reveal=None, general=False):
        self.ask, self.answer = ask, answer
        self.before, self.reveal = dict(before or {}), dict(reveal or {})
        self.general = bool(general)

    def says(self, slide, shown):
        """The caption's line for ``slide`` as it is now: the answer if ``shown``."""
        text = self.answer if shown else self.ask
        return str(text(slide) if callable(text) else text)


class Slide:
    """One scene of the deck: a scene model, its presets, its questions and its keys.

    Parameters
    ----------
    name : str
        What the caption calls it ("The shrink").
    model
        A scene model (``scene``, ``state()``, ``update(**changes)``) built on
        :func:`deck_scene`.
    questions : list of Question
        Step ``2 q`` asks question ``q``, step ``2 q + 1`` reveals it.
    presets : dict
        Name -> state changes (the number keys pick them, in this order).
    keys : set of str
        What the slide's own keys move: ``"t"`` (arrows, Space plays), ``"theta"``
        (arrows turn theta, S snaps), ``"entry"`` (arrows slide an entry by
        ``entry_step``), ``"orbit"`` (Up/Down turn the camera).
    sweep : (key, start, stop)
        What a page of this slide sweeps (:meth:`polar2d.apps.base.App.sweep_frames`).
    pair : bool
        The slide takes a 2x2 pair ``M0, M1``: the deck's own pair carries to it.
    texts : list of (Panel, callable)
        Panels of readout text that ``f(model)`` fills (a list of items) after each update.

    Attributes
    ----------
    preset, step : the preset shown and the step (0 .. ``len(steps) - 1``)
    start : dict
        The state the slide started in (R goes back to it).
    """

    def __init__(self, name, model, questions, presets, keys, sweep, pair=False, texts=(),
                 entry_step=0.001, preset=None):  # fmt: skip
        self.name, self.model = name, model
        self.scene = model.scene
        self.questions = list(questions)
        self.presets = dict(presets)
        self.keys, self.sweep, self.pair = frozenset(keys), sweep, bool(pair)
        self.texts, self.entry_step = list(texts), float(entry_step)
        x, y, w, h = CAPTION  # in pixels from the strip's top left
        self.caption = self.scene.add("deck_caption", Panel(CAPTION, (0, w), (h, 0), frame=False))
        self.number, self.count = 1, 1  # where the deck puts it (set by Slides)
        self.preset, self.step = preset or next(iter(self.presets)), 0
        self.update(preset=self.preset, step=0)
        self.start = self.state()

    @property
    def steps(self):
        """``[(question, revealed), ...]``: every question asked, then answered."""
        return [(q, shown) for q in self.questions for shown in (False, True)]

    def state(self):
        """What the slide shows: its preset, its step and its model's state."""
        return {"preset": self.preset, "step": self.step, **self.model.state()}

    def changes_of(self, preset=None, step=None):
        """The model changes that picking ``preset`` or going to ``step`` makes.

        One step forward from a question reveals it (only its ``reveal``); any other
        move to a step sets up its question again (``before``, and ``reveal`` if it
        is an answer step). A ``preset`` given wins over the step's.
        """
        changes = {}
        if step is not None:
            if not 0 <= step < len(self.steps):
                raise ValueError(f"step must be 0 to {len(self.steps) - 1}, got {step}")
            q, shown = self.steps[step]
            if shown and step == self.step + 1:
                moves = dict(q.reveal)
            else:
                moves = {**q.before, **(q.reveal if shown else {})}
            asked = moves.pop("preset", None)  # the step's preset, unless one is given
            if q.general and self.preset == CUSTOM:
                asked = None  # a question about any pair keeps the lecturer's own
            preset = asked if preset is None else preset
            changes.update(moves)
        if preset is not None:
            if preset not in self.presets:
                raise ValueError(f"preset must be one of {list(self.presets)}, got {preset!r}")
            changes = {**self.presets[preset], **changes}
        return preset, changes

    def update(self, preset=None, step=None, **changes):
        """Pick a preset, go to a step, or change the model; all or nothing.

        The changes that are callables (a reveal's ``{"t": f}``) are read off the model
        once the others are made. The caption is written from the model as it is then.
        """
        preset, moves = self.changes_of(preset, step)
        moves.update({k: v for k, v in changes.items() if v is not None})
        later = {k: moves.pop(k) for k in [k for k, v in moves.items() if callable(v)]}
        before = self.model.state(), self.step, self.preset
        self.model.update(**moves)
        try:
            if later:
                self.model.update(**{k: f(self.model) for k, f in later.items()})
            self.step = self.step if step is None else int(step)
            self.preset = self.preset if preset is None else preset
            items = self._caption(self.step)
            texts = [(panel, fill(self.model)) for panel, fill in self.texts]
        except Exception:
            self.model.update(**before[0])
            self.step, self.preset = before[1:]
            raise
        self.caption.live[:] = items
        for panel, its in texts:
            panel.live[:] = its
        return self

    def set_pair(self, M0, M1):
        """Show the lecturer's pair ``M0, M1`` (a pair slide): the preset "custom…"."""
        pair = {"M0": np.array(M0, dtype=float), "M1": np.array(M1, dtype=float)}
        presets = self.presets
        self.presets = {**presets, CUSTOM: pair}
        try:
            self.update(preset=CUSTOM)
        except Exception:
            self.presets = presets
            raise

    def says(self, step=None):
        """The caption's question or answer at ``step`` (default: the step shown), written
        from the slide as it is now."""
        q, shown = self.steps[self.step if step is None else step]
        return q.says(self, shown)

    def _caption(self, step):
        st, (_, _, w, _) = DECK, CAPTION
        q, shown = self.steps[step]
        line = ("✓ " if shown else "? ") + q.says(self, shown)
        color = ROLE["good"] if shown else ROLE["text"]
        # a long line (a pair of the lecturer's own) a little smaller, to fit the strip;
        # never below 3.5 % of the picture's height
        least = 0.035 * DECK_SIZE[1]
        size = max(min(st.readout, st.readout * _LINE_CHARS / max(len(line), 1)), least)
        where = f"{self.number} / {self.count}"
        return [
            Text(28, 14, self.name, ROLE["text"], 44, va="top", bold=True),
            Text(w - 28, 14, where, ROLE["ink"], 44, ha="right", va="top", bold=True),
            Text(w - 170, 14, f"step {step + 1}/{len(self.steps)}", ROLE["muted"], 36,
                 ha="right", va="top"),
            Text(28, 72, line, color, size, va="top", bold=shown),
        ]  # fmt: skip


@dataclass(frozen=True)
class SlideSpec:
    """A slide before it is built: its ``name`` (the scene menu lists it), whether it
    takes the deck's 2x2 ``pair``, and ``build(name)`` (``build(name, pair)`` for a pair
    slide) that makes the :class:`Slide`."""

    name: str
    build: Callable | None
    pair: bool = False


class Slides(Sequence):
    """The deck's slides in order, each built the first time it is asked for.

    ``items`` are :class:`SlideSpec` (built on demand) or :class:`Slide` (built already);
    ``pair`` is the lecturer's pair ``(M0, M1)`` that a pair slide starts on, or None.
    A slide gets its place ("k / N") when it is built. ``names`` and ``pairs`` (the
    0-based places of the pair slides) need no slide to be built.
    """

    def __init__(self, items, pair=None):
        self.pair = pair
        self._specs, self._slides = [], []
        for it in items:
            built = isinstance(it, Slide)
            self._specs.append(SlideSpec(it.name, None, it.pair) if built else it)
            self._slides.append(None)
            if built:
                self._place(len(self._slides) - 1, it)

    def __len__(self):
        return len(self._specs)

    def __getitem__(self, k):
        k = range(len(self))[k]  # a negative place counts from the end; IndexError past it
        if self._slides[k] is None:
            spec = self._specs[k]
            args = (spec.name, self.pair) if spec.pair else (spec.name,)
            self._place(k, spec.build(*args))
        return self._slides[k]

    def _place(self, k, slide):
        slide.number, slide.count = k + 1, len(self._specs)
        slide.update()  # the caption says where it is now
        slide.start = slide.state()
        self._slides[k] = slide

    @property
    def names(self):
        return [spec.name for spec in self._specs]

    @property
    def pairs(self):
        return [k for k, spec in enumerate(self._specs) if spec.pair]

    def built(self, k):
        """Whether slide ``k`` (0-based) is built yet."""
        return self._slides[k] is not None


class DeckModel:
    """The deck's model: the slides, the one shown, and a black screen.

    ``scene`` is the picture to paint now: the slide's, or the black one while
    ``blank``. The state is ``{"scene": index, "blank": ..., **slide.state()}``.
    ``slides`` are :class:`Slides` (or a list of slides and specs, made into one): only
    the slide shown is built at first.
    """

    def __init__(self, slides):
        self.slides = slides if isinstance(slides, Slides) else Slides(slides)
        self.index, self.blank = 0, False
        self.black = Scene(*DECK_SIZE, DECK, background="black")

    @property
    def slide(self):
        return self.slides[self.index]

    @property
    def scene(self):
        return self.black if self.blank else self.slide.scene

    def state(self):
        """The slide shown, whether the screen is blank, and that slide's state."""
        return {"scene": self.index, "blank": self.blank, **self.slide.state()}

    def update(self, scene=None, blank=None, pair=None, **changes):
        """Show slide ``scene``, blank the screen, carry a pair ``(M0, M1)`` to every pair
        slide, and change the slide shown (``changes``); all or nothing."""
        changes = {k: v for k, v in changes.items() if v is not None}
        index = self.index if scene is None else int(scene)
        if not 0 <= index < len(self.slides):
            raise ValueError(f"scene must be 0 to {len(self.slides) - 1}, got {scene}")
        undo = []
        try:
            if pair is not None:
                for s in (self.slides[k] for k in self.slides.pairs):
                    undo.append((s, s.state(), s.presets))
                    s.set_pair(*pair)
            if changes:
                self.slides[index].update(**changes)
        except Exception:
            for s, state, presets in reversed(undo):
                s.presets = presets
                s.update(**state)
            raise
        self.index = index
        if blank is not None:
            self.blank = bool(blank)
        return self

    def next_step(self, direction):
        """``(scene, step)`` one step on (+1) or back (-1), or None at either end.

        Within a slide the step moves; past its last (first) step, the next (previous)
        slide, at the step it was left on.
        """
        s = self.slide
        step = s.step + direction
        if 0 <= step < len(s.steps):
            return self.index, step
        index = self.index + direction
        if 0 <= index < len(self.slides):
            return index, None
        return None
