"""Command line: argument parsing and dispatch to the front ends (imports them lazily)."""
from __future__ import annotations

import argparse
import os
import sys

from fbcli import __version__
from fbcli.domain import FAMILIES
from fbcli.errors import FbcliError
from fbcli.lang import command_line_lang
from fbcli.private import UMASK
from fbcli.sanitise import visible
from fbcli.usage import Parser

DESCRIPTION = ("Teach a simulated PA-10 robot arm by talking to it: commands, imprecise corrections\n"
               "('a little more to the left', 'más despacio') and approvals, in English and Spanish.\n"
               "With no subcommand: the prompt on a terminal (fbcli repl --help), else a piped script.")
DESCRIPTION_ES = ("Enseña a un brazo robot PA-10 simulado hablándole: órdenes, correcciones imprecisas\n"
                  "(«un poco más a la izquierda», «a little more to the left») y aprobaciones, en español\n"
                  "y en inglés. Sin subcomando: el modo interactivo en un terminal (fbcli repl --help); si\n"
                  "no, un guion por tubería.")


#: --db's help, the same on every sub-command that takes it (each opens the database the same way)
DB_HELP = ("task database: a file or postgresql://user@host:port/dbname "
           "(default: $FBCLI_DB, else the config's db, else the user data dir)",
           "base de datos de tareas: un archivo o postgresql://usuario@host:puerto/base "
           "(por defecto: $FBCLI_DB, si no la db de la configuración, si no el directorio "
           "de datos del usuario)")

#: --seed takes what numpy's generator takes: a whole number 0 <= seed < 2**63.
MAX_SEED = 2**63 - 1


def _bad(lang: str, en: str, es: str) -> argparse.ArgumentTypeError:
    return argparse.ArgumentTypeError(es if lang == "es" else en)


def seed_arg(lang: str = "en"):
    """--seed's check: a non-negative whole number (argparse turns the error into a usage error)."""
    def check(text: str) -> int:
        try:
            n = int(text.strip(), 10)
        except ValueError:
            n = -1
        if not 0 <= n <= MAX_SEED:
            raise _bad(lang, f"must be a whole number from 0 to {MAX_SEED}, not {visible(text)!r}",
                       f"debe ser un número entero de 0 a {MAX_SEED}, no «{visible(text)}»")
        return n
    check.__name__ = "seed"
    return check


#: what each name_arg checks, as its messages call it
NAMES = {"user": ("the user name", "el nombre de usuario"), "new_name": ("the new name", "el nombre nuevo"),
         "db": ("the database path", "la ruta de la base de datos"), "config": ("the config path", "la ruta de la configuración"),
         "output": ("the output path", "la ruta de salida"), "file": ("the file name", "el nombre del archivo")}


def name_arg(what: str, lang: str = "en", text_only: bool = False, positional: bool = False,
             new_user: bool = False, refuse: bool = True):
    """A --user / --db value (`what`: a key of NAMES): refused when empty or blank (it would
    silently mean the default); `text_only` (a user name): also when it is not valid UTF-8 (a path
    may be any bytes); `positional`: an argument, not an option (no default to fall back to);
    `new_user` (a name a user may be given): NFKC-folded ("ｔｅａｃｈ" is "teach") and refused when
    it holds a path separator or a control character (taskdb.names.name_refusal) unless not `refuse`
    (--user: a name the database already holds is its user's; fbcli/frontend.py's user_refused)."""
    en, es = NAMES[what]

    def check(text: str) -> str:
        if "\x00" in text:
            raise _bad(lang, f"{en} must not contain NUL", f"{es} no puede contener NUL")
        if not text.strip():
            if positional:                             # no option to leave out: the name itself is missing
                raise _bad(lang, f"{en} must not be empty", f"{es} no puede estar vacío")
            raise _bad(lang, f"{en} must not be empty (leave the option out for the default)",
                       f"{es} no puede estar vacío (omite la opción para el valor por defecto)")
        if text_only and as_text(text) != text:
            shown = visible(as_text(text))
            raise _bad(lang, f"{en} is not valid UTF-8 text: {shown!r}", f"{es} no es texto UTF-8 válido: «{shown}»")
        if new_user:
            from taskdb.names import entered_name, name_refusal   # lazy: the taskdb package, only when a name is given
            text = entered_name(text)
            why = name_refusal(text) if refuse else None
            if why is not None:
                raise _bad(lang, f"{why[0]}: '{visible(text)}'", f"{why[1]}: «{visible(text)}»")
        return text
    check.__name__ = what          # argparse names the type in its messages
    return check


