"""`fbcli parse`: parse utterances only (no robot, no database); text summaries or Intent JSON lines."""
from __future__ import annotations

import sys
from typing import Iterable, Iterator, TextIO

from fbcli.language import ParseError, default_parser
from fbcli.lang import operator_lang
from fbcli.language.summary import summary
from fbcli.messages import label, quote
from fbcli.sanitise import finite_or_null, json_text, visible


TTY_HINT = "Type utterances, one a line, to see what they mean (Ctrl-D ends) — e.g. a little more to the left"
TTY_HINT_ES = ("Escribe frases, una por línea, para ver lo que significan (Ctrl-D termina); p. ej. "
               "un poco más a la izquierda")


def _is_terminal(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):
        return False


def _utterances(args: list[str], stdin: TextIO) -> Iterator[str]:
    """The arguments, else stdin's lines; blank lines and `#` comments skipped."""
    source: Iterable[str] = args if args else stdin
    for line in source:
        text = line.rstrip("\r\n")
        if text.strip() and not text.lstrip().startswith("#"):
            yield text


def _write(out: TextIO, obj: dict) -> None:
    try:
        out.write(json_text(finite_or_null(obj)) + "\n")
    except UnicodeEncodeError:          # a terminal that cannot show it: escaped JSON is still JSON
        out.write(json_text(finite_or_null(obj), ensure_ascii=True) + "\n")
    out.flush()


def _lang(e: ParseError, pref: str | None) -> str:
    """The language an error is said in: --lang's ("en" | "es"), else the utterance's."""
    return pref if pref in ("en", "es") else e.lang


def result_json(text: str, parser, lang: str | None = None) -> dict:
    """{"input","ok","intent"} or {"input","ok":false,"error","suggestion"} for one utterance.

    A failed parse adds "understood_as": {"text","intent","distance"} when the fallback found the
    sentence it would ask about ("did you mean …?"); "ok" stays false.
    """
    try:
        return {"input": text, "ok": True, "intent": parser.parse(text).to_json()}
    except ParseError as e:
        out = {"input": text, "ok": False, "error": e.message(_lang(e, lang)), "suggestion": e.suggestion}
        if e.candidate is not None:
            out["understood_as"] = e.candidate.to_json()
        return out


def not_understood_line(e: ParseError, lang: str) -> str:
    """The text line of an utterance not understood, in `lang`: the error, and the fallback's
    sentence when it found one ("Did you mean '…'?", as a session would ask; the error says it
    already when it is the suggestion) — what --json carries as "understood_as"."""
    line = ("no entendido" if lang == "es" else "not understood") + f" · {e.message(lang)}"
    if e.candidate is not None and e.candidate.text != e.suggestion:
        sep = " " if line.endswith(("…", ".", "?", "!")) else ". "     # "…, great, …" takes no second stop
        line += f"{sep}{label('did_you_mean', lang)} {quote(e.candidate.text, lang)}?"
    return line


def run(utterances: list[str], as_json: bool, stdin: TextIO | None = None, stdout: TextIO | None = None,
        lang: str | None = None) -> int:
    """Parse each utterance; exit status 0 if all parsed (text mode) / unless fbcli failed (--json).
    `lang` ("en" | "es", --lang): what is not understood is said in it, else in the utterance's
    language; the hint on a terminal, else in the locale's."""
    stdin = stdin if stdin is not None else sys.stdin
    out = stdout if stdout is not None else sys.stdout
    if not as_json and hasattr(out, "reconfigure"):
        try:
            out.reconfigure(errors="backslashreplace")
        except (ValueError, OSError):
            pass
    if not utterances and _is_terminal(stdin):          # else it would wait in silence
        print(TTY_HINT_ES if operator_lang(lang) == "es" else TTY_HINT, file=sys.stderr, flush=True)
    parser = default_parser()
    failed = 0
    for text in _utterances(utterances, stdin):
        if as_json:
            _write(out, result_json(text, parser, lang))
            continue
        try:
            line = summary(parser.parse(text))
        except ParseError as e:
            failed += 1
            line = not_understood_line(e, _lang(e, lang))
        out.write(visible(line) + "\n")
        out.flush()
    return 1 if failed and not as_json else 0
