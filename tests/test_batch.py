"""Piped scripts: echo, --strict, plain ASCII where the output cannot show Unicode."""
import pytest

pytestmark = pytest.mark.physical      # the PyBullet simulation is what these tests are about

SCRIPT = "put the cube in the middle of the table\nsideways please\na little more to the left\nOK\n"


def test_piped_script_goes_on_after_a_line_not_understood(run_fbcli):
    r = run_fbcli("--seed", "1", input=SCRIPT)
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("› ") == 4
    assert "✗" in r.stdout and "I will remember that" in r.stdout


def test_strict_stops_at_the_first_line_not_understood(run_fbcli):
    r = run_fbcli("--seed", "1", "--strict", input=SCRIPT)
    assert r.returncode == 1
    assert "› sideways please" in r.stdout and "a little more to the left" not in r.stdout


def test_plain_ascii_when_the_output_cannot_show_unicode(run_fbcli):
    r = run_fbcli("--seed", "1", input="put the cube in the middle of the table\nmore to the left\n",
                  env={"PYTHONIOENCODING": "ascii"})
    assert r.returncode == 0, r.stderr
    assert r.stdout.isascii()
    assert "> more to the left" in r.stdout and "+-----" in r.stdout and "^" in r.stdout


def test_quit_ends_the_script(run_fbcli):
    r = run_fbcli("--seed", "1", input="help\nquit\nput the cube in the middle of the table\n")
    assert r.returncode == 0
    assert "Bye." in r.stdout and "Task:" not in r.stdout


CMD = "put the cube in the middle of the table"


def test_one_shot_lines_print_what_the_same_piped_script_prints(run_fbcli, tmp_path):
    def db(name):
        return {"FBCLI_DB": str(tmp_path / f"{name}.sqlite3")}
    piped = run_fbcli("--seed", "2", input=f"{CMD}\na little more to the left\n", env=db("a"))
    once = run_fbcli("--seed", "2", "-c", CMD, "-c", "a little more to the left", input="", env=db("b"))
    assert once.returncode == 0, once.stderr
    assert once.stdout == piped.stdout
    do = run_fbcli("--seed", "2", "do", CMD, "a little more to the left", input="", env=db("c"))
    assert do.stdout == piped.stdout


def test_every_line_fits_the_width_and_wraps_between_words(run_fbcli):
    r = run_fbcli("--seed", "1", input=f"help\n{CMD}\nmuch more to the left\nshow parameters\n",
                  env={"COLUMNS": "60"})
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert max(len(x) for x in lines) <= 60
    assert not any(x.rstrip().endswith(("pl", "dispersi")) for x in lines)     # no word cut in two
    words = set(r.stdout.split())
    assert "pliers" in words and "dispersion" in words


def test_the_compact_screen_has_a_map_one_plot_and_what_to_do_next_last(run_fbcli):
    r = run_fbcli("--seed", "1", input=f"{CMD}\nmore slowly\n")
    first, second = r.stdout.split("\n› ")[0], r.stdout.split("\n› ")[1]
    assert "Top view" in first and "┌" in first and "C held" in first    # the map, the cube in the gripper
    assert first.count("0.00 └") == 1                                      # one plot, not five
    assert first.strip().splitlines()[-1].endswith("correct me, or say OK.")
    assert "Program:" not in first and first.count("✓") == 1             # steps folded to one line
    assert second.strip().splitlines()[-1].startswith("Say OK to keep this")
    assert "speed (accuracy): before" in second and "△" in second         # the old value is marked


def test_plots_all_none_and_verbose(run_fbcli):
    every = run_fbcli("--seed", "1", "--plots", "all", "--verbose", input=f"{CMD}\n")
    assert every.stdout.count("0.00 └") == 5 and "Program:" in every.stdout and "object at" in every.stdout
    none = run_fbcli("--seed", "1", "--plots", "none", input=f"{CMD}\n")
    assert "0.00 └" not in none.stdout and "Top view" not in none.stdout and "Holding" in none.stdout


def test_question_mark_is_help_and_clear_explains_itself(run_fbcli):
    r = run_fbcli("--seed", "1", input="?\nclear\n")
    assert "Commands:" in r.stdout and "Did you mean" not in r.stdout
    assert "clears the screen only at the interactive prompt" in r.stdout


def test_spanish_screen_labels_are_spanish(run_fbcli):
    r = run_fbcli("--seed", "1", input="coloca el cubo en el centro de la mesa\nmás despacio\n")
    out = r.stdout
    assert "Tarea: colocar el cubo en el centro de la mesa" in out and "pasos" in out and "Vista desde arriba" in out
    assert "(antes" in out and "centro" in out and "dispersión" in out
    for english in ("Task:", "(was", "centre ", "dispersion ", "before", "Top view"):
        assert english not in out


def test_option_mistakes_are_refused_with_the_right_usage(run_fbcli):
    r = run_fbcli("--rate", "5", input="")
    assert r.returncode == 2 and "--rate only applies with --realtime" in r.stderr
    r = run_fbcli("export", input="")
    assert r.returncode == 2 and "usage: fbcli export" in r.stderr and "--user" in r.stderr
    r = run_fbcli("listen", input="")
    assert r.returncode == 2 and "usage: fbcli listen" in r.stderr
    r = run_fbcli("--help", input="")
    assert "examples:" in r.stdout and "-c TEXT" in r.stdout
    r = run_fbcli("export", "--help", input="")
    assert "task database: a file or postgresql://" in " ".join(r.stdout.split())


