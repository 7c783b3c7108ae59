"""A class on the hub, as its students and its lecturer use it, in headless Chromium.

One hub for the module: what ``make hub`` runs (``hub/launch.py``), on free ports, for
two students and the lecturer, each logged in at the hub's login page in a browser
context of their own.

- Each student finds the eight lessons in ``~/polar2d-lessons``, opens lesson 1, runs
  it and moves its sliders (the checks of ``test_lab.py``).
- The lecturer opens the deck as a Voila page from their own server; a student cannot.
- The hand-in goes round nbgrader's exchange, each step run by the user whose step it
  is, in a terminal of their own server: the lecturer releases ``polar_handin``; both
  students fetch it; one fills it in (the reference answers, saved through her server's
  contents API as the notebook editor saves it), the other hands in the release as it
  came; the lecturer collects, autogrades, makes and releases the feedback; each student
  fetches their feedback and reads it in the browser: full marks, and zero.
- A student's edited lesson survives a second spawn.
- Ctrl-C stops the hub, and none of the processes it had started is left.
"""

from __future__ import annotations

import json
import re

import pytest

from . import harness, hub_harness
from .conftest import skip_or_fail

pytestmark = pytest.mark.browser

STUDENTS = ["ada", "alan"]
LECTURER = "lecturer"
LESSONS = harness.notebook_names()
LESSON_1 = "polar2d-lessons/01_the_problem.ipynb"
DECK = "voila/render/polar2d-lessons/06_lecture_demo.ipynb"
HANDIN = "polar_handin"
SOURCE = harness.REPO / "course" / "source" / HANDIN / f"{HANDIN}.ipynb"


@pytest.fixture(scope="module")
def hub(browser):
    problem = hub_harness.hub_problem()
    if problem:
        skip_or_fail(problem)
    h = hub_harness.ClassHub(STUDENTS)
    try:
        h.start()
        print(f"\nclass hub up in {h.started_in:.1f}s at {h.base} ({h.dir})")
        yield h
    finally:
        h.cleanup()


class User:
    """One user, logged in, in a browser context of their own."""

    def __init__(self, browser, hub, name):
        self.name = name
        self.hub = hub
        self.context = browser.new_context(viewport={"width": 1400, "height": 1100})
        self.page = self.context.new_page()
        self.page.set_default_timeout(60_000)
        self.page.console = harness.ConsoleLog(self.page)
        self.server = hub.server(name)
        self.logged_in_in = hub_harness.login(self.page, hub, name)

    def sh(self, command: str, timeout: float = 240.0) -> str:
        """Run ``command`` in a terminal of this user's server; it must succeed."""
        code, out = hub_harness.run_in_terminal(
            self.context, self.hub, self.name, command, timeout
        )
        print(f"{self.name}$ {command}  -> {code}")
        assert code == 0, f"{self.name}$ {command} failed ({code}):\n{out[-3000:]}"
        return out

    def api(self, method: str, path: str, body=None):
        return hub_harness.server_api(self.context, self.hub, self.name, method, path, body)

    def save(self, path: str, notebook: dict) -> None:
        """Save ``notebook`` at ``path`` of the home, as JupyterLab's editor saves it."""
        self.api("PUT", f"api/contents/{path}", {"type": "notebook", "format": "json",
                                                  "content": notebook})  # fmt: skip


@pytest.fixture(scope="module")
def users(browser, hub):
    made = {}
    try:
        for name in [*STUDENTS, LECTURER]:
            made[name] = User(browser, hub, name)
            print(f"{name}: logged in and in JupyterLab in {made[name].logged_in_in:.1f}s")
        yield made
    finally:
        for u in made.values():
            u.context.close()


def lessons_in_home(user) -> list[str]:
    listing = user.api("GET", "api/contents/polar2d-lessons")
    return sorted(c["name"] for c in listing["content"] if c["name"].endswith(".ipynb"))


@pytest.mark.parametrize("student", STUDENTS)
def test_a_student_finds_the_lessons_and_moves_lesson_1s_slider(users, hub, shots, student):
    u = users[student]
    page = u.page
    assert lessons_in_home(u) == LESSONS
    assert (hub.home(student) / "polar2d-lessons").is_dir()
    # what the file browser shows after login (the hub's default URL is the folder)
    page.goto(u.server.url("/lab/tree/polar2d-lessons"), wait_until="domcontentloaded")
    page.wait_for_selector(".jp-DirListing-item", timeout=120_000)
    shown = page.locator(".jp-DirListing-itemText").all_inner_texts()
    assert [n for n in LESSONS if n not in shown] == [], shown
    page.screenshot(path=str(shots / f"hub-{student}-lessons.png"))

    harness.open_lab_notebook(page, u.server, LESSON_1, timeout=180_000)
    harness.run_all_cells(page, timeout=240_000)
    problems = harness.page_problems(page)
    assert not problems, problems
    moved = harness.check_every_slider(page)
    print(f"{student}: lesson 1 ran; {moved} sliders moved their figures")
    assert moved >= 1
    page.screenshot(path=str(shots / f"hub-{student}-lesson1.png"))
    assert not page.console.widget_errors(), page.console.errors


