"""Start a session from the command line's options and hand it to the right front end."""
from __future__ import annotations

import getpass
import os
import sys
import threading

from fbcli import config as config_mod
from fbcli.errors import FbcliError, TaskDBError
from fbcli.lang import operator_lang
from fbcli.migration_notes import StartNotes, say_migration_notes
from fbcli.modes import json as json_mode
from fbcli.modes import text
from fbcli.modes.common import given_lines, script_lines
from fbcli.render import Style, can_encode
from fbcli.sanitise import visible
from fbcli.warmup import warm_parser
from taskdb.names import entered_name, name_refusal


def resolve_options(args) -> dict:
    """Flags beat the environment, which beats the config file, which beats the defaults."""
    cfg, warnings = config_mod.load(args.config, args.lang)
    for w in warnings:
        print(f"fbcli: {visible(w)}", file=sys.stderr)
    try:
        os_user = getpass.getuser()
    except Exception:  # no passwd entry in some containers
        os_user = "operator"
    return {
        "user": entered_name(args.user or os.environ.get("FBCLI_USER") or cfg.user or os_user),
        "user_from_option": bool(args.user),
        "db": args.db or (None if os.environ.get("FBCLI_DB") else cfg.db),
        "family": args.model or cfg.model,
        "rules": args.rules or cfg.rules or "adaptive",
        "lang": args.lang or cfg.lang or "auto",
        "seed": args.seed,
        "gui": args.gui,
        "ascii": (cfg.plot == "ascii") or not can_encode(sys.stdout),
        "history_size": cfg.history_size,
        "plots": getattr(args, "plots", None) or getattr(cfg, "plots", None) or "changed",
        "verbose": bool(getattr(args, "verbose", False)),
        "shared_priors": _first_set(getattr(args, "shared_priors", None), cfg.shared_priors, True),
    }


def _first_set(*values):
    """The first value that is not None (flag, then config, then default)."""
    return next(v for v in values if v is not None)


def make_session(opts: dict, warm: bool = False, at_prompt=None, on_open=None):
    """The Session with its injected database, library, RNG and (lazy) robot; `warm`: the robot
    starts building now, in the background (fbcli/robot/warm.py), so the first command does not
    wait for PyBullet and the scene, and then the parser's commonest states are compiled, only
    while `at_prompt` (a threading.Event the REPL sets while it waits for a line) is set.
    `on_open(db)` is called as soon as the task database is open (what opening it migrated is
    said then, even if the rest fails); if the rest fails, the database is closed again."""
    # lazy: the REPL builds the session in a background thread (repl.Deferred), the prompt already up
    from taskdb import TaskDB, default_db_path

    db = TaskDB.open(opts["db"] or default_db_path())
    if on_open is not None:
        on_open(db)
    try:
        return _session_on(db, opts, warm, at_prompt)
    except BaseException:
        db.close()
        raise


def _session_on(db, opts: dict, warm: bool, at_prompt):
    """make_session's Session on the open database `db`."""
    refused = user_refused(opts, db)
    if refused is not None:
        raise TaskDBError(refused.removeprefix("fbcli: "))
    # lazy: built in the REPL's background thread (repl.Deferred), the prompt already up
    import numpy as np

    from fbcli.dialogue import Session
    from fbcli.language import Parser
    from taskdb import load_library

    seed = opts["seed"]
    rng = np.random.default_rng(seed)

    def robot_factory():
        from fbcli.robot import Robot      # lazy: PyBullet loads when a command first needs the arm
        return Robot(seed=seed or 0, gui=opts["gui"])

    if warm and not opts["gui"]:         # (a GUI is opened by the thread that uses it)
        from fbcli.robot.warm import Warm     # lazy: only where the robot is warmed in the background
        robot_factory = Warm(robot_factory).start()
    parser = Parser()                    # made here and injected: warmed below without reaching into the Session
    session = Session(db=db, library=load_library(), rng=rng, robot_factory=robot_factory, user=opts["user"],
                      family=opts["family"], rules=opts["rules"], lang=opts["lang"],
                      shared_priors=opts.get("shared_priors", True), parser=parser)
    if warm:                             # then the parser's commonest lexer states (fbcli/warmup.py)
        warm_parser(parser, after=getattr(robot_factory, "wait", None),
                    busy=lambda: (at_prompt is not None and not at_prompt.is_set()) or
                    (session.robot_started is not None and session.robot_started.control.in_flight))
    return session