def as_text(arg: str) -> str:
    """A command-line argument as text: bytes that are not UTF-8 (which Python keeps as lone
    surrogates) become U+FFFD, as in lines read from stdin; Turn and Intent JSON stay valid UTF-8.
    The `type` of every argument that is text (said, matched or shown), not a path."""
    return arg.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def rate_arg(lang: str = "en"):
    """--rate's check: a finite positive factor of real time, at most 1000."""
    def check(text: str) -> float:
        try:
            r = float(text)
        except ValueError:
            r = float("nan")
        if not 0 < r <= 1000:
            raise _bad(lang, f"must be a number above 0 and at most 1000, not {visible(text)!r}",
                       f"debe ser un número mayor que 0 y como mucho 1000, no «{visible(text)}»")
        return r
    check.__name__ = "rate"
    return check


NOT_INTERACTIVE = ("--json", "--strict", "--voice", "--realtime", "--rate", "--command")
NOT_TYPED = ("--voice", "--realtime", "--rate", "--command")       # `do` says typed lines, as -c


def _session_options(p: Parser, *, on_a_subcommand: bool = False, leave_out: tuple = NOT_INTERACTIVE) -> None:
    """The options of a session. `on_a_subcommand` (fbcli repl, do): all but those in `leave_out`,
    and none set unless given there (what was given before the subcommand stays)."""
    t, lang = p.t, p.lang

    def add(*names, **kw):
        if on_a_subcommand:
            if any(n in leave_out for n in names):
                return
            kw["default"] = argparse.SUPPRESS
        p.add_argument(*names, **kw)
    add("--user", default=None, type=name_arg("user", lang, text_only=True, new_user=True, refuse=False), metavar=t("USER", "USUARIO"),
                   help=t("who is teaching (default: $FBCLI_USER, else the OS user)",
                          "quién enseña (por defecto: $FBCLI_USER, si no el usuario del sistema)"))
    add("--db", default=None, type=name_arg("db", lang), help=t(*DB_HELP))
    add("--model", choices=FAMILIES, default=None,
                   help=t("family for new parameters", "familia de los parámetros nuevos"))
    add("--rules", choices=("adaptive", "paper"), default=None,
                   help=t("update rules: adaptive (floor, re-widening) or the paper's, literally",
                          "reglas de actualización: adaptive (suelo, re-ensanchado) o las del artículo, al pie de la letra"))
    add("--no-shared-priors", dest="shared_priors", action="store_false", default=None,
                   help=t("a new user's first models come from the library only, not from what other "
                          "users of the same database taught",
                          "los primeros modelos de un usuario nuevo salen solo de la biblioteca, no de lo que "
                          "enseñaron otros usuarios de la misma base de datos"))
    add("--seed", type=seed_arg(lang), default=None, metavar=t("SEED", "SEMILLA"),
                   help=t("seed for sampling and simulation", "semilla del muestreo y de la simulación"))
    add("--json", action="store_true",
                   help=t("one Turn JSON object per input line", "un objeto JSON Turn por línea de entrada"))
    add("--lang", choices=("auto", "en", "es"), default=None,
                   help=t("language of messages (auto: each utterance's; this help: the locale's)",
                          "idioma de los mensajes (auto: el de cada frase; esta ayuda: el del entorno)"))
    add("--gui", action="store_true",
                   help=t("open PyBullet's GUI (needs a display)", "abre la ventana de PyBullet (necesita pantalla)"))
    add("--strict", action="store_true",
                   help=t("piped input: stop at the first line not understood",
                          "entrada por tubería: para en la primera línea que no se entienda"))
    add("--config", default=None, type=name_arg("config", lang),
                   help=t("config file (default: $FBCLI_CONFIG, else the user config dir)",
                          "archivo de configuración (por defecto: $FBCLI_CONFIG, si no el directorio de "
                          "configuración del usuario)"))
    add("--voice", action="store_true",
                   help=t("push-to-talk speech input (extra 'voice')", "entrada de voz pulsando para hablar (extra «voice»)"))
    add("--realtime", action="store_true",
                   help=t("run the simulation against the wall clock", "la simulación corre al ritmo del reloj"))
    add("--rate", type=rate_arg(lang), default=None, metavar=t("RATE", "RITMO"),
                   help=t("with --realtime: speed as a multiple of real time (default 1)",
                          "con --realtime: velocidad en múltiplos del tiempo real (por defecto 1)"))
    add("--plots", choices=("all", "changed", "none"), default=None,
                   help=t("plots after a turn: every parameter, the one that matters (default), or none",
                          "gráficos tras cada turno: todos los parámetros, el que importa (por defecto) o ninguno"))
    add("--verbose", action="store_true",
                   help=t("show the program and every step in full", "muestra el programa y cada paso completos"))
    add("-c", "--command", dest="commands", action="append", default=None, type=as_text,
                   metavar=t("TEXT", "TEXTO"),
                   help=t("say TEXT and exit (repeatable: -c 'put the cube on the shelf' -c OK)",
                          "dice TEXTO y termina (repetible: -c \"pon el cubo en la estantería\" -c vale)"))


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
EXAMPLES_ES = """ejemplos:
  fbcli --lang es                         habla con el brazo en el modo interactivo (ayuda o ? dice lo que entiende)
  fbcli --user ana --seed 1 < guion.fb    un guion por tubería, una frase por línea
  fbcli -c "pon el cubo en la estantería" -c vale
                                          de una vez: dice estas líneas, muestra las respuestas y termina
  fbcli --json < guion.fb                 un objeto JSON Turn por línea, para otros programas
  fbcli --realtime                        corrige el brazo mientras se mueve
  fbcli parse "un poco más a la izquierda"
  fbcli export --user ana -o ana.json     y luego: fbcli import ana.json
  fbcli listen a.wav b.wav                reconoce archivos de voz (extra «voice»)
"""


