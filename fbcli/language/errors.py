"""The language layer's error: how far an utterance was understood, what could follow, a did-you-mean."""
from __future__ import annotations

from fbcli.errors import ParseError as _BaseParseError

MAX_SHOWN = 12


class ParseError(_BaseParseError):
    """An utterance outside the grammar (or too long, or empty).

    `understood`: the words parsed before the problem; `word`: the word not understood ("" when
    the utterance stops too early); `expected`: words that could come next; `suggestion`: a
    corrected utterance that does parse, or None; `lang`: the utterance's language;
    `candidate`: the nearest in-grammar sentence (fbcli.language.fallback.Candidate) when one is
    close enough to ask "did you mean …?", else None.
    """

    def __init__(self, message_en: str, message_es: str, *, understood: str = "", word: str = "",
                 expected: list[str] | None = None, suggestion: str | None = None, lang: str = "en"):
        super().__init__(message_en, message_es)
        self.understood = understood
        self.word = word
        self.expected = list(expected or [])
        self.suggestion = suggestion
        self.lang = lang
        self.candidate = None

    def __str__(self) -> str:
        return self.message(self.lang)

    @classmethod
    def not_understood(cls, understood: str, word: str, expected: list[str], suggestion: str | None,
                       lang: str, shown: dict[str, list[str]] | None = None) -> "ParseError":
        """`shown`: the words each language's message lists (default: `expected` in both); a language
        with none of its own words to list says what it understood without a list (a Spanish message
        never lists English words)."""
        def listed(x: str) -> str:
            words = shown[x] if shown and x in shown else expected
            return ", ".join(words[:MAX_SHOWN]) + (", …" if len(words) > MAX_SHOWN else "")

        def then(lead: str, x: str) -> str:
            return f"{lead}: {listed(x)}" if listed(x) else ""
        if not word:
            en = f"I understood '{understood}' but it stops there" + then("; after it I expect", "en")
            es = f"Entendí «{understood}» pero ahí se acaba" + then("; después espero", "es")
        elif not understood:
            en = f"I did not understand '{word}'" + then("; I expect one of", "en")
            es = f"No entendí «{word}»" + then("; espero una de", "es")
        else:
            en = f"I understood '{understood}' but not '{word}'" + then("; after it I expect", "en")
            es = f"Entendí «{understood}» pero no «{word}»" + then("; después espero", "es")
        if suggestion:              # one full stop: none after a list that ends in "…"
            en += ("" if en.endswith("…") else ".") + f" Did you mean '{suggestion}'?"
            es += ("" if es.endswith("…") else ".") + f" ¿Querías decir «{suggestion}»?"
        return cls(en, es, understood=understood, word=word, expected=expected, suggestion=suggestion,
                   lang=lang)

    @classmethod
    def too_long(cls, length: int, limit: int, lang: str = "en") -> "ParseError":
        return cls(f"That is {length} characters long; I only parse utterances of up to {limit}.",
                   f"Eso tiene {length} caracteres; solo analizo frases de hasta {limit}.", lang=lang)

    @classmethod
    def empty(cls) -> "ParseError":
        return cls("There is nothing to parse: say a command, a correction or 'help'.",
                   "No hay nada que analizar: di una orden, una corrección o «ayuda».")
