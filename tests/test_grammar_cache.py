"""The grammar's own LALR runtime and table cache: same results as Lark, cold or cached; bad caches rebuilt."""
from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import lark
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cache_home import shared_cache_home
from fbcli.language import ParseError, Parser, grammar
from fbcli.language import cache as gcache
from fbcli.language.build import IntentBuilder
from fbcli.language.lalr import Tree
from fbcli.language.lexer import Token, UnexpectedInput
from fbcli.language.normalise import normalise
from fbcli.language.tables import keyword_checks

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "utterances.tsv"
UTTERANCES = [line.split("\t")[0] for line in DATA.read_text(encoding="utf-8").splitlines()
              if line.strip() and not line.startswith("#")]
# Utterances that fail at different points: unknown word, glued word, too early, a word out of place.
BROKEN = ["much more to the sideways", "un poco más a la izquerda", "ala izquierda", "much more to the",
          "more to the lefty", "pick up the hamer plese", "store store", "left more", "soy", "5 cm",
          "más más", "please", "¿?", "vale vale", "mueve el cubo a la", "I am 5"]


def _outcome(p: Parser, text: str):
    """What `Parser.parse` gives for `text`, as comparable JSON text (the intent or the error)."""
    try:
        return json.dumps(p.parse(text).to_json(), sort_keys=True, ensure_ascii=False)
    except ParseError as e:
        return json.dumps({"en": e.message("en"), "es": e.message("es"), "expected": e.expected,
                           "suggestion": e.suggestion, "lang": e.lang}, sort_keys=True, ensure_ascii=False)


@pytest.fixture(scope="module")
def cache_dir():
    """The run's grammar cache (tests/cache_home.py: written by a cold build, once)."""
    return Path(shared_cache_home()) / "fbcli"


@pytest.fixture(scope="module")
def cached(cache_dir):
    return Parser(cache_dir=str(cache_dir))


@pytest.fixture(scope="module")
def cold(cold_parser):
    return cold_parser                       # built without the cache (conftest.py: once per run)


@pytest.fixture(scope="module")
def reference():
    """Lark's own LALR parser and contextual lexer over the same grammar (building a tree)."""
    return lark.Lark(grammar.grammar_text(), parser="lalr", lexer="contextual", regex=grammar.HAVE_REGEX,
                     maybe_placeholders=False)


def _cache_file(d: Path) -> Path:
    (f,) = d.glob("grammar-*.fbcache")
    return f


# ------------------------------------------------------------------ same results as Lark, cached as cold
def _lark_run(lk: lark.Lark, text: str):
    """Tokens, then the intent (the tree through IntentBuilder) or the error position, with Lark."""
    def build(node):
        if isinstance(node, lark.Token):
            return Token(node.type, node.value, node.start_pos, node.end_pos)
        children = [build(c) for c in node.children]
        f = getattr(IntentBuilder(), str(node.data), None)
        return f(children) if f else Tree(str(node.data), children)

    ip = lk.parse_interactive(text)
    tokens = []
    try:
        for tok in ip.iter_parse():
            tokens.append((tok.type, str(tok), tok.start_pos, tok.end_pos))
        accepts = ip.accepts()
        tree = ip.feed_eof()
    except lark.exceptions.UnexpectedCharacters as e:
        return tokens, ("error", e.pos_in_stream), ip.accepts()
    except lark.exceptions.UnexpectedToken as e:
        return tokens, ("error", len(text) if e.token.type == "$END" else e.token.start_pos), ip.accepts()
    return tokens, ("ok", build(tree)), accepts


def _own_run(g: grammar.Grammar, text: str):
    ip = g.parse_interactive(text)
    tokens = []
    try:
        for tok in ip.iter_parse():
            tokens.append((tok.type, str(tok), tok.start_pos, tok.end_pos))
        accepts = ip.accepts()
        value = ip.feed_eof()
    except UnexpectedInput as e:
        return tokens, ("error", e.pos), ip.accepts()
    return tokens, ("ok", value), accepts


@pytest.mark.slow
def test_tokens_intents_errors_and_next_words_are_larks_for_every_utterance(cached, reference):
    texts = [normalise(u) for u in UTTERANCES + BROKEN]
    for text in texts + [t[:n] for t in texts for n in (3, len(t) // 2)]:
        assert _own_run(cached._grammar, text) == _lark_run(reference, text), text


@pytest.mark.slow
@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.sampled_from(["más", "a", "la", "izquierda", "more", "to", "the", "left", "5", "cm",
                                 "store", "cube", "soy", "ana", "un", "poco", "ok", "ala", "please"]),
                max_size=7).map(" ".join))
