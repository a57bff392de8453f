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


def name_arg(what: str):
    """A --user / --db value: refused when empty or blank (it would silently mean the default)."""
    def check(text: str) -> str:
        if not text.strip() or "\x00" in text:
            raise argparse.ArgumentTypeError(f"{what} must not be empty (leave the option out for the default)"
                                             if "\x00" not in text else f"{what} must not contain NUL")
        return text
    check.__name__ = what          # argparse names the type in its messages
    return check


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
    p.add_argument("--user", default=None, type=name_arg("the user name"),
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
    p.add_argument("--rate", type=rate_arg, default=1.0, help="with --realtime: times real time")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fbcli", description=DESCRIPTION)
    p.add_argument("--version", action="version", version=f"fbcli {__version__}")
    _session_options(p)
    sub = p.add_subparsers(dest="command", metavar="{parse,export,import,listen,report,db}")

    sp = sub.add_parser("parse", help="parse utterances only (no robot, no database)")
    sp.add_argument("--json", action="store_true", dest="json", help="Intent JSON, one object per line")
    sp.add_argument("utterances", nargs="*", help="utterances (default: one a line from stdin)")

    ep = sub.add_parser("export", help="JSON of a user's learned parameters and events")
    ep.add_argument("--user", default=argparse.SUPPRESS, type=name_arg("the user name"), help="whose parameters (required)")
    ep.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"))
    ep.add_argument("-o", "--output", default="-", type=name_arg("the output path"), help="file to write (default: stdout)")

    ip = sub.add_parser("import", help="read back a file written by export")
    ip.add_argument("file", type=name_arg("the file name"))
    ip.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"))

    rp = sub.add_parser("report", help="learning curves: corrections and dispersion per execution, per user and task")
    rp.add_argument("--user", action="append", dest="users", metavar="U", type=name_arg("the user name"),
                    help="only this user (repeat for several, side by side; default: everyone)")
    rp.add_argument("--task", default=None, metavar="T", help="only this task (store, pick, give, press, home)")
    rp.add_argument("--since", default=None, metavar="DATE", help="only events from DATE (YYYY-MM-DD[ HH:MM])")
    rp.add_argument("--json", action="store_true", dest="json", help="one JSON document (docs/interfaces.md)")
    rp.add_argument("--html", default=None, metavar="FILE", type=name_arg("the output path"), help="write a self-contained HTML report to FILE")
    rp.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"))
    rp.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS)

    dp = sub.add_parser("db", help="the task database: check its health, or create / upgrade its schema")
    dsub = dp.add_subparsers(dest="action", metavar="{check,migrate}", required=True)
    dc = dsub.add_parser("check", help="schema version, counts, integrity, learned == replay of the log")
    dc.add_argument("--json", action="store_true", dest="json", help="one JSON object")
    dm = dsub.add_parser("migrate", help="create the schema, or bring an older database to this fbcli's")
    for d in (dc, dm):
        d.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("the database path"))
        d.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS)

    lp = sub.add_parser("listen", help="recognise and parse speech from WAV files (extra 'voice')")
    lp.add_argument("--wav", nargs="+", required=True, metavar="FILE")
    lp.add_argument("--json", action="store_true", dest="json")
    lp.add_argument("--lang", choices=("en", "es"), default="en")
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    os.umask(UMASK)          # what fbcli creates (database, history, caches, exports) is the user's alone
    if sys.stdin is not None and not sys.stdin.isatty() and hasattr(sys.stdin, "reconfigure"):
        sys.stdin.reconfigure(encoding="utf-8", errors="replace")     # scripts are UTF-8 whatever the locale
    if args.command == "export" and not args.user:
        parser.error("export needs --user NAME")
    try:   # lazy: each sub-command's modules load only when it runs (--help, parse: no pybullet/scipy.stats)
        if args.command == "parse":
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
