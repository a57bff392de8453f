"""Interactive `--realtime`: the simulation runs against the wall clock in a worker thread
while prompt-toolkit's asyncio prompt stays live; the step in progress is shown in the
toolbar under it (never over the output), and the answers print in the order the lines
were typed, once the motion they arrived in is over.

Everything that touches the session runs in the worker, which drives each line's motion a
simulated step at a time (the steps themselves too: the robot call is a generator it
resumes, fbcli/stepwise.py): the prompt only queues what is typed. A line typed while
the arm moves is due at once ("now"), so the live controller applies it after the next
simulated step, before the one after.
"""
from __future__ import annotations

import asyncio
import contextvars
import os
import queue
import sys
import threading
from collections import deque
from typing import Callable

from fbcli.messages import operator_lang, say, step_gloss
from fbcli.modes.common import internal_error, is_clear, turn_lines
from fbcli.numerals import number
from fbcli.realtime.live import Live, Outcome
from fbcli.realtime.timeline import Line
from fbcli.render import Style, echo

BANNER = say("banner_realtime", "en")     # what it says first (in Spanish: say("banner_realtime", "es"))


def status_text(robot, heard: str | None = None, lang: str = "en") -> str:
    """The step in progress and its progress along the current segment, or '' when idle;
    `heard`: the last line taken while the arm moves."""
    ctl = robot.control
    op = ctl.op
    if op is None:
        return ""
    n = 20
    done = int(round(max(0.0, min(1.0, ctl.progress)) * n))
    text = f"▶ {step_gloss(op, lang) or op}  [{'#' * done}{'.' * (n - done)}] {ctl.progress:4.0%}  t={number(robot.sim_time, '7.2f', lang)} s"
    return text + ("  · " + say("rt_heard", lang, heard=heard) if heard else "")


class Worker:
    """Handles every line against the session in the thread that owns it (and the robot and
    the database); while the arm moves, typed lines are applied live by the controller."""

    def __init__(self, session, robot, write: Callable[[str], None], style: Style,
                 observe: Callable[[], None] | None = None):
        self.session, self.robot, self.write, self.style = session, robot, write, style
        self.observe = observe            # called after every simulated step (benchmarks)
        self.inbox: queue.SimpleQueue[Line | None] = queue.SimpleQueue()
        self._head = -1
        self._n = 0
        self.heard: str | None = None      # the last line applied while the arm moved (the toolbar)
        self.lang = session.language()     # the toolbar's language: the last answer's

    def say(self, text: str) -> None:
        """Queue a typed line (called from the prompt's thread); the pacer's sleep is cut short, so
        the line is heard at the end of the next control period."""
        self.inbox.put(Line(self._n, text))
        self._n += 1
        self.robot.control.wake()

    def finish(self) -> None:
        self.inbox.put(None)

    def _typed(self, elapsed: float) -> list[Line]:
        out = []
        while True:
            try:
                line = self.inbox.get_nowait()
            except queue.Empty:
                return out
            if line is None:            # Ctrl-D while moving: handled after the motion
                self.inbox.put(None)
                return out
            out.append(line)

    def run(self) -> None:
        live = Live(self.session, self.robot, self._typed, observe=self.observe)
        live.notify = self._heard
        try:
            while True:
                line = self.inbox.get()
                if line is None:
                    break
                live.restart()
                self._head = line.index
                live.handle(line)
                live.drain(deque())
                quit_ = False
                for o in live.take():             # in the order typed
                    self._show(o)
                    quit_ = quit_ or o.turn.quit
                self.heard = None
                if quit_:
                    break
        except Exception as exc:  # noqa: BLE001 - never a traceback at the prompt
            self.write(internal_error(exc, self.session.language()))
        finally:
            live.close()

    def _heard(self, o: Outcome) -> None:
        self.heard = o.line.text

    def _show(self, o: Outcome) -> None:
        """One answer; a line typed while the arm moved is named first (the prompt showed it earlier)."""
        head = echo(o.line.text, self.style) if o.line.index != self._head else []
        self.lang = "es" if o.turn.lang == "es" else "en"
        self.write("\n".join(head + turn_lines(self.session, o.turn, self.style) + [""]))


