"""The PostgreSQL backend (psycopg 3, the optional extra `postgres`): a lab's shared task database.

`postgresql://user@host:port/dbname` (libpq URL; the password comes from PGPASSWORD or ~/.pgpass,
never from the URL). The same schema as SQLite (taskdb/schema_postgres.sql), marked and versioned
by the fbcli_meta table; migrations run under an advisory lock. Transactions run at READ
COMMITTED; a read-compute-write of one user locks that user's row first (`lock_user`), so two
stations teaching one user serialise and lose nothing while other users go on in parallel. A
broken connection (server restart, a terminated backend) fails the operation in flight with a
clear message and is re-made on the next one.
"""
from __future__ import annotations

import functools
from importlib import resources
from typing import Any, Iterable, Sequence

from fbcli.errors import TaskDBError

from taskdb.schema import APPLICATION_ID, SCHEMA_VERSION, STEPS, migrations

try:                         # the optional extra `postgres`: absent, SQLite still works
    import psycopg
    from psycopg import conninfo as _conninfo
    from psycopg.pq import TransactionStatus
except ImportError:          # the optional extra is not installed
    psycopg = None

APPLICATION = "fbcli-taskdb"
CONNECT_TIMEOUT_S = 10


@functools.lru_cache(maxsize=512)
def _pg(sql: str) -> str:
    """taskdb's SQL (`?` placeholders) in psycopg's paramstyle."""
    return sql.replace("%", "%%").replace("?", "%s")


def _where(params: dict[str, str]) -> str:
    """The URL shown in messages: user, host, port, database; never a password."""
    user = f"{params['user']}@" if params.get("user") else ""
    port = f":{params['port']}" if params.get("port") else ""
    return f"postgresql://{user}{params.get('host', '')}{port}/{params.get('dbname', '')}"


def parse_url(url: str) -> tuple[str, str]:
    """(conninfo for libpq, URL for messages); refuses a password in the URL."""
    if psycopg is None:
        raise TaskDBError("A postgresql:// task database needs psycopg: pip install 'fbcli[postgres]'.",
                          "Una base de datos de tareas postgresql:// necesita psycopg: pip install 'fbcli[postgres]'.")
    try:
        params = _conninfo.conninfo_to_dict(url)
    except psycopg.ProgrammingError as exc:
        raise TaskDBError(f"Not a valid PostgreSQL URL ({exc}); expected postgresql://user@host:port/dbname.",
                          f"No es una URL de PostgreSQL válida ({exc}); se espera "
                          "postgresql://usuario@host:puerto/base.") from None
    if "password" in params:
        raise TaskDBError("Do not put the password in the database URL (others can read command lines): "
                          "set PGPASSWORD or use ~/.pgpass.",
                          "No pongas la contraseña en la URL de la base de datos (otros pueden leer la línea de "
                          "órdenes): usa PGPASSWORD o ~/.pgpass.")
    params.setdefault("application_name", "fbcli")
    params.setdefault("connect_timeout", str(CONNECT_TIMEOUT_S))
    return _conninfo.make_conninfo(**params), _where(params)


def from_postgres(exc: BaseException, where: str) -> TaskDBError | None:
    """The TaskDBError a user should read for a psycopg error on `where`; None for other errors."""
    if psycopg is None or not isinstance(exc, psycopg.Error):
        return None
    state = getattr(exc, "sqlstate", None) or ""
    text = (str(exc).strip().splitlines() or [type(exc).__name__])[0].strip()
    if state in ("55P03", "57014", "40001", "40P01"):
        return TaskDBError(f"{where} is busy (another station holds this user's data): nothing was saved. Try again.",
                           f"{where} está ocupada (otra estación tiene los datos de este usuario): no se ha "
                           "guardado nada. Inténtalo de nuevo.")
    if state in ("42501", "25006"):
        return TaskDBError(f"{where} is read-only for this role ({text}): nothing was saved.",
                           f"{where} es de solo lectura para este rol ({text}): no se ha guardado nada.")
    if state.startswith("53"):
        return TaskDBError(f"The server of {where} is out of space or resources ({text}): nothing was saved.",
                           f"El servidor de {where} se ha quedado sin espacio o recursos ({text}): no se ha "
                           "guardado nada.")
    if state.startswith(("08", "57P")) or isinstance(exc, psycopg.OperationalError):
        return TaskDBError(f"The connection to the task database server {where} was lost ({text}): nothing was "
                           "saved. fbcli reconnects on the next command.",
                           f"Se ha perdido la conexión con el servidor de la base de datos de tareas {where} "
                           f"({text}): no se ha guardado nada. fbcli se reconecta en la próxima orden.")
    return TaskDBError(f"Task database error on {where}: {text}.",
                       f"Error de la base de datos de tareas en {where}: {text}.")


