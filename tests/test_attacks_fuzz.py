"""Generated hostile inputs for the three readers of outside files: the import validator, the config
loader and the WAV reader. Each either accepts the input, or refuses it with its own error; nothing
else (no other exception, so no internal error a user would see)."""
from __future__ import annotations

import copy
import json
import math
import struct

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fbcli.errors import TaskDBError
from fbcli.params import model_from_dict, new_model
from taskdb import args_key
from taskdb.exchange import validate_export
from taskdb.validate import MAX_SPREAD

FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
KEY = args_key("cube", "table", "middle")

json_leaf = st.one_of(st.none(), st.booleans(), st.integers(-2**70, 2**70),
                      st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=20))
json_value = st.recursive(json_leaf, lambda c: st.one_of(st.lists(c, max_size=4),
                                                         st.dictionaries(st.text(max_size=8), c, max_size=4)),
                          max_leaves=20)


def _valid_doc() -> dict:
    m = new_model("fuzzy", 0.4).to_dict()
    b = new_model("beta", 0.3).to_dict()
    return {"format": "fbcli-export", "version": 1, "user": "ana",
            "parameters": [{"task": "store", "args_key": KEY, "param": "place.x", "model": m, "value": 0.4},
                           {"task": "store", "args_key": KEY, "param": "speed", "model": b, "value": 0.3}],
            "events": [{"uid": "e1", "time": 1.7e9, "task": "store", "args_key": KEY, "param": "place.x",
                        "kind": "position", "utterance": "more to the left", "intent": {"kind": "correction"},
                        "value_before": 0.5, "value_after": 0.4, "model_before": None, "model_after": m,
                        "undoes": None, "batch": None, "had_before": False},
                       {"uid": "e2", "time": 1.7e9 + 1, "task": "store", "args_key": KEY, "param": "place.x",
                        "kind": "undo", "utterance": "undo", "intent": None, "value_before": 0.4,
                        "value_after": 0.5, "model_before": m, "model_after": None, "undoes": "e1",
                        "batch": None, "had_before": True}]}


# A path into the valid document and the value put there.
_PATHS = [("user",), ("version",), ("parameters",), ("events",), ("parameters", 0), ("parameters", 0, "task"),
          ("parameters", 0, "param"), ("parameters", 0, "value"), ("parameters", 0, "args_key"),
          ("events", 0, "uid"), ("events", 0, "time"), ("events", 0, "kind"), ("events", 0, "utterance"),
          ("events", 0, "intent"), ("events", 1, "undoes"), ("events", 0, "value_after"),
          ("events", 0, "had_before")]
_MODEL_KEYS = ["kind", "center", "alpha_l", "alpha_r", "left", "right", "streak", "prior", "alpha", "beta",
               "integer", "steps", "approvals", "last_level", "source", "extra"]


def _set(doc: dict, path: tuple, value) -> None:
    node = doc
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


def _accepted_models_are_sound(doc) -> None:
    for row in list(doc.parameters) + [e for e in doc.events if e.model_after]:
        text = row.model if hasattr(row, "model") else row.model_after
        m = model_from_dict(json.loads(text))           # what the session will build from it
        assert 0.0 <= m.center <= 1.0 and 0.0 < m.dispersion <= MAX_SPREAD and math.isfinite(m.dispersion)


@FUZZ
@given(st.sampled_from(_PATHS), json_value)
def test_validator_on_a_document_with_one_part_replaced(path, value):
    doc = _valid_doc()
    _set(doc, path, value)
    try:
        out = validate_export(copy.deepcopy(doc))
    except TaskDBError as e:
        assert "nothing was changed" in e.message("en") and "no se ha cambiado nada" in e.message("es")
        return
    _accepted_models_are_sound(out)


@FUZZ
@given(st.sampled_from(["parameters", "events"]), st.sampled_from(_MODEL_KEYS), json_value,
       st.booleans())
