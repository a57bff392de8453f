"""`fbcli listen` and `fbcli --voice` end to end, as a user runs them (subprocess)."""
from __future__ import annotations

import io
import json
import os
import sys
from pathlib import Path

import pytest
from subprocess_budget import Budget, wait_until

DATA = Path(__file__).parent / "data" / "voice"


@pytest.fixture
def voice_cache() -> dict:
    """The environment that gives an fbcli subprocess the run's compiled grammars (voice_shared)."""
    pytest.importorskip("pocketsphinx")
    import voice_shared
    return {"XDG_CACHE_HOME": voice_shared.grammar_cache_home()}


@pytest.mark.audio
def test_listen_json_one_answer_per_file(run_fbcli, tmp_path, voice_cache):
    files = [str(DATA / "ok_ok.wav"), str(DATA / "oog_weather.wav"), str(tmp_path / "missing.wav"),
             str(DATA / "pos_x_l5.wav")]
    r = run_fbcli("listen", "--wav", *files, "--json", env=voice_cache, timeout=None)
    lines = [json.loads(x) for x in r.stdout.splitlines()]
    assert [a["file"] for a in lines] == files
    assert lines[0]["ok"] and lines[0]["outcome"] == "act" and lines[0]["intent"]["kind"] == "approval"
    assert set(lines[1]) == {"file", "ok", "outcome", "heard", "confidence", "error"}
    assert lines[1]["ok"] is False and lines[1]["outcome"] == "refuse" and "not understood" in lines[1]["error"]
    assert lines[2]["ok"] is False and "no such file" in lines[2]["error"]
    # "very much more to the left" (level 5: risky) is asked about, not acted on: ok is true only for act
    assert lines[3]["outcome"] == "confirm" and lines[3]["ok"] is False and lines[3]["intent"]["level"] == 5
    assert r.returncode == 1 and "Traceback" not in r.stderr


@pytest.mark.audio
def test_listen_text_output(run_fbcli, voice_cache):
    r = run_fbcli("listen", "--wav", str(DATA / "ok_ok.wav"), env=voice_cache, timeout=None)
    assert r.returncode == 0, r.stderr
    assert 'heard "okay"' in r.stdout and "approval" in r.stdout
    unsure = run_fbcli("listen", "--wav", str(DATA / "pos_x_l5.wav"), env=voice_cache, timeout=None)
    assert unsure.returncode == 1 and "[would ask to confirm]" in unsure.stdout, unsure.stdout


@pytest.mark.slow
def test_listen_spanish_says_no_model_and_how_to_add_one(run_fbcli):
    r = run_fbcli("listen", "--wav", str(DATA / "ok_ok.wav"), "--lang", "es", timeout=None)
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


@pytest.mark.slow
def test_spanish_side_of_the_grammar_for_a_spanish_model():
    from fbcli.voice import jsgf
    g = jsgf.generate(None, "es", known_word=lambda w: True)
    vocab = jsgf.vocabulary(g)
    assert {"izquierda", "destornillador", "más"} <= vocab and "screwdriver" not in vocab


@pytest.mark.audio
def test_voice_session_without_a_device_says_so(tmp_path):
    pytest.importorskip("pocketsphinx")
    from fbcli.voice import session_voice
    from fbcli.voice.errors import VoiceError
    try:
        session_voice.find_recorder().probe()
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


FAKE_RECORDER = r'''#!{python}
"""A stand-in for sox's `rec`: streams a WAV's samples like a sound device, 4x real time.

Like a device it does not wait for a reader: a chunk that does not fit in the pipe is
lost (an overrun). It writes the file named by FAKE_DONE when the whole WAV was offered.
"""
import os, sys, time, wave
with wave.open(os.environ["FAKE_WAV"], "rb") as w:
    data = w.readframes(w.getnframes())
os.set_blocking(1, False)
for i in range(0, len(data), 3200):                 # 100 ms of audio every 25 ms
    try:
        os.write(1, data[i:i + 3200])
    except BlockingIOError:
        pass
    time.sleep(0.025)
open(os.environ["FAKE_DONE"], "w").close()
time.sleep(600)
'''


def _voice_env(tmp_path, env_extra: dict) -> dict:
    """fbcli's environment: tmp_path/bin (the stand-in recorder) first on PATH, its own database and
    config; env_extra carries XDG_CACHE_HOME (the voice_cache fixture: the run's compiled grammars)."""
    import os
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update({"PATH": f"{tmp_path / 'bin'}{os.pathsep}{env.get('PATH', '')}",
                "FBCLI_DB": str(tmp_path / "db.sqlite3"), "FBCLI_USER": "tester", "NO_COLOR": "1",
                "XDG_CACHE_HOME": str(tmp_path / "cache"), "XDG_CONFIG_HOME": str(tmp_path / "config"), **env_extra})
    return env


