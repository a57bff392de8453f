"""The command line's fast paths: --version, --help, and what they must not import."""
import json
import subprocess
import sys

from fbcli import __version__

HEAVY = ("pybullet", "scipy.stats", "prompt_toolkit")


def test_version(run_fbcli):
    r = run_fbcli("--version")
    assert r.returncode == 0
    assert r.stdout.strip() == f"fbcli {__version__}"


def test_help_lists_subcommands(run_fbcli):
    r = run_fbcli("--help")
    assert r.returncode == 0
    for word in ("parse", "export", "import", "listen", "--seed", "--json", "--model"):
        assert word in r.stdout


def _modules_after(args: list[str]) -> set[str]:
    code = ("import sys, json\nfrom fbcli.cli import main\n"
            "try:\n    main(%r)\nexcept SystemExit:\n    pass\n"
            "sys.stderr.write('\\nMODULES' + json.dumps(sorted(sys.modules)))\n") % (args,)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, input="")
    return set(json.loads(r.stderr.rsplit("MODULES", 1)[1]))


def test_version_and_help_import_nothing_heavy():
    for args in (["--version"], ["--help"]):
        mods = _modules_after(args)
        assert not [m for m in HEAVY if m in mods], args