REPL_HELP = """Talk to the arm at a prompt: a command ("put the cube on the shelf"), then corrections
("a little more to the left", "more slowly") until you say OK. Plain `fbcli` does the same; with
its input piped it reads a script, one utterance a line.

At the prompt: Tab completes what the grammar takes next, Up recalls what was understood,
"help" or ? lists what it understands, "show program|parameters|history|progress" shows them,
Ctrl-C stops the arm (twice within a second quits), Ctrl-D or "quit" says goodbye."""
REPL_HELP_ES = """Habla con el brazo en el modo interactivo: una orden («pon el cubo en la estantería») y luego
correcciones («un poco más a la izquierda», «más despacio») hasta que digas vale. `fbcli` a secas
hace lo mismo; con la entrada por tubería lee un guion, una frase por línea.

En el modo interactivo: Tab completa lo que la gramática acepta después, Arriba recupera lo entendido,
«ayuda» o ? dice lo que entiende, «muestra el programa|los parámetros|el historial|el progreso»
los muestra, Ctrl-C para el brazo (dos veces en un segundo, sale), Ctrl-D o «salir» se despide."""


def build_parser(lang: str = "en") -> Parser:
    """The command line's parser, its help and usage errors in `lang` ("en" | "es")."""
    p = Parser(prog="fbcli", lang=lang, description=DESCRIPTION_ES if lang == "es" else DESCRIPTION,
               epilog=EXAMPLES_ES if lang == "es" else EXAMPLES)
    t = p.t
    p.add_argument("--version", action="version", version=f"fbcli {__version__}",
                   help=t("show fbcli's version and exit", "muestra la versión de fbcli y termina"))
    _session_options(p)
    sub = p.add_subparsers(dest="command", metavar="{repl,parse,do,export,import,listen,report,db}")
    db_help = t(*DB_HELP)

    sp = sub.add_parser("parse", help=t("parse utterances only (no robot, no database)",
                                        "solo analiza frases (sin robot ni base de datos)"),
                        description=t("Parse utterances and print what they mean; nothing moves, nothing is stored.",
                                      "Analiza frases y muestra lo que significan; nada se mueve, nada se guarda."))
    sp.add_argument("--json", action="store_true", dest="json",
                    help=t("Intent JSON, one object per line", "JSON Intent, un objeto por línea"))
    sp.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS,
                    help=t("language of what is not understood (default: each utterance's)",
                           "idioma de lo que no se entiende (por defecto: el de cada frase)"))
    sp.add_argument("utterances", nargs="*", type=as_text, metavar=t("utterances", "frases"), help=t("utterances (default: one a line from stdin)",
                                                    "frases (por defecto: una por línea de la entrada)"))

    rq = sub.add_parser("repl", help=t("talk to the arm at a prompt (what fbcli does with no subcommand)",
                                       "habla con el brazo en el modo interactivo (lo que hace fbcli sin subcomando)"),
                        description=t(REPL_HELP, REPL_HELP_ES))
    _session_options(rq, on_a_subcommand=True)

    dp = sub.add_parser("do", help=t("say the utterances given and exit (like -c)",
                                     "dice las frases dadas y termina (como -c)"),
                        description=t("Say each utterance in turn, print the answers as a piped script would, exit.",
                                      "Dice cada frase por turno, muestra las respuestas como un guion por tubería "
                                      "y termina."))
    dp.add_argument("utterances", nargs="+", type=as_text, metavar=t("utterances", "frases"), help=t("utterances, e.g. 'put the cube on the shelf' OK",
                                                    "frases, p. ej. \"pon el cubo en la estantería\" vale"))
    _session_options(dp, on_a_subcommand=True, leave_out=NOT_TYPED)     # `fbcli do "…" --db x` as `fbcli --db x do "…"`

    ep = sub.add_parser("export", help=t("JSON of a user's learned parameters and events",
                                         "JSON de los parámetros aprendidos y los eventos de un usuario"),
                        description=t("Write a user's learned parameters and events as JSON (read back by import).",
                                      "Escribe en JSON los parámetros aprendidos y los eventos de un usuario "
                                      "(import los lee)."))
    ep.add_argument("--user", default=argparse.SUPPRESS, type=name_arg("user", lang, text_only=True),
                    metavar=t("USER", "USUARIO"),
                    help=t("whose parameters (required)", "de quién son los parámetros (obligatorio)"))
    ep.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("db", lang), help=db_help)
    ep.add_argument("-o", "--output", default="-", type=name_arg("output", lang), metavar=t("OUTPUT", "SALIDA"),
                    help=t("file to write (default: stdout)", "archivo que escribir (por defecto: la salida)"))
    ep.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS,
                    help=t("language of its messages", "idioma de sus mensajes"))

    ip = sub.add_parser("import", help=t("read back a file written by export", "lee un archivo escrito por export"),
                        description=t("Merge a file written by `fbcli export` into the task database.",
                                      "Une a la base de datos de tareas un archivo escrito por `fbcli export`."))
    ip.add_argument("file", type=name_arg("file", lang, positional=True), metavar=t("file", "archivo"),
                    help=t("the JSON file written by export", "el archivo JSON escrito por export"))
    ip.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("db", lang), help=db_help)
    ip.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS,
                    help=t("language of its messages", "idioma de sus mensajes"))

    rp = sub.add_parser("report", help=t("learning curves: corrections and dispersion per execution, per user and task",
                                         "curvas de aprendizaje: correcciones y dispersión por ejecución, por "
                                         "usuario y tarea"),
                        description=t("How fast each operator taught each task, from the event log (the database "
                                      "is only read): per user and task key, the corrections of each execution and "
                                      "the dispersion of each parameter after it, as tables and plots; --json and "
                                      "--html for other programs and a browser.",
                                      "Lo rápido que cada operador enseñó cada tarea, a partir del registro de "
                                      "eventos (la base de datos solo se lee): por usuario y tarea, las correcciones "
                                      "de cada ejecución y la dispersión de cada parámetro después, en tablas y "
                                      "gráficas; --json y --html para otros programas y un navegador."))
    rp.add_argument("--user", action="append", dest="users", metavar="U", type=name_arg("user", lang, text_only=True),
                    help=t("only this user (repeat for several, side by side; default: everyone)",
                           "solo este usuario (repite para varios, uno al lado de otro; por defecto: todos)"))
    rp.add_argument("--task", default=None, type=as_text, metavar="T",
                    help=t("only this task (store, pick, give, press, home)", "solo esta tarea (store, pick, give, press, home)"))
    rp.add_argument("--since", default=None, type=as_text, metavar=t("DATE", "FECHA"),
                    help=t("only events from DATE (YYYY-MM-DD[ HH:MM])", "solo eventos desde FECHA (AAAA-MM-DD[ HH:MM])"))
    rp.add_argument("--json", action="store_true", dest="json",
                    help=t("one JSON document (docs/interfaces.md)", "un documento JSON (docs/interfaces.md)"))
    rp.add_argument("--html", default=None, metavar=t("FILE", "ARCHIVO"), type=name_arg("output", lang),
                    help=t("write a self-contained HTML report to FILE", "escribe en ARCHIVO un informe HTML autónomo"))
    rp.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("db", lang), help=db_help)
    rp.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS,
                    help=t("language of the report", "idioma del informe"))

    dp = sub.add_parser("db", help=t("the task database: check its health, or create / upgrade its schema",
                                     "la base de datos de tareas: comprueba su salud, o crea / actualiza su esquema"))
    dp.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("db", lang), help=db_help)   # `fbcli db --db x check`
    dp.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS,
                    help=t("language of its messages", "idioma de sus mensajes"))
    dsub = dp.add_subparsers(dest="action", metavar="{check,migrate,rename-user}", required=True)
    dc = dsub.add_parser("check", help=t("schema version, counts, integrity, learned == replay of the log",
                                         "versión del esquema, recuentos, integridad, lo aprendido == el registro "
                                         "reproducido"),
                         description=t("Check the task database without changing it: the engine's own integrity "
                                       "check, the schema version, the rows of each table, and that what is learned "
                                       "is what replaying the event log gives. Exit status 0: sound; 1: a problem "
                                       "found; 2: not readable as a task database.",
                                       "Comprueba la base de datos de tareas sin cambiarla: la comprobación de "
                                       "integridad del propio motor, la versión del esquema, las filas de cada tabla "
                                       "y que lo aprendido sea lo que da reproducir el registro de eventos. Estado de "
                                       "salida 0: sana; 1: hay un problema; 2: no se puede leer como base de datos "
                                       "de tareas."))
    dc.add_argument("--json", action="store_true", dest="json", help=t("one JSON object", "un objeto JSON"))
    dm = dsub.add_parser("migrate", help=t("create the schema, or bring an older database to this fbcli's",
                                           "crea el esquema, o lleva una base de datos anterior al de este fbcli"),
                         description=t("Create the task database's schema, or bring an older database to this "
                                       "fbcli's version, in one transaction (a session, export or import does "
                                       "the same when it opens the database).",
                                       "Crea el esquema de la base de datos de tareas, o lleva una base de datos "
                                       "anterior a la versión de este fbcli, en una transacción (una sesión, una "
                                       "exportación o una importación hacen lo mismo al abrirla)."))
    dr = dsub.add_parser("rename-user", help=t("give a user another name (what it taught stays its own)",
                                               "da otro nombre a un usuario (lo que enseñó sigue siendo suyo)"),
                         description=t("Give user NAME the name NEW_NAME: e.g. one of two users kept apart "
                                       "because their names differ only in case or accents.",
                                       "Da al usuario NOMBRE el nombre NUEVO_NOMBRE: p. ej. a uno de dos usuarios "
                                       "separados porque sus nombres solo difieren en mayúsculas o acentos."))
    dr.add_argument("name", metavar=t("NAME", "NOMBRE"), type=name_arg("user", lang, text_only=True, positional=True),
                    help=t("the user's name now", "el nombre del usuario ahora"))
    dr.add_argument("new_name", metavar=t("NEW_NAME", "NUEVO_NOMBRE"), type=name_arg("new_name", lang, text_only=True, positional=True, new_user=True),
                    help=t("the name to give", "el nombre que darle"))
    for d in (dc, dm, dr):
        d.add_argument("--db", default=argparse.SUPPRESS, type=name_arg("db", lang), help=db_help)
        d.add_argument("--lang", choices=("auto", "en", "es"), default=argparse.SUPPRESS,
                       help=t("language of messages", "idioma de los mensajes"))

    lp = sub.add_parser("listen", help=t("recognise and parse speech from WAV files (extra 'voice')",
                                         "reconoce y analiza voz de archivos WAV (extra «voice»)"),
                        description=t("Recognise each WAV file (16 kHz mono is best) and print what was understood.",
                                      "Reconoce cada archivo WAV (mejor 16 kHz mono) y muestra lo que se entendió."))
    wav = t("FILE", "ARCHIVO")
    lp.add_argument("files", nargs="*", metavar=wav, help=t("WAV files", "archivos WAV"))
    lp.add_argument("--wav", nargs="+", default=[], metavar=wav,
                    help=t("WAV files (the same as FILE ...)", "archivos WAV (lo mismo que ARCHIVO ...)"))
    lp.add_argument("--json", action="store_true", dest="json",
                    help=t("one JSON object per file", "un objeto JSON por archivo"))
    lp.add_argument("--lang", choices=("en", "es"), default="en", help=t("the language spoken", "el idioma hablado"))
    p._fbcli_sub = {"export": ep, "listen": lp}
    return p


