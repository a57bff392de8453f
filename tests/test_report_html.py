"""`fbcli report --html`: one self-contained file that headless Chromium (Debian package chromium,
installed by `make test` when it can be) opens and draws: SVG plots in the DOM, and the series'
colours on a screenshot."""
from __future__ import annotations

import re
import shutil
import struct
import subprocess
import zlib
from pathlib import Path

import pytest

from fbcli.params import Triangular
from fbcli.report.html import COLOURS
from taskdb import TaskDB, args_key

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None, reason="chromium is not installed (make test installs the Debian package chromium "
                             "when it runs as root with apt-get; else: apt-get install chromium)")
MODEL = Triangular(0.5, 0.2, 0.2).to_dict()


def _teach(db, user, runs):
    """`runs`: corrections per execution; each execution ends with OK (one transaction each)."""
    key = args_key("cube", "table", "middle")
    for i, n in enumerate(runs):
        v = 0.2 + 0.1 * i
        for k in range(n):
            db.record(user, "store", key, "place.x", "position", "more to the left", None, v - k * 0.01,
                      v - (k + 1) * 0.01, None, dict(MODEL, left=0.2 / (i + k + 2), right=0.2 / (i + k + 2)))
        db.record(user, "store", key, "place.x", "approval", "OK", None, v - n * 0.01, v - n * 0.01, None,
                  dict(MODEL, left=0.2 / (i + n + 3), right=0.2 / (i + n + 3)))


@pytest.fixture
def report_file(tmp_path, run_fbcli):
    db = TaskDB.open(str(tmp_path / "taskdb.sqlite3"))
    _teach(db, "ana", [3, 2, 1, 0])
    _teach(db, "bob", [4, 1, 0])
    db.close()
    out = tmp_path / "report.html"
    p = run_fbcli("report", "--user", "ana", "--user", "bob", "--html", str(out))
    assert p.returncode == 0, p.stderr
    assert "written to" in p.stderr
    return out


@pytest.mark.physical
def test_the_html_needs_nothing_from_the_network(report_file):
    page = report_file.read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"<script(?![^>]*application/json)", page)          # no script that runs
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)    # nothing fetched
    assert page.count("<svg") == 2                # the learning curve and place.x's dispersion, both users
    assert "ana" in page and "bob" in page


def _chromium(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    profile = tmp_path / "chromium-profile"
    return subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                           "--disable-background-networking", "--disable-component-update", "--disable-sync",
                           f"--user-data-dir={profile}", *args], capture_output=True, text=True, timeout=120)


def _png_pixels(data: bytes) -> tuple[int, int, int, list[bytes]]:
    """(width, height, bytes per pixel, rows) of an 8-bit RGB/RGBA PNG, filters undone (RFC 2083)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6)
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


@pytest.mark.physical
@needs_chromium
def test_chromium_draws_the_plots(report_file, tmp_path):
    dom = _chromium(tmp_path, "--dump-dom", report_file.as_uri())
    assert dom.returncode == 0, dom.stderr[-2000:]
    assert dom.stdout.count("<svg") == 2
    assert dom.stdout.count('class="series"') == 2 * 2          # two users in each of the two plots
    assert dom.stdout.count('class="point"') == 2 * (4 + 3)
    shot = tmp_path / "shot.png"
    p = _chromium(tmp_path, f"--screenshot={shot}", "--window-size=900,1600", "--hide-scrollbars",
                  report_file.as_uri())
    assert p.returncode == 0 and shot.exists(), p.stderr[-2000:]
    w, h, bpp, rows = _png_pixels(shot.read_bytes())
    colours = {tuple(int(c[i:i + 2], 16) for i in (1, 3, 5)) for c in COLOURS[:2]}
    seen = {c: 0 for c in colours}
    for row in rows:
        for x in range(0, w * bpp, bpp):
            px = tuple(row[x:x + 3])
            if px in seen:
                seen[px] += 1
    assert all(n > 200 for n in seen.values()), seen           # both users' lines and points are painted
