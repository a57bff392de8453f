-- Version 4: users are found by a key (NFC + casefold, taskdb/names.py), so "Ana" and "ana" are one
-- user; the name stays as first typed. If an older file already holds several users with one key,
-- the first created gets the key and the others keep theirs NULL: found by their exact name only,
-- their rows and events untouched (the log is append-only).
ALTER TABLE users ADD COLUMN key TEXT;
UPDATE users SET key = fbcli_user_key(name)
 WHERE id IN (SELECT min(id) FROM users GROUP BY fbcli_user_key(name));
CREATE UNIQUE INDEX users_key ON users (key);
