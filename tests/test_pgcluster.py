"""The throw-away PostgreSQL server of the test run does not outlive the run: a normal end, SIGTERM,
SIGINT (each to a real pytest run holding the real pg_cluster fixture), or SIGKILL."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

TESTS = Path(__file__).resolve().parent
WAIT_S = 120                      # how long to wait for things that take a second: a failure, not a threshold

CHILD = """
import sys, time
from pathlib import Path
sys.path.insert(0, {tests!r})
from conftest import pg_cluster  # noqa: F401 - the fixture under test


def test_hold_the_server(pg_cluster):
    pid = (pg_cluster.root / "data" / "postmaster.pid").read_text().split()[0]   # read while it surely runs
    Path({info!r} + ".tmp").write_text(str(pg_cluster.root) + "\\n" + pid)
    Path({info!r} + ".tmp").rename({info!r})
    if {hold!r}:
        time.sleep(600)
"""


def _wait(what, timeout: float = WAIT_S) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if what():
            return True
        time.sleep(0.1)
    return what()


def _alive(pid: int) -> bool:
    """Whether process `pid` runs (and is not a zombie)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] != "Z"
    except (FileNotFoundError, IndexError):
        return False


def _server_pid(root: Path) -> int:
    return int((root / "data" / "postmaster.pid").read_text().split()[0])


@pytest.mark.slow
@pytest.mark.parametrize("end", ["SIGTERM", "SIGINT", "exit"])
def test_the_test_runs_server_stops_when_the_run_ends(end, pg_cluster, tmp_path):
    info = tmp_path / "root.txt"
    (tmp_path / "test_child.py").write_text(CHILD.format(tests=str(TESTS), info=str(info), hold=end != "exit"))
    env = {k: v for k, v in os.environ.items() if k not in ("FBCLI_TEST_POSTGRES", "PGPASSWORD")}
    run = subprocess.Popen([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "test_child.py"],
                           cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert _wait(lambda: info.exists() or run.poll() is not None), "the child run never started its server"
        assert info.exists(), run.communicate()[0]
        root_text, pid_text = info.read_text().split("\n")
        root, server = Path(root_text), int(pid_text)     # a run that ends at once may be gone already
        if end != "exit":
            assert _alive(server)
            run.send_signal(getattr(signal, end))
        run.communicate(timeout=WAIT_S)
    finally:
        if run.poll() is None:
            run.kill()
            run.wait()
    assert _wait(lambda: not _alive(server)), f"the server {server} outlived the run ({end})"
    assert _wait(lambda: not root.exists()), f"{root} outlived the run ({end})"


@pytest.mark.slow
def test_a_cluster_whose_starter_is_killed_outright_is_stopped_and_removed(pg_cluster, tmp_path):
    """SIGKILL leaves no teardown at all: the guardian alone stops the server."""
    info = tmp_path / "root.txt"
    code = (f"import sys, time; sys.path.insert(0, {str(TESTS)!r}); from pgcluster import Cluster\n"
            f"c = Cluster.start(); open({str(info)!r}, 'w').write(str(c.root)); time.sleep(600)")
    starter = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        assert _wait(lambda: info.exists() and info.read_text() or starter.poll() is not None)
        root = Path(info.read_text())
        server = _server_pid(root)
        starter.kill()
    finally:
        if starter.poll() is None:
            starter.kill()
        starter.wait()
    assert _wait(lambda: not _alive(server)), f"the server {server} outlived its starter"
    assert _wait(lambda: not root.exists())
