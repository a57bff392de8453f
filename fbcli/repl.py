"""The interactive front end: prompt-toolkit with history, grammar completion, toolbar and rich output."""
from __future__ import annotations

import os
import threading
from pathlib import Path

from platformdirs import user_data_dir
from prompt_toolkit import PromptSession
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.completion import Completer, Completion
from prompt_toolkit.history import FileHistory, InMemoryHistory
from rich.console import Console

from fbcli.batch import safe_handle
from fbcli.errors import FbcliError
from fbcli.private import private_dir, private_file
from fbcli.render import Style, render_turn
from fbcli.sanitise import visible

BANNER = ("fbcli — talk to the PA-10. Try: put the cube in the middle of the table · "
          "a little more to the left · OK · help · quit (Ctrl-D)")


class Deferred:
    """A value built in a background thread while the prompt is already up."""

    def __init__(self, factory):
        self._value = self._error = None
        self._thread = threading.Thread(target=self._build, args=(factory,), daemon=True)
        self._thread.start()

    def _build(self, factory) -> None:
        try:
            self._value = factory()
        except BaseException as e:  # handed to the caller of get()
            self._error = e

    @property
    def ready(self) -> bool:
        return not self._thread.is_alive()

    def get(self):
        self._thread.join()
        if self._error is not None:
            raise self._error
        return self._value


class GrammarCompleter(Completer):
    """Completes the word being typed with what the grammar accepts after the words before it.

    `parser` is a Parser, or a callable giving one (None while it is still being built).
    """

    def __init__(self, parser):
        self._parser = parser

    @property
    def parser(self):
        return self._parser() if callable(self._parser) else self._parser

    def get_completions(self, document, complete_event):
        text = document.text_before_cursor
        cut = max(text.rfind(" "), -1) + 1
        prefix, partial = text[:cut], text[cut:].lower()
        parser = self.parser
        if parser is None:
            return
        try:
            words = parser.expected_next(prefix)
        except Exception:  # completion must never break typing
            return
        for w in sorted(set(words)):
            if w.lower().startswith(partial) and w.lower() != partial:
                yield Completion(w, start_position=-len(partial))


def history_file() -> Path | None:
    try:
        return private_file(private_dir(user_data_dir("fbcli")) / "history")     # 0700 dir, 0600 file
    except OSError:
        return None


def toolbar_text(session) -> str:
    if session is None:
        return " starting… "
    run = session.run
    task = run.task if run else "—"
    model = session.family or (next(iter(run.models.values())).kind if run and run.models else "library")
    last = "—"
    if run and run.values:
        name = next(iter(run.values))
        last = f"{name}={run.values[name]:.3f}"
    return f" {session.user} · {task} · {model} · {last} "


def make_prompt(get_session, *, input=None, output=None, history=None) -> PromptSession:
    """The prompt; `get_session()` gives the Session, or None while it is still being built."""
    if history is None:
        path = history_file()
        history = FileHistory(str(path)) if path else InMemoryHistory()

    def parser():
        s = get_session()
        return s.parser if s is not None else None

    return PromptSession(history=history, completer=GrammarCompleter(parser),
                         auto_suggest=AutoSuggestFromHistory(), bottom_toolbar=lambda: toolbar_text(get_session()),
                         complete_while_typing=True, input=input, output=output)


def run(session, opts: dict, *, input=None, output=None, console=None) -> int:
    """The read-eval-print loop: Ctrl-C cancels the line, Ctrl-D (or 'quit') exits.

    `session` is a Session or a Deferred one (built in the background: the prompt appears at once).
    """
    console = console or Console(highlight=False, markup=False, no_color=bool(os.environ.get("NO_COLOR")))
    deferred = session if isinstance(session, Deferred) else None

    def current():
        if deferred is None:
            return session
        return deferred.get() if deferred.ready else None

    prompt = make_prompt(current, input=input, output=output)
    style = Style(width=console.width, ascii=opts.get("ascii", False))
    console.print(BANNER)
    while True:
        try:
            text = prompt.prompt("fbcli> ")
        except KeyboardInterrupt:
            continue
        except EOFError:
            break
        except FbcliError as e:           # the deferred session could not start (bad database ...)
            console.print(f"fbcli: {visible(e.message_en)}")
            return 2
        if not text.strip() and getattr(current(), "pending", None) is None:
            continue                      # Enter alone answers "did you mean …?" with yes; else nothing
        try:
            s = deferred.get() if deferred is not None else session
        except FbcliError as e:
            console.print(f"fbcli: {visible(e.message_en)}")
            return 2
        turn = safe_handle(s, text.strip())
        for line in render_turn(turn, style):
            console.print(line, style="red" if line.startswith(("✗", "x ")) and not turn.ok else None,
                          soft_wrap=True)
        if turn.quit:
            break
    return 0
