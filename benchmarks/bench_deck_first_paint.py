"""The deck's first paint in the kernel: where the time goes, lazy scenes against eager.

``widgets.deck()`` makes the deck and paints its first scene (the static layer as a
PNG from matplotlib, the live layer as canvas commands); a Voila page then asks for the
display bundle (another PNG, for front-ends without the widget). Since the scenes are
built when first shown, ``deck()`` builds scene 1 alone; before, it built all eight
first. Both paths run side by side, alternating, in the same conditions:

* ``cold``: a fresh Python process per run, as a Voila kernel is (it has
  ``VOILA_KERNEL_ID`` set): the import of ``polar2d.widgets``, ``deck()`` (to its first
  paint) and the display bundle, which Voila asks for before the page gets the widget;
* ``warm``: in one process, ``deck()`` again and again (imports and matplotlib's first
  use out of the way).

The old path is the same code with every scene built before the first paint
(``Slides(build_slides())``, what ``DeckModel`` did before) and a PNG in the display
bundle in a Voila page too (``App._repr_mimebundle_``). ``breakdown`` times the
pieces of the first paint: building each scene, the static PNG, the display PNG.
No timing is asserted anywhere; the machine is shared and noisy: read the ratio
(new / old, run side by side), and the load average printed with it.

Run: ``MPLBACKEND=Agg .venv/bin/python benchmarks/bench_deck_first_paint.py
[--cold 6] [--warm 20]``; ``run()`` returns the rows.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

from _common import format_table, missing_rows  # noqa: E402

COLD = 6
WARM = 20

_CHILD = """
import json, os, sys, time
os.environ["VOILA_KERNEL_ID"] = "bench"  # as a kernel that Voila starts
sys.path.insert(0, {here!r})
t0 = time.perf_counter()
from polar2d import widgets
import polar2d.apps.deck as deck_app
t1 = time.perf_counter()
if sys.argv[1] == "old":
    from bench_deck_first_paint import use_old_path
    use_old_path(deck_app)
