"""One vocabulary (fbcli/domain.py): the grammar, the scene, the library and the messages agree with it."""
from __future__ import annotations

import re
from importlib import resources

from fbcli import domain
from fbcli.robot import layout
from taskdb import load_library

_RULE = re.compile(r"^\??([a-z_]+):(.*)$")
_ALIAS = re.compile(r"->\s*([a-z_]+)\s*(?://.*)?$")


def _rules() -> dict[str, list[str]]:
    """Each rule of the .lark, as the list of its alternatives' lines (rule name -> lines)."""
    text = resources.files("grammars").joinpath("spanish_english.lark").read_text(encoding="utf-8")
    rules: dict[str, list[str]] = {}
    name = None
    for line in text.splitlines():
        m = _RULE.match(line)
        if m:
            name = m.group(1)
            rules[name] = [m.group(2)]
        elif name and line.startswith(" ") and line.strip().startswith("|"):
            rules[name].append(line)
        elif not line.startswith(" "):
            name = None
    return rules


def _aliases(rule: str) -> set[str]:
    return {m.group(1) for line in _rules()[rule] if (m := _ALIAS.search(line.strip()))}


def test_the_grammar_names_exactly_the_domain_tasks():
    assert _aliases("command") | ({"home"} if "home" in _rules() else set()) == set(domain.TASKS)


def test_the_grammar_names_exactly_the_domain_objects_places_and_regions():
    assert _aliases("obj") == set(domain.OBJECTS)
    assert _aliases("place") == set(domain.PLACES)
    regions = {a.removeprefix("region_") for a in _aliases("region") | _aliases("region_al")}
    assert regions == set(domain.REGIONS)


def test_the_grammar_names_exactly_the_domain_units_families_and_meta_actions():
    assert _aliases("len_unit") == set(domain.LENGTH_UNITS) and "pct_unit" in _rules()
    assert set(domain.UNITS) == set(domain.LENGTH_UNITS) | {"%"}
    assert _aliases("model_name") == set(domain.FAMILIES)
    assert _aliases("meta") == set(domain.META_ACTIONS)


def test_the_scene_and_the_library_use_the_domain():
    assert set(layout.PLACES) == set(domain.SCENE_PLACES)
    assert set(layout.OBJECTS) | set(layout.SCENE_ITEMS) == set(domain.OBJECTS)
    lib = load_library()
    for task in domain.TASKS:
        assert set(lib.task(task).params) <= set(domain.PARAM_IDS)
    assert {lib.task(t).place for t in domain.TASKS} - {None} <= set(domain.SCENE_PLACES)


def test_every_name_has_its_spanish():
    assert set(domain.OBJECTS_ES) == set(domain.OBJECTS)
    assert set(domain.PLACES_ES) == set(domain.SCENE_PLACES)
    assert set(domain.TASKS_ES) == set(domain.TASKS)
    assert set(domain.FAMILY_ES) == set(domain.FAMILIES)
