"""The interactive front end (kept for importers): the code lives in fbcli/modes/repl.py."""
from fbcli.modes.repl import (BANNER, Deferred, GrammarCompleter, UnderstoodHistory, history_file,  # noqa: F401
                              make_prompt, run, toolbar_text)
