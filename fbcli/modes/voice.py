"""`--voice`: push-to-talk speech input (fbcli/voice/session_voice.py does the listening)."""
from __future__ import annotations

from fbcli.voice import session_voice


def run(session, opts: dict) -> int:
    return session_voice.run(session, opts)
