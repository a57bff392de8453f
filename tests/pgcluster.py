"""A throw-away PostgreSQL cluster for the tests and the benchmark: initdb in a temporary directory,
run as an unprivileged user, listening on 127.0.0.1 only, on a free port; stopped and removed after.

    with Cluster.start() as c:                     # Unavailable(reason) if no server can be started
        url = c.create_database("t1")              # postgresql://fbcli@127.0.0.1:PORT/t1 (PGPASSWORD set)

The server runs detached (pg_ctl gives it its own session), so it would outlive a test run killed by
SIGTERM or SIGINT, or by SIGKILL, before its teardown. A guardian process (this file run with
--guard, in a session of its own so the signal that ends the run does not reach it) waits for the
process that started the cluster to end, however it ends, and then stops the server and removes its
directory if they are still there.
"""
from __future__ import annotations

import glob
import os
import pwd
import secrets
import select
import shutil
import socket
import subprocess
import sys
import tempfile
from pathlib import Path

ROLE = "fbcli"                      # the cluster's superuser (fbcli connects as it over TCP, with a password)
UNPRIVILEGED = "nobody"             # who runs the server when the tests run as root
GUARD_POLL_S = 0.5                  # how often the guardian looks whether its process is still there


class Unavailable(Exception):
    """No PostgreSQL server can be started here (the reason says why)."""


def bindir() -> str | None:
    """The directory of initdb / pg_ctl: Debian's /usr/lib/postgresql/N/bin (newest), else PATH."""
    found = sorted(glob.glob("/usr/lib/postgresql/*/bin/initdb"), key=lambda p: int(Path(p).parts[-3]))
    if found:
        return str(Path(found[-1]).parent)
    initdb = shutil.which("initdb")
    return str(Path(initdb).resolve().parent) if initdb else None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    def __init__(self, bin_dir: str, root: Path, port: int, password: str, user: str | None,
                 settings: dict[str, str] | None = None):
        self.bin, self.root, self.port, self.password, self._user = bin_dir, root, port, password, user
        self.settings = dict(settings or {})
        self.data, self.log = root / "data", root / "server.log"
        self._guardian: subprocess.Popen | None = None

    # ------------------------------------------------------------ life
    @classmethod
    def start(cls, settings: dict[str, str] | None = None) -> "Cluster":
        """initdb and start; `settings` are server options (-c name=value) on top of the defaults."""
        b = bindir()
        if b is None:
            raise Unavailable("initdb not found (install the Debian package postgresql: make test does it as root)")
        user = UNPRIVILEGED if os.geteuid() == 0 else None
        root = Path(tempfile.mkdtemp(prefix="fbcli-pg-"))
        if user:
            pw = pwd.getpwnam(user)
            os.chown(root, pw.pw_uid, pw.pw_gid)
        password = secrets.token_hex(12)
        (root / "pw").write_text(password + "\n")
        if user:
            os.chown(root / "pw", pw.pw_uid, pw.pw_gid)
        c = cls(b, root, _free_port(), password, user, settings)
        c._guardian = c._start_guardian()
        try:
            c._run("initdb", "-D", str(c.data), "-U", ROLE, "-E", "UTF8", "--locale=C", "--auth-local=trust",
                   "--auth-host=scram-sha-256", f"--pwfile={root / 'pw'}")
            c._pg_ctl("start")
        except Unavailable:
            c.remove()
            raise
        return c

    def _run(self, tool: str, *args: str) -> str:
        try:
            r = subprocess.run([os.path.join(self.bin, tool), *args], capture_output=True, text=True,
                               user=self._user, cwd=self.root, timeout=120)
        except (OSError, subprocess.SubprocessError) as exc:
            raise Unavailable(f"{tool}: {exc}") from None
        if r.returncode != 0:
            raise Unavailable(f"{tool} failed: {(r.stderr or r.stdout).strip()[-400:]}")
        return r.stdout

    def _pg_ctl(self, action: str, *extra: str) -> None:
        opts = f"-p {self.port} -c listen_addresses=127.0.0.1 -k {self.root} -c max_connections=60"
        opts += "".join(f" -c {k}={v}" for k, v in self.settings.items())
        self._run("pg_ctl", action, "-D", str(self.data), "-l", str(self.log), "-w", "-t", "60", "-o", opts, *extra)

    def stop(self) -> None:
        self._pg_ctl("stop", "-m", "fast")

    def restart(self) -> None:
        """A server restart: every open connection is cut."""
        self._pg_ctl("restart", "-m", "fast")

    def remove(self) -> None:
        shutil.rmtree(self.root, ignore_errors=True)
        guardian, self._guardian = self._guardian, None
        if guardian is not None:                 # nothing left to guard: let it go
            guardian.stdin.close()
            guardian.wait(timeout=60)

    def _start_guardian(self) -> subprocess.Popen:
        """The process that stops the server and removes `root` once this process has ended (see above)."""
        return subprocess.Popen([sys.executable, os.path.abspath(__file__), "--guard", str(os.getpid()), self.bin,
                                 str(self.root), self._user or ""],
                                stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)

    def __enter__(self) -> "Cluster":
        return self

    def __exit__(self, *exc: object) -> None:
        try:
            self.stop()
        finally:
            self.remove()

    # ------------------------------------------------------------ use
    def url(self, dbname: str = "postgres", role: str = ROLE) -> str:
        return f"postgresql://{role}@127.0.0.1:{self.port}/{dbname}"

    def env(self) -> dict[str, str]:
        """What a client needs besides the URL: the password (never in the URL)."""
        return {"PGPASSWORD": self.password}

    def admin(self, sql: str, dbname: str = "postgres", params: tuple = ()) -> list[tuple]:
        import psycopg
        with psycopg.connect(self.url(dbname), password=self.password, autocommit=True) as c:
            cur = c.execute(sql, params)
            return cur.fetchall() if cur.description else []

    def create_database(self, name: str) -> str:
        self.admin(f'CREATE DATABASE "{name}"')
        return self.url(name)

    def drop_database(self, name: str) -> None:
        self.admin(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def round_trips(connection, action) -> int:
    """How many times `action` waits for the server on psycopg `connection`: the ReadyForQuery
    replies in libpq's protocol trace (one per Sync or simple query, whatever was pipelined)."""
    from psycopg import pq
    pgconn = connection.pgconn
    with tempfile.TemporaryFile("w+") as trace:
        pgconn.trace(trace.fileno())
        pgconn.set_trace_flags(pq.Trace.SUPPRESS_TIMESTAMPS)
        try:
            action()
        finally:
            pgconn.untrace()
        trace.seek(0)
        return sum(line.split("\t")[:3:2] == ["B", "ReadyForQuery"] for line in trace)


def guard(parent: int, bin_dir: str, root: Path, user: str | None) -> None:
    """Wait until process `parent` has ended (its end of stdin closes, or this process is re-parented),
    then stop the server of the cluster at `root` if it still runs and remove `root`."""
    while os.getppid() == parent:
        ready, _, _ = select.select([sys.stdin], [], [], GUARD_POLL_S)
        if ready and not os.read(sys.stdin.fileno(), 4096):
            break                                # closed: remove() after a clean stop, or the run ended
    if (root / "data" / "postmaster.pid").exists():
        subprocess.run([os.path.join(bin_dir, "pg_ctl"), "stop", "-D", str(root / "data"), "-m", "immediate",
                        "-w", "-t", "60"], user=user, cwd=root, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, timeout=120, check=False)
    shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__" and sys.argv[1:2] == ["--guard"]:
    guard(int(sys.argv[2]), sys.argv[3], Path(sys.argv[4]), sys.argv[5] or None)
