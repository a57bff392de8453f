"""The interactive front end: prompt-toolkit with history, grammar completion, toolbar and rich output."""
from __future__ import annotations

import os
from pathlib import Path

from prompt_toolkit import PromptSession
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.completion import Completer, Completion
from prompt_toolkit.history import FileHistory, InMemoryHistory

from fbcli.batch import safe_handle
from fbcli.render import Style, render_turn

BANNER = ("fbcli — talk to the PA-10. Try: put the cube in the middle of the table · "
          "a little more to the left · OK · help · quit (Ctrl-D)")


class GrammarCompleter(Completer):
    """Completes the word being typed with what the grammar accepts after the words before it."""

    def __init__(self, parser):
        self.parser = parser

    def get_completions(self, document, complete_event):
        text = document.text_before_cursor
        cut = max(text.rfind(" "), -1) + 1
        prefix, partial = text[:cut], text[cut:].lower()
        try:
            words = self.parser.expected_next(prefix)
        except Exception:  # completion must never break typing
            return
        for w in sorted(set(words)):
            if w.lower().startswith(partial) and w.lower() != partial:
                yield Completion(w, start_position=-len(partial))


def history_file() -> Path | None:
    from platformdirs import user_data_dir
    try:
        d = Path(user_data_dir("fbcli"))
        d.mkdir(parents=True, exist_ok=True)
        return d / "history"
    except OSError:
        return None


def toolbar_text(session) -> str:
    run = session.run
    task = run.task if run else "—"
    model = session.family or (next(iter(run.models.values())).kind if run and run.models else "library")
    last = "—"
    if run and run.values:
        name = next(iter(run.values))
        last = f"{name}={run.values[name]:.3f}"
    return f" {session.user} · {task} · {model} · {last} "


def make_prompt(session, *, input=None, output=None, history=None) -> PromptSession:
    if history is None:
        path = history_file()
        history = FileHistory(str(path)) if path else InMemoryHistory()
    return PromptSession(history=history, completer=GrammarCompleter(session.parser),
                         auto_suggest=AutoSuggestFromHistory(), bottom_toolbar=lambda: toolbar_text(session),
                         complete_while_typing=True, input=input, output=output)


def run(session, opts: dict, *, input=None, output=None, console=None) -> int:
    """The read-eval-print loop: Ctrl-C cancels the line, Ctrl-D (or 'quit') exits."""
    from rich.console import Console
    console = console or Console(highlight=False, markup=False, no_color=bool(os.environ.get("NO_COLOR")))
    prompt = make_prompt(session, input=input, output=output)
    style = Style(width=console.width, ascii=opts.get("ascii", False))
    console.print(BANNER)
    while True:
        try:
            text = prompt.prompt("fbcli> ")
        except KeyboardInterrupt:
            continue
        except EOFError:
            break
        if not text.strip():
            continue
        turn = safe_handle(session, text.strip())
        for line in render_turn(turn, style):
            console.print(line, style="red" if line.startswith(("✗", "x ")) and not turn.ok else None,
                          soft_wrap=True)
        if turn.quit:
            break
    return 0
