-- Version 3: a unique id per event (export/import dedupe), the batch (one feedback = the events
-- of one transaction, undone together) and whether a learned row existed before the event.
ALTER TABLE events ADD COLUMN uid TEXT;
ALTER TABLE events ADD COLUMN batch TEXT;
ALTER TABLE events ADD COLUMN had_before INTEGER NOT NULL DEFAULT 0;
DROP TRIGGER events_no_update;
UPDATE events SET uid = lower(hex(randomblob(16))), batch = 'e' || id,
                  had_before = (model_before IS NOT NULL);
CREATE TRIGGER events_no_update BEFORE UPDATE ON events
BEGIN SELECT RAISE(ABORT, 'events are append-only'); END;
CREATE UNIQUE INDEX events_uid ON events (uid);
CREATE INDEX events_batch ON events (batch);
