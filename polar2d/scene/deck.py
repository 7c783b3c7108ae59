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
slide's state. Every update computes the next frame of each slide it changes before it
shows any (:meth:`Slide.prepare`, :meth:`DeckModel.prepare`), so an update that fails
changes nothing, and going back is showing an earlier frame (``commit``). The nine
slides of the lecture are in :mod:`polar2d.scene.slides`. The deck holds them as
:class:`Slides`: each is built the first time it is shown (or painted ahead), so the
first one paints without waiting for the other eight; the scene menu needs only their
names (:class:`SlideSpec`).
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, TypeVar, Union, overload

import numpy as np
import numpy.typing as npt

from ..style import DECK, ROLE
from .core import Item, Panel, PanelView, Rect, Scene, Text
from .model import Model
from .shown import Declared, Shown

_DeckModelT = TypeVar("_DeckModelT", bound="DeckModel")
_SlideT = TypeVar("_SlideT", bound="Slide")

__all__ = ["DECK_SIZE", "CAPTION", "PANEL_TOP", "CUSTOM", "Question", "Slide", "DeckModel"]
__all__ += ["SlideFrame", "DeckFrame", "SlideSpec", "Slides"]
__all__ += ["deck_scene", "deck_rect", "text_panel", "text_rows"]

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


def deck_scene() -> Scene:
    """An empty slide picture: 1920 x 1000, the deck's style."""
    return Scene(*DECK_SIZE, DECK)


def deck_rect(x: float, width: float, height: float) -> Rect:
    """The rectangle of a slide's panel at ``x``, its top at :data:`PANEL_TOP` (the
    panels of a slide's layout, which is the scene's own layout record at
    :data:`DECK_SIZE`).

    >>> deck_rect(1560, 330, 300)
    (1560, 190, 330, 300)
    """
    return (x, PANEL_TOP, width, height)


#: a slide's text panel: the panel, and what fills it from the slide's model
TextPanel = tuple[Panel, Callable[[Any], list[Item]]]


def text_panel(scene: Scene, rect: Rect, fill: Callable[[Any, Panel], object]) -> TextPanel:
    """A panel of readout text at ``rect``, written by ``fill(model, panel)``."""
    panel = scene.add(f"deck_text_{len(scene.panels)}", Panel(rect, frame=False))

    def items(model: Any) -> list[Item]:
        scratch = Panel(panel.rect, frame=False)
        fill(model, scratch)
        return scratch.live

    return panel, items


def text_rows(
    panel: Panel,
    rows: Sequence[tuple[str, str, bool]],
    y0: float = 0.0,
    size: float | None = None,
) -> float:
    """Lines of text from the panel's top (``y0`` pixels down), 1.45 lines apart."""
    size = size or DECK.readout
    h = panel.rect[3]
    for k, (text, color, bold) in enumerate(rows):
        y = 1.0 - (y0 + k * 1.45 * size) / h
        panel.live.append(Text(0.0, y, text, color, size, va="top", bold=bold, frame=True))
    return y0 + len(rows) * 1.45 * size


#: what a caption says: a line, or ``f(slide)`` that writes it from what the slide shows
Says = Union[str, Callable[["Slide"], str]]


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

    def __init__(
        self,
        ask: Says,
        answer: Says,
        before: Mapping[str, Any] | None = None,
        reveal: Mapping[str, Any] | None = None,
        general: bool = False,
    ) -> None:
        self.ask, self.answer = ask, answer
        self.before, self.reveal = dict(before or {}), dict(reveal or {})
        self.general = bool(general)

    def says(self, slide: Slide, shown: bool) -> str:
        """The caption's line for ``slide`` as it is now: the answer if ``shown``."""
        text = self.answer if shown else self.ask
        return str(text(slide) if callable(text) else text)


@dataclass(frozen=True, slots=True, eq=False)
class SlideFrame:
    """A slide at one moment: its model's frame, preset, step and presets, its caption
    and its text panels."""

    model: Any
    preset: str
    step: int
    presets: MappingProxyType[str, Mapping[str, Any]]
    caption: PanelView
    texts: tuple[PanelView, ...]


