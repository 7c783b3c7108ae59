"""Colours both painters paint: text that reads, lines that keep their hue, a dark canvas.

Every text colour of every scene item -- each app as built and along its sweep, every
step of every deck scene, the lessons' still pictures -- and the frame's own text
(ticks, labels, titles) reaches WCAG's 4.5:1 against the background, in the light
and in the dark palette. Lines and fills keep the Okabe-Ito hues on white and show
(3:1) on the dark background. The live canvas paints in the palette of the page's
theme, the two painters agree in it, and the picture of the display bundle stays light.
"""

import colorsys
import functools
import io

import numpy as np
import pytest
import traitlets
from PIL import Image

from polar2d import figures
from polar2d.apps import APPS
from polar2d.paint import canvas as canvas_paint
from polar2d.paint import mpl
from polar2d.paint.palette import axes_colours, themed
from polar2d.scene.primitives import primitives
from polar2d.style import COLORS, DARK, LIGHT, ROLE, TEXT_CONTRAST, contrast, rgb

from .painters import assert_same_primitives

PALETTES = {"light": LIGHT, "dark": DARK}


def _app_scenes(name):
    """``[(what, scene)]``: the app as built, and at three places along its sweep."""
    app = APPS[name].factory_function()()
    out = [(f"{name} as built", app.model.scene)]
    plan = app.sweep_frames(5)
    for label, changes in plan[1:4]:
        app.model.update(**changes)
        out.append((f"{name} at {label}", _frozen(app.model.scene)))
    return out


def _frozen(scene):
    """What ``scene`` paints now, kept: its primitives of both layers."""
    return {"static": primitives(scene, "static"), "live": primitives(scene, "live")}


@functools.cache
def every_picture():
    """``[(what, scene or frozen layers)]`` of every picture the package paints."""
    out = []
    for name in APPS:
        if name == "deck":
            continue
        out += _app_scenes(name)
    deck = APPS["deck"].factory_function()()
    for k, slide in enumerate(deck.model.slides):
        for step in range(len(slide.steps)):
            slide.update(step=step)
            out.append((f"deck scene {k + 1} step {step + 1}", _frozen(slide.scene)))
    for pic in (
        figures.chord_and_arc(np.radians(120)),
        figures.stretch_ellipse([[2.0, 1.0], [1.0, -0.5]]),
    ):
        out.append((type(pic.view).__name__, pic.scene))
    return out


def text_colours():
    """``{colour: [where, ...]}`` of every text primitive of every picture."""
    seen = {}
    for what, scene in every_picture():
        layers = scene if isinstance(scene, dict) else _frozen(scene)
        for prims in layers.values():
            for p in prims:
                if p.kind == "text":
                    seen.setdefault(p.color, []).append(f"{what}: {p.lines[0]!r}")
    return seen


def line_colours():
    seen = set()
    for _, scene in every_picture():
        layers = scene if isinstance(scene, dict) else _frozen(scene)
        for prims in layers.values():
            for p in prims:
                if p.kind == "path":
                    seen.add(p.color)
                elif p.kind in ("poly", "dots"):
                    seen |= {c for c in (p.face, p.edge) if c is not None}
    return seen


def test_scenes_write_text_in_hues_that_are_too_light_on_white():
    """What the palette is for: the hues as the scenes name them do not read as text
    (orange 2.25:1, vermillion 3.87:1 on white)."""
    low = {c for c in text_colours() if contrast(c, "white") < TEXT_CONTRAST}
    assert {COLORS["orange"], COLORS["vermillion"], COLORS["green"]} <= {
        "#" + "".join(f"{v:02X}" for v in rgb(c)) for c in low
    }
    assert round(contrast(COLORS["orange"], "white"), 2) == 2.25
    assert round(contrast(COLORS["vermillion"], "white"), 2) == 3.87


@pytest.mark.parametrize("palette", PALETTES)
def test_every_text_colour_reaches_4_5_to_1_in_both_palettes(palette):
    pal = PALETTES[palette]
    colours = text_colours()
    assert len(colours) >= 8  # the scenes write in many colours
    low = {
        c: (round(contrast(pal.text(c), pal.background), 2), where[0])
        for c, where in colours.items()
        if contrast(pal.text(c), pal.background) < TEXT_CONTRAST
    }
    assert not low, f"text under {TEXT_CONTRAST}:1 on {pal.background}: {low}"
    frame = axes_colours(pal)["text"]  # tick labels, axis labels, titles
    assert contrast(frame, pal.background) >= TEXT_CONTRAST


