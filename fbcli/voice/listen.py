"""`fbcli listen --wav FILE ... [--json] [--lang en|es]`: recognise and parse speech files."""
from __future__ import annotations

import sys
from typing import IO

from fbcli.language import parse
from fbcli.sanitise import finite_or_null, json_text, visible
from fbcli.voice import audio
from fbcli.voice.engine import open_recognizer
from fbcli.voice.errors import VoiceError
from fbcli.voice.understand import understand


def answer(path: str, recognizer, parse, lang: str = "en") -> dict:
    """One file's answer: {"file","ok","heard","confidence","intent"} or {"file","ok":false,"error"}."""
    try:
        sound = audio.load(path)
    except VoiceError as e:
        return {"file": path, "ok": False, "error": e.message(lang)}
    rec = recognizer.recognise(sound)
    u = understand(rec.heard, rec.confidence, recognizer.threshold, parse, truncated=rec.truncated)
    if not u.ok:
        return {"file": path, "ok": False, "error": u.error(lang)}
    return {"file": path, "ok": True, "heard": u.heard, "confidence": u.confidence,
            "intent": u.intent.to_json()}


def _text(a: dict) -> str:
    if not a["ok"]:
        return visible(f"{a['file']}: {a['error']}")
    it = a["intent"]
    what = " ".join(f"{k}={v}" for k, v in it.items() if k not in ("kind", "lang") and v is not None)
    return visible(f"{a['file']}: heard \"{a['heard']}\" (confidence {a['confidence']:.2f}) -> {it['kind']} {what}".rstrip())


def run(args, stdout: IO[str] | None = None, stderr: IO[str] | None = None) -> int:
    """0 when every file was understood, 1 when some were not, 2 when speech input cannot run."""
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
        out.write((json_text(finite_or_null(a)) if args.json else _text(a)) + "\n")
        out.flush()
    rec.close()
    return status
