"""`fbcli --voice`: the session spoken to, push-to-talk (Enter starts and stops a recording).

The heard text is echoed before it is handled; a typed line is handled as typed.
Recording goes through an external recorder on the default input device — sox's
`rec` or ALSA's `arecord` — so the `voice` extra needs no audio library of its own.
"""
from __future__ import annotations

import shutil
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field, replace
from typing import IO

import numpy as np

from fbcli.batch import safe_handle
from fbcli.confirm import Proposal, reply
from fbcli.numerals import number
from fbcli.render import Style, render_turn
from fbcli.sanitise import finite_or_null, json_text, visible
from fbcli.voice import audio
from fbcli.voice.engine import open_recognizer
from fbcli.voice.errors import VoiceError
from fbcli.voice.understand import understand_recognition

RECORDERS = (
    ("rec", ["rec", "-q", "-t", "raw", "-r", "16000", "-c", "1", "-b", "16", "-e", "signed-integer", "-"]),
    ("arecord", ["arecord", "-q", "-t", "raw", "-f", "S16_LE", "-r", "16000", "-c", "1"]),
)
PROBE_WAIT_S = 30.0   # a recorder that neither streams nor exits in this long counts as no device (a loaded machine starts one slowly)


def no_recorder() -> VoiceError:
    return VoiceError(
        "push-to-talk needs a recorder for the default input device: install sox (`rec`) or "
        "alsa-utils (`arecord`), e.g. apt-get install sox. Without one, use `fbcli listen --wav FILE`.",
        "pulsar para hablar necesita un grabador para el dispositivo de entrada: instala sox (`rec`) o "
        "alsa-utils (`arecord`), p. ej. apt-get install sox. Sin él, usa `fbcli listen --wav FICHERO`.")


def no_device(detail: str, detail_es: str | None = None) -> VoiceError:
    """`detail`: what went wrong, in English; `detail_es` in Spanish (default: `detail`, the
    recorder's own words)."""
    return VoiceError(
        f"no sound input device could be opened ({detail}). Connect a microphone (or check the ALSA/"
        "PulseAudio default source); meanwhile type, or use `fbcli listen --wav FILE`.",
        f"no se pudo abrir ningún dispositivo de entrada de sonido ({detail_es or detail}). Conecta un micrófono "
        "(o revisa la fuente por defecto de ALSA/PulseAudio); mientras tanto, escribe o usa "
        "`fbcli listen --wav FICHERO`.")