def _spawn_voice(tmp_path, env_extra: dict, *args: str):
    """`fbcli --voice` in a subprocess (_voice_env): (proc, output so far, wait_for, reader)."""
    import subprocess
    import threading
    env = _voice_env(tmp_path, env_extra)
    proc = subprocess.Popen([sys.executable, "-m", "fbcli", "--voice", "--seed", "0", *args], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, cwd=tmp_path)
    out: list[str] = []
    reader = threading.Thread(target=lambda: out.extend(iter(lambda: proc.stdout.read(1), "")), daemon=True)
    reader.start()

    def wait_for(cond, what):
        wait_until(cond, proc.pid, what, alive=lambda: proc.poll() is None, output=lambda: "".join(out))

    return proc, out, wait_for, reader


def _finish(proc, reader) -> None:
    """Close fbcli's input (Ctrl-D) and wait for it to end (killed if it does not, within its budget)."""
    try:
        proc.stdin.close()
        wait_until(lambda: proc.poll() is not None, proc.pid, "fbcli to end")
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        reader.join(timeout=10)


def _install_recorder(tmp_path, source: str) -> None:
    bindir = tmp_path / "bin"
    bindir.mkdir(exist_ok=True)
    rec = bindir / "rec"
    rec.write_text(source.replace("{python}", sys.executable))
    rec.chmod(0o755)


@pytest.mark.audio
def test_push_to_talk_hears_a_whole_long_utterance(tmp_path, voice_cache):
    """`fbcli --voice` end to end with a recorder on PATH: Enter, speech longer than a pipe holds, Enter.

    3.8 s of speech is 120 KB, more than a 64 KiB pipe: without draining the recorder while it
    records, the end of the sentence was lost.
    """
    pytest.importorskip("pocketsphinx")
    wav = DATA / "cmd_store_hammer_near.wav"
    _install_recorder(tmp_path, FAKE_RECORDER)
    done = tmp_path / "done"
    proc, out, wait_for, reader = _spawn_voice(tmp_path, {"FAKE_WAV": str(wav), "FAKE_DONE": str(done), **voice_cache})
    try:
        wait_for(lambda: "Press Enter" in "".join(out), "the first prompt")
        proc.stdin.write("\n")
        proc.stdin.flush()
        wait_for(lambda: "listening" in "".join(out), "the recording")
        wait_for(done.exists, "the recorder to offer the whole file")
        proc.stdin.write("\n")
        proc.stdin.flush()
        wait_for(lambda: "heard" in "".join(out) or "not understood" in "".join(out), "the recognition")
    finally:
        _finish(proc, reader)
    text = "".join(out)
    assert proc.returncode == 0, proc.stderr.read()
    heard = text.split('heard: "', 1)[1].split('"', 1)[0] if 'heard: "' in text else ""
    assert heard.startswith("place") and heard.endswith("at the near end of the table"), text


QUEUE_RECORDER = r'''#!{python}
"""A stand-in for sox's `rec` that plays the next WAV of a queue each time it is started.

FAKE_QUEUE names a text file of WAV paths, one a line ("-": 20 ms of silence, e.g. for the
start-up probe: a device streams at once); each start takes the first line off. The samples are
written at once, then it waits.
"""
import os, sys, time, wave
q = os.environ["FAKE_QUEUE"]
lines = open(q).read().splitlines()
first, rest = (lines[0], lines[1:]) if lines else ("-", [])
open(q, "w").write("".join(x + "\n" for x in rest))
if first != "-":
    with wave.open(first, "rb") as w:
        os.write(1, w.readframes(w.getnframes()))
else:
    os.write(1, bytes(640))
open(os.environ["FAKE_QUEUE"] + ".played", "a").write(first + "\n")
time.sleep(600)
'''


def _voice_session(tmp_path, cache_env: dict, wavs: list[str], script: list[str], *extra: str) -> tuple[str, int]:
    """Run `fbcli --voice` with the queue recorder: `script` lines are typed in order; "<rec>" stands for
    Enter (start recording), waiting for the recorder, Enter (stop)."""
    import time
    _install_recorder(tmp_path, QUEUE_RECORDER)
    queue = tmp_path / "queue.txt"
    queue.write_text("".join(x + "\n" for x in ["-", *wavs]))
    played = tmp_path / "queue.txt.played"
    proc, out, wait_for, reader = _spawn_voice(tmp_path, {"FAKE_QUEUE": str(queue), **cache_env}, *extra)

    def n_played() -> int:
        return len(played.read_text().splitlines()) if played.exists() else 0

    try:
        wait_for(lambda: n_played() >= 1, "the device probe")
        for line in script:
            if line == "<rec>":
                before = n_played()
                proc.stdin.write("\n")
                proc.stdin.flush()
                wait_for(lambda: n_played() > before, "the recording")
                time.sleep(0.3)
                proc.stdin.write("\n")
            else:
                proc.stdin.write(line + "\n")
            proc.stdin.flush()
    finally:
        _finish(proc, reader)
    return "".join(out), proc.returncode


