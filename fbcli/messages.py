"""Every sentence the session says, in English and Spanish."""
from __future__ import annotations

import re
import textwrap

from fbcli.domain import (FAMILY_ES, OBJECTS_ES, PLACES_EN, PLACES_ES, PLURAL_OBJECTS,  # noqa: F401  (re-exported)
                          REGIONS_ES, TASKS_ES)
from fbcli.errors import RobotError
from fbcli.lang import operator_lang  # noqa: F401  (re-exported: messages.operator_lang)
from fbcli.numerals import in_words, localised, number
from fbcli.program import Instruction, Op, Target

MESSAGES: dict[str, tuple[str, str]] = {
    "started": ("Holding the {obj} {at} — correct me, or say OK.",
                "Sostengo {obj_es} {at}; corrígeme o di vale."),
    "picked": ("Holding up the {obj} — correct me, or say OK.", "Sostengo {obj_es} en alto; corrígeme o di vale."),
    "pressed": ("Pressed the button with {force:.1f} N — correct me, or say OK.",
                "He pulsado el botón con {force:.1f} N; corrígeme o di vale."),
    "home": ("Back at the rest pose.", "De vuelta en la posición inicial."),
    "moved": ("Moved {param} by {delta_world} to {world}; the function is now centred at {center:.3f}, "
              "dispersion {dispersion:.3f}.",
              "He movido {param} {delta_world} hasta {world}; la función queda centrada en {center:.3f} "
              "con dispersión {dispersion:.3f}."),
    "clipped": ("That is the edge of the {place_en}: I stopped there.",
                "Ese es el borde {de_place_es}: me he detenido ahí."),
    "clipped.low": ("That is as low as the {obj} {obj_goes} above the {place_en}: I stopped there.",
                    "{Obj_es} no {obj_puede} bajar más sobre {place_es}: me he detenido ahí."),
    "clipped.high": ("That is as high as I hold the {obj} above the {place_en}: I stopped there.",
                     "Eso es lo más alto que sostengo {obj_es} sobre {place_es}: me he detenido ahí."),
    "at_limit": ("The {obj} {obj_is} at the edge of the {place_en} already ({param} {world}): {obj_they} cannot go further that "
                 "way. Nothing moved and nothing was learned.",
                 "Ya {obj_esta} {obj_es} en el borde {de_place_es} ({param} en {world}): no {obj_puede} ir más allá. No se ha "
                 "movido nada ni se ha aprendido nada."),
    "at_limit.low": ("The {obj} {obj_is} as low as {obj_they} {obj_goes} above the {place_en} already ({world}). Nothing moved and "
                     "nothing was learned.",
                     "Ya {obj_esta} {obj_es} lo más bajo posible sobre {place_es} ({world}). No se ha movido nada ni se "
                     "ha aprendido nada."),
    "at_limit.high": ("The {obj} {obj_is} as high as I hold {obj_it} above the {place_en} already ({world}). Nothing moved "
                      "and nothing was learned.",
                      "Ya {obj_esta} {obj_es} lo más alto que {obj_lo} sostengo sobre {place_es} ({world}). No se ha movido "
                      "nada ni se ha aprendido nada."),
    "accuracy": ("{Param} now {world} for what follows (centre {center:.3f}, dispersion {dispersion:.3f}).",
                 "{Param} queda en {world} para lo que sigue (centro {center:.3f}; dispersión {dispersion:.3f})."),
    "accuracy_at_limit.high": ("{Param} is at its highest already ({world}): nothing changed and nothing was "
                               "learned.",
                               "{Param} ya está al máximo ({world}): no ha cambiado nada ni se ha aprendido nada."),
    "accuracy_at_limit.low": ("{Param} is at its lowest already ({world}): nothing changed and nothing was learned.",
                              "{Param} ya está al mínimo ({world}): no ha cambiado nada ni se ha aprendido nada."),
    "as_taught": ("(as you taught me: {params})", "(como me enseñaste: {params})"),
    "from_lab.one": ("(starting from what 1 other operator taught: {params})",
                     "(empiezo por lo que enseñó otro operador: {params})"),
    "from_lab.many": ("(starting from what {n} other operators taught: {params})",
                      "(empiezo por lo que enseñaron otros {n} operadores: {params})"),
    "approved": ("Good — I will remember that.", "Bien, lo recordaré."),
    "let_go": ("Let go and moved away.", "Lo he soltado y me he apartado."),
    "approved_nothing": ("Fine. There is nothing waiting for approval.",
                         "Bien. No hay nada pendiente de aprobar."),
    "finished_prev": ("(Let go of the {obj} without learning from it.)",
                      "(He soltado {obj_es} sin aprender nada.)"),
    "kept_hold": ("(I was holding the {obj} already, so I kept hold of {obj_it}.)",
                  "(Ya tenía {obj_es} en la mano, así que no {obj_lo} he soltado.)"),
    "put_back": ("(Put the {obj} back where I picked {obj_it} up.)",
                 "(He dejado {obj_es} donde {obj_lo} cogí.)"),
    "no_task": ("There is no task to correct yet — ask me to do something first, "
                "for example 'put the cube in the middle of the table'.",
                "Todavía no hay ninguna tarea que corregir: pídeme algo primero, "
                "por ejemplo «coloca el cubo en el centro de la mesa»."),
    "no_task_reset": ("There is no task in hand to reset — reset forgets what you taught me for the last "
                      "command; 'reset all' forgets everything you taught me.",
                      "No hay ninguna tarea en curso que reiniciar: «reinicia» olvida lo que me enseñaste para la "
                      "última orden; «reinicia todo» olvida todo lo que me enseñaste."),
    "no_alone_window": ("No? Tell me what to change, for example 'a little more to the left' or 'more slowly', "
                        "or say undo to take back the last correction.",
                        "¿No? Dime qué cambio, por ejemplo «un poco más a la izquierda» o «más despacio», o di "
                        "«deshaz» para quitar la última corrección."),
    "no_alone": ("There is no question waiting for a yes or no. Give me a command, for example 'put the cube "
                 "in the middle of the table'.",
                 "No hay ninguna pregunta esperando un sí o un no. Dame una orden, por ejemplo «coloca el cubo "
                 "en el centro de la mesa»."),
    "reverse_alone": ("The other way from what? No correction to turn round yet: tell me the direction, "
                      "for example 'a little more to the left'.",
                      "¿Al revés de qué? Aún no hay ninguna corrección que invertir: dime la dirección, "
                      "por ejemplo «un poco más a la izquierda»."),
    "ellipsis_alone": ("More of what? Tell me the direction first, for example 'a little more to the left'.",
                       "¿Más de qué? Dime primero la dirección, por ejemplo «un poco más a la izquierda»."),
    "no_param": ("The task '{task_en}' has no {param} to correct.", "La tarea «{task_es}» no tiene {param} que corregir."),
    "need_object": ("Which object? For example 'pick up the hammer'.",
                    "¿Qué objeto? Por ejemplo «coge el martillo»."),
    "unreachable": ("I cannot reach that: {why} Nothing moved and nothing was learned.",
                    "No llego ahí: {why} No se ha movido nada ni se ha aprendido nada."),
    "no_room": ("There is no free room for the {obj} {at}. Nothing moved and nothing was learned.",
                "No queda sitio libre para {obj_es} {at}. No se ha movido nada ni se ha aprendido nada."),
    "room_redrawn": ("(The {other} lay where I first drew the place, so I drew it again.)",
                     "(Donde saqué el lugar la primera vez {other_estaba} {other_es}, así que lo he sacado otra vez.)"),
    "room_nearest": ("(The {other} lay where I drew the place, and every draw met something, so I took the "
                     "nearest free spot.)",
                     "(Donde saqué el lugar {other_estaba} {other_es} y cada vez que lo saqué había algo, así que he "
                     "tomado el sitio libre más cercano.)"),
    "room_taught": ("(The place you taught me for the {obj} is taken: the {other} {other_lies} there. I took the "
                    "nearest free spot instead, {how}.)",
                    "(El sitio que me enseñaste para {obj_es} está ocupado: ahí {other_esta} {other_es}. En su lugar "
                    "he tomado el sitio libre más cercano, {how}.)"),
    "room_taught_show": ("Not as you taught: {params}. The {other} {other_lies} at the place you taught me for the {obj}, "
                         "so I took the nearest free spot, {how}.",
                         "No como me enseñaste: {params}. En el sitio que me enseñaste para {obj_es} {other_esta} "
                         "{other_es}, así que he tomado el sitio libre más cercano, {how}."),
    "room_stopped_beside": ("The {other} {other_is} in the way: I stopped beside {other_it}.",
                            "{Other_esta} en medio {other_es}: me he detenido a su lado."),
    "room_blocked": ("There is no room to move the {obj} that way: the {other} {other_is} in the way. Nothing moved "
                     "and nothing was learned.",
                     "No hay sitio para mover {obj_es} hacia ahí: {other_es} {other_esta} en medio. No se ha movido "
                     "nada ni se ha aprendido nada."),
    "undo_room_nearest": ("(The {other} {other_lies} where the {obj} {obj_was}, so I took the nearest free spot instead, {how}.)",
                          "(Donde {obj_estaba} {obj_es} ahora {other_esta} {other_es}, así que en su lugar he tomado el sitio "
                          "libre más cercano, {how}.)"),
    "undo_no_room": ("The {other} {other_lies} where the {obj} {obj_was}, and there is no free room near it. Nothing moved and "
                     "nothing was undone.",
                     "Donde {obj_estaba} {obj_es} ahora {other_esta} {other_es}, y no queda sitio libre cerca. No se ha movido "
                     "nada ni se ha deshecho nada."),
    "undo_blocked": ("There is no room to move the {obj} back: the {other} {other_is} in the way. Nothing moved and "
                     "nothing was undone.",
                     "No hay sitio para devolver {obj_es}: {other_es} {other_esta} en medio. No se ha movido nada ni se "
                     "ha deshecho nada."),
    "robot_failed": ("The robot could not do that: {why}", "El robot no ha podido hacerlo: {why}"),
    "undone": ("Undid '{what}': {param} is back to centre {center:.3f}, dispersion {dispersion:.3f}.",
               "He deshecho «{what}»: {param} vuelve al centro {center:.3f} con dispersión {dispersion:.3f}."),
    "undone_plain": ("Undid '{what}': {param} is back to its defaults.",
                     "He deshecho «{what}»: {param} vuelve a sus valores iniciales."),
    "undone_all": ("Undid '{what}': the task's parameters are back to what they were before it.",
                   "He deshecho «{what}»: los parámetros de la tarea vuelven a estar como antes."),
    "undone_world_stays": ("The arm did not move back: the {obj} {obj_stays} where {obj_they} {obj_is}.",
                           "El brazo no ha vuelto atrás: {obj_es} se {obj_queda} donde {obj_esta}."),
    "undone_arm_stays": ("The arm did not move back.", "El brazo no ha vuelto atrás."),
    "nothing_to_undo": ("There is nothing to undo for this task.", "No hay nada que deshacer en esta tarea."),
    "nothing_to_undo_any": ("There is nothing left to undo.", "No queda nada que deshacer."),
    "reset.one": ("Forgot what you taught me to {what}: {names} is back to its default.",
                  "He olvidado lo que me enseñaste para {what}: {names} vuelve a su valor inicial."),
    "reset.many": ("Forgot what you taught me to {what}: {names} are back to their defaults.",
                   "He olvidado lo que me enseñaste para {what}: {names} vuelven a sus valores iniciales."),
    "reset_nothing": ("Nothing to reset: you have not taught me anything to {what} yet, so it uses the "
                      "defaults already.",
                      "No hay nada que reiniciar: todavía no me has enseñado nada para {what}; ya usa los "
                      "valores iniciales."),
    "reset_all.one": ("Forgot everything you taught me, {user}: 1 learned parameter ({tasks}) is back to its "
                      "default.",
                      "He olvidado todo lo que me enseñaste, {user}: 1 parámetro aprendido ({tasks}) vuelve a su "
                      "valor inicial."),
    "reset_all.many": ("Forgot everything you taught me, {user}: {n} learned parameters of {k_tasks} ({tasks}) "
                       "are back to their defaults.",
                       "He olvidado todo lo que me enseñaste, {user}: {n} parámetros aprendidos de {k_tasks} "
                       "({tasks}) vuelven a sus valores iniciales."),
    "reset_all_nothing": ("There is nothing to reset, {user}: you have not taught me anything yet.",
                          "No hay nada que reiniciar, {user}: todavía no me has enseñado nada."),
    "reset_all_ask.one": ("Forget everything you taught me, {user} — 1 learned parameter ({tasks})? (yes / no)",
                          "¿Olvido todo lo que me enseñaste, {user}: 1 parámetro aprendido ({tasks})? (sí / no)"),
    "reset_all_ask.many": ("Forget everything you taught me, {user} — {n} learned parameters of {k_tasks} "
                           "({tasks})? (yes / no)",
                           "¿Olvido todo lo que me enseñaste, {user}: {n} parámetros aprendidos de {k_tasks} "
                           "({tasks})? (sí / no)"),
    "reset_all_kept": ("Kept everything; nothing was reset.", "Lo conservo todo; no he reiniciado nada."),
    "undone_reset": ("Undid '{said}': what you taught me to {what} is back.",
                     "He deshecho «{said}»: lo que me enseñaste para {what} ha vuelto."),
    "undone_reset_all.one": ("Undid '{said}': what you taught me is back (1 learned parameter, {tasks}).",
                             "He deshecho «{said}»: lo que me enseñaste ha vuelto (1 parámetro aprendido, "
                             "{tasks})."),
    "undone_reset_all.many": ("Undid '{said}': what you taught me is back ({n} learned parameters of {k_tasks}: "
                              "{tasks}).",
                              "He deshecho «{said}»: lo que me enseñaste ha vuelto ({n} parámetros aprendidos de "
                              "{k_tasks}: {tasks})."),
    "use_model": ("New parameters use the {family} model now; converted {n} of this task's.",
                  "Los parámetros nuevos usan ahora el modelo {family_es}; he convertido {n} de esta tarea."),
    "set_user": ("Hello, {user}. I will use what you taught me.", "Hola, {user}. Usaré lo que me enseñaste."),
    "new_user": ("Hello, {user}. You have not taught me anything yet.", "Hola, {user}. Todavía no me has enseñado nada."),
    "bad_user": ("A name is at most 64 characters: up to three words, each beginning with a letter "
                 "(for example 'I am Ana María', 'I am O'Brien'). Nothing changed.",
                 "Un nombre tiene como mucho 64 caracteres: hasta tres palabras, cada una empezando por una "
                 "letra (por ejemplo «soy Ana María», «soy O'Brien»). No ha cambiado nada."),
    "bad_user_chars": ("No user was changed: {why}, and '{typed}' has one. I will not cut it down to '{name}', "
                       "which could be someone else's name.",
                       "No he cambiado de usuario: {why}, y «{typed}» lo tiene. No lo recorto a «{name}», que "
                       "podría ser el nombre de otra persona."),
    "nothing_to_repeat": ("There is nothing to repeat yet.", "Todavía no hay nada que repetir."),
    "stopped": ("Stopped; nothing was learned from this run.", "Parado; no he aprendido nada de esta ejecución."),
    "stopped_kept": ("Stopped. What you taught during this run is kept ({what}); nothing else was learned.",
                     "Parado. Me quedo con lo que me enseñaste durante esta ejecución ({what}); no he aprendido nada más."),
    "cancelled_by_stop": ("Cancelled by the stop that came after it: nothing moved, nothing was learned.",
                          "Cancelado por la orden de parar que vino después: no se ha movido nada ni se ha "
                          "aprendido nada."),
    "realtime_timing": ("at {at:.3f} s (simulated): fastest joint {before:.3f} {arrow} {after:.3f} rad/s",
                        "a los {at:.3f} s (simulados): articulación más rápida {before:.3f} {arrow} {after:.3f} rad/s"),
    "rt_idle": ("idle — say a command", "en reposo: di una orden"),
    "rt_heard": ("heard: {heard}", "oído: {heard}"),
    "stopped_nothing": ("Nothing is running.", "No hay nada en marcha."),
    "bye": ("Bye.", "Adiós."),
    "internal_error": ("Internal error ({what}): that line was not finished. FBCLI_DEBUG=1 shows the details.",
                       "Error interno ({what}): esa línea no se ha terminado. FBCLI_DEBUG=1 muestra los detalles."),
    "prompt_failed": ("The prompt failed ({what}). FBCLI_DEBUG=1 shows the details.",
                      "El modo interactivo ha fallado ({what}). FBCLI_DEBUG=1 muestra los detalles."),
    "no_window": ("The task is finished; say a new command, or 'repeat'.",
                  "La tarea ha terminado; di una orden nueva, o «repite»."),
    "amount_unit": ("'{unit}' does not fit {param}; use {units}.", "«{unit}» no vale para {param}; usa {units}."),
    "amount_too_large": ("That amount is too large to be a distance or a percentage; nothing was changed.",
                         "Esa cantidad es demasiado grande para ser una distancia o un porcentaje; no se ha "
                         "cambiado nada."),
    "amount_zero": ("An amount of 0 asks for no change, so nothing moved and nothing was learned: say how much, "
                    "e.g. '2 cm to the left' or '20 % faster'.",
                    "Una cantidad de 0 no pide ningún cambio, así que no se ha movido ni aprendido nada: di "
                    "cuánto, por ejemplo «2 cm a la izquierda» o «20 % más rápido»."),
    "next_correction": ("Say OK to keep this, correct me again, or undo.",
                        "Di vale para quedártelo, corrígeme otra vez o deshaz."),
    "next_done": ("What next? Give me a new command, or say 'repeat'.",
                  "¿Y ahora? Dame una orden nueva o di «repite»."),
    "interrupted": ("Stopped (Ctrl-C); nothing was learned from this run. Give me a new command, or say 'repeat'.",
                    "Parado (Ctrl-C); no he aprendido nada de esta ejecución. Dame una orden nueva o di «repite»."),
    "cancelled": ("Cancelled (Ctrl-C); nothing moved and nothing was learned.",
                  "Cancelado (Ctrl-C); no se ha movido nada ni se ha aprendido nada."),
    "moving": ("… moving (Ctrl-C stops the arm)", "… en marcha (Ctrl-C para el brazo)"),
    "expect.NUMBER": ("a number", "un número"),      # the grammar's placeholders in "I expect: …"
    "expect.NAME": ("a name", "un nombre"),
    "try_help": ("Say help (or ?) to see what I understand.", "Di «ayuda» (o ?) para ver lo que entiendo."),
    "not_one_word": ("I did not understand {word}.", "No entendí {word}."),
    "banner": ("fbcli — talk to the PA-10. Try: put the cube in the middle of the table · "
               "a little more to the left · OK · help (or ?) · quit (Ctrl-D). Ctrl-C stops the arm.",
               "fbcli — habla con el PA-10. Prueba: pon el cubo en el centro de la mesa · "
               "un poco más a la izquierda · vale · ayuda (o ?) · salir (Ctrl-D). Ctrl-C para el brazo."),
    "banner_realtime": ("fbcli --realtime — the arm moves while you talk: 'more slowly', 'stop', "
                        "'a little more to the left' act at once. quit (Ctrl-D) to leave, Ctrl-C stops the arm.",
                        "fbcli --realtime — el brazo se mueve mientras hablas: «más despacio», «para», "
                        "«un poco más a la izquierda» actúan al momento. salir (Ctrl-D) para terminar, "
                        "Ctrl-C para el brazo."),
    "toolbar_starting": ("starting the simulation… (you can type already)",
                         "arrancando la simulación… (ya puedes escribir)"),
    "starting_arm": ("… starting the simulation (Ctrl-C cancels)", "… arrancando la simulación (Ctrl-C cancela)"),
    "interrupt_again": ("Press Ctrl-C again within a second to quit.",
                        "Pulsa Ctrl-C otra vez en menos de un segundo para salir."),
    "let_go_on_quit": ("(Let go of the {obj} before leaving.)", "(He soltado {obj_es} antes de salir.)"),
    "step_folded": ("{mark} 1 step, {t:.1f} s simulated: {ops}", "{mark} 1 paso, {t:.1f} s simulados: {ops}"),
    "steps_folded": ("{mark} {n} steps, {t:.1f} s simulated: {ops}", "{mark} {n} pasos, {t:.1f} s simulados: {ops}"),
    "clear_piped": ("('clear' clears the screen only at the interactive prompt; Ctrl-L there does it too.)",
                    "(«limpia» borra la pantalla solo en el modo interactivo; allí también Ctrl-L.)"),
    "history_more": ("(the last {shown} events, the newest last; all of them: fbcli export --user {user})",
                     "(los últimos {shown} eventos, el más reciente al final; todos: fbcli export --user {user})"),
    "nothing_to_show": ("There are no parameters to show yet — they come with a task. Ask me to do "
                        "something first, for example 'put the cube in the middle of the table'.",
                        "Todavía no hay parámetros que mostrar: llegan con una tarea. Pídeme algo primero, "
                        "por ejemplo «coloca el cubo en el centro de la mesa»."),
}

