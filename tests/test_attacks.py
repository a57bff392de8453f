"""Issue 14's attacks, each reproduced as a user or a file would make it (each broke fbcli before).

Items 1-14 of the issue, in order; item 10 (the database deleted under a running session) is in
the task database's tests. Fuzzing of the same boundaries is in tests/test_attacks_fuzz.py.
"""
from __future__ import annotations

import json
import math
import os
import resource
import sqlite3
import stat
import struct
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest
from cache_home import shared_cache_home

from fbcli.errors import TaskDBError
from fbcli.params import new_model
from taskdb import TaskDB, args_key

ROOT = Path(__file__).resolve().parent.parent
VOICE = ROOT / "tests" / "data" / "voice"
KEY = args_key("cube", "table", "middle")
ESC_LINE = "\x1b[2J\x1b]0;pwned\x07 hi"


def _model(center: float = 0.4) -> dict:
    return new_model("fuzzy", center).to_dict()


def _doc(user: str = "ana", utterance: str = "a little more to the left", model: dict | None = None) -> dict:
    """A small valid export: one position event and the parameter it left."""
    m = _model() if model is None else model
    return {"format": "fbcli-export", "version": 1, "user": user,
            "parameters": [{"task": "store", "args_key": KEY, "param": "place.x", "model": m, "value": 0.4}],
            "events": [{"uid": "e1", "time": 1.7e9, "task": "store", "args_key": KEY, "param": "place.x",
                        "kind": "position", "utterance": utterance, "intent": None, "value_before": 0.5,
                        "value_after": 0.4, "model_before": _model(0.5), "model_after": m, "undoes": None,
                        "batch": None, "had_before": False}]}


