"""A class on the hub: 1, 5, 10 and 20 students logging in at once, on this machine.

Each round starts a fresh class hub (what ``make hub`` runs, ``hub/launch.py``, on free
ports, its state in a temporary folder, the idle culler off) for N students, and opens
one headless Chromium with a browser context per student. All N then, at once, as a
class does when the lecturer says "log in and open lesson 1":

1. **spawn**: log in at the hub's login page; the hub starts the student's server (the
   lessons are copied into ``~/polar2d-lessons``) and JupyterLab's file browser shows
   them. Seconds from the login click. ``server_start`` is the hub's own part of it
   (its log's "took S seconds to start": the server answering), the rest is the
   browser loading JupyterLab.
2. **first paint**: open ``01_the_problem.ipynb``, wait for its kernel, Run All Cells,
   until the first app canvas has ink. Seconds from the end of 1.
3. **slider**: ArrowRight on the first ``t`` slider; seconds until its figure's pixels
   change.

``total`` is login click to the slider's changed figure. A page still saying "Your
server is starting up" a minute after the hub's log says the server is up is reloaded,
as a student would press its refresh button (``reloads``; under load the page's scripts
can miss the hub's "ready" message). A student whose step fails or
times out is a failure (its error is printed); the times are over those who finished.
Then the memory: for each student's server, the RSS and the PSS (shared pages split
among the processes that map them, so PSS adds up; ``/proc/PID/smaps_rollup``) of the
server and its kernels; and the hub with its proxy. The browser runs on the same two
cores: on a real hub it runs on the students' laptops, so these times are an upper bound
for the server side (the browser's CPU seconds are printed beside the servers').

Heavy: 20 students need about 7 GB and most of an hour on two cores. Run it alone:
``nice .venv/bin/python benchmarks/bench_hub.py [--students 1,5,10,20]``; ``run()``
returns the rows.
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

from _common import load  # noqa: E402

from tests.browser import harness, hub_harness  # noqa: E402

STUDENTS = (1, 5, 10, 20)
LESSON = "polar2d-lessons/01_the_problem.ipynb"
STEP_TIMEOUT_S = 1200.0
PENDING_S = 60.0  # "your server is starting" this long after the hub says it is up
INKED_JS = f"""() => [...document.querySelectorAll('canvas.p2-canvas')]
    .some(c => ({harness.CANVAS_INK_JS})(c) > 0)"""


def _status_kb(pid: int, field: str) -> int:
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith(field + ":"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0


def pss_kb(pid: int) -> int:
    try:
        for line in Path(f"/proc/{pid}/smaps_rollup").read_text().splitlines():
            if line.startswith("Pss:"):
                return int(line.split()[1])
    except OSError:
        pass
    return 0


def cpu_s(pid: int) -> float:
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except OSError:
        return 0.0


def memory(hub) -> dict:
    """MB per student (server + kernels: RSS and PSS), and the hub's own processes."""
    procs = hub.processes()
    per_user: dict[str, list[int]] = {}
    for pid in procs:
        if "jupyterhub-singleuser" in hub_harness.command_line(pid):
            try:
                home = os.readlink(f"/proc/{pid}/cwd")
            except OSError:
                continue
            tree = [pid, *hub_harness.launch.descendants(pid)]
            per_user[Path(home).name] = tree
    servers = {p for tree in per_user.values() for p in tree}
    rest = [p for p in procs if p not in servers]
    rss = [sum(_status_kb(p, "VmRSS") for p in tree) / 1024 for tree in per_user.values()]
    pss = [sum(pss_kb(p) for p in tree) / 1024 for tree in per_user.values()]
    kernels = [
        sum("ipykernel" in hub_harness.command_line(p) for p in tree) for tree in per_user.values()
    ]
    return {
        "servers": len(per_user),
        "kernels": sum(kernels),
        "rss_mb_per_student": statistics.mean(rss) if rss else float("nan"),
        "pss_mb_per_student": statistics.mean(pss) if pss else float("nan"),
        "pss_mb_max": max(pss) if pss else float("nan"),
        "hub_proxy_pss_mb": sum(pss_kb(p) for p in rest) / 1024,
        "server_cpu_s": sum(cpu_s(p) for p in servers),
    }


