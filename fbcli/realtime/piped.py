"""Piped `--realtime`: a deterministic timeline. `@T text` is applied T simulated seconds after
the last untimed line started; output is one answer per input line, in input order."""
from __future__ import annotations

from collections import deque
from typing import IO

from fbcli.realtime.live import Live, Outcome
from fbcli.realtime.timeline import Line, groups, script
from fbcli.modes.common import turn_lines, write_lines
from fbcli.messages import say
from fbcli.render import Style, echo
from fbcli.wrap import fit
from fbcli.sanitise import finite_or_null, json_text

EPS = 1e-9


def run(session, robot, stdin: IO[str], stdout: IO[str], *, json_mode: bool = False,
        strict: bool = False, ascii: bool = False, observe=None, plots: str | None = None,
        verbose: bool = False) -> int:
    """Run the script on stdin against the simulation; returns the exit status.
    `observe()` is called after every simulated step, before due lines are applied."""
    pending: deque[Line] = deque()

    def due(elapsed: float) -> list[Line]:
        out = []
        while pending and (pending[0].at is None or elapsed >= pending[0].at - EPS):
            out.append(pending.popleft())
        return out

    live = Live(session, robot, due, observe=observe)
    style = Style.from_env(stdout, ascii=True if ascii else None, plots=plots, verbose=verbose)
    try:
        for head, timed in groups(script(stdin)):
            pending.extend(timed)
            live.restart()
            if head is not None:
                live.handle(head)
            if not (head is not None and live.outcomes[-1].turn.quit):
                live.drain(pending)
            pending.clear()
            for o in live.take():
                _emit(o, stdout, json_mode, style, session)
                if o.turn.quit:
                    return 0
                if strict and not o.turn.ok:
                    return 1
    finally:
        live.close()
    return 0


def _emit(o: Outcome, stdout: IO[str], json_mode: bool, style: Style, session=None) -> None:
    if json_mode:
        d = o.turn.to_json()
        if o.line.at is not None and o.timing is not None:
            d["realtime"] = o.timing.to_json()
        stdout.write(json_text(finite_or_null(d)) + "\n")
    else:
        said = f"@{o.line.at:g} {o.line.text}" if o.line.at is not None else o.line.text
        lines = [*echo(said, style), *turn_lines(session, o.turn, style)]
        if o.line.at is not None and o.timing is not None:
            lines += fit([timing_text(o.timing, style, o.turn.lang)], style.width)
        write_lines(stdout, [*lines, ""], style)
    stdout.flush()


def timing_text(t, style: Style, lang: str = "en") -> str:
    """One line: when it took effect and the fastest joint's speed before and after (in `lang`)."""
    b = max((abs(v) for v in t.before), default=0.0)
    a = max((abs(v) for v in t.after), default=0.0)
    return "  " + say("realtime_timing", lang, at=t.at, before=b, arrow=style.arrow, after=a)
