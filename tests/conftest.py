"""Shared fixtures: the checkout's fbcli run as a subprocess, with a clean environment."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def run_fbcli(tmp_path):
    """Run `python -m fbcli ARGS` with stdin `input`; the database and config live under tmp_path."""

    def run(*args: str, input: str | None = None, env: dict | None = None, timeout: float = 300):
        e = {k: v for k, v in os.environ.items() if not k.startswith("FBCLI_")}
        e.update({"FBCLI_DB": str(tmp_path / "taskdb.sqlite3"), "NO_COLOR": "1", "COLUMNS": "80",
                  "XDG_DATA_HOME": str(tmp_path / "data"), "XDG_CONFIG_HOME": str(tmp_path / "config"),
                  "XDG_CACHE_HOME": str(tmp_path / "cache"), "FBCLI_USER": "tester"})
        e.update(env or {})
        return subprocess.run([sys.executable, "-m", "fbcli", *args], input=input, capture_output=True,
                              text=True, env=e, timeout=timeout, cwd=tmp_path)

    return run