async def _run_all_cells(page) -> None:
    for _ in range(3):
        await page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).click()
        item = page.locator('.lm-Menu-item[data-command="runmenu:run-all"]')
        await item.wait_for(state="visible")
        if "lm-mod-disabled" not in (await item.get_attribute("class") or ""):
            await item.click()
            return
        await page.keyboard.press("Escape")
        await page.wait_for_timeout(1000)
    raise RuntimeError("Run All Cells stayed disabled")


async def _student(browser, hub, name: str) -> dict:
    context = await browser.new_context(viewport={"width": 1280, "height": 900})
    page = await context.new_page()
    page.set_default_timeout(STEP_TIMEOUT_S * 1e3)
    row: dict = {"name": name, "reloads": 0}
    console: list[str] = []
    page.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
    step = "login"
    try:
        await page.goto(hub.base + "/hub/login", wait_until="domcontentloaded")
        await page.fill("#username_input", name)
        await page.fill("#password_input", hub.password)
        t0 = time.perf_counter()
        await page.click("#login_submit")
        step = "spawn"
        while True:
            try:
                await page.wait_for_url(f"**/user/{name}/lab**", timeout=PENDING_S * 1e3)
                break
            except Exception:
                if time.perf_counter() - t0 > STEP_TIMEOUT_S:
                    raise
                # the hub says the server is up, the page still says "starting": as a
                # student would, press the page's refresh (see docs/performance.md)
                if "spawn-pending" in page.url and f"User {name} took" in hub.log_text():
                    row["reloads"] += 1
                    try:
                        await page.reload(wait_until="domcontentloaded")
                    except Exception:  # noqa: BLE001 - the page's own refresh came first
                        pass
        await page.wait_for_selector(".jp-DirListing-item")
        t1 = time.perf_counter()
        row["spawn_s"] = t1 - t0
        step = "open lesson 1"
        await page.goto(
            f"{hub.base}/user/{name}/lab/workspaces/bench/tree/{LESSON}",
            wait_until="domcontentloaded",
        )
        await page.wait_for_function(harness.KERNEL_IDLE_JS, polling=250)
        step = "run lesson 1"
        await _run_all_cells(page)
        await page.wait_for_function(INKED_JS, polling=250)
        t2 = time.perf_counter()
        row["first_paint_s"] = t2 - t1
        step = "slider"
        # wait for the first t slider's figure to hold still, then move the slider
        slider = page.locator(".p2-t .noUi-handle").first
        await slider.wait_for(state="visible")
        app = page.locator(
            "xpath=//*[contains(concat(' ', normalize-space(@class), ' '), ' p2-t ')]"
            "/ancestor::div[.//canvas[contains(concat(' ', normalize-space(@class), ' '),"
            " ' p2-canvas ')]][1]"
        ).first
        canvas = app.locator("canvas.p2-interp-figure, canvas.p2-canvas").first
        before, still = await canvas.evaluate(harness.CANVAS_HASH_JS), time.perf_counter()
        while time.perf_counter() - still < 1.0:
            await asyncio.sleep(0.2)
            now = await canvas.evaluate(harness.CANVAS_HASH_JS)
            if now != before:
                before, still = now, time.perf_counter()
        await slider.focus()
        t3 = time.perf_counter()
        await slider.press("ArrowRight")
        while await canvas.evaluate(harness.CANVAS_HASH_JS) == before:
            if time.perf_counter() - t3 > 120:
                raise TimeoutError("the figure did not change in 120 s")
            await asyncio.sleep(0.05)
        t4 = time.perf_counter()
        row["slider_s"] = t4 - t3
        row["total_s"] = (t2 - t0) + (t4 - t3)
        row["ok"] = True
    except Exception as exc:  # noqa: BLE001 - a student who does not get there is a result
        row["ok"] = False
        row["failed_at"] = step
        print(f"    {name} failed at {step}: {type(exc).__name__}: {str(exc)[:160]}", flush=True)
    if console and (not row["ok"] or row["reloads"]):
        print(f"    {name}'s console: " + " | ".join(c[:200] for c in console[:5]), flush=True)
    row["context"] = context
    return row


