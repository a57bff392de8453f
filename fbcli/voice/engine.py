"""Build a recogniser for a language: model, generated JSGF, compiled FSG (cached by content)."""
from __future__ import annotations

import hashlib
import tempfile
from dataclasses import dataclass
from pathlib import Path

from platformdirs import user_cache_dir

from fbcli.voice import fsg, jsgf, spoken_forms
from fbcli.voice.decoder import Recognizer
from fbcli.voice.models import AcousticModel, find_model


def _generator_digest() -> str:
    """The generator's own source and the spoken forms, so a changed jsgf.py, fsg.py or
    spoken_forms.py never reuses an old cache entry."""
    return hashlib.sha256(b"".join(Path(m.__file__).read_bytes() for m in (jsgf, fsg, spoken_forms))).hexdigest()


@dataclass(frozen=True)
class CompiledGrammar:
    jsgf_path: str
    fsg_path: str
    states: int
    arcs: int
    words: int
    cached: bool


def cache_dir() -> Path:
    """`<user cache dir>/fbcli/voice`, or a temporary directory where that is not writable."""
    d = Path(user_cache_dir("fbcli")) / "voice"
    try:
        d.mkdir(parents=True, exist_ok=True)
        return d
    except OSError:
        return Path(tempfile.mkdtemp(prefix="fbcli-voice-"))


def compile_grammar(model: AcousticModel, lark_text: str | None = None, directory: Path | None = None,
                    ) -> CompiledGrammar:
    """The JSGF of the model's language side of the .lark and its minimal FSG, written once per content."""
    text = lark_text if lark_text is not None else jsgf.grammar_text()
    parts = (_generator_digest(), model.lang, model.dictionary, text)
    key = hashlib.sha256("\0".join(parts).encode()).hexdigest()[:16]
    d = directory or cache_dir()
    jp, fp = d / f"fbcli-{model.lang}-{key}.jsgf", d / f"fbcli-{model.lang}-{key}.fsg"
    cached = jp.is_file() and fp.is_file()
    if cached:                     # the sizes are read back from the FSG: no automaton is rebuilt
        gram = jp.read_text(encoding="utf-8")
        states, arcs = fsg.sizes_of_fsg_text(fp.read_text(encoding="utf-8"))
    else:
        words = model.words()
        gram = jsgf.generate(text, model.lang, known_word=words.__contains__)
        dfa = fsg.compile_jsgf(gram)
        states, arcs = dfa.n, dfa.n_arcs
        jp.write_text(gram, encoding="utf-8")
        tmp = fp.with_suffix(".tmp")
        tmp.write_text(fsg.to_fsg_text(dfa), encoding="utf-8")
        tmp.replace(fp)
    return CompiledGrammar(str(jp), str(fp), states, arcs, len(jsgf.vocabulary(gram)), cached)


def open_recognizer(lang: str = "en", lark_text: str | None = None, *, suppress_noise: bool = True,
                    settings: dict | None = None):
    """A ready `Recognizer` for `lang` (VoiceError: no extra, no model for the language); `settings`:
    pocketsphinx options over decoder.DECODER_SETTINGS and front-end options (denoise.FrontEnd)."""
    model = find_model(lang)
    g = compile_grammar(model, lark_text)
    rec = Recognizer(model, g.fsg_path, suppress_noise=suppress_noise, settings=settings)
    rec.grammar = g
    return rec
