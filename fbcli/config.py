"""The TOML config file: defaults for user, task database, model, rules, language, plot style and history size."""
from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path

from platformdirs import user_config_dir

from fbcli.domain import FAMILIES
from fbcli.inputs import Refused, os_reason, read_limited
from fbcli.lang import operator_lang
from fbcli.sanitise import visible
from taskdb import default_db_path

#: A config file is a few lines; anything larger is refused unread (so /dev/zero cannot fill memory).
MAX_CONFIG_BYTES = 1024 * 1024
CHOICES = {"model": FAMILIES, "rules": ("adaptive", "paper"), "lang": ("auto", "en", "es"),
           "plot": ("unicode", "ascii"), "plots": ("all", "changed", "none")}


@dataclass(frozen=True)
class Config:
    user: str | None = None
    db: str | None = None            # a task database file or a postgresql:// URL (docs/taskdb.md)
    model: str | None = None
    rules: str | None = None
    lang: str | None = None
    plot: str | None = None
    plots: str | None = None          # which plots after a turn: all | changed | none
    history_size: int = 1000
    shared_priors: bool | None = None


def config_path(explicit: str | None = None) -> Path:
    """--config, else $FBCLI_CONFIG, else the user config dir's fbcli/config.toml."""
    if explicit:
        return Path(explicit)
    if os.environ.get("FBCLI_CONFIG"):
        return Path(os.environ["FBCLI_CONFIG"])
    return Path(user_config_dir("fbcli")) / "config.toml"


def load(explicit: str | None = None, lang: str | None = None) -> tuple[Config, list[str]]:
    """The config and the warnings about it; a bad file gives warnings and the defaults, never an
    error. The warnings are in `lang` ("en" | "es"), else the config's own lang, else the locale's."""
    cfg, warnings = _load(explicit)
    lang = operator_lang(lang if lang in ("en", "es") else cfg.lang)
    return cfg, [es if lang == "es" else en for en, es in warnings]


def _load(explicit: str | None) -> tuple[Config, list[tuple[str, str]]]:
    """load's config and its warnings, each as (English, Spanish)."""
    path = config_path(explicit)
    shown = visible(str(path))
    try:
        text = read_limited(path, MAX_CONFIG_BYTES)
    except FileNotFoundError:
        return Config(), ([(f"config file {shown} not found; using the defaults",
                            f"no existe el archivo de configuración {shown}; uso los valores por defecto")]
                          if explicit else [])
    except (OSError, UnicodeDecodeError, Refused) as e:
        if isinstance(e, Refused):
            why = (e.en, e.es)
        elif isinstance(e, UnicodeDecodeError):
            why = (f"not UTF-8 (byte {e.start}: {e.reason})", f"no es UTF-8 (el byte {e.start} no vale)")
        else:
            why = os_reason(e)
        return Config(), [(f"cannot read config file {shown}: {visible(why[0])}; using the defaults",
                           f"no se puede leer el archivo de configuración {shown}: {visible(why[1])}; "
                           "uso los valores por defecto")]
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        return Config(), [(f"config file {shown}: {visible(e)}; using the defaults",
                           f"archivo de configuración {shown}: TOML no válido ({visible(e)}); uso los valores "
                           "por defecto")]
    except RecursionError:
        return Config(), [(f"config file {shown}: nested too deeply; using the defaults",
                           f"archivo de configuración {shown}: anidado demasiado; uso los valores por defecto")]
    known = {f.name for f in fields(Config)}
    values, warnings = {}, []
    lines = text.splitlines()
    for key, val in data.items():
        n = next((i + 1 for i, ln in enumerate(lines) if ln.strip().startswith(key)), None)
        at = (f"config file {shown}" + (f" line {n}" if n else ""),
              f"archivo de configuración {shown}" + (f", línea {n}" if n else ""))

        def warn(en: str, es: str) -> None:
            warnings.append((f"{at[0]}: {en}", f"{at[1]}: {es}"))
        if key not in known:
            warn(f"unknown key '{visible(key)}' ignored", f"clave desconocida «{visible(key)}», no se tiene en cuenta")
        elif key == "shared_priors":
            if isinstance(val, bool):
                values[key] = val
            else:
                warn("'shared_priors' must be true or false", "«shared_priors» debe ser true o false")
        elif key == "history_size":
            if isinstance(val, int) and not isinstance(val, bool) and 0 < val <= 10**6:
                values[key] = val
            else:
                warn("'history_size' must be a positive integer", "«history_size» debe ser un entero positivo")
        elif key == "user" and (not isinstance(val, str) or not val.strip() or "\x00" in val or len(val) > 1000):
            warn("'user' must be a non-empty name; the default user is used ($FBCLI_USER, else the OS user)",
                 "«user» debe ser un nombre no vacío; uso el usuario por defecto ($FBCLI_USER, si no el del sistema)")
        elif key == "db" and (not isinstance(val, str) or not val.strip() or "\x00" in val or len(val) > 4096):
            warn("'db' must be a file path or a postgresql:// URL; the default database is used "
                 "($FBCLI_DB, else the user data dir)",
                 "«db» debe ser la ruta de un archivo o una URL postgresql://; uso la base de datos por defecto "
                 "($FBCLI_DB, si no el directorio de datos del usuario)")
        elif not isinstance(val, str) or (key in CHOICES and val not in CHOICES[key]):
            allowed = " | ".join(CHOICES.get(key, ("a string",)))
            allowed_es = " | ".join(CHOICES.get(key, ("un texto",)))
            warn(f"'{key}' must be {allowed}; using the default", f"«{key}» debe ser {allowed_es}; uso el valor por defecto")
        else:
            values[key] = val
    return Config(**values), warnings


def database(flag: str | None, explicit_config: str | None = None) -> str:
    """Which task database: --db, else $FBCLI_DB, else the config's `db`, else the user data dir's file."""
    if flag:
        return flag
    if os.environ.get("FBCLI_DB"):
        return default_db_path()
    cfg, _ = load(explicit_config)
    return cfg.db or default_db_path()
