"""The command line's parser speaking the operator's language: usage, help headings and argparse's
own error messages in English or Spanish (fbcli/cli.py gives every help text in both)."""
from __future__ import annotations

import argparse
import functools
import re
import sys
import textwrap

# argparse's messages (Python 3.9-3.13) and their Spanish; an argument's own message (fbcli's
# type checks) comes already in the operator's language and is left as it is.
_ES = (
    (r"argument (?P<a>.+?): (?P<rest>.*)", "argumento {a}: {rest}"),
    (r"invalid choice: (?P<v>.*) \(choose from (?P<c>.*)\)", "valor no válido: {v} (elige entre {c})"),
    (r"invalid (?P<t>\S+) value: (?P<v>.*)", "valor no válido: {v}"),
    (r"expected one argument", "necesita un valor"),
    (r"expected at most one argument", "admite como mucho un valor"),
    (r"expected at least one argument", "necesita al menos un valor"),
    (r"expected (?P<n>\d+) arguments?", "necesita {n} valores"),
    (r"the following arguments are required: (?P<a>.*)", "faltan estos argumentos: {a}"),
    (r"unrecognized arguments: (?P<a>.*)", "argumentos desconocidos: {a}"),
    (r"ambiguous option: (?P<o>\S+) could match (?P<m>.*)", "opción ambigua: {o} puede ser {m}"),
    (r"not allowed with argument (?P<a>.*)", "no se puede combinar con {a}"),
    (r"ignored explicit argument (?P<a>.*)", "no admite el valor {a}"),
    (r"one of the arguments (?P<a>.*) is required", "hace falta uno de estos argumentos: {a}"),
    (r"unexpected option string: (?P<a>.*)", "opción inesperada: {a}"),
)


@functools.cache
def _spanish_rules() -> tuple:
    """_ES compiled, on the first Spanish usage error only (--help, --version and parse compile none)."""
    return tuple((re.compile(p + r"\Z", re.DOTALL), r) for p, r in _ES)


def spanish_error(message: str) -> str:
    """An argparse error message in Spanish (as it is when it is none of argparse's)."""
    for pattern, spanish in _spanish_rules():
        m = pattern.match(message)
        if m:
            parts = m.groupdict()
            if "rest" in parts:
                parts["rest"] = spanish_error(parts["rest"])
            return spanish.format(**parts)
    return message


#: an example line: indent, what to type, a gap of 2+ spaces, what it does
_EXAMPLE = re.compile(r"(?P<lead>\s*)(?P<cmd>\S.*?)(?P<gap>\s{2,})(?P<what>\S.*)")
_EXPLAIN_MIN = 24          # narrowest column worth putting an example's explanation beside it
#: the spaces prose is not broken at: inside a command ("fbcli repl --help")
_KEEP_TOGETHER = re.compile(r"(?<=\bfbcli) (?=[a-z])| (?=--?[a-z])")


class FittedHelpFormatter(argparse.HelpFormatter):
    """argparse's help whose descriptions and epilogs fit the width too: a paragraph of prose is
    filled to it; a block of indented lines (examples: what to type, then what it does) keeps its
    lines, each explanation wrapped under its own column (or, when that column is too narrow,
    under the line, indented)."""

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        out = []
        for para in re.split(r"\n\s*\n", text.strip("\n")):
            lines = para.splitlines()
            body = lines[1:] if len(lines) > 1 and lines[0].rstrip().endswith(":") else lines
            if body and all(ln[:1].isspace() for ln in body):
                out.append("\n".join([indent + ln for ln in lines[:len(lines) - len(body)]] +
                                     [row for ln in body for row in _example_rows(indent + ln, width + len(indent))]))
            else:
                prose = _KEEP_TOGETHER.sub("\u00a0", " ".join(para.split()))
                out.append(textwrap.fill(prose, width, initial_indent=indent, subsequent_indent=indent,
                                         break_on_hyphens=False).replace("\u00a0", " "))
        return "\n\n".join(out)


def _example_rows(line: str, width: int) -> list[str]:
    """One example line in `width` columns (fbcli's --help epilog)."""
    if len(line) <= width:
        return [line]
    m = _EXAMPLE.fullmatch(line)
    if m is None:                                      # an explanation alone on its line, or one long word
        lead = len(line) - len(line.lstrip())
        lead = lead if width - lead >= _EXPLAIN_MIN else 6       # too far right: under the line, indented
        return textwrap.wrap(line.strip(), width, initial_indent=" " * lead,
                             subsequent_indent=" " * lead, break_on_hyphens=False) or [line]
    col = len(m["lead"]) + len(m["cmd"]) + len(m["gap"])
    if width - col < _EXPLAIN_MIN:                     # under the line, indented
        under = " " * 6
        return [m["lead"] + m["cmd"]] + textwrap.wrap(m["what"], width, initial_indent=under,
                                                       subsequent_indent=under, break_on_hyphens=False)
    rows = textwrap.wrap(m["what"], width - col, break_on_hyphens=False)
    return [m["lead"] + m["cmd"] + m["gap"] + rows[0]] + [" " * col + r for r in rows[1:]]


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose own words are in `lang` ("en" | "es"): "usage:" / "uso:", the
    headings, -h's help and argparse's error messages. Its sub-command parsers speak it too."""

    def __init__(self, *args, lang: str = "en", **kw):
        self.lang = "es" if lang == "es" else "en"
        kw["add_help"] = False
        kw.setdefault("formatter_class", FittedHelpFormatter)
        super().__init__(*args, **kw)
        self.add_argument("-h", "--help", action="help", default=argparse.SUPPRESS,
                          help=self.t("show this help and exit", "muestra esta ayuda y termina"))
        if self.lang == "es":
            self._positionals.title, self._optionals.title = "argumentos", "opciones"

    def t(self, en: str, es: str) -> str:
        """`en` or `es`, in this parser's language."""
        return es if self.lang == "es" else en

    def add_subparsers(self, **kw):
        kw.setdefault("parser_class", lambda **k: type(self)(lang=self.lang, **k))
        return super().add_subparsers(**kw)

    def _usage(self, formatter) -> None:
        formatter.add_usage(self.usage, self._actions, self._mutually_exclusive_groups,
                            prefix=self.t("usage: ", "uso: "))

    def format_usage(self) -> str:
        formatter = self._get_formatter()
        self._usage(formatter)
        return formatter.format_help()

    def format_help(self) -> str:
        formatter = self._get_formatter()
        self._usage(formatter)
        formatter.add_text(self.description)
        for group in self._action_groups:
            formatter.start_section(group.title)
            formatter.add_text(group.description)
            formatter.add_arguments(group._group_actions)
            formatter.end_section()
        formatter.add_text(self.epilog)
        return formatter.format_help()

    def error(self, message: str):
        """The usage and `message` (argparse's in this parser's language) on stderr; exit 2."""
        self.print_usage(sys.stderr)
        text = spanish_error(message) if self.lang == "es" else message
        self.exit(2, f"{self.prog}: error: {text}\n")