def test_word_salad_runs_like_lark(cached, reference, text):
    assert _own_run(cached._grammar, text) == _lark_run(reference, text)


@pytest.mark.slow
def test_cached_and_cold_parsers_give_identical_results_over_the_table(cached, cold):
    for text in UTTERANCES + BROKEN:
        assert _outcome(cached, text) == _outcome(cold, text), text
    for prefix in ("", "más a la ", "much more to the le", "store the ", "sideways "):
        assert cached.expected_next(prefix) == cold.expected_next(prefix)
    assert cached.vocabulary() == cold.vocabulary()


# ------------------------------------------------------------------ the runtime on a small grammar
SMALL = r"""
start: _item+ tail?
_item: pair | single | word | _inner
?single: NAME | NAME NUMBER -> named_number
pair: "(" NUMBER "," NUMBER ")"
!word: "go" | "stop"
_inner: "<" NAME ">"
tail: ";" empty
empty:
NAME: /[a-z]+/
NUMBER: /\d+/
%ignore " "
"""


def _lark_tree(node):
    if isinstance(node, lark.Token):
        return (node.type, str(node))
    return (str(node.data), [_lark_tree(c) for c in node.children])


def _own_tree(node):
    if isinstance(node, Token):
        return (node.type, str(node))
    return (node.data, [_own_tree(c) for c in node.children])


@pytest.mark.parametrize("text", ["go", "stop abc", "gone", "(1, 2) x 7 <y>", "x ;", "go stop (3,4);", "<go>"])
def test_small_grammar_trees_are_larks(text):
    """Inlined _rules, ?rules, !rules, filtered punctuation, an empty rule, and keyword embedding
    ("go" is also a NAME: the NAME token that is exactly "go" is retyped) all as Lark does them."""
    small = grammar.build(None, text=SMALL, use_cache=False)
    lk = lark.Lark(SMALL, parser="lalr", lexer="contextual", regex=grammar.HAVE_REGEX, maybe_placeholders=False)
    ip = small.parse_interactive(text)
    for _ in ip.iter_parse():
        pass
    assert _own_tree(ip.feed_eof()) == _lark_tree(lk.parse(text))


@pytest.mark.parametrize("which", ["packaged", "small"])
def test_the_cold_builds_keyword_checks_are_what_larks_contextual_lexer_makes(which, reference):
    """tables.keyword_checks (own code) against Lark's private _create_unless as the oracle, state by
    state: the same terminals kept, in order, and the same keyword alternations (pattern and flags,
    what the cache stores), so the tables are those the Lark-reading build wrote."""
    unless = getattr(lark.lexer, "_create_unless", None)
    if unless is None:
        pytest.skip("this Lark has no _create_unless to compare with (the tests against Lark's parser still run)")
    lk = reference if which == "packaged" else lark.Lark(SMALL, parser="lalr", lexer="contextual",
                                                          regex=grammar.HAVE_REGEX, maybe_placeholders=False)
    re_ = lk.lexer_conf.re_module
    checked = 0
    for basic in {id(b): b for b in lk.parser.lexer.lexers.values()}.values():
        kept, checks = keyword_checks(basic.terminals, basic.g_regex_flags, re_)
        their_kept, callbacks = unless(basic.terminals, basic.g_regex_flags, re_, False)
        assert [t.name for t in kept] == [t.name for t in their_kept]
        assert [(name, [(m.pattern, m.flags) for m in alts]) for name, alts in checks.items()] == \
            [(name, [(m.pattern, m.flags) for m in cb.scanner._mres]) for name, cb in callbacks.items()]
        checked += len(checks)
    assert checked > 0                       # the grammar has keywords inside regexps to check


# ------------------------------------------------------------------ the cache file
def test_warm_load_uses_the_cache_and_not_lark(cache_dir):
    code = ("import sys; from fbcli.language import Parser; p = Parser(cache_dir=sys.argv[1]); "
            "print(p.parse('más a la izquierda').axis, 'lark' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code, str(cache_dir)], capture_output=True, text=True,
                         check=True, cwd=ROOT).stdout.split()
    assert out == ["x", "False"]


