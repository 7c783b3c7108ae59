"""How wide the browser shows a canvas, in device pixels: a widget that measures it.

The deck (:mod:`polar2d.apps.deck`) paints one canvas pixel per device pixel: it
reads :attr:`CanvasSize.device_width` and sets the canvas's resolution to match.
"""

import anywidget
import traitlets

__all__ = ["CanvasSize"]

_SIZE_ESM = r"""
function render({ model, el }) {
  let canvas = null, observer = null, timer = null, tries = 0;
  function measure() {
    const host = el.closest(".p2-app");
    const c = host && host.querySelector(model.get("selector"));
    if (!c) { if (tries++ < 600) requestAnimationFrame(measure); return; }
    if (c !== canvas) {
      canvas = c;
      if (observer) observer.disconnect();
      observer = new ResizeObserver(later);
      observer.observe(c);
    }
    const px = Math.round(c.getBoundingClientRect().width * window.devicePixelRatio);
    if (px > 0 && px !== model.get("device_width")) {
      model.set("device_width", px);
      model.save_changes();
    }
  }
  function later() { clearTimeout(timer); timer = setTimeout(measure, 120); }
  requestAnimationFrame(measure);
  window.addEventListener("resize", later);
  return () => {
    window.removeEventListener("resize", later);
    if (observer) observer.disconnect();
  };
}
export default { render };
"""


class CanvasSize(anywidget.AnyWidget):
    """How many device pixels wide the canvas ``selector`` (in this app) is shown.

    The browser measures it when it appears and whenever its box changes (a resize,
    a zoom, a move to another screen); ``device_width`` follows.
    """

    _esm = _SIZE_ESM
    selector = traitlets.Unicode("canvas").tag(sync=True)
    device_width = traitlets.Int(0).tag(sync=True)
