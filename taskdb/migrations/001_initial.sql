-- Version 1: users, the task library, learned parameters and the append-only feedback log.
PRAGMA application_id = 1178747697;   -- 0x46424331, "FBC1": marks an fbcli task database

CREATE TABLE users (
    id      INTEGER PRIMARY KEY,
    name    TEXT NOT NULL UNIQUE,
    created REAL NOT NULL                  -- Unix time
);

CREATE TABLE tasks (                       -- the task library, one row per (task, library version)
    id         TEXT NOT NULL,
    version    INTEGER NOT NULL,
    definition TEXT NOT NULL,              -- JSON (the task's entry of library.json)
    loaded     REAL NOT NULL,
    PRIMARY KEY (id, version)
);

CREATE TABLE learned (                     -- what each user taught: the current model of a parameter
    user_id  INTEGER NOT NULL REFERENCES users(id),
    task     TEXT NOT NULL,
    args_key TEXT NOT NULL,                -- json.dumps({"object", "place", "region"}, sort_keys=True)
    param    TEXT NOT NULL,
    model    TEXT NOT NULL,                -- JSON model dict with "kind"
    value    REAL,                         -- the last value in use (normalised)
    updated  REAL NOT NULL,
    event_id INTEGER NOT NULL,             -- the event that set it
    PRIMARY KEY (user_id, task, args_key, param)
) WITHOUT ROWID;

CREATE TABLE events (                      -- append-only: every learned value can be rebuilt from it
    id           INTEGER PRIMARY KEY AUTOINCREMENT,
    time         REAL NOT NULL,
    user_id      INTEGER NOT NULL REFERENCES users(id),
    task         TEXT NOT NULL,
    args_key     TEXT NOT NULL,
    param        TEXT NOT NULL,
    kind         TEXT NOT NULL,            -- position | accuracy | approval | ... | undo | reset | import
    utterance    TEXT,
    intent       TEXT,                     -- Intent JSON
    value_before REAL,
    value_after  REAL,
    model_before TEXT,                     -- JSON or NULL (defaults)
    model_after  TEXT,                     -- JSON or NULL (back to defaults)
    undoes       INTEGER REFERENCES events(id)
);
CREATE INDEX events_user_task ON events (user_id, task, id);
CREATE INDEX events_undoes ON events (undoes) WHERE undoes IS NOT NULL;

CREATE TRIGGER events_no_update BEFORE UPDATE ON events
BEGIN SELECT RAISE(ABORT, 'events are append-only'); END;
CREATE TRIGGER events_no_delete BEFORE DELETE ON events
BEGIN SELECT RAISE(ABORT, 'events are append-only'); END;