class Slide(Model[SlideFrame]):
    scene: Scene

    """One scene of the deck: a scene model, its presets, its questions and its keys.

    Parameters
    ----------
    name : str
        What the caption calls it ("The shrink").
    model
        A scene model (``scene``, ``state()``, ``prepare``, ``commit``, ``at``; see
        :class:`polar2d.scene.model.Model`) built on :func:`deck_scene`.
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
        Panels of readout text that ``f(model)`` fills (a list of items) after each update;
        ``model`` is the slide's model as the new frame shows it (``model.at(frame)``).

    Attributes
    ----------
    preset, step, presets : the preset shown, the step (0 .. ``len(steps) - 1``) and the
        presets the number keys pick (with "custom…" once a pair of your own is shown)
    start : dict
        The state the slide started in (R goes back to it).
    """

    def __init__(
        self,
        name: str,
        model: Any,  # a scene model: its frames and numbers are the captions' to read
        questions: Iterable[Question],
        presets: Mapping[str, Mapping[str, Any]],
        keys: Iterable[str],
        sweep: tuple[str, float, float],
        pair: bool = False,
        texts: Iterable[TextPanel] = (),
        entry_step: float = 0.001,
        preset: str | None = None,
    ) -> None:
        self.name, self.model = name, model
        self.scene = model.scene
        self.questions = list(questions)
        self.keys, self.sweep, self.pair = frozenset(keys), sweep, bool(pair)
        self.texts, self.entry_step = list(texts), float(entry_step)
        x, y, w, h = CAPTION  # in pixels from the strip's top left
        self.caption = self.scene.add("deck_caption", Panel(CAPTION, (0, w), (h, 0), frame=False))
        self.number, self.count = 1, 1  # where the deck puts it (set by Slides)
        presets = MappingProxyType(dict(presets))
        first = preset or next(iter(presets))
        self.commit(self._prepare(None, first, 0, presets, {}))
        self.start = self.state()

    @property
    def steps(self) -> list[tuple[Question, bool]]:
        """``[(question, revealed), ...]``: every question asked, then answered."""
        return [(q, shown) for q in self.questions for shown in (False, True)]

    def state(self) -> dict[str, Any]:
        """What the slide shows: its preset, its step and its model's state."""
        return {"preset": self.preset, "step": self.step, **self.model.state()}

    def changes_of(
        self,
        preset: str | None = None,
        step: int | None = None,
        presets: Mapping[str, Mapping[str, Any]] | None = None,
        at: int | None = None,
        now: str | None = None,
    ) -> tuple[str | None, dict[str, Any]]:
        """The model changes that picking ``preset`` or going to ``step`` makes.

        One step forward from a question reveals it (only its ``reveal``); any other
        move to a step sets up its question again (``before``, and ``reveal`` if it
        is an answer step). A ``preset`` given wins over the step's; a question about
        any pair (``general``) keeps the lecturer's own. ``presets``, ``at`` (the step
        now) and ``now`` (the preset now) are the slide's own unless given.
        """
        presets = self.presets if presets is None else presets
        at = self.step if at is None else at
        now = self.preset if now is None else now
        changes: dict[str, Any] = {}
        if step is not None:
            if not 0 <= step < len(self.steps):
                raise ValueError(f"step must be 0 to {len(self.steps) - 1}, got {step}")
            q, shown = self.steps[step]
            if shown and step == at + 1:
                moves = dict(q.reveal)
            else:
                moves = {**q.before, **(q.reveal if shown else {})}
            asked = moves.pop("preset", None)  # the step's preset, unless one is given
            if q.general and now == CUSTOM:
                asked = None  # a question about any pair keeps the lecturer's own
            preset = asked if preset is None else preset
            changes.update(moves)
        if preset is not None:
            if preset not in presets:
                raise ValueError(f"preset must be one of {list(presets)}, got {preset!r}")
            changes = {**presets[preset], **changes}
        return preset, changes

    @property
    def frame(self) -> SlideFrame:
        """What the slide shows now, as a :class:`SlideFrame`."""
        return SlideFrame(self.model.frame, self.preset, self.step, self.presets,
                          self._views[0], self._views[1])  # fmt: skip

    def prepare(
        self,
        base: SlideFrame | None = None,
        preset: str | None = None,
        step: int | None = None,
        presets: Mapping[str, Mapping[str, Any]] | None = None,
        **changes: Any,
    ) -> SlideFrame:
        """Pick a preset, go to a step, or change the model: the next frame, computed
        without changing anything (from ``base`` instead of the frame shown, if given)."""
        base = self.frame if base is None else base
        return self._prepare(base, preset, step, base.presets if presets is None else presets,
                             changes)  # fmt: skip

    def _prepare(
        self,
        base: SlideFrame | None,
        preset: str | None,
        step: int | None,
        presets: Mapping[str, Mapping[str, Any]],
        changes: Mapping[str, Any],
    ) -> SlideFrame:
        """The next frame (see :meth:`update`). The changes that are callables (a
        reveal's ``{"t": f}``) are read off the model once the others are made; the
        caption and the text panels are written from the model as the new frame shows
        it."""
        at, now = (0, "") if base is None else (base.step, base.preset)
        preset, moves = self.changes_of(preset, step, presets, at, now)
        moves.update({k: v for k, v in changes.items() if v is not None})
        later = {k: moves.pop(k) for k in [k for k, v in moves.items() if callable(v)]}
        model = self.model.prepare(None if base is None else base.model, **moves)
        if later:
            shown = self.model.at(model)
            model = self.model.prepare(model, **{k: f(shown) for k, f in later.items()})
        new_step = at if step is None else int(step)
        if preset is None:
            assert base is not None  # the first frame is made with a preset
            new_preset = base.preset
        else:
            new_preset = preset
        if not isinstance(presets, MappingProxyType):
            presets = MappingProxyType(dict(presets))
        # the slide as the new frame shows it: what the caption and the texts are about
        caption_now = self.caption.view()  # (the caption shown now: it is written next)
        ahead = self.at(SlideFrame(model, new_preset, new_step, presets, caption_now, ()))
        caption = self.caption.draft()
        caption.live[:] = ahead._caption(new_step)
        texts = []
        for panel, fill in self.texts:
            draft = panel.draft()
            draft.live[:] = fill(ahead.model)
            texts.append(draft.view())
        return SlideFrame(model, new_preset, new_step, presets, caption.view(), tuple(texts))

    def at(self: _SlideT, frame: SlideFrame) -> _SlideT:
        """The slide as it would be with ``frame`` shown (its model at the frame's
        model), to write captions and texts from; nothing of the slide changes."""
        other = copy.copy(self)
        other.model = self.model.at(frame.model)
        other.preset, other.step, other.presets = frame.preset, frame.step, frame.presets
        return other

    def commit(self, frame: SlideFrame) -> None:
        """Show ``frame``: assignments only."""
        self.model.commit(frame.model)
        self.preset, self.step, self.presets = frame.preset, frame.step, frame.presets
        self.caption.show(frame.caption)
        for (panel, _), view in zip(self.texts, frame.texts, strict=True):
            panel.show(view)
        self._views = (frame.caption, frame.texts)

    def shows(self, frame: SlideFrame) -> bool:
        """Whether the slide shows ``frame`` now (no assignment would change it)."""
        return (
            self.model.frame is frame.model
            and (self.preset, self.step) == (frame.preset, frame.step)
            and self.presets is frame.presets
            and self._views == (frame.caption, frame.texts)
        )

    def update(
        self: _SlideT, preset: str | None = None, step: int | None = None, **changes: Any
    ) -> _SlideT:
        """Pick a preset, go to a step, or change the model; all or nothing.

        The changes that are callables (a reveal's ``{"t": f}``) are read off the model
        once the others are made. The caption is written from the model as it is then.
        """
        return super().update(preset=preset, step=step, **changes)

    def prepare_pair(
        self, M0: npt.ArrayLike, M1: npt.ArrayLike, base: SlideFrame | None = None
    ) -> SlideFrame:
        """The frame that shows the lecturer's pair ``M0, M1`` (a pair slide): the
        preset "custom…"."""
        base = self.frame if base is None else base
        pair = {"M0": np.array(M0, dtype=float), "M1": np.array(M1, dtype=float)}
        return self.prepare(base, preset=CUSTOM, presets={**base.presets, CUSTOM: pair})

    def set_pair(self: _SlideT, M0: npt.ArrayLike, M1: npt.ArrayLike) -> _SlideT:
        """Show the lecturer's pair ``M0, M1`` (a pair slide): the preset "custom…"."""
        self.commit(self.prepare_pair(M0, M1))
        return self

    def shown(self) -> list[Declared]:
        """What the slide shows (:mod:`polar2d.scene.shown`): "k / N" in the caption, and
        what its model's picture shows."""
        where = Shown(self.caption, "NUM / NUM", [self.number, self.count])
        return [where, *self.model.shown()]

    def says(self, step: int | None = None) -> str:
        """The caption's question or answer at ``step`` (default: the step shown), written
        from the slide as it is now."""
        q, shown = self.steps[self.step if step is None else step]
        return q.says(self, shown)

    def _caption(self, step: int) -> list[Item]:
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
    build: Callable[..., Slide] | None
    pair: bool = False