@pytest.mark.parametrize("palette", PALETTES)
def test_the_painted_text_is_the_palettes(palette):
    """What a painter is given (``themed``) holds the palette's text colours."""
    pal = PALETTES[palette]
    scene = APPS["knob"].factory_function()().model.scene
    texts = [p for p in themed(scene, "live", pal) if p.kind == "text"]
    assert texts and all(contrast(p.color, pal.background) >= TEXT_CONTRAST for p in texts)


def _hue(c):
    r, g, b = (v / 255 for v in rgb(c))
    return colorsys.rgb_to_hsv(r, g, b)


def test_text_keeps_its_hue_and_lines_keep_the_colour_blind_safe_colours():
    for name, c in COLORS.items():
        if name in ("black", "grey"):
            continue
        for pal in PALETTES.values():
            h0, h1 = _hue(c)[0], _hue(pal.text(c))[0]  # shaded darker or lighter, one hue
            assert abs(h1 - h0) < 0.02, (name, pal, pal.text(c))
    for c in line_colours():  # on white, every line and fill is as the scene names it
        assert LIGHT.line(c).upper() == "#" + "".join(f"{v:02X}" for v in rgb(c)) or c in (
            "black",
            "white",
        )


def test_lines_show_on_the_dark_background():
    for c in line_colours():
        if c in ("white", ROLE["grid"]):  # a hollow marker's inside, the grid: quiet
            continue
        shown = DARK.line(c)
        assert contrast(shown, DARK.background) >= 3.0, (c, shown)
    assert DARK.line("white") == DARK.background  # a hollow marker stays hollow


def _pixel(png, xy):
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))[xy[1], xy[0]]


def test_the_dark_picture_is_dark_and_the_bundle_stays_light():
    app = APPS["interp"].factory_function()()
    scene = app.model.scene
    dark = mpl.background_png(scene, palette=DARK)
    assert tuple(_pixel(dark, (2, 2))) == rgb(DARK.background)
    assert tuple(_pixel(app.png(), (2, 2))) == (255, 255, 255)
    assert mpl.static_digest(scene, DARK) != mpl.static_digest(scene, LIGHT)


def test_both_painters_paint_the_dark_palette_alike(monkeypatch):
    """The file and the live canvas get the same primitives in the dark palette."""
    scene = APPS["knob"].factory_function()().model.scene
    seen = {"mpl": [], "canvas": []}
    real_mpl, real_canvas = mpl._paint, canvas_paint.paint_primitives
    monkeypatch.setattr(mpl, "_BACKGROUNDS", {})
    monkeypatch.setattr(
        mpl, "_paint", lambda ov, p, k: (seen["mpl"].append(p), real_mpl(ov, p, k))
    )
    monkeypatch.setattr(
        canvas_paint,
        "paint_primitives",
        lambda c, p: (seen["canvas"].append(p), real_canvas(c, p)),
    )
    mpl.figure(scene, live=True, palette=DARK)
    live = canvas_paint.LiveCanvas(scene)
    live.set_palette("dark")
    file_static, file_live, background = seen["mpl"]
    (canvas_live,) = seen["canvas"]
    assert_same_primitives(file_live, canvas_live)
    assert_same_primitives(background, file_static)
    assert_same_primitives(canvas_live, themed(scene, "live", DARK))
    assert [p.color for p in canvas_live if p.kind == "text"] != [
        p.color for p in themed(scene, "live") if p.kind == "text"
    ]


def test_the_live_canvas_follows_the_pages_theme():
    app = APPS["knob"].factory_function()()
    live = app.live
    assert live.palette is LIGHT and live.theme in app.children
    before = dict(live.paints)
    live.theme.theme = "dark"  # what the page's ThemeWatch says on Lab's dark theme
    assert live.palette is DARK
    assert live.paints["static"] == before["static"] + 1
    assert live.paints["live"] == before["live"] + 1
    png = next(reversed(live._images.values())).value
    assert tuple(_pixel(png, (2, 2))) == rgb(DARK.background)
    live.theme.theme = "light"
    assert live.palette is LIGHT
    with pytest.raises(traitlets.TraitError, match="theme must be one of"):
        live.theme.theme = "sepia"
    assert live.palette is LIGHT
