"""The command line's fast paths: --version, --help, usage errors (what they import: test_imports.py)."""
import re

from fbcli import __version__


def test_version(run_fbcli):
    r = run_fbcli("--version")
    assert r.returncode == 0
    assert r.stdout.strip() == f"fbcli {__version__}"


def test_help_lists_subcommands(run_fbcli):
    r = run_fbcli("--help")
    assert r.returncode == 0
    for word in ("parse", "export", "import", "listen", "--seed", "--json", "--model"):
        assert word in r.stdout


ES = {"LANG": "es_ES.UTF-8", "LC_ALL": "", "LC_MESSAGES": ""}


def test_help_is_in_the_operators_language(run_fbcli):
    es = run_fbcli("--lang", "es", "--help")
    assert es.returncode == 0 and es.stdout.startswith("uso: fbcli")
    for words in ("Enseña a un brazo robot PA-10", "opciones:", "muestra esta ayuda y termina",
                  "quién enseña", "ejemplos:", "semilla del muestreo"):
        assert words in es.stdout, words
    assert "usage:" not in es.stdout and "show this help" not in es.stdout
    by_locale = run_fbcli("report", "--help", env=ES)
    assert by_locale.stdout.startswith("uso: fbcli report") and "solo este usuario" in by_locale.stdout
    assert run_fbcli("--lang", "en", "db", "rename-user", "--help", env=ES).stdout.startswith("usage: fbcli db")
    en = run_fbcli("--help", env={"LANG": "C.UTF-8", "LC_ALL": "", "LC_MESSAGES": ""})
    assert en.stdout.startswith("usage: fbcli") and "who is teaching" in en.stdout


def test_usage_errors_are_in_the_operators_language(run_fbcli):
    cases = [(("--seed", "abc", "-c", "hola"), "argumento --seed: debe ser un número entero de 0 a"),
             (("--model", "xx"), "argumento --model: valor no válido: 'xx' (elige entre"),
             (("report", "--tsk", "x"), "argumentos desconocidos: --tsk x"),
             (("db", "rename-user"), "faltan estos argumentos: NOMBRE, NUEVO_NOMBRE"),
             (("export",), "export necesita --user NOMBRE"),
             (("--rate", "3", "-c", "x"), "--rate solo vale con --realtime"),
             (("--user", " ", "-c", "x"), "el nombre de usuario no puede estar vacío")]
    for args, words in cases:
        r = run_fbcli("--lang", "es", *args)
        assert r.returncode == 2 and words in r.stderr and "uso: fbcli" in r.stderr, (args, r.stderr)
        assert not re.search(r"\bargument\b|usage:", r.stderr) and "Traceback" not in r.stderr
    r = run_fbcli("--seed", "abc", "-c", "hi")
    assert r.returncode == 2 and "argument --seed: must be a whole number from 0 to" in r.stderr


def test_the_spanish_error_table_covers_argparses_messages():
    from fbcli.usage import spanish_error
    assert spanish_error("argument --x: expected one argument") == "argumento --x: necesita un valor"
    assert spanish_error("the following arguments are required: A, B") == "faltan estos argumentos: A, B"
    assert spanish_error("argument --x: invalid choice: 'q' (choose from 'a', 'b')") == \
        "argumento --x: valor no válido: 'q' (elige entre 'a', 'b')"
    assert spanish_error("something fbcli said itself") == "something fbcli said itself"


def test_every_text_argument_is_made_valid_text_by_its_type():
    """Bytes that are not UTF-8 (lone surrogates in argv) become U+FFFD in every argument that is
    text, by argparse's `type=as_text` alone (no second pass after parse_args)."""
    from fbcli.cli import build_parser
    p = build_parser()
    bad = "a\udcffb"
    assert p.parse_args(["parse", bad, "x"]).utterances == ["a\ufffdb", "x"]
    assert p.parse_args(["do", bad]).utterances == ["a\ufffdb"]
    assert p.parse_args(["-c", bad, "-c", "OK"]).commands == ["a\ufffdb", "OK"]
    r = p.parse_args(["report", "--task", bad, "--since", bad])
    assert (r.task, r.since) == ("a\ufffdb", "a\ufffdb")
    assert p.parse_args(["--db", bad]).db == bad                       # a path may be any bytes


def test_fbcli_repl_is_the_prompt_with_its_own_help_and_the_session_options(run_fbcli):
    """A newcomer types `fbcli repl --help`: it explains the prompt (it was an invalid choice);
    `fbcli repl` is what plain `fbcli` does, options before or after the subcommand."""
    from fbcli.cli import build_parser
    p = build_parser()
    a = p.parse_args(["--user", "ana", "--seed", "2", "repl", "--seed", "3", "--lang", "es"])
    assert (a.command, a.user, a.seed, a.lang) == ("repl", "ana", 3, "es")
    b = p.parse_args(["--user", "ana", "repl"])
    assert (b.user, b.seed, b.lang, b.json) == ("ana", None, None, False)       # not reset by the subcommand
    r = run_fbcli("repl", "--help")
    assert r.returncode == 0 and r.stdout.startswith("usage: fbcli repl") and "Ctrl-D" in r.stdout
    assert "--json" not in r.stdout and "Tab completes" in r.stdout
    es = run_fbcli("--lang", "es", "repl", "--help")
    assert es.returncode == 0 and es.stdout.startswith("uso: fbcli repl") and "se despide" in es.stdout
    piped = run_fbcli("--user", "ana", "repl", "--seed", "1", input="show history\n")
    assert piped.returncode == 0 and "› show history" in piped.stdout and "History:" in piped.stdout
    assert "fbcli repl --help" in run_fbcli("--help").stdout


