"""The one fold of typed text's compatibility forms, for utterances (fbcli/language/normalise.py) and user names (taskdb/names.py)."""
from __future__ import annotations

import unicodedata

# The compatibility forms NFKC folds here: full- and half-width forms ("ＯＫ", "２ｃｍ", "？") and
# letters of a mathematical font ("𝐎𝐊"). Not the rest of NFKC: "nº" would read "no", "…" three dots,
# "Mª" "Ma".
_FOLDED_FORMS = ("<wide>", "<narrow>", "<font>")


def _fold_char(c: str) -> str:
    return unicodedata.normalize("NFKC", c) if unicodedata.decomposition(c).startswith(_FOLDED_FORMS) else c


def folded(text: str) -> str:
    """`text` with its width and font forms NFKC-folded (above), then NFC-normalised: "ＯＫ" is
    "OK", accents composed. Each folded character stays one character."""
    if text.isascii():
        return text
    return unicodedata.normalize("NFC", "".join(_fold_char(c) for c in text))