# Words of the rendered screen (labels, table headings), English and Spanish.
LABELS: dict[str, tuple[str, str]] = {
    "task": ("Task", "Tarea"), "program": ("Program", "Programa"), "centre": ("centre", "centro"),
    "dispersion": ("dispersion", "dispersión"), "was": ("was", "antes"), "before": ("before", "antes"),
    "after": ("after", "después"), "did_you_mean": ("Did you mean", "¿Querías decir"),
    "object": ("object", "objeto"), "place": ("place", "lugar"), "region": ("region", "región"),
    "object_at": ("object at", "objeto en"), "force": ("force", "fuerza"),
    "parameters": ("Parameters", "Parámetros"), "history": ("History", "Historial"),
    "no_history": ("(no history)", "(sin historial)"),
    "when": ("when", "cuándo"), "param": ("param", "parám."), "event": ("event", "evento"),
    "change": ("before→after", "antes→después"),
    "value": ("value", "valor"), "steps": ("steps", "pasos"), "said": ("said", "dicho"), "args": ("object/place", "objeto/lugar"),
}

# What each logged event is called in a history row.
EVENTS: dict[str, tuple[str, str]] = {
    "sampled": ("sampled", "muestreado"), "position": ("position", "posición"),
    "accuracy": ("accuracy", "magnitud"), "approval": ("approval", "aprobación"), "undo": ("undone", "deshecho"),
    "reset": ("reset", "reiniciado"), "convert": ("converted", "convertido"), "show": ("", ""),
    "import": ("imported", "importado"),
}


