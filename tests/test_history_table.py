"""`show history` fits the width and loses nothing: at 80 columns it cut the object/place column
("hammer→table …", the region gone); now a column too wide wraps inside itself (the region as one
unit), and a width too narrow for the columns gives one record a row. Every line fits, piped or not."""
from __future__ import annotations

import re

import pytest

from fbcli.render import Style, render_turn, table_lines
from fbcli.turn import TABLE_KEEP

LINES = ("put the hammer at the other end of the table", "a little more to the left", "much more slowly", "OK",
         "put the pliers on the left of the table", "a tiny bit further", "show history")


@pytest.fixture
def session(fake_session):
    return fake_session(seed=5)


def _history(session):
    for line in LINES:
        t = session.handle(line)
        assert t.ok, t.message
    return t


def _words(text: str) -> list[str]:
    return text.replace(TABLE_KEEP, " ").split()


@pytest.mark.parametrize("width", [80, 72])
def test_at_80_columns_the_history_is_a_table_with_every_cell_whole(session, width):
    t = _history(session)
    shown = render_turn(t, Style(width=width, plots="none"))
    assert all(len(x) <= width for x in shown) and not any("…" in x for x in shown)
    assert shown[1].split() == ["when", "object/place", "param", "event", "before→after", "said"]
    text = "\n".join(shown)
    assert "(far end)" in text and "hammer→table" in text and "pliers→table" in text and "(left)" in text
    assert sorted(_words(text)) == sorted(_words(" ".join(["History:", *(" ".join(r) for r in t.table)])))
    said = [x for x in shown if "a little more to" in x]
    assert said and "the left" in text                  # the utterance wraps in its own column


@pytest.mark.parametrize("width", [50, 36])
def test_narrower_than_its_columns_each_row_is_a_record_and_nothing_is_lost(session, width):
    t = _history(session)
    shown = render_turn(t, Style(width=width, plots="none"))
    assert all(len(x) <= width for x in shown) and not any("…" in x for x in shown)
    text = " ".join(shown)
    for row in t.table[1:]:                            # every cell, in order, of every row
        cells = [re.escape(" ".join(_words(c))) for c in row if c]
        assert re.search(r"\s+·\s+".join(cells).replace(r"\ ", r"\s+"), text), row


def test_ascii_output_lays_the_table_out_as_it_is_shown(session):
    t = _history(session)
    shown = render_turn(t, Style(width=80, ascii=True, plots="none"))
    assert "hammer->table" in "\n".join(shown) and all(len(x) <= 80 for x in shown)


def test_a_table_keeps_its_single_line_rows_when_they_fit():
    rows = (("a", "bb", "said"), ("1", "22", "x y z"))
    assert table_lines(rows, 80) == ["  a  bb  said", "  1  22  x y z"]
    assert table_lines((("h", "t"), ("x", "far" + TABLE_KEEP + "end")), 80) == ["  h  t", "  x  far end"]
