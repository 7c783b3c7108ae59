"""The page around the frames of an HTML export: a picture, a t slider, a play button.

One file, inline style and script, no external resource (matplotlib's own JavaScript
animation writer links a stylesheet from a CDN for its button icons, so it is not
used). :func:`html_page` returns the text before and after the frame list; the frames
are written in between as a JavaScript array of ``data:image/png;base64,...`` strings.
"""

from __future__ import annotations

import html
import json
from collections.abc import Sequence

from polar2d.style import ROLE

_HEAD = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
  body {{ font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 72em;
         padding: 0 1em; color: {ink}; background: white; }}
  h1 {{ font-size: 1.4em; margin: 0 0 0.3em; }}
  p.caption {{ margin: 0 0 1em; font-size: 1.05em; }}
  #p2-frame {{ width: 100%; height: auto; border: 1px solid {frame}; display: block; }}
  .p2-controls {{ display: flex; align-items: center; gap: 1em; margin-top: 0.8em;
                  font-size: 1.2em; }}
  #p2-play {{ font-size: 1em; min-width: 5.5em; padding: 0.3em 0.8em; }}
  #p2-t {{ flex: 1; height: 2em; }}
  #p2-label {{ font-variant-numeric: tabular-nums; min-width: 8em; }}
</style>
</head>
<body>
<main>
<h1>{title}</h1>
<p class="caption">{caption}</p>
<img id="p2-frame" alt="{alt}" width="{width}" height="{height}">
{controls}</main>
<script>
"use strict";
const P2_TIMES = {times};
const P2_LABELS = {labels};
const P2_ALTS = {alts};
const P2_STEP_MS = {step_ms};
const P2_HOLD_MS = {hold_ms};
const P2_FRAMES = ["""

# the slider and Play, for a page of more than one frame
_CONTROLS = """<div class="p2-controls">
  <button id="p2-play" type="button">&#9654; Play</button>
  <input id="p2-t" type="range" min="0" max="{last}" step="1" value="0"
         aria-label="{what}">
  <output id="p2-label" for="p2-t">{first}</output>
</div>
<p>Drag the slider (or use the arrow keys on it) to scrub {what}; the space
bar plays and pauses.</p>
"""

# a page of one frame (an app with nothing to sweep) is its picture, with no controls
_STILL_TAIL = """
];
document.getElementById("p2-frame").src = P2_FRAMES[0];
</script>
</body>
</html>
"""

_TAIL = """
];
(function () {
  const img = document.getElementById("p2-frame");
  const slider = document.getElementById("p2-t");
  const label = document.getElementById("p2-label");
  const button = document.getElementById("p2-play");
  const last = P2_FRAMES.length - 1;
  let timer = null;

  function show(i) {
    i = Math.max(0, Math.min(last, i));
    img.src = P2_FRAMES[i];
    img.alt = P2_ALTS[i];
    slider.value = String(i);
    label.textContent = P2_LABELS[i];
  }
  function tick() {
    let i = Number(slider.value) + 1;
    if (i > last) { i = 0; }
    show(i);
    const ends = i === 0 || i === last;
    timer = setTimeout(tick, P2_STEP_MS + (ends ? P2_HOLD_MS : 0));
  }
  function play() {
    if (timer !== null) { return; }
    button.innerHTML = "&#10074;&#10074; Pause";
    timer = setTimeout(tick, P2_STEP_MS);
  }
  function pause() {
    if (timer !== null) { clearTimeout(timer); timer = null; }
    button.innerHTML = "&#9654; Play";
  }
  button.addEventListener("click", () => (timer === null ? play() : pause()));
  slider.addEventListener("input", () => { pause(); show(Number(slider.value)); });
  document.addEventListener("keydown", (e) => {
    if (e.key === " " && e.target !== button) { e.preventDefault(); button.click(); }
  });
  show(0);
})();
</script>
</body>
</html>
"""


def html_page(
    title: str,
    caption: str,
    times,
    fps: float,
    hold: float,
    size=(800, 360),
    labels=None,
    what: str = "t from 0 to 1",
    alt: str | Sequence[str] = (
        "frame of the animation: naive lerp (left) and polar interpolation (right)"
    ),
):
    """The text before and after the frame list of an HTML export.

    ``labels`` are the texts shown beside the slider, one per frame (default
    ``"t = 0.000"`` from ``times``); ``what`` names what the slider scrubs, ``alt``
    describes the picture: one text for every frame, or a list of one per frame (the
    picture's ``alt`` follows the slider). A page of one frame has no slider and no
    Play: there is nothing for them to do.

    Examples
    --------
    >>> head, tail = html_page("demo", "a <caption>", [0.0, 1.0], 20, 0.5)
    >>> "a &lt;caption&gt;" in head and head.endswith("P2_FRAMES = [")
    True
    >>> "http" in head + tail
    False
    >>> '"θ = 90.0°"' in html_page("knob", "", [0, 1], 20, 0, labels=["θ = 0.0°", "θ = 90.0°"])[0]
    True
    >>> 'id="p2-play"' in "".join(html_page("one matrix", "", [0.0], 20, 0.5))
    False
    """
    if labels is None:
        labels = [f"t = {float(t):.3f}" for t in times]
    labels = [str(x) for x in labels]
    if len(labels) != len(times):
        raise ValueError(f"labels: {len(labels)} for {len(times)} frames")
    alts = [str(alt)] * len(times) if isinstance(alt, str) else [str(a) for a in alt]
    if len(alts) != len(times):
        raise ValueError(f"alt: {len(alts)} for {len(times)} frames")
    controls = _CONTROLS.format(
        last=len(times) - 1, what=html.escape(what), first=html.escape(labels[0])
    )
    head = _HEAD.format(
        title=html.escape(title),
        caption=html.escape(caption),
        width=int(size[0]),
        height=int(size[1]),
        controls=controls if len(times) > 1 else "",
        times=json.dumps([round(float(t), 6) for t in times]),
        labels=json.dumps(labels, ensure_ascii=False).replace("</", "<\\/"),
        alt=html.escape(alts[0]),
        alts=json.dumps(alts, ensure_ascii=False).replace("</", "<\\/"),
        step_ms=round(1000.0 / fps, 3),
        hold_ms=round(1000.0 * hold, 3),
        ink=ROLE["ink"],
        frame=ROLE["grid"],
    )
    return head, (_TAIL if len(times) > 1 else _STILL_TAIL)
