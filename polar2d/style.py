"""One style for every picture: colours, line widths and text sizes (no drawing here).

Sizes are in pixels of the picture as it is painted (the live canvas and the
matplotlib files paint at the same size, so one number means the same thing in
both). A picture is painted at a fixed, high resolution and scaled down by the
browser, so it stays crisp on a HiDPI screen and fills a projector.

Colours are Okabe & Ito's colour-blind-safe palette, one meaning per colour. A
:class:`Palette` says how a picture shows them on its background: lines and fills keep
the hue, text is shaded (darker on white, lighter on a dark theme) until it reaches
WCAG's 4.5:1 against the background (:data:`LIGHT`, :data:`DARK`). Both painters read
one palette (:mod:`polar2d.paint.palette`), so a file and the live view agree.
"""

from functools import lru_cache

__all__ = ["COLORS", "ROLE", "FONT_FAMILY", "Style", "NOTEBOOK", "SLIDE", "DECK"]
__all__ += ["Palette", "LIGHT", "DARK", "PALETTES", "contrast", "luminance", "TEXT_CONTRAST"]

COLORS = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
    "grey": "#8C8C8C",
}

#: what each colour means, the same in every picture
ROLE = {
    "M": COLORS["blue"],  # the shape under M
    "rot": COLORS["orange"],  # the shape under R(theta), the current knob angle
    "star": COLORS["green"],  # the atan2 solution theta*
    "lerp": COLORS["vermillion"],  # naive entrywise interpolation
    "polar": COLORS["blue"],  # polar interpolation
    "dual": COLORS["green"],  # the dual complex (dual quaternion) blend of skinning
    "ref": COLORS["grey"],  # reference outlines: the untransformed shape, start and end
    "stretch": COLORS["purple"],  # S and its principal axes
    "text": COLORS["black"],
    "grid": "#D9D9D9",
    "highlight0": "#F5D58C",  # (R^T M)[0, 1] in readouts (orange, light)
    "highlight1": "#A9D4F0",  # (R^T M)[1, 0] in readouts (sky, light)
    "good": COLORS["green"],
    "bad": COLORS["vermillion"],
    "message": "#A34100",  # dark vermillion: messages readable on white
    "message_dark": "#FF9F66",  # light vermillion: messages on a dark theme
    "muted": "#777777",  # fixed entries (the 0 0 1 row), hints
    "ink": "#444444",  # matrix brackets, legends
    "tint_bad": "#F6C7A8",  # a readout entry that should be 0 and is not
    "tint_good": "#C8ECD9",  # ... and is
    "focus": COLORS["sky"],
}

#: matplotlib's own font, and the same family in the browser
FONT_FAMILY = "DejaVu Sans, Verdana, Arial, sans-serif"


class Style:
    """Sizes for one kind of picture, in picture pixels.

    Parameters
    ----------
    tick : float
        Tick labels, the smallest text.
    label, title, readout : float
        Axis labels, panel titles and live readouts (larger than ticks).
    lw, lw_ref : float
        Line widths of what moves and of reference outlines.
    dot : float
        Radius of markers.
    """

    def __init__(self, tick, label, title, readout, lw, lw_ref, dot):
        self.tick = float(tick)
        self.label = float(label)
        self.title = float(title)
        self.readout = float(readout)
        self.lw = float(lw)
        self.lw_ref = float(lw_ref)
        self.dot = float(dot)

    def __repr__(self):
        return (
            f"Style(tick={self.tick}, label={self.label}, title={self.title}, "
            f"readout={self.readout}, lw={self.lw}, lw_ref={self.lw_ref}, dot={self.dot})"
        )


#: lesson explorers: painted 1800 px wide, shown at the notebook's width
NOTEBOOK = Style(tick=24, label=26, title=27, readout=26, lw=5, lw_ref=3.5, dot=10)
#: the lecture slide: painted 2560 px wide, shown at the window's size
SLIDE = Style(tick=30, label=32, title=36, readout=36, lw=7, lw_ref=4.5, dot=14)
#: the deck's scenes: 1920 x 1000 pictures for the back of a hall, every text at least
#: 3.5 % of the height (35 px), tick labels included
DECK = Style(tick=36, label=38, title=42, readout=40, lw=6, lw_ref=4, dot=13)


# -- contrast and the palettes of a picture ---------------------------------------------

#: WCAG 2's minimum contrast of normal-size text against its background
TEXT_CONTRAST = 4.5
#: ... and of lines and shapes a reader must see (non-text contrast)
LINE_CONTRAST = 3.0

_NAMED = {"black": "#000000", "white": "#FFFFFF"}


