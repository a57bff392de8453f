"""`fbcli listen` and `fbcli --voice` end to end, as a user runs them (subprocess)."""
from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import pytest

DATA = Path(__file__).parent / "data" / "voice"


def test_listen_json_one_answer_per_file(run_fbcli, tmp_path):
    pytest.importorskip("pocketsphinx")
    files = [str(DATA / "cmd_store_screwdriver_shelf.wav"), str(DATA / "oog_weather.wav"), str(tmp_path / "missing.wav")]
    r = run_fbcli("listen", "--wav", *files, "--json")
    lines = [json.loads(x) for x in r.stdout.splitlines()]
    assert [a["file"] for a in lines] == files
    assert lines[0]["ok"] and lines[0]["intent"]["task"] == "store"
    assert lines[1] == {"file": files[1], "ok": False, "error": lines[1]["error"]}
    assert lines[2]["ok"] is False and "no such file" in lines[2]["error"]
    assert r.returncode == 1 and "Traceback" not in r.stderr


def test_listen_text_output(run_fbcli):
    pytest.importorskip("pocketsphinx")
    r = run_fbcli("listen", "--wav", str(DATA / "cmd_store_screwdriver_shelf.wav"))
    assert r.returncode == 0, r.stderr
    assert 'heard "put the screwdriver on the shelf"' in r.stdout and "command" in r.stdout


def test_listen_spanish_says_no_model_and_how_to_add_one(run_fbcli):
    r = run_fbcli("listen", "--wav", str(DATA / "ok_ok.wav"), "--lang", "es")
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "modelo acústico" in r.stderr and "FBCLI_VOICE_MODEL_ES" in r.stderr


def test_spanish_model_directory_plugs_in(tmp_path, monkeypatch):
    """A directory laid out as models.py describes is found for Spanish; an incomplete one is refused."""
    from fbcli.voice import models
    from fbcli.voice.errors import VoiceError
    d = tmp_path / "es"
    (d / "acoustic").mkdir(parents=True)
    monkeypatch.setenv("FBCLI_VOICE_MODEL_ES", str(d))
    with pytest.raises(VoiceError, match="not a complete acoustic model"):
        models.find_model("es")
    (d / "acoustic" / "mdef").write_text("x")
    (d / "es.dict").write_text("hola o l a\n")
    m = models.find_model("es")
    assert m.lang == "es" and m.hmm.endswith("acoustic") and m.words() == {"hola"}


def test_spanish_side_of_the_grammar_for_a_spanish_model():
    from fbcli.voice import jsgf
    g = jsgf.generate(None, "es", known_word=lambda w: True)
    vocab = jsgf.vocabulary(g)
    assert {"izquierda", "destornillador", "más"} <= vocab and "screwdriver" not in vocab


def test_voice_session_without_a_device_says_so(tmp_path):
    pytest.importorskip("pocketsphinx")
    from fbcli.voice import session_voice
    from fbcli.voice.errors import VoiceError
    try:
        rec = session_voice.find_recorder()
        rec.start()
        rec.stop()
        pytest.skip("this machine has a sound input device")
    except VoiceError:
        pass
    err = io.StringIO()
    old, sys.stderr = sys.stderr, err
    try:
        code = session_voice.run(None, {"lang": "en"}, stdin=io.StringIO(""), stdout=io.StringIO())
    finally:
        sys.stderr = old
    assert code == 2
    msg = err.getvalue()
    assert ("no sound input device" in msg or "needs a recorder" in msg) and "listen --wav" in msg


def test_no_recorder_on_path_is_explained(tmp_path):
    from fbcli.voice import session_voice
    from fbcli.voice.errors import VoiceError
    with pytest.raises(VoiceError, match="install sox"):
        session_voice.find_recorder(path=str(tmp_path))


def test_help_does_not_import_pocketsphinx():
    import subprocess
    code = "import sys, fbcli.cli as c\ntry:\n    c.main(['--help'])\nexcept SystemExit: pass\nprint('pocketsphinx' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout
    assert out.strip().endswith("False")
