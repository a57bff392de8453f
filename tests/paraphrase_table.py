"""The paraphrase tables (tests/data/paraphrases*.tsv): read them, expand meaning codes, score a parser.

paraphrases.tsv (session 3): "tune" rows and a seeded 30 % "held" split; paraphrases_more.tsv
(session 4): more "tune" rows; paraphrases_fresh.tsv: "fresh" rows by a writer who had not seen
the grammar, added after tuning and never tuned on.
"""
from __future__ import annotations

import json
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"
TABLE = DATA / "paraphrases.tsv"
TABLES = (TABLE, DATA / "paraphrases_more.tsv", DATA / "paraphrases_fresh.tsv")
PARTS = ("tune", "held", "fresh")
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
    """The Intent JSON a meaning code stands for: every key; a code that is a JSON object (the
    fresh table's) is the subset of keys to compare."""
    if code.startswith("{"):
        return json.loads(code)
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


def rows(part: str | None = None, table: Path | None = None) -> list[Row]:
    """The rows of `part` ("tune" | "held" | "fresh", None: all) in `table` (None: every table)."""
    out = []
    for path in (table,) if table is not None else TABLES:
        if not path.exists():
            continue
        for line in path.read_text(encoding="utf-8").splitlines():
            if not line.strip() or line.startswith("#"):
                continue
            lang, text, code, p = line.split("\t")
            if p not in PARTS:
                raise ValueError(f"{path.name}: part {p!r} is none of {PARTS}")
            if part is None or p == part:
                out.append(Row(lang, text, code, p))
    return out


def held_clean() -> list[Row]:
    """The held rows whose text is not also a tuning row (session 4's own tuning rows, written
    without reading the held ones, repeat some of them: those were tuned on)."""
    tuned = {r.text.lower() for r in rows("tune")}
    return [r for r in rows("held") if r.text.lower() not in tuned]


def matches(got: dict, expected: dict) -> bool:
    """Whether the Intent JSON `got` has every key of `expected` with its value (a full code gives
    every key, so this is equality)."""
    return all(k in got and got[k] == v for k, v in expected.items())


def judge(parser, text: str, expected: dict) -> str:
    """exact | exact_wrong | proposed | proposed_wrong | refused: what `parser` makes of `text`."""
    from fbcli.language import ParseError
    try:
        got = parser.parse(text).to_json()
    except ParseError as e:
        if e.candidate is None:
            return "refused"
        return "proposed" if expected and matches(e.candidate.intent.to_json(), expected) else "proposed_wrong"
    return "exact" if expected and matches(got, expected) else "exact_wrong"


def outcome(parser, row: Row) -> str:
    return judge(parser, row.text, row.expected)


def score(parser, table: list[Row]) -> dict:
    """Counts per outcome and the issue's three rates (exact, exact or right at the first ask, wrong exact)."""
    c = Counter(outcome(parser, r) for r in table)
    n = len(table)
    return {"n": n, **{k: c.get(k, 0) for k in ("exact", "exact_wrong", "proposed", "proposed_wrong", "refused")},
            "exact_rate": c["exact"] / n, "exact_or_confirmed_rate": (c["exact"] + c["proposed"]) / n,
            "wrong_exact_rate": c["exact_wrong"] / n}