def test_the_deck_is_the_lecturers_own_page(users, hub, browser, shots):
    lecturer = users[LECTURER].page
    lecturer.goto(f"{hub.base}/user/{LECTURER}/{DECK}", wait_until="domcontentloaded")
    harness.wait_canvases_painted(lecturer, "canvas.p2-deck-figure", timeout=180_000)
    lecturer.screenshot(path=str(shots / "hub-lecturer-deck.png"))
    assert "def " not in lecturer.locator("body").inner_text()  # no code shown
    # the presenter's keys work, with nothing focused
    canvas = lecturer.locator("canvas.p2-deck-figure").first
    before = harness.wait_pixels_stable(canvas)
    lecturer.evaluate("() => document.activeElement && document.activeElement.blur()")
    lecturer.keyboard.press("PageDown")
    assert harness.wait_pixels_change(canvas, before) != before, "PageDown did not step the deck"
    assert not lecturer.console.widget_errors(), lecturer.console.errors
    # a student asking for the lecturer's page gets no deck
    ada = users["ada"].page
    r = ada.goto(f"{hub.base}/user/{LECTURER}/{DECK}", wait_until="domcontentloaded")
    assert r.status == 403, (r.status, ada.url)
    assert "403" in ada.locator("body").inner_text()
    ada.screenshot(path=str(shots / "hub-ada-asks-for-the-deck.png"))
    assert ada.locator("canvas.p2-deck-figure").count() == 0
    # nor does someone who has not logged in: the hub asks them to
    context = browser.new_context()
    try:
        page = context.new_page()
        page.goto(f"{hub.base}/user/{LECTURER}/{DECK}", wait_until="domcontentloaded")
        assert "/hub/login" in page.url, page.url
        assert page.locator("canvas.p2-deck-figure").count() == 0
    finally:
        context.close()


def test_only_the_lecturer_has_the_formgrader(users):
    assert users[LECTURER].api("GET", "formgrader/api/assignments") is not None
    with pytest.raises(RuntimeError, match="HTTP 404"):
        users["ada"].api("GET", "formgrader/api/assignments")


def filled_in(released: dict, student: str) -> dict:
    """The released notebook with the reference answers typed into its answer cells."""
    source = json.loads(SOURCE.read_text(encoding="utf-8"))
    answers = {}
    for cell in source["cells"]:
        meta = cell["metadata"].get("nbgrader", {})
        if meta.get("solution") and cell["cell_type"] == "code":
            text = "".join(cell["source"])
            body = text.split("### BEGIN SOLUTION\n", 1)[1].split("### END SOLUTION", 1)[0]
            answers[meta["grade_id"]] = body
    answers["student_id"] = f'STUDENT_ID = "{student}"\n'
    nb = json.loads(json.dumps(released))
    filled = 0
    for cell in nb["cells"]:
        grade_id = cell["metadata"].get("nbgrader", {}).get("grade_id")
        if grade_id in answers:
            cell["source"] = answers[grade_id]
            filled += 1
    assert filled == len(answers), f"filled {filled} of {len(answers)} answer cells"
    return nb


SCORE = re.compile(r"Score:\s*([\d.]+)\s*/\s*([\d.]+)")


