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
    assert "Bye." in r.stdout and "Task: store" not in r.stdout