@pytest.fixture(scope="module")
def outcomes():
    """The (outcome, heard) of each fixture of the given names ("x.wav" espeak-ng, "people/x.wav"), as
    --voice would decide it while holding."""
    pytest.importorskip("pocketsphinx")
    import voice_shared

    def outcome(name: str) -> tuple[str, str]:
        set_name, file = name.split("/") if "/" in name else ("espeak", name)
        return voice_shared.outcome(set_name, file, holding=True)

    return outcome


CORRECTIONS = ["pos_x_l5.wav", "pos_y_farther5.wav", "pos_z_lower5.wav", "spd_very_much_slower.wav", "pos_x_r5.wav",
               "pos_x_l4.wav", "pos_x_r4.wav", "pos_y_farther4.wav", "pos_z_higher4.wav", "spd_much_faster.wav",
               "pos_x_l2.wav", "pos_x_r2.wav", "pos_y_closer2.wav", "pos_z_lower2.wav", "frc_little_harder.wav"]
YESES = ["ok_yes.wav", "ok_exactly.wav", "ok_okay.wav", "ok_ok.wav"]


def _pick(outcomes, names, wanted):
    for n in names:
        if outcomes(n)[0] == wanted:
            return n
    pytest.fail(f"none of {names} is heard with outcome {wanted!r}: {[outcomes(n) for n in names]}")


@pytest.mark.audio
def test_voice_json_confirm_then_typed_yes_acts_and_no_drops(tmp_path, outcomes, voice_cache):
    """`fbcli --voice --json`: a correction heard unsure is asked about (nothing moves); a typed yes acts on
    it; the next one, answered no, is dropped; out-of-grammar speech is refused, saying what was heard."""
    unsure = _pick(outcomes, CORRECTIONS, "confirm")
    other = _pick(outcomes, ["people/people_003.wav", "people/people_dhd_2934z.wav", "people/people_goforward.wav",
                             "oog_weather.wav", "oog_time.wav", "oog_music.wav"], "refuse")
    wavs = [str(DATA / unsure), str(DATA / unsure), str(DATA / other)]
    text, rc = _voice_session(tmp_path, voice_cache, wavs, ["put the screwdriver on the shelf", "<rec>", "yes", "<rec>", "no", "<rec>"],
                              "--json")
    turns = [json.loads(x) for x in text.splitlines() if x.startswith("{")]
    assert rc == 0 and len(turns) == 6, text
    start, ask, yes, ask2, no, refused = turns
    assert start["ok"] and start["intent"]["kind"] == "command"
    assert ask["ok"] is False and ask["voice"]["outcome"] == "confirm" and ask["message"].startswith("Did you say '")
    assert ask["understood_as"]["text"] == ask["voice"]["heard"] and not ask.get("steps")
    assert (ask.get("robot") or start["robot"])["object_position"] == start["robot"]["object_position"]
    assert yes["ok"] and yes["intent"] == ask["understood_as"]["intent"]
    assert yes["robot"]["object_position"] != start["robot"]["object_position"]
    assert ask2["voice"]["outcome"] == "confirm" and no["message"] == "Dropped." and not no.get("steps")
    assert refused["ok"] is False and refused["voice"]["outcome"] == "refuse" and "not understood" in refused["message"]
    assert not refused.get("steps")


@pytest.mark.audio
def test_voice_confirm_answered_by_voice(tmp_path, outcomes, voice_cache):
    """`fbcli --voice` as a person sees it: the question, then a spoken yes acts on what was asked."""
    unsure = _pick(outcomes, CORRECTIONS, "confirm")
    yes = _pick(outcomes, YESES, "act")
    text, rc = _voice_session(tmp_path, voice_cache, [str(DATA / unsure), str(DATA / yes)],
                              ["put the screwdriver on the shelf", "<rec>", "<rec>"])
    assert rc == 0, text
    heard = outcomes(unsure)[1]
    assert f"Did you say '{heard}'? (yes / no)" in text, text
    after = text.split("Did you say", 1)[1]
    assert f'heard: "{outcomes(yes)[1]}"' in after and "Dropped." not in after, text
    assert "Traceback" not in text