def test_gui_without_a_display_fails_before_the_first_line(run_fbcli):
    r = run_fbcli("--gui", input=f"{CMD}\n", env={"DISPLAY": ""})
    assert r.returncode == 2 and "display" in r.stderr and r.stdout == ""


def test_show_history_is_a_table_that_fits_and_says_when_rows_are_left_out(run_fbcli):
    lines = [CMD] + ["a little more to the left", "a little more to the right"] * 11 + ["show history"]
    r = run_fbcli("--seed", "1", input="\n".join(lines) + "\n", env={"COLUMNS": "72"})
    out = r.stdout.split("› show history\n")[1]
    rows = out.strip().splitlines()
    assert rows[0] == "History:" and rows[1].split()[0] == "when" and "param" in rows[1]
    assert "cube→" in out and "position" in out
    assert all(len(x) <= 72 for x in rows)
    assert "(the last 20 events, the newest last" in out
    before_note = out[:out.index("(the last 20")].strip().splitlines()
    assert before_note[-1].rstrip().endswith("the right")   # the newest row, right above the note


def test_show_parameters_with_no_task_says_what_to_do(run_fbcli):
    r = run_fbcli(input="show parameters\nmuestra los parámetros\n")
    assert "no parameters to show yet" in r.stdout and "no hay parámetros que mostrar" in r.stdout
    assert "no task to correct" not in r.stdout


def test_listen_takes_files_as_arguments_and_names_a_missing_one_once(run_fbcli):
    r = run_fbcli("listen", "nosuch.wav", input="")
    assert r.returncode == 1 and r.stdout.strip() == "nosuch.wav: no such file"


WHOLE_SESSION = """help
ayuda
show parameters
put the screwdriver at the other end of the table
much more to the left
3 cm to the right
more slowly
much harder
sideways please
put the banana on the table
OK
show parameters
show program
show history
show progress
pick up the hammer
faster
undo
reset
reset all
undo
coloca el cubo en la caja
un poco más a la izquierda
más a la izquerda
muestra el historial
muestra los parámetros
vale
limpia
I am Somebody With A Very Long Name
quit
"""


@pytest.mark.parametrize("columns", [80, 60])
def test_a_whole_piped_session_fits_the_width(run_fbcli, columns):
    """Every line of a session with help, listings, history, progress, errors, reset and Spanish fits COLUMNS."""
    r = run_fbcli("--seed", "4", input=WHOLE_SESSION, env={"COLUMNS": str(columns)})
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert r.stdout.count("› ") == WHOLE_SESSION.count("\n")          # every line answered
    for needle in ("Commands:", "Parameters:", "History:", "✗", "Tarea: colocar", "Historial:", "Bye."):
        assert needle in r.stdout, needle
    wide = [(n, len(x), x) for n, x in enumerate(lines, 1) if len(x) > columns]
    assert not wide, wide[:3]


def test_an_internal_failure_is_one_line_in_the_operators_language_never_a_traceback(monkeypatch, capsys):
    """The front ends' last net (modes/common.safe_handle, the --realtime prompt): what fbcli itself
    failed at is said in the session's language (it was English only), control characters in the
    exception's text made visible, and a traceback only with FBCLI_DEBUG=1."""
    from fbcli.modes.common import safe_handle

    class Failing:
        def __init__(self, lang):
            self.lang = lang

        def language(self, intent_lang=None):
            return self.lang

        def handle(self, text, parsed=None):
            raise RuntimeError("boom\x1b[2J")

    monkeypatch.delenv("FBCLI_DEBUG", raising=False)
    es, en = safe_handle(Failing("es"), "hola"), safe_handle(Failing("en"), "hi")
    assert es.message == ("Error interno (RuntimeError: boom^[[2J): esa línea no se ha terminado. "
                          "FBCLI_DEBUG=1 muestra los detalles.") and not es.ok and es.lang == "es"
    assert en.message.startswith("Internal error (RuntimeError: boom^[[2J): that line was not finished.")
    assert "Traceback" not in capsys.readouterr().err
    monkeypatch.setenv("FBCLI_DEBUG", "1")
    safe_handle(Failing("en"), "hi")
    assert "Traceback" in capsys.readouterr().err


def test_json_strict_stops_where_text_strict_stops(run_fbcli):
    import json
    for mode in ((), ("--json",)):
        r = run_fbcli("--strict", *mode, input="blah\ngo home\n")
        assert r.returncode == 1, (mode, r.stdout)
        assert "go home" not in r.stdout and "rest pose" not in r.stdout
    r = run_fbcli("--strict", "--json", input="blah\ngo home\n")
    turns = [json.loads(line) for line in r.stdout.splitlines()]
    assert [t["input"] for t in turns] == ["blah"] and not turns[0]["ok"]


def test_json_input_is_as_typed_and_clear_is_answered_in_its_language(run_fbcli):
    import json
    r = run_fbcli("--json", "--strict", input="?\nclear\nlimpia\nhelp\n")
    assert r.returncode == 0, r.stdout
    q, clear, limpia, help_ = [json.loads(line) for line in r.stdout.splitlines()]
    assert q["input"] == "?" and q["expanded"] == "help" and q["ok"] and q["intent"]["action"] == "help"
    assert q["message"] == help_["message"] and "expanded" not in help_
    assert clear["ok"] and clear["input"] == "clear" and "interactive prompt" in clear["message"]
    assert limpia["ok"] and limpia["input"] == "limpia"
    assert "interactivo" in limpia["message"] and "understand" not in limpia["message"]
