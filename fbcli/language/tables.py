"""A cold build: Lark makes the LALR tables and per-state scanners; keep them as plain data.

The data (ints, strings and lists of them; nothing in it can run code):
  terminals      [(name, "str" | "re", pattern value)]
  ignore         [terminal names dropped by the lexer]
  start, end     the start state and the state where $END completes the parse
  symbols        [terminal and rule names], indexed by `action_symbol`
  action_start   array('i'): state s's actions are entries action_start[s]:action_start[s + 1]
  action_symbol  array('i'): per entry, the symbol (index into `symbols`)
  action_value   array('i'): per entry, n >= 0 shifts (or goes) to state n, n < 0 reduces rule ~n
  rules          [(origin, size, callback name, expand1, include)]
  branches       [pattern] every distinct (?P<TERMINAL>...) branch of the lexers' alternations
  branch_test    [test index or -1] per branch: what its first character may be (-1: anything)
  tests          [[pattern, flags, ascii]] a one-character pattern and the ASCII characters it matches
  state_scanner  [scanner index] per state
  scanners       [[alternations, {terminal: 'unless' alternations}]], each alternation a
                 [[branch index], flags] pair that the runtime compiles, per first character
                 and when a parse first needs it (dispatch.py)
"""
from __future__ import annotations

import functools
from array import array

from fbcli.language.dispatch import Pieces

ARRAY_TYPE = "i"          # the int arrays' typecode (cache.py stores them little-endian)


def keyword_checks(terminals: list, flags: int, re_) -> tuple[list, dict[str, list]]:
    """A lexer state's keywords inside its regexps, as Lark's contextual lexer treats them (its
    "unless" callbacks), from the terminals alone: (the terminals the state's alternation keeps,
    {regexp terminal: [compiled alternations of its keywords]}).

    A string terminal of the same priority that a regexp terminal matches whole (re_.match of the
    regexp gives exactly the string) is a keyword of it: a token the regexp matches is re-typed
    as the keyword when its text is one (the first alternation that matches it whole). A keyword
    whose flags are among the regexp's is dropped from the state's own alternation (the regexp
    finds it). The keywords' alternation is one `(?P<NAME>...)|...` pattern compiled with the
    lexer's flags, split in halves while the regexp module refuses that many groups.
    `terminals`: Lark TerminalDefs (name, priority, pattern with type, value, flags, to_regexp())."""
    kinds = {t.pattern.type for t in terminals}
    if not kinds <= {"str", "re"}:
        raise NotImplementedError(f"terminal pattern types {sorted(kinds)}")
    strings = [t for t in terminals if t.pattern.type == "str"]
    embedded: set[str] = set()
    checks: dict[str, list] = {}
    for rt in (t for t in terminals if t.pattern.type == "re"):
        regexp = rt.pattern.to_regexp()
        keywords = []
        for st in strings:
            m = re_.match(regexp, st.pattern.value, flags) if st.priority == rt.priority else None
            if m is not None and m.group(0) == st.pattern.value:
                keywords.append(st)
                if st.pattern.flags <= rt.pattern.flags:
                    embedded.add(st.name)
        if keywords:
            checks[rt.name] = _alternations(keywords, flags, re_)
    return [t for t in terminals if t.name not in embedded], checks


def _alternations(terminals: list, flags: int, re_) -> list:
    """`terminals` as compiled `(?P<NAME>pattern)|...` alternations: one, or fewer terminals each
    while the regexp module refuses that many groups (it raises AssertionError)."""
    size = len(terminals)
    while True:
        try:
            return [re_.compile("|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in terminals[i:i + size]),
                                flags) for i in range(0, len(terminals), size)]
        except AssertionError:
            if size == 1:
                raise
            size //= 2


def from_lark(text: str, *, strict: bool, use_regex: bool) -> dict:
    """Build `text` with Lark (LALR, contextual lexer) and return its tables as plain data."""
    # lazy: Lark's ~100 ms of imports only on a grammar-cache miss (docs/language.md)
    import lark
    from lark.parse_tree_builder import ChildFilterLALR_NoPlaceholders, ExpandSingleChild
    from lark.parsers.lalr_analysis import Shift

    lk = lark.Lark(text, parser="lalr", lexer="contextual", strict=strict, regex=use_regex,
                   maybe_placeholders=False)
    if lk.lexer_conf.callbacks or lk.options.postlex is not None:
        raise NotImplementedError("terminal callbacks and postlexers are not supported")
    table = lk.parser.parser.parser.parse_table
    (start,), (end,) = table.start_states.values(), table.end_states.values()

    rules, index = [], {}
    for rule, chain in lk._parse_tree_builder.rule_builders:
        expand1, include = False, None
        for w in chain:
            if w is ExpandSingleChild:
                expand1 = True
            elif isinstance(w, functools.partial) and w.func is ChildFilterLALR_NoPlaceholders:
                include = tuple((int(i), bool(inline)) for i, inline in w.args[0])
            else:
                raise NotImplementedError(f"tree builder step {w!r} of rule {rule}")
        name = rule.alias or rule.options.template_source or rule.origin.name
        index[rule] = len(rules)
        rules.append((str(rule.origin.name), len(rule.expansion), str(name), expand1, include))

    n = len(table.states)
    assert sorted(table.states) == list(range(n))
    symbols: list[str] = []
    symbol: dict[str, int] = {}
    starts, syms, values = array(ARRAY_TYPE, [0]), array(ARRAY_TYPE), array(ARRAY_TYPE)
    for s in range(n):
        for sym, (act, arg) in table.states[s].items():
            name = str(sym)
            if name not in symbol:
                symbol[name] = len(symbols)
                symbols.append(name)
            syms.append(symbol[name])
            values.append(arg if act is Shift else ~index[arg])
        starts.append(len(syms))

    lexer = lk.parser.lexer
    re_ = lk.lexer_conf.re_module
    pieces = Pieces([], [], [], re_.compile)
    flags_of = functools.lru_cache(None)(lambda g: int(re_.compile("", g).flags))   # as a compile sets them
    by_lexer: dict[int, int] = {}
    scanners, state_scanner = [], []
    for s in range(n):
        basic = lexer.lexers[s]
        if id(basic) not in by_lexer:
            by_lexer[id(basic)] = len(scanners)
            # what Lark's BasicLexer builds for the state, without compiling its whole alternation
            # (the runtime compiles only pieces of it; a third of the cold build): the 'unless'
            # keyword checks (keyword_checks, below), then one alternation of the terminals left,
            # in Lark's order
            if basic.use_bytes:
                raise NotImplementedError("bytes lexers are not supported")
            terminals, checks = keyword_checks(basic.terminals, basic.g_regex_flags, re_)
            unless = {name: [pieces.add(m) for m in alternations] for name, alternations in checks.items()}
            pattern = "|".join(f"(?P<{t.name}>{t.pattern.to_regexp()})" for t in terminals)
            scanners.append([[pieces.add_pattern(pattern, flags_of(basic.g_regex_flags))], unless])
        state_scanner.append(by_lexer[id(basic)])

    return {
        "terminals": [(t.name, t.pattern.type, t.pattern.value) for t in lk.terminals],
        "ignore": list(lk.lexer_conf.ignore),
        "start": start, "end": end, "symbols": symbols,
        "action_start": starts, "action_symbol": syms, "action_value": values, "rules": rules,
        "branches": pieces.branches, "branch_test": pieces.branch_test, "tests": pieces.tests,
        "state_scanner": state_scanner, "scanners": scanners,
    }
