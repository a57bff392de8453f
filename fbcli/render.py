"""Text rendering of a Turn: task, program, steps, parameters and plots (pure: returns lines)."""
from __future__ import annotations

import unicodedata
from dataclasses import dataclass

from fbcli.messages import world_text
from fbcli.plots import Curve, plot
from fbcli.sanitise import visible

EVENT_WORD = {"sampled": ("sampled", "muestreado"), "position": ("position feedback", "corrección de posición"),
              "accuracy": ("accuracy feedback", "corrección de magnitud"), "approval": ("approval", "aprobación"),
              "undo": ("undone", "deshecho"), "reset": ("reset", "reiniciado"), "convert": ("converted", "convertido"),
              "show": ("", "")}


@dataclass(frozen=True)
class Style:
    width: int = 80
    ascii: bool = False

    @property
    def ok(self) -> str:
        return "ok" if self.ascii else "✓"

    @property
    def bad(self) -> str:
        return "x" if self.ascii else "✗"

    @property
    def arrow(self) -> str:
        return "->" if self.ascii else "→"


ASCII_SUBSTITUTES = str.maketrans({"—": "-", "–": "-", "·": "|", "→": "->", "←": "<-", "…": "...", "«": '"',
                                   "»": '"', "¿": "", "¡": "", "‹": "<", "›": ">", "✓": "ok", "✗": "x",
                                   "σ": "sigma", "α": "alpha", "×": "x", "±": "+-"})


def can_encode(stream, text: str = "●✓▲─·áñ") -> bool:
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


def param_line(change, style: Style) -> str:
    m = change.after
    line = (f"{change.name:<8} = {change.value:.3f} ({world_text(change.spec, change.value)})  "
            f"{m.kind}  centre {m.center:.3f}  dispersion {m.dispersion:.3f}")
    if change.before is not None and change.event != "show":
        line += f"  (was centre {change.before.center:.3f}, dispersion {change.before.dispersion:.3f})"
    steps = getattr(m, "steps", None)
    if steps is not None and change.event == "show":       # this user's learned c_1..c_5 (eq. 5)
        line += "  steps " + "/".join(f"{c:.3g}" for c in steps)
    return line


def _plot_change(change, style: Style, width: int, height: int) -> list[str]:
    curves = [Curve(change.after.density, "after")]
    if change.before is not None and change.event not in ("sampled", "show"):
        curves.insert(0, Curve(change.before.density, "before"))
    spec = change.spec
    return plot(curves, value=change.value,
                value_before=change.value_before if change.event == "position" else None,
                width=width, height=height, ascii=style.ascii,
                left_label=world_text(spec, 0.0), right_label=world_text(spec, 1.0))


def _side_by_side(blocks: list[list[str]], width: int, gap: int = 2) -> list[str]:
    out = []
    for i in range(0, len(blocks), 2):
        pair = blocks[i:i + 2]
        if len(pair) == 1:
            out.extend(pair[0])
            continue
        a, b = pair
        n = max(len(a), len(b))
        a = a + [""] * (n - len(a))
        b = b + [""] * (n - len(b))
        out.extend((x.ljust(width) + " " * gap + y).rstrip() for x, y in zip(a, b))
    return out


def render_turn(turn, style: Style = Style()) -> list[str]:
    """The lines a person sees for one turn, every control character in them made visible
    (messages and history quote outside text: fbcli/sanitise.py)."""
    return [visible(ln) for ln in _turn_lines(turn, style)]


def _turn_lines(turn, style: Style) -> list[str]:
    es = turn.lang == "es"
    lines: list[str] = []
    if getattr(turn, "asks", False):             # "Did you mean '…'? (yes / no)": a question, not an error
        return [f"? {turn.message}"]
    if not turn.ok:
        lines.append(f"{style.bad} {turn.message}")
        if turn.suggestion and turn.suggestion not in turn.message:
            lines.append(("  ¿Quisiste decir: " if es else "  Did you mean: ") + turn.suggestion + "?")
        return lines
    if turn.program_text and turn.task:
        args = " ".join(f"{k}={v}" for k, v in turn.task["args"].items() if v)
        lines.append(("Tarea: " if es else "Task: ") + f"{turn.task['name']}  {args}".rstrip())
        lines.append("Programa:" if es else "Program:")
        lines.extend("  " + ln for ln in turn.program_text.splitlines())
    for s in turn.steps:
        mark = style.ok if s.ok else style.bad
        extra = ""
        if getattr(s, "object_position", None) is not None and s.op.upper().startswith(("OPEN", "MOVE")):
            extra = "  object at (" + ", ".join(f"{v:+.3f}" for v in s.object_position) + ")"
        if getattr(s, "force", None) is not None:
            extra += f"  force {s.force:.1f} N"
        lines.append(f"  {mark} {s.op:<44} {s.sim_time:6.2f} s{extra}")
    lines.append(turn.message)
    lines.extend("  " + ln for ln in turn.lines)
    changes = list(turn.changes)
    if not changes:
        return lines
    compact = len(changes) > 1
    sampled = changes if compact else []
    adapted = [] if compact else changes
    for c in changes:
        lines.append("  " + param_line(c, style))
    if sampled:
        w = max(20, (style.width - 2 - 18) // 2 - 2)
        blocks = []
        for c in sampled:
            head = c.name if c.before is None or c.event in ("sampled", "show") else \
                f"{c.name} ({EVENT_WORD[c.event][1 if es else 0]})"
            blocks.append([head] + _plot_change(c, style, w, 6))
        lines.extend(_side_by_side(blocks, w + 10))
    for c in adapted:
        w = min(60, style.width - 12)
        legend = (f"{c.name}: " + ("antes · después" if es else "before · after")) if not style.ascii else \
            (f"{c.name}: " + ("antes . despues *" if es else "before . after *"))
        lines.append(legend if c.before is not None else c.name)
        lines.extend(_plot_change(c, style, w, 12))
    return lines
