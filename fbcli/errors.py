"""The project's error types, one per layer; front ends catch `FbcliError`."""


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
    """The simulated robot cannot do what was asked (robot layer)."""


class TaskDBError(FbcliError):
    """The task database cannot be opened, read or written (taskdb layer)."""


class DialogueError(FbcliError):
    """The session cannot act on a well-formed intent (dialogue layer)."""
