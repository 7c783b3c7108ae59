"""Keys for the apps: :class:`Hotkeys`, a small anywidget with a legend of its keys.

They work on the whole page (the Voila demo), or while the pointer is over the app or it
has focus (JupyterLab: Lab's own shortcuts do not fire then).
"""

import anywidget
import traitlets

from .controls import guarded
from .style import ROLE

__all__ = ["Hotkeys"]


_HOTKEYS_ESM = r"""
function render({ model, el }) {
  el.classList.add("p2-hotkeys");
  const legend = document.createElement("div");
  legend.className = "p2-keys-legend";
  legend.textContent = model.get("legend");
  el.appendChild(legend);
  model.on("change:legend", () => { legend.textContent = model.get("legend"); });
  const keys = new Set(model.get("key_names"));
  let host = null, hover = false;
  const enter = () => { hover = true; };
  const leave = () => { hover = false; };
  function attach() {
    if (host) return host;
    host = el.closest(".p2-app");
    if (host) {
      host.addEventListener("mouseenter", enter);
      host.addEventListener("mouseleave", leave);
      if (host.tabIndex < 0) host.tabIndex = -1;  // focusable by a click
      host.addEventListener("mousedown", (e) => {
        const t = e.target;
        const form = "input, textarea, select, button, .widget-slider";
        if (!(t.closest && t.closest(form))) host.focus({ preventScroll: true });
      });
    }
    return host;
  }
  // the canvas is a picture with a name, the readouts are announced when they change
  function decorate() {
    const h = attach();
    if (!h) return;
    for (const c of h.querySelectorAll(".p2-canvas")) {
      c.setAttribute("role", "img");
      c.setAttribute("aria-label", model.get("label"));
    }
    for (const r of h.querySelectorAll(".p2-readout, .p2-message")) {
      r.setAttribute("aria-live", "polite");
    }
  }
  requestAnimationFrame(decorate);
  model.on("change:label", decorate);
  // ipycanvas keeps every key a focused canvas gets, Tab included: let Tab leave it
  function onTab(e) {
    if (e.key !== "Tab" || e.ctrlKey || e.metaKey || e.altKey) return;
    const h = attach();
    const t = e.target;
    if (!h || !t || !t.closest || !h.contains(t) || !t.closest(".p2-canvas")) return;
    e.stopImmediatePropagation();  // the browser moves the focus (the default is kept)
  }
  window.addEventListener("keydown", onTab, true);
  const inVoila = document.body.hasAttribute("data-voila");  // Voila's page says so
  if (model.get("scope") === "auto" && inVoila) document.body.classList.add("p2-voila");
  function onKey(e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    if (t && (t.isContentEditable || /^(INPUT|TEXTAREA|SELECT)$/.test(t.tagName))) return;
    if (t && t.closest && t.closest(".widget-slider")) return;  // a focused slider keeps its keys
    let key = e.key === " " ? "Space" : e.key;
    if (key.length === 1) key = key.toLowerCase();
    if (!keys.has(key)) return;
    const scope = model.get("scope");
    const page = scope === "page" || (scope === "auto" && inVoila);
    if (!page) {
      const h = attach();
      if (!h || !(hover || h.contains(document.activeElement))) return;
    }
    if (!el.isConnected) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    model.send({ key: key });
  }
  window.addEventListener("keydown", onKey, true);
  return () => {
    window.removeEventListener("keydown", onKey, true);
    window.removeEventListener("keydown", onTab, true);
  };
}
export default { render };
"""


class Hotkeys(anywidget.AnyWidget):
    """Keyboard shortcuts for one app, with a one-line legend of them.

    It also gives the app's canvas its accessible name (``label``, as ``aria-label``
    with ``role="img"``), marks the readouts and the message line ``aria-live``, and
    lets Tab and Shift+Tab leave a focused canvas (ipycanvas keeps every key).

    Parameters
    ----------
    keys : dict
        Key name (``"Space"``, ``"ArrowLeft"``, ``"s"``, ``"1"``...) -> callback().
    legend : str
        The line shown to the audience.
    scope : {"app", "page", "auto"}
        ``"page"``: the keys work anywhere on the page with nothing focused (a Voila
        slide). ``"app"``: only while the pointer is over the app (the element of
        class ``p2-app`` around this widget) or it has focus. ``"auto"``: "page"
        in a Voila page (its body has ``data-voila``), else "app". Keys typed into an entry
        box, a menu or a focused slider are left to them.
    """

    _esm = _HOTKEYS_ESM
    # the theme's own text colour (light on Lab's dark theme), ink where there is no theme
    _css = (
        f".p2-keys-legend {{ color: var(--jp-ui-font-color1, {ROLE['ink']});"
        " font-size: var(--p2-legend-size, 14px);"
        " padding: 2px 0; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; }}"
    )
    key_names = traitlets.List(traitlets.Unicode()).tag(sync=True)
    #: the accessible name of the app's canvas (its ``aria-label``)
    label = traitlets.Unicode("").tag(sync=True)
    legend = traitlets.Unicode("").tag(sync=True)
    scope = traitlets.Unicode("app").tag(sync=True)

    def __init__(self, keys, legend="", scope="app", report=None, **kwargs):
        if scope not in ("app", "page", "auto"):
            raise ValueError(f"scope must be 'app', 'page' or 'auto', got {scope!r}")
        super().__init__(key_names=list(keys), legend=legend, scope=scope, **kwargs)
        self._callbacks = dict(keys)
        self.pressed = []
        report = report or (lambda text: None)
        self.on_msg(guarded(report)(self._on_msg))

    def _on_msg(self, _widget, content, _buffers):
        key = content.get("key") if isinstance(content, dict) else None
        if key in self._callbacks:
            self.pressed.append(key)
            self._callbacks[key]()

    def press(self, key):
        """What the browser does on a key press (for tests and scripts)."""
        self._on_msg(self, {"key": key}, [])
