"""The apps of the lessons, one file each: its scene, its controls, its callbacks.

- :mod:`.knob` -- turn theta until ``R(theta)^T M`` is symmetric;
- :mod:`.interp` -- naive lerp against polar interpolation;
- :mod:`.trs` -- the notes' pipeline: decompose T, R, S, interpolate each, compose;
- :mod:`.reflection` -- det < 0: the rotation form against the reflection form;
- :mod:`.lecture` -- one projector slide with hotkeys.

Read one with ``polar2d.apps.knob??`` in a notebook.
"""
