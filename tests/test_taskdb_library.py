"""The seed task library (taskdb/library.json): contents, formats, priors and validation."""
from __future__ import annotations

import copy
import json
import re
from importlib import resources
from pathlib import Path

import pytest

from fbcli.errors import TaskDBError
from taskdb import TaskDB, load_library
from taskdb.library import PARAM_NAMES, Library

ROOT = Path(__file__).resolve().parent.parent


def _seed_programs() -> dict[str, str]:
    """The seed programs exactly as docs/interfaces.md lists them ("a / b / c" -> one a line)."""
    text = (ROOT / "docs" / "interfaces.md").read_text(encoding="utf-8")
    block = text.split("Seed programs (taskdb/library.json):", 1)[1].split("```", 2)[1]
    found = dict(re.findall(r"^(\w+):\s+(.+)$", block, flags=re.M))
    return {k: "\n".join(s.strip() for s in v.split(" / ")) for k, v in found.items()}


def _raw() -> dict:
    return json.loads(resources.files("taskdb").joinpath("library.json").read_text(encoding="utf-8"))


def test_five_tasks_with_english_and_spanish_words():
    lib = load_library()
    assert set(lib.tasks) == {"store", "pick", "give", "press", "home"}
    for t in lib.tasks.values():
        assert t.words["en"] and t.words["es"]
    assert "store" in lib.task("store").words["en"] and "guarda" in lib.task("store").words["es"]


def test_programs_are_exactly_the_seed_programs_of_interfaces_md():
    seeds = _seed_programs()
    assert set(seeds) == {"store", "pick", "give", "press", "home"}
    lib = load_library()
    for tid, program in seeds.items():
        assert lib.task(tid).program_text == program, tid


def test_parameters_per_task_in_the_interface_format():
    lib = load_library()
    expected = {"store": {"place.x", "place.y", "place.z", "speed", "force"},
                "give": {"place.x", "place.y", "place.z", "speed", "force"},
                "pick": {"speed", "force"}, "press": {"speed", "force"}, "home": {"speed"}}
    for tid, names in expected.items():
        assert set(lib.task(tid).params) == names, tid
    raw = _raw()
    keys = {"family", "center", "dispersion", "world", "unit", "constants", "shrink", "floor", "domain"}
    for tid, t in raw["tasks"].items():
        for name, p in t["params"].items():
            assert keys <= set(p), (tid, name)
            assert p["family"] in ("fuzzy", "beta") and len(p["constants"]) == 5
            assert p["constants"] == sorted(p["constants"])          # c1 < ... < c5 (eq. 5)
            if name.startswith("place."):
                assert p["world"] == "destination" and p["unit"] == "m"
    speed, force = lib.task("store").params["speed"], lib.task("store").params["force"]
    assert speed.world == (5.0, 100.0) and speed.unit == "%"
    assert force.world == (2.0, 40.0) and force.unit == "N"
    assert lib.task("give").place == "operator"


def test_destination_priors():
    lib = load_library()
    assert lib.prior("table", "left", "place.x")["center"] == 0.15
    assert lib.prior("shelf", "right", "place.x")["center"] == 0.85
    assert lib.prior("box", "middle", "place.x")["center"] == 0.5
    far = lib.prior("table", "far_end", "place.x")
    assert far["center"] == "away_from_object" and far["ends"] == [0.15, 0.85]
    assert lib.prior("table", "near_end", "place.x")["center"] == "near_object"
    fig4 = lib.prior("shelf", None, "place.x")          # "preferably to the left or in the middle"
    assert fig4["shape"] == "trapezoidal" and fig4["points"] == [0.0, 0.0, 0.5, 0.7]
    assert lib.prior("table", None, "place.x") is None  # no prior: the library's defaults
    assert lib.prior("table", "left", "speed") is None
    fig4["points"].append(1.0)                          # callers get copies
    assert lib.prior("shelf", None, "place.x")["points"] == [0.0, 0.0, 0.5, 0.7]


def test_unknown_task_is_a_clear_error():
    with pytest.raises(TaskDBError) as e:
        load_library().task("dance")
    assert "dance" in e.value.message("en") and "tarea" in e.value.message("es")


def test_round_trip_to_dict():
    lib = load_library()
    again = Library.from_dict(json.loads(json.dumps(lib.to_dict())))
    assert again.task("store").program_text == lib.task("store").program_text
    assert again.task("press").params["force"] == lib.task("press").params["force"]
    assert again.prior("shelf", None, "place.x") == lib.prior("shelf", None, "place.x")


def _broken(edit) -> dict:
    d = copy.deepcopy(_raw())
    edit(d)
    return d


@pytest.mark.parametrize("edit, word", [
    (lambda d: d["tasks"].pop("home"), "missing tasks"),
    (lambda d: d["tasks"]["store"]["program"].append("JUMP 3"), "JUMP"),
    (lambda d: d["tasks"]["pick"]["program"].append("HOME velocity"), "velocity"),
    # what only the one program parser (fbcli/program.py) refuses: arity, MOVE targets, two WAITs
    (lambda d: d["tasks"]["press"]["program"].append("PRESS force"), "PRESS takes force speed"),
    (lambda d: d["tasks"]["pick"]["program"].append("MOVE grasp(object, place) speed"), "grasp() takes 1"),
    (lambda d: d["tasks"]["pick"]["program"].append("MOVE speed"), "MOVE needs a target"),
    (lambda d: d["tasks"]["store"]["program"].append("WAIT"), "at most one WAIT"),
    (lambda d: d["tasks"]["home"]["params"].update(force=d["tasks"]["pick"]["params"]["force"]), "not used"),
    (lambda d: d["tasks"]["store"]["params"]["speed"].update(constants=[0.3, 0.2, 0.4, 0.5, 0.6]), "increasing"),
    (lambda d: d["tasks"]["store"]["params"]["speed"].update(family="gauss"), "fuzzy or beta"),
    (lambda d: d["tasks"]["store"]["params"]["speed"].update(world=[9, 1]), "world"),
    (lambda d: d["tasks"]["store"]["params"]["speed"].pop("floor"), "floor"),
    (lambda d: d["tasks"]["store"]["params"].update(elbow=d["tasks"]["store"]["params"]["speed"]), "elbow"),
    (lambda d: d["priors"]["shelf"]["null"]["place.x"].update(points=[0.5, 0.2, 0.1, 0.0]), "shape"),
    (lambda d: d["priors"]["*"]["left"]["place.x"].update(center=1.5), "center"),
    (lambda d: d["priors"]["*"].update(upstairs={}), "upstairs"),
    (lambda d: d.update(format="something"), "not an fbcli task library"),
])
def test_validation_rejects_a_broken_library(edit, word):
    with pytest.raises(TaskDBError) as e:
        Library.from_dict(_broken(edit))
    assert word in e.value.message_en
    assert e.value.message_es != e.value.message_en


def test_every_parameter_name_is_known():
    for t in load_library().tasks.values():
        assert set(t.params) <= set(PARAM_NAMES)


def test_open_stores_the_library_versioned(tmp_path):
    db = TaskDB.open(str(tmp_path / "t.sqlite3"))
    rows = db._conn.execute("SELECT id, version, definition FROM tasks ORDER BY id").fetchall()
    db.close()
    lib = load_library()
    assert [r[0] for r in rows] == sorted(lib.tasks)
    assert all(r[1] == lib.version for r in rows)
    store = json.loads(dict((r[0], r[2]) for r in rows)["store"])
    assert "\n".join(store["program"]) == lib.task("store").program_text
