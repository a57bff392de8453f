"""Shared fixtures: the checkout's fbcli run as a subprocess, with a clean environment."""
from __future__ import annotations

import os
import secrets
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from cache_home import shared_cache_home
from fbcli.language import Parser, cache, grammar

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def cold_parser():
    """The grammar built cold, in Lark's strict mode (it raises on any LALR conflict or terminal
    collision; strict builds neither read nor write a cache): once per run, for the tests that
    compare the cached tables with a cold build and the one that wants no conflicts."""
    return Parser(strict=True)


@pytest.fixture
def cached_copy(tmp_path) -> Path:
    """tmp_path holding a copy of the current grammar cache file (no build); the file's path. The
    start of the tests that damage, replace or reuse a cache."""
    key = cache.key(grammar.grammar_text(), grammar.HAVE_REGEX)
    f = Path(cache.path_for(str(tmp_path), key))
    shutil.copyfile(cache.path_for(os.path.join(shared_cache_home(), "fbcli"), key), f)
    return f


@pytest.fixture
def fake_session(tmp_path):
    """A factory of Sessions on one database under tmp_path and the kinematic FakeRobot (for tests
    of the dialogue and the screen, where physics is not the point): user "ana", seed 0, no shared
    priors unless asked; what it made is closed after the test."""
    import numpy as np                 # lazy: only the tests that make a session need them
    from fake_robot import FakeRobot
    from fbcli.dialogue import Session
    from taskdb import TaskDB, load_library
    made = []

    def make(*, seed: int = 0, user: str = "ana", lang: str = "auto", shared_priors: bool = False) -> Session:
        db, robot = TaskDB.open(str(tmp_path / "taskdb.sqlite3")), FakeRobot()
        made.append((db, robot))
        return Session(db=db, library=load_library(), rng=np.random.default_rng(seed), robot_factory=lambda: robot,
                       user=user, lang=lang, shared_priors=shared_priors)

    yield make
    for db, robot in made:
        robot.close()
        db.close()


@pytest.fixture
def run_fbcli(tmp_path):
    """Run `python -m fbcli ARGS` with stdin `input`; the database and config live under tmp_path,
    the grammar's tables in the run's shared cache home (tests/cache_home.py)."""

    def run(*args: str, input: str | None = None, env: dict | None = None, timeout: float = 300):
        e = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
        e.update({"FBCLI_DB": str(tmp_path / "taskdb.sqlite3"), "NO_COLOR": "1", "COLUMNS": "80",
                  "XDG_DATA_HOME": str(tmp_path / "data"), "XDG_CONFIG_HOME": str(tmp_path / "config"),
                  "XDG_CACHE_HOME": shared_cache_home(), "FBCLI_USER": "tester"})
        e.update(env or {})
        return subprocess.run([sys.executable, "-m", "fbcli", *args], input=input, capture_output=True,
                              text=True, env=e, timeout=timeout, cwd=tmp_path)

    return run


# ------------------------------------------------------------------ PostgreSQL: one throw-away server per run
_PG: dict = {}


@pytest.fixture(scope="session")
def pg_cluster():
    """A real PostgreSQL server (tests/pgcluster.py) for the whole run; the tests that need one are
    skipped, with the reason, only when none can be started here."""
    from pgcluster import Cluster, Unavailable
    if os.environ.get("FBCLI_TEST_POSTGRES") == "off":
        _PG["skip"] = "FBCLI_TEST_POSTGRES=off (make test-fast): no PostgreSQL server started"
    if "skip" in _PG:
        pytest.skip(_PG["skip"])
    try:
        import psycopg  # noqa: F401 - the optional extra `postgres`; make test installs it
    except ImportError:
        _PG["skip"] = "psycopg is not installed (pip install -e '.[postgres]'; make test does it)"
        pytest.skip(_PG["skip"])
    try:
        # commits do not wait for the WAL flush (the shared disk's fsync takes 10-30 ms under load):
        # what the tests check does not depend on it; bench/taskdb.py measures the server as shipped
        cluster = Cluster.start({"synchronous_commit": "off"})
    except Unavailable as exc:
        _PG["skip"] = f"no PostgreSQL server could be started: {exc}"
        pytest.skip(_PG["skip"])
    old = {k: os.environ.get(k) for k in cluster.env()}
    os.environ.update(cluster.env())          # the password, as a lab sets PGPASSWORD (never in the URL)
    try:
        yield cluster
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
        try:
            cluster.stop()
        finally:
            cluster.remove()


@pytest.fixture
def pg_url(pg_cluster):
    """A new, empty database on the server for one test; dropped after it."""
    name = _test_database_name()
    url = pg_cluster.create_database(name)
    yield url
    pg_cluster.drop_database(name)


def _test_database_name() -> str:
    return "t_" + secrets.token_hex(6)


def _on_each_backend(request, tmp_path, pg_fixture: str) -> str:
    """A new SQLite file (param "sqlite"), else the database of the fixture `pg_fixture`."""
    if request.param == "sqlite":
        return str(tmp_path / "taskdb.sqlite3")
    return request.getfixturevalue(pg_fixture)


@pytest.fixture(params=["sqlite", "postgres"])
def db_target(request, tmp_path):
    """Where a test's task database lives: a new SQLite file, then a new PostgreSQL database."""
    return _on_each_backend(request, tmp_path, "pg_url")


@pytest.fixture(scope="session")
def pg_template(pg_cluster):
    """A database fbcli has created its schema in, kept as the template of pg_fbcli_url's."""
    from taskdb import TaskDB
    TaskDB.open(pg_cluster.create_database("fbcli_template")).close()
    return "fbcli_template"


@pytest.fixture
def pg_fbcli_url(pg_cluster, pg_template):
    """A new database with fbcli's schema already in it (a copy of the template: no migration to wait for)."""
    name = _test_database_name()
    pg_cluster.admin(f'CREATE DATABASE "{name}" TEMPLATE "{pg_template}"')
    yield pg_cluster.url(name)
    pg_cluster.drop_database(name)


@pytest.fixture(params=["sqlite", "postgres"])
def fbcli_db_target(request, tmp_path):
    """Like db_target, but the PostgreSQL database already holds fbcli's (current) schema."""
    return _on_each_backend(request, tmp_path, "pg_fbcli_url")


# ------------------------------------------------------------------ speech: decode while the rest runs
def pytest_collection_finish(session):
    """When the speech recognition tests are in the run, their decoding starts now in worker
    processes (tests/voice_shared.py), beside the tests that come before them."""
    if any(item.path.name == "test_voice_recognition.py" for item in session.items):
        import voice_shared
        voice_shared.prefetch()
