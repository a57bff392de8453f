"""The paraphrase and out-of-domain tables (tests/data/): read them, expand meaning codes, score a parser.

Paraphrase tables (`paraphrases*.tsv`: lang, utterance, meaning code or JSON, part):
- paraphrases.tsv (session 3): "tune" rows and a seeded 30 % "held" split;
- paraphrases_more.tsv (session 4): more "tune" rows, by the engineer tuning the grammar;
- writers' sets, by people who never saw the grammar, part "writer" (tuned on):
  paraphrases_fresh.tsv (session 4's writer; scored once held out, tuned on from session 5),
  paraphrases_w1.tsv, paraphrases_w2.tsv (session 5), paraphrases_w3.tsv, paraphrases_w4.tsv (held out and
  scored once in session 5, then tuned on), paraphrases_w5.tsv, paraphrases_w6.tsv (held out and scored
  once in session 5, tuned on in session 6), paraphrases_w7.tsv … paraphrases_w11.tsv (held out and
  scored once in session 6 as paraphrases_fresh_w7.tsv …, tuned on from session 7), paraphrases_w12.tsv …
  paraphrases_w16.tsv (held out and scored once in session 7 as paraphrases_fresh_w12.tsv …, tuned on from
  session 8), paraphrases_w17.tsv … paraphrases_w21.tsv (held out and scored once in session 8 as
  paraphrases_fresh_w17.tsv …, tuned on from session 9);
- held-out writers' sets: any `paraphrases_fresh_*.tsv`; its rows of part "fresh" (or with no part
  column: a writer's three columns dropped in as written) are held out, never tuned on, reported
  per file.
Out-of-domain lists (`out_of_domain*.tsv`: lang, utterance, part): out_of_domain.tsv ("tune" /
"held"), writers' lists out_of_domain_fresh.tsv, out_of_domain_w1.tsv … _w21.tsv
("writer"), and any `out_of_domain_fresh_*.tsv`: every row held out ("fresh"; the part column may
be left out). The fallback must map none of any list.
"""
from __future__ import annotations

import json
import re
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"
TABLE = DATA / "paraphrases.tsv"
PARTS = ("tune", "held", "writer", "fresh")
HELD_GLOB = "paraphrases_fresh_*.tsv"
HELD_OOD_GLOB = "out_of_domain_fresh_*.tsv"

# Out-of-domain sentences the grammar maps, kept visible as strict expected failures. "chuck the
# hammer in the bin" (w4, found when its set was scored held out in session 5): w4 means a rubbish
# bin, but the tuning row "chuck the block in the bin" and utterances.tsv's "leave the pliers in
# the bin" read it as the box: two writers' conventions that no grammar can both follow.
HELD_OOD_MISSES = {
    "chuck the hammer in the bin": "w4 means a rubbish bin; paraphrases.tsv and utterances.tsv read 'bin' as the box",
    # session 6's held-out writers, scored once at c2d772b (tuned on from session 7): proposed (asked about,
    # never acted on)
    "put the pliers for the shelf": "w7: the unknown 'pliers' is left out as a stray and the rest proposed",
    "stack the hammer on the crate": "w7: 'stack' / 'crate' read through as a store on a place",
    "tráeme un cafecito, porfa": "w9: «tráeme» read as a give with the unknown object left out",
    # session 9's held-out writers, scored once at a8dd181 (the first two mapped at the start, 49f1e3c, too)
    "Throw the cube in the bin": "w25 means a rubbish bin; paraphrases.tsv and utterances.tsv read 'bin' as the box",
}
_AXES = {"x": "position", "y": "position", "z": "position", "speed": "accuracy", "force": "accuracy"}
_CORRECTION = re.compile(r"^(x|y|z|speed|force)([+-])([1-5])(?: (\d+(?:\.\d+)?)(mm|cm|m|%))?$")


@dataclass(frozen=True)
class Row:
    lang: str
    text: str
    code: str
    part: str            # one of PARTS
    source: str = ""     # the file's name

    @property
    def expected(self) -> dict:
        return expand(self.code, self.lang)


