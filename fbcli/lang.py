"""The language fbcli speaks to the operator in before (or without) an utterance: light on purpose,
so that `fbcli --help` and a usage error can ask it without loading the message tables."""
from __future__ import annotations

import os


def operator_lang(pref: str | None, environ=os.environ) -> str:
    """`pref` ("en" | "es", from --lang or the config), else the locale's (LC_ALL, LC_MESSAGES,
    LANG: "es…" is Spanish), else English."""
    if pref in ("en", "es"):
        return pref
    locale = next((environ[k] for k in ("LC_ALL", "LC_MESSAGES", "LANG") if environ.get(k)), "")
    return "es" if locale.lower().startswith("es") else "en"


def command_line_lang(argv: list[str], environ=os.environ) -> str:
    """The language of the command line's own words (help, usage errors): the last --lang given
    in `argv` (`--lang es`, `--lang=es`), else the locale's."""
    pref = None
    for i, arg in enumerate(argv):
        if arg == "--lang" and i + 1 < len(argv):
            pref = argv[i + 1]
        elif arg.startswith("--lang="):
            pref = arg.split("=", 1)[1]
        elif arg == "--":
            break
    return operator_lang(pref, environ)