def open_gui_now(session) -> None:
    """--gui: open the window now, in this thread (the one that will use it), so a GUI that
    cannot open fails before the first line, not at the first command."""
    try:
        session.robot
    except BaseException:
        session.close()
        session.db.close()
        raise


def output_style(opts: dict):
    """The one output style of the text front ends (render.Style.from_env)."""
    return Style.from_env(sys.stdout, ascii=True if opts["ascii"] else None, plots=opts.get("plots"),
                          verbose=opts.get("verbose", False))


def user_refused(opts: dict, db=None) -> str | None:
    """The message when the user name (--user, $FBCLI_USER, the config or the OS) cannot be a NEW
    user name (a path separator or a control character: names.name_refusal) and the database does
    not already hold it (`db`: the open TaskDB; None before it is open: then only a database file
    that does not exist yet is known not to hold it). A name an older fbcli let in is kept, so its
    user keeps what it taught; the refusal says how such a user is renamed."""
    why = name_refusal(opts["user"])
    if why is None:
        return None
    if db is not None and db.user_name(opts["user"]) is not None:
        return None
    if db is None and _may_hold_users(opts["db"]):
        return None                      # said, if need be, once it is open (_session_on)
    lang = opts["lang"] if opts["lang"] in ("en", "es") else operator_lang(None)
    en, es = why
    name = visible(opts["user"])
    if lang == "es":
        where = "" if opts.get("user_from_option") else " (de $FBCLI_USER, la configuración o el sistema)"
        return (f"fbcli: {es}: «{name}»{where}. Ningún usuario de la base de datos se llama así; un usuario "
                f"que ya lleva ese nombre se renombra con: fbcli db rename-user NOMBRE NUEVO_NOMBRE")
    where = "" if opts.get("user_from_option") else " (from $FBCLI_USER, the config or the OS)"
    return (f"fbcli: {en}: '{name}'{where}. No user of the database has that name; a user who already "
            f"has one is renamed with: fbcli db rename-user NAME NEW_NAME")


def _may_hold_users(target: str | None) -> bool:
    """Whether the task database `target` (None: the default) may exist already: a URL, or a file there."""
    from taskdb import default_db_path   # lazy: the taskdb package, only for a name that needs it
    target = target or str(default_db_path())
    return "://" in target or os.path.exists(target)


def run(args) -> int:
    opts = resolve_options(args)
    refused = user_refused(opts)
    if refused is not None:
        print(refused, file=sys.stderr)
        return 2
    one_shot = bool(getattr(args, "commands", None))
    interactive = not (one_shot or args.json or args.voice or args.realtime) \
        and sys.stdin.isatty() and sys.stdout.isatty()
    if interactive:
        from fbcli.modes import repl       # lazy: prompt_toolkit and rich, for a terminal only
        at_prompt = threading.Event()      # the parser warms only while the REPL waits for a line
        notes = StartNotes(opts["lang"], sys.stderr)

        def build():
            try:
                return make_session(opts, warm=True, at_prompt=at_prompt, on_open=notes.opened)
            finally:
                notes.ended()
        deferred = repl.Deferred(build)
        try:
            return repl.run(deferred, opts, at_prompt=at_prompt, notes=notes)
        finally:
            if deferred.ready:
                try:
                    s = deferred.get()
                except FbcliError:
                    s = None
                if s is not None:
                    s.close()
                    s.db.close()
    try:
        session = make_session(opts, on_open=lambda db: say_migration_notes(db, opts["lang"], sys.stderr))
        if opts["gui"]:
            open_gui_now(session)
    except FbcliError as e:
        lang = opts["lang"] if opts["lang"] in ("en", "es") else "en"
        print(f"fbcli: {visible(e.message(lang))}", file=sys.stderr)
        return 2
    lines = given_lines(args.commands) if one_shot else script_lines(sys.stdin)
    try:
        if args.realtime:
            from fbcli.modes import realtime   # lazy: --realtime only
            return realtime.run(session, opts, args, sys.stdin, sys.stdout)
        if args.voice:                         # --voice --json: Turn JSON lines
            from fbcli.modes import voice      # lazy: the voice extra (pocketsphinx), --voice only
            return voice.run(session, {**opts, "json": bool(args.json)})
        if args.json:
            return json_mode.run(session, lines, sys.stdout, strict=args.strict)
        return text.run(session, lines, sys.stdout, output_style(opts), strict=args.strict)
    finally:
        session.close()
        session.db.close()
