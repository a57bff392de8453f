"""Text rendering of a Turn (pure: returns lines that fit the style's width).

The screen after a command: one line for the task, the steps (folded to one line when all
succeed, unless verbose), a top-down map of the table, the plot of the parameter that matters,
and last, right above the prompt, what the operator can do next. After a correction: the
before/after plot of that one parameter (and the map when a place moved), what moved and by
how much, then what to do next. `show parameters` lists and plots every parameter.
"""
from __future__ import annotations

import os
import textwrap
import unicodedata
from dataclasses import dataclass, replace

from fbcli.messages import (event_word, label, model_label, param_label, program_lines, quote, say, step_error,
                            step_gloss, step_name, task_phrase, world_text)
from fbcli.numerals import number, number_list, separator
from fbcli.plots import Curve, plot
from fbcli.sanitise import visible
from fbcli.table_map import draw_map, legend
from fbcli.turn import TABLE_KEEP
from fbcli.wrap import fit, output_width, wrap

PLOTS = ("all", "changed", "none")
PLOT_DATA_MIN = 24                 # narrowest plot area worth drawing (columns)
PLOT_MARGIN = 9                    # the y-axis labels left of a plot's area
MAP_MIN, MAP_MAX = 34, 56          # columns of the table map beside a plot
MAP_ALONE = 44                     # columns of the table map on its own
GAP = 2


@dataclass(frozen=True)
class Style:
    """How turns are drawn: width, plain ASCII or Unicode, which plots, how much detail."""

    width: int = 80
    ascii: bool = False
    plots: str = "changed"         # all | changed | none
    verbose: bool = False

    @classmethod
    def from_env(cls, stream=None, *, ascii: bool | None = None, plots: str | None = None,
                 verbose: bool = False, environ=None) -> "Style":
        """The one output style of every front end: the width rule (wrap.output_width), ASCII
        when `stream` cannot show Unicode, the plots choice."""
        environ = os.environ if environ is None else environ
        if ascii is None:
            ascii = stream is not None and not can_encode(stream)
        return cls(width=output_width(stream, environ), ascii=bool(ascii),
                   plots=plots if plots in PLOTS else "changed", verbose=bool(verbose))

    @property
    def ok(self) -> str:
        return "ok" if self.ascii else "✓"

    @property
    def bad(self) -> str:
        return "x" if self.ascii else "✗"

    @property
    def arrow(self) -> str:
        return "->" if self.ascii else "→"

    @property
    def prompt_marker(self) -> str:
        return ">" if self.ascii else "›"


ASCII_SUBSTITUTES = str.maketrans({"—": "-", "–": "-", "·": "|", "→": "->", "←": "<-", "…": "...", "«": '"',
                                   "»": '"', "¿": "", "¡": "", "‹": "<", "›": ">", "✓": "ok", "✗": "x",
                                   "σ": "sigma", "α": "alpha", "×": "x", "±": "+-"})


def can_encode(stream, text: str = "●✓▲─·áñ░") -> bool:
    """Whether `stream`'s encoding can show `text` (else: plain ASCII output)."""
    try:
        text.encode(getattr(stream, "encoding", None) or "ascii")
        return True
    except (UnicodeEncodeError, LookupError):
        return False


def to_ascii(line: str) -> str:
    """A line for an output that cannot show Unicode: symbols spelt out, accents dropped."""
    line = unicodedata.normalize("NFKD", line.translate(ASCII_SUBSTITUTES))
    return "".join(ch for ch in line if not unicodedata.combining(ch)).encode("ascii", "replace").decode()


#: the longest input line echoed whole (the parser takes 500 characters); a longer one is cut with " …"
ECHO_MAX = 600


def echo(text: str, style: Style) -> list[str]:
    """The echo of an input line, as every front end shows it (a line longer than ECHO_MAX cut:
    its answer says how long it was)."""
    shown = text if len(text) <= ECHO_MAX else text[:ECHO_MAX] + " …"
    return fit([f"{style.prompt_marker} {visible(shown)}"], style.width)


