"""`fbcli --json` as a coprocess, one turn at a time, so a test can act on the database between turns."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from cache_home import shared_cache_home


def start(tmp_path: Path, db: str, *args: str) -> subprocess.Popen:
    """fbcli --db DB --json --seed 3 --user ana ARGS, its data and config under tmp_path
    (the grammar's tables: the run's shared cache home)."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
    env.update({"XDG_DATA_HOME": str(tmp_path / "data"), "XDG_CONFIG_HOME": str(tmp_path / "config"),
                "XDG_CACHE_HOME": shared_cache_home()})
    return subprocess.Popen([sys.executable, "-m", "fbcli", "--db", db, "--json", "--seed", "3", "--user", "ana",
                             *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env, cwd=tmp_path)


def say(p: subprocess.Popen, line: str) -> dict:
    """Send one utterance; its Turn JSON."""
    p.stdin.write(line + "\n")
    p.stdin.flush()
    return json.loads(p.stdout.readline())
