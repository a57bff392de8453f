"""The TOML config file: defaults for user, model, rules, language, plot style and history size."""
from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path

from platformdirs import user_config_dir

from fbcli.domain import FAMILIES

CHOICES = {"model": FAMILIES, "rules": ("adaptive", "paper"), "lang": ("auto", "en", "es"),
           "plot": ("unicode", "ascii")}


@dataclass(frozen=True)
class Config:
    user: str | None = None
    model: str | None = None
    rules: str | None = None
    lang: str | None = None
    plot: str | None = None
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
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return Config(), ([f"config file {path} not found; using the defaults"] if explicit else [])
    except (OSError, UnicodeDecodeError) as e:
        return Config(), [f"cannot read config file {path}: {e}; using the defaults"]
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        return Config(), [f"config file {path}: {e}; using the defaults"]
    known = {f.name for f in fields(Config)}
    values, warnings = {}, []
    lines = text.splitlines()
    for key, val in data.items():
        where = next((f"line {i + 1}" for i, ln in enumerate(lines) if ln.strip().startswith(key)), "")
        if key not in known:
            warnings.append(f"config file {path} {where}: unknown key '{key}' ignored")
        elif key == "shared_priors":
            if isinstance(val, bool):
                values[key] = val
            else:
                warnings.append(f"config file {path} {where}: 'shared_priors' must be true or false")
        elif key == "history_size":
            if isinstance(val, int) and not isinstance(val, bool) and 0 < val <= 10**6:
                values[key] = val
            else:
                warnings.append(f"config file {path} {where}: 'history_size' must be a positive integer")
        elif not isinstance(val, str) or (key in CHOICES and val not in CHOICES[key]):
            allowed = " | ".join(CHOICES.get(key, ("a string",)))
            warnings.append(f"config file {path} {where}: '{key}' must be {allowed}; using the default")
        else:
            values[key] = val
    return Config(**values), warnings
