"""Turn the grammar's rules into intents: one Transformer method per rule or alias of the grammar.

The LALR parser (lalr.py) runs it inline (no tree is built). Children are Tokens (ignored) and
the small values below; each method picks what it needs by type.
"""
from __future__ import annotations

from dataclasses import dataclass

from fbcli.language import numbers
from fbcli.language.intent import Amount, Approval, Command, Correction, Destination, Meta
from fbcli.language.lexer import Token

NUMBER_WORDS = {
    "EN_ONE": 1, "EN_TWO": 2, "EN_THREE": 3, "EN_FOUR": 4, "EN_FIVE": 5, "EN_SIX": 6, "EN_SEVEN": 7,
    "EN_EIGHT": 8, "EN_NINE": 9, "EN_TEN": 10, "EN_ELEVEN": 11, "EN_TWELVE": 12, "EN_THIRTEEN": 13,
    "EN_FOURTEEN": 14, "EN_FIFTEEN": 15, "EN_SIXTEEN": 16, "EN_SEVENTEEN": 17, "EN_EIGHTEEN": 18,
    "EN_NINETEEN": 19, "EN_TWENTY": 20,
    "ES_UNO": 1, "ES_UN": 1, "A": 1, "ES_DOS": 2, "ES_TRES": 3, "ES_CUATRO": 4, "ES_CINCO": 5,
    "ES_SEIS": 6, "ES_SIETE": 7, "ES_OCHO": 8, "ES_NUEVE": 9, "ES_DIEZ": 10, "ONCE": 11,
    "ES_DOCE": 12, "ES_TRECE": 13, "ES_CATORCE": 14, "ES_QUINCE": 15, "ES_DIECISEIS": 16,
    "ES_DIECISIETE": 17, "ES_DIECIOCHO": 18, "ES_DIECINUEVE": 19, "ES_VEINTE": 20,
    "ES_MEDIO": 0.5,
}
NO_HEDGE = 3   # docs/architecture.md: level 3 = no hedge (also used when an amount is given)
NOT_SO = 2     # "not so X" / "no tan X": the opposite of X at level 2
SQUEEZE = frozenset({"EN_SQUEEZE", "EN_GRIP", "ES_APRIETA", "ES_APRIETALO", "ES_APRIETALE"})   # + "more" alone: more force
LIFT = frozenset({"EN_LIFT"})                                   # "lift it a little": a little higher
NEAR = frozenset({"ES_ARRIMALO"})     # «arrímalo (un poco / más)»: arrimar is acercar, closer to the operator


@dataclass(frozen=True)
class Dir:
    """A direction word's meaning: feedback kind, axis and sign (docs/architecture.md, Axes)."""
    feedback: str
    axis: str
    sign: int

    def opposite(self) -> "Dir":
        return Dir(self.feedback, self.axis, -self.sign)


@dataclass(frozen=True)
class SmallDir(Dir):
    """A direction said as a diminutive ("más abajito"): level 2 when no hedge says otherwise."""


@dataclass(frozen=True)
class Level:
    n: int


class _Place(str):
    pass


class _Region(str):
    pass


class _ShowWhat(str):
    pass


class _Model(str):
    pass


class _ObjectId(str):
    pass


_AND_A_HALF = frozenset({"ES_MEDIO", "EN_HALF"})   # after the unit: "… and a half", «… y medio»
_IT = object()   # "it", "lo": the object the session is working with
_EVERY = frozenset({"EN_ALL", "EN_EVERYTHING", "EN_TASKS", "ES_TODO", "ES_TODAS", "ES_TAREAS"})   # reset all


def _first(children, kind):
    for c in children:
        if isinstance(c, kind):
            return c
    return None


def _const(value):
    return lambda self, _children: value


