"""The command line's parser speaking the operator's language: usage, help headings and argparse's
own error messages in English or Spanish (fbcli/cli.py gives every help text in both)."""
from __future__ import annotations

import argparse
import functools
import re
import sys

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


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose own words are in `lang` ("en" | "es"): "usage:" / "uso:", the
    headings, -h's help and argparse's error messages. Its sub-command parsers speak it too."""

    def __init__(self, *args, lang: str = "en", **kw):
        self.lang = "es" if lang == "es" else "en"
        kw["add_help"] = False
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
