"""One style for every picture: colours, line widths and text sizes (no drawing here).

Sizes are in pixels of the picture as it is painted (the live canvas and the
matplotlib files paint at the same size, so one number means the same thing in
both). A picture is painted at a fixed, high resolution and scaled down by the
browser, so it stays crisp on a HiDPI screen and fills a projector.

Colours are Okabe & Ito's colour-blind-safe palette, one meaning per colour.
"""

__all__ = ["COLORS", "ROLE", "FONT_FAMILY", "Style", "NOTEBOOK", "SLIDE", "DECK"]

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
NOTEBOOK = Style(tick=22, label=24, title=27, readout=26, lw=5, lw_ref=3.5, dot=10)
#: the lecture slide: painted 2560 px wide, shown at the window's size
SLIDE = Style(tick=30, label=32, title=36, readout=36, lw=7, lw_ref=4.5, dot=14)
#: the deck's scenes: 1920 x 1000 pictures for the back of a hall, every text at least
#: 3.5 % of the height (35 px), tick labels included
DECK = Style(tick=36, label=38, title=42, readout=40, lw=6, lw_ref=4, dot=13)
