"""Language: normalise text, parse it with the Lark grammar, build intents (no robot, no storage).

    from fbcli.language import parse, Parser, ParseError
    parse("un poco más a la izquierda").to_json()
"""
from __future__ import annotations

from functools import lru_cache

from fbcli.language.errors import ParseError
from fbcli.language.intent import Intent
from fbcli.language.parser import Parser

__all__ = ["parse", "Parser", "ParseError", "Intent", "default_parser"]


@lru_cache(maxsize=1)
def default_parser() -> Parser:
    """The one Parser `parse` uses (grammar loaded on first use, from the user cache dir)."""
    return Parser()


def parse(text: str) -> Intent:
    """The intent of one utterance; raises ParseError."""
    return default_parser().parse(text)
