-- Version 5: a user's key also ignores the accents of Latin letters (taskdb/names.py user_key), so
-- «soy María» and later «soy maria» are one user. The keys are recomputed in Python after this
-- script (taskdb/schema.py STEPS, names.rekey), in the same transaction, on both backends: users whose
-- names now share a key are merged where at most one of them taught anything; where two or more did,
-- they are kept apart (the first created gets the key) and `fbcli db migrate` / `check` say so.
UPDATE users SET key = NULL;
