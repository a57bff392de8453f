"""The interactive front end: prompt-toolkit with history, grammar completion and a toolbar.

Ctrl-C at the prompt clears the line; Ctrl-C while a command runs stops the arm (a second one
within a second quits); Ctrl-D says goodbye as `quit` does (and lets go of what is held).
"""
from __future__ import annotations

import os
import sys
import threading
from dataclasses import replace
from pathlib import Path

from platformdirs import user_data_dir
from prompt_toolkit import PromptSession
from prompt_toolkit.application import get_app_or_none
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.completion import Completer, Completion
from prompt_toolkit.history import FileHistory, History, InMemoryHistory
from prompt_toolkit.key_binding import KeyBindings
from prompt_toolkit.key_binding.bindings.mouse import load_mouse_bindings
from prompt_toolkit.keys import Keys
from prompt_toolkit.styles import Style as PTStyle
from rich.console import Console

from fbcli.confirm import reply
from fbcli.errors import FbcliError, ParseError
from fbcli.messages import FAMILY_ES, model_label, operator_lang, param_label, say, task_name
from fbcli.migration_notes import StartNotes
from fbcli.modes.common import alias, is_clear, safe_handle, turn_lines
from fbcli.modes.interrupt import Cancelled, Interrupts, sigint_kept
from fbcli.numerals import number
from fbcli.private import private_dir, private_file
from fbcli.render import Style, can_encode
from fbcli.sanitise import visible
from fbcli.wrap import fit

BANNER = say("banner", "en")         # what the REPL says first (in Spanish: say("banner", "es"))
PROMPT = "fbcli> "
CONFIRM_PROMPT = {"en": "(yes / no)> ", "es": "(sí / no)> "}
ERASE_LINE_ABOVE = "\x1b[1A\x1b[2K"          # cursor up one line, clear it


class Deferred:
    """A value built in a background thread while the prompt is already up."""

    def __init__(self, factory):
        self._value = self._error = None
        self._lock = threading.Lock()
        self._over = False
        self._then: list = []
        self._thread = threading.Thread(target=self._build, args=(factory,), daemon=True)
        self._thread.start()

    def _build(self, factory) -> None:
        try:
            self._value = factory()
        except BaseException as e:  # handed to the caller of get()
            self._error = e
        with self._lock:
            self._over, then = True, self._then
        for callback in then:
            callback(self._value, self._error)

    def when_built(self, callback) -> None:
        """Call `callback(value, error)` once the build is over (`error`: what it raised, else
        None): from the building thread, or at once if it is over already."""
        with self._lock:
            if not self._over:
                self._then.append(callback)
                return
        callback(self._value, self._error)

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

    `source` has `expected_next(prefix)` (a Session, a Parser), or is a callable giving one
    (None while it is still being built).
    """

    def __init__(self, source):
        self._source = source

    @property
    def source(self):
        """What `expected_next(prefix)` is asked of now (None while it is still being built)."""
        return self._source() if callable(self._source) else self._source

    def get_completions(self, document, complete_event):
        text = document.text_before_cursor
        cut = max(text.rfind(" "), -1) + 1
        prefix, partial = text[:cut], text[cut:].lower()
        try:                # a session that failed to build raises here: said at the next line, not in the loop
            source = self.source
            words = source.expected_next(prefix) if source is not None else ()
        except Exception:  # completion must never break typing
            return
        for w in sorted(set(words)):
            if w.lower().startswith(partial) and w.lower() != partial:
                yield Completion(w, start_position=-len(partial))


class UnderstoodHistory(History):
    """A history that keeps only the lines that were understood: a typo is never suggested
    again. The prompt appends every line; `keep()` or `drop()` then decides."""

    def __init__(self, inner: History):
        super().__init__()
        self.inner = inner
        self._pending: str | None = None

    def load_history_strings(self):
        yield from self.inner.load_history_strings()

    def store_string(self, string: str) -> None:
        self._pending = string

    def keep(self) -> None:
        if self._pending is not None:
            self.inner.store_string(self._pending)
        self._pending = None

    def drop(self) -> None:
        """The last line was not understood: out of the history (and so of the suggestions)."""
        if self._pending is not None and self._loaded_strings and self._loaded_strings[0] == self._pending:
            self._loaded_strings.pop(0)
        self._pending = None


def history_file() -> Path | None:
    try:
        return private_file(private_dir(user_data_dir("fbcli")) / "history")     # 0700 dir, 0600 file
    except OSError:
        return None


def toolbar_text(session, width: int | None = None, lang: str = "en") -> str:
    """Who, which task, which model family, and the last value in use, each labelled, in the
    session's language (else `lang`), named as its messages name them (no internal id in Spanish);
    without the labels when that does not fit `width` columns (a narrow terminal cut the value
    off). While the session is still being built, that it is starting, in `lang`."""
    if session is None:
        return f" {say('toolbar_starting', lang)} "
    st = session.status()
    lang = st["lang"] or lang
    task = task_name(st["task"], lang) if st["task"] else "—"
    model = st["model"] and (FAMILY_ES.get(st["model"], model_label(st["model"], lang)) if lang == "es" else st["model"])
    model = model or ("según la tarea" if lang == "es" else "per task")
    last = f"{param_label(st['param'], lang)} {number(st['value'], '.3f', lang)}" if st["param"] else "—"
    words = ("usuario", "tarea", "modelo", "valor") if lang == "es" else ("user", "task", "model", "value")
    values = (st["user"], task, model, last)
    text = " " + visible(" · ".join(f"{w}: {v}" for w, v in zip(words, values))) + " "
    if width is not None and len(text) > width:
        text = " " + visible(" · ".join(values)) + " "
    return text


def _columns() -> int | None:
    """The terminal's width as the running prompt sees it, or None."""
    app = get_app_or_none()
    try:
        return app.output.get_size().columns if app is not None else None
    except Exception:  # noqa: BLE001 - a toolbar must never break the prompt
        return None