# ---------------------------------------------------------------- parameter text
def _param_variants(change, lang: str, pad: int = 8) -> tuple[list[str], str]:
    """A parameter row from widest to narrowest (short 'was', no model kind, no normalised
    value), and what follows it (this user's learned steps, on `show`); its name `pad` wide."""
    m, c = change.after, change
    name = param_label(c.name, lang).ljust(pad)
    was = c.before is not None and c.event != "show"
    centre, disp, was_w = label("centre", lang), label("dispersion", lang), label("was", lang)
    world = world_text(c.spec, c.value, lang)

    def n(x) -> str:
        return number(x, ".3f", lang)
    core = f"{centre} {n(m.center)}  {disp} {n(m.dispersion)}"
    tails = [f"  ({was_w} {centre} {n(c.before.center)}{separator(lang)}{disp} {n(c.before.dispersion)})",
             f"  ({was_w} {number_list((c.before.center, c.before.dispersion), '.3f', lang)})"] if was else ["", ""]
    steps = getattr(m, "steps", None)
    extra = ""
    if steps is not None and c.event == "show":            # this user's learned c_1..c_5 (eq. 5)
        extra = f"  {label('steps', lang)} " + "/".join(number(x, ".3g", lang) for x in steps)
    kind = model_label(m.kind, lang)
    return [f"  {name} = {n(c.value)} ({world})  {kind}  {core}{tails[0]}",
            f"  {name} = {n(c.value)} ({world})  {kind}  {core}{tails[1]}",
            f"  {name} = {n(c.value)} ({world})  {core}{tails[1]}",
            f"  {name} {world:>9}  {core}{tails[1]}"], extra


def param_rows(changes, style: Style, lang: str = "en") -> list[str]:
    """The parameter table: every row in the widest form that lets all rows fit (a table
    shrinks before it wraps); the learned steps wrap under a row when they do not fit."""
    pad = max([8] + [len(param_label(c.name, lang)) for c in changes])     # the names in one column
    rows = [_param_variants(c, lang, pad) for c in changes]
    if not rows:
        return []
    n = len(rows[0][0])
    pick = next((i for i in range(n) if all(len(v[i] + x) <= style.width for v, x in rows)), None)
    if pick is None:
        pick = next((i for i in range(n) if all(len(v[i]) <= style.width for v, _ in rows)), n - 1)
    return fit([v[pick] + x for v, x in rows], style.width)


def param_line(change, style: Style, lang: str = "en") -> str:
    """One parameter row in the widest form that fits."""
    return param_rows([change], style, lang)[0]


def values_line(changes, lang: str = "en") -> str:
    """The values in use, one line: "place.x +0.363 m · speed 28.9 % · …" (in Spanish «velocidad» …)."""
    return "  " + " · ".join(f"{param_label(c.name, lang)} {world_text(c.spec, c.value, lang)}" for c in changes)


# ---------------------------------------------------------------- pictures
def _plot_change(change, style: Style, width: int, height: int, lang: str) -> list[str]:
    curves = [Curve(change.after.density, "after")]
    if change.before is not None and change.event not in ("sampled", "show"):
        curves.insert(0, Curve(change.before.density, "before"))
    spec = change.spec
    moved = change.event in ("position", "accuracy", "undo") and change.value_before is not None \
        and abs(change.value_before - change.value) > 1e-12
    return plot(curves, value=change.value, value_before=change.value_before if moved else None,
                width=width, height=height, ascii=style.ascii,
                left_label=world_text(spec, 0.0, lang), right_label=world_text(spec, 1.0, lang), lang=lang)


def plot_block(change, style: Style, width: int, height: int, lang: str) -> list[str]:
    """A titled plot `width` columns wide in all (axis labels included)."""
    data = max(PLOT_DATA_MIN, width - PLOT_MARGIN)
    title = param_label(change.name, lang)
    if change.before is not None and change.event not in ("sampled", "show"):
        b, a = (".", "*") if style.ascii else ("·", "●")
        title += f" ({event_word(change.event, lang)}): {label('before', lang)} {b}  {label('after', lang)} {a}"
    return [title] + _plot_change(change, style, data, height, lang)


