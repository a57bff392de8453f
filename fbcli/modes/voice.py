"""`--voice`: push-to-talk speech input (fbcli/voice/session_voice.py does the listening)."""
from __future__ import annotations


def run(session, opts: dict) -> int:
    from fbcli.voice import session_voice
    return session_voice.run(session, opts)
