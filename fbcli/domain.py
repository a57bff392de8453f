"""fbcli's vocabulary, written once: tasks, objects, places, regions, axes, parameter ids, model
families, units and their Spanish names. Pure data; every layer may import it (language, params,
robot, taskdb, dialogue, front ends). tests/test_domain.py checks the grammar agrees with it."""
from __future__ import annotations

TASKS = ("store", "pick", "give", "press", "home")
NEEDS_OBJECT = ("store", "pick", "give")             # tasks that act on an object
OBJECTS = ("screwdriver", "wrench", "hammer", "pliers", "cube", "button")
PLACES = ("shelf", "table", "box")                   # places an utterance can name
SCENE_PLACES = (*PLACES, "operator")                 # and give's hand-over point (from the library)
REGIONS = ("left", "right", "middle", "far_end", "near_end")

POSITION_AXES = ("x", "y", "z")
ACCURACY_AXES = ("speed", "force")
AXES = (*POSITION_AXES, *ACCURACY_AXES)
PLACE_PARAMS = ("place.x", "place.y", "place.z")     # the destination's normalised coordinates
PARAM_IDS = (*PLACE_PARAMS, *ACCURACY_AXES)
POSITION_PARAM = dict(zip(POSITION_AXES, PLACE_PARAMS))   # correction axis -> parameter id

FAMILIES = ("fuzzy", "beta")                         # the paper's two representations
LENGTH_UNITS = ("mm", "cm", "m")
UNITS = (*LENGTH_UNITS, "%")                         # an amount's units (% of the current value)

META_ACTIONS = ("help", "show", "undo", "reset", "use_model", "set_user", "repeat", "stop", "quit")

# How messages name them in Spanish (English uses the id, except where PLACES_EN says).
OBJECTS_ES = {"screwdriver": "el destornillador", "wrench": "la llave inglesa", "hammer": "el martillo",
              "pliers": "los alicates", "cube": "el cubo", "button": "el botón"}
PLURAL_OBJECTS = frozenset({"pliers"})   # named as plurals in both languages ("the pliers are", «los alicates están»)
PLACES_ES = {"shelf": "la estantería", "table": "la mesa", "box": "la caja", "operator": "el punto de entrega"}
PLACES_EN = {"operator": "hand-over point"}
TASKS_ES = {"store": "guardar", "pick": "coger", "give": "dar", "press": "pulsar", "home": "volver a casa"}
FAMILY_ES = {"fuzzy": "difuso", "beta": "beta"}
RULES_ES = {"adaptive": "adaptativas", "paper": "del artículo", "unknown": "desconocidas"}   # the feedback rules
REGIONS_ES = {"far_end": "el otro extremo", "near_end": "este extremo", "middle": "el centro",
              "left": "la izquierda", "right": "la derecha"}


def bare_es(table: dict[str, str], word: str) -> str:
    """`word`'s Spanish name in `table` without its article («el destornillador» -> «destornillador»), as
    labels and table cells show it; `word` itself when the table has none."""
    return table[word].split(" ", 1)[-1] if word in table else word
