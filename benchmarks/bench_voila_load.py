"""What ``make demo`` serves, under load: many viewers at once, and a storm of keys.

**Viewers.** A Voilà server serves the notebook of ``make demo`` (the Makefile's demo
target; the deck today) with its settings (``etc/voila.json``, ``etc/voila.py``). The
notebook, its app and the canvas the viewers wait for are read from the product
(:mod:`_product`), never named here. For 1, 5, 10 and 20 viewers, pages are
opened at once in headless Chromium (one context each), and each is timed from its
``goto`` to the first frame in which the app's canvas has ink (the kernel started,
the notebook ran, the widgets rendered, the first paint landed). Then the kernels'
memory is read (RSS of the server's ipykernel children, ``/proc``), the pages are
closed as a tab closes (``beforeunload`` runs: Voilà's beacon is refused, voila#1458),
and the round waits until the culler has stopped their kernels (here 10 s idle,
checked every 5 s, instead of ``make demo``'s 60 s and 15 s). Each round has a fresh
server, as a lecture does: started before the class, then everyone opens the page.

Two ways of serving: ``cold`` (a kernel starts when a page asks, the default) and
``preheat P`` (``--preheat_kernel=True --pool_size=P``: P kernels have run the notebook
before anyone asks; a used one is replaced a second later). The round starts when
the pool has run the notebook (each kernel over 120 MB, and quiet for 2 s).

**Key storm.** One viewer of the lecture slide (where t and θ share a screen); 200
arrow presses as fast as Playwright sends them (the pattern of
``tests/browser/test_held_keys.py``); how long after the last press the kernel and the
sliders show the right t and θ.

Heavy: about 10 minutes and 3 GB on two cores. Run it alone, under ``nice``:
``MPLBACKEND=Agg nice .venv/bin/python benchmarks/bench_voila_load.py
[--viewers 1,5,10,20] [--pools 0,5,20]``; ``run()`` returns the rows (``run_all.py``).
"""

from __future__ import annotations

import argparse
import asyncio
import os
import re
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
for p in (str(HERE), str(REPO)):
    if p not in sys.path:
        sys.path.insert(0, p)

import _product as P  # noqa: E402
from _common import load  # noqa: E402

from tests.browser import harness  # noqa: E402

VIEWERS = (1, 5, 10, 20)
POOLS = (0, 5, 20)  # 0: cold
CULL = ("--MappingKernelManager.cull_idle_timeout=10", "--MappingKernelManager.cull_interval=5")
PAINT_TIMEOUT_S = 300.0
#: what Voila logs when every kernel of its pool has started on the notebook
POOL_FILLED = re.compile(r"Kernel pool of .+ is filled with \d+ kernel")
#: a kernel that has run the deck's imports holds about 115 MB; a bare one about 51
READY_MB = 95.0
INKED = f"""sel => {{ const c = document.querySelector(sel);
    return !!c && ({harness.CANVAS_INK_JS})(c) > 0; }}"""


def rss_mb(pid: int) -> float:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0.0


def kernels(server) -> list[int]:
    return server._children(server.proc.pid)


def wait_kernels(server, want: int, timeout: float) -> float:
    """Seconds until the server has ``want`` kernels (or ``timeout``)."""
    t0 = time.monotonic()
    while len(kernels(server)) != want and time.monotonic() - t0 < timeout:
        time.sleep(0.5)
    return time.monotonic() - t0


def demo() -> tuple[str, str]:
    """The notebook ``make demo`` serves and its app's canvas (read from the product)."""
    return P.demo_notebook().name, P.canvas_selector(P.demo_app())


async def _viewer(browser, url: str, target: str, timeout_s: float) -> tuple[float | None, object]:
    context = await browser.new_context(viewport={"width": 1280, "height": 720})
    page = await context.new_page()
    t0 = time.perf_counter()
    try:
        await page.goto(url, wait_until="commit", timeout=timeout_s * 1e3)
        await page.wait_for_function(INKED, arg=target, timeout=timeout_s * 1e3, polling=100)
        return time.perf_counter() - t0, (context, page)
    except Exception as exc:  # noqa: BLE001 - a page that never paints is a result
        print(f"    a viewer failed: {type(exc).__name__}: {str(exc)[:120]}", flush=True)
        return None, (context, page)


async def _round(browser, server, n: int, timeout_s: float) -> tuple[list[float | None], list]:
    target = demo()[1]
    results = await asyncio.gather(
        *(_viewer(browser, server.url("/"), target, timeout_s) for _ in range(n))
    )
    return [r[0] for r in results], [r[1] for r in results]


async def _close(opened) -> None:
    for context, page in opened:
        try:
            await page.close(run_before_unload=True)
            await asyncio.sleep(0.2)
        finally:
            await context.close()


def cpu_seconds(pid: int) -> float:
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except OSError:
        return 0.0


def wait_pool(server, pool: int, timeout: float = 900.0) -> float:
    """Seconds until the pool has run the notebook: Voila's log says the pool "is
    filled" (it logs that when each kernel has started and its notebook's run has
    begun), each kernel holds more than a bare kernel (``READY_MB``: it has imported
    what the notebook imports), and then none of them has used CPU for 2 s. NaN after
    ``timeout``.

    (Since the deck builds its scenes when they are shown, a preheated kernel holds
    about 115 MB, no longer the 140 MB this wait once required, which it never reached.)
    """
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        pids = kernels(server)
        filled = POOL_FILLED.search(server.log_path.read_text(errors="replace"))
        if filled and len(pids) >= pool and all(rss_mb(p) > READY_MB for p in pids):
            before = [cpu_seconds(p) for p in pids]
            time.sleep(2.0)
            if all(cpu_seconds(p) - c < 0.1 for p, c in zip(pids, before, strict=True)):
                return time.monotonic() - t0
        else:
            time.sleep(0.5)
    return float("nan")


