"""A cold build: Lark makes the LALR tables and per-state scanners; keep them as plain data.

The data (JSON-able, nothing in it can run code; the per-state texts are decoded lazily by the runtime):
  terminals      [(name, "str" | "re", pattern value)]
  ignore         [terminal names dropped by the lexer]
  start, end     the start state and the state where $END completes the parse
  states         [JSON text of {symbol: action}] per state (see lalr.py for actions)
  rules          [(origin, size, callback name, expand1, include)]
  state_scanner  [scanner index] per state
  scanners       [JSON text of [alternations, {terminal: 'unless' alternations}]], each alternation
                 a [pattern, flags] pair that grammar.py compiles when a parse first needs it
"""
from __future__ import annotations

import functools
import json


def _json(obj) -> str:
    return json.dumps(obj, separators=(",", ":"), ensure_ascii=False)


def _specs(compiled: list) -> list[list]:
    """Compiled alternations as [pattern, flags] pairs (what re/regex.compile rebuilds them from)."""
    return [[m.pattern, int(m.flags)] for m in compiled]


def from_lark(text: str, *, strict: bool, use_regex: bool) -> dict:
    """Build `text` with Lark (LALR, contextual lexer) and return its tables as plain data."""
    # lazy: Lark's ~100 ms of imports only on a grammar-cache miss (docs/language.md)
    import lark
    from lark.lexer import UnlessCallback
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
    states = [_json({str(sym): (arg if act is Shift else ~index[arg]) for sym, (act, arg) in table.states[s].items()})
              for s in range(n)]

    lexer = lk.parser.lexer
    by_lexer: dict[int, int] = {}
    scanners, state_scanner = [], []
    for s in range(n):
        basic = lexer.lexers[s]
        if id(basic) not in by_lexer:
            by_lexer[id(basic)] = len(scanners)
            scanner = basic.scanner                      # builds it: Lark's order and 'unless' checks
            unless = {}
            for name, cb in basic.callback.items():
                if not isinstance(cb, UnlessCallback):
                    raise NotImplementedError(f"lexer callback {cb!r} for {name}")
                unless[name] = _specs(cb.scanner._mres)
            scanners.append(_json([_specs(scanner._mres), unless]))
        state_scanner.append(by_lexer[id(basic)])

    return {
        "terminals": [(t.name, t.pattern.type, t.pattern.value) for t in lk.terminals],
        "ignore": list(lk.lexer_conf.ignore),
        "start": start, "end": end, "states": states, "rules": rules,
        "state_scanner": state_scanner, "scanners": scanners,
    }