@dataclass
class Recorder:
    """One external recorder process writing raw 16 kHz mono 16-bit samples to a pipe.

    A thread drains the pipe while recording: a pipe holds 64 KiB, about 2 s of speech,
    and a recorder blocked on a full pipe drops the rest of the utterance.
    """

    argv: list[str]
    proc: subprocess.Popen | None = None
    _chunks: list[bytes] = field(default_factory=list)
    _reader: threading.Thread | None = None

    def start(self) -> None:
        self.proc = subprocess.Popen(self.argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self._chunks = []
        self._reader = threading.Thread(target=self._drain, args=(self.proc.stdout, self._chunks), daemon=True)
        self._reader.start()
        time.sleep(0.2)
        if self.proc.poll() is not None:             # died at once: no device
            self._died()

    def _died(self) -> None:
        detail = (self.proc.stderr.read() or b"").decode(errors="replace").strip().splitlines()
        self._finish(self.proc)
        self.proc = None
        raise no_device(detail[-1] if detail else f"{self.argv[0]} exited",
                        detail[-1] if detail else f"{self.argv[0]} terminó")

    def probe(self, wait_s: float = PROBE_WAIT_S) -> None:
        """Check the device once: start the recorder and wait until it delivers sound or exits (no
        device), then stop it. A fixed pause was not enough: on a loaded machine a recorder that
        had not yet started was stopped before it could do either. `wait_s`: how long a recorder
        that neither streams nor exits is given before it counts as no device."""
        self.start()
        end = time.monotonic() + wait_s
        while not self._chunks and self.proc.poll() is None and time.monotonic() < end:
            time.sleep(0.01)
        if not self._chunks:
            if self.proc.poll() is not None:
                self._died()
            self.stop()
            raise no_device(f"{self.argv[0]} gave no sound for {wait_s:g} s",
                            f"{self.argv[0]} no dio sonido en {number(wait_s, 'g', 'es')} s")
        self.stop()

    @staticmethod
    def _drain(pipe, chunks: list[bytes]) -> None:
        while True:
            data = pipe.read1(65536)
            if not data:
                return
            chunks.append(data)

    def _finish(self, proc: subprocess.Popen) -> bytes:
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        if self._reader is not None:
            self._reader.join(timeout=5)
        self._reader = None
        return b"".join(self._chunks)

    def stop(self) -> np.ndarray:
        proc, self.proc = self.proc, None
        if proc is None:
            return np.zeros(0, dtype=np.int16)
        proc.terminate()
        data = self._finish(proc)
        return np.frombuffer(data[: len(data) // 2 * 2], dtype="<i2").astype(np.int16)


def find_recorder(path: str | None = None) -> Recorder:
    """The first recorder on PATH, or VoiceError saying how to get one."""
    for name, argv in RECORDERS:
        if shutil.which(name, path=path):
            return Recorder(list(argv))
    raise no_recorder()


def holding(session) -> bool:
    """A task is in progress (Session.status): a new command now would let go of what is held,
    so it counts as risky (confidence.is_risky). After a task is done this errs to asking."""
    return session.status().get("task") is not None


def spoken_turn(session, u, lang: str):
    """The Turn for one spoken utterance's verdict (understand.Understanding).

    While a proposal is pending, what was heard answers it (a clear yes acts on it; anything
    else — a no, an unsure or refused utterance — drops it, and an other confident utterance is
    then handled as usual). Otherwise: act -> Session.act; confirm -> Session.propose (asks
    "Did you say '…'? (yes / no)", nothing moves); refuse -> a refusal saying what was heard.
    Every Turn carries "voice": {"heard", "confidence", "outcome"}."""
    voice = u.voice_json()
    if session.pending is not None:
        if u.outcome == "act" or (u.outcome == "confirm" and reply(u.heard) == "no"):
            return replace(safe_handle(session, u.heard), voice=voice)
        turn = session.handle("no")                   # not a clear answer: the proposal is dropped
        if u.outcome != "refuse":
            return replace(turn, input=u.heard, voice=voice)
        return replace(session.refuse(u.heard, f"{u.error('en')}. {turn.message}", f"{u.error('es')}. {turn.message}"),
                       voice=voice)
    if u.outcome == "act":
        return replace(safe_handle(session, u.heard, u.intent), voice=voice)
    if u.outcome == "confirm":
        return session.propose(u.heard, Proposal(u.heard, u.intent, "voice", heard=u.heard,
                                                 confidence=u.confidence), lang)
    return replace(session.refuse(u.heard, u.error("en"), u.error("es")), voice=voice)


def silence_turn(session, lang: str):
    """Nothing recorded: a pending proposal is dropped ("no or silence drops it"), else None."""
    if session.pending is None:
        return None
    return session.handle("no")


def run(session, opts: dict, *, stdin: IO[str] | None = None, stdout: IO[str] | None = None,
        recorder: Recorder | None = None) -> int:
    """The spoken session (`--json`: one Turn JSON a line instead of the rendering). Exit 2
    (with a message, no traceback) when speech input cannot work."""
    inp, out = stdin or sys.stdin, stdout or sys.stdout
    lang = opts.get("lang") if opts.get("lang") in ("en", "es") else "en"
    as_json = bool(opts.get("json"))
    try:
        rec = open_recognizer("en")
        mic = recorder or find_recorder()
        mic.probe()                                   # the device once, before the first turn
    except VoiceError as e:
        print(f"fbcli: {e.message(lang)}", file=sys.stderr)
        return 2
    style = Style(width=80, ascii=opts.get("ascii", False))

    def say(line: str) -> None:
        if not as_json:
            out.write(line + "\n")

    def show(turn) -> None:
        if as_json:
            out.write(json_text(finite_or_null(turn.to_json())) + "\n")
        else:
            for ln in render_turn(turn, style):
                out.write(ln + "\n")
        out.flush()

    say("Press Enter to speak, Enter again to stop (or type an utterance; Ctrl-D quits).")
    while True:
        if not as_json:
            out.write("fbcli (voice)> ")
        out.flush()
        line = inp.readline()
        if not line:
            break
        text = line.strip()
        if text:
            turn = safe_handle(session, text)          # typed: handle parses it (and answers a question)
        else:
            try:
                mic.start()
            except VoiceError as e:
                say(e.message(lang))
                continue
            say("  … listening (Enter to stop)")
            out.flush()
            inp.readline()
            samples = mic.stop()
            if len(samples) < 1600:
                say("  (nothing recorded)")
                turn = silence_turn(session, lang)
                if turn is None:
                    continue
            else:
                r = rec.recognise(audio.from_int16(samples, audio.RATE))
                u = understand_recognition(r, rec.calibration, session.parse, holding(session))
                if u.heard:
                    say(f"  heard: \"{visible(u.heard)}\" (confidence {u.confidence:.2f})")
                turn = spoken_turn(session, u, lang)
        show(turn)
        if turn.quit:
            break
    rec.close()
    return 0