def mouse_reports() -> KeyBindings:
    """prompt-toolkit's handling of a terminal's mouse reports, with what only looks like one (an
    escape code typed or pasted, e.g. a colour's "\x1b[31m") ignored: its own handler raised on
    that, a traceback and a "Press ENTER to continue" on the operator's terminal."""
    handle = load_mouse_bindings().get_bindings_for_keys((Keys.Vt100MouseEvent,))[0].handler
    bindings = KeyBindings()

    @bindings.add(Keys.Vt100MouseEvent)
    def _(event):
        try:
            return handle(event)
        except (ValueError, KeyError, IndexError):    # not a mouse report it can read: nothing happened
            return None
    return bindings


def make_prompt(get_session, *, input=None, output=None, history=None, lang: str = "en") -> PromptSession:
    """The prompt; `get_session()` gives the Session, or None while it is still being built (the
    toolbar then says so in `lang`)."""
    if history is None:
        path = history_file()
        history = UnderstoodHistory(FileHistory(str(path)) if path else InMemoryHistory())

    # with NO_COLOR the grey of a suggestion is gone: underline tells it from what was typed
    style = PTStyle.from_dict({"auto-suggestion": "underline"}) if os.environ.get("NO_COLOR") else None
    prompt = PromptSession(history=history, completer=GrammarCompleter(get_session),
                           auto_suggest=AutoSuggestFromHistory(), key_bindings=mouse_reports(),
                           bottom_toolbar=lambda: toolbar_text(get_session(), _columns(), lang),
                           complete_while_typing=True, input=input, output=output, style=style,
                           refresh_interval=0.5)
    return prompt


def terminal_stream():
    """The REPL's own handle on the terminal: a copy of fd 1, so that what it says while the arm
    moves ("Press Ctrl-C again …") is seen although the simulator's calls silence fds 1 and 2
    (fbcli/robot/quiet.py); sys.stdout if it has no file descriptor."""
    try:
        fd = os.dup(sys.stdout.fileno())
    except (AttributeError, ValueError, OSError):
        return sys.stdout
    return os.fdopen(fd, "w", encoding=sys.stdout.encoding or "utf-8", errors="replace", buffering=1)


def _parsed(session, line: str):
    """What parsing `line` (its alias) gives: the Intent, or the ParseError the session answers
    it with. Parsed once: the same result is handed to the session (safe_handle's `parsed`)."""
    try:
        return session.parse(alias(line))
    except ParseError as e:
        return e


def _to_act(session, line: str, parsed):
    """What handling `line` will act on: the pending proposal's intent when the line answers
    "did you mean …?" with yes (Session.confirms), else what the line parsed to (an Intent or a
    ParseError)."""
    confirmed = session.confirms(line)
    return confirmed.intent if confirmed is not None else parsed