def one_round(pool: int, n: int, timeout_s: float = PAINT_TIMEOUT_S) -> dict:
    """A fresh server (``pool`` preheated kernels, 0: cold); ``n`` viewers open at once."""
    from playwright.async_api import async_playwright

    flags = CULL + (("--preheat_kernel=True", f"--pool_size={pool}") if pool else ())
    # room for the pool and every viewer (make demo runs at most 20 kernels at once)
    flags += (f"--DemoKernelManager.max_kernels={pool + n + pool}",)
    way = f"preheat {pool}" if pool else "cold"
    server = harness.Server("voila", harness.notebooks_dir(), notebook=demo()[0], flags=flags)
    server.start(timeout=120)
    row = {"way": way, "viewers": n}
    try:
        row["pool_ready_s"] = wait_pool(server, pool) if pool else 0.0
        idle = [rss_mb(p) for p in kernels(server)]

        async def main():
            async with async_playwright() as pw:
                browser = await pw.chromium.launch(
                    executable_path=str(harness.CHROMIUM), headless=True,
                    args=harness.CHROMIUM_ARGS,
                )  # fmt: skip
                try:
                    before = load()
                    times, opened = await _round(browser, server, n, timeout_s)
                    mem = [rss_mb(p) for p in kernels(server)]
                    ok = sorted(t for t in times if t is not None)
                    row.update(
                        painted=len(ok),
                        p50_s=statistics.median(ok) if ok else float("nan"),
                        max_s=max(ok) if ok else float("nan"),
                        kernels=len(mem),
                        mb_per_kernel=statistics.mean(mem) if mem else float("nan"),
                        idle_pool_mb=sum(idle),
                        load=f"{before} -> {load()}",
                    )
                    await _close(opened)
                finally:
                    await browser.close()

        asyncio.run(main())
        # the closed viewers' kernels go (cold, culled); a pool keeps (refills) its own
        row["culled_in_s"] = wait_kernels(server, pool, timeout=180)
        row["left_after"] = max(len(kernels(server)) - pool, 0)
    finally:
        log = Path(f"/tmp/polar2d-bench-voila-{way.replace(' ', '')}-{n}.log")
        log.write_text(server.log_path.read_text(errors="replace"))
        server.cleanup()
    print(f"  {row} (server log: {log})", flush=True)
    return row


def key_storm() -> dict:
    """One viewer, 200 fast arrow presses: when the slide shows the right t and θ."""
    from playwright.sync_api import sync_playwright

    from tests.browser import test_held_keys as held
    from tests.browser.test_held_keys import expected, settle_at, storm
    from tests.browser.test_voila import Demo

    # the lecture slide, where t and θ share one screen (the deck's scenes have one each)
    server = harness.Server(
        "voila", harness.notebooks_dir(), notebook=held.DEMO, extra={held.DEMO: held.DEMO_CELLS}
    )
    server.start(timeout=120)
    try:
        with sync_playwright() as pw:
            browser = harness.launch_browser(pw)
            try:
                d = Demo(browser, server, "1080p")
                d.reset()
                d.unfocus()
                keys, before = storm(), load()
                t0 = time.monotonic()
                for key in keys:
                    d.page.keyboard.press(key)
                pressed = time.monotonic() - t0
                settled = settle_at(d.page, d.canvas, expected(keys), quiet=2.0)
                d.close()
            finally:
                browser.close()
    finally:
        server.cleanup()
    want = expected(keys)
    return {
        "way": "key storm (the lecture slide)",
        "presses": len(keys),
        "pressed_in_s": pressed,
        "settled_after_s": settled,
        "t": want[0],
        "theta": want[1],
        "load": f"{before} -> {load()}",
    }


def run(
    viewers=VIEWERS, pools=POOLS, storm_too: bool = True, timeout_s: float = PAINT_TIMEOUT_S
) -> list[dict]:
    rows = [one_round(pool, n, timeout_s) for pool in pools for n in viewers]
    if storm_too:
        rows.append(key_storm())
        print(f"  {rows[-1]}", flush=True)
    return rows


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: a round in which a viewer's canvas never painted or
    the pool never filled, or a key storm that never settled."""
    out = []
    for r in rows:
        if "viewers" in r:
            if r.get("painted") != r["viewers"] or not r.get("p50_s", 0) > 0:
                out.append(f"{r['way']}, {r['viewers']} viewers: {r.get('painted')} painted")
            if not r.get("pool_ready_s", 0.0) >= 0:  # NaN: the pool never filled
                out.append(f"{r['way']}, {r['viewers']} viewers: the pool never filled")
        elif "presses" in r and not r.get("settled_after_s", float("nan")) >= 0:
            out.append(f"key storm: settled after {r.get('settled_after_s')}")
    return out or ([] if rows else ["no rounds ran"])


def _ints(text: str) -> tuple[int, ...]:
    return tuple(int(x) for x in text.split(",") if x.strip())


def main(argv: list[str] | None = None) -> int:
    from _common import format_table

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--viewers", type=_ints, default=VIEWERS)
    ap.add_argument("--pools", type=_ints, default=POOLS, help="pool sizes; 0 is cold")
    ap.add_argument("--no-storm", action="store_true")
    args = ap.parse_args(argv)
    problem = harness.chromium_problem()
    if problem:
        print(f"SKIPPED: {problem}")
        return 1
    print(f"load average at start: {load()}", flush=True)
    rows = run(args.viewers, args.pools, not args.no_storm)
    print(format_table([r for r in rows if "viewers" in r], title="viewers at once"))
    print(format_table([r for r in rows if "presses" in r], title="key storm"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
