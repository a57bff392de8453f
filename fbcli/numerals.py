"""Numbers as a person reads them: a decimal point in English, a decimal comma in Spanish.

The one place the decimal sign is chosen. Only text for a person goes through here: the
session's sentences (fbcli/messages.py), the screen's rows, plots and map (fbcli/render.py,
fbcli/plots.py), the REPL's status line and the report in the terminal and in HTML. What a
program reads keeps the decimal point: JSON values (Turn JSON, Intent JSON, `report --json`,
`db check --json`, exports), the low-level program text, the database, `fbcli parse`.
In Spanish a list of such numbers is separated by «; » («(antes 0,850; 0,225)»): a comma would
read as a decimal sign.
"""
from __future__ import annotations

import numbers as _numbers


def number(x, fmt: str, lang: str) -> str:
    """`x` formatted with `fmt` (a format spec: ".3f", "+.1f", "g"), its decimal sign the
    language's: number(0.244, "+.3f", "es") -> «+0,244»."""
    text = format(x, fmt)
    return text.replace(".", ",") if lang == "es" else text


def separator(lang: str) -> str:
    """What separates numbers in a list: ", " in English, «; » in Spanish (decimal commas)."""
    return "; " if lang == "es" else ", "


def number_list(xs, fmt: str, lang: str) -> str:
    """Numbers in a list: "0.850, 0.225" / «0,850; 0,225»."""
    return separator(lang).join(number(x, fmt, lang) for x in xs)


def in_words(text: str, lang: str) -> str:
    """A text someone else wrote with decimal points (the robot's step errors: "(0.300, 0.200) m")
    with the language's decimal signs; a "." between digits only, the list's ", " as «; »."""
    if lang != "es":
        return text
    out = []
    for i, ch in enumerate(text):
        between = 0 < i < len(text) - 1 and text[i - 1].isdigit() and text[i + 1].isdigit()
        if ch == "." and between:
            out.append(",")
        elif ch == "," and 0 < i and text[i - 1].isdigit() and text[i + 1:i + 2] == " ":
            out.append(";")
        else:
            out.append(ch)
    return "".join(out)


class _Comma(float):
    """A float whose str.format shows a decimal comma (a Spanish sentence's fields)."""

    def __format__(self, spec: str) -> str:
        return number(float(self), spec, "es")


def localised(fields: dict, lang: str) -> dict:
    """say()'s fields with every non-integer number shown with the language's decimal sign."""
    if lang != "es":
        return fields
    return {k: _Comma(v) if isinstance(v, _numbers.Real) and not isinstance(v, _numbers.Integral) else v
            for k, v in fields.items()}
