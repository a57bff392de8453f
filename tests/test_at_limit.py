"""One test of "at the limit" for both feedbacks (dialogue.at_limit): a position within
planning.MIN_MOVE of its place's edge and a speed or force at its range's edge are refused the
same way — nothing moves, nothing is learned — with the messages each has always said."""
from __future__ import annotations

import pytest

from fbcli import planning
from fbcli.dialogue import Session, at_limit
from fbcli.params import ParamSpec


@pytest.fixture
def session(fake_session):
    return fake_session(shared_priors=True)


def test_a_length_is_at_its_limit_with_less_than_min_move_of_room():
    spec = ParamSpec("place.x", -0.1, 0.4, "m")                 # 0.5 m: 1 mm is 0.002 normalised
    room = planning.MIN_MOVE / 0.5
    assert at_limit(spec, 1.0, +1) and at_limit(spec, 1.0 - room * 0.9, +1)
    assert not at_limit(spec, 1.0 - room * 1.1, +1) and not at_limit(spec, 1.0, -1)
    assert at_limit(spec, room * 0.5, -1) and not at_limit(spec, room * 0.5, +1)


def test_any_other_parameter_is_at_its_limit_at_the_edge_itself():
    spec = ParamSpec("force", 2.0, 40.0, "N")
    assert at_limit(spec, 1.0, +1) and at_limit(spec, 0.0, -1)
    assert not at_limit(spec, 0.999, +1) and not at_limit(spec, 1.0, -1)


def test_a_position_less_than_a_millimetre_from_the_edge_is_refused_like_one_at_it(session):
    """It moved 0.3 mm and logged it: only a correction that had to stop at the edge was refused."""
    assert session.handle("give me the cube").ok
    assert session.handle("1 m to the right").ok
    assert session.handle("0.4 mm to the left").ok              # 0.4 mm of room now
    events = len(session.db.history("ana", None, limit=100))
    values = dict(session.run.values)
    for text, said in (("0.3 mm to the right", "The cube is at the edge of the hand-over point already "
                        "(place x +0.150 m): it cannot go further that way. Nothing moved and nothing was learned."),
                       ("0,3 mm más a la derecha", "Ya está el cubo en el borde del punto de entrega (la x del "
                        "lugar en +0,150 m): no puede ir más allá. No se ha movido nada ni se ha aprendido nada.")):
        t = session.handle(text)
        assert not t.ok and t.message == said and t.to_json()["parameters"] == {}
    assert len(session.db.history("ana", None, limit=100)) == events and session.run.values == values
    assert session.handle("a little more to the left").ok       # the other way is free


def test_a_refused_turn_carries_the_value_it_quotes_in_its_json(session):
    """Its message is prose (a decimal comma in Spanish) and its "parameters" is empty: the value it
    quotes is Turn JSON "at_limit" too, as numbers (docs/interfaces.md)."""
    assert session.handle("give me the cube").ok
    assert session.handle("1 m to the right").ok
    for text in ("a little more to the right", "un poco más a la derecha"):
        j = session.handle(text).to_json()
        quoted = "+0,150 m" if "derecha" in text else "+0.150 m"
        assert not j["ok"] and j["parameters"] == {} and quoted in j["message"]
        assert j["at_limit"] == {"param": "place.x", "value": 1.0, "world": 0.15, "unit": "m", "limit": 0.15,
                                 "direction": 1}
    spec = session.run.specs["speed"]
    session.run.values["speed"] = spec.domain[1]                 # at its fastest
    j = session.handle("un poco más rápido").to_json()
    assert not j["ok"] and j["parameters"] == {} and "ya está al máximo" in j["message"]
    assert j["at_limit"] == {"param": "speed", "value": round(spec.domain[1], 6),
                             "world": round(spec.to_world(spec.domain[1]), 6), "unit": spec.unit,
                             "limit": round(spec.to_world(spec.domain[1]), 6), "direction": 1}
    assert "at_limit" not in session.handle("a little slower").to_json()
