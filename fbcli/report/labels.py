"""Words of the report's tables and plots, in English and Spanish (the JSON keys stay English)."""
from __future__ import annotations

from fbcli.domain import TASKS_ES

LABELS = {
    "title": ("fbcli report", "informe de fbcli"),
    "overview": ("{users}, {keys}, {runs} from {events}", "{users}, {keys}, {runs} de {events}"),
    "empty": ("No executions in the log{which}: nothing has been corrected or approved yet.",
              "No hay ejecuciones en el registro{which}: aún no se ha corregido ni aprobado nada."),
    "empty_filtered": ("No executions match the filter ({which}).",
                       "Ninguna ejecución cumple el filtro ({which})."),
    "summary": ("Summary (per user and task key)", "Resumen (por usuario y tarea)"),
    "methods": ("Model families and update rules compared", "Familias de modelos y reglas comparadas"),
    "user": ("user", "usuario"), "key": ("task key", "tarea"), "runs": ("runs", "ejec."),
    "corr": ("corr.", "corr."), "first": ("first", "1.ª"), "later": ("later", "después"),
    "clean": ("1st zero", "1.ª cero"), "ok": ("OK", "OK"), "undone": ("undone", "desh."),
    "reset": ("reset", "rein."), "family": ("family", "familia"), "rules": ("rules", "reglas"),
    "seqs": ("keys", "tareas"), "n": ("#", "n.º"), "params": ("after it: centre ± dispersion",
                                                          "después: centro ± dispersión"),
    "curve": ("corrections per execution", "correcciones por ejecución"),
    "dispersion": ("dispersion per execution ({param})", "dispersión por ejecución ({param})"),
    "dispersion_all": ("dispersion per execution", "dispersión por ejecución"),
    "execution": ("execution", "ejecución"), "yes": ("yes", "sí"), "no": ("no", "no"),
    "median_note": ("first, later: corrections on the first run and the median on later runs; "
                    "1st zero: the number of the first run with no correction",
                    "1.ª, después: correcciones en la primera ejecución y mediana en las siguientes; "
                    "1.ª cero: el número de la primera ejecución sin corrección"),
    "segment_note": ("Executions are recovered from the feedback logged (docs/interfaces.md): a run "
                     "with no correction and no OK leaves nothing to count.",
                     "Las ejecuciones se reconstruyen a partir de las correcciones registradas "
                     "(docs/interfaces.md): una ejecución sin corrección ni OK no deja nada que contar."),
    "no_progress": ("No progress yet for {who}: correct or approve a run first.",
                    "Aún no hay progreso de {who}: corrige o aprueba una ejecución antes."),
    "progress": ("Progress of {user}:", "Progreso de {user}:"),
    "sentence": ("{user}: {runs}, {corr}; first run {first}, later runs "
                 "{later} (median); first run with none: {clean}; {ok}, {undone}, {resets}",
                 "{user}: {runs}, {corr}; primera {first}, siguientes {later} "
                 "(mediana); primera sin ninguna: {clean}; {ok}, {undone}, {resets}"),
}


def empty_line(doc: dict, lang: str) -> str:
    """What a report with no executions says: that nothing matches the filter when `doc` was built
    with one (task, --since; users only when other than every user), else that nothing is logged."""
    f = doc.get("filters") or {}
    es = lang == "es"
    users, task, since = f.get("users") or [], f.get("task"), f.get("since")
    if not (task or since):
        return label("empty", lang, which=(" (" + ", ".join(users) + ")") if users else "")
    which = []
    if users:
        which.append(("usuario " if es else "user ") + ", ".join(users))
    if task:
        which.append(f"tarea {TASKS_ES.get(task, task)}" if es else f"task {task}")
    if since:
        which.append(("desde " if es else "since ") + str(since))
    return label("empty_filtered", lang, which=", ".join(which))


def label(key: str, lang: str, **kw) -> str:
    """The report's word or sentence `key` in `lang`, formatted with `kw`."""
    en, es = LABELS[key]
    text = es if lang == "es" else en
    return text.format(**kw) if kw else text