@pytest.mark.audio
def test_voice_repl_in_a_terminal_asks_and_a_typed_yes_or_no_answers(tmp_path, outcomes, voice_cache):
    """`fbcli --voice` at a terminal (a pty), as a person uses it: the spoken correction heard unsure is
    asked about and nothing moves; "yes" typed at the prompt acts on it; the next one, answered "no",
    is dropped."""
    import pexpect
    unsure = _pick(outcomes, CORRECTIONS, "confirm")
    heard = outcomes(unsure)[1]
    _install_recorder(tmp_path, QUEUE_RECORDER)
    queue = tmp_path / "queue.txt"
    queue.write_text("".join(x + "\n" for x in ["-", str(DATA / unsure), str(DATA / unsure)]))
    played = tmp_path / "queue.txt.played"
    env = _voice_env(tmp_path, {"FAKE_QUEUE": str(queue), "COLUMNS": "100", "LINES": "40", **voice_cache})
    child = pexpect.spawn(sys.executable, ["-m", "fbcli", "--voice", "--seed", "0"], env=env, cwd=str(tmp_path),
                          encoding="utf-8", timeout=None, dimensions=(40, 100))
    prompt = "fbcli (voice)> "

    def expect(pattern, exact: bool = True) -> None:
        """child.expect within fbcli's CPU budget (subprocess_budget), not a wall-clock timeout."""
        budget = Budget(child.pid)
        while True:
            try:
                (child.expect_exact if exact else child.expect)(pattern, timeout=0.5)
                return
            except pexpect.TIMEOUT:
                why = budget.exceeded()
                assert why is None, f"gave up waiting for {pattern!r}: fbcli {why}: {child.before}"

    def speak() -> None:
        import time
        before = len(played.read_text().splitlines())
        child.sendline("")
        expect("listening")
        wait_until(lambda: len(played.read_text().splitlines()) > before, child.pid, "the recording",
                   alive=child.isalive)
        time.sleep(0.3)
        child.sendline("")

    try:
        expect("Press Enter to speak")
        expect(prompt)
        child.sendline("put the screwdriver on the shelf")
        expect(prompt)
        speak()
        expect(f"Did you say '{heard}'? (yes / no)")
        asked = child.before
        expect(prompt)
        asked += child.before
        child.sendline("yes")
        expect(prompt)
        acted = child.before
        speak()
        expect(f"Did you say '{heard}'? (yes / no)")
        expect(prompt)
        child.sendline("no")
        expect("Dropped.")
        expect(prompt)
        child.sendeof()
        expect(pexpect.EOF, exact=False)
    finally:
        child.close(force=True)
    assert f'heard: "{heard}"' in asked and "1 step" not in asked and "Moved" not in asked, asked  # no move
    assert "1 step" in acted and "Moved place" in acted, acted             # the yes acted on it
    assert "Dropped." not in acted and "Did you say" not in acted, acted
    assert "Traceback" not in asked + acted
    assert child.exitstatus == 0


SLOW_RECORDER = r'''#!{python}
"""A recorder that takes a while to start (a loaded machine), then streams and marks that it did."""
import os, sys, time
time.sleep(1.0)
os.write(1, bytes(640))
open(os.environ["FAKE_STREAMED"], "w").close()
time.sleep(600)
'''


def test_device_probe_waits_for_a_slow_recorder_to_stream(tmp_path, monkeypatch):
    """The start-up probe waits until the recorder streams (or exits): a recorder slow to start is
    not stopped before it runs (the probe used to stop it after a fixed 0.2 s, and a queue of
    recordings in tests/test_voice_cli.py lost its first entry on a loaded machine)."""
    from fbcli.voice import session_voice
    _install_recorder(tmp_path, SLOW_RECORDER)
    monkeypatch.setenv("FAKE_STREAMED", str(tmp_path / "streamed"))
    monkeypatch.setenv("PATH", f"{tmp_path / 'bin'}:{os.environ['PATH']}")
    session_voice.find_recorder().probe()
    assert (tmp_path / "streamed").exists()


def test_device_probe_refuses_a_recorder_that_exits_or_never_streams(tmp_path, monkeypatch):
    from fbcli.voice import session_voice
    from fbcli.voice.errors import VoiceError
    monkeypatch.setenv("PATH", f"{tmp_path / 'bin'}:{os.environ['PATH']}")
    _install_recorder(tmp_path, '#!{python}\nimport sys\nsys.stderr.write("no such device\\n")\nsys.exit(1)\n')
    with pytest.raises(VoiceError, match="no such device"):
        session_voice.find_recorder().probe()
    _install_recorder(tmp_path, "#!{python}\nimport time\ntime.sleep(600)\n")
    with pytest.raises(VoiceError, match="gave no sound") as e:
        session_voice.find_recorder().probe(wait_s=0.5)
    assert "no dio sonido en 0,5 s" in e.value.message("es") and "gave" not in e.value.message("es")
