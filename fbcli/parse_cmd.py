"""`fbcli parse`: parse utterances only (no robot, no database); text summaries or Intent JSON lines."""
from __future__ import annotations

import sys
from typing import Iterable, Iterator, TextIO

from fbcli.language import ParseError, default_parser
from fbcli.language.summary import summary
from fbcli.sanitise import finite_or_null, json_text, visible


TTY_HINT = "Type utterances, one a line, to see what they mean (Ctrl-D ends) — e.g. a little more to the left"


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


def result_json(text: str, parser) -> dict:
    """{"input","ok","intent"} or {"input","ok":false,"error","suggestion"} for one utterance.

    A failed parse adds "understood_as": {"text","intent","distance"} when the fallback found the
    sentence it would ask about ("did you mean …?"); "ok" stays false.
    """
    try:
        return {"input": text, "ok": True, "intent": parser.parse(text).to_json()}
    except ParseError as e:
        out = {"input": text, "ok": False, "error": e.message(e.lang), "suggestion": e.suggestion}
        if e.candidate is not None:
            out["understood_as"] = e.candidate.to_json()
        return out


def run(utterances: list[str], as_json: bool, stdin: TextIO | None = None, stdout: TextIO | None = None) -> int:
    """Parse each utterance; exit status 0 if all parsed (text mode) / unless fbcli failed (--json)."""
    stdin = stdin if stdin is not None else sys.stdin
    out = stdout if stdout is not None else sys.stdout
    if not as_json and hasattr(out, "reconfigure"):
        try:
            out.reconfigure(errors="backslashreplace")
        except (ValueError, OSError):
            pass
    if not utterances and _is_terminal(stdin):          # else it would wait in silence
        print(TTY_HINT, file=sys.stderr, flush=True)
    parser = default_parser()
    failed = 0
    for text in _utterances(utterances, stdin):
        if as_json:
            _write(out, result_json(text, parser))
            continue
        try:
            line = summary(parser.parse(text))
        except ParseError as e:
            failed += 1
            line = f"not understood · {e.message(e.lang)}"
        out.write(visible(line) + "\n")
        out.flush()
    return 1 if failed and not as_json else 0