def check_options(parser: Parser, args) -> None:
    """Option combinations that cannot work are refused before anything starts."""
    subs, t = getattr(parser, "_fbcli_sub", {}), parser.t
    if args.command == "export" and not args.user:
        subs["export"].error(t("export needs --user NAME", "export necesita --user NOMBRE"))
    if args.command == "listen":
        args.wav = list(args.files) + list(args.wav)
        if not args.wav:
            subs["listen"].error(t("listen needs one or more WAV files: fbcli listen a.wav b.wav",
                                   "listen necesita uno o más archivos WAV: fbcli listen a.wav b.wav"))
    if args.rate is not None and not args.realtime:
        parser.error(t("--rate only applies with --realtime", "--rate solo vale con --realtime"))
    if args.rate is None:
        args.rate = 1.0
    if args.commands and args.command is not None:
        parser.error(t("-c cannot be combined with a subcommand", "-c no se puede combinar con un subcomando"))
    if args.command == "do":
        args.commands = list(args.utterances)
    if args.commands and (args.realtime or args.voice):
        parser.error(t("-c and do take typed lines; --realtime and --voice read their own input",
                       "-c y do toman líneas escritas; --realtime y --voice leen su propia entrada"))


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    lang = command_line_lang(argv)
    parser = build_parser(lang)
    args = parser.parse_args(argv)
    os.umask(UMASK)          # what fbcli creates (database, history, caches, exports) is the user's alone
    if sys.stdin is not None and not sys.stdin.isatty() and hasattr(sys.stdin, "reconfigure"):
        sys.stdin.reconfigure(encoding="utf-8", errors="replace")     # scripts are UTF-8 whatever the locale
    check_options(parser, args)
    try:   # lazy: each sub-command's modules load only when it runs (--help, parse: no pybullet/scipy.stats)
        if args.command == "parse":             # (it says what to type when stdin is a terminal)
            from fbcli import parse_cmd
            return parse_cmd.run(args.utterances, as_json=args.json, lang=args.lang)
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
            print(f"fbcli: {visible(exc.message(lang))}", file=sys.stderr)
            return 2
        if os.environ.get("FBCLI_DEBUG"):
            raise
        print("fbcli: " + parser.t("internal error", "error interno") + f": {type(exc).__name__}: {visible(exc)} "
              + parser.t("(set FBCLI_DEBUG=1 for details)", "(FBCLI_DEBUG=1 da los detalles)"), file=sys.stderr)
        return 3