def confirm_question(session, intent) -> tuple[str, str] | None:
    """What to ask before acting on `intent` at the prompt, and in which language: a `reset all`
    that would forget something asks "Forget everything you taught me …? (yes / no)" (piped and
    --json runs never ask); else None."""
    from fbcli import meta          # lazy: the session's own module, loaded with the session
    if getattr(intent, "action", None) != "reset" or intent.arg != "all":
        return None
    lang = session.language(intent.lang)
    question = meta.reset_all_question(session, lang)
    return None if question is None else (question, lang)


def moving_note(session, intent) -> str | None:
    """The line shown while a line that moves the arm is handled ("… moving (Ctrl-C stops the
    arm)"), erased when the answer comes; None for lines that do not move it."""
    moves = getattr(intent, "kind", None) in ("command", "correction", "approval") or \
        getattr(intent, "action", None) == "repeat"
    if not moves:
        return None
    lang = session.language(intent.lang)
    return say("moving" if session.robot_started is not None else "starting_arm", lang)


def run(session, opts: dict, *, input=None, output=None, console=None, at_prompt=None, notes=None) -> int:
    """The read-eval-print loop. `session` is a Session or a Deferred one (built in the
    background: the prompt appears at once). `at_prompt` (a threading.Event), if given, is set
    while the loop waits for a line and clear while it handles one (the parser's warm-up runs
    only then: fbcli/warmup.py). `notes` (migration_notes.StartNotes, told by the build when the
    database is open) says what opening the database migrated, once: between prompts as soon as
    it is open, else on the way out, however the loop ends (without it: the session's database's,
    once the session is built)."""
    own = notes is None
    if own:
        notes = StartNotes(opts.get("lang"), sys.stderr)
    deferred = session if isinstance(session, Deferred) else None
    if deferred is not None:              # told by the build's end at the latest (or only: own notes)
        deferred.when_built(lambda value, error: _tell_built(value, error, notes))
    elif own:
        notes.opened(session.db)
    try:
        with sigint_kept():      # prompt-toolkit's SIGINT handler outlived a failed prompt (a nested one)
            return _loop(session, opts, input=input, output=output, console=console, at_prompt=at_prompt,
                         notes=notes)
    finally:
        notes.say(wait=True)


def _tell_built(session, error: BaseException | None, notes: StartNotes) -> None:
    """Tell `notes` the database of the `session` a build made, or (`error`: it failed, and says
    why where the session is used) that there is none. A database told already stays the one."""
    if error is None:
        notes.opened(session.db)
    else:
        notes.ended()