def _damage(f: Path, how: str) -> None:
    blob = f.read_bytes()
    if how == "truncated":
        f.write_bytes(blob[: len(blob) // 2])
    elif how == "empty":
        f.write_bytes(b"")
    elif how == "flipped":
        i = len(blob) - 1000
        f.write_bytes(blob[:i] + bytes([blob[i] ^ 0xFF]) + blob[i + 1:])
    elif how == "garbage":
        f.write_bytes(os.urandom(len(blob)))
    elif how == "not-our-data":              # intact header and hash around the wrong payload
        payload = json.dumps({"states": 3}).encode()
        key_line = blob[len(gcache.MAGIC):len(gcache.MAGIC) + 65]
        f.write_bytes(gcache.MAGIC + key_line + hashlib.sha256(payload).hexdigest().encode() + b"\n" + payload)


@pytest.mark.parametrize("how", ["truncated", "empty", "flipped", "garbage", "not-our-data", "another-key"])
def test_a_damaged_or_stale_cache_file_is_not_read(cached_copy, how):
    key = gcache.key(grammar.grammar_text(), grammar.HAVE_REGEX)
    assert gcache.read(str(cached_copy), key) is not None
    if how == "another-key":                 # same name, stale key inside
        blob = bytearray(cached_copy.read_bytes())
        blob[len(gcache.MAGIC)] ^= 1
        cached_copy.write_bytes(bytes(blob))
    else:
        _damage(cached_copy, how)
    assert gcache.read(str(cached_copy), key) is None


# The cache's behaviour is the same for any grammar text (the file is named and keyed from it):
# on SMALL a cold build takes milliseconds where the packaged grammar's takes seconds.
def _small_parses(g: grammar.Grammar, text: str) -> bool:
    ip = g.parse_interactive(text)
    try:
        for _ in ip.iter_parse():
            pass
        ip.feed_eof()
    except UnexpectedInput:
        return False
    return True


def test_a_damaged_cache_is_rebuilt_written_and_then_reused(tmp_path):
    key = gcache.key(SMALL, grammar.HAVE_REGEX)
    f = Path(gcache.path_for(str(tmp_path), key))
    grammar.build(None, cache_dir=str(tmp_path), text=SMALL)            # cold: writes it
    assert gcache.read(str(f), key) is not None
    _damage(f, "garbage")
    assert gcache.read(str(f), key) is None
    assert _small_parses(grammar.build(None, cache_dir=str(tmp_path), text=SMALL), "go (1, 2)")
    assert gcache.read(str(f), key) is not None                      # the cold build rewrote it
    assert [p.name for p in tmp_path.iterdir()] == [f.name]          # no temp file left behind
    before = f.stat().st_mtime_ns
    assert _small_parses(grammar.build(None, cache_dir=str(tmp_path), text=SMALL), "stop")
    assert f.stat().st_mtime_ns == before                            # read, not rebuilt and rewritten


def test_changed_grammar_gets_its_own_cache(tmp_path):
    changed = SMALL.replace('pair: "(" NUMBER "," NUMBER ")"', 'pair: "(" NUMBER "," NUMBER ")" | "[" NUMBER "]"')
    assert changed != SMALL
    old = grammar.build(None, cache_dir=str(tmp_path), text=SMALL)
    new = grammar.build(None, cache_dir=str(tmp_path), text=changed)
    assert len(list(tmp_path.glob("grammar-*.fbcache"))) == 2
    assert not _small_parses(old, "go [5]") and _small_parses(new, "go [5]")
    again = grammar.build(None, cache_dir=str(tmp_path), text=changed)    # from its cache
    assert _small_parses(again, "go [5]")
    assert gcache.read(gcache.path_for(str(tmp_path), gcache.key(changed, grammar.HAVE_REGEX)),
                       gcache.key(changed, grammar.HAVE_REGEX)) is not None


def test_grammar_text_is_the_packaged_resource():
    from importlib import resources
    packaged = resources.files("grammars").joinpath("spanish_english.lark").read_text(encoding="utf-8")
    assert grammar.grammar_text() == packaged == (ROOT / "grammars" / "spanish_english.lark").read_text("utf-8")


def test_key_covers_the_grammar_and_the_code_that_makes_and_reads_the_tables():
    text = grammar.grammar_text()
    assert gcache.key(text, True) == gcache.key(text, True)
    assert gcache.key(text + " ", True) != gcache.key(text, True)
    here = Path(grammar.__file__).parent
    modules = {"grammar.py", "tables.py", "cache.py", "lalr.py", "lexer.py"}
    assert modules <= set(gcache._CODE) and all((here / m).is_file() for m in gcache._CODE)


def test_unwritable_cache_dir_still_parses_and_writes_nothing(tmp_path):
    blocked = tmp_path / "file-not-dir"
    blocked.write_text("x")
    assert not gcache.write(str(blocked / "c" / "g.fbcache"), b"k" * 32, {"a": 1})
    assert _small_parses(grammar.build(None, cache_dir=str(blocked / "cache"), text=SMALL), "go")
    assert [p.name for p in tmp_path.iterdir()] == ["file-not-dir"]
