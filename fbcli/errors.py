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

    #: whether `message("es")` shows its numbers with decimal commas (numerals.in_words), however
    #: they were written (`:.3f`, `:g`): so no message of such a class can forget. Off for a class
    #: whose texts quote a user's input or a path (ParseError, TaskDBError).
    decimal_commas = False

    def message(self, lang: str = "en") -> str:
        text = self.message_es if lang == "es" else self.message_en
        return in_words(text, lang) if self.decimal_commas and not getattr(self, "verbatim", False) else text


class ParseError(FbcliError):
    """The utterance is outside the grammar (language layer)."""


class ParamError(FbcliError):
    """A parameter model was asked for something it cannot do (params layer)."""

    decimal_commas = True


class RobotError(FbcliError):
    """The simulated robot cannot do what was asked (robot layer).

    Its Spanish wording has decimal commas («(0,000; -0,450) m»: `decimal_commas`); `verbatim=True`
    keeps one as written (one that quotes program text, which keeps its points).
    """

    decimal_commas = True

    def __init__(self, message_en: str, message_es: str | None = None, *, verbatim: bool = False):
        super().__init__(message_en, message_es)
        self.verbatim = verbatim


class TaskDBError(FbcliError):
    """The task database cannot be opened, read or written (taskdb layer)."""


class DialogueError(FbcliError):
    """The session cannot act on a well-formed intent (dialogue layer)."""

    decimal_commas = True
