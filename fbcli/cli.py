"""Command line: argument parsing and dispatch to the front ends (imports them lazily)."""
from __future__ import annotations

import argparse
import os
import sys

from fbcli import __version__
from fbcli.domain import FAMILIES
from fbcli.errors import FbcliError
from fbcli.private import UMASK
from fbcli.sanitise import visible

DESCRIPTION = ("Teach a simulated PA-10 robot arm by talking to it: commands, imprecise "
               "corrections ('a little more to the left', 'más despacio') and approvals, "
               "in English and Spanish.")


#: --seed takes what numpy's generator takes: a whole number 0 <= seed < 2**63.
MAX_SEED = 2**63 - 1


def seed_arg(text: str) -> int:
    """--seed's value: a non-negative whole number (argparse turns the ValueError into a usage error)."""
    try:
        n = int(text.strip(), 10)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number from 0 to {MAX_SEED}, not {text!r}") from None
    if not 0 <= n <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"must be a whole number from 0 to {MAX_SEED}, not {text!r}")
    return n


def name_arg(what: str, text_only: bool = False):
    """A --user / --db value: refused when empty or blank (it would silently mean the default);
    `text_only` (a user name): also when it is not valid UTF-8 (a path may be any bytes)."""
    def check(text: str) -> str:
        if not text.strip() or "\x00" in text:
            raise argparse.ArgumentTypeError(f"{what} must not be empty (leave the option out for the default)"
                                             if "\x00" not in text else f"{what} must not contain NUL")
        if text_only and as_text(text) != text:
            raise argparse.ArgumentTypeError(f"{what} is not valid UTF-8 text: {visible(as_text(text))!r}")
        return text
    check.__name__ = what          # argparse names the type in its messages
    return check


def as_text(arg: str) -> str:
    """A command-line argument as text: bytes that are not UTF-8 (which Python keeps as lone
    surrogates) become U+FFFD, as in lines read from stdin; Turn and Intent JSON stay valid UTF-8."""
    return arg.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


#: the arguments that are text (said, matched or shown), not paths: made valid text by as_text
TEXT_ARGS = ("utterances", "commands", "task", "since")


def rate_arg(text: str) -> float:
    """--rate: a finite positive factor of real time, at most 1000."""
    try:
        r = float(text)
    except ValueError:
        r = float("nan")
    if not 0 < r <= 1000:
        raise argparse.ArgumentTypeError(f"must be a number above 0 and at most 1000, not {text!r}")
    return r


def _session_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--user", default=None, type=name_arg("the user name", text_only=True),
                   help="who is teaching (default: $FBCLI_USER, else the OS user)")
    p.add_argument("--db", default=None, type=name_arg("the database path"),
                   help="task database: a file or postgresql://user@host:port/dbname "
                   "(default: $FBCLI_DB, else the config's db, else the user data dir)")
    p.add_argument("--model", choices=FAMILIES, default=None, help="family for new parameters")
    p.add_argument("--rules", choices=("adaptive", "paper"), default=None,
                   help="update rules: adaptive (floor, re-widening) or the paper's, literally")
    p.add_argument("--no-shared-priors", dest="shared_priors", action="store_false", default=None,
                   help="a new user's first models come from the library only, not from what other "
                        "users of the same database taught")
    p.add_argument("--seed", type=seed_arg, default=None, help="seed for sampling and simulation")
    p.add_argument("--json", action="store_true", help="one Turn JSON object per input line")
    p.add_argument("--lang", choices=("auto", "en", "es"), default=None, help="language of messages")
    p.add_argument("--gui", action="store_true", help="open PyBullet's GUI (needs a display)")
    p.add_argument("--strict", action="store_true", help="piped input: stop at the first line not understood")
    p.add_argument("--config", default=None, type=name_arg("the config path"), help="config file (default: $FBCLI_CONFIG, else the user config dir)")
    p.add_argument("--voice", action="store_true", help="push-to-talk speech input (extra 'voice')")
    p.add_argument("--realtime", action="store_true", help="run the simulation against the wall clock")
    p.add_argument("--rate", type=rate_arg, default=None, help="with --realtime: times real time (default 1)")
    p.add_argument("--plots", choices=("all", "changed", "none"), default=None,
                   help="plots after a turn: every parameter, the one that matters (default), or none")
    p.add_argument("--verbose", action="store_true", help="show the program and every step in full")
    p.add_argument("-c", "--command", dest="commands", action="append", default=None, metavar="TEXT",
                   help="say TEXT and exit (repeatable: -c 'put the cube on the shelf' -c OK)")


