"""Amounts as typed: a sign before the number, each language's decimal mark and thousands separator,
and numbers no amount can be (NaN, inf, 1e309).

English writes "1,000.5" and Spanish «1.000,5». Read in the utterance's language: its thousands
separator stands only between groups of three digits ("1,000" / «1.000» is a thousand), its decimal
mark only before decimals. A form the language does not write ("1,5" in English, «1.5» in Spanish)
is the other language's decimal, asked about ("did you mean 1.5?"); a form both languages write but
read differently (English "1.000" is one, Spanish reads a thousand) is asked which, never guessed.
An utterance with no word of either language takes the number when both readings agree.
"""
from __future__ import annotations

import re

from fbcli.language.errors import ParseError
from fbcli.language.tokens import tokenise
from fbcli.language.variants import signed_axes

MARKS = {"en": (".", ","), "es": (",", ".")}      # (decimal mark, thousands separator)
_DASH = r"[-\u2212\u2012\u2013\ufe63]"
# a minus sign: written against a number, not inside one ("2-3 cm" is a range, "left-2" glued), or opening
# the utterance ("-2 cm", "- 2 cm"); a spaced dash after words is punctuation ("to the left - 2 cm")
_SIGNED = re.compile(rf"(?<![\w.,]){_DASH}(?=\d)|^\s*{_DASH}(?=\s*\d)")
# a unit after an amount: where a number no amount can be is refused ("NaN cm"; "I am Nan" is a name)
_UNIT = (r"(?:%|mm|cms?|m|mill?im\w*|milím\w*|centim\w*|centím\w*|met(?:re|er|ro)s?|per\s*cent|"
         r"por\s+ciento|inch(?:es)?|pulgadas?)(?!\w)")
# what reads as a number no amount can be, in an amount's place: NaN, infinity, an exponent ("1e309")
_NOT_A_NUMBER = re.compile(r"(?<!\w)(?:nan|inf|infinity|infinito|infinita|\d+(?:[.,]\d+)*e[+-]?\d+)"
                           rf"(?=\s*{_UNIT})", re.I)


def _strict(raw: str, lang: str) -> float | None:
    """`raw` (digits and marks) as `lang` writes numbers, else None."""
    dec, sep = (re.escape(m) for m in MARKS[lang])
    if re.fullmatch(rf"[1-9]\d{{0,2}}(?:{sep}\d{{3}})+(?:{dec}\d+)?", raw):
        return float(raw.replace(MARKS[lang][1], "").replace(MARKS[lang][0], "."))
    if re.fullmatch(rf"\d+(?:{dec}\d+)?", raw):
        return float(raw.replace(MARKS[lang][0], "."))
    return None


def provisional(raw: str) -> float:
    """The value the grammar's callback gives a NUMBER token before its language is known (`read`
    settles it): one mark as a decimal mark, several dropped."""
    if raw.count(",") + raw.count(".") <= 1:
        return float(raw.replace(",", "."))
    return float(re.sub(r"[.,]", "", raw))


def shown(value: float, lang: str) -> str:
    """`value` as `lang` writes it, with no thousands separator (which neither language misreads)."""
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return text.replace(".", ",") if lang == "es" else text


class Unclear(ParseError):
    """A number the utterance's language does not settle: nothing is done. `meant`: the one value it
    may stand for (asked about as "did you mean …?"), else None."""

    meant: float | None = None


def read(raw: str, lang: str | None) -> float:
    """The value of the NUMBER token `raw` in `lang` (None: the utterance has no word of either
    language); raises Unclear when the language does not settle it."""
    if raw.isdigit():
        return float(raw)
    if lang is None:
        values = {v for v in (_strict(raw, "en"), _strict(raw, "es")) if v is not None}
        if len(values) == 1:
            return values.pop()
        return _unclear(raw, sorted(values), "en")
    other = "es" if lang == "en" else "en"
    own, theirs = _strict(raw, lang), _strict(raw, other)
    grouped = MARKS[lang][1] in raw
    if own is not None and (grouped or theirs is None or theirs == own):
        return own
    if own is not None:
        return _unclear(raw, [own, theirs], lang)
    return _unclear(raw, [theirs] if theirs is not None else [], lang, foreign=True)


