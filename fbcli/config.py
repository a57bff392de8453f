"""The TOML config file: defaults for user, task database, model, rules, language, plot style and history size."""
from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path

from platformdirs import user_config_dir

from fbcli.domain import FAMILIES
from fbcli.inputs import Refused, read_limited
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


def load(explicit: str | None = None) -> tuple[Config, list[str]]:
    """The config and the warnings about it; a bad file gives warnings and the defaults, never an error."""
    path = config_path(explicit)
    shown = visible(str(path))
    try:
        text = read_limited(path, MAX_CONFIG_BYTES)
    except FileNotFoundError:
        return Config(), ([f"config file {shown} not found; using the defaults"] if explicit else [])
    except (OSError, UnicodeDecodeError, Refused) as e:
        why = e.strerror if isinstance(e, OSError) and e.strerror else str(e)
        return Config(), [f"cannot read config file {shown}: {visible(why)}; using the defaults"]
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        return Config(), [f"config file {shown}: {visible(e)}; using the defaults"]
    except RecursionError:
        return Config(), [f"config file {shown}: nested too deeply; using the defaults"]
    known = {f.name for f in fields(Config)}
    values, warnings = {}, []
    lines = text.splitlines()
    for key, val in data.items():
        where = next((f"line {i + 1}" for i, ln in enumerate(lines) if ln.strip().startswith(key)), "")
        if key not in known:
            warnings.append(f"config file {shown} {where}: unknown key '{visible(key)}' ignored")
        elif key == "shared_priors":
            if isinstance(val, bool):
                values[key] = val
            else:
                warnings.append(f"config file {shown} {where}: 'shared_priors' must be true or false")
        elif key == "history_size":
            if isinstance(val, int) and not isinstance(val, bool) and 0 < val <= 10**6:
                values[key] = val
            else:
                warnings.append(f"config file {shown} {where}: 'history_size' must be a positive integer")
        elif key == "user" and (not isinstance(val, str) or not val.strip() or "\x00" in val or len(val) > 1000):
            warnings.append(f"config file {shown} {where}: 'user' must be a non-empty name; "
                            "the default user is used ($FBCLI_USER, else the OS user)")
        elif key == "db" and (not isinstance(val, str) or not val.strip() or "\x00" in val or len(val) > 4096):
            warnings.append(f"config file {shown} {where}: 'db' must be a file path or a postgresql:// URL; "
                            "the default database is used ($FBCLI_DB, else the user data dir)")
        elif not isinstance(val, str) or (key in CHOICES and val not in CHOICES[key]):
            allowed = " | ".join(CHOICES.get(key, ("a string",)))
            warnings.append(f"config file {shown} {where}: '{key}' must be {allowed}; using the default")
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