# The robot's step errors (English only in a StepResult) as Spanish sentences.
STEP_ERRORS_ES: tuple[tuple[str, str], ...] = (
    (r"stopped by the operator", "parado por el operador"),
    (r"the gripper closed without holding the (\w+)", "la pinza se cerró sin sujetar {obj}"),
    (r"the object slipped out of the gripper", "el objeto se ha escurrido de la pinza"),
    (r"the wrist sensor never read ([\d.]+) N \(peak ([\d.]+) N\)",
     "el sensor de la muñeca nunca leyó {0} N (pico {1} N)"),
    (r"no arm pose reaches \(([^)]*)\) m", "ninguna postura del brazo llega a ({0}) m"),
    (r"\(([^)]*)\) m is not over the (\w+); the object would not rest there",
     "({0}) m no está sobre {place}; el objeto no se quedaría ahí"),
    (r"the arm cannot reach \(([^)]*)\) m at ([\d.]+) m above the (\w+)",
     "el brazo no llega a ({0}) m a {1} m sobre {place}"),
)

# How a sentence names a parameter; the Turn JSON and the parameter listing keep the ids.
PARAM_NAMES = {"place.x": ("place x", "la x del lugar"), "place.y": ("place y", "la y del lugar"),
               "place.z": ("place z", "la z del lugar"), "speed": ("speed", "la velocidad"),
               "force": ("force", "la fuerza")}