def rgb(c: str) -> tuple[int, int, int]:
    """``"#rrggbb"``, ``"#rgb"``, ``"black"`` or ``"white"`` as three values 0..255."""
    h = _NAMED.get(c, c).lstrip("#")
    if len(h) == 3:
        h = "".join(ch * 2 for ch in h)
    if len(h) != 6:
        raise ValueError(f"a colour must be '#rrggbb', '#rgb', 'black' or 'white', got {c!r}")
    return int(h[0:2], 16), int(h[2:4], 16), int(h[4:6], 16)


def luminance(c: str) -> float:
    """WCAG 2's relative luminance of a colour, 0 (black) to 1 (white).

    >>> luminance("white"), luminance("#000")
    (1.0, 0.0)
    """
    lin = [v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4
           for v in (x / 255.0 for x in rgb(c))]  # fmt: skip
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def contrast(a: str, b: str) -> float:
    """WCAG 2's contrast ratio of two colours, 1 to 21.

    >>> round(contrast("black", "white"), 1), round(contrast(COLORS["orange"], "white"), 2)
    (21.0, 2.25)
    """
    la, lb = sorted((luminance(a), luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


def _hex(values) -> str:
    return "#" + "".join(f"{round(min(max(v, 0.0), 255.0)):02X}" for v in values)


@lru_cache(maxsize=512)
def shade(c: str, background: str, ratio: float) -> str:
    """``c`` mixed with black (on a light background) or white (on a dark one), as
    little as it takes to reach ``ratio`` against ``background``; ``c`` itself (as
    ``#RRGGBB``) when it already does. The hue stays.

    >>> shade("#E69F00", "white", 4.5)  # orange text on white: a dark ochre
    '#9E6D00'
    >>> round(contrast(shade("#0072B2", "#111111", 4.5), "#111111"), 2) >= 4.5
    True
    """
    c0 = rgb(c)
    if contrast(c, background) >= ratio:
        return _hex(c0)
    toward = 0.0 if luminance(background) > 0.18 else 255.0
    lo, hi = 0.0, 1.0  # how far towards black or white
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if contrast(_hex([v + mid * (toward - v) for v in c0]), background) >= ratio:
            hi = mid
        else:
            lo = mid
    return _hex([v + hi * (toward - v) for v in c0])


class Palette:
    """How a picture shows its colours on one background.

    Scene items name their colours from :data:`ROLE` (written for white paper); a
    palette maps each for the painters. The greys of the frame (text, grid, ink) are
    mapped by ``neutrals``; every other colour keeps its hue: a line or a fill is
    shaded (with ``line_contrast``) only as far as it must be to show on the
    background, text until it reaches :data:`TEXT_CONTRAST`.

    Parameters
    ----------
    name : str
        ``"light"`` or ``"dark"``.
    background : str
        What the scene's white background is painted as.
    neutrals : dict
        Colour -> colour for the greys, ``"black"`` and ``"white"``.
    line_contrast : float or None
        The least contrast of a line against the background (None: lines as given).
    """

    def __init__(
        self, name: str, background: str, neutrals: dict, line_contrast: float | None = None
    ):
        self.name, self.background = str(name), background
        self.neutrals = {_hex(rgb(k)): v for k, v in neutrals.items()}
        self.line_contrast = line_contrast
        # colour -> colour, as painted (a paint asks often)
        self._lines: dict[str, str] = {}
        self._texts: dict[str, str] = {}

    def __repr__(self):
        return f"Palette({self.name!r}, background={self.background!r})"

    def _neutral(self, c: str) -> str:
        key = _hex(rgb(c))
        return self.neutrals.get(key, c)

    def line(self, c: str) -> str:
        """The colour of a line, a fill or a marker drawn in ``c``."""
        out = self._lines.get(c)
        if out is None:
            out = self._neutral(c)
            if self.line_contrast is not None and out != self.background:
                out = shade(out, self.background, self.line_contrast)
            self._lines[c] = out
        return out

    def text(self, c: str) -> str:
        """The colour of text written in ``c``: at least 4.5:1 on the background."""
        out = self._texts.get(c)
        if out is None:
            out = self._texts[c] = shade(self._neutral(c), self.background, TEXT_CONTRAST)
        return out

    def backdrop(self, c: str) -> str:
        """The scene's background ``c``: white becomes this palette's background."""
        return self.background if _hex(rgb(c)) == "#FFFFFF" else c


#: the picture on white paper: lines as :data:`ROLE` names them, text shaded darker
LIGHT = Palette("light", "white", {})
#: the picture on JupyterLab's dark theme (its cells' background, ``--jp-layout-color0``)
DARK = Palette(
    "dark",
    "#111111",
    {
        "black": "#EEEEEE",
        "white": "#111111",  # the inside of a hollow marker is the background
        ROLE["grid"]: "#3A3A3A",
        ROLE["ink"]: "#CCCCCC",
        ROLE["muted"]: "#A8A8A8",
    },
    line_contrast=LINE_CONTRAST,
)
#: name -> palette
PALETTES = {p.name: p for p in (LIGHT, DARK)}