def test_fbcli_do_takes_the_session_options_after_it_as_fbcli_does_before_it(run_fbcli, tmp_path):
    """`fbcli do "put the cube in the box" --db x.sqlite3` was a usage error ("unrecognized
    arguments"): a newcomer puts options after the subcommand, as `fbcli repl` and `report` take them."""
    from fbcli.cli import build_parser
    a = build_parser().parse_args(["--seed", "2", "do", "put the cube in the box", "OK", "--json", "--user", "ana"])
    assert (a.command, a.utterances, a.seed, a.json, a.user) == ("do", ["put the cube in the box", "OK"], 2, True, "ana")
    db = str(tmp_path / "x.sqlite3")
    after = run_fbcli("do", "put the cube in the box", "--db", db, "--seed", "1", "--plots", "none", "--user", "ana")
    before = run_fbcli("--db", str(tmp_path / "y.sqlite3"), "--seed", "1", "--plots", "none", "--user", "ana",
                       "do", "put the cube in the box")
    assert after.returncode == 0, after.stderr
    assert after.stdout == before.stdout and "Holding the cube in the box" in after.stdout
    assert (tmp_path / "x.sqlite3").exists()
    r = run_fbcli("do", "hola", "--json", "--strict", "--lang", "es")
    assert r.returncode == 1 and '"ok": false' in r.stdout and "No entendí «hola»" in r.stdout
    r = run_fbcli("do", "hi", "--realtime")                   # typed lines only, as -c
    assert r.returncode == 2 and "unrecognized arguments: --realtime" in r.stderr


HELP_SCREENS = (("--help",), ("repl", "--help"), ("parse", "--help"), ("do", "--help"), ("export", "--help"),
                ("import", "--help"), ("report", "--help"), ("db", "--help"), ("db", "check", "--help"),
                ("db", "rename-user", "--help"), ("listen", "--help"))


def test_every_help_screen_fits_the_terminal_in_both_languages():
    """A newcomer's first read: the descriptions and examples wrap to the width like the options
    do (they ran to 107 columns at 80), prose never breaks inside a command, and an example's
    explanation stays under its own column."""
    import contextlib
    import io
    import os

    from fbcli.cli import build_parser
    for columns in (80, 60):
        for lang in ("en", "es"):
            for args in HELP_SCREENS:
                out = io.StringIO()
                with contextlib.redirect_stdout(out), contextlib.suppress(SystemExit):
                    old = os.environ.get("COLUMNS")
                    os.environ["COLUMNS"] = str(columns)
                    try:
                        build_parser(lang).parse_args(list(args))
                    finally:
                        os.environ.pop("COLUMNS") if old is None else os.environ.__setitem__("COLUMNS", old)
                text = out.getvalue()
                assert text.startswith(("usage:", "uso:")), (args, lang)
                wide = [ln for ln in text.splitlines() if len(ln) > columns]
                assert wide == [], (columns, lang, args, wide)
                if args == ("--help",):
                    assert "(fbcli repl --help)" in text, (columns, lang)       # one piece on one line
    from fbcli.usage import _example_rows
    assert _example_rows("  fbcli --json < script.fb                one Turn JSON object per line, for other programs",
                         80) == ["  fbcli --json < script.fb                one Turn JSON object per line, for",
                                 "                                          other programs"]


def test_spanish_help_names_the_prompt_as_the_messages_do():
    """One word for the prompt in Spanish, in the help and the messages («modo interactivo»), not
    «prompt» in one place and «indicador» in another; the help describes what fbcli does (dice),
    it does not tell the reader to say it (di)."""
    import contextlib
    import io

    from fbcli.cli import build_parser
    from fbcli.messages import MESSAGES
    text = ""
    for args in (("--help",), ("repl", "--help"), ("do", "--help")):
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.suppress(SystemExit):
            build_parser("es").parse_args(list(args))
        text += out.getvalue()
    assert "modo interactivo" in text and "modo interactivo" in MESSAGES["clear_piped"][1]
    assert not re.search(r"\b(prompt|indicador)\b", text + MESSAGES["clear_piped"][1])
    assert not re.search(r"\bdi (TEXTO|las frases|estas)", " ".join(text.split()))


def test_every_subcommand_says_what_it_does_and_names_the_database_as_fbcli_does():
    """`fbcli db check --help` had no description at all, and the sub-commands called --db a
    "task database file" while each takes a postgresql:// URL and the same defaults as fbcli."""
    import argparse

    from fbcli.cli import DB_HELP, build_parser

    def parsers(p, path=()):
        for action in p._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    yield (*path, name), sub
                    yield from parsers(sub, (*path, name))

    for lang in ("en", "es"):
        top = build_parser(lang)
        for path, sub in parsers(top):
            if not any(isinstance(a, argparse._SubParsersAction) for a in sub._actions):
                assert sub.description, (lang, path)
            for action in sub._actions:
                if "--db" in action.option_strings:
                    assert action.help == DB_HELP[lang == "es"], (lang, path, action.help)


def test_fbcli_db_takes_db_and_lang_before_its_action_too():
    """`fbcli db --db x.sqlite3 check` said "invalid choice: 'x.sqlite3'": the database went where
    the action belongs. Before or after the action now; after it wins."""
    from fbcli.cli import build_parser
    p = build_parser()
    a = p.parse_args(["db", "--db", "x.sqlite3", "--lang", "es", "check"])
    assert (a.action, a.db, a.lang) == ("check", "x.sqlite3", "es")
    assert p.parse_args(["db", "--db", "x.sqlite3", "check", "--db", "y.sqlite3"]).db == "y.sqlite3"
    assert p.parse_args(["db", "rename-user", "a", "b", "--db", "z.sqlite3"]).db == "z.sqlite3"