# A parameter as a table row, a values line or a plot title names it: the id in English, in
# Spanish its word (the ids themselves stay as they are in JSON and the database).
PARAM_LABELS = {"place.x": ("place.x", "lugar.x"), "place.y": ("place.y", "lugar.y"),
                "place.z": ("place.z", "lugar.z"), "speed": ("speed", "velocidad"), "force": ("force", "fuerza")}

# A model kind as a parameter line shows it (Turn JSON keeps the id).
MODEL_LABELS = {"fuzzy-lr": ("fuzzy-lr", "difuso-LR")}

# A robot step as a step line names it: English keeps the program's own words ("MOVE grasp"),
# Spanish says what the step does; the program's text form itself is code in both.
STEP_WORDS_ES = {Op.OPEN: "abrir", Op.CLOSE: "cerrar", Op.APPROACH: "acercarse", Op.DEPART: "apartarse",
                 Op.PRESS: "pulsar", Op.WAIT: "esperar", Op.HOME: "volver a casa"}
MOVE_WORDS_ES = {Target.GRASP: "ir al agarre", Target.PLACE: "ir al lugar", Target.ABOVE: "ir encima"}
# What a program line does (the comment after it in Spanish), before its arguments.
STEP_GLOSSES_ES = {Op.OPEN: "abrir la pinza", Op.CLOSE: "cerrar la pinza", Op.WAIT: "esperar tu corrección o tu vale"}