class Slides(Sequence[Slide]):
    """The deck's slides in order, each built the first time it is asked for.

    ``items`` are :class:`SlideSpec` (built on demand) or :class:`Slide` (built already);
    ``pair`` is the lecturer's pair ``(M0, M1)`` that a pair slide starts on, or None.
    A slide gets its place ("k / N") when it is built. ``names`` and ``pairs`` (the
    0-based places of the pair slides) need no slide to be built. :meth:`frames` are
    the frames the slides show, None for one not built yet (:meth:`first` is the frame
    it shows once built).
    """

    def __init__(
        self, items: Iterable[SlideSpec | Slide], pair: tuple[Any, Any] | None = None
    ) -> None:
        self.pair = pair
        self._specs: list[SlideSpec] = []
        self._slides: list[Slide | None] = []
        self._first: list[SlideFrame | None] = []
        for it in items:
            self._specs.append(SlideSpec(it.name, None, it.pair) if isinstance(it, Slide) else it)
            self._slides.append(None)
            self._first.append(None)
            if isinstance(it, Slide):
                self._place(len(self._slides) - 1, it)

    def __len__(self) -> int:
        return len(self._specs)

    @overload
    def __getitem__(self, k: int) -> Slide: ...

    @overload
    def __getitem__(self, k: slice) -> Sequence[Slide]: ...

    def __getitem__(self, k: int | slice) -> Slide | Sequence[Slide]:
        if isinstance(k, slice):
            return [self[i] for i in range(len(self))[k]]
        k = range(len(self))[k]  # a negative place counts from the end; IndexError past it
        slide = self._slides[k]
        if slide is None:
            spec = self._specs[k]
            if spec.build is None:  # pragma: no cover - a spec without a build is built
                raise RuntimeError(f"slide {spec.name!r} has nothing to build it")
            args = (spec.name, self.pair) if spec.pair else (spec.name,)
            slide = spec.build(*args)
            self._place(k, slide)
        return slide

    def _place(self, k: int, slide: Slide) -> None:
        slide.number, slide.count = k + 1, len(self._specs)
        slide.update()  # the caption says where it is now
        slide.start = slide.state()
        self._first[k] = slide.frame
        self._slides[k] = slide

    @property
    def names(self) -> list[str]:
        return [spec.name for spec in self._specs]

    @property
    def pairs(self) -> list[int]:
        return [k for k, spec in enumerate(self._specs) if spec.pair]

    def built(self, k: int) -> bool:
        """Whether slide ``k`` (0-based) is built yet."""
        return self._slides[k] is not None

    def frames(self) -> tuple[SlideFrame | None, ...]:
        """The frame each slide shows now; None for a slide not built yet."""
        return tuple(None if s is None else s.frame for s in self._slides)

    def first(self, k: int) -> SlideFrame:
        """The frame slide ``k`` showed when it was built (built now if it was not)."""
        self[k]
        first = self._first[k]
        assert first is not None  # built: _place kept it
        return first