def test_validator_on_a_model_with_one_key_changed(where, key, value, drop):
    doc = _valid_doc()
    model = doc["parameters"][0]["model"] if where == "parameters" else doc["events"][0]["model_after"]
    model = dict(model)
    if drop:
        model.pop(key, None)
    else:
        model[key] = value
    if where == "parameters":
        doc["parameters"][0]["model"] = model
    else:
        doc["events"][0]["model_after"] = model
    try:
        out = validate_export(doc)
    except TaskDBError:
        return
    _accepted_models_are_sound(out)


@FUZZ
@given(json_value)
def test_validator_on_any_json(value):
    try:
        validate_export(value)
    except TaskDBError:
        pass


# ------------------------------------------------------------------ config loader
toml_line = st.one_of(
    st.builds(lambda k, v: f"{k} = {v}", st.sampled_from(["user", "model", "rules", "lang", "plot", "history_size",
                                                           "x", "user.name"]),
              st.one_of(st.integers().map(str), st.text(max_size=12).map(json.dumps),
                        st.sampled_from(['""', "[", "{", "[[[[1]]]]", "{a={b={c=1}}}", "1e999", "nan", "true",
                                         "'''", '"\\u0000"', "inf"]))),
    st.text(max_size=30))


@FUZZ
@given(st.one_of(st.lists(toml_line, max_size=8).map("\n".join), st.binary(max_size=200)))
def test_config_loader_never_raises(tmp_path_factory, text):
    from fbcli import config
    p = tmp_path_factory.mktemp("cfg") / "c.toml"
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text, encoding="utf-8", errors="surrogatepass")
    cfg, warnings = config.load(str(p))
    assert isinstance(cfg, config.Config) and all(isinstance(w, str) for w in warnings)
    assert cfg.user is None or cfg.user.strip()
    for key, allowed in config.CHOICES.items():
        assert getattr(cfg, key) in (None, *allowed)


# ------------------------------------------------------------------ WAV reader
def _wav(tag, channels, rate, bits, data: bytes, data_size, extra_chunks: bytes, fmt_size) -> bytes:
    fmt = struct.pack("<HHIIHH", tag, channels, rate, 0, 0, bits)
    body = extra_chunks + b"fmt " + struct.pack("<I", fmt_size if fmt_size is not None else len(fmt)) + fmt
    body += b"data" + struct.pack("<I", len(data) if data_size is None else data_size) + data
    return b"RIFF" + struct.pack("<I", 4 + len(body)) + b"WAVE" + body


wav_files = st.builds(
    _wav,
    st.sampled_from([0, 1, 3, 0xFFFE, 0x55, 0xFFFF]),
    st.one_of(st.integers(0, 4), st.sampled_from([32, 33, 65535])),
    st.one_of(st.sampled_from([0, 999, 1000, 8000, 16000, 44100, 192000, 192001, 2**32 - 1]), st.integers(0, 2**32 - 1)),
    st.sampled_from([0, 1, 8, 12, 16, 24, 32, 64, 65535]),
    st.binary(max_size=4000),
    st.one_of(st.none(), st.integers(0, 2**32 - 1)),
    st.one_of(st.just(b""), st.binary(max_size=40).map(lambda b: b"LIST" + struct.pack("<I", len(b)) + b)),
    st.one_of(st.none(), st.integers(0, 2**32 - 1)))


@FUZZ
@given(st.one_of(wav_files, st.binary(max_size=200), wav_files.map(lambda b: b[:len(b) // 2])))
def test_wav_reader_accepts_or_refuses(tmp_path_factory, blob):
    import numpy as np

    from fbcli.voice import audio
    from fbcli.voice.errors import VoiceError
    p = tmp_path_factory.mktemp("wav") / "x.wav"
    p.write_bytes(blob)
    try:
        a = audio.load(p)
    except VoiceError as e:
        assert str(p) in e.message("en")
        return
    assert a.rate == audio.RATE and a.samples.dtype == np.int16 and len(a.samples) > 0
