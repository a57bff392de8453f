"""The grammar's words: spellings of each terminal, its shown form, its language."""
from __future__ import annotations

import re
from dataclasses import dataclass

from fbcli.language.tokens import fold

_SPELLING = re.compile(r'\(\?i:((?:[^()\\]|\\.)*)\)')
# Terminals that are not words of a language: shown as placeholders, never completed.
PLACEHOLDERS = {"NUMBER": "<number>", "NAME": "<name>", "PERCENT_SIGN": "%"}
# What a user is told a placeholder stands for, in an "I expect" list (en, es). Kept here, not read
# from fbcli/messages.py: the language package is pure and imports only the base (test_architecture).
PLACEHOLDER_WORDS = {"NUMBER": ("a number", "un número"), "NAME": ("a name", "un nombre")}
# Courtesy words tolerated around an utterance: left out of "I expect" lists and completions.
FILLERS = frozenset({"EN_PLEASE", "ROBOT", "EN_NOW", "ES_AHORA", "EN_THANKS", "EN_THANK", "ES_GRACIAS",
                     "EN_HEY", "ES_OYE", "EN_AND", "ES_Y", "EN_THEN", "ES_VENGA", "EN_CAN", "EN_COULD",
                     "ES_PUEDES", "ES_FAVOR", "EN_CHEERS", "EN_MATE", "EN_IF", "EN_WHEN", "EN_WOULD", "ES_TIO",
                     "ES_ANDALE", "ES_EH", "ES_FA"})


# Words of one language the grammar does not hold, folded (tokens.fold): they mark an utterance's
# language as its own words do ("hola", "perdón", "olvídalo" are answered in Spanish).
MARKED_WORDS = {w: "es" for w in """hola holi buenas buenos dias tardes noches perdon perdona perdone disculpa
    disculpe disculpas olvidalo olvidala olvidate claro tambien""".split()} | {
    w: "en" for w in "hello hiya sorry nevermind never nothing something".split()}


def lang_of(terminal: str) -> str | None:
    """'en' / 'es' from the terminal's name prefix; None for words of both languages."""
    if terminal.startswith("EN_"):
        return "en"
    if terminal.startswith("ES_"):
        return "es"
    return None


@dataclass(frozen=True)
class Vocabulary:
    """Spellings per terminal (first = shown form) and the reverse index spelling -> terminals."""

    spellings: dict[str, tuple[str, ...]]
    by_spelling: dict[str, frozenset[str]]

    @classmethod
    def from_terminals(cls, terminals) -> "Vocabulary":
        spellings: dict[str, tuple[str, ...]] = {}
        for name, kind, pattern in terminals:
            if name in PLACEHOLDERS or name.startswith("__"):
                continue
            if kind == "str":
                words = (pattern.lower(),)
            else:
                words = tuple(w.lower() for w in _SPELLING.findall(pattern))
            if words:
                spellings[name] = words
        index: dict[str, set[str]] = {}
        for name, words in spellings.items():
            for w in words:
                index.setdefault(w, set()).add(name)
        return cls(spellings, {w: frozenset(n) for w, n in index.items()})

    def shown(self, terminal: str, lang: str | None = None) -> str | None:
        """The form a user is shown for `terminal` ("más"), a placeholder, or None; with `lang`,
        a placeholder says what it stands for in that language ("a number", «un número»)."""
        if terminal in PLACEHOLDERS:
            if lang is not None and terminal in PLACEHOLDER_WORDS:
                return PLACEHOLDER_WORDS[terminal][lang == "es"]
            return PLACEHOLDERS[terminal]
        words = self.spellings.get(terminal)
        return words[0] if words else None

    def words(self) -> set[str]:
        """Every spelling of every word terminal."""
        return set(self.by_spelling)

    def guess_lang(self, text: str, default: str | None = "en") -> str | None:
        """Majority language of the known words of `text` (ties: the first marked word; none: `default`)."""
        counts = {"en": 0, "es": 0}
        first = None
        for w in text.lower().split():
            langs = {lang_of(n) for n in self.by_spelling.get(w, ())} - {None}
            if not langs and fold(w) in MARKED_WORDS:
                langs = {MARKED_WORDS[fold(w)]}
            if len(langs) == 1:
                (lang,) = langs
                counts[lang] += 1
                first = first or lang
        if first is None:
            return default
        return decide_lang(counts["en"], counts["es"], first)


def decide_lang(en: int, es: int, first: str | None) -> str:
    """The utterance's language: the majority of marked words; a tie goes to the first one."""
    if es > en:
        return "es"
    if en > es:
        return "en"
    return first or "en"