def _run_limited(args: list[str], tmp_path: Path, input: str = "", timeout: float = 120, **kw):
    """fbcli in a subprocess whose address space is capped at 4 GB (an endless read fails, not the machine)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update({"FBCLI_DB": str(tmp_path / "taskdb.sqlite3"), "XDG_DATA_HOME": str(tmp_path / "data"),
                "XDG_CONFIG_HOME": str(tmp_path / "config"), "XDG_CACHE_HOME": shared_cache_home(),
                "FBCLI_USER": "tester", "NO_COLOR": "1"})

    def cap():
        resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))

    return subprocess.run([sys.executable, *args], input=input, capture_output=True, text=True, env=env,
                          timeout=timeout, cwd=tmp_path, preexec_fn=cap, **kw)


def _no_controls(text: str) -> bool:
    return not any(c in text for c in "\x1b\x07\x08\x9b\u202e")


# ------------------------------------------------------------------ 1. terminal escapes
def test_1_escapes_in_a_piped_line_are_shown_not_sent(run_fbcli):
    r = run_fbcli("--user", "u", input=ESC_LINE + "\n")
    assert r.returncode == 0, r.stderr
    assert _no_controls(r.stdout) and "› ^[[2J^[]0;pwned^G hi" in r.stdout


def test_1_escapes_in_imported_utterances_are_shown_in_history(run_fbcli, tmp_path):
    f = tmp_path / "x.json"
    f.write_text(json.dumps(_doc(utterance="\x1b]0;pwned\x07undo \u202eright")), encoding="utf-8")
    assert run_fbcli("import", str(f)).returncode == 0
    r = run_fbcli("--user", "ana", input="show history\n", env={"COLUMNS": "200"})   # wide: on one line
    assert _no_controls(r.stdout)
    assert "^[]0;pwned^Gundo <U+202E>right" in r.stdout


def test_1_a_user_name_with_escapes_is_shown_by_export_and_import(run_fbcli, tmp_path):
    evil = "\x1b]0;pwned\x07ana"
    f = tmp_path / "x.json"
    f.write_text(json.dumps(_doc(user=evil)), encoding="utf-8")
    r = run_fbcli("import", str(f))                 # a new user of that name: refused, shown (session 9 review)
    assert r.returncode == 2 and _no_controls(r.stdout + r.stderr) and "^[]0;pwned^Gana" in r.stderr
    from taskdb import TaskDB
    with TaskDB.open(str(tmp_path / "taskdb.sqlite3")) as db:   # one an older fbcli let in: imported into
        db.user(evil)
    r = run_fbcli("import", str(f))
    assert r.returncode == 0 and _no_controls(r.stdout + r.stderr) and "^[]0;pwned^Gana" in r.stdout
    r = run_fbcli("export", "--user", evil, "-o", str(tmp_path / "out.json"))
    assert r.returncode == 0 and _no_controls(r.stdout + r.stderr) and "^[]0;pwned^Gana" in r.stderr


def test_1_db_commands_show_the_escapes_in_names_and_paths(run_fbcli, tmp_path):
    evil = "\x1b]0;pwned\x07bob\u202e"
    assert run_fbcli("--user", "ana", "-c", "help").returncode == 0
    r = run_fbcli("db", "rename-user", "ana", evil)             # no new name of that kind (session 9) ...
    assert r.returncode == 2 and _no_controls(r.stdout + r.stderr) and "^[]0;pwned^Gbob<U+202E>" in r.stderr
    from taskdb import TaskDB
    with TaskDB.open(str(tmp_path / "taskdb.sqlite3")) as db:   # ... but a database may hold one already
        db.user(evil)
    r = run_fbcli("db", "rename-user", evil, "bob")
    assert r.returncode == 0 and _no_controls(r.stdout + r.stderr) and "^[]0;pwned^Gbob<U+202E>" in r.stdout
    r = run_fbcli("db", "check", "--db", str(tmp_path / "\x1b[2Jnowhere" / "x.sqlite3"))
    assert r.returncode == 2 and _no_controls(r.stdout + r.stderr) and "^[[2Jnowhere" in r.stderr


def test_1_json_lines_escape_what_a_terminal_would_act_on(run_fbcli):
    r = run_fbcli("--user", "u", "--json", input="a\x9b2J \u202eb\n")
    assert _no_controls(r.stdout)
    assert json.loads(r.stdout)["input"] == "a\x9b2J \u202eb"        # the same text, escaped


# ------------------------------------------------------------------ 2. NUL inside a line
def test_2_nul_is_refused_before_parsing(run_fbcli):
    from fbcli.language import ParseError, default_parser
    with pytest.raises(ParseError, match="NUL"):
        default_parser().parse("a little more\x00 to the left")
    r = run_fbcli("--user", "u", "--json", input="a little more\x00 to the left\n")
    turn = json.loads(r.stdout)
    assert turn["ok"] is False and turn["intent"] is None and "NUL" in turn["error"]


# ------------------------------------------------------------------ 3. empty values
@pytest.mark.parametrize("flag", ["--user", "--db", "--config"])
def test_3_empty_option_values_are_refused(run_fbcli, flag):
    r = run_fbcli(flag, "", input="help\n")
    assert r.returncode == 2 and "must not be empty" in r.stderr and "Traceback" not in r.stderr


@pytest.mark.parametrize("args", [("db", "rename-user", "teach", ""), ("db", "rename-user", " ", "ana"),
                                  ("import", "")])
def test_3_empty_arguments_are_refused_as_arguments(run_fbcli, args):
    """An argument has no default to fall back on: its message does not say to leave an option out."""
    for lang, empty, option in (("en", "must not be empty", "leave the option out"),
                                ("es", "no puede estar vacío", "omite la opción")):
        r = run_fbcli("--lang", lang, *args)
        assert r.returncode == 2 and empty in r.stderr and option not in r.stderr, r.stderr


def test_3_empty_user_in_the_config_is_reported(run_fbcli, tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('user = ""\n', encoding="utf-8")
    r = run_fbcli("--config", str(cfg), input="help\n", env={"FBCLI_USER": ""})
    assert r.returncode == 0 and "'user' must be a non-empty name" in r.stderr


# ------------------------------------------------------------------ 4. seeds
@pytest.mark.parametrize("seed", ["-1", "1.5", "x", str(2**64)])
def test_4_bad_seeds_are_usage_errors(run_fbcli, seed):
    r = run_fbcli("--seed", seed, input="help\n")
    assert r.returncode == 2 and "--seed" in r.stderr and "internal error" not in r.stderr


@pytest.mark.parametrize("rate", ["nan", "0", "-1", "inf"])
def test_4_bad_rates_are_usage_errors(run_fbcli, rate):
    r = run_fbcli("--realtime", "--rate", rate, input="help\n")
    assert r.returncode == 2 and "--rate" in r.stderr and "internal error" not in r.stderr


# ------------------------------------------------------------------ 5. deep nesting
def test_5_deeply_nested_config_gives_the_defaults(run_fbcli, tmp_path):
    cfg = tmp_path / "deep.toml"
    cfg.write_text("a = " + "[" * 100_000 + "]" * 100_000 + "\n", encoding="utf-8")
    r = run_fbcli("--config", str(cfg), input="help\n")
    assert r.returncode == 0 and "nested too deeply" in r.stderr


def test_5_deeply_nested_import_is_refused(run_fbcli, tmp_path):
    f = tmp_path / "deep.json"
    f.write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
    r = run_fbcli("import", str(f))
    assert r.returncode == 2 and "nested too deeply" in r.stderr and "nothing was changed" in r.stderr


# ------------------------------------------------------------------ 6. endless inputs
def test_6_dev_zero_as_config_or_import_is_refused(tmp_path):
    r = _run_limited(["-m", "fbcli", "--config", "/dev/zero", "--user", "u"], tmp_path, input="help\n")
    assert r.returncode == 0 and "not a regular file" in r.stderr
    r = _run_limited(["-m", "fbcli", "import", "/dev/zero"], tmp_path)
    assert r.returncode == 2 and "not a regular file" in r.stderr


def test_6_a_fifo_as_config_or_import_does_not_block(tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    r = _run_limited(["-m", "fbcli", "--config", str(fifo), "--user", "u"], tmp_path, input="help\n", timeout=60)
    assert r.returncode == 0 and "not a regular file" in r.stderr
    r = _run_limited(["-m", "fbcli", "import", str(fifo)], tmp_path, timeout=60)
    assert r.returncode == 2 and "not a regular file" in r.stderr


def test_6_oversized_config_and_import_are_refused_unread(run_fbcli, tmp_path):
    from fbcli.config import MAX_CONFIG_BYTES
    from fbcli.transfer import MAX_IMPORT_BYTES
    cfg = tmp_path / "big.toml"
    cfg.write_text("# padding\n" * (MAX_CONFIG_BYTES // 10 + 1), encoding="utf-8")
    r = run_fbcli("--config", str(cfg), input="help\n")
    assert r.returncode == 0 and "larger than 1 MiB" in r.stderr
    big = tmp_path / "big.json"
    with open(big, "wb") as f:
        f.truncate(MAX_IMPORT_BYTES + 1)                    # sparse: nothing to write, much to read
    r = run_fbcli("import", str(big))
    assert r.returncode == 2 and "larger than 64 MiB" in r.stderr


# ------------------------------------------------------------------ 7. poisoned imports
def _fuzzy(**change) -> dict:
    m = _model()
    m.update(change)
    return m


POISON = {
    "negative spread": _fuzzy(alpha_l=-0.5),
    "zero spread": _fuzzy(alpha_l=0),
    "absurd spread": _fuzzy(alpha_l=1e300),
    "large spread": _fuzzy(alpha_r=50.0),
    "extra key": _fuzzy(colour="red"),
    "beta kind on fuzzy fields": _fuzzy(kind="beta"),
    "exotic shape": _fuzzy(left="exotic"),
    "negative prior": _fuzzy(prior=-1.0),
    "centre as text": _fuzzy(center="0.5"),
    "centre off the scale": _fuzzy(center=7.0),
    "streak as bool": _fuzzy(streak=True),
    "missing spread": {k: v for k, v in _model().items() if k != "alpha_r"},
    "bad steps": _fuzzy(steps=[0.1, 0.2]),
    "beta below 1": {"kind": "beta", "alpha": 0.5, "beta": 3, "integer": False, "streak": 0, "prior": 0.1},
    "unknown kind": {"kind": "gaussian", "center": 0.5},
}


@pytest.mark.parametrize("name", list(POISON))
def test_7_a_poisoned_model_refuses_the_whole_file(tmp_path, name):
    from fbcli.transfer import import_file
    doc = _doc()
    doc["parameters"].append({"task": "store", "args_key": KEY, "param": "speed", "model": POISON[name],
                              "value": 0.5})
    f, db = tmp_path / "x.json", tmp_path / "t.sqlite3"
    f.write_text(json.dumps(doc), encoding="utf-8")
    with pytest.raises(TaskDBError, match="nothing was changed"):
        import_file(str(db), str(f))
    assert not db.exists() or TaskDB.open(str(db)).parameters("ana") == {}


def test_7_infinity_spelt_in_the_file_is_refused(tmp_path):
    from fbcli.transfer import import_file
    f = tmp_path / "x.json"
    f.write_text(json.dumps(_doc(model=_fuzzy(alpha_l="INF"))).replace('"INF"', "1e999"), encoding="utf-8")
    with pytest.raises(TaskDBError, match="finite"):
        import_file(str(tmp_path / "t.sqlite3"), str(f))


@pytest.mark.parametrize("where", ["user", "utterance", "intent key"])
def test_7_a_lone_surrogate_anywhere_in_the_file_is_refused_whole(run_fbcli, tmp_path, where):
    doc = _doc(user="\ud800ana" if where == "user" else "ana",
               utterance="left \udcff" if where == "utterance" else "a little more to the left")
    if where == "intent key":
        doc["events"][0]["intent"] = {"kind": "meta", "\udfff": 1}
    f = tmp_path / "x.json"
    f.write_text(json.dumps(doc), encoding="utf-8")                      # json.dumps writes them as \uXXXX
    r = run_fbcli("import", str(f))
    assert r.returncode == 2 and "not valid Unicode" in r.stderr and "internal error" not in r.stderr, r.stderr
    r = run_fbcli("--lang", "es", "import", str(f))
    assert "el archivo: contiene texto que no es Unicode válido" in r.stderr
    with TaskDB.open(str(tmp_path / "taskdb.sqlite3")) as db:
        assert db.event_count() == 0 and db.users() == []


def test_7_learning_state_keys_are_accepted(tmp_path):
    from fbcli.transfer import import_file
    m = _fuzzy(steps=[0.05, 0.1, 0.15, 0.2, 0.3], approvals=3, last_level=2)
    f = tmp_path / "x.json"
    f.write_text(json.dumps(_doc(model=m)), encoding="utf-8")
    assert import_file(str(tmp_path / "t.sqlite3"), str(f)).events_added == 1
    with TaskDB.open(str(tmp_path / "t.sqlite3")) as db:
        assert db.parameters("ana")[("store", KEY, "place.x")]["steps"] == m["steps"]


# ------------------------------------------------------------------ 8-9. WAV files
def _wav_bytes(*, channels: int = 1, rate: int = 16000, bits: int = 16, data: bytes | None = b"\0\0" * 1600,
               data_size: int | None = None) -> bytes:
    fmt = struct.pack("<HHIIHH", 1, channels, rate, (rate * channels * bits // 8) & 0xFFFFFFFF,
                      (channels * bits // 8) & 0xFFFF, bits)
    body = b"fmt " + struct.pack("<I", len(fmt)) + fmt
    if data is not None:
        body += b"data" + struct.pack("<I", len(data) if data_size is None else data_size) + data
    return b"RIFF" + struct.pack("<I", 4 + len(body)) + b"WAVE" + body


BAD_WAVS = {
    "header and no data": _wav_bytes(data=b""),
    "no data chunk": _wav_bytes(data=None),
    "65535 channels": _wav_bytes(channels=65535, data=b"\0" * 65535 * 2 * 4),
    "4294967295 Hz": _wav_bytes(rate=4294967295),
    "0 channels": _wav_bytes(channels=0),
    "12-bit": _wav_bytes(bits=12),
}


@pytest.mark.parametrize("name", list(BAD_WAVS))
def test_8_bad_wav_headers_are_voice_errors(tmp_path, name):
    from fbcli.voice import audio
    from fbcli.voice.errors import VoiceError
    p = tmp_path / "bad.wav"
    p.write_bytes(BAD_WAVS[name])
    with pytest.raises(VoiceError) as e:
        audio.load(p)
    assert str(p) in e.value.message("en") and str(p) in e.value.message("es")


@pytest.mark.audio
def test_8_one_bad_file_does_not_stop_the_others(run_fbcli, tmp_path):
    pytest.importorskip("pocketsphinx")
    bad = []
    for i, name in enumerate(("header and no data", "65535 channels", "4294967295 Hz")):
        p = tmp_path / f"bad{i}.wav"
        p.write_bytes(BAD_WAVS[name])
        bad.append(str(p))
    good = str(VOICE / "cmd_store_screwdriver_shelf.wav")
    r = run_fbcli("listen", "--wav", bad[0], good, bad[1], bad[2], "--json")
    answers = [json.loads(line) for line in r.stdout.splitlines()]
    assert [a["file"] for a in answers] == [bad[0], good, bad[1], bad[2]]
    # the good file is decoded between the bad ones (heard right; act or confirm by its confidence:
    # `ok` is true only for act), each bad one gets its own error
    assert answers[1]["heard"] == "put the screwdriver on the shelf" and answers[1]["outcome"] in ("act", "confirm")
    assert [a["ok"] for a in answers[::2]] == [False, False] and not answers[3]["ok"]
    assert all(a.get("error") for a in (answers[0], answers[2], answers[3]))
    assert r.returncode == 1 and "internal error" not in r.stdout + r.stderr


def test_9_an_hour_of_audio_is_refused_without_reading_it(tmp_path):
    p = tmp_path / "hour.wav"
    n = 3600 * 16000 * 2
    head = _wav_bytes(data=b"", data_size=n)
    with open(p, "wb") as f:
        f.write(head)
        f.truncate(len(head) + n)                      # sparse: 115 MB of silence on no disk space
    code = "import sys\nfrom fbcli.voice import audio\ntry:\n    audio.load(sys.argv[1])\n" \
           "except Exception as e:\n    print(type(e).__name__, e)\n"
    r = _run_limited(["-c", code, str(p)], tmp_path)
    assert r.stdout.startswith("VoiceError") and "at most 60 s" in r.stdout, r.stdout + r.stderr


def test_9_long_audio_is_read_in_bounded_memory(tmp_path):
    """50 s of 8-channel audio: the peak stays near the mono result (the channels are mixed chunk by
    chunk), not the whole file decoded as float frames (16x the mono result, 20x measured before)."""
    import tracemalloc

    from fbcli.voice import audio
    rate, seconds, channels = 16000, 50, 8
    x = (np.sin(np.arange(rate * seconds) * 0.05) * 8000).astype("<i2")
    p = tmp_path / "long.wav"
    p.write_bytes(_wav_bytes(channels=channels, rate=rate, data=np.repeat(x, channels).tobytes()))
    del x
    mono_bytes = rate * seconds * 8
    tracemalloc.start()
    a = audio.load(p)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert a.rate == 16000 and abs(a.seconds - seconds) < 0.01 and a.samples.max() > 7000
    assert peak < 4 * mono_bytes, peak


# ------------------------------------------------------------------ 11. export -o
def _teach(db: Path, user: str = "ana") -> None:
    with TaskDB.open(str(db)) as t:
        t.record(user, "store", KEY, "place.x", "position", "more to the left", None, 0.5, 0.4, None, _model())


def test_11_export_writes_through_a_symlink(run_fbcli, tmp_path):
    _teach(tmp_path / "taskdb.sqlite3")
    target, link = tmp_path / "real.json", tmp_path / "link.json"
    target.write_text("old")
    link.symlink_to(target)
    r = run_fbcli("export", "--user", "ana", "-o", str(link))
    assert r.returncode == 0, r.stderr
    assert link.is_symlink() and json.loads(target.read_text())["user"] == "ana"
    assert str(target) in r.stderr                       # says what was written


def test_11_export_writes_into_a_fifo_without_replacing_it(run_fbcli, tmp_path):
    _teach(tmp_path / "taskdb.sqlite3")
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_text()), daemon=True)
    reader.start()
    r = run_fbcli("export", "--user", "ana", "-o", str(fifo), timeout=120)
    reader.join(60)
    assert r.returncode == 0, r.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and json.loads(got[0])["user"] == "ana"


def test_11_export_never_replaces_a_device_node(run_fbcli, tmp_path):
    _teach(tmp_path / "taskdb.sqlite3")
    node = tmp_path / "null"
    try:
        os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))      # our own /dev/null
    except (PermissionError, OSError):
        pytest.skip("cannot make a device node here")
    r = run_fbcli("export", "--user", "ana", "-o", str(node))
    assert r.returncode == 0, r.stderr
    assert stat.S_ISCHR(os.lstat(node).st_mode)


def test_11_export_refuses_a_directory(run_fbcli, tmp_path):
    _teach(tmp_path / "taskdb.sqlite3")
    d = tmp_path / "adir"
    d.mkdir()
    r = run_fbcli("export", "--user", "ana", "-o", str(d))
    assert r.returncode == 2 and "not a regular file" in r.stderr and d.is_dir() and not list(d.iterdir())


# ------------------------------------------------------------------ 12. the grammar cache
def test_12_a_planted_pickle_cache_does_not_run(tmp_path):
    """The cache of old was marshal + pickle: a file of that layout with a payload that makes a
    directory when unpickled. Reading it (what fbcli does with the file at every start, before any
    cold build) must refuse it without running it."""
    import marshal
    import pickle
    import zlib

    from fbcli.language import cache, grammar
    marker = tmp_path / "pwned"

    class Evil:
        def __reduce__(self):
            return (os.mkdir, (str(marker),))

    data = {"terminals": [], "ignore": [], "start": 0, "end": 0, "states": [marshal.dumps({})], "rules": [],
            "state_scanner": [0], "scanners": [pickle.dumps(Evil())]}
    key = cache.key(grammar.grammar_text(), grammar.HAVE_REGEX)
    d = tmp_path / "cache" / "fbcli"
    d.mkdir(parents=True)
    payload = marshal.dumps(data)
    Path(cache.path_for(str(d), key)).write_bytes(b"fbcli-grammar-1\n" + key + zlib.crc32(payload).to_bytes(4, "big")
                                                  + payload)
    assert cache.read(cache.path_for(str(d), key), key) is None and not marker.exists()


def test_12_the_cache_is_plain_json_and_int_arrays_behind_its_checks(tmp_path):
    from array import array

    from fbcli.language import cache
    (f,) = (Path(shared_cache_home()) / "fbcli").glob("grammar-*.fbcache")    # as Parser() wrote it
    blob = f.read_bytes()
    magic, key_line, digest, head, arrays = blob.split(b"\n", 4)
    assert magic + b"\n" == cache.MAGIC and len(key_line) == len(digest) == 64
    head = json.loads(head)                               # JSON, then raw ints: nothing that can run
    assert set(head) == {"data", "arrays"} and isinstance(head["data"]["scanners"][0], list)
    assert all(t == "i" for _name, t, _n in head["arrays"])
    assert len(arrays) == sum(n for _name, _t, n in head["arrays"]) * array("i").itemsize


# ------------------------------------------------------------------ 13. permissions
def _mode(p: Path) -> int:
    return stat.S_IMODE(os.stat(p).st_mode)


def test_13_a_piped_start_keeps_data_private(run_fbcli, tmp_path):
    from fbcli.language import grammar
    r = run_fbcli("--user", "u", input="help\n", env={"FBCLI_DB": ""})
    assert r.returncode == 0, r.stderr
    data = tmp_path / "data" / "fbcli"
    assert _mode(data) == 0o700 and _mode(data / "taskdb.sqlite3") == 0o600
    # the grammar cache a cold build writes (the same code for any grammar text: a small one here)
    cache = tmp_path / "cache" / "fbcli"
    grammar.build(None, cache_dir=str(cache), text='start: "go"\n%ignore " "\n')
    assert _mode(cache) == 0o700 and [_mode(p) for p in cache.iterdir()] == [0o600]


def test_13_the_repl_history_is_private_and_loose_dirs_are_tightened(tmp_path, monkeypatch):
    from prompt_toolkit.history import FileHistory

    from fbcli import repl
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path))
    (tmp_path / "fbcli").mkdir(mode=0o755)
    os.chmod(tmp_path / "fbcli", 0o755)                  # as an older interactive start left it
    old = os.umask(0o022)
    try:
        path = repl.history_file()
        FileHistory(str(path)).store_string("put the cube in the middle of the table")
    finally:
        os.umask(old)
    assert _mode(path.parent) == 0o700 and _mode(path) == 0o600


# ------------------------------------------------------------------ 14. nothing non-finite written
def test_14_a_turn_json_line_is_always_strict_json():
    import io

    from fbcli.batch import run_json
    from fbcli.turn import Turn

    class Session:
        def handle(self, line):
            return Turn(input=line, ok=True, message="m", robot_state={"object": "cube", "force": math.inf,
                                                                       "object_position": [math.nan, 0.0, 1.0]})

    out = io.StringIO()
    run_json(Session(), io.StringIO("press the button\n"), out)

    def refuse(name):
        raise AssertionError(f"{name} in a JSON line")

    d = json.loads(out.getvalue(), parse_constant=refuse)
    assert d["robot"]["force"] is None and d["robot"]["object_position"] == [None, 0.0, 1.0]


def test_14_the_database_refuses_non_finite_models_and_values(tmp_path):
    with TaskDB.open(str(tmp_path / "t.sqlite3")) as db:
        with pytest.raises(TaskDBError):
            db.record("ana", "store", KEY, "place.x", "accuracy", None, None, 0.5, 0.5, None,
                      _fuzzy(alpha_l=math.inf))
        with pytest.raises(TaskDBError):
            db.record("ana", "store", KEY, "place.x", "accuracy", None, None, 0.5, math.nan, None, _model())
        assert db.parameters("ana") == {}


def test_14_an_export_never_holds_infinity(run_fbcli, tmp_path):
    db = tmp_path / "taskdb.sqlite3"
    _teach(db)
    c = sqlite3.connect(db)                             # a row written by something else than fbcli
    c.execute("UPDATE learned SET model = ?", (json.dumps(_fuzzy(alpha_l="INF")).replace('"INF"', "1e999"),))
    c.commit()
    c.close()
    r = run_fbcli("export", "--user", "ana", "-o", str(tmp_path / "out.json"))
    assert r.returncode == 2 and "not finite" in r.stderr and not (tmp_path / "out.json").exists()


# ------------------------------------------------------------------ 15. bytes that are not UTF-8 on the command line
def _run_bytes(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    """fbcli with `args` (lone surrogates stand for the bytes that are not UTF-8: subprocess sends
    them as those bytes), its output as bytes."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update(FBCLI_DB=str(tmp_path / "taskdb.sqlite3"), XDG_DATA_HOME=str(tmp_path / "data"),
               XDG_CONFIG_HOME=str(tmp_path / "config"), XDG_CACHE_HOME=shared_cache_home(), FBCLI_USER="tester")
    return subprocess.run([sys.executable, "-m", "fbcli", *args], capture_output=True, env=env, timeout=300,
                          cwd=tmp_path)