STARTED = re.compile(r"User (\S+) took ([\d.]+) seconds to start")


def server_starts(log: str) -> list[float]:
    """The hub's own "User NAME took S seconds to start" (spawn to server answering).

    >>> server_starts("[I ...] User s01 took 25.991 seconds to start")
    [25.991]
    """
    return [float(m.group(2)) for m in STARTED.finditer(log)]


def _p50_max(rows: list[dict], key: str) -> tuple[float, float]:
    xs = [r[key] for r in rows if key in r and r.get("ok")]
    return (statistics.median(xs), max(xs)) if xs else (float("nan"), float("nan"))


def one_round(n: int) -> dict:
    from playwright.async_api import async_playwright

    names = [f"s{i:02d}" for i in range(1, n + 1)]
    hub = hub_harness.ClassHub(names, env={"HUB_CULL_IDLE": "0"})
    hub.start(timeout=300)
    out: dict = {"students": n}
    try:

        async def main():
            async with async_playwright() as pw:
                browser = await pw.chromium.launch(
                    executable_path=str(harness.CHROMIUM), headless=True,
                    args=harness.CHROMIUM_ARGS,
                )  # fmt: skip
                try:
                    before = load()
                    t0 = time.perf_counter()
                    rows = await asyncio.gather(*(_student(browser, hub, s) for s in names))
                    out["round_s"] = time.perf_counter() - t0
                    out["load"] = f"{before} -> {load()}"
                    out.update(memory(hub))
                    out["browser_cpu_s"] = sum(
                        cpu_s(p)
                        for p in hub_harness.launch.descendants(os.getpid())
                        if "chrom" in hub_harness.command_line(p)
                    )
                    for r in rows:
                        await r.pop("context").close()
                finally:
                    await browser.close()
            return rows

        rows = asyncio.run(main())
        ok = [r for r in rows if r["ok"]]
        out["ok"] = len(ok)
        out["failed"] = n - len(ok)
        out["reloads"] = sum(r["reloads"] for r in rows)
        for key in ("spawn_s", "first_paint_s", "slider_s", "total_s"):
            p50, mx = _p50_max(rows, key)
            out[f"{key[:-2]}_p50_s"], out[f"{key[:-2]}_max_s"] = p50, mx
        started = server_starts(hub.log_text())
        out["server_start_p50_s"] = statistics.median(started) if started else float("nan")
        out["server_start_max_s"] = max(started) if started else float("nan")
        fails = [f"{r['name']}@{r['failed_at']}" for r in rows if not r["ok"]]
        out["failures"] = ", ".join(fails)
    finally:
        log = Path(f"/tmp/polar2d-bench-hub-{n}.log")
        log.write_text(hub.log_text())
        hub.cleanup()
    print(f"  {out} (hub log: {log})", flush=True)
    return out


def run(students=STUDENTS) -> list[dict]:
    return [one_round(n) for n in students]


def problems(rows: list[dict]) -> list[str]:
    """What is not a measurement: a round in which a student never moved lesson 1's
    slider (never logged in, spawned, painted), or no round at all."""
    out = [
        f"{r['students']} students: {r.get('failed')} failed ({r.get('failures', '')})"
        for r in rows
        if r.get("failed") or not r.get("total_p50_s", 0) > 0
    ]
    return out or ([] if rows else ["no rounds ran"])


def main(argv: list[str] | None = None) -> int:
    from _common import format_table

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--students", type=lambda t: tuple(int(x) for x in t.split(",")), default=STUDENTS
    )
    args = ap.parse_args(argv)
    problem = harness.chromium_problem() or hub_harness.hub_problem()
    if problem:
        print(f"SKIPPED: {problem}")
        return 1
    print(f"load average at start: {load()} ({os.cpu_count()} cores)", flush=True)
    rows = run(args.students)
    print(format_table(rows, title="students at once on the class hub"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