# Counted nouns: (English singular, plural), (Spanish singular, plural).
NOUNS: dict[str, tuple[tuple[str, str], tuple[str, str]]] = {
    "task": (("task", "tasks"), ("tarea", "tareas")),
    "operator": (("operator", "operators"), ("operador", "operadores")),
    # the report's counts (fbcli/report)
    "user": (("user", "users"), ("usuario", "usuarios")),
    "key": (("task key", "task keys"), ("tarea", "tareas")),
    "execution": (("execution", "executions"), ("ejecución", "ejecuciones")),
    "event": (("event", "events"), ("evento", "eventos")),
    "correction": (("correction", "corrections"), ("corrección", "correcciones")),
    "approved": (("approved", "approved"), ("aprobada", "aprobadas")),
    "undone": (("undone", "undone"), ("deshecha", "deshechas")),
    "reset": (("reset", "resets"), ("reinicio", "reinicios")),
}

# A task with its arguments as the object of "to …" / «para …»: "put the cube in the box".
TASK_PHRASES = {"store": ("put the {obj} {where}", "colocar {obj_es} {where}"),
                "pick": ("pick up the {obj}", "coger {obj_es}"), "give": ("give you the {obj}", "darte {obj_es}"),
                "press": ("press the button", "pulsar el botón"), "home": ("go home", "volver a casa")}
