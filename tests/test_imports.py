"""What the command line's fast paths load and do: `fbcli --help`, `--version` and `fbcli parse`
import nothing heavy (no pybullet, scipy.stats, prompt_toolkit) and compile nothing they do not use
(usage.py's Spanish error rules: only on a Spanish usage error)."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest
from cache_home import shared_cache_home

HEAVY = ("pybullet", "scipy.stats", "prompt_toolkit")

PROBE = """import sys, json
from fbcli.cli import main
try:
    main(%r)
except SystemExit:
    pass
usage = sys.modules.get("fbcli.usage")
sys.stderr.write("\\nPROBE" + json.dumps({"modules": sorted(sys.modules),
                                          "rules": usage._spanish_rules.cache_info().misses if usage else 0}))
"""


def _after(args: list[str]) -> dict:
    """`fbcli.cli.main(args)` in a fresh interpreter (the run's grammar cache): the modules it
    loaded ("modules") and how often it compiled the Spanish usage rules ("rules"); its stderr."""
    r = subprocess.run([sys.executable, "-c", PROBE % (args,)], capture_output=True, text=True, input="",
                       env={**os.environ, "XDG_CACHE_HOME": shared_cache_home()})
    err, probe = r.stderr.rsplit("PROBE", 1)
    return {**json.loads(probe), "stderr": err}


@pytest.mark.parametrize("args", [["--version"], ["--help"], ["--lang", "es", "--help"],
                                  ["parse", "--json", "un poco más a la izquierda"],
                                  ["--lang", "es", "parse", "xyzzy"]])
def test_the_fast_paths_import_nothing_heavy_and_compile_no_usage_rules(args):
    seen = _after(args)
    assert not [m for m in HEAVY if m in seen["modules"]], args
    assert seen["rules"] == 0, args
    if "parse" in args:
        assert "fbcli.language.parser" in seen["modules"]            # it really parsed


def test_a_spanish_usage_error_compiles_the_rules_once():
    seen = _after(["--lang", "es", "--model", "xx"])
    assert "argumento --model: valor no válido: 'xx' (elige entre" in seen["stderr"]
    assert seen["rules"] == 1
