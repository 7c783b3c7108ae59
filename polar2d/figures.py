"""Pictures for the lessons that do not move: painted once, shown as a PNG.

- :func:`chord_and_arc` -- one point's path between two rotations, a chord under the
  naive blend against an arc under polar interpolation (lesson 1);
- :func:`stretch_ellipse` -- a symmetric ``S`` as the image of the unit circle, with
  its principal axes (lesson 3);
- :func:`newton_convergence` -- the errors of Newton's iterates, on a log scale
  (lesson 5).

Each returns a :class:`Picture`: the last line of a cell shows it as an image, the
same on GitHub, in nbconvert and in a book as in JupyterLab (no widget is needed);
``savefig(path)`` writes it to a file. What is drawn is a scene of
:mod:`polar2d.scene.figures`, painted by matplotlib (:mod:`polar2d.paint.mpl`), as
the apps' files are.

Read the source with ``p2.figures.stretch_ellipse??`` in a notebook.
"""

import base64
import html
import io

from .paint import mpl
from .scene.figures import ChordArcScene, NewtonScene, StretchEllipseScene
from .style import NOTEBOOK

__all__ = ["Picture", "chord_and_arc", "stretch_ellipse", "newton_convergence"]
__all__ += ["described_picture", "png_text"]

#: CSS pixels per picture pixel in a notebook: pictures are painted at twice the size
#: they are shown, so they stay sharp on a HiDPI screen and on a projector
DISPLAY_SCALE = 0.5


def png_text(description):
    """The PNG text chunks of a picture that ``description`` describes (``savefig``'s
    ``metadata``): its ``Description``, and what made it."""
    return {"Description": description, "Software": "polar2d (matplotlib)"}


def described_picture(png, description, size=None):
    """``(data, metadata)`` of a display bundle that shows ``png`` (bytes) with its
    description, wherever the bundle goes.

    - ``image/png``, its ``alt`` in the metadata (IPython's convention: nbconvert's
      classic template, nbsphinx, JupyterLab read it), and the one-line ``text/plain``;
    - ``text/html``: the same picture as an ``<img>`` with that ``alt``. nbconvert's
      default template (lab) shows an output's HTML before its PNG and reads no alt
      from the metadata, so without it plain ``jupyter nbconvert --to html`` writes "No
      description has been provided for this image".

    ``size`` is ``{"width": w, "height": h}`` in CSS px to show it at (default: its own).

    >>> data, meta = described_picture(b"\\x89PNG", "A <b>test</b>", {"width": 10, "height": 5})
    >>> sorted(data), meta["image/png"]["alt"]
    (['image/png', 'text/html', 'text/plain'], 'A <b>test</b>')
    >>> 'alt="A &lt;b&gt;test&lt;/b&gt;"' in data["text/html"]
    True
    """
    b64 = base64.b64encode(png).decode("ascii")
    size = dict(size or {})
    attrs = "".join(f' {k}="{int(v)}"' for k, v in size.items())
    data = {
        "image/png": b64,
        "text/html": (
            f'<img src="data:image/png;base64,{b64}" alt="{html.escape(description)}"'
            f'{attrs} style="max-width: 100%; height: auto">'
        ),
        "text/plain": description,
    }
    return data, {"image/png": {**size, "alt": description}}


class Picture:
    """A scene painted once, shown in a notebook as an ``image/png``.

    Parameters
    ----------
    view : object with ``.scene`` and ``.describe()``
        A scene of :mod:`polar2d.scene.figures`.

    Attributes
    ----------
    view
        The scene object, with the numbers it drew (e.g. ``view.eigenvalues``).
    scene : Scene
    """

    def __init__(self, view):
        self.view = view
        self.scene = view.scene
        self._png = None

    def png(self):
        """The picture as PNG bytes (painted on the first call); its ``Description``
        text chunk says what it shows, as the ``alt`` of the display bundle does."""
        if self._png is None:
            buf = io.BytesIO()
            mpl.savefig(self.scene, buf, format="png", metadata=png_text(self.view.describe()))
            self._png = buf.getvalue()
        return self._png

    def _repr_mimebundle_(self, include=None, exclude=None):
        size = {
            "width": round(self.scene.width * DISPLAY_SCALE),
            "height": round(self.scene.height * DISPLAY_SCALE),
        }
        return described_picture(self.png(), self.view.describe(), size)

    def __repr__(self):
        return f"<Picture: {self.view.describe()}>"

    def savefig(self, path, **kwargs):
        """Write the picture to ``path`` (any format matplotlib writes: png, svg, pdf)."""
        return mpl.savefig(self.scene, path, **kwargs)


def chord_and_arc(phi):
    """One point's path between ``R(0)`` and ``R(phi)``: a chord, or an arc.

    The naive blend ``(1 - t) I + t R(phi)`` moves the point ``(1, 0)`` along the
    straight chord, inside the unit circle; polar interpolation moves it along the
    arc. Halfway, the chord's point is only ``cos(phi / 2)`` from the origin: that is
    why the whole F shrinks.

    Parameters
    ----------
    phi : float
        The turn between the keyframes, in radians (at most a half turn).

    Returns
    -------
    Picture

    Examples
    --------
    >>> import numpy as np
    >>> pic = chord_and_arc(np.deg2rad(90))
    >>> [round(d, 3) for d in pic.view.halfway]
    [0.707, 1.0]
    """
    return Picture(ChordArcScene(phi, NOTEBOOK))


def stretch_ellipse(S):
    """A symmetric 2x2 matrix as an ellipse: the unit circle stretched by ``S``.

    The ellipse's axes are the eigenvectors of S, as long as the eigenvalues
    ``lambda_1, lambda_2`` (labelled); an axis with ``lambda < 0`` is dashed.

    Parameters
    ----------
    S : array_like, shape (2, 2)
        Symmetric; its symmetric part is drawn.

    Returns
    -------
    Picture

    Examples
    --------
    >>> pic = stretch_ellipse([[2.0, 1.0], [1.0, 2.0]])
    >>> pic.view.eigenvalues
    array([3., 1.])
    >>> pic.png()[:4]
    b'\\x89PNG'
    """
    return Picture(StretchEllipseScene(S, NOTEBOOK))


def newton_convergence(history):
    """The errors of Newton's iterates ``X <- (X + X^-T) / 2``, step by step.

    Plots the distance to the limit ``|X_k - R|_F`` and the orthogonality defect
    ``|X_k^T X_k - I|_F`` against ``k`` on a log scale: quadratic convergence bends
    down ever more steeply.

    Parameters
    ----------
    history : array_like, shape (k + 1, n, n)
        The iterates ``X_0 = M, ..., X_k = R``, the third value of
        ``p2.polar_newton(M, history=True)``.

    Returns
    -------
    Picture

    Examples
    --------
    >>> import polar2d as p2
    >>> R, S, history = p2.polar_newton([[2.0, 1.0], [0.0, 1.0]], history=True)
    >>> pic = newton_convergence(history)
    >>> pic.view.steps == len(history) - 1
    True
    """
    return Picture(NewtonScene(history, NOTEBOOK))