PLACE_AT = {"shelf": ("on the shelf", "en la estantería"), "box": ("in the box", "en la caja"),
            "table": ("on the table", "en la mesa"), "operator": ("at the hand-over point", "en el punto de entrega")}
REGION_AT = {"far_end": ("at the other end of the {place}", "en el otro extremo de {place_es}"),
             "near_end": ("at this end of the {place}", "en este extremo de {place_es}"),
             "middle": ("in the middle of the {place}", "en el centro de {place_es}"),
             "left": ("on the left of the {place}", "a la izquierda de {place_es}"),
             "right": ("on the right of the {place}", "a la derecha de {place_es}")}


def quote(text: str, lang: str) -> str:
    """Words quoted as each language quotes them: 'a little more' / «un poco más»."""
    return f"«{text}»" if lang == "es" else f"'{text}'"


def count(n: int | str, noun: str, lang: str) -> str:
    """"1 task" / "3 tasks", «1 tarea» / «3 tareas»; a count that is no number ("?") takes the plural."""
    en, es = NOUNS[noun]
    one, many = es if lang == "es" else en
    return f"{n} {one if n == 1 else many}"


def and_list(items, lang: str) -> str:
    """"a", "a and b", "a, b and c" (Spanish: «y»)."""
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + (" y " if lang == "es" else " and ") + items[-1]


def place_at(place: str | None, region: str | None, lang: str) -> str:
    """Where something is, as a sentence says it: "on the shelf", "in the box", "at the other end of
    the table" / «en la estantería», «en el otro extremo de la mesa»; "" for no place."""
    if not place:
        return ""
    at = (REGION_AT.get(region) if region else None) or PLACE_AT.get(place) or ("at the {place}", "en {place_es}")
    return (at[1] if lang == "es" else at[0]).format(place=PLACES_EN.get(place, place),
                                                     place_es=PLACES_ES.get(place, place))


def task_phrase(task: str, args: dict, lang: str) -> str:
    """What a task with its arguments is, after "to" / «para»: "put the screwdriver at the other end
    of the table" / «colocar el destornillador en el otro extremo de la mesa»."""
    en, es = TASK_PHRASES.get(task, (task, TASKS_ES.get(task, task)))
    obj = args.get("object") or ""
    where = place_at(args.get("place"), args.get("region"), lang)
    return " ".join((es if lang == "es" else en).format(where=where, obj=obj, obj_es=OBJECTS_ES.get(obj, obj)).split())


TASKS_EN = {"pick": "pick up", "home": "go home"}     # a task's id as the user says it, where the two differ


def task_name(task: str, lang: str) -> str:
    """A task's id as a sentence says it: "store" / «guardar»."""
    return TASKS_ES.get(task, task) if lang == "es" else task


def param_name(param: str, lang: str) -> str:
    """A parameter id as a sentence says it in `lang`: "place.x" -> "place x" / "la x del lugar"."""
    en, es = PARAM_NAMES.get(param, (param, param))
    return es if lang == "es" else en


def param_label(param: str, lang: str) -> str:
    """A parameter id as a row or a title shows it in `lang`: "speed" -> «velocidad»."""
    en, es = PARAM_LABELS.get(param, (param, param))
    return es if lang == "es" else en


def model_label(kind: str, lang: str) -> str:
    """A model kind as a parameter line shows it in `lang`: "fuzzy-lr" / «difuso-LR»."""
    en, es = MODEL_LABELS.get(kind, (kind, kind))
    return es if lang == "es" else en


def _instruction(op_text: str) -> Instruction | None:
    try:
        return Instruction.parse(op_text)
    except RobotError:
        return None


