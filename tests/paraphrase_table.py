"""tests/data/paraphrases.tsv: read it, expand its meaning codes, score a parser on it."""
from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

TABLE = Path(__file__).resolve().parent / "data" / "paraphrases.tsv"
_AXES = {"x": "position", "y": "position", "z": "position", "speed": "accuracy", "force": "accuracy"}
_CORRECTION = re.compile(r"^(x|y|z|speed|force)([+-])([1-5])(?: (\d+(?:\.\d+)?)(mm|cm|m|%))?$")


@dataclass(frozen=True)
class Row:
    lang: str
    text: str
    code: str
    part: str            # "tune" | "held"

    @property
    def expected(self) -> dict:
        return expand(self.code, self.lang)


def expand(code: str, lang: str) -> dict:
    """The Intent JSON (every key) a meaning code stands for."""
    m = _CORRECTION.match(code)
    if m:
        axis, sign, level, value, unit = m.groups()
        amount = None if value is None else {"value": int(float(value)) if float(value).is_integer()
                                             else float(value), "unit": unit}
        return {"kind": "correction", "feedback": _AXES[axis], "axis": axis,
                "direction": 1 if sign == "+" else -1, "level": int(level), "amount": amount,
                "elliptical": False, "lang": lang}
    if code.startswith("more"):
        return {"kind": "correction", "feedback": None, "axis": None, "direction": None,
                "level": int(code[4:]), "amount": None, "elliptical": True, "lang": lang}
    if code == "ok":
        return {"kind": "approval", "lang": lang}
    if code.startswith("meta:"):
        action, _, arg = code[5:].partition(" ")
        return {"kind": "meta", "action": action, "arg": arg or None, "lang": lang}
    task, *rest = code.split()
    obj = rest[0] if rest else None
    dest = None
    if task == "store":
        dest = {"place": rest[1], "region": rest[2] if len(rest) > 2 else None}
    return {"kind": "command", "task": task, "object": None if obj in (None, "-") else obj,
            "destination": dest, "lang": lang}


def rows(part: str | None = None) -> list[Row]:
    out = []
    for line in TABLE.read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        lang, text, code, p = line.split("\t")
        if part is None or p == part:
            out.append(Row(lang, text, code, p))
    return out


def judge(parser, text: str, expected: dict) -> str:
    """exact | exact_wrong | proposed | proposed_wrong | refused: what `parser` makes of `text`."""
    from fbcli.language import ParseError
    try:
        got = parser.parse(text).to_json()
    except ParseError as e:
        if e.candidate is None:
            return "refused"
        return "proposed" if e.candidate.intent.to_json() == expected else "proposed_wrong"
    return "exact" if got == expected else "exact_wrong"


def outcome(parser, row: Row) -> str:
    return judge(parser, row.text, row.expected)


def score(parser, table: list[Row]) -> dict:
    """Counts per outcome and the issue's three rates (exact, exact or right at the first ask, wrong exact)."""
    c = Counter(outcome(parser, r) for r in table)
    n = len(table)
    return {"n": n, **{k: c.get(k, 0) for k in ("exact", "exact_wrong", "proposed", "proposed_wrong", "refused")},
            "exact_rate": c["exact"] / n, "exact_or_confirmed_rate": (c["exact"] + c["proposed"]) / n,
            "wrong_exact_rate": c["exact_wrong"] / n}