@pytest.mark.asks_another_machine
def test_the_hand_in_goes_round_the_exchange(users, hub, shots):
    """The whole hand-in, lecturer to students and back, through the hub's exchange.

    The one thing that leaves the machine is nbgrader's feedback page asking cdnjs for
    MathJax 2 (its template's, docs/hub.md says so): offline, its formulas stay TeX."""
    before = len(harness.OUTSIDE)
    lecturer, ada, alan = users[LECTURER], users["ada"], users["alan"]
    # the lecturer's course folder was copied from course/ at the first spawn
    assert (hub.home(LECTURER) / "course" / "source" / HANDIN / f"{HANDIN}.ipynb").is_file()
    lecturer.sh(f"cd ~/course && nbgrader generate_assignment {HANDIN} --force")
    lecturer.sh(f"cd ~/course && nbgrader release_assignment {HANDIN} --force")

    for student in (ada, alan):
        out = student.sh("nbgrader list")
        assert HANDIN in out
        student.sh(f"nbgrader fetch_assignment {HANDIN}")
        assert (hub.home(student.name) / HANDIN / f"{HANDIN}.ipynb").is_file()
    # ada fills it in and saves it, as the notebook editor saves (the contents API)
    path = f"{HANDIN}/{HANDIN}.ipynb"
    ada.save(path, filled_in(ada.api("GET", f"api/contents/{path}")["content"], "ada"))
    for student in (ada, alan):
        student.sh(f"nbgrader submit {HANDIN}")

    lecturer.sh(f"cd ~/course && nbgrader collect {HANDIN}")
    submitted = sorted(p.name for p in (hub.home(LECTURER) / "course" / "submitted").iterdir())
    assert submitted == sorted(STUDENTS)  # under the hub's names, not the Unix user's
    lecturer.sh(f"cd ~/course && nbgrader autograde {HANDIN}", timeout=600)
    lecturer.sh(f"cd ~/course && nbgrader generate_feedback {HANDIN}")
    lecturer.sh(f"cd ~/course && nbgrader release_feedback {HANDIN}")

    scores = {}
    for student in (ada, alan):
        student.sh(f"nbgrader fetch_feedback {HANDIN}")
        folder = student.api("GET", f"api/contents/{HANDIN}/feedback")["content"]
        assert len(folder) == 1, folder  # one submission, one feedback
        stamp = folder[0]["name"]
        page = student.page
        page.goto(
            student.server.url(f"/files/{HANDIN}/feedback/{stamp}/{HANDIN}.html"),
            wait_until="domcontentloaded",
        )
        text = page.locator("body").inner_text()
        page.screenshot(path=str(shots / f"hub-{student.name}-feedback.png"))
        m = SCORE.search(text)
        assert m, text[:500]
        scores[student.name] = (float(m.group(1)), float(m.group(2)))
        # nobody else's feedback reached this student
        got = hub.home(student.name) / HANDIN / "feedback"
        assert [p.name for p in got.iterdir()] == [stamp]
    print(f"scores: {scores}")
    outside = harness.OUTSIDE[before:]
    assert all(
        "/feedback/" in url and " <- https://cdnjs.cloudflare.com/ajax/libs/mathjax/" in url
        for url in outside
    ), outside
    (ada_got, full), (alan_got, _) = scores["ada"], scores["alan"]
    assert full > 0 and ada_got == full
    assert alan_got == 0


def test_a_students_memory_is_limited(users):
    out = users["alan"].sh(
        "python -c \"import resource; print('limit', resource.getrlimit(resource.RLIMIT_AS)[0])"
        "\"; python -c 'bytearray(3 * 2**30)' 2>&1 | tail -1"
    )
    assert f"limit {2 * 1024**3}" in out
    assert "MemoryError" in out


def test_an_edited_lesson_survives_a_second_spawn(users, hub):
    ada = users["ada"]
    page = ada.page
    lesson = ada.api("GET", f"api/contents/{LESSON_1}")
    note = "# ada's own note: the blend loses area"
    lesson["content"]["cells"][0]["source"] = note
    ada.save(LESSON_1, lesson["content"])
    # Stop My Server, then Start My Server, from the hub's home page
    page.goto(hub.base + "/hub/home", wait_until="domcontentloaded")
    page.click("#stop")
    # the button says "My Server" and is disabled until the server has stopped
    page.wait_for_selector("#start:not([disabled])", timeout=120_000)
    assert "Start" in page.locator("#start").inner_text()
    page.click("#start")
    page.wait_for_url("**/user/ada/lab**", timeout=300_000)
    page.wait_for_selector(".jp-DirListing-item", timeout=120_000)
    again = ada.api("GET", f"api/contents/{LESSON_1}")
    assert again["content"]["cells"][0]["source"] == note
    assert lessons_in_home(ada) == LESSONS
    assert "1 left as the user changed them (01_the_problem.ipynb)" in hub.log_text()


def test_ctrl_c_stops_the_hub_and_leaves_no_process(hub, users):
    users["alan"].api("POST", "api/kernels", {"name": "python3"})  # a kernel left running
    before, left = hub.interrupt()
    kinds = " ".join(before.values())
    # the stop had something to stop: the proxy, the culler, servers, kernels
    for kind in ("jupyterhub", "configurable-http-proxy", "jupyterhub_idle_culler",
                 "jupyterhub-singleuser", "ipykernel"):  # fmt: skip
        assert kind in kinds, f"no {kind} process was running before the stop: {kinds}"
    assert left == {}, left
    assert hub.proc.returncode == 0, hub.log_tail()
    # the hub stopped them itself: the launcher had nothing left to stop
    assert "left running" not in hub.log_text()
    assert not any(hub_harness.launch.port_taken(hub.port + k) for k in range(3))