class IntentBuilder:
    """Rule callbacks -> intents (Command, Correction, Approval, Meta) with lang 'en'; the parser sets lang."""

    # -- hedges and directions
    level1 = _const(Level(1))
    level2 = _const(Level(2))
    level4 = _const(Level(4))
    level5 = _const(Level(5))
    left = _const(Dir("position", "x", -1))
    right = _const(Dir("position", "x", 1))
    closer = _const(Dir("position", "y", -1))
    farther = _const(Dir("position", "y", 1))
    lower = _const(Dir("position", "z", -1))
    higher = _const(Dir("position", "z", 1))
    lower_small = _const(SmallDir("position", "z", -1))
    higher_small = _const(SmallDir("position", "z", 1))
    slower = _const(Dir("accuracy", "speed", -1))
    faster = _const(Dir("accuracy", "speed", 1))
    gentler = _const(Dir("accuracy", "force", -1))
    harder = _const(Dir("accuracy", "force", 1))

    def much_noun(self, children):
        return _first(children, Dir)

    # -- quantities
    def number(self, children):
        tokens = [c for c in children if isinstance(c, Token)]
        if len(tokens) == 2:                      # "half a"
            return 0.5
        tok = tokens[0]
        if tok.type == "NUMBER":
            return numbers.provisional(tok.value)        # read in its language: Parser._figured
        return float(NUMBER_WORDS[tok.type])

    couple = _const(2.0)       # "a couple of centimetres"
    mm = _const("mm")
    cm = _const("cm")
    m = _const("m")
    pct_unit = _const("%")

    def len_amount(self, children):
        value, unit = [c for c in children if not isinstance(c, Token)]     # "about", "otros": no value
        if any(isinstance(c, Token) and c.type in _AND_A_HALF for c in children):
            value += 0.5                                                    # «un centímetro y medio»
        return Amount(value, unit)

    def pct_amount(self, children):
        value, unit = [c for c in children if not isinstance(c, Token)]
        return Amount(value, unit)

    # -- corrections
    def graded(self, children):
        d = _first(children, Dir)
        amount = _first(children, Amount)
        level = _first(children, Level)
        n = level.n if level else (NOT_SO if isinstance(d, SmallDir) and amount is None else NO_HEDGE)
        return Correction(d.feedback, d.axis, d.sign, n, amount)

    def graded_less(self, children):
        c = self.graded(children)
        return Correction(c.feedback, c.axis, -c.direction, c.level, c.amount)

    def negated(self, children):
        """"not so X", "less X", «no tan X»: the opposite of X at level 2."""
        d = _first(children, Dir).opposite()
        return Correction(d.feedback, d.axis, d.sign, NOT_SO)

    def complaint(self, children):
        """"too far left", «demasiado alto», «te has pasado a la derecha»: the opposite of X, at the
        level of the hedge before "too" ("a bit too" 2, "way too" 4), else level 3 (no hedge)."""
        d = _first(children, Dir).opposite()
        level = _first(children, Level)
        return Correction(d.feedback, d.axis, d.sign, level.n if level else NO_HEDGE)

    def correction(self, children):
        c = _first(children, Correction)
        if c.elliptical and c.amount is None and any(isinstance(t, Token) and t.type in SQUEEZE for t in children):
            return Correction("accuracy", "force", 1, c.level)     # "aprieta más": squeeze harder
        if c.elliptical and any(isinstance(t, Token) and t.type in LIFT for t in children):
            return Correction("position", "z", 1, c.level, c.amount)   # "lift it a bit": higher
        if c.elliptical and not c.reverse and any(isinstance(t, Token) and t.type in NEAR for t in children):
            return Correction("position", "y", -1, c.level, c.amount)  # «arrímalo un poco»: closer
        return c

    def nudged(self, children):
        """A verb of a small move ("nudge it left"): level 2 unless a hedge or an amount is given."""
        c = _first(children, Correction)
        small = c.level == NO_HEDGE and c.amount is None and not c.elliptical
        return Correction(c.feedback, c.axis, c.direction, NOT_SO if small else c.level, c.amount,
                          elliptical=c.elliptical)

    def lifted(self, children):
        """"levántalo un poco": higher (alone, "levántalo" picks the object up)."""
        level = _first(children, Level)
        return Correction("position", "z", 1, level.n if level else NO_HEDGE, _first(children, Amount))

    def squeezed_less(self, children):
        """"aprieta menos", "squeeze it a bit less": less force, at the hedge's level, else 3 (like
        "less force" / «con menos fuerza»)."""
        level = _first(children, Level)
        return Correction("accuracy", "force", -1, level.n if level else NO_HEDGE)

    nearly = _const(Correction(None, None, None, 1, None, elliptical=True))   # "almost there": a tiny bit more
    firm_grip = _const(Correction("accuracy", "force", 1, NO_HEDGE))    # "sujétalo bien"
    too_hard = _const(Correction("accuracy", "force", -1, NO_HEDGE))    # "estás apretando demasiado"
    not_so_hard = _const(Correction("accuracy", "force", -1, NOT_SO))   # "no aprietes tanto"
    go_easy = _const(Correction("accuracy", "force", -1, NOT_SO))       # "go easy on it"
    calm = _const(Correction("accuracy", "speed", -1, NOT_SO))          # "ve con calma", "ease off"

    reversed = _const(Correction(None, None, None, None, None, elliptical=True, reverse=True))  # "the other way"
    # "you overshot (it)", «te pasaste»: back the other way, like a complaint (level 3); "not so much",
    # «no tanto»: back a little, like "not so X" (level 2)
    def overshot_back(self, children):
        level = _first(children, Level)
        return Correction(None, None, None, level.n if level else NO_HEDGE, None, elliptical=True, reverse=True)

    not_so_much = _const(Correction(None, None, None, NOT_SO, None, elliptical=True, reverse=True))

    def elliptical(self, children):
        level = _first(children, Level)
        return Correction(None, None, None, level.n if level else NO_HEDGE, _first(children, Amount),
                          elliptical=True)

    # -- commands
    screwdriver = _const(_ObjectId("screwdriver"))
    wrench = _const(_ObjectId("wrench"))
    hammer = _const(_ObjectId("hammer"))
    pliers = _const(_ObjectId("pliers"))
    cube = _const(_ObjectId("cube"))
    button = _const(_ObjectId("button"))
    it = _const(_IT)

    def noun_np(self, children):
        return _first(children, _ObjectId)

    def object_np(self, children):
        return _first(children, _ObjectId)

    shelf = _const(_Place("shelf"))
    table = _const(_Place("table"))
    box = _const(_Place("box"))
    region_left = _const(_Region("left"))
    region_right = _const(_Region("right"))
    region_middle = _const(_Region("middle"))
    region_far_end = _const(_Region("far_end"))
    region_near_end = _const(_Region("near_end"))

    def place_np(self, children):
        return _first(children, _Place)

    def dest_place(self, children):
        return Destination(str(_first(children, _Place)), None)

    def dest_region(self, children):
        place = _first(children, _Place)
        return Destination(str(place) if place else "table", str(_first(children, _Region)))

    dest_here = _const(Destination("table", "near_end"))

    @staticmethod
    def _command(task, children, default_object=None):
        obj = _first(children, _ObjectId)
        return Command(task, str(obj) if obj else default_object, _first(children, Destination))

    def store(self, children):
        return self._command("store", children)

    def pick(self, children):
        return self._command("pick", children)

    def give(self, children):
        return self._command("give", children)

    def press(self, children):
        return self._command("press", children, default_object="button")

    home = _const(Command("home", None, None))

    # -- approval and meta
    approval = _const(Approval())
    help = _const(Meta("help"))
    undo = _const(Meta("undo"))
    def reset(self, children):
        """"reset" (the task in hand), or "reset all" / «reinicia todo» (every task: arg "all")."""
        every = any(isinstance(c, Token) and c.type in _EVERY for c in children)
        return Meta("reset", "all" if every else None)
    repeat = _const(Meta("repeat"))
    stop = _const(Meta("stop"))
    quit = _const(Meta("quit"))
    parameters = _const(_ShowWhat("parameters"))
    program = _const(_ShowWhat("program"))
    history = _const(_ShowWhat("history"))
    progress = _const(_ShowWhat("progress"))
    fuzzy = _const(_Model("fuzzy"))
    beta = _const(_Model("beta"))

    def show(self, children):
        what = _first(children, _ShowWhat)
        return Meta("show", str(what) if what else None)

    def use_model(self, children):
        return Meta("use_model", str(_first(children, _Model)))

    def set_user(self, children):
        words = [str(c) for c in children if isinstance(c, Token) and c.type == "NAME"]
        return Meta("set_user", " ".join(words))

    def start(self, children):
        return next(c for c in children if isinstance(c, (Command, Correction, Approval, Meta)))
