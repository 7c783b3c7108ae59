"""Lecture demo and deck under Voilà: do they fit, and how fast does a key press show?

Issue 8, "Measures", and issue 18, item 5 (the deck). Three Voilà servers run side by
side, one per notebook:

* ``ours``  -- ``from polar2d.apps.lecture import lecture_demo; lecture_demo()``: its
  one ``<canvas class="p2-canvas p2-lecture-figure">``; the keys are the page-wide
  hotkeys, pressed with nothing focused (ArrowRight/ArrowLeft alternating for t,
  ArrowUp/ArrowDown for theta);
* ``deck``  -- ``widgets.deck()`` (what ``make demo`` serves): its one
  ``<canvas class="p2-canvas p2-deck-figure">``, painted at one canvas pixel per
  device pixel. Every scene is measured on its own key (t: Right/Left, theta:
  Up/Down, the sliding entry: Right/Left), and every switch between two neighbouring
  scenes (PageDown from the last step of one, PageUp back), after one walk through all
  the steps (so the kernel has painted each scene's static picture once, as it does
  ahead of time in a lecture); a floor move follows every third deck move;
* ``floor`` -- a one-line ipympl figure (800 x 360) and a FloatSlider whose observer
  moves the line, served the same way; its slider handle is focused and pressed
  (ArrowRight/ArrowLeft alternating). ipympl's render-and-send round trip: the least an
  ipympl app pays.

For each screen -- 1280x720, 1920x1080 (device scale 1) and 1440x900 at device scale 2 --
one browser context opens both pages, reports whether the demo fits (nothing of the app
below or right of the window, no scrolling), the share of the window's width the
canvas takes and how many of the canvas's pixels land on each device pixel, then
measures ``n_moves`` (+3 discarded) moves of each case round-robin (t, theta, floor, t,
...), so that load from other processes falls on all alike. Latency: key press to the
first changed frame, both stamped in the page (see ``_browser.py``).

Targets (issue 8): ours at most 0.5x the floor (medians) at every size, and under 50 ms.
Issue 18: every deck scene's key at most 0.5x the floor, and a scene switch painted
within 100 ms.

Run: ``.venv/bin/python benchmarks/bench_lecture.py [--n-moves 30] [--deck-moves 10]
[--sizes 1280x720x1,...]``;
``run(n_moves=30)`` returns the rows (used by ``benchmarks/run_all.py``).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
for p in (str(HERE), str(REPO)):
    if p not in sys.path:
        sys.path.insert(0, p)

import _browser as B  # noqa: E402
import _product as P  # noqa: E402
from _common import format_table, missing_rows  # noqa: E402

from tests.browser import harness  # noqa: E402

N_MOVES = 30
WARMUP = 3
TARGET_RATIO = 0.5
TARGET_MS = 50.0
SIZES = ((1280, 720, 1), (1920, 1080, 1), (1440, 900, 2))

OURS_NB = "lecture_bench.ipynb"
FLOOR_NB = "floor_bench.ipynb"
OURS_CELLS = ["from polar2d.apps.lecture import lecture_demo\nlecture_demo()"]
DECK_NB = "deck_bench.ipynb"
PREFETCH_MS = 12_000  # the deck paints every scene's static picture ahead of time
DECK_MOVES = 10  # per scene
SWITCH_TARGET_MS = 100.0
# the deck's own keys, by what a scene's arrows move (polar2d.scene.deck.Slide.keys)
# each scene's keys, the first one a move from where the scene starts (the bend: 180°)
SCENE_KEYS = (("theta", ("ArrowUp", "ArrowDown")), ("t", ("ArrowRight", "ArrowLeft")),
              ("entry", ("ArrowRight", "ArrowLeft")),
              ("bend", ("ArrowLeft", "ArrowRight")))  # fmt: skip

FIT_JS = """([appSel, canvasSel]) => {
  const app = document.querySelector(appSel);
  const c = document.querySelector(canvasSel);
  if (!app || !c) return null;
  let bottom = 0, right = 0;
  for (const el of [app, ...app.querySelectorAll('*')]) {
    const r = el.getBoundingClientRect();
    if (r.width > 0 && r.height > 0) {
      bottom = Math.max(bottom, r.bottom); right = Math.max(right, r.right);
    }
  }
  const cr = c.getBoundingClientRect();
  const se = document.scrollingElement || document.documentElement;
  return {iw: innerWidth, ih: innerHeight, dpr: devicePixelRatio,
          bottom, right, scrollW: se.scrollWidth, scrollH: se.scrollHeight,
          cw: cr.width, ch: cr.height, cbottom: cr.bottom,
          backing: c.width, overflow: getComputedStyle(document.body).overflowY};
}"""


def targets() -> dict[str, str]:
    """The slide's and the deck's app and canvas selectors, and the deck's cells: the
    deck is what ``make demo`` serves (its notebook's own code), read from the product."""
    from polar2d.apps import APPS

    lecture, deck = APPS["lecture"], P.demo_app()
    return {
        "ours_app": f".{lecture.css_class}",
        "ours": P.canvas_selector(lecture),
        "deck_app": f".{deck.css_class}",
        "deck": P.canvas_selector(deck),
        "deck_cells": P.notebook_code(P.demo_notebook()),
    }


def _fit(page, app: str, canvas: str) -> dict:
    f = page.evaluate(FIT_JS, [app, canvas])
    if f is None:
        return {"fits": False, "fit_note": f"no {app} / canvas on the page"}
    # body overflow is hidden on the slide, so scrollHeight alone would not show what
    # is cut off: the lowest element of the app must be inside the window too
    fits = (
        f["bottom"] <= f["ih"] + 0.5
        and f["right"] <= f["iw"] + 0.5
        and f["scrollW"] <= f["iw"]
        and f["scrollH"] <= f["ih"]
    )
    return {
        "fits": fits,
        "width_share": f["cw"] / f["iw"],
        "px_per_device_px": f["backing"] / (f["cw"] * f["dpr"]),
        "fit_note": (
            f"app bottom {f['bottom']:.0f}/{f['ih']} px, "
            f"canvas {f['cw']:.0f}x{f['ch']:.0f} css px, "
            f"scroll {f['scrollW']}x{f['scrollH']}"
        ),
    }


def _open_voila(page, server, target: str) -> None:
    page.goto(server.url("/"), wait_until="domcontentloaded")
    B.wait_painted(page, target, timeout_s=90)
    page.wait_for_timeout(500)


def _press_page(page, key: str):
    def press():
        page.evaluate("() => document.activeElement && document.activeElement.blur()")
        page.keyboard.press(key)

    return press


def _keep(res: dict, name: str, got) -> None:
    if got is None:
        res["timeouts"][name] = res["timeouts"].get(name, 0) + 1
    else:
        res.setdefault(name, []).append(got[0])
        res["trips"].setdefault(name, []).append(got[1])


def _deck_moves(p_deck, p_floor, handle, res: dict, n_moves: int, target: str) -> None:
    """Every scene's own key ``n_moves`` times, every step, and every switch to the
    next scene and back (3 switches per pair of neighbours); a floor move after every
    third deck move. Results go to ``res`` as "deck k", "step", "switch" and "floor"."""
    from polar2d.scene.slides import build_slides

    slides = build_slides()
    count = [0, 0]  # deck moves, floor moves

    def move(name: str, key: str) -> None:
        _keep(res, name, B.one_move_split(p_deck, target, _press_page(p_deck, key)))
        count[0] += 1
        if count[0] % 3 == 0:  # the floor's slider: right first (it may stand at 0)
            k = ("ArrowRight", "ArrowLeft")[count[1] % 2]
            count[1] += 1
            _keep(res, "floor", B.one_move_split(p_floor, B.FLOOR_TARGET, lambda: handle.press(k)))

    for k, slide in enumerate(slides, start=1):  # each scene is at its first step here
        keys = next((ks for word, ks in SCENE_KEYS if word in slide.keys), None)
        if keys is None:
            raise LookupError(f"scene {k} ({slide.name}): none of its keys "
                              f"{sorted(slide.keys)} is in SCENE_KEYS")  # fmt: skip
        for i in range(n_moves):
            move(f"deck {k}", keys[i % 2])
        if k == len(slides):
            break
        for _ in range(len(slide.steps) - 1):
            move("step", "PageDown")
        for key in ("PageDown", "PageUp", "PageDown"):  # into the next scene, back, in
            move("switch", key)


def measure(
    n_moves: int = N_MOVES,
    warmup: int = WARMUP,
    sizes=SIZES,
    deck_moves: int = DECK_MOVES,
    prefetch_ms: int = PREFETCH_MS,
) -> dict:
    """``{(w, h, scale): {"fit": {...}, "deck_fit": {...}, "t": [...], "theta": [...],
    "deck 1" ... "deck N" (one per scene), "step", "switch": [...], "floor": [...],
    "timeouts": {...}, "errors": [...]}}``."""
    problem = harness.chromium_problem()
    if problem:
        raise RuntimeError(problem)
    from playwright.sync_api import sync_playwright

    out: dict = {}
    tg = targets()
    ours = harness.Server(
        "voila", Path("/nonexistent"), notebook=OURS_NB, extra={OURS_NB: OURS_CELLS}
    )
    floor = harness.Server(
        "voila",
        Path("/nonexistent"),
        notebook=FLOOR_NB,
        extra={FLOOR_NB: B.FLOOR_CELLS},
        flags=floor_flags(),
    )
    deck = harness.Server(
        "voila", Path("/nonexistent"), notebook=DECK_NB, extra={DECK_NB: tg["deck_cells"]}
    )
    try:
        ours.start()
        floor.start()
        deck.start()
        with sync_playwright() as pw:
            browser = harness.launch_browser(pw)
            try:
                for w, h, scale in sizes:
                    res = out[(w, h, scale)] = {
                        "t": [],
                        "theta": [],
                        "floor": [],
                        "trips": {"t": [], "theta": [], "floor": []},
                        "timeouts": {"t": 0, "theta": 0, "floor": 0},
                        "errors": [],
                    }
                    ctx = B.new_context(browser, w, h, scale)
                    try:
                        p_ours, p_floor = ctx.new_page(), ctx.new_page()
                        log = harness.ConsoleLog(p_ours)
                        _open_voila(p_ours, ours, tg["ours"])
                        _open_voila(p_floor, floor, B.FLOOR_TARGET)
                        p_ours.bring_to_front()
                        res["fit"] = _fit(p_ours, tg["ours_app"], tg["ours"])
                        handle = p_floor.locator(B.FLOOR_SLIDER).first
                        cases = {
                            "t": (p_ours, tg["ours"], ("ArrowRight", "ArrowLeft")),
                            "theta": (p_ours, tg["ours"], ("ArrowUp", "ArrowDown")),
                            "floor": (p_floor, B.FLOOR_TARGET, ("ArrowRight", "ArrowLeft")),
                        }
                        for i in range(warmup + n_moves):
                            for name, (page, target, keys) in cases.items():
                                key = keys[i % 2]
                                press = (
                                    (lambda k=key, h=handle: h.press(k))
                                    if name == "floor"
                                    else _press_page(page, key)
                                )
                                got = B.one_move_split(page, target, press)
                                if i < warmup:
                                    continue
                                if got is None:
                                    res["timeouts"][name] += 1
                                else:
                                    res[name].append(got[0])
                                    res["trips"][name].append(got[1])
                        p_ours.close()
                        if deck_moves:
                            p_deck = ctx.new_page()
                            deck_log = harness.ConsoleLog(p_deck)
                            _open_voila(p_deck, deck, tg["deck"])
                            # the canvas's size reaches the kernel, which paints at one
                            # pixel per device pixel and prefetches every scene's picture
                            p_deck.wait_for_timeout(prefetch_ms)
                            res["deck_fit"] = _fit(p_deck, tg["deck_app"], tg["deck"])
                            _deck_moves(p_deck, p_floor, handle, res, deck_moves, tg["deck"])
                            log.errors += deck_log.errors
                        res["errors"] = [e for e in log.errors if "ERR_NAME_NOT_RESOLVED" not in e]
                    except Exception as exc:  # one size failing leaves the others
                        res["errors"].append(f"{type(exc).__name__}: {exc}"[:300])
                    finally:
                        ctx.close()
            finally:
                browser.close()
    finally:
        ours.cleanup()
        floor.cleanup()
        deck.cleanup()
    return out


def _case_row(screen: str, label: str, res: dict, name: str, floor_med, switch=False) -> dict:
    """One case's row: p50/p95, ratio to the floor, the split, and whether it met its
    target (≤ 0.5x the floor and < 50 ms for a key; ≤ 100 ms for a scene switch)."""
    s = res.get(name, [])
    row = {
        "screen": screen,
        "case": label,
        **B.stats(s),
        "vs floor": None,
        **B.split_p50(s, res["trips"].get(name, [None] * len(s))),
        "n": len(s),
        "timeouts": res["timeouts"].get(name, 0),
    }
    if s and floor_med:
        ratio = statistics.median(s) / floor_med
        row["vs floor"] = ratio
        p50 = 1e3 * statistics.median(s)
        if switch:
            row["note"] = (
                f"≤ {SWITCH_TARGET_MS:.0f} ms: {'met' if p50 <= SWITCH_TARGET_MS else 'MISSED'}"
                f" (slowest {1e3 * max(s):.0f} ms)"
            )
        else:
            row["note"] = (
                f"≤ {TARGET_RATIO}x floor: {'met' if ratio <= TARGET_RATIO else 'MISSED'}; "
                f"< {TARGET_MS:.0f} ms: {'met' if p50 < TARGET_MS else 'MISSED'}"
            )
    return row


def _fit_row(screen: str, what: str, fit: dict) -> dict:
    share = fit.get("width_share", float("nan"))
    return {
        "screen": screen,
        "case": f"fit of the {what}: "
        + ("fits, no scrolling" if fit.get("fits") else "DOES NOT FIT"),
        "note": (
            f"canvas {100 * share:.1f}% of the width "
            f"(≥ 75%: {'met' if fit.get('width_share', 0) >= 0.75 else 'MISSED'}); "
            f"{fit.get('px_per_device_px', float('nan')):.2f} canvas px per device px; "
            f"{fit.get('fit_note', '')}"
        ),
    }


def run(
    n_moves: int = N_MOVES,
    sizes=SIZES,
    deck_moves: int = DECK_MOVES,
    warmup: int = WARMUP,
    prefetch_ms: int = PREFETCH_MS,
) -> list[dict]:
    """Rows: per screen, the floor, the slide (t, theta), each deck scene's key, the
    deck's steps and scene switches, with ratios, and the fits."""
    from polar2d.scene.slides import build_slides

    names = [s.name for s in build_slides()]
    t0 = time.perf_counter()
    load0 = os.getloadavg()
    results = measure(n_moves, warmup, sizes, deck_moves, prefetch_ms)
    rows: list[dict] = []
    for (w, h, scale), res in results.items():
        screen = f"{w}x{h} @{scale}x"
        floor_med = statistics.median(res["floor"]) if res["floor"] else None
        floor = _case_row(screen, "floor: one-line ipympl (slider keys)", res, "floor", None)
        floor.update(
            {"vs floor": 1.0 if floor_med else None, "note": "; ".join(res["errors"])[:200]}
        )
        rows.append(floor)
        cases = [("t", "ours: t (←/→, page-wide)"), ("theta", "ours: θ (↑/↓, page-wide)")]
        cases += [(f"deck {k}", f"deck {k}: {n}") for k, n in enumerate(names, start=1)]
        cases += [("step", "deck: PageDown within a scene")]
        for name, label in cases:
            if name in res:
                rows.append(_case_row(screen, label, res, name, floor_med))
        if "switch" in res:
            label = "deck: scene switch (PageDown/PageUp)"
            rows.append(_case_row(screen, label, res, "switch", floor_med, switch=True))
        for key, what in (("fit", "slide"), ("deck_fit", "deck")):
            if res.get(key):
                rows.append(_fit_row(screen, what, res[key]))
    load1 = os.getloadavg()
    rows.append(
        {
            "case": f"(whole run {time.perf_counter() - t0:.0f} s; load average "
            f"{load0[0]:.1f} at start, {load1[0]:.1f} at end)",
        }
    )
    return rows


def _sizes(text: str):
    out = []
    for part in text.split(","):
        w, h, *s = part.lower().split("x")
        out.append((int(w), int(h), float(s[0]) if s else 1))
    return tuple(out)


def floor_flags() -> tuple[str, ...]:
    """The floor's Voila flags: the allowlist of ``etc/voila.json`` and ipympl's extension.

    ``make demo`` loads only the slide's lab extensions; the floor is an ipympl figure,
    which draws nothing without ``jupyter-matplotlib``.
    """
    conf = json.loads((harness.VOILA_CONFIG / "voila.json").read_text(encoding="utf-8"))
    allow = [*conf["VoilaConfiguration"]["extension_allowlist"], "jupyter-matplotlib"]
    return (f"--VoilaConfiguration.extension_allowlist={json.dumps(allow)}",)


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: at each screen, the floor, the slide's t and theta,
    every deck scene's key, a step and a switch need timed moves, and both fit rows."""
    from polar2d.scene.slides import build_slides

    labels = ["floor: one-line ipympl (slider keys)", "ours: t (←/→, page-wide)"]
    labels += ["ours: θ (↑/↓, page-wide)", "deck: PageDown within a scene"]
    labels += [f"deck {k}: {s.name}" for k, s in enumerate(build_slides(), start=1)]
    labels += ["deck: scene switch (PageDown/PageUp)"]
    screens = sorted({r["screen"] for r in rows if "screen" in r}) or ["(none)"]
    out = []
    for screen in screens:
        mine = [r for r in rows if r.get("screen") == screen]
        out += missing_rows(mine, "case", labels, "p50_ms", f"{screen}: ")
        fits = [r for r in mine if str(r.get("case", "")).startswith("fit of the")]
        if len(fits) != 2:
            out.append(f"{screen}: {len(fits)} fit rows, not 2 (slide, deck)")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-moves", type=int, default=N_MOVES, help="key presses per case (30)")
    ap.add_argument(
        "--deck-moves", type=int, default=DECK_MOVES, help="key presses per deck scene (10)"
    )
    ap.add_argument(
        "--sizes",
        type=_sizes,
        default=SIZES,
        help="e.g. 1280x720x1,1440x900x2 (default: the three of issue 8)",
    )
    args = ap.parse_args(argv)
    print(f"load average {', '.join(f'{x:.1f}' for x in os.getloadavg())} at start")
    rows = run(args.n_moves, sizes=args.sizes, deck_moves=args.deck_moves)
    print(format_table(rows, "Lecture slide and deck in Voilà: key press -> canvas pixels (ms)"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