# ---------------------------------------------------------------- opening, step by step
def open_server(conninfo: str, where: str) -> "psycopg.Connection":
    """The connection (autocommit: TaskDB issues BEGIN itself)."""
    try:
        return psycopg.connect(conninfo, autocommit=True)
    except psycopg.Error as exc:
        raise TaskDBError(f"Cannot connect to the task database server {where}: {_reason(exc)}.",
                          f"No se puede conectar con el servidor de la base de datos de tareas {where} (en inglés: "
                          f"{_reason(exc)}).") from None


def _reason(exc: Exception) -> str:
    """A driver's message on one line: its lines as sentences ("… Connection refused; Is the server
    running …?"), the exception's name when it says nothing."""
    lines = [line.strip().rstrip(".") for line in str(exc).splitlines() if line.strip()]
    return "; ".join(lines) or type(exc).__name__


def _tables(raw: Any) -> tuple[int, int]:
    """(fbcli_meta present 0/1, tables in the schema), read in ONE statement, so one snapshot: two
    statements could straddle another station's schema creation and see its tables but no meta."""
    # pg_tables through this statement's snapshot (to_regclass may answer from a stale catalog cache
    # right after another station's migration committed)
    row = raw.execute("SELECT count(*) FILTER (WHERE tablename = 'fbcli_meta'), count(*)"
                      " FROM pg_catalog.pg_tables WHERE schemaname = current_schema()").fetchone()
    return int(row[0]), int(row[1])


def _meta(raw: Any) -> dict[str, str] | None:
    if not _tables(raw)[0]:
        return None
    return dict(raw.execute("SELECT key, value FROM fbcli_meta").fetchall())


def check_database(raw: Any, where: str) -> int:
    """Refuse a database that is not ours or is newer than this fbcli, before writing; its version."""
    has_meta, tables = _tables(raw)
    meta = dict(raw.execute("SELECT key, value FROM fbcli_meta").fetchall()) if has_meta else None
    if meta is None:
        if tables:
            raise TaskDBError(f"{where} is a PostgreSQL database but not an fbcli task database (its schema "
                              "holds other tables). Nothing was changed.",
                              f"{where} es una base de datos PostgreSQL pero no de tareas de fbcli (su esquema "
                              "tiene otras tablas). No se ha cambiado nada.")
        return 0
    if meta.get("application") != APPLICATION:
        raise TaskDBError(f"{where} is not an fbcli task database. Nothing was changed.",
                          f"{where} no es una base de datos de tareas de fbcli. No se ha cambiado nada.")
    version = int(meta.get("schema_version", "0"))
    if version > SCHEMA_VERSION:
        raise TaskDBError(f"{where} was written by a newer fbcli (database version {version}; this fbcli "
                          f"reads up to {SCHEMA_VERSION}). Upgrade fbcli. Nothing was changed.",
                          f"{where} la escribió un fbcli más nuevo (versión {version}; este fbcli lee hasta la "
                          f"{SCHEMA_VERSION}). Actualiza fbcli. No se ha cambiado nada.")
    return version


def scripts(old: int, target: int) -> list[tuple[int, str]]:
    """What takes a PostgreSQL task database from `old` to `target`, as (version, SQL): the baseline
    schema for a new one (PostgreSQL support began at version 4), then migrations/postgres/NNN_*.sql
    where the dialects differ, else the shared migrations/NNN_*.sql."""
    files = resources.files("taskdb")
    out = [(4, files.joinpath("schema_postgres.sql").read_text(encoding="utf-8"))] if old == 0 else []
    shared = migrations() if target > 4 else {}
    for ver in range(max(old, 4) + 1, target + 1):
        own = [e for e in files.joinpath("migrations", "postgres").iterdir() if e.name.startswith(f"{ver:03d}_")] \
            if files.joinpath("migrations", "postgres").is_dir() else []
        out.append((ver, own[0].read_text(encoding="utf-8") if own else shared[ver]))
    return out


def migrate(raw: Any, target: int = SCHEMA_VERSION) -> int:
    """Bring the database to `target` in one transaction under an advisory lock; the old version."""
    raw.execute("BEGIN")
    try:
        raw.execute("SELECT pg_advisory_xact_lock(%s)", (APPLICATION_ID,))
        meta = _meta(raw)
        old = int(meta["schema_version"]) if meta else 0
        if old < target:
            for version, script in scripts(old, target):
                raw.execute(script)
                if version in STEPS:
                    STEPS[version](lambda sql, params=(): raw.execute(_pg(sql), params))
            raw.execute("INSERT INTO fbcli_meta (key, value) VALUES ('application', %s), ('schema_version', %s)"
                        " ON CONFLICT (key) DO UPDATE SET value = excluded.value", (APPLICATION, str(target)))
        raw.execute("COMMIT")
        return old
    except BaseException:
        if raw.info.transaction_status != TransactionStatus.IDLE:
            raw.execute("ROLLBACK")
        raise