def side_by_side(a: list[str], b: list[str], width_a: int, gap: int = GAP) -> list[str]:
    """Two blocks next to each other; `a` padded to `width_a` columns."""
    n = max(len(a), len(b))
    a, b = a + [""] * (n - len(a)), b + [""] * (n - len(b))
    return [(x.ljust(width_a) + " " * gap + y).rstrip() for x, y in zip(a, b)]


def _grid(blocks: list[list[str]], style: Style, block_width: int) -> list[str]:
    """Blocks two abreast when two fit the width, else one under the other."""
    out: list[str] = []
    two = 2 * block_width + GAP <= style.width
    step = 2 if two else 1
    for i in range(0, len(blocks), step):
        pair = blocks[i:i + step]
        out.extend(side_by_side(pair[0], pair[1], block_width) if len(pair) == 2 else pair[0])
    return out


def map_and_plot(scene, change, style: Style, lang: str, plot_height: int) -> list[str]:
    """The table map and one plot: side by side when both fit, else the map above the plot."""
    es = lang == "es"
    plot_min = PLOT_MARGIN + PLOT_DATA_MIN + 6
    if change is not None and style.width >= MAP_MIN + GAP + plot_min:
        map_w = min(MAP_MAX, max(MAP_MIN, (style.width - GAP) * 9 // 20))
        grid = draw_map(scene, map_w, ascii=style.ascii, es=es)
        chart = plot_block(change, style, style.width - map_w - GAP, plot_height, lang)
        body = side_by_side(grid, chart, map_w)
    else:
        map_w = min(MAP_ALONE, style.width)
        body = draw_map(scene, map_w, ascii=style.ascii, es=es)
        if change is not None:
            body += plot_block(change, style, style.width, plot_height, lang)
    return body + fit([legend(scene, ascii=style.ascii, es=es)], style.width)


def main_param(turn) -> str | None:
    """The parameter that matters after a command: where it goes along the table for a
    place task, the force for press, else the speed."""
    names = [c.name for c in turn.changes]
    task = (turn.task or {}).get("name")
    for name in (("force",) if task == "press" else ()) + ("place.x", "speed"):
        if name in names:
            return name
    return names[0] if names else None


# ---------------------------------------------------------------- steps
def step_lines(steps, style: Style, lang: str) -> list[str]:
    """The steps: one line when all succeeded (unless verbose), else one line each."""
    if not steps:
        return []
    if all(s.ok for s in steps) and not style.verbose:
        total = sum(s.sim_time for s in steps)
        ops = " · ".join(step_name(s.op, lang) for s in steps)
        key = "steps_folded" if len(steps) > 1 else "step_folded"
        return fit(["  " + say(key, lang, mark=style.ok, n=len(steps), t=total, ops=ops)],
                   style.width)
    def shown(op: str) -> str:       # verbose: the whole program line (in Spanish what it does)
        return (step_gloss(op, lang) or op) if style.verbose else step_name(op, lang)
    wide = max(len(shown(s.op)) for s in steps)
    out = []
    for s in steps:
        mark = style.ok if s.ok else style.bad
        op = shown(s.op)
        line = f"  {mark} {op:<{wide}} {number(s.sim_time, '6.2f', lang)} s"
        if style.verbose and getattr(s, "object_position", None) is not None \
                and s.op.upper().startswith(("OPEN", "MOVE")):
            line += f"  {label('object_at', lang)} (" + number_list(s.object_position, "+.3f", lang) + ")"
        if getattr(s, "force", None) is not None:
            line += f"  {label('force', lang)} {number(s.force, '.1f', lang)} N"
        if not s.ok and s.error:
            line += f": {step_error(s.error, lang)}"
        out.append(line)
    return fit(out, style.width)


def task_line(turn, lang: str, verbose: bool = False) -> str:
    """The task in hand, in words: "Task: put the hammer at the other end of the table" / «Tarea:
    colocar el martillo en el otro extremo de la mesa»; verbose adds its ids in English, as the Turn
    JSON and the program name them ("(store object=hammer place=table region=far_end)"); a Spanish
    screen shows no internal name (its verbose steps say what they do, too)."""
    task = turn.task
    args = task.get("args", {})
    line = f"{label('task', lang)}: {task_phrase(task['name'], args, lang)}"
    if verbose and lang != "es":
        line += "  (" + " ".join([task["name"]] + [f"{k}={v}" for k, v in args.items() if v]) + ")"
    return line


# ---------------------------------------------------------------- the turn
def next_hint(turn, lang: str) -> str | None:
    """What the operator can do next, when the turn's own message does not say it."""
    kind = getattr(turn.intent, "kind", None)
    if not turn.ok:
        return None
    if getattr(turn, "next", None):
        return turn.next
    if kind == "correction" and turn.changes:
        return say("next_correction", lang)
    if kind == "approval" and turn.changes:
        return say("next_done", lang)
    return None


def render_turn(turn, style: Style = Style(), scene=None) -> list[str]:
    """The lines a person sees for one turn — `scene` (a table_map.SceneView) adds the map —
    every control character in them made visible (messages and history quote outside text:
    fbcli/sanitise.py)."""
    return [visible(ln) for ln in _turn_lines(turn, style, scene)]


def _turn_lines(turn, style: Style, scene) -> list[str]:
    turn = replace(turn, message=visible(turn.message), lines=tuple(visible(x) for x in turn.lines),
                   table=tuple(tuple(visible(c) for c in row) for row in getattr(turn, "table", ())))
    lang = "es" if turn.lang == "es" else "en"
    width = style.width
    out: list[str] = []
    if getattr(turn, "asks", False):             # "Did you mean '…'? (yes / no)": a question, not an error
        return fit([f"? {turn.message}"], width)
    if not turn.ok:
        out += step_lines(turn.steps, style, lang)
        out += fit([f"{style.bad} {turn.message}"], width)
        if turn.suggestion and turn.suggestion not in turn.message:
            out += fit([f"  {label('did_you_mean', lang)} {quote(turn.suggestion, lang)}?"], width)
        return out
    changes = list(turn.changes)
    events = {c.event for c in changes}
    listing = bool(turn.lines) or events == {"show"} or bool(turn.listing) or turn.progress is not None
    if turn.program_text and turn.task:
        out.extend(fit([task_line(turn, lang, style.verbose)], width))
        if style.verbose:
            out.append(label("program", lang) + ":")
            out.extend(listing_lines(turn.program_text, lang, width, "  "))
    out += step_lines(turn.steps, style, lang)
    if listing or turn.table:
        out += fit([turn.message], width)
        if turn.listing:
            out += listing_lines(turn.listing, lang, width)
        if turn.progress is not None:           # show progress: the report laid out to this width
            out += fit(turn.progress.lines(width, style.ascii), width)
        table = turn.table if not style.ascii else \
            tuple(tuple(KEEP.join(to_ascii(p) for p in c.split(KEEP)) for c in r) for r in turn.table)
        out += table_lines(table, width)          # laid out as shown: "->" is two columns
        if events != {"show"}:                  # under `show parameters` its note follows the rows
            out += fit(turn.lines, width)
    out += _changes(turn, changes, style, scene, lang)
    if not (listing or turn.table):
        out += fit([turn.message], width)
        hint = next_hint(turn, lang)
        if hint:
            out += fit([hint], width)
    return out


KEEP = TABLE_KEEP    # a table cell's unbreakable space (fbcli/turn.py)
SAID_MIN = 16        # the last column (free text: what was said) narrows first, to this many columns


def listing_lines(text: str, lang: str, width: int, indent: str = "") -> list[str]:
    """A program listing in `width` columns (messages.program_lines: a Spanish gloss under its
    instruction when beside it does not fit); an instruction wider than the width alone wraps."""
    return fit([indent + ln for ln in program_lines(text, lang, width - len(indent))], width)


def table_lines(rows, width: int, indent: int = 2, gap: int = 2) -> list[str]:
    """A table (header row first) in `width` columns, no cell cut: the last column narrows first
    (to SAID_MIN), then the column with the most room above its longest word, and the cells of a
    narrowed column wrap inside it (between words; KEEP joins words that wrap as one); when even
    that does not fit, each row becomes one record (table_records)."""
    if not rows:
        return []
    n = len(rows[0])
    widths = [max(len(r[i]) for r in rows) for i in range(n)]
    floor = [max([len(w) for r in rows for w in r[i].split(" ")] + [1]) for i in range(n)]

    def total() -> int:
        return indent + sum(widths) + gap * (n - 1)
    while total() > width and widths[-1] > max(floor[-1], SAID_MIN):
        widths[-1] -= 1
    while total() > width:
        free = [i for i in range(n) if widths[i] > floor[i]]
        if not free:
            return table_records(rows, width, indent)
        others = [i for i in free if i < n - 1]          # the last column's SAID_MIN kept while others can give
        widths[max(others or free, key=lambda k: (widths[k] - floor[k], k))] -= 1
    for i in range(n - 1):                             # a wrapped column as wide as its lines; the room
        widths[i] = max(len(x) for r in rows for x in wrap_cell(r[i], widths[i]))     # left to the last
    widths[-1] = max(widths[-1], min(max(len(r[-1]) for r in rows), width - total() + widths[-1]))
    out = []
    for r in rows:
        cells = [wrap_cell(c, w) for c, w in zip(r, widths)]
        for k in range(max(len(c) for c in cells)):
            line = (" " * gap).join((c[k] if k < len(c) else "").ljust(w) for c, w in zip(cells, widths))
            out.append((" " * indent + line).rstrip())
    return out


def wrap_cell(text: str, width: int) -> list[str]:
    """A table cell as lines of at most `width` characters, broken between words (not at KEEP)."""
    lines = textwrap.wrap(text, width, break_long_words=True, break_on_hyphens=False) or [""]
    return [ln.replace(KEEP, " ") for ln in lines]


def table_records(rows, width: int, indent: int = 2) -> list[str]:
    """A table too wide for `width` even with its cells wrapped: one record a row (the header first),
    its non-empty cells joined by " · ", wrapped under itself."""
    return fit([" " * indent + " · ".join(c for c in r if c).replace(KEEP, " ") for r in rows], width)


def _changes(turn, changes, style: Style, scene, lang: str) -> list[str]:
    if not changes:
        return []
    width, out = style.width, []
    events = {c.event for c in changes}
    sampled = events == {"sampled"}
    if sampled and not style.verbose:
        out += fit([values_line(changes, lang)], width)
    else:
        out += param_rows(changes, style, lang)
    if events == {"show"}:                      # `show parameters`: what the rows' values are
        out += fit(list(turn.lines), width)
    if style.plots == "none":
        return out
    show_all = style.plots == "all" or events == {"show"}
    if show_all and len(changes) > 1:
        block_w = max(PLOT_MARGIN + PLOT_DATA_MIN, min(60, (width - GAP) // 2))
        blocks = [plot_block(c, style, block_w, 6, lang) for c in changes]
        out += _grid(blocks, style, block_w)
        if scene is not None:
            out += map_and_plot(scene, None, style, lang, 6)
        return out
    if sampled:
        name = main_param(turn)
        main = next((c for c in changes if c.name == name), None)
        if scene is not None and (turn.task or {}).get("args", {}).get("place"):
            out += map_and_plot(scene, main, style, lang, 6)
        elif main is not None:
            out += plot_block(main, style, min(width, 70), 6, lang)
        return out
    if len(changes) == 1:
        c = changes[0]
        if scene is not None and c.name.startswith("place.") and c.event in ("position", "undo", "reset"):
            out += map_and_plot(scene, c, style, lang, 8)
        else:
            out += plot_block(c, style, min(width, 70), 8, lang)
    return out


def with_width(style: Style, width: int) -> Style:
    return replace(style, width=width)
