"""What the apps show, as data: panels of polygons, paths, dots and text (no drawing).

:mod:`.core` defines the items and the pixel transform; one module per picture
builds its items from the mathematics (:mod:`.knob`, :mod:`.interp`, ...).
"""

from .core import Arrow, Dots, Panel, Path, Poly, Scene, Text
from .primitives import primitives

__all__ = ["Arrow", "Dots", "Panel", "Path", "Poly", "Scene", "Text", "primitives"]