d = widgets.deck()
t2 = time.perf_counter()
d._repr_mimebundle_()
t3 = time.perf_counter()
built = sum(d.model.slides.built(k) for k in range(len(d.model.slides)))
print(json.dumps({{"import": t1 - t0, "deck": t2 - t1, "bundle": t3 - t2, "built": built}}))
""".format(here=str(HERE))


def use_old_path(deck_module):
    """Make ``deck_module.deck()`` do what it did before: build every scene before its
    first paint, and paint a PNG for its display bundle in a Voila page too. Returns a
    function that puts the new path back."""
    from polar2d.apps.base import App
    from polar2d.scene.deck import Slides
    from polar2d.scene.slides import build_slides

    lazy, bundle = deck_module.deck_slides, deck_module.Deck._repr_mimebundle_
    deck_module.deck_slides = lambda *pair: Slides(build_slides(*pair))
    deck_module.Deck._repr_mimebundle_ = App._repr_mimebundle_

    def restore():
        deck_module.deck_slides = lazy
        deck_module.Deck._repr_mimebundle_ = bundle

    return restore


def cold(runs: int) -> dict[str, list[dict]]:
    """``{"old": [...], "new": [...]}``: one fresh process per run, alternating."""
    env = {**os.environ, "MPLBACKEND": "Agg"}
    out: dict[str, list[dict]] = {"old": [], "new": []}
    for _ in range(runs):
        for path in ("old", "new"):
            done = subprocess.run(
                [sys.executable, "-c", _CHILD, path],
                capture_output=True,
                text=True,
                cwd=REPO,
                env=env,
                timeout=300,
                check=True,
            )
            out[path].append(json.loads(done.stdout.strip().splitlines()[-1]))
    return out


def warm(runs: int) -> dict[str, list[float]]:
    """``deck()`` timed in this process, alternating the two paths."""
    import polar2d.apps.deck as deck_app

    deck_app.deck().close()  # imports and matplotlib's first figure out of the way
    out: dict[str, list[float]] = {"old": [], "new": []}
    for _ in range(runs):
        for path in ("old", "new"):
            restore = use_old_path(deck_app) if path == "old" else (lambda: None)
            try:
                t0 = time.perf_counter()
                d = deck_app.deck()
                out[path].append(time.perf_counter() - t0)
            finally:
                restore()
            d.close()
    return out


def breakdown(runs: int) -> list[dict]:
    """Median ms of each piece of the first paint (this process, warm)."""
    from polar2d.paint import mpl
    from polar2d.scene.slides import SPECS

    rows = []
    for spec in SPECS:
        times = []
        for _ in range(runs):
            t0 = time.perf_counter()
            spec.build(spec.name, None) if spec.pair else spec.build(spec.name)
            times.append(time.perf_counter() - t0)
        rows.append(
            {"piece": f"build scene: {spec.name}", "median_ms": 1e3 * statistics.median(times)}
        )
    first = SPECS[0].build(SPECS[0].name, None).scene
    for what, fn in (
        ("static layer PNG of scene 1 (matplotlib)", lambda: _uncached(mpl, first)),
        (
            "display bundle PNG of scene 1 (matplotlib)",
            lambda: mpl.savefig(first, _Sink(), format="png"),
        ),
    ):
        times = []
        for _ in range(runs):
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
        rows.append({"piece": what, "median_ms": 1e3 * statistics.median(times)})
    return rows


def _uncached(mpl, scene):
    mpl._BACKGROUNDS.clear()  # pictures are kept by what they show: paint it again
    return mpl.background_png(scene)


class _Sink:
    def write(self, data):
        return len(data)

    def flush(self):
        pass


def _median_ms(values):
    return 1e3 * statistics.median(values)


def run(cold_runs: int = COLD, warm_runs: int = WARM) -> list[dict]:
    load = os.getloadavg()
    rows = []
    c = cold(cold_runs)
    for key, label in (
        ("import", "import polar2d.widgets"),
        ("deck", "deck() to its first paint"),
        ("bundle", "display bundle"),
    ):
        old, new = (_median_ms([r[key] for r in c[p]]) for p in ("old", "new"))
        rows.append({"case": f"cold: {label}", "old_ms": old, "new_ms": new, "ratio": new / old})
    first = {p: _median_ms([r["import"] + r["deck"] + r["bundle"] for r in c[p]]) for p in c}
    what = "cold: all three (the kernel's part of the first paint)"
    rows.append({"case": what, "old_ms": first["old"], "new_ms": first["new"],
                 "ratio": first["new"] / first["old"]})  # fmt: skip
    built = {p: c[p][0]["built"] for p in ("old", "new")}
    rows.append({"case": f"cold: scenes deck() builds: old {built['old']}, new {built['new']}"})
    w = warm(warm_runs)
    old, new = _median_ms(w["old"]), _median_ms(w["new"])
    rows.append(
        {
            "case": "warm: deck() to its first paint",
            "old_ms": old,
            "new_ms": new,
            "ratio": new / old,
        }
    )
    rows += [
        {"case": r["piece"], "new_ms": r["median_ms"]} for r in breakdown(max(3, warm_runs // 4))
    ]
    rows.append({"case": f"load average before: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}"})
    return rows


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: each path timed, cold and warm."""
    want = ["cold: import polar2d.widgets", "cold: deck() to its first paint",
            "cold: display bundle", "warm: deck() to its first paint"]  # fmt: skip
    return missing_rows(rows, "case", want, "old_ms") + missing_rows(rows, "case", want, "new_ms")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cold", type=int, default=COLD, help="fresh processes per path (6)")
    ap.add_argument(
        "--warm", type=int, default=WARM, help="deck() calls per path in one process (20)"
    )
    args = ap.parse_args(argv)
    rows = run(args.cold, args.warm)
    print(
        format_table(
            rows,
            "The deck's first paint in the kernel, ms: new against old (all scenes first)",
        )
    )


if __name__ == "__main__":
    main()