def step_name(op_text: str, lang: str) -> str:
    """A step (its program line) as a step line names it: "MOVE grasp(object) speed" -> "MOVE grasp"
    / «ir al agarre»; "CLOSE force" -> "CLOSE" / «cerrar»."""
    step = _instruction(op_text) if lang == "es" else None
    if step is not None:
        return MOVE_WORDS_ES[step.target] if step.op is Op.MOVE else STEP_WORDS_ES[step.op]
    words = op_text.split()
    if not words:
        return op_text
    if words[0].upper() == "MOVE" and len(words) > 1:
        return f"MOVE {words[1].split('(')[0]}"
    return words[0]


# the SI unit of a number given for each named argument of an op (fbcli/program.py)
_ARG_UNITS = {"distance": "m", "speed": "m/s", "force": "N"}


def _arg_es(arg, name: str = "distance") -> str:
    """A program argument in Spanish: a parameter by its label, the task's object, a scene item, a
    number in the SI unit of the argument it is (`name`: metres for a target's coordinates)."""
    if not isinstance(arg, str):
        return f"{number(arg, 'g', 'es')} {_ARG_UNITS.get(name, '')}".rstrip()
    if arg == "object":
        return "el objeto"
    return OBJECTS_ES.get(arg, param_label(arg, "es"))


def _of_es(name: str) -> str:
    """«de» + a name, «del» for «el …»."""
    return "del " + name[3:] if name.startswith("el ") else "de " + name


def step_gloss(op_text: str, lang: str) -> str | None:
    """What a program line does, said in `lang` (Spanish only: English reads the program's own
    words): "MOVE place(place.x, place.y, place.z) speed" -> «ir al lugar (lugar.x, lugar.y,
    lugar.z); velocidad»; None in English or for a line that is no instruction."""
    step = _instruction(op_text) if lang == "es" else None
    if step is None:
        return None
    if step.target is Target.PLACE:
        head = f"{MOVE_WORDS_ES[step.target]} ({', '.join(_arg_es(a) for a in step.target_args)})"
    elif step.target is not None:
        head = f"{MOVE_WORDS_ES[step.target]} {_of_es(_arg_es(step.target_args[0]))}"
    else:
        head = STEP_GLOSSES_ES.get(step.op, STEP_WORDS_ES[step.op])
    numbers = [_arg_es(a, name) for name, a in step.named_args() if not isinstance(a, str)]
    named = [_arg_es(a) for a in step.args if isinstance(a, str)]
    return " ".join([head, *numbers]) + (f"; {', '.join(named)}" if named else "")


def program_lines(text: str, lang: str, width: int | None = None) -> list[str]:
    """A program's text form as shown: its lines (code in both languages); in Spanish each with
    what it does as the program's own comment («# ir al lugar …»), so it stays valid program text:
    beside the code when every line fits `width` (None: any width), else on comment lines of its
    own under it ("  # …", wrapped). An instruction is never broken."""
    lines = text.splitlines()
    glosses = [step_gloss(ln, lang) for ln in lines]
    if not any(glosses):
        return lines
    wide = max(len(ln) for ln in lines)
    beside = [f"{ln:<{wide}}  # {g}" if g else ln for ln, g in zip(lines, glosses)]
    if width is None or all(len(x) <= width for x in beside):
        return beside
    out = []
    for ln, g in zip(lines, glosses):
        out.append(ln)
        if g:
            out += textwrap.wrap(g, max(10, width - 4), initial_indent="  # ", subsequent_indent="  # ",
                                 break_on_hyphens=False)
    return out


def say(key: str, lang: str, **fields) -> str:
    """The message `key` in `lang` ("en" or "es"), formatted with `fields` (`param`: a parameter id;
    a number with `lang`'s decimal sign, fbcli/numerals.py). A key written in two forms, "KEY.one"
    and "KEY.many", is chosen by the count `fields["n"]`."""
    if key not in MESSAGES:
        key += ".one" if fields.get("n") == 1 else ".many"
    en, es = MESSAGES[key]
    fields.setdefault("obj_es", OBJECTS_ES.get(fields.get("obj", ""), fields.get("obj", "")))
    fields.setdefault("other_es", OBJECTS_ES.get(fields.get("other", ""), fields.get("other", "")))
    for role in ("obj", "other"):
        for k, v in agreement(fields.get(role, ""), role).items():
            fields.setdefault(k, v)
    fields.setdefault("place_es", PLACES_ES.get(fields.get("place", ""), fields.get("place", "")))
    fields.setdefault("place_en", PLACES_EN.get(fields.get("place", ""), fields.get("place", "")))
    fields.setdefault("de_place_es", _de(fields["place_es"]))
    fields.setdefault("task_es", TASKS_ES.get(fields.get("task", ""), fields.get("task", "")))
    fields.setdefault("task_en", TASKS_EN.get(fields.get("task", ""), fields.get("task", "")))
    fields.setdefault("at", place_at(fields.get("place"), fields.get("region"), lang))
    if "param" in fields:                                     # an id ("place.x") -> its name here
        fields["param"] = param_name(fields["param"], lang)
        fields["Param"] = fields["param"][:1].upper() + fields["param"][1:]
    return (es if lang == "es" else en).format(**localised(fields, lang))