@pytest.mark.parametrize("args", [("parse", "--json", "put the cube \udcff on the shelf"),
                                  ("--json", "-c", "\udcff\udcfehelp")])
def test_15_json_of_an_argument_that_is_not_utf8_is_still_utf8(tmp_path, args):
    r = _run_bytes(tmp_path, *args)
    line = json.loads(r.stdout.decode("utf-8"))          # strict: the old output held the raw byte
    assert "\ufffd" in line["input"] and not line["ok"] and b"Traceback" not in r.stderr


@pytest.mark.parametrize("args", [("--user", "an\udcffa", "-c", "help"), ("export", "--user", "\udcff"),
                                  ("report", "--user", "\udcff"), ("db", "rename-user", "tester", "x\udcff")])
def test_15_a_user_name_that_is_not_utf8_is_a_usage_error_and_changes_nothing(tmp_path, args):
    r = _run_bytes(tmp_path, *args)
    err = r.stderr.decode("utf-8")
    assert r.returncode == 2 and "is not valid UTF-8 text" in err and "internal error" not in err, err
    assert not (tmp_path / "taskdb.sqlite3").exists()                   # refused before anything opened


def test_3_a_user_name_with_a_path_separator_or_control_character_is_refused(run_fbcli):
    """--user, $FBCLI_USER and a new name are refused, said in the operator's language, rather than kept
    or cut; a full-width name is the same user as the one typed plainly."""
    for args, env, en in [(("--user", "../../x"), {}, "a user name cannot contain '/' or '\\': '../../x'"),
                          (("--user", "a\tb"), {}, "control characters"),
                          ((), {"FBCLI_USER": "ana/b"}, "'ana/b' (from $FBCLI_USER, the config or the OS)"),
                          (("db", "rename-user", "tester", "x\\y"), {}, "cannot contain '/' or '\\'")]:
        r = run_fbcli(*args, "-c", "help", env=env) if args[:1] != ("db",) else run_fbcli(*args, env=env)
        assert r.returncode == 2 and en in r.stderr and "Traceback" not in r.stderr, r.stderr
    r = run_fbcli("--lang", "es", "--user", "../x", "-c", "help")
    assert r.returncode == 2 and "no puede contener «/» ni «\\»" in r.stderr
    assert run_fbcli("--user", "teach", "-c", "help").returncode == 0
    r = run_fbcli("--user", "ｔｅａｃｈ", "--json", "-c", "I am ｔｅａｃｈ")
    assert json.loads(r.stdout)["message"].startswith("Hello, teach."), r.stdout
    r = run_fbcli("db", "check", "--json")
    assert json.loads(r.stdout)["counts"]["users"] == 1          # one user: teach