EXAMPLES = """examples:
  fbcli                                   talk to the arm at a prompt (help or ? lists what it understands)
  fbcli --user ana --seed 1 < script.fb   a piped script, one utterance a line
  fbcli -c "put the cube on the shelf" -c OK
                                          one-shot: say these lines, print the answers, exit
  fbcli --json < script.fb                one Turn JSON object per line, for other programs
  fbcli --realtime                        correct the arm while it moves
  fbcli parse "un poco más a la izquierda"
  fbcli export --user ana -o ana.json     then: fbcli import ana.json
  fbcli listen a.wav b.wav                recognise speech files (extra 'voice')
"""


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fbcli", description=DESCRIPTION, epilog=EXAMPLES,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"fbcli {__version__}")
    _session_options(p)
    sub = p.add_subparsers(dest="command", metavar="{parse,do,export,import,listen,report,db}")

    sp = sub.add_parser("parse", help="parse utterances only (no robot, no database)",
                        description="Parse utterances and print what they mean; nothing moves, nothing is stored.")
    sp.add_argument("--json", action="store_true", dest="json", help="Intent JSON, one object per line")
    sp.add_argument("utterances", nargs="*", help="utterances (default: one a line from stdin)")

    dp = sub.add_parser("do", help="say the utterances given and exit (like -c)",
                        description="Say each utterance in turn, print the answers as a piped script would, exit.")
    dp.add_argument("utterances", nargs="+", help="utterances, e.g. 'put the cube on the shelf' OK")

    ep = sub.add_parser("export", help="JSON of a user's learned parameters and events",
                        description="Write a user's learned parameters and events as JSON (read back by import).")
    ep.add_argument("--user", default=argparse.SUPPRESS, type=name_arg("the user name", text_only=True),
                    help="whose parameters (required)")
    ep.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"), help="task database file")
    ep.add_argument("-o", "--output", default="-", type=name_arg("the output path"), help="file to write (default: stdout)")

    ip = sub.add_parser("import", help="read back a file written by export",
                        description="Merge a file written by `fbcli export` into the task database.")
    ip.add_argument("file", type=name_arg("the file name"), help="the JSON file written by export")
    ip.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"), help="task database file")

    rp = sub.add_parser("report", help="learning curves: corrections and dispersion per execution, per user and task")
    rp.add_argument("--user", action="append", dest="users", metavar="U", type=name_arg("the user name", text_only=True),
                    help="only this user (repeat for several, side by side; default: everyone)")
    rp.add_argument("--task", default=None, metavar="T", help="only this task (store, pick, give, press, home)")
    rp.add_argument("--since", default=None, metavar="DATE", help="only events from DATE (YYYY-MM-DD[ HH:MM])")
    rp.add_argument("--json", action="store_true", dest="json", help="one JSON document (docs/interfaces.md)")
    rp.add_argument("--html", default=None, metavar="FILE", type=name_arg("the output path"), help="write a self-contained HTML report to FILE")
    rp.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"), help="task database file")
    rp.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS, help="language of the report")

    dp = sub.add_parser("db", help="the task database: check its health, or create / upgrade its schema")
    dsub = dp.add_subparsers(dest="action", metavar="{check,migrate,rename-user}", required=True)
    dc = dsub.add_parser("check", help="schema version, counts, integrity, learned == replay of the log")
    dc.add_argument("--json", action="store_true", dest="json", help="one JSON object")
    dm = dsub.add_parser("migrate", help="create the schema, or bring an older database to this fbcli's")
    dr = dsub.add_parser("rename-user", help="give a user another name (what it taught stays its own)",
                         description="Give user NAME the name NEW_NAME: e.g. one of two users kept apart "
                                     "because their names differ only in case or accents.")
    dr.add_argument("name", metavar="NAME", type=name_arg("the user name", text_only=True), help="the user's name now")
    dr.add_argument("new_name", metavar="NEW_NAME", type=name_arg("the new name", text_only=True),
                    help="the name to give")
    for d in (dc, dm, dr):
        d.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"), help="task database file")
        d.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS, help="language of messages")

    lp = sub.add_parser("listen", help="recognise and parse speech from WAV files (extra 'voice')",
                        description="Recognise each WAV file (16 kHz mono is best) and print what was understood.")
    lp.add_argument("files", nargs="*", metavar="FILE", help="WAV files")
    lp.add_argument("--wav", nargs="+", default=[], metavar="FILE", help="WAV files (the same as FILE ...)")
    lp.add_argument("--json", action="store_true", dest="json", help="one JSON object per file")
    lp.add_argument("--lang", choices=("en", "es"), default="en", help="the language spoken")
    p._fbcli_sub = {"export": ep, "listen": lp}
    return p