def agreement(name: str, role: str = "obj") -> dict[str, str]:
    """The words that agree in number with the object `name` (PLURAL_OBJECTS), as say() fields of `role`
    ("obj" | "other"): {obj_is} is / are, {obj_lies}, {obj_goes}, {obj_was}, {obj_stays}, {obj_it} it / them,
    {obj_they} it / they; «{obj_esta}» está / están, «{obj_estaba}», «{obj_puede}», «{obj_queda}», «{obj_lo}»
    lo / los / la / las (the gender of the Spanish name's article); and the
    Spanish name and verb capitalised to open a sentence ({Obj_es}, {Obj_esta})."""
    many = name in PLURAL_OBJECTS
    words = dict(zip(("is", "lies", "goes", "was", "it", "they", "stays", "esta", "estaba", "puede", "lo", "queda"),
                     ("are", "lie", "go", "were", "them", "they", "stay", "están", "estaban", "pueden", "los",
                      "quedan") if many else
                     ("is", "lies", "goes", "was", "it", "it", "stays", "está", "estaba", "puede", "lo", "queda")))
    es = OBJECTS_ES.get(name, name)
    if es.startswith(("la ", "las ")):                    # «la llave inglesa»: «la», not «lo»
        words["lo"] = "las" if many else "la"
    out = {f"{role}_{k}": v for k, v in words.items()}
    out[role[:1].upper() + role[1:] + "_es"] = es[:1].upper() + es[1:]
    out[role[:1].upper() + role[1:] + "_esta"] = words["esta"][:1].upper() + words["esta"][1:]
    return out


def _de(name_es: str) -> str:
    """«de» before a Spanish name with its article: «de la mesa», «del punto de entrega»."""
    return "del " + name_es[3:] if name_es.startswith("el ") else "de " + name_es


def label(key: str, lang: str) -> str:
    """A word of the screen (LABELS) in `lang`."""
    en, es = LABELS[key]
    return es if lang == "es" else en


def event_word(kind: str, lang: str) -> str:
    """A logged event's name in a history row."""
    en, es = EVENTS.get(kind, (kind, kind))
    return es if lang == "es" else en


def step_error(text: str | None, lang: str) -> str:
    """A robot step's error (English in a StepResult) in `lang`; unknown ones stay as they are."""
    if not text or lang != "es":
        return text or ""
    for pattern, es in STEP_ERRORS_ES:
        m = re.fullmatch(pattern, text.strip())
        if m is None:
            continue
        names = [g for g in m.groups() if g in OBJECTS_ES or g in PLACES_ES]
        obj = OBJECTS_ES.get(names[0], names[0]) if names and names[0] in OBJECTS_ES else ""
        place = PLACES_ES.get(names[-1], names[-1]) if names and names[-1] in PLACES_ES else ""
        return in_words(es.format(*m.groups(), obj=obj, place=place), lang)
    return text


def robot_failed(step, lang: str) -> str:
    """"The robot could not do that: …" for a failed StepResult, its error in `lang`."""
    why = step_error(step.error, lang) or (step_name(step.op, lang) if lang == "es" else step.op)
    return say("robot_failed", lang, why=why)


# A move on the table along x and y, as words: (English +, English -), (Spanish +, Spanish -).
SHIFT_WORDS = {"place.x": (("to the right", "to the left"), ("a la derecha", "a la izquierda")),
               "place.y": (("farther", "closer"), ("más lejos", "más cerca"))}
SHIFT_MIN = 0.0005      # m: a coordinate that moved less than this is not said to have moved


def shift_text(first, to, lang: str) -> str:
    """How far and which way a place moved on the table, from world (x, y) `first` to `to`, with
    where it is now: "3.3 cm to the right (place x +0.721 m)" / «3.3 cm a la derecha (la x del
    lugar en +0.721 m)»."""
    parts, where = [], []
    for name, a, b in zip(SHIFT_WORDS, first, to):
        d = float(b) - float(a)
        if abs(d) < SHIFT_MIN:
            continue
        en, es = SHIFT_WORDS[name]
        words = es if lang == "es" else en
        parts.append(f"{number(abs(d) * 100, '.1f', lang)} cm {words[0] if d > 0 else words[1]}")
        where.append(f"{param_name(name, lang)} {'en ' if lang == 'es' else ''}{number(float(b), '+.3f', lang)} m")
    if not parts:
        return "a menos de 1 mm" if lang == "es" else "less than 1 mm away"
    return f"{and_list(parts, lang)} ({', '.join(where)})"


def world_text(spec, x: float, lang: str) -> str:
    """A normalised value in its parameter's world units: "+0.215 m", "26.2 %", "10.9 N" («+0,215 m»)."""
    w = float(spec.to_world(x))
    return f"{number(w, '+.3f', lang)} m" if spec.unit == "m" else f"{number(w, '.1f', lang)} {spec.unit}"


def delta_text(spec, delta: float | None, lang: str) -> str:
    """A normalised displacement in world units: "-5.6 cm", "+4.0 %" («-5,6 cm»)."""
    d = float(delta or 0.0) * (spec.world_hi - spec.world_lo)
    return f"{number(d * 100, '+.1f', lang)} cm" if spec.unit == "m" else f"{number(d, '+.1f', lang)} {spec.unit}"