class PromptThread(threading.Thread):
    """prompt-toolkit's asyncio prompt in its own thread and event loop; the worker's answers are
    printed above it (print_above). `completion_source`: what the prompt's completer asks for the
    words that may follow what is typed, `expected_next(prefix)` (the Session)."""

    def __init__(self, worker: Worker, robot, completion_source, input, output):
        super().__init__(name="fbcli-prompt", daemon=True)
        self.worker, self.robot, self.input, self.output = worker, robot, input, output
        self.completion_source = completion_source
        self.ready = threading.Event()
        self._loop: asyncio.AbstractEventLoop | None = None
        self._done: asyncio.Event | None = None
        self._ps = None
        self._context: contextvars.Context | None = None
        self._printing: list = []          # prints not done yet (in the loop's thread only)
        self.error: BaseException | None = None

    def run(self) -> None:
        try:
            asyncio.run(self._main())
        except BaseException as exc:  # noqa: BLE001 - reported by the caller, never a traceback
            self.error = exc
        finally:
            self.ready.set()
            self.worker.finish()

    def quit(self) -> None:
        """Leave the prompt (called from the worker's thread)."""
        loop = self._loop
        if loop is None or loop.is_closed():
            return

        async def stop() -> None:
            await asyncio.gather(*self._printing, return_exceptions=True)   # "Bye." is seen first
            self._done.set()
            if self._ps is not None and self._ps.app.is_running:
                self._ps.app.exit(exception=EOFError())
        try:
            loop.call_soon_threadsafe(lambda: asyncio.ensure_future(stop()), context=self._context)
        except RuntimeError:       # the loop has just closed
            pass

    def print_above(self, text: str) -> None:
        """Print `text` above the prompt (called from the worker's thread): in the prompt's event
        loop, in the order called, the prompt and its toolbar erased first and drawn again after,
        so nothing is written over them. Scheduled in the prompt's own context: the flush thread of
        prompt-toolkit's patch_stdout runs in an empty one, where no application is running, and
        wrote at the cursor, after the prompt."""
        loop = self._loop
        if loop is None or loop.is_closed() or self._context is None:
            self._write(text)
            return
        try:
            loop.call_soon_threadsafe(self._print_in_loop, text, context=self._context)
        except RuntimeError:       # the loop has just closed
            self._write(text)

    def _print_in_loop(self, text: str) -> None:
        from prompt_toolkit.application import run_in_terminal   # lazy: prompt_toolkit, terminal only
        done = run_in_terminal(lambda: self._write(text), in_executor=False)
        self._printing = [f for f in self._printing if not f.done()] + [done]

    def _write(self, text: str) -> None:
        self.output.write_raw(text.replace("\r\n", "\n").replace("\n", "\r\n") + "\r\n")
        self.output.flush()

    async def _main(self) -> None:
        # lazy: prompt_toolkit (and the REPL's completer, which needs it) only on a terminal
        from prompt_toolkit import PromptSession
        from prompt_toolkit.application import create_app_session
        from prompt_toolkit.shortcuts import clear as clear_screen

        from fbcli.repl import GrammarCompleter

        self._loop, self._done = asyncio.get_running_loop(), asyncio.Event()
        with create_app_session(input=self.input, output=self.output):
            self._context = contextvars.copy_context()
            def toolbar() -> str:
                lang = self.worker.lang
                return " " + (status_text(self.robot, self.worker.heard, lang) or say("rt_idle", lang))[:200] + " "

            self._ps = PromptSession(completer=GrammarCompleter(self.completion_source), refresh_interval=0.1,
                                     bottom_toolbar=toolbar)
            self.ready.set()
            while not self._done.is_set():
                try:
                    text = await self._ps.prompt_async("fbcli> ")
                except KeyboardInterrupt:
                    if self.robot.control.in_flight:
                        self.worker.say("stop")
                    continue
                except EOFError:
                    break
                if is_clear(text):                  # a terminal: the screen is cleared, nothing said
                    clear_screen()
                elif text.strip():
                    self.worker.say(text.strip())


def run(session, robot, opts: dict, *, input=None, output=None, write=None) -> int:
    """The live prompt; returns when the user quits (or Ctrl-D)."""
    if output is None:
        from prompt_toolkit.output import create_output    # lazy: prompt_toolkit, terminal only
        # the robot points fds 1 and 2 at /dev/null while it steps (PyBullet's C warnings);
        # the prompt writes to its own copy of the terminal, so it stays visible meanwhile
        out = os.fdopen(os.dup(sys.stdout.fileno()), "w", encoding=sys.stdout.encoding or "utf-8")
        output = create_output(stdout=out)
    worker = Worker(session, robot, write or (lambda text: ui.print_above(text)),
                    Style.from_env(sys.stdout, ascii=True if opts.get("ascii") else None,
                                   plots=opts.get("plots"), verbose=opts.get("verbose", False)))
    ui = PromptThread(worker, robot, session, input, output)
    worker.write(say("banner_realtime", operator_lang(opts.get("lang"))))   # before the prompt is drawn
    ui.start()
    ui.ready.wait()
    try:
        worker.run()
    finally:
        ui.quit()
        ui.join(timeout=5)
    if ui.error is not None and not isinstance(ui.error, (EOFError, KeyboardInterrupt)):
        print("fbcli: " + internal_error(ui.error, session.language(), "prompt_failed"), file=sys.stderr)
        return 1
    return 0
