"""The voice layer's error type (an `FbcliError`, so front ends report it without a traceback)."""
from __future__ import annotations

from fbcli.errors import FbcliError


class VoiceError(FbcliError):
    """Speech input cannot be done: no extra, no model, no device, an unreadable file."""


def extra_missing() -> VoiceError:
    """pocketsphinx cannot be imported: say so and how to get it."""
    return VoiceError(
        "speech input needs the 'voice' extra (pocketsphinx), which is not installed: "
        "pip install 'fbcli[voice]'  (in a checkout, `make test` installs it into .venv)",
        "la entrada de voz necesita el extra «voice» (pocketsphinx), que no está instalado: "
        "pip install 'fbcli[voice]'  (en una copia del repositorio, `make test` lo instala en .venv)",
    )