def expand(code: str, lang: str) -> dict:
    """The Intent JSON a meaning code stands for: every key; a code that is a JSON object (the
    writers' tables) is the subset of keys to compare."""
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


def _lines(path: Path):
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if line.strip() and not line.startswith("#"):
            yield n, line.rstrip("\r").split("\t")


def is_held(path: Path) -> bool:
    return path.match(HELD_GLOB) or path.match(HELD_OOD_GLOB)


def _name_order(name: str) -> list:
    """A file name's sort key with its numbers compared as numbers (w2 before w10)."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", name)]


def tables(data: Path = DATA) -> list[Path]:
    """Every paraphrase table in `data`: session 3's first, then the others by name (w2 before w10)."""
    found = data.glob("paraphrases*.tsv")
    return sorted(found, key=lambda p: (p.name != TABLE.name, _name_order(p.name)))


def held_tables(data: Path = DATA) -> list[Path]:
    """The held-out writers' tables (paraphrases_fresh_*.tsv) present in `data`."""
    return sorted(data.glob(HELD_GLOB))


def read(path: Path) -> list[Row]:
    """The rows of one table; a held table may leave out the part column (its rows are "fresh")."""
    out = []
    for n, cols in _lines(path):
        if len(cols) == 3 and is_held(path):
            cols = cols + ["fresh"]
        if len(cols) != 4:
            raise ValueError(f"{path.name}:{n}: {len(cols)} tab-separated columns, not 4 (lang, utterance, code, part)")
        lang, text, code, p = (c.strip() for c in cols)
        if p not in PARTS or lang not in ("en", "es"):
            raise ValueError(f"{path.name}:{n}: part {p!r} is none of {PARTS}, or lang {lang!r} not en/es")
        out.append(Row(lang, text, code, p, path.name))
    return out


def rows(part: str | None = None, table: Path | None = None, data: Path = DATA) -> list[Row]:
    """The rows of `part` (one of PARTS, None: all) in `table` (None: every table in `data`)."""
    out = []
    for path in (table,) if table is not None else tables(data):
        if path.exists():
            out += [r for r in read(path) if part is None or r.part == part]
    return out


def by_source(part: str, data: Path = DATA) -> dict[str, list[Row]]:
    """The rows of `part` per file, files in name order (the writers' sets, each on its own)."""
    out: dict[str, list[Row]] = {}
    for r in rows(part, data=data):
        out.setdefault(r.source, []).append(r)
    return out


def held_clean() -> list[Row]:
    """The held rows whose text is not also a row tuned on (session 4's own tuning rows, written
    without reading the held ones, repeat some of them; a writer's row may too)."""
    tuned = {r.text.lower() for r in rows("tune") + rows("writer")}
    return [r for r in rows("held") if r.text.lower() not in tuned]


@dataclass(frozen=True)
class OodRow:
    lang: str
    text: str
    part: str
    source: str


def ood_lists(data: Path = DATA) -> list[Path]:
    return sorted(data.glob("out_of_domain*.tsv"), key=lambda p: _name_order(p.name))


def ood(part: str | None = None, source: str | None = None, data: Path = DATA) -> list[OodRow]:
    """Out-of-domain utterances of `part` (None: all) in the list named `source` (None: every list);
    every row of a held list (out_of_domain_fresh_*.tsv) is "fresh", with or without a part column."""
    out = []
    for path in ood_lists(data):
        if source is not None and path.name != source:
            continue
        for n, cols in _lines(path):
            if len(cols) not in (2, 3) or (len(cols) == 2 and not is_held(path)):
                raise ValueError(f"{path.name}:{n}: {len(cols)} tab-separated columns, not 3 (lang, utterance, part)")
            lang, text = cols[0].strip(), cols[1].strip()
            p = "fresh" if is_held(path) else cols[2].strip()
            if p not in PARTS or lang not in ("en", "es"):
                raise ValueError(f"{path.name}:{n}: part {p!r} is none of {PARTS}, or lang {lang!r} not en/es")
            if part is None or p == part:
                out.append(OodRow(lang, text, p, path.name))
    return out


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
