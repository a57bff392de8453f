"""Acoustic models: where each language's model lives, so a new one plugs in without code.

A model is a directory with
  * an acoustic model (a sub-directory holding `mdef`, `means`, ... — CMUSphinx layout),
  * a pronunciation dictionary (`*.dict`),
  * optionally a phone language model (`*phone*.lm.bin`), which gives the
    phone-loop score that confidence is measured against (see decoder.py).

Looked for, per language, in order: `$FBCLI_VOICE_MODEL_<LANG>` (e.g.
FBCLI_VOICE_MODEL_ES=/opt/cmusphinx-es-5.2), then `<user data dir>/fbcli/voice/<lang>/`;
English falls back to the en-us model that the pocketsphinx wheel ships.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from platformdirs import user_data_dir

from fbcli.voice.errors import VoiceError, extra_missing

LANGS = ("en", "es")
# fbcli's MLLR mean transform of the bundled en-us model, estimated on the calib part of the voice
# fixtures (scripts/adapt_voice.py; docs/voice.md, "Adaptation")
BUNDLED_MLLR = Path(__file__).resolve().parent / "data" / "en-us.mllr"
# and one estimated on the calib part's noisy recordings as the front end cleans them, for those
BUNDLED_MLLR_DENOISED = Path(__file__).resolve().parent / "data" / "en-us-denoised.mllr"


@dataclass(frozen=True)
class AcousticModel:
    lang: str
    hmm: str                     # acoustic model directory
    dictionary: str              # pronunciation dictionary file
    phone_lm: str | None         # phone language model (None: confidence from the posterior only)
    source: str                  # where it was found, for messages
    mllr: str | None = None      # an MLLR mean transform pocketsphinx applies to the model (`-mllr`), or None
    mllr_denoised: str | None = None   # one for recordings the front end cleaned (None: the model as it is)

    def words(self) -> set[str]:
        """Every word the dictionary can pronounce (alternates `word(2)` folded in)."""
        out: set[str] = set()
        with open(self.dictionary, encoding="utf-8", errors="replace") as f:
            for line in f:
                w = line.split(None, 1)[0] if line.strip() else ""
                if w:
                    out.add(w.split("(", 1)[0].lower())
        return out


def user_model_dir(lang: str) -> Path:
    return Path(user_data_dir("fbcli")) / "voice" / lang


def from_directory(lang: str, d: Path, source: str) -> AcousticModel:
    """Read a model directory laid out as described above; VoiceError if incomplete."""
    if not d.is_dir():
        raise VoiceError(f"{source}: {d} is not a directory", f"{source}: {d} no es un directorio")
    hmm = next((p.parent for p in sorted(d.rglob("mdef"))), None)
    dicts = sorted(d.rglob("*.dict"))
    if hmm is None or not dicts:
        raise VoiceError(
            f"{d} is not a complete acoustic model: it needs a CMUSphinx model directory (with mdef) "
            f"and a pronunciation dictionary (*.dict)",
            f"{d} no es un modelo acústico completo: necesita un directorio de modelo CMUSphinx "
            f"(con mdef) y un diccionario de pronunciación (*.dict)")
    phone = next(iter(sorted(d.rglob("*phone*.lm.bin"))), None)
    mllr = next(iter(sorted([*d.rglob("*.mllr"), *d.rglob("mllr_matrix")])), None)
    return AcousticModel(lang, str(hmm), str(dicts[0]), str(phone) if phone else None, source,
                         str(mllr) if mllr else None)


def bundled_en() -> AcousticModel:
    """The en-us model inside the pocketsphinx wheel."""
    try:
        from pocketsphinx import get_model_path    # lazy: the optional voice extra
    except ImportError:
        raise extra_missing() from None
    base = Path(get_model_path())
    mllr = BUNDLED_MLLR if BUNDLED_MLLR.is_file() else None
    denoised = BUNDLED_MLLR_DENOISED if BUNDLED_MLLR_DENOISED.is_file() else None
    return AcousticModel("en", str(base / "en-us" / "en-us"), str(base / "en-us" / "cmudict-en-us.dict"),
                         str(base / "en-us" / "en-us-phone.lm.bin"), "pocketsphinx en-us",
                         str(mllr) if mllr else None, str(denoised) if denoised else None)


def no_model(lang: str) -> VoiceError:
    var = f"FBCLI_VOICE_MODEL_{lang.upper()}"
    where = user_model_dir(lang)
    if lang == "es":
        return VoiceError(
            "no Spanish acoustic model is installed, so Spanish speech cannot be recognised here "
            "(typed Spanish works). To add one: unpack a CMUSphinx Spanish model (e.g. "
            f"cmusphinx-es-5.2: its acoustic model directory and es.dict) into {where} or point "
            f"{var} at it; fbcli then builds the recogniser's grammar from the Spanish side of "
            "grammars/spanish_english.lark.",
            "no hay ningún modelo acústico español instalado, así que aquí no se reconoce el habla "
            "en español (el español escrito sí funciona). Para añadir uno: descomprime un modelo "
            f"español de CMUSphinx (p. ej. cmusphinx-es-5.2: su directorio de modelo acústico y es.dict) "
            f"en {where} o apunta {var} a él; fbcli genera entonces la gramática del reconocedor "
            "a partir de la parte española de grammars/spanish_english.lark.")
    return VoiceError(f"no acoustic model for language '{lang}' (put one in {where} or set {var})",
                      f"no hay modelo acústico para el idioma «{lang}» (ponlo en {where} o define {var})")


def find_model(lang: str = "en") -> AcousticModel:
    """The acoustic model for `lang`: environment, then the user data dir, then the bundled one."""
    if lang not in LANGS:
        raise no_model(lang)
    var = f"FBCLI_VOICE_MODEL_{lang.upper()}"
    if os.environ.get(var):
        return from_directory(lang, Path(os.environ[var]), var)
    d = user_model_dir(lang)
    if d.is_dir() and any(d.iterdir()):
        return from_directory(lang, d, str(d))
    if lang == "en":
        return bundled_en()
    raise no_model(lang)