def _loop(session, opts: dict, *, input, output, console, at_prompt, notes) -> int:
    """run's loop; what it prints before leaving, the migration notes are said first."""
    console = console or Console(file=terminal_stream(), highlight=False, markup=False,
                                 no_color=bool(os.environ.get("NO_COLOR")))
    deferred = session if isinstance(session, Deferred) else None

    def current():
        if deferred is None:
            return session
        return deferred.get() if deferred.ready else None

    def robot():
        s = current()
        return s.robot_started if s is not None else None

    lang = operator_lang(opts.get("lang"))     # its own words, before any answer: --lang, else the locale's
    prompt = make_prompt(current, input=input, output=output, lang=lang)
    history = prompt.history if isinstance(prompt.history, UnderstoodHistory) else None
    ascii_ = opts.get("ascii", False) or not can_encode(console.file)

    def show(lines, failed: bool = False) -> None:
        for line in lines:
            console.print(line, style="red" if failed and line.startswith(("✗", "x ")) else None,
                          soft_wrap=True)

    def style() -> Style:          # the width is read at every turn: the terminal may be resized
        return Style(width=max(30, console.width), ascii=ascii_, plots=opts.get("plots") or "changed",
                     verbose=bool(opts.get("verbose")))

    def confirm(line: str, question: str, qlang: str) -> str | None:
        """Ask `question`; the line to handle (`line` on a yes, another line typed instead), or None."""
        if history is not None:
            history.keep()
        show(fit([f"? {question}"], style().width))
        try:
            answer = waiting(prompt.prompt, CONFIRM_PROMPT[qlang])
        except (KeyboardInterrupt, EOFError):
            answer = ""
        if history is not None:
            history.drop()                # a yes or no is no line to recall
        verdict = reply(answer) if answer.strip() else "no"
        if verdict == "yes":
            return line
        show([say("reset_all_kept", qlang)])
        return answer.strip() if verdict is None else None     # something else: a line of its own

    def again_note() -> None:
        """Said from the signal handler: straight to the file descriptor (the main thread may be
        inside a write to the same buffered file: writing there again raised "reentrant call"),
        over the terminal's "^C" echo."""
        text = say("interrupt_again", lang)
        try:
            fd = console.file.fileno()
        except (AttributeError, ValueError, OSError):
            fd = None
        if fd is None:
            console.print(text)
            return
        prefix = "\r\x1b[K" if console.is_terminal else ""
        os.write(fd, (prefix + text + "\n").encode(getattr(console.file, "encoding", None) or "utf-8", "replace"))

    def waiting(ask, *args):
        """`ask(*args)` (a prompt), `at_prompt` set meanwhile."""
        if at_prompt is not None:
            at_prompt.set()
        try:
            return ask(*args)
        finally:
            if at_prompt is not None:
                at_prompt.clear()

    def note_migration(wait: bool = False) -> None:
        """What opening the database migrated, once, as soon as it is open (`wait`: on the way
        out, waiting for the open if it is still under way; `notes` are told by whoever opens
        it: the build, or run when it made them)."""
        console.file.flush()
        notes.say(wait)

    def leave(code: int, message: str) -> int:
        """Say the migration notes (once), then `message`; `code`."""
        note_migration(wait=True)
        console.print(message)
        return code

    interrupts = Interrupts(robot, on_first=again_note)
    console.print(say("banner", lang))
    while True:
        note_migration()
        try:
            text = waiting(prompt.prompt, PROMPT)
        except KeyboardInterrupt:         # clears the line; right after a stop, a second one quits
            if interrupts.again():
                return leave(130, say("bye", lang))
            continue
        except EOFError:
            text = None
        except FbcliError as e:           # the deferred session could not start (bad database ...)
            return leave(2, f"fbcli: {visible(e.message(lang))}")
        if text is not None and not text.strip() and getattr(current(), "pending", None) is None:
            continue                      # Enter alone answers "did you mean …?" with yes; else nothing
        if text is not None and is_clear(text):
            console.clear()
            continue
        handling = False
        try:                              # Ctrl-C from here on stops (or cancels) this line only
            s = deferred.get() if deferred is not None else session
            note_migration()
            line = text.strip() if text is not None else ("salir" if lang == "es" else "quit")   # Ctrl-D
            parsed = _parsed(s, line)
            asked = confirm_question(s, parsed) if text is not None else None
            if asked is not None:         # reset all: only a yes goes on; Enter, Ctrl-C, Ctrl-D are a no
                answered = confirm(line, *asked)
                if answered is None:
                    continue
                if answered != line:      # another line typed instead of yes / no
                    line, parsed = answered, _parsed(s, answered)
            with interrupts:
                handling = True
                note = moving_note(s, _to_act(s, line, parsed)) if console.is_terminal else None
                working = fit([note], style().width) if note else []     # wrapped: never cut off
                for part in working:
                    console.print(part, style="dim", soft_wrap=True)
                turn = safe_handle(s, line, parsed=parsed)
                if working and not interrupts.requested:
                    console.file.write(ERASE_LINE_ABOVE * len(working))   # the note goes: the answer takes its place
                    console.file.flush()
        except FbcliError as e:           # the deferred session could not start (bad database ...)
            return leave(2, f"fbcli: {visible(e.message(lang))}")
        except Cancelled:                 # before the arm existed: nothing moved
            console.print(say("cancelled", lang))
            continue
        except KeyboardInterrupt:
            if handling:                  # Ctrl-C twice within a second: leave
                return leave(130, say("bye", lang))
            console.print(say("cancelled", lang))     # before the line was handled: nothing moved
            continue
        lang = turn.lang if turn.lang in ("en", "es") else lang
        if history is not None:
            history.keep() if turn.ok else history.drop()
        if interrupts.requested and not turn.ok:
            turn = replace(turn, message=say("interrupted", lang))
        if turn.quit or text is None:
            note_migration(wait=True)
        show(turn_lines(s, turn, style()), failed=not turn.ok)
        if turn.quit or text is None:
            break
    return 0
