"""The project's error types, one per layer; front ends catch `FbcliError`."""

from fbcli.numerals import in_words


class FbcliError(Exception):
    """Base of every error fbcli reports to a user (never shown as a traceback).

    `message_en` and `message_es` are the two wordings; `message(lang)` picks one.
    """

    def __init__(self, message_en: str, message_es: str | None = None):
        super().__init__(message_en)
        self.message_en = message_en
        self.message_es = message_es or message_en

    def message(self, lang: str = "en") -> str:
        return self.message_es if lang == "es" else self.message_en


class ParseError(FbcliError):
    """The utterance is outside the grammar (language layer)."""


class ParamError(FbcliError):
    """A parameter model was asked for something it cannot do (params layer)."""


class RobotError(FbcliError):
    """The simulated robot cannot do what was asked (robot layer).

    Its Spanish wording is shown with decimal commas («(0,000; -0,450) m») however it was written
    (`:.3f`): `message("es")` passes it through numerals.in_words, so no robot message can forget.
    `verbatim=True` keeps a wording as written (one that quotes program text, which keeps its points).
    """

    def __init__(self, message_en: str, message_es: str | None = None, *, verbatim: bool = False):
        super().__init__(message_en, message_es)
        self.verbatim = verbatim

    def message(self, lang: str = "en") -> str:
        text = super().message(lang)
        return text if self.verbatim else in_words(text, lang)


class TaskDBError(FbcliError):
    """The task database cannot be opened, read or written (taskdb layer)."""


class DialogueError(FbcliError):
    """The session cannot act on a well-formed intent (dialogue layer)."""