_LANG_NAMES = {"en": ("English", "el inglés"), "es": ("Spanish", "el español")}
_WRITES = {"en": ("1,000 is a thousand, 1.5 one and a half", "1,000 es mil, 1.5 uno y medio"),
           "es": ("1.000 is a thousand, 1,5 one and a half", "1.000 es mil, 1,5 uno y medio")}


def _unclear(raw: str, values: list[float], lang: str, foreign: bool = False) -> float:
    if len(values) == 2:
        en, es = ([shown(v, x) for v in values] for x in ("en", "es"))
        err = Unclear(f"'{raw}' may be {en[0]} or {en[1]}, so nothing was done: write it without a thousands "
                      f"separator ('{shown(values[0], lang)}' or '{shown(values[1], lang)}').",
                      f"«{raw}» puede ser {es[0]} o {es[1]}, así que no se ha hecho nada: escríbelo sin "
                      f"separador de miles («{shown(values[0], lang)}» o «{shown(values[1], lang)}»).", lang=lang)
    elif values and foreign:
        (name_en, name_es), (how_en, how_es) = _LANG_NAMES[lang], _WRITES[lang]
        err = Unclear(f"'{raw}' is not how {name_en} writes a number ({how_en}), so nothing was done: "
                      f"write '{shown(values[0], lang)}'.",
                      f"«{raw}» no es como {name_es} escribe un número ({how_es}), así que no se ha hecho "
                      f"nada: escribe «{shown(values[0], lang)}».", lang=lang)
        err.meant = values[0]
    else:
        err = Unclear(f"'{raw}' is not a number I can read, so nothing was done: write it with digits and at "
                      "most a decimal mark, e.g. '2.5 cm to the left'.",
                      f"«{raw}» no es un número que sepa leer, así que no se ha hecho nada: escríbelo con cifras "
                      "y como mucho una coma decimal, por ejemplo «2,5 cm a la izquierda».", lang=lang)
    raise err


def _signed_axis(text: str) -> bool:
    """Whether `text` names a signed axis whose sign the amount's agrees with ("move it -x -2 cm":
    variants.signed_axes reads it; "+x -2 cm" it refuses, and so does `checked`)."""
    tokens = tokenise(text)
    return signed_axes(tokens, None) != tokens


def checked(text: str, guess_lang) -> None:
    """Refuse, before any parse, an amount with a sign ("-2 cm to the left": a direction word says
    which way, so a sign contradicts it or turns it round twice) and a number no amount can be
    ("NaN cm", "1e309 cm", "inf cm"). `guess_lang(text)`: the language the refusal is given in."""
    if _SIGNED.search(text) and not _signed_axis(text):
        said = " ".join(text.split())         # as typed: normalise() drops a dash other than '-'
        raise ParseError(
            f"'{said}' gives the amount a sign as well as a direction word, which either contradicts it or "
            "turns it round twice, so nothing was done. Say the amount without a sign and the direction, "
            "e.g. '2 cm to the left' or '2 cm to the right'.",
            f"«{said}» da a la cantidad un signo además de una dirección, que la contradice o le da la vuelta "
            "dos veces, así que no se ha hecho nada. Di la cantidad sin signo y la dirección, por ejemplo "
            "«2 cm a la izquierda» o «2 cm a la derecha».", lang=guess_lang(text))
    found = _NOT_A_NUMBER.search(text)
    if found:
        raise ParseError(
            f"'{found.group()}' is not an amount I can use, so nothing was done: say a distance in mm, cm "
            "or m, or a percentage, with digits, e.g. '2 cm to the left' or '20 % faster'.",
            f"«{found.group()}» no es una cantidad que pueda usar, así que no se ha hecho nada: di una "
            "distancia en mm, cm o m, o un porcentaje, con cifras, por ejemplo «2 cm a la izquierda» o "
            "«20 % más rápido».", lang=guess_lang(text))
