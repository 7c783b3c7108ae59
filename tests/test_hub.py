"""The class hub's parts without a browser (``hub/``; the browser test is
``tests/browser/test_hub.py``).

Fast: the material a spawn copies (never over a student's edit), the class list and the
settings, the configuration they make, nbgrader's and Jupyter's settings for each role,
the launcher's checks and its sweep of what a hub leaves behind, ``make hub`` without a
password. Marked ``slow`` (they start a hub): ``HUB_PASSWORD=... make hub`` then Ctrl-C
leaves no process; the idle culler stops an idle server.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HUB = ROOT / "hub"
sys.path.insert(0, str(HUB))

import launch  # noqa: E402
import material  # noqa: E402
import polar2d_hub as ph  # noqa: E402
import singleuser  # noqa: E402

SLOW = pytest.mark.slow


# -- the material ---------------------------------------------------------------------


def test_the_first_sync_copies_everything_and_records_it(tmp_path):
    got = material.sync(tmp_path / "l", {"a.ipynb": b"A", "sub/b.ipynb": b"B"})
    assert got.copied == ["a.ipynb", "sub/b.ipynb"] and not got.kept
    assert (tmp_path / "l" / "sub" / "b.ipynb").read_bytes() == b"B"
    manifest = json.loads((tmp_path / "l" / material.MANIFEST).read_text())
    assert manifest["files"]["a.ipynb"] == material.digest(b"A")
    # nothing but the material and the manifest (no temporary file left)
    assert sorted(p.name for p in (tmp_path / "l").iterdir()) == [
        material.MANIFEST,
        "a.ipynb",
        "sub",
    ]


def test_a_students_edit_is_never_overwritten(tmp_path):
    d = tmp_path / "l"
    material.sync(d, {"a.ipynb": b"v1"})
    (d / "a.ipynb").write_bytes(b"my work")
    for course in (b"v1", b"v2"):  # the same lesson, then a newer one
        got = material.sync(d, {"a.ipynb": course})
        assert got.kept == ["a.ipynb"] and not got.updated
        assert (d / "a.ipynb").read_bytes() == b"my work"


def test_an_unchanged_lesson_gets_the_courses_newer_version(tmp_path):
    d = tmp_path / "l"
    material.sync(d, {"a.ipynb": b"v1"})
    got = material.sync(d, {"a.ipynb": b"v2"})
    assert got.updated == ["a.ipynb"]
    assert (d / "a.ipynb").read_bytes() == b"v2"
    # and the one after that too: the manifest followed
    assert material.sync(d, {"a.ipynb": b"v3"}).updated == ["a.ipynb"]


def test_an_added_lesson_appears_and_a_deleted_one_comes_back(tmp_path):
    d = tmp_path / "l"
    material.sync(d, {"a.ipynb": b"A", "b.ipynb": b"B"})
    (d / "b.ipynb").unlink()
    got = material.sync(d, {"a.ipynb": b"A", "b.ipynb": b"B", "c.ipynb": b"C"})
    assert got.copied == ["b.ipynb", "c.ipynb"] and got.current == ["a.ipynb"]


def test_a_file_made_under_a_lessons_name_is_the_students(tmp_path):
    d = tmp_path / "l"
    d.mkdir()
    (d / "a.ipynb").write_bytes(b"mine, before any sync")
    assert material.sync(d, {"a.ipynb": b"A"}).kept == ["a.ipynb"]
    assert (d / "a.ipynb").read_bytes() == b"mine, before any sync"


def test_links_and_folders_in_a_lessons_place_are_left_alone(tmp_path):
    outside = tmp_path / "outside.txt"
    outside.write_bytes(b"not the course's")
    d = tmp_path / "l"
    d.mkdir()
    (d / "a.ipynb").symlink_to(outside)
    (d / "b.ipynb").mkdir()
    (d / "sub").symlink_to(tmp_path)  # a folder on the way is a link
    got = material.sync(d, {"a.ipynb": b"A", "b.ipynb": b"B", "sub/c.ipynb": b"C"})
    assert got.kept == ["a.ipynb", "b.ipynb", "sub/c.ipynb"]
    assert outside.read_bytes() == b"not the course's"
    assert not (tmp_path / "c.ipynb").exists()


def test_a_damaged_manifest_keeps_every_changed_file(tmp_path):
    d = tmp_path / "l"
    material.sync(d, {"a.ipynb": b"v1"})
    (d / material.MANIFEST).write_text("{not json")
    got = material.sync(d, {"a.ipynb": b"v2"})  # cannot tell "unchanged" from "edited"
    assert got.kept == ["a.ipynb"] and (d / "a.ipynb").read_bytes() == b"v1"


@pytest.mark.parametrize("name", ["../escape.ipynb", "/abs.ipynb", ""])
def test_a_path_outside_the_folder_is_refused(tmp_path, name):
    with pytest.raises(ValueError, match="relative path inside the folder"):
        material.sync(tmp_path / "l", {name: b"x"})


def test_folder_files_leaves_out_what_nbgrader_makes(tmp_path):
    for rel in (
        "nbgrader_config.py",
        "source/polar_handin/polar_handin.ipynb",
        "release/polar_handin/polar_handin.ipynb",
        "submitted/ada/polar_handin/polar_handin.ipynb",
        "gradebook.db",
        "source/polar_handin/__pycache__/x.pyc",
        ".hidden",
    ):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).write_bytes(b"x")
    assert sorted(material.folder_files(tmp_path)) == [
        "nbgrader_config.py",
        "source/polar_handin/polar_handin.ipynb",
    ]


def test_a_spawn_copies_polar2ds_lessons_and_the_lecturer_gets_the_course(tmp_path, monkeypatch):
    from polar2d.cli_lessons import lesson_files

    monkeypatch.delenv("POLAR2D_LESSONS", raising=False)
    monkeypatch.delenv("POLAR2D_COURSE", raising=False)
    student = tmp_path / "ada"
    lines = singleuser.bring_up_to_date(student)
    names = sorted(p.name for p in (student / "polar2d-lessons").glob("*.ipynb"))
    assert names == [f.name for f in lesson_files()] and len(names) == 8
    assert not (student / "course").exists()  # the course is the lecturer's
    assert lines == ["~/polar2d-lessons: 8 copied"]

    monkeypatch.setenv("POLAR2D_COURSE", str(ROOT / "course"))
    lecturer = tmp_path / "lecturer"
    singleuser.bring_up_to_date(lecturer)
    course = lecturer / "course"
    assert (course / "nbgrader_config.py").read_bytes() == (
        ROOT / "course" / "nbgrader_config.py"
    ).read_bytes()
    assert (course / "source" / "polar_handin" / "polar_handin.ipynb").is_file()


def test_lessons_the_course_adds_reach_the_next_spawn(tmp_path, monkeypatch):
    lessons = tmp_path / "course-lessons"
    lessons.mkdir()
    (lessons / "01_a.ipynb").write_text("{}")
    monkeypatch.setenv("POLAR2D_LESSONS", str(lessons))
    home = tmp_path / "ada"
    singleuser.bring_up_to_date(home)
    (lessons / "02_b.ipynb").write_text("{}")
    assert singleuser.bring_up_to_date(home) == ["~/polar2d-lessons: 1 copied, 1 already current"]
    assert sorted(p.name for p in (home / "polar2d-lessons").glob("*.ipynb")) == [
        "01_a.ipynb",
        "02_b.ipynb",
    ]


@SLOW
def test_the_server_starts_when_the_material_cannot_be_copied(tmp_path):
    # no lessons where POLAR2D_LESSONS points: the log says so, and Jupyter still starts
    env = dict(os.environ, HOME=str(tmp_path), POLAR2D_LESSONS=str(tmp_path / "none"))
    run = subprocess.run(
        [sys.executable, str(HUB / "singleuser.py"), "--version"],
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert "the course material could not be brought up to date" in run.stderr
    assert "no lessons found" in run.stderr
    assert run.returncode == 0 and run.stdout.strip()[0].isdigit(), run  # the server's version


# -- the class and the settings --------------------------------------------------------


def test_the_class_list(tmp_path):
    f = tmp_path / "class.txt"
    f.write_text("# a comment\nAda\n\n  alan  # trailing comment\nada\ngrace.h\n")
    assert ph.read_class_list(f) == ["ada", "alan", "grace.h"]


@pytest.mark.parametrize("bad", ["ada lovelace", "../x", "-x", "ü", "a" * 65])
def test_a_name_the_hub_cannot_use_is_refused_with_its_line(tmp_path, bad):
    f = tmp_path / "class.txt"
    f.write_text(f"ada\n{bad}\n")
    with pytest.raises(ph.HubConfigError, match=r"class.txt, line 2: "):
        ph.read_class_list(f)


def test_the_shipped_class_list_reads():
    names = ph.read_class_list(HUB / "class.txt")
    assert names and ph.LECTURER not in names


ENV = {"HUB_PASSWORD": "class-password"}


@pytest.mark.parametrize(
    "env, message",
    [
        ({}, "set HUB_PASSWORD"),
        ({"HUB_PASSWORD": "short"}, "at least 8 characters"),
        ({**ENV, "HUB_PORT": "eighty"}, "HUB_PORT must be a whole number"),
        ({**ENV, "HUB_PORT": "65535"}, "HUB_PORT must be a whole number"),
        ({**ENV, "HUB_MEM_LIMIT": "lots"}, "HUB_MEM_LIMIT must be a size"),
        ({**ENV, "HUB_CULL_IDLE": "-1"}, "HUB_CULL_IDLE must be a whole number"),
        ({**ENV, "HUB_LESSONS": "/nonexistent/lessons"}, "is not a folder"),
        ({**ENV, "HUB_CLASS": "/nonexistent/class.txt"}, "cannot read the class list"),
    ],
)
def test_a_bad_setting_is_refused_in_one_line(env, message):
    with pytest.raises(ph.HubConfigError, match=message) as err:
        ph.Settings.from_environ(env)
    assert "\n" not in str(err.value)


def test_the_defaults():
    s = ph.Settings.from_environ(ENV)
    assert s.port == 8000 and s.cull_idle == 3600 and s.mem_limit == 2 * 1024**3
    assert s.hub_dir == ROOT / ".hub" and s.users[-1] == ph.LECTURER
    assert s.users.count(ph.LECTURER) == 1


def configured(tmp_path, **env):
    from traitlets.config import Config

    s = ph.Settings.from_environ({**ENV, "HUB_DIR": str(tmp_path / "state"), **env})
    c = Config()
    ph.configure(c, s)
    return c, s


def test_the_hub_listens_on_localhost_and_keeps_its_state_in_its_folder(tmp_path):
    pytest.importorskip("jupyterhub")
    c, s = configured(tmp_path, HUB_PORT="8123")
    assert c.JupyterHub.ip == c.JupyterHub.hub_ip == "127.0.0.1"
    assert (c.JupyterHub.port, c.JupyterHub.hub_port) == (8123, 8125)
    assert c.ConfigurableHTTPProxy.api_url == "http://127.0.0.1:8124"
    state = str(tmp_path / "state")
    assert c.JupyterHub.db_url == f"sqlite:///{state}/jupyterhub.sqlite"
    assert c.JupyterHub.cookie_secret_file.startswith(state)
    assert c.ConfigurableHTTPProxy.command == [str(ph.PROXY)]
    assert ph.PROXY == HUB / "node_modules" / ".bin" / "configurable-http-proxy"
    assert c.Authenticator.allowed_users == {*s.students, "lecturer"}
    assert c.SharedPasswordAuthenticator.user_password == "class-password"
    assert c.ClassSpawner.home_dir_template == f"{state}/home/{{username}}"


IGNORED = (".hub/jupyterhub.sqlite", ".hub/jupyterhub_cookie_secret", "hub/node_modules/.bin/x")


def test_the_default_state_folder_is_ignored_by_git():
    run = subprocess.run(
        ["git", "check-ignore", *IGNORED],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    if run.returncode == 128:
        pytest.skip("not a git checkout")
    assert run.returncode == 0 and len(run.stdout.split()) == 3, run


def test_the_culler_is_a_service_of_the_hub(tmp_path):
    pytest.importorskip("jupyterhub")
    c, _ = configured(tmp_path, HUB_CULL_IDLE="1200")
    (service,) = c.JupyterHub.services
    assert service["command"][1:3] == ["-m", "jupyterhub_idle_culler"]
    assert "--timeout=1200" in service["command"] and "--cull-every=200" in service["command"]
    (culler_role,) = c.JupyterHub.load_roles
    assert "delete:servers" in culler_role["scopes"] and culler_role["services"] == ["idle-culler"]
    c, _ = configured(tmp_path, HUB_CULL_IDLE="0")
    assert "services" not in c.JupyterHub


def jupyter_config(name: str, env: dict[str, str]):
    """Run ``hub/jupyter/<name>`` as Jupyter does, with ``env``; the config it makes."""
    from traitlets.config import Config

    c = Config()
    with pytest.MonkeyPatch.context() as mp:
        # JUPYTER_PATH too: the server's config adds the page template's folder to it
        for var in ("POLAR2D_ROLE", "JUPYTERHUB_USER", "POLAR2D_EXCHANGE", "JUPYTER_PATH"):
            mp.delenv(var, raising=False)
        for k, v in env.items():
            mp.setenv(k, v)
        path = HUB / "jupyter" / name
        scope = {"get_config": lambda: c, "__file__": str(path)}  # as traitlets runs it
        exec(compile(path.read_text(), str(path), "exec"), scope)
    return c


def test_nbgrader_hands_in_under_the_hub_name_and_the_lecturer_grades_in_course():
    ex = "/srv/exchange"
    student = jupyter_config(
        "nbgrader_config.py",
        {"POLAR2D_ROLE": "student", "JUPYTERHUB_USER": "ada", "POLAR2D_EXCHANGE": ex},
    )
    assert student.CourseDirectory.student_id == "ada"
    assert student.Exchange.root == ex and student.CourseDirectory.course_id == "polar2d"
    assert "root" not in student.CourseDirectory
    lecturer = jupyter_config(
        "nbgrader_config.py",
        {"POLAR2D_ROLE": "lecturer", "JUPYTERHUB_USER": "lecturer", "POLAR2D_EXCHANGE": ex},
    )
    assert lecturer.CourseDirectory.root == str(Path.home() / "course")
    assert "student_id" not in lecturer.CourseDirectory  # collect/autograde take everyone


def test_the_course_id_is_the_courses_own():
    text = (ROOT / "course" / "nbgrader_config.py").read_text()
    assert f'c.CourseDirectory.course_id = "{ph.COURSE_ID}"' in text
    assert f'course_id = "{ph.COURSE_ID}"' in (HUB / "jupyter" / "nbgrader_config.py").read_text()


def test_a_students_server_has_no_formgrader_and_the_deck_gets_make_demos_settings():
    voila = json.loads((ROOT / "etc" / "voila.json").read_text())["VoilaConfiguration"]
    # and the page template make demo serves (etc/voila.py names it)
    demo = (ROOT / "etc" / "voila.py").read_text(encoding="utf-8")
    voila["template"] = re.search(r'^c\.VoilaConfiguration\.template = "(.+)"$', demo, re.M)[1]
    student = jupyter_config("jupyter_server_config.py", {"POLAR2D_ROLE": "student"})
    lecturer = jupyter_config("jupyter_server_config.py", {"POLAR2D_ROLE": "lecturer"})
    for c in (student, lecturer):  # etc/voila.json, and etc/voila.py's page template
        assert dict(c.VoilaConfiguration) == {**voila, "template": "polar2d"}
        assert "-l" not in c.ServerApp.terminado_settings["shell_command"]
    assert student.ServerApp.jpserver_extensions == {
        "jupyter_lsp": False,
        "nbgrader.server_extensions.formgrader": False,
    }
    assert lecturer.ServerApp.jpserver_extensions == {"jupyter_lsp": False}
    page = json.loads((HUB / "jupyter" / "student" / "labconfig" / "page_config.json").read_text())
    assert page["disabledExtensions"]["@jupyter/nbgrader:formgrader"] is True


def spawner(tmp_path, name, **kw):
    pytest.importorskip("jupyterhub")
    from types import SimpleNamespace

    from class_spawner import ClassSpawner
    from jupyterhub.objects import Hub

    user = SimpleNamespace(name=name, url=f"/user/{name}/", escaped_name=name, id=1,
                           server=None, settings={}, spawners={}, orm_user=None)  # fmt: skip
    return ClassSpawner(user=user, hub=Hub(), hub_dir=str(tmp_path),
                        home_dir_template=str(tmp_path / "home" / "{username}"), **kw)  # fmt: skip


def test_each_server_learns_where_the_course_lives(tmp_path, monkeypatch):
    monkeypatch.setenv("MPLBACKEND", "Agg")  # make test's backend is not a kernel's
    ada = spawner(tmp_path, "ada").get_env()
    lecturer = spawner(tmp_path, "lecturer").get_env()
    for env in (ada, lecturer):
        assert env["POLAR2D_EXCHANGE"] == str(tmp_path / "exchange")
        assert env["PATH"].split(os.pathsep)[0] == str(Path(sys.executable).parent)
        assert "MPLBACKEND" not in env
    assert (ada["POLAR2D_ROLE"], lecturer["POLAR2D_ROLE"]) == ("student", "lecturer")
    assert ada["HOME"] == str(tmp_path / "home" / "ada")
    assert ada["JUPYTER_CONFIG_PATH"].split(os.pathsep) == [
        str(HUB / "jupyter" / "student"),
        str(HUB / "jupyter"),
    ]
    assert lecturer["JUPYTER_CONFIG_PATH"] == str(HUB / "jupyter")
    assert lecturer["POLAR2D_COURSE"] == str(ROOT / "course") and "POLAR2D_COURSE" not in ada


def test_a_servers_processes_start_in_its_home_under_its_memory_limit(tmp_path):
    s = spawner(tmp_path, "ada", mem_limit="1G")
    run = subprocess.run(
        [sys.executable, "-c", "import os, resource; "
         "print(os.getcwd(), resource.getrlimit(resource.RLIMIT_AS)[0]); bytearray(2**31)"],
        preexec_fn=s.make_preexec_fn("ada"),
        capture_output=True,
        text=True,
        timeout=60,
    )  # fmt: skip
    assert run.stdout.split() == [str(tmp_path / "home" / "ada"), str(1024**3)]
    assert "MemoryError" in run.stderr


# -- the launcher ----------------------------------------------------------------------


def test_check_settings_speaks_before_anything_is_installed():
    env = {k: v for k, v in os.environ.items() if not k.startswith("HUB_")}
    run = subprocess.run(
        [sys.executable, str(HUB / "launch.py"), "--check-settings"],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 2
    assert run.stderr.startswith("make hub: set HUB_PASSWORD") and run.stderr.count("\n") == 1


def test_make_hub_without_a_password_says_so_and_starts_nothing():
    env = {k: v for k, v in os.environ.items() if not k.startswith("HUB_")}
    env.pop("MAKEFLAGS", None)
    run = subprocess.run(
        ["make", "--no-print-directory", "hub"],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 2
    assert "make hub: set HUB_PASSWORD" in run.stderr
    assert "pip" not in run.stdout and "npm" not in run.stdout  # nothing was installed


def test_a_taken_port_is_named(tmp_path):
    import socket

    if not ph.PROXY.exists():
        pytest.skip("the proxy is checked first: `make hub-proxy`")
    for _ in range(50):  # a port whose neighbour below (HUB_PORT here) is free
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
        if not launch.port_taken(port - 1):
            break
        s.close()
    with s:
        s.listen()
        settings = ph.Settings.from_environ({**ENV, "HUB_PORT": str(port - 1)})
        with pytest.raises(ph.HubConfigError, match=rf"port {port} \(the proxy's API"):
            launch.check(settings)


def test_descendants_reach_a_grandchild_in_a_session_of_its_own():
    code = textwrap.dedent(
        """
        import subprocess, sys, time
        subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"],
                         start_new_session=True)
        time.sleep(60)
        """
    )
    proc = subprocess.Popen([sys.executable, "-c", code])
    try:
        assert launch.wait_gone({}, 0) == {}
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not launch.descendants(proc.pid):
            time.sleep(0.1)
        found = launch.descendants(proc.pid)
        assert len(found) == 1
    finally:
        launch.kill_all({**found, proc.pid: launch._stat(proc.pid)[1]}, signal.SIGKILL)
        proc.wait()


def test_the_launcher_stops_what_a_hub_leaves_behind(tmp_path):
    # a "hub" that starts a server in a session of its own and, on Ctrl-C, exits
    # without stopping it: the launcher stops it and says so
    fake = tmp_path / "fakehub.py"
    fake.write_text(
        textwrap.dedent(
            """
            import signal, subprocess, sys, time
            kid = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(300)"],
                                   start_new_session=True)
            print(kid.pid, flush=True)
            signal.signal(signal.SIGINT, lambda *a: sys.exit(0))
            time.sleep(300)
            """
        )
    )
    settings = ph.Settings.from_environ({**ENV, "HUB_DIR": str(tmp_path / "state")})
    hub = launch.Hub(settings, command=[sys.executable, str(fake)])
    hub.grace = 0.5
    out = tmp_path / "out"
    with open(out, "w") as f, pytest.MonkeyPatch.context() as mp:
        mp.setattr(sys, "stdout", f)
        hub.start()
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and not launch.descendants(hub.proc.pid):
        time.sleep(0.1)
    kids = launch.descendants(hub.proc.pid)
    assert len(kids) == 1
    hub.on_signal(signal.SIGINT, None)
    with open(out, "w") as f, pytest.MonkeyPatch.context() as mp:
        mp.setattr(sys, "stderr", f)
        assert hub.wait() == 0
    assert launch.alive(kids) == {}
    assert "make hub: stopped 1 process the hub left running" in out.read_text()


# -- a whole hub -----------------------------------------------------------------------


def hub_or_skip():
    from tests.browser import hub_harness

    problem = hub_harness.hub_problem()
    if problem:
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(f"CI=true and the class hub cannot start: {problem}", pytrace=False)
        pytest.skip(problem)
    return hub_harness


@SLOW
def test_make_hub_then_ctrl_c_leaves_no_process():
    hh = hub_or_skip()
    h = hh.ClassHub(["ada"])
    env = dict(h.env)
    env.pop("MAKEFLAGS", None)
    # make itself, in a process group of its own as a terminal's foreground job
    h.command = lambda: ["make", "--no-print-directory", "hub", f"HUB_PORT={h.port}"]
    h.env = env
    try:
        h.start(timeout=300)
        session = hh.http_login(h, "ada")
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and not hh.server_state(session, h, "ada").get("ready"):
            time.sleep(1)
        assert hh.server_state(session, h, "ada").get("ready"), h.log_tail()
        before, left = h.interrupt()
        kinds = " ".join(before.values())
        assert "configurable-http-proxy" in kinds and "jupyterhub-singleuser" in kinds, kinds
        assert left == {}, left
        assert "left running" not in h.log_text()
        assert (h.home("ada") / "polar2d-lessons" / "01_the_problem.ipynb").is_file()
    finally:
        h.cleanup()


@SLOW
def test_the_idle_culler_stops_a_server_nobody_uses():
    hh = hub_or_skip()
    with hh.ClassHub(["ada"], env={"HUB_CULL_IDLE": "20"}) as h:
        session = hh.http_login(h, "ada")
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and not hh.server_state(session, h, "ada").get("ready"):
            time.sleep(1)
        assert hh.server_state(session, h, "ada").get("ready"), h.log_tail()
        deadline = time.monotonic() + 180
        while time.monotonic() < deadline and hh.server_state(session, h, "ada"):
            time.sleep(2)
        assert hh.server_state(session, h, "ada") == {}, h.log_tail()
        assert "Culling server ada (inactive for" in h.log_text(), h.log_tail()


# -- the same course on The Littlest JupyterHub and on Kubernetes (not run here) ---------


class FakeSpawner:
    def __init__(self, name):
        self.user = type("User", (), {"name": name})()
        self.environment = {"KEEP": "1"}


def expected_env(name):
    hub, course = Path("/srv/polar2d/hub"), Path("/srv/polar2d/course")
    return {"KEEP": "1", **ph.course_env(name, "/srv/nbgrader/exchange", hub, course)}


def test_the_kubernetes_values_start_servers_as_make_hub_does():
    import yaml

    values = yaml.safe_load((HUB / "z2jh" / "values.yaml").read_text())
    single = values["singleuser"]
    assert single["cmd"] == ["python", "/srv/polar2d/hub/singleuser.py"]
    assert single["defaultUrl"] == "/lab/tree/polar2d-lessons"
    assert single["memory"]["limit"] and single["memory"]["guarantee"]
    (mount,) = single["storage"]["extraVolumeMounts"]
    assert mount["mountPath"] == "/srv/nbgrader/exchange"
    assert values["cull"]["enabled"] and values["cull"]["timeout"] == 3600
    # the hook gives each server what course_env gives it here
    from traitlets.config import Config

    c = Config()
    exec(values["hub"]["extraConfig"]["polar2d"], {"c": c})
    hook = c.KubeSpawner.pre_spawn_hook
    for name in ("ada", "lecturer"):
        s = FakeSpawner(name)
        hook(s)
        assert s.environment == expected_env(name), name


def test_the_littlest_jupyterhub_snippet_starts_servers_as_make_hub_does():
    from traitlets.config import Config

    c = Config()
    path = HUB / "tljh" / "polar2d.py"
    exec(compile(path.read_text(), str(path), "exec"), {"get_config": lambda: c})
    assert c.Spawner.cmd == ["/opt/tljh/user/bin/python", "/srv/polar2d/hub/singleuser.py"]
    for name in ("ada", "lecturer"):
        s = FakeSpawner(name)
        c.Spawner.pre_spawn_hook(s)
        assert s.environment == expected_env(name), name


def test_the_hub_modules_doctests():
    import doctest

    for module in (material, ph):
        result = doctest.testmod(module)
        assert result.attempted and not result.failed, module.__name__


def test_the_starting_page_reloads_itself():
    # rendered as JupyterHub renders it: its own templates under "templates/", ours first
    pytest.importorskip("jupyterhub")
    from types import SimpleNamespace

    from jinja2 import (
        ChainableUndefined,
        ChoiceLoader,
        Environment,
        FileSystemLoader,
        PrefixLoader,
    )
    from jupyterhub.app import JupyterHub

    c, _ = configured(Path("/tmp/unused"))
    default = JupyterHub()._template_paths_default()[0]
    loader = ChoiceLoader(
        [
            PrefixLoader({"templates": FileSystemLoader([default])}, "/"),
            FileSystemLoader([*c.JupyterHub.template_paths, default]),
        ]
    )
    env = Environment(loader=loader, autoescape=True, undefined=ChainableUndefined)
    html = env.get_template("spawn_pending.html").render(
        static_url=lambda *a, **k: "/static", user=SimpleNamespace(name="ada"),
        progress_url="/hub/api/users/ada/server/progress", base_url="/hub/",
    )  # fmt: skip
    assert '<meta http-equiv="refresh" content="15">' in html
    assert "Your server is starting up" in html  # JupyterHub's page, with the line added
