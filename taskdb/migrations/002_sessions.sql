-- Version 2: sessions (one run of fbcli by one user), and each event's session.
CREATE TABLE sessions (
    id      INTEGER PRIMARY KEY,
    user_id INTEGER NOT NULL REFERENCES users(id),
    started REAL NOT NULL,
    ended   REAL,
    info    TEXT                           -- JSON: model family, rules, seed, front end
);
ALTER TABLE events ADD COLUMN session_id INTEGER REFERENCES sessions(id);