def check_options(parser: argparse.ArgumentParser, args) -> None:
    """Option combinations that cannot work are refused before anything starts."""
    subs = getattr(parser, "_fbcli_sub", {})
    if args.command == "export" and not args.user:
        subs["export"].error("export needs --user NAME")
    if args.command == "listen":
        args.wav = list(args.files) + list(args.wav)
        if not args.wav:
            subs["listen"].error("listen needs one or more WAV files: fbcli listen a.wav b.wav")
    if args.rate is not None and not args.realtime:
        parser.error("--rate only applies with --realtime")
    if args.rate is None:
        args.rate = 1.0
    if args.commands and args.command is not None:
        parser.error("-c cannot be combined with a subcommand")
    if args.command == "do":
        args.commands = list(args.utterances)
    if args.commands and (args.realtime or args.voice):
        parser.error("-c and do take typed lines; --realtime and --voice read their own input")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    for name in TEXT_ARGS:
        value = getattr(args, name, None)
        if isinstance(value, str):
            setattr(args, name, as_text(value))
        elif isinstance(value, list):
            setattr(args, name, [as_text(v) for v in value])
    os.umask(UMASK)          # what fbcli creates (database, history, caches, exports) is the user's alone
    if sys.stdin is not None and not sys.stdin.isatty() and hasattr(sys.stdin, "reconfigure"):
        sys.stdin.reconfigure(encoding="utf-8", errors="replace")     # scripts are UTF-8 whatever the locale
    check_options(parser, args)
    try:   # lazy: each sub-command's modules load only when it runs (--help, parse: no pybullet/scipy.stats)
        if args.command == "parse":
            if not args.utterances and sys.stdin is not None and sys.stdin.isatty():
                print("Type utterances, one a line; Ctrl-D ends.", file=sys.stderr)
            from fbcli import parse_cmd
            return parse_cmd.run(args.utterances, as_json=args.json)
        if args.command in ("export", "import"):
            from fbcli import transfer
            return transfer.run(args)
        if args.command == "db":
            from fbcli import dbcmd
            return dbcmd.run(args)
        if args.command == "report":
            from fbcli.report import command
            return command.run(args)
        if args.command == "listen":
            from fbcli.voice import listen
            return listen.run(args)
        from fbcli import frontend
        return frontend.run(args)
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        try:
            sys.stdout = open(os.devnull, "w")
        except OSError:
            pass
        return 0
    except Exception as exc:  # the last net: never a traceback for a user
        if isinstance(exc, FbcliError):
            print(f"fbcli: {visible(exc.message_en)}", file=sys.stderr)
            return 2
        if os.environ.get("FBCLI_DEBUG"):
            raise
        print(f"fbcli: internal error: {type(exc).__name__}: {visible(exc)} (set FBCLI_DEBUG=1 for details)",
              file=sys.stderr)
        return 3
