"""The LALR(1) driver over plain tables: shift/reduce, rule callbacks run inline, what may come next.

A state's actions are {symbol: n}: n >= 0 shifts (or goes) to state n, n < 0 reduces rule ~n.
Rules are (origin, size, callback name, expand1, include) as Lark's tree builder made them.
"""
from __future__ import annotations

from typing import Any, Iterator

from fbcli.language.lexer import ContextualLexer, Token, UnexpectedToken


class Tree:
    """A rule's result when the transformer has no method for it (children kept as they are)."""

    __slots__ = ("data", "children")

    def __init__(self, data: str, children: list):
        self.data = data
        self.children = children

    def __eq__(self, other) -> bool:
        return isinstance(other, Tree) and (self.data, self.children) == (other.data, other.children)

    def __repr__(self) -> str:
        return f"Tree({self.data!r}, {self.children!r})"


class _States(dict):
    """State -> actions ({symbol: n}), each state's made from the int arrays the first time it is visited."""

    def __init__(self, symbols: list[str], starts, syms, values, n_rules: int):
        super().__init__()
        self._n_rules = n_rules
        self._symbols = symbols
        self._starts = starts
        self._syms = syms
        self._values = values

    def __missing__(self, state: int) -> dict[str, int]:
        n = len(self._starts) - 1
        if not 0 <= state < n:
            raise KeyError(state)
        i, j = self._starts[state], self._starts[state + 1]
        syms, values, names = self._syms[i:j], self._values[i:j], self._symbols
        if syms and not (0 <= min(syms) and max(syms) < len(names) and -self._n_rules <= min(values)
                         and max(values) < n):
            actions = {}          # out of range (only a forged file gets here): a state with no way on
        else:
            actions = {names[s]: v for s, v in zip(syms, values)}
        self[state] = actions
        return actions


def _callback(transformer, name: str, expand1: bool, include):
    """Lark's callback for one rule: drop/inline children (`include`), lift a single child, call."""
    try:
        f = getattr(transformer, name)
    except AttributeError:
        def f(children, _name=name):
            return Tree(_name, children)
    if expand1:
        def f(children, _f=f):
            return children[0] if len(children) == 1 else _f(children)
    if include is not None:
        def f(children, _f=f, _include=include):
            filtered = []
            for i, inline in _include:
                if inline:
                    if filtered:
                        filtered += children[i].children
                    else:
                        filtered = children[i].children
                else:
                    filtered.append(children[i])
            return _f(filtered)
    return f


class LalrParser:
    """The tables plus one transformer whose methods are the rules' callbacks (made on first use)."""

    def __init__(self, actions: tuple, rules: list[tuple], start: int, end: int, transformer: Any):
        """`actions`: (symbols, action_start, action_symbol, action_value) as tables.py made them."""
        self.states = _States(*actions, len(rules))
        self.rules = rules
        self.start = start
        self.end = end
        self._transformer = transformer
        self._callbacks: list = [None] * len(rules)
        self._reductions = [(r[0], r[1]) for r in rules]      # (origin, size) per rule, for feed

    def callback(self, i: int):
        f = self._callbacks[i]
        if f is None:
            _origin, _size, name, expand1, include = self.rules[i]
            f = self._callbacks[i] = _callback(self._transformer, name, expand1, include)
        return f

    def feed(self, stack: list[int], values: list, token: Token) -> Any:
        """Shift `token` after the reductions it calls for; at $END, the start rule's value."""
        states, reductions, callbacks, t = self.states, self._reductions, self._callbacks, token.type
        while True:
            actions = states[stack[-1]]
            a = actions.get(t)
            if a is None:
                raise UnexpectedToken(token, {s for s in actions if s.isupper()})
            if a >= 0:
                stack.append(a)
                values.append(token)
                return None
            r = ~a
            origin, size = reductions[r]
            if size:
                children = values[-size:]
                del stack[-size:]
                del values[-size:]
            else:
                children = []
            value = (callbacks[r] or self.callback(r))(children)
            stack.append(states[stack[-1]][origin])
            values.append(value)
            if t == "$END" and stack[-1] == self.end:
                return value

    def step(self, stack: tuple, terminal: str) -> tuple | None:
        """The state stack after `terminal` is shifted (reductions first), else None; no callbacks run.

        For $END: the stack once the start rule is reduced, or None if the input may not stop here.
        """
        states, rules = self.states, self.rules
        st = list(stack)
        while True:
            a = states[st[-1]].get(terminal)
            if a is None:
                return None
            if a >= 0:
                st.append(a)
                return tuple(st)
            origin, size = rules[~a][0], rules[~a][1]
            if size:
                del st[-size:]
            st.append(states[st[-1]][origin])
            if terminal == "$END" and st[-1] == self.end:
                return tuple(st)

    def terminals_of(self, state: int) -> list[str]:
        """The terminals (and $END) with an action in `state` (some may fail after reductions)."""
        return [t for t in self.states[state] if t.isupper()]

    def would_shift(self, stack: list[int], terminal: str) -> bool:
        """Whether `terminal` is accepted next (for $END: whether the input may stop here)."""
        return self.step(tuple(stack), terminal) is not None


class InteractiveParser:
    """One parse of `text`: iterate its tokens (each fed after it is yielded), then feed $END."""

    def __init__(self, parser: LalrParser, lexer: ContextualLexer, text: str):
        self._parser = parser
        self._lexer = lexer
        self._text = text
        self.state_stack = [parser.start]
        self.value_stack: list = []

    def iter_parse(self) -> Iterator[Token]:
        stack = self.state_stack
        for token in self._lexer.lex(self._text, lambda: stack[-1]):
            yield token
            self._parser.feed(stack, self.value_stack, token)

    def feed_eof(self) -> Any:
        end = len(self._text)
        return self._parser.feed(self.state_stack, self.value_stack, Token("$END", "", end, end))

    def accepts(self) -> set[str]:
        """The terminals (and $END) the parser accepts in its current state."""
        stack, p = self.state_stack, self._parser
        return {t for t in p.states[stack[-1]] if t.isupper() and p.would_shift(stack, t)}