def check_writable(raw: Any, where: str) -> None:
    """Refuse, changing nothing, a role that may not write the task database."""
    ok = raw.execute("SELECT has_table_privilege('events', 'INSERT') AND has_table_privilege('users', 'INSERT')"
                     " AND has_table_privilege('learned', 'INSERT, UPDATE, DELETE')"
                     " AND has_table_privilege('sessions', 'INSERT, UPDATE')").fetchone()[0]
    if not ok:
        role = raw.execute("SELECT current_user").fetchone()[0]
        raise TaskDBError(f"{where} is read-only for role {role}: fbcli needs to write its task database there. "
                          "Nothing was changed; use a role that may write, or export only.",
                          f"{where} es de solo lectura para el rol {role}: fbcli necesita escribir ahí su base de "
                          "datos de tareas. No se ha cambiado nada; usa un rol que pueda escribir, o solo exporta.")


def configure(raw: Any, readonly: bool, busy_timeout: float) -> None:
    """Session settings: wait for a user's lock as SQLite waits for its file; read-only if asked."""
    raw.execute(f"SET lock_timeout = {int(busy_timeout * 1000)}")
    if readonly:
        raw.execute("SET default_transaction_read_only = on")


def _ready(raw: Any, where: str, readonly: bool, busy_timeout: float) -> int:
    """Check, configure and (unless `readonly`) migrate; the version found."""
    version = check_database(raw, where)
    configure(raw, readonly, busy_timeout)
    if readonly:
        if version != SCHEMA_VERSION:
            raise TaskDBError(f"There is no current task database at {where} (version {version}; this fbcli uses "
                              f"{SCHEMA_VERSION}): create or upgrade it with `fbcli db migrate`.",
                              f"No hay una base de datos de tareas actual en {where} (versión {version}; este fbcli "
                              f"usa la {SCHEMA_VERSION}): créala o actualízala con `fbcli db migrate`.")
        return version
    if version < SCHEMA_VERSION:
        migrate(raw)
    check_writable(raw, where)
    return version


def connect(url: str, *, readonly: bool = False, busy_timeout: float = 10.0) -> "PostgresConnection":
    """Open the database at `url` through the steps above; TaskDBError if it cannot."""
    conninfo, where = parse_url(url)
    raw = open_server(conninfo, where)
    try:
        version = _ready(raw, where, readonly, busy_timeout)
    except BaseException as exc:
        raw.close()
        err = None if isinstance(exc, TaskDBError) else from_postgres(exc, where)
        if err is not None:
            raise err from None
        raise
    db = PostgresConnection(raw, conninfo, where, readonly, busy_timeout)
    db.opened_version = version
    return db


# ---------------------------------------------------------------- the open connection
_BEGIN = ("BEGIN", ())
_LOCK_USER = "SELECT 1 FROM users WHERE id = ? FOR NO KEY UPDATE"


