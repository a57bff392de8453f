"""`fbcli listen --wav FILE ... [--json] [--lang en|es]`: recognise and parse speech files."""
from __future__ import annotations

import sys
from typing import IO

from fbcli.language import parse
from fbcli.sanitise import finite_or_null, json_text, visible
from fbcli.voice import audio
from fbcli.voice.engine import open_recognizer
from fbcli.voice.errors import VoiceError
from fbcli.voice.understand import understand_recognition


def answer(path: str, recognizer, parse, lang: str = "en") -> dict:
    """One file's answer: {"file","ok","outcome","heard","confidence","intent"} — `ok` true only for
    outcome "act"; "confirm" carries the intent that would be asked about; "refuse" an "error"
    instead of the intent. A file that cannot be read: {"file","ok":false,"error"}."""
    try:
        sound = audio.load(path)
    except VoiceError as e:
        return {"file": path, "ok": False, "error": e.message(lang)}
    rec = recognizer.recognise(sound)
    u = understand_recognition(rec, recognizer.calibration, parse)
    out = {"file": path, "ok": u.ok, "outcome": u.outcome, "heard": u.heard, "confidence": u.confidence}
    if u.outcome == "refuse":
        out["error"] = u.error(lang)
    else:
        out["intent"] = u.intent.to_json()
    return out


def _text(a: dict, lang: str = "en") -> str:
    if "intent" not in a:
        return visible(f"{a['file']}: {a['error']}")
    it = a["intent"]
    what = " ".join(f"{k}={v}" for k, v in it.items() if k not in ("kind", "lang") and v is not None)
    line = f"{a['file']}: heard \"{a['heard']}\" (confidence {a['confidence']:.2f}) -> {it['kind']} {what}".rstrip()
    if a["outcome"] == "confirm":
        line += (" [se pediría confirmación]" if lang == "es" else " [would ask to confirm]")
    return visible(line)


def run(args, stdout: IO[str] | None = None, stderr: IO[str] | None = None) -> int:
    """0 when every file would be acted on, 1 when some would not (confirm or refuse), 2 when
    speech input cannot run."""
    out, err = stdout or sys.stdout, stderr or sys.stderr
    lang = getattr(args, "lang", "en") or "en"
    try:
        rec = open_recognizer(lang)
    except VoiceError as e:
        print(f"fbcli: {e.message(lang)}", file=err)
        return 2
    status = 0
    for path in args.wav:
        try:
            a = answer(path, rec, parse, lang)
        except Exception as exc:  # noqa: BLE001 - one file's failure is its own error line; the others go on
            a = {"file": path, "ok": False, "error": f"internal error: {type(exc).__name__}: {exc}"}
        status = status or (0 if a["ok"] else 1)
        out.write((json_text(finite_or_null(a)) if args.json else _text(a, lang)) + "\n")
        out.flush()
    rec.close()
    return status
