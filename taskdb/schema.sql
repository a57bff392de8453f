-- The current schema (version 5) of an fbcli task database, applied to a new, empty file.
-- Older files are brought here by migrations/NNN_*.sql; tests check both roads give the same tables.
PRAGMA application_id = 1178747697;   -- 0x46424331, "FBC1": marks an fbcli task database

CREATE TABLE users (
    id      INTEGER PRIMARY KEY,
    name    TEXT NOT NULL UNIQUE,              -- as first typed
    created REAL NOT NULL,                 -- Unix time
    key     TEXT                           -- taskdb/names.py user_key(name); NULL: kept apart from a namesake
);
CREATE UNIQUE INDEX users_key ON users (key);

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
    undoes       INTEGER REFERENCES events(id),
    session_id   INTEGER REFERENCES sessions(id),
    uid          TEXT,                     -- unique id, kept across export/import
    batch        TEXT,                     -- the events of one transaction: one feedback
    had_before   INTEGER NOT NULL DEFAULT 0  -- 1 if a learned row existed before this event
);
CREATE INDEX events_user_task ON events (user_id, task, id);
CREATE INDEX events_undoes ON events (undoes) WHERE undoes IS NOT NULL;
CREATE UNIQUE INDEX events_uid ON events (uid);
CREATE INDEX events_batch ON events (batch);

CREATE TRIGGER events_no_update BEFORE UPDATE ON events
BEGIN SELECT RAISE(ABORT, 'events are append-only'); END;
CREATE TRIGGER events_no_delete BEFORE DELETE ON events
BEGIN SELECT RAISE(ABORT, 'events are append-only'); END;

CREATE TABLE sessions (
    id      INTEGER PRIMARY KEY,
    user_id INTEGER NOT NULL REFERENCES users(id),
    started REAL NOT NULL,
    ended   REAL,
    info    TEXT                           -- JSON: model family, rules, seed, front end
);