class PostgresConnection:
    """An open PostgreSQL task database (see backends.Connection).

    Round trips are what a feedback costs here besides the commit's WAL flush, so statements that
    need no answer before the next one travel together: BEGIN and the user's lock wait (in
    `_pending`) and go out with the transaction's first statement, and `execute_together` sends its
    statements at once; each such group is one pipeline (psycopg pipeline mode), ended by a Sync, so
    an error in it leaves the connection in plain mode with the transaction marked failed.
    """

    dialect = "postgres"
    aborts_on_error = True           # a failed statement aborts the transaction: COMMIT then refuses
    opened_version = 0               # the schema version found on opening (before any migration)

    def __init__(self, raw: Any, conninfo: str, where: str, readonly: bool, busy_timeout: float):
        self.raw, self._conninfo, self.where = raw, conninfo, where
        self._readonly, self._busy_timeout = readonly, busy_timeout
        self._pending: list[tuple[str, Sequence[Any]]] = []   # sent with the next statement
        self._pipelines = psycopg.Pipeline.is_supported()

    def execute(self, sql: str, params: Sequence[Any] = ()) -> Any:
        return self.execute_together([(sql, params)])[0]

    def execute_together(self, statements: Sequence[tuple[str, Sequence[Any]]]) -> list[Any]:
        """Run `statements` (and what is pending) in order in one round trip; their cursors."""
        todo, self._pending = [*self._pending, *statements], []
        if len(todo) == 1 or not self._pipelines:
            cursors = [self.raw.execute(_pg(sql), params) for sql, params in todo]
        else:
            cursors = self._pipeline(todo)
        return cursors[len(todo) - len(statements):]

    def _pipeline(self, todo: list[tuple[str, Sequence[Any]]]) -> list[Any]:
        """`todo` in one pipeline, one Sync at its end; the cursors, or the first error (raised after
        the Sync: the server has skipped the rest, and the connection is back in plain mode)."""
        cursors, errors = [], []
        try:
            with self.raw.pipeline():
                try:
                    for sql, params in todo:
                        cursors.append(self.raw.execute(_pg(sql), params))
                except psycopg.Error as exc:    # an earlier statement's error, seen while sending
                    errors.append(exc)
        except psycopg.Error as exc:            # the first error among the results, at the Sync
            errors.append(exc)
        if errors:
            raise errors[0]
        return cursors

    def executemany(self, sql: str, rows: Iterable[Sequence[Any]]) -> None:
        if self._pending:
            self.execute_together([])
        with self.raw.cursor() as cur:
            cur.executemany(_pg(sql), list(rows))

    def begin(self) -> None:
        """READ COMMITTED; users are locked as they are touched. Sent with the first statement."""
        self._pending = [_BEGIN]

    def _unstarted(self) -> bool:
        """Whether the transaction begun has sent nothing yet (so there is nothing to end)."""
        return bool(self._pending) and self._pending[0] is _BEGIN

    def commit(self) -> None:
        if self._unstarted():
            self._pending = []
            return
        if self.raw.info.transaction_status == TransactionStatus.INERROR:
            raise TaskDBError(f"A statement failed inside the transaction on {self.where}: nothing was saved.",
                              f"Una sentencia falló dentro de la transacción en {self.where}: no se ha guardado nada.")
        self.execute("COMMIT")

    def rollback(self) -> None:
        started, self._pending = not self._unstarted(), []
        if started and not self.raw.closed and self.in_transaction:
            self.raw.execute("ROLLBACK")

    @property
    def in_transaction(self) -> bool:
        return self._unstarted() or self.raw.info.transaction_status in (
            TransactionStatus.INTRANS, TransactionStatus.INERROR, TransactionStatus.ACTIVE)

    def lock_user(self, uid: int) -> None:
        """Hold the user's row until the transaction ends: a second station of that user waits here
        and then reads what the first committed (each statement at READ COMMITTED sees what was
        committed before it began, so the read must be a statement after the lock). Sent with the
        next statement."""
        self._pending.append((_LOCK_USER, (uid,)))

    def ensure(self) -> None:
        """A connection broken by a server restart or a terminated backend is made again."""
        if not (self.raw.closed or self.raw.broken):
            return
        try:
            self.raw.close()
        except psycopg.Error:
            pass
        self._pending = []
        raw = open_server(self._conninfo, self.where)
        try:
            version = check_database(raw, self.where)
            if version != SCHEMA_VERSION:
                raise TaskDBError(f"{self.where} changed while fbcli was running (database version {version}): "
                                  "restart fbcli.",
                                  f"{self.where} cambió mientras fbcli estaba en marcha (versión {version}): "
                                  "reinicia fbcli.")
            configure(raw, self._readonly, self._busy_timeout)
        except BaseException:
            raw.close()
            raise
        self.raw = raw

    def translate(self, exc: BaseException) -> TaskDBError | None:
        return from_postgres(exc, self.where)

    def schema_version(self) -> int:
        meta = _meta(self.raw)
        return int(meta.get("schema_version", "0")) if meta else 0

    def tables(self) -> list[str]:
        return sorted(r[0] for r in self.raw.execute(
            "SELECT tablename FROM pg_catalog.pg_tables WHERE schemaname = current_schema()"))

    def integrity(self) -> list[str]:
        """The server keeps its own pages sound; what is checked here is that the constraints hold."""
        problems = []
        for name, sql in (("events without a user", "SELECT count(*) FROM events e LEFT JOIN users u"
                           " ON u.id = e.user_id WHERE u.id IS NULL"),
                          ("learned rows without their event", "SELECT count(*) FROM learned l LEFT JOIN events e"
                           " ON e.id = l.event_id WHERE e.id IS NULL")):
            n = self.raw.execute(sql).fetchone()[0]
            if n:
                problems.append(f"{n} {name}")
        return problems

    def close(self) -> None:
        self.raw.close()
