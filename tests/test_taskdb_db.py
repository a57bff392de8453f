"""TaskDB on real SQLite files: learned parameters per user, transactions, undo, reset, log and replay."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fbcli.errors import TaskDBError
from taskdb import SCHEMA_VERSION, TaskDB, args_key, default_db_path

KEY = args_key("screwdriver", "shelf", "left")


def fz(a: float, s: float = 0.2, n: int = 0) -> dict:
    return {"kind": "fuzzy-lr", "a": a, "alpha_l": s, "alpha_r": s, "n": n}


@pytest.fixture
def db(fbcli_db_target):
    """The task database on each backend: an SQLite file, a PostgreSQL database."""
    d = TaskDB.open(fbcli_db_target)
    yield d
    d.close()


def fb(db, user, a_before, a_after, param="place.x", task="store", key=KEY, kind="position", utt="more right"):
    return db.record(user, task, key, param, kind, utt, {"kind": "correction"}, a_before, a_after,
                     fz(a_before), fz(a_after))


def test_open_sets_wal_busy_timeout_and_synchronous_normal(tmp_path):
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    c = db._conn.raw
    assert c.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    assert c.execute("PRAGMA synchronous").fetchone()[0] == 1          # NORMAL
    assert c.execute("PRAGMA busy_timeout").fetchone()[0] >= 1000
    assert c.execute("PRAGMA foreign_keys").fetchone()[0] == 1
    assert db.schema_version == SCHEMA_VERSION
    db.close()


def test_memory_database_works():
    with TaskDB.open(":memory:") as m:
        fb(m, "ana", 0.5, 0.6)
        assert m.learned("ana", "store", KEY, "place.x") == fz(0.6)
        assert m.replay("ana") == m.parameters("ana")


def test_first_run_uses_defaults_then_what_the_user_taught_other_users_untouched(db):
    assert db.learned("ana", "store", KEY, "place.x") is None          # defaults / prior
    fb(db, "ana", 0.15, 0.25)
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.25)
    assert db.learned("bob", "store", KEY, "place.x") is None
    other = args_key("wrench", "shelf", "left")
    assert db.learned("ana", "store", other, "place.x") is None        # other arguments: own key
    fb(db, "bob", 0.15, 0.05)
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.25)


def test_learned_survives_reopening(db_target):
    p = db_target
    with TaskDB.open(p) as d:
        fb(d, "ana", 0.5, 0.7)
    with TaskDB.open(p) as d:
        assert d.learned("ana", "store", KEY, "place.x") == fz(0.7)
        (e,) = d.history("ana")
        assert (e.kind, e.utterance, e.value_before, e.value_after) == ("position", "more right", 0.5, 0.7)
        assert e.model_before == fz(0.5) and e.model_after == fz(0.7) and e.intent == {"kind": "correction"}


def test_user_ids_are_stable(db):
    a = db.user("ana")
    assert db.user("ana") == a != db.user("bob")
    assert fb(db, a, 0.5, 0.6) > 0
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.6)


def test_update_and_event_are_one_transaction(db):
    fb(db, "ana", 0.5, 0.6)
    with pytest.raises(RuntimeError):
        with db.transaction():
            fb(db, "ana", 0.6, 0.7)
            fb(db, "ana", 0.3, 0.2, param="speed")
            raise RuntimeError("boom")
    assert db.parameters("ana") == {("store", KEY, "place.x"): fz(0.6)}
    assert db.event_count("ana") == 1
    assert db.replay("ana") == db.parameters("ana")


def test_read_compute_record_inside_one_transaction_and_nesting(db):
    with db.transaction():
        m = db.learned("ana", "store", KEY, "place.x") or fz(0.5)
        with db.transaction():                      # re-entrant: a savepoint
            db.record("ana", "store", KEY, "place.x", "position", None, None, m["a"], 0.6, m, fz(0.6))
        try:
            with db.transaction():
                fb(db, "ana", 0.3, 0.4, param="speed")
                raise ValueError
        except ValueError:
            pass                                     # only the inner part rolled back
    assert db.parameters("ana") == {("store", KEY, "place.x"): fz(0.6)}
    assert db.event_count() == 1


def test_failed_record_inside_transaction_creates_no_user(db):
    with pytest.raises(TaskDBError):
        with db.transaction():
            db.record("carla", "store", KEY, "place.x", "position", None, None, 0.5, 0.6, None,
                      {"kind": "gaussian", "m": 1})
    assert "carla" not in db.users()
    fb(db, "carla", 0.5, 0.6)                        # the stale id is not reused
    assert db.learned("carla", "store", KEY, "place.x") == fz(0.6)


@pytest.mark.parametrize("model, word", [
    ({"kind": "gaussian", "mu": 0.5}, "kind"),
    ({"a": 0.5}, "kind"),
    ({"kind": "beta", "alpha": float("nan"), "beta": 2}, "finite"),
    ({"kind": "beta", "alpha": float("inf"), "beta": 2}, "finite"),
    ({"kind": "beta"}, "numbers"),
    ("beta", "object"),
])
def test_record_refuses_a_bad_model(db, model, word):
    with pytest.raises(TaskDBError) as e:
        db.record("ana", "store", KEY, "speed", "accuracy", None, None, 0.3, 0.2, None, model)
    assert word in e.value.message_en
    assert db.event_count() == 0 and db.parameters("ana") == {}


@pytest.mark.parametrize("kwargs, word", [
    ({"event_kind": "undo"}, "reserved"), ({"args_key": "not json"}, "JSON"),
    ({"value_after": float("nan")}, "finite"), ({"task": ""}, "task"), ({"user": ""}, "user"),
    ({"intent_json": "{broken"}, "JSON"),
])
def test_record_refuses_bad_arguments(db, kwargs, word):
    args = dict(user="ana", task="store", args_key=KEY, param="place.x", event_kind="position", utterance="x",
                intent_json=None, value_before=0.5, value_after=0.6, model_before=None, model_after=fz(0.6))
    args.update(kwargs)
    with pytest.raises(TaskDBError) as e:
        db.record(**args)
    assert word in e.value.message_en.lower() or word in e.value.message_en
    assert db.event_count() == 0


def test_model_before_filled_from_the_stored_model(db):
    fb(db, "ana", 0.5, 0.6)
    db.record("ana", "store", KEY, "place.x", "approval", "ok", None, 0.6, 0.6, None, fz(0.6, 0.1))
    assert db.history("ana", limit=1)[0].model_before == fz(0.6)


def test_undo_walks_back_and_is_an_event(db):
    fb(db, "ana", 0.5, 0.6)
    fb(db, "ana", 0.6, 0.7)
    fb(db, "ana", 0.7, 0.65)
    fb(db, "bob", 0.5, 0.4)
    r = db.undo("ana", "store", utterance="deshaz")
    assert (r.kind, r.value_before, r.value_after) == ("position", 0.7, 0.65)     # the feedback reverted
    u = db.history("ana", limit=1)[0]                                              # ... and its undo event
    assert u.kind == "undo" and u.utterance == "deshaz" and u.undoes == r.id
    assert u.model_before == fz(0.65) and u.model_after == fz(0.7)
    assert (u.value_before, u.value_after) == (0.65, 0.7)
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.7)
    db.undo("ana", "store")
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.6)
    fb(db, "ana", 0.6, 0.55)                          # a new feedback goes on the stack
    db.undo("ana", "store")
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.6)
    last = db.undo("ana", "store")                   # the first feedback: back to defaults
    assert last.value_before == 0.5 and not last.had_before
    assert db.history("ana", limit=1)[0].model_after is None
    assert db.learned("ana", "store", KEY, "place.x") is None
    assert db.undo("ana", "store") is None           # nothing left
    assert db.learned("bob", "store", KEY, "place.x") == fz(0.4)
    assert db.replay("ana") == db.parameters("ana") == {}
    assert db.event_count("ana") == 4 + 4


def test_undo_reverts_one_feedback_of_several_parameters(db):
    fb(db, "ana", 0.5, 0.6)
    with db.transaction():                            # "OK": every sampled parameter reinforced
        db.record("ana", "store", KEY, "place.x", "approval", "OK", None, 0.6, 0.6, None, fz(0.6, 0.1))
        db.record("ana", "store", KEY, "speed", "approval", "OK", None, 0.3, 0.3, None, fz(0.3, 0.1))
    r = db.undo("ana", "store")
    assert (r.kind, r.param) == ("approval", "speed")
    assert db.parameters("ana") == {("store", KEY, "place.x"): fz(0.6)}
    assert [e.kind for e in db.history("ana", limit=2)] == ["undo", "undo"]


def test_undo_is_per_task_and_takes_back_a_reset(db):
    fb(db, "ana", 0.5, 0.6)
    fb(db, "ana", 0.3, 0.2, task="press", param="force", key=args_key("button", None, None), kind="accuracy")
    assert db.undo("ana", "store").task == "store"
    assert db.learned("ana", "press", args_key("button", None, None), "force") == fz(0.2)
    fb(db, "ana", 0.5, 0.6)
    assert db.reset("ana", "store") == 1
    r = db.undo("ana", "store")                      # the reset taken back: what it forgot is back
    assert r.kind == "reset" and db.learned("ana", "store", KEY, "place.x") == fz(0.6)
    assert db.history("ana", limit=1)[0].undoes == r.id
    assert db.undo("ana", "store").kind == "position"      # ... and undo walks on past it
    assert db.learned("ana", "store", KEY, "place.x") is None
    assert db.undo("ana", "store") is None
    assert db.undo("nobody", "store") is None
    assert db.replay("ana") == db.parameters("ana")


def test_reset_of_every_task_is_one_batch_that_one_undo_takes_back(db):
    cube = args_key("cube", None, None)
    fb(db, "ana", 0.5, 0.6)
    fb(db, "ana", 0.3, 0.4, task="pick", param="speed", key=cube)
    fb(db, "bob", 0.5, 0.9)
    before = db.parameters("ana")
    assert db.reset("ana", None, utterance="reset all", intent_json={"action": "reset", "arg": "all"}) == 2
    assert db.parameters("ana") == {} and db.learned("bob", "store", KEY, "place.x") == fz(0.9)
    resets = db.history("ana", limit=2)
    assert {e.task for e in resets} == {"store", "pick"} and len({e.batch for e in resets}) == 1
    assert resets[0].intent == {"action": "reset", "arg": "all"}
    assert db.undo("ana", "pick").kind == "reset"          # from either task: both come back
    assert db.parameters("ana") == before
    undos = db.history("ana", limit=2)
    assert [e.kind for e in undos] == ["undo", "undo"] and len({e.batch for e in undos}) == 1
    assert db.reset("ana", None) == 2
    fb(db, "ana", 0.5, 0.3, task="pick", param="speed", key=cube)   # pick taught again after the reset
    assert db.undo("ana", "store").kind == "reset"
    assert db.learned("ana", "pick", cube, "speed") == fz(0.3)       # the newer teaching is kept
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.6)
    assert db.replay("ana") == db.parameters("ana")


def test_reset_deletes_that_users_task_and_is_logged(db):
    other = args_key("wrench", "box", None)
    fb(db, "ana", 0.5, 0.6)
    fb(db, "ana", 0.5, 0.4, key=other)
    fb(db, "ana", 0.3, 0.4, task="pick", param="speed", key=args_key("cube", None, None))
    fb(db, "bob", 0.5, 0.9)
    assert db.reset("ana", "store") == 2
    assert db.learned("ana", "store", KEY, "place.x") is None
    assert set(db.parameters("ana")) == {("pick", args_key("cube", None, None), "speed")}
    assert db.learned("bob", "store", KEY, "place.x") == fz(0.9)
    resets = [e for e in db.history("ana") if e.kind == "reset"]
    assert len(resets) == 2 and all(e.model_after is None for e in resets)
    assert db.replay("ana") == db.parameters("ana")
    assert db.reset("ana", "store") == 0


def test_history_newest_first_with_limit_and_task(db):
    for i in range(5):
        fb(db, "ana", i / 10, (i + 1) / 10, utt=f"u{i}")
    fb(db, "ana", 0.3, 0.2, task="pick", param="speed", key=args_key("cube", None, None))
    h = db.history("ana", "store", limit=3)
    assert [e.utterance for e in h] == ["u4", "u3", "u2"]
    assert db.history("ana")[0].task == "pick"
    assert db.history("nobody") == []
    assert json.loads(json.dumps([e.to_json() for e in h]))[0]["utterance"] == "u4"


def test_events_are_append_only(db):
    fb(db, "ana", 0.5, 0.6)
    for sql in ("UPDATE events SET kind = 'x'", "DELETE FROM events"):
        with pytest.raises(Exception, match="append-only"):      # the driver's error: a trigger refuses
            with db.transaction():
                db._conn.execute(sql)
    assert db.event_count() == 1


def test_sessions(db):
    s = db.start_session("ana", {"model": "fuzzy", "seed": 3})
    db.record("ana", "store", KEY, "place.x", "position", None, None, 0.5, 0.6, None, fz(0.6), session=s)
    db.end_session(s)
    assert db.history("ana")[0].session == s
    started, ended = db._conn.execute("SELECT started, ended FROM sessions WHERE id = ?", (s,)).fetchone()
    assert ended >= started


HOSTILE = ["Robert'); DROP TABLE events;--", 'a "quoted" name', "x" * 300, "ñandú ü 中文 🤖",
           "' OR '1'='1", "name;\nDELETE FROM learned"]


@pytest.mark.parametrize("name", HOSTILE)
def test_hostile_names_utterances_and_arguments_go_through_bound_parameters(db, name):
    key = args_key(name, "shelf'; --", name[:50])
    eid = db.record(name, "store", key, "place.x", "position", name + " more to the left",
                    {"text": name}, 0.5, 0.4, None, fz(0.4))
    fb(db, "ana", 0.5, 0.6)
    assert db.learned(name, "store", key, "place.x") == fz(0.4)
    (e,) = db.history(name)
    assert e.id == eid and e.user == name and e.utterance == name + " more to the left" and e.args_key == key
    assert set(db.users()) == {name, "ana"}
    assert db.undo(name, "store").id == eid
    assert db.learned(name, "store", key, "place.x") is None
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.6)
    tables = set(db._conn.tables())
    assert {"users", "tasks", "learned", "events", "sessions"} <= tables


def test_default_db_path(tmp_path, monkeypatch):
    monkeypatch.setenv("FBCLI_DB", str(tmp_path / "mine.sqlite3"))
    assert default_db_path() == str(tmp_path / "mine.sqlite3")
    monkeypatch.setenv("FBCLI_DB", ":memory:")
    assert default_db_path() == ":memory:"
    monkeypatch.delenv("FBCLI_DB")
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    p = default_db_path()
    assert p == str(tmp_path / "xdg" / "fbcli" / "taskdb.sqlite3")
    assert (tmp_path / "xdg" / "fbcli").is_dir()                     # created on first use
    with TaskDB.open(p) as d:
        fb(d, "ana", 0.5, 0.6)
    assert (tmp_path / "xdg" / "fbcli" / "taskdb.sqlite3").is_file()


OPS = st.lists(st.tuples(st.sampled_from(["rec", "rec2", "undo", "reset", "tx_fail"]),
                         st.sampled_from(["ana", "bob"]), st.sampled_from(["store", "pick"]),
                         st.sampled_from(["place.x", "speed"]), st.floats(0.0, 1.0)), max_size=25)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(ops=OPS)
def test_learned_always_equals_the_replay_and_a_reference_undo_stack(ops):
    state: dict = {}                       # reference: (user, task, param) -> model
    stacks: dict = {}                      # (user, task) -> batches not undone since the last reset
    with TaskDB.open(":memory:") as m:
        for op, user, task, param, v in ops:
            if op in ("rec", "rec2"):
                params = [param] if op == "rec" else [param, "force"]
                batch = []
                with m.transaction():
                    for p in params:
                        k = (user, task, p)
                        batch.append((k, k in state, state.get(k)))
                        state[k] = fz(v, 0.1 if op == "rec2" else 0.2)
                        m.record(user, task, KEY, p, "position", None, None, None, v, None, state[k])
                stacks.setdefault((user, task), []).append(batch)
            elif op == "undo":
                undone = m.undo(user, task)
                stack = stacks.get((user, task), [])
                assert (undone is None) == (not stack)
                for k, had, before in reversed(stack.pop() if stack else []):
                    if had:
                        state[k] = before
                    else:
                        del state[k]
            elif op == "reset":                    # one batch on the stack: undo brings it back
                gone = sorted(k for k in state if k[:2] == (user, task))
                assert m.reset(user, task) == len(gone)
                if gone:
                    stacks.setdefault((user, task), []).append([(k, True, state[k]) for k in gone])
                for k in gone:
                    del state[k]
            else:
                try:
                    with m.transaction():
                        m.record(user, task, KEY, param, "position", None, None, None, v, None, fz(v))
                        raise KeyError
                except KeyError:
                    pass
            for u in ("ana", "bob"):
                got = m.parameters(u)
                assert got == m.replay(u)
                assert got == {(k[1], KEY, k[2]): mod for k, mod in state.items() if k[0] == u}


def test_taskdb_imports_nothing_heavy():
    code = ("import sys, taskdb, fbcli.transfer\n"
            "print(sorted(m for m in ('numpy', 'scipy', 'pybullet', 'prompt_toolkit', 'fbcli.params')"
            " if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stderr


def test_a_user_is_one_user_in_any_case_and_keeps_the_name_first_typed(db):
    ana = db.user("Ana")
    assert db.user("ana") == db.user("ANA") == db.user("  ana ") == ana
    assert db.users() == ["Ana"] and db.user_name("ana") == "Ana" and db.user_name("bob") is None
    fb(db, "ANA", 0.5, 0.6)
    assert db.learned("ana", "store", KEY, "place.x") == fz(0.6)
    assert db.export_user("ana")["user"] == "Ana"
    nfd = "Jose\u0301"                                   # José with a combining accent
    assert db.user(nfd) == db.user("JOSÉ") == db.user("Jose") == db.user(" jose ")   # accents too (v5)
    assert db.user_name("josé") == db.user_name("JOSE") == nfd                        # shown as first typed
    assert db.user("María Muñoz") == db.user("maria munoz") == db.user("MARÍA MUÑOZ")
    assert db.user("が") != db.user("か")                 # other scripts' marks tell letters apart
    assert db.users() == ["Ana", nfd, "María Muñoz", "か", "が"]


def test_users_differing_in_case_cannot_be_created_twice(db):
    db._conn.execute("INSERT INTO users (name, created, key) VALUES ('ana', 0, 'ana') ON CONFLICT DO NOTHING")
    db.user("Ana")
    with pytest.raises(Exception, match="(?i)unique"):            # the driver's integrity error
        db._conn.execute("INSERT INTO users (name, created, key) VALUES ('ANA', 0, 'ana')")
    assert db.users() == ["ana"]


def test_undoable_names_what_undo_would_revert_and_changes_nothing(db):
    assert db.undoable("ana") is None
    fb(db, "ana", 0.5, 0.6)
    fb(db, "ana", 0.3, 0.2, task="press", param="force", key=args_key("button", None, None), kind="accuracy")
    assert db.undoable("ana").task == "press" and db.undoable("ana", "store").task == "store"
    n = db.event_count("ana")
    db.reset("ana", None)
    assert db.undoable("ana").kind == "reset" and db.event_count("ana") == n + 2
    assert db.undo("ana", None).kind == "reset" and db.undoable("ana").task == "press"


def test_others_learned_all_is_others_learned_of_every_parameter_in_one_read(db):
    """The shared priors' one read per task key: the same lists as one others_learned() per parameter
    (oldest other user first, this user and other keys left out, a damaged row skipped)."""
    pick = args_key("cube", None, None)
    for user, a in (("bea", 0.3), ("ana", 0.5), ("carl", 0.7)):
        fb(db, user, 0.2, a)
        fb(db, user, 0.2, a / 2, param="speed")
        fb(db, user, 0.2, a, task="pick", key=pick)               # another task key: not pooled
    fb(db, "dan", 0.2, 0.9, param="force")
    db._conn.execute("UPDATE learned SET model = 'not json' WHERE user_id = ? AND param = 'force'",
                     (db.user("dan"),))
    every = db.others_learned_all("ana", "store", KEY)
    assert set(every) == {"place.x", "speed"}                       # force: only a damaged row
    for param in ("place.x", "speed", "force", "place.y"):
        assert every.get(param, []) == db.others_learned("ana", "store", KEY, param)
    assert every["place.x"] == [fz(0.3), fz(0.7)] and every["speed"] == [fz(0.15), fz(0.35)]
    assert db.others_learned_all("nobody yet", "store", KEY)["place.x"] == [fz(0.3), fz(0.5), fz(0.7)]
    assert db.others_learned_all("ana", "home", KEY) == {}
