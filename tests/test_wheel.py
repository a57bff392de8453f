"""The built wheel works outside the checkout: grammar found with importlib.resources, console script runs."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.slow
def test_wheel_installs_and_parses_outside_the_checkout(tmp_path):
    dist = tmp_path / "dist"
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps",
                            "-q", "-w", str(dist), str(ROOT)], capture_output=True, text=True, cwd=tmp_path)
    assert build.returncode == 0, build.stderr[-2000:]
    (wheel,) = dist.glob("fbcli-*.whl")
    target = tmp_path / "site"
    inst = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(target),
                           str(wheel)], capture_output=True, text=True, cwd=tmp_path)
    assert inst.returncode == 0, inst.stderr[-2000:]
    assert (target / "grammars" / "spanish_english.lark").is_file()
    assert (target / "fbcli" / "voice" / "data" / "en-us.mllr").is_file()   # the en-us model's MLLR transform

    work = tmp_path / "elsewhere"
    work.mkdir()
    # The wheel first on the path, then the test venv's site-packages for the dependencies;
    # the checkout is not on it (cwd is elsewhere, and no editable-install path is inherited).
    deps = [p for p in sys.path if p.endswith("site-packages")]
    env = {"PATH": os.environ.get("PATH", ""), "PYTHONPATH": os.pathsep.join([str(target), *deps]),
           "PYTHONNOUSERSITE": "1", "XDG_CACHE_HOME": str(tmp_path / "cache"), "HOME": str(tmp_path)}
    script = [sys.executable, "-I", "-c",
              "import sys; sys.path[:0] = %r; from fbcli.cli import main; sys.exit(main())"
              % ([str(target), *deps],)]
    where = subprocess.run(script[:3] + ["import sys; sys.path[:0] = %r; import fbcli, grammars; "
                                         "print(fbcli.__file__); print(list(grammars.__path__)[0])"
                                         % ([str(target), *deps],)],
                           capture_output=True, text=True, cwd=work, env=env)
    assert where.returncode == 0, where.stderr
    assert all(line.startswith(str(target)) for line in where.stdout.split()), where.stdout

    version = subprocess.run(script + ["--version"], capture_output=True, text=True, cwd=work, env=env)
    assert version.returncode == 0 and version.stdout.startswith("fbcli "), version.stderr
    r = subprocess.run(script + ["parse", "--json", "un poco más a la izquierda"], capture_output=True,
                       text=True, cwd=work, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    assert got["ok"] and got["intent"]["axis"] == "x" and got["intent"]["level"] == 2
    assert got["intent"]["lang"] == "es"

    console = target / "bin" / "fbcli"
    if console.exists():   # pip --target writes the console script too: it must run the wheel's fbcli
        c = subprocess.run([sys.executable, str(console), "--version"], capture_output=True, text=True,
                           cwd=work, env=env)
        assert c.returncode == 0 and c.stdout.startswith("fbcli ")
