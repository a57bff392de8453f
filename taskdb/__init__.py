"""The task database: schema, migrations, the seed task library and data access (SQLite or PostgreSQL).

    from taskdb import TaskDB, default_db_path, load_library, args_key
    db = TaskDB.open(default_db_path())          # a file, or "postgresql://user@host:port/dbname"
    with db.transaction():                       # read, compute, write: atomic
        model = db.learned("ana", "store", key, "place.x") or default
        db.record("ana", "store", key, "place.x", "position", utterance, intent, v0, v1, model, new)
"""
from taskdb.db import Event, TaskDB, args_key
from taskdb.exchange import ImportResult
from taskdb.library import Library, ParamDef, TaskDef, load_library
from taskdb.paths import default_db_path
from taskdb.schema import SCHEMA_VERSION

__all__ = ["TaskDB", "Event", "ImportResult", "Library", "TaskDef", "ParamDef", "load_library",
           "default_db_path", "args_key", "SCHEMA_VERSION"]
