"""Keys for the apps: :class:`Hotkeys`, a small anywidget with a legend of its keys.

They work on the whole page (the Voila demo), or while the pointer is over the app or
the focus is in it. The front end that receives a key the app handles stops it there,
so JupyterLab never sees it; while the app is active, the notebook's one-key commands
(A, B, M, Y, R, D D, 1...) do not fire either, and keys with Ctrl, Alt or Cmd still
reach JupyterLab (the comment at the top of the front-end code says which key is whose).
"""

import anywidget
import traitlets

from .controls import guarded
from .style import ROLE

__all__ = ["Hotkeys"]


_HOTKEYS_ESM = r"""
// Which keys are whose. A key goes to the app while the app is active: the focus is in
// it (a control, the canvas, or the app itself after a click), or the pointer is over
// it and the focus is nowhere or on a cell of its notebook in command mode (scope
// "app"); in a Voila page (scope "page"), also with nothing focused. While the app is active:
// - a key the focused control uses itself stays with it: every key in a text box, the
//   arrows on a slider or a menu, Space on a button or a menu;
// - the app's own keys go to the app, and stop there (preventDefault and
//   stopPropagation, before they reach the control or JupyterLab's keydown listener,
//   which listens on the document as the event bubbles);
// - any other key without Ctrl, Alt or Cmd (a letter, a digit, an arrow...) stops at
//   the app: JupyterLab's one-key notebook commands (A, B, M, Y, R, D D, 1...) never
//   fire from inside it. Keys with Ctrl, Alt or Cmd, Tab, Escape and Enter go on to
//   JupyterLab as usual (from the canvas too, which ipycanvas would keep).
// `data-lm-suppress-shortcuts` would not do: it also turns off Ctrl+S and the rest.
const ARROWS = new Set(["ArrowUp", "ArrowDown", "ArrowLeft", "ArrowRight"]);
const CURSOR = new Set([...ARROWS, "PageUp", "PageDown", "Home", "End",
                        "Backspace", "Delete", "Insert"]);
const NOT_TEXT = /^(checkbox|radio|button|submit|reset|range|color|file|image)$/i;

function keyName(e) {
  const key = e.key === " " ? "Space" : e.key;
  return key.length === 1 ? key.toLowerCase() : key;
}
function chord(e) { return e.ctrlKey || e.metaKey || e.altKey; }
// a key of the notebook's one-key commands: a character or a cursor key, no Ctrl/Alt/Cmd
function oneKey(e) {
  return !chord(e) && !e.isComposing && (e.key.length === 1 || CURSOR.has(e.key));
}
function isElement(t) { return !!t && t.nodeType === 1; }
function isText(t) {
  if (!isElement(t)) return false;
  if (t.isContentEditable || t.tagName === "TEXTAREA") return true;
  return t.tagName === "INPUT" && !NOT_TEXT.test(t.type);
}
function isCanvas(t) { return isElement(t) && t.tagName === "CANVAS"; }
// the keys a focused control uses itself
function owns(t, key) {
  if (!isElement(t)) return false;
  if (isText(t)) return true;
  if (t.tagName === "SELECT") return ARROWS.has(key) || key === "Space";
  if (t.closest(".noUi-target") || (t.tagName === "INPUT" && t.type === "range")) {
    return ARROWS.has(key);
  }
  if (t.tagName === "BUTTON" || t.tagName === "INPUT" || t.getAttribute("role") === "button") {
    return key === "Space";
  }
  return false;
}
// a control outside any app that has the focus keeps its keys (a code cell's editor too)
function elsewhereControl(t) {
  if (!isElement(t)) return false;
  return isText(t) || t.tagName === "SELECT" || !!t.closest(".jupyter-widgets, .cm-editor");
}
function visible(t) { return t.isConnected && t.getClientRects().length > 0; }
// the pointer on the app counts while the focus is nowhere or in the app's own notebook
// (a cell in command mode), not in the file browser or another tab
function nearby(host, t) {
  const root = host.closest(".jp-Notebook") || document.body;
  return !isElement(t) || t === document.body || t === document.documentElement
    || root.contains(t);
}

function render({ model, el }) {
  el.classList.add("p2-hotkeys");
  const legend = document.createElement("div");
  legend.className = "p2-keys-legend";
  legend.textContent = model.get("legend");
  el.appendChild(legend);
  model.on("change:legend", () => { legend.textContent = model.get("legend"); });
  const keys = new Set(model.get("key_names"));
  const inVoila = document.body.hasAttribute("data-voila");  // Voila's page says so
  if (model.get("scope") === "auto" && inVoila) document.body.classList.add("p2-voila");
  const pageWide = () => {
    const scope = model.get("scope");
    return scope === "page" || (scope === "auto" && inVoila);
  };
  const relayed = new WeakSet();
  let host = null, hover = false, lastFocus = null, disposed = false;

  function take(e, key) {
    e.preventDefault();
    e.stopImmediatePropagation();
    model.send({ key: key });
  }
  // a key the canvas must not keep (ipycanvas stops every key): a copy goes on to Lab
  function relay(e) {
    const copy = new KeyboardEvent(e.type, {
      key: e.key, code: e.code, location: e.location, repeat: e.repeat,
      ctrlKey: e.ctrlKey, shiftKey: e.shiftKey, altKey: e.altKey, metaKey: e.metaKey,
      bubbles: true, cancelable: true, composed: true,
    });
    for (const p of ["keyCode", "which", "charCode"]) {  // Lumino reads keyCode
      Object.defineProperty(copy, p, { value: e[p] });
    }
    relayed.add(copy);
    host.parentElement.dispatchEvent(copy);
    if (copy.defaultPrevented) e.preventDefault();
  }
  // a key inside the app, before it reaches its target
  function onAppKey(e) {
    if (relayed.has(e) || !el.isConnected) return;
    const t = e.target;
    if (isCanvas(t) && !oneKey(e)) {
      e.stopPropagation();  // past ipycanvas; Tab then moves the focus as usual
      if (e.key !== "Tab") relay(e);
      return;
    }
    if (!oneKey(e)) return;
    const key = keyName(e);
    if (keys.has(key) && !owns(t, key)) return take(e, key);
    if (isCanvas(t)) e.stopPropagation();  // nothing for ipycanvas to send the kernel
  }
  // the same key on its way out of the app, after its control had it
  function onAppKeyOut(e) {
    if (!relayed.has(e) && oneKey(e)) e.stopPropagation();
  }
  // a key outside the app: the pointer is over the app, or the page is the app's
  function onPageKey(e) {
    if (relayed.has(e) || !el.isConnected || !oneKey(e)) return;
    const h = attach();
    let t = e.target;
    if (h && isElement(t) && h.contains(t)) return;  // onAppKey has it
    if (h && lastFocus && (t === document.body || t === document.documentElement)) {
      // the app hid the control that had the focus (a scene without it): the app keeps it
      if (!visible(lastFocus)) {
        h.focus({ preventScroll: true });
        const key = keyName(e);
        if (keys.has(key)) return take(e, key);
        return e.stopImmediatePropagation();
      }
    }
    if (isElement(t) && (t.closest(".p2-app") || elsewhereControl(t))) return;
    const page = pageWide();
    if (!page && !(h && hover && nearby(h, t))) return;
    const key = keyName(e);
    if (keys.has(key)) return take(e, key);
    if (!page) e.stopImmediatePropagation();  // the pointer is on the app: Lab's keys wait
  }
  function onFocusIn(e) { lastFocus = e.target; }
  function onFocusElsewhere(e) { if (host && !host.contains(e.target)) lastFocus = null; }
  const enter = () => { hover = true; };
  const leave = () => { hover = false; };
  function onMouseDown(e) {
    const form = "input, textarea, select, button, .widget-slider, canvas";
    if (!(isElement(e.target) && e.target.closest(form))) host.focus({ preventScroll: true });
  }
  // the app's own listeners: [event, listener, capture]
  const hostListeners = [
    ["mouseenter", enter, false], ["mouseleave", leave, false],
    ["mousedown", onMouseDown, false], ["focusin", onFocusIn, false],
    ["keydown", onAppKey, true], ["keydown", onAppKeyOut, false],
  ];
  function attach() {
    if (host || disposed) return host;
    host = el.closest(".p2-app");
    if (!host) return null;
    if (host.tabIndex < 0) host.tabIndex = -1;  // focusable by a click
    for (const [type, fn, capture] of hostListeners) host.addEventListener(type, fn, capture);
    return host;
  }
  // the canvas is a picture with a name, the readouts are announced when they change
  function decorate() {
    const h = attach();
    if (!h) {
      if (!disposed) requestAnimationFrame(decorate);  // not in the page yet
      return;
    }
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
  window.addEventListener("keydown", onPageKey, true);
  window.addEventListener("focusin", onFocusElsewhere, true);
  return () => {
    disposed = true;
    window.removeEventListener("keydown", onPageKey, true);
    window.removeEventListener("focusin", onFocusElsewhere, true);
    for (const [type, fn, capture] of host ? hostListeners : []) {
      host.removeEventListener(type, fn, capture);
    }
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
        class ``p2-app`` around this widget) or the focus is in it. ``"auto"``: "page"
        in a Voila page (its body has ``data-voila``), else "app". In every scope a
        focused control keeps the keys it uses itself: every key in an entry box, the
        arrows on a slider or a menu, Space on a button; the app's other keys work
        with any of its controls focused.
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