@dataclass(frozen=True, slots=True, eq=False)
class DeckFrame:
    """The deck at one moment: the slide shown, the blank screen, every slide's frame
    (None for a slide not built then: it shows the frame it was built with)."""

    index: int
    blank: bool
    slides: tuple[SlideFrame | None, ...]


class DeckModel(Model[DeckFrame]):
    """The deck's model: the slides, the one shown, and a black screen.

    ``scene`` is the picture to paint now: the slide's, or the black one while
    ``blank``. The state is ``{"scene": index, "blank": ..., **slide.state()}``.
    ``slides`` are :class:`Slides` (or a list of slides and specs, made into one): only
    the slide shown is built at first.
    """

    def __init__(self, slides: Slides | Iterable[SlideSpec | Slide]) -> None:
        self.slides = slides if isinstance(slides, Slides) else Slides(slides)
        self.black = Scene(*DECK_SIZE, DECK, background="black")
        self.index, self.blank = 0, False

    @property
    def frame(self) -> DeckFrame:
        """What the deck shows now, as a :class:`DeckFrame` (it builds no slide)."""
        return DeckFrame(self.index, self.blank, self.slides.frames())

    @property
    def slide(self) -> Slide:
        return self.slides[self.index]

    @property
    def scene(self) -> Scene:
        return self.black if self.blank else self.slide.scene

    def state(self) -> dict[str, Any]:
        """The slide shown, whether the screen is blank, and that slide's state."""
        return {"scene": self.index, "blank": self.blank, **self.slide.state()}

    def prepare(
        self,
        base: DeckFrame | None = None,
        scene: int | None = None,
        blank: bool | None = None,
        pair: tuple[Any, Any] | None = None,
        **changes: Any,
    ) -> DeckFrame:
        """Show slide ``scene``, blank the screen, carry a pair ``(M0, M1)`` to every pair
        slide, and change the slide shown (``changes``): the next frame, all of it
        computed before anything changes."""
        base = self.frame if base is None else base
        changes = {k: v for k, v in changes.items() if v is not None}
        index = base.index if scene is None else int(scene)
        if not 0 <= index < len(self.slides):
            raise ValueError(f"scene must be 0 to {len(self.slides) - 1}, got {scene}")
        frames = list(base.slides)
        touched = [*(self.slides.pairs if pair is not None else ()), *([index] if changes else ())]
        for k in touched:  # None: not built then; built now, as it would be when shown
            if frames[k] is None:
                frames[k] = self.slides.first(k)
        if pair is not None:
            for k in self.slides.pairs:
                frames[k] = self.slides[k].prepare_pair(*pair, base=frames[k])
        if changes:
            frames[index] = self.slides[index].prepare(frames[index], **changes)
        return DeckFrame(index, base.blank if blank is None else bool(blank), tuple(frames))

    def commit(self, frame: DeckFrame) -> None:
        """Show ``frame``: assignments only (each built slide whose frame changed; a
        slide the frame has none for shows the frame it was built with)."""
        for k, f in enumerate(frame.slides):
            if not self.slides.built(k):
                continue
            f = self.slides.first(k) if f is None else f
            s = self.slides[k]
            if not s.shows(f):
                s.commit(f)
        self.index, self.blank = frame.index, frame.blank

    def update(
        self: _DeckModelT,
        scene: int | None = None,
        blank: bool | None = None,
        pair: tuple[Any, Any] | None = None,
        **changes: Any,
    ) -> _DeckModelT:
        """Show slide ``scene``, blank the screen, carry a pair ``(M0, M1)`` to every pair
        slide, and change the slide shown (``changes``); all or nothing."""
        return super().update(scene=scene, blank=blank, pair=pair, **changes)

    def shown(self) -> list[Declared]:
        """What the screen shows: the slide's (:meth:`Slide.shown`), or nothing when blank."""
        return [] if self.blank else self.slide.shown()

    def next_step(self, direction: int) -> tuple[int, int | None] | None:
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
