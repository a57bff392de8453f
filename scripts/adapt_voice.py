#!/usr/bin/env python3
"""Estimate an MLLR mean transform of the shipped en-us model on the calibration part of the fixtures.

    .venv/bin/python scripts/adapt_voice.py [--out fbcli/voice/data/en-us.mllr] [--iterations 2]
                                            [--sets espeak,natural] [--conditions clean] [--silence]
                                            [--no-prime]

sphinxtrain (bw, mllr_solve) is not installed here and not packaged, so this does what they would,
with numpy, from pocketsphinx's own pieces:

* the features: the recogniser's own (fbcli/voice/features.py: pocketsphinx's front end through
  ctypes, from the state the recogniser decodes from; tests/test_voice_adapt.py checks that decoding
  these cepstra gives the same hypothesis and score as decoding the audio), then batch CMN and the
  1s_c_d_dd deltas as pocketsphinx computes them;
* the alignment: the decoder forced to the calib sentence's words (`set_align_text`, then
  `set_alignment`): each frame's phone, whose codebook it is (the model is phonetically tied: one
  codebook of 128 Gaussians per base phone and per stream);
* each frame's Gaussian posteriors within its codebook (per stream, without the senone's mixture
  weights), and the standard MLLR solution for diagonal covariances (Leggetter and Woodland 1995):
  per stream f and row i, w_i = G_i^-1 k_i with G_i = sum_m occ_m / var_mi xi_m xi_m', k_i = sum_m
  x_mi / var_mi xi_m, xi_m = [1, mu_m] — one global transform (pocketsphinx applies class 0 only),
  block-diagonal over the model's three streams (cepstra, deltas, double deltas).

The file written is the text format pocketsphinx's `-mllr` reads (ps_mllr_read): classes, streams,
then per stream its length, A (row by row), b and the variance scale h (1: means only). Only the
calib part is read (docs/voice.md, "Adaptation").
"""
from __future__ import annotations

import ctypes
import glob
import re
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "scripts"))

from fbcli.voice import denoise, evaluate  # noqa: E402
from fbcli.voice.decoder import NOISE_PRIME  # noqa: E402
from fbcli.voice.features import Cepstra  # noqa: E402
from fbcli.voice.models import find_model  # noqa: E402

OUT = ROOT / "fbcli" / "voice" / "data" / "en-us.mllr"
VARFLOOR = 1e-4          # pocketsphinx's default -varfloor


def features(cep: np.ndarray) -> np.ndarray:
    """(frames, 39): batch CMN (the mean over frames with c0 >= 0, as cmn.c), then 1s_c_d_dd: c, c[t+2] -
    c[t-2], (c[t+3] - c[t-1]) - (c[t+1] - c[t-3]), the ends padded with the first and last frame."""
    c = cep.astype(np.float64)
    keep = c[:, 0] >= 0
    c = c - (c[keep] if keep.any() else c).mean(axis=0)
    p = np.concatenate([np.repeat(c[:1], 3, axis=0), c, np.repeat(c[-1:], 3, axis=0)])
    n = len(c)
    at = lambda k: p[3 + k:3 + k + n]          # noqa: E731 - c[t + k]
    return np.hstack([c, at(2) - at(-2), (at(3) - at(-1)) - (at(1) - at(-3))])


def read_gauden(path: str) -> np.ndarray:
    """A sphinx-3 binary Gaussian parameter file: (codebooks, streams, densities, 13)."""
    b = Path(path).read_bytes()
    i = b.index(b"endhdr\n") + 7
    h = np.frombuffer(b, dtype="<u4", count=8, offset=i)
    assert h[0] == 0x11223344, "byte order"
    n_mgau, n_feat, n_density = (int(v) for v in h[1:4])
    lens = [int(v) for v in h[4:4 + n_feat]]
    assert len(set(lens)) == 1, "streams of one length"
    off = i + 4 * (4 + n_feat + 1)
    data = np.frombuffer(b, dtype="<f4", count=n_mgau * n_density * sum(lens), offset=off)
    return data.reshape(n_mgau, n_feat, n_density, lens[0]).astype(np.float64)


def ciphone_ids(hmm: str) -> dict[str, int]:
    """Base phone name -> its index (= its codebook in a phonetically tied model), from the mdef."""
    import pocketsphinx
    lib = ctypes.CDLL(glob.glob(pocketsphinx.__path__[0] + "/_pocketsphinx*.so")[0])
    lib.bin_mdef_read.restype = ctypes.c_void_p
    lib.bin_mdef_read.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
    lib.bin_mdef_ciphone_str.restype = ctypes.c_char_p
    lib.bin_mdef_ciphone_str.argtypes = [ctypes.c_void_p, ctypes.c_int]
    mdef = lib.bin_mdef_read(None, str(Path(hmm, "mdef")).encode())
    out, i = {}, 0
    while i < 200:
        s = lib.bin_mdef_ciphone_str(mdef, i)
        if not s:
            break
        out[s.decode()] = i
        i += 1
    return out


def words_of(text: str, known: set[str]) -> str | None:
    """The sentence as dictionary words (lower case, punctuation off), None if a word is unknown."""
    words = re.sub(r"[^a-z' ]", " ", text.lower()).split()
    return " ".join(words) if words and all(w in known for w in words) else None


def align(dec, cep: np.ndarray, text: str) -> list[tuple[str, int, int]] | None:
    """[(base phone, first frame, frames)] of the forced alignment of `text` to the utterance's cepstra
    (features.Cepstra), None if it fails. Each pass gets a copy: pocketsphinx normalises it in place."""
    try:
        dec.set_align_text(text)
        dec.start_utt()
        dec.process_cep(cep.tobytes(), full_utt=True)
        dec.end_utt()
        if dec.hyp() is None:
            return None
        dec.set_alignment()
        dec.start_utt()
        dec.process_cep(cep.tobytes(), full_utt=True)
        dec.end_utt()
        al = dec.get_alignment()
    except RuntimeError:
        return None
    return [(p.name, p.start, p.duration) for p in al.phones()] if al is not None else None


def log_gauss(o: np.ndarray, mean: np.ndarray, var: np.ndarray) -> np.ndarray:
    """(frames, densities) log N(o; mean, diag var) of one stream."""
    inv = 1.0 / var
    quad = (o ** 2) @ inv.T - 2.0 * o @ (mean * inv).T + np.sum(mean ** 2 * inv, axis=1)
    return -0.5 * (quad + np.sum(np.log(2 * np.pi * var), axis=1))


def transform_means(means: np.ndarray, A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Means after the transform, as gauden_mllr_transform applies it (A, b: per stream)."""
    return np.einsum("fij,cfdj->cfdi", A, means) + b[None, :, None, :]


def estimate(stats, means: np.ndarray, var: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(A (streams, 13, 13), b (streams, 13)) from the occupancies and first-order sums."""
    occ, first = stats                             # (cb, f, d), (cb, f, d, 13)
    n_feat, dim = means.shape[1], means.shape[3]
    A, b = np.zeros((n_feat, dim, dim)), np.zeros((n_feat, dim))
    for f in range(n_feat):
        mu = means[:, f].reshape(-1, dim)
        xi = np.hstack([np.ones((len(mu), 1)), mu])         # (M, 14)
        g = occ[:, f].reshape(-1)
        x = first[:, f].reshape(-1, dim)
        iv = 1.0 / var[:, f].reshape(-1, dim)
        for i in range(dim):
            G = (xi * (g * iv[:, i])[:, None]).T @ xi
            k = xi.T @ (x[:, i] * iv[:, i])
            w = np.linalg.solve(G + 1e-6 * np.eye(dim + 1), k)
            b[f, i], A[f, i] = w[0], w[1:]
    return A, b


def write_mllr(path: Path, A: np.ndarray, b: np.ndarray) -> None:
    lines = ["1", str(len(A))]
    for f in range(len(A)):
        lines.append(str(A.shape[1]))
        lines.extend(" ".join(f"{v:.6f}" for v in row) for row in A[f])
        lines.append(" ".join(f"{v:.6f}" for v in b[f]))
        lines.append(" ".join("1.0" for _ in b[f]))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n", encoding="ascii")


def accumulate(utts, means, var, cb_of: dict[str, int], silence: bool):
    """Occupancies and first-order sums over the aligned frames of `utts` [(features, alignment)]."""
    n_cb, n_feat, n_den, dim = means.shape
    occ, first = np.zeros((n_cb, n_feat, n_den)), np.zeros((n_cb, n_feat, n_den, dim))
    for feats, phones in utts:
        for name, start, dur in phones:
            if name not in cb_of or (name == "SIL" and not silence) or name.startswith("+"):
                continue
            cb = cb_of[name]
            o = feats[start:start + dur]
            for f in range(n_feat):
                of = o[:, f * dim:(f + 1) * dim]
                ll = log_gauss(of, means[cb, f], var[cb, f])
                post = np.exp(ll - ll.max(axis=1, keepdims=True))
                post /= post.sum(axis=1, keepdims=True)
                occ[cb, f] += post.sum(axis=0)
                first[cb, f] += post.T @ of
    return occ, first


def fold_of(fx) -> int:
    import zlib
    from voice_levers import FOLDS
    return zlib.crc32(f"{fx.set}/{fx.file}".encode()) % FOLDS


def main(argv: list[str]) -> int:
    from pocketsphinx import Decoder
    out = Path(argv[argv.index("--out") + 1]) if "--out" in argv else OUT
    iterations = int(argv[argv.index("--iterations") + 1]) if "--iterations" in argv else 2
    sets = argv[argv.index("--sets") + 1].split(",") if "--sets" in argv else ["espeak", "natural"]
    conditions = argv[argv.index("--conditions") + 1].split(",") if "--conditions" in argv else ["clean"]
    silence = "--silence" in argv
    # --exclude-fold K: leave out the files of fold K (scripts/voice_levers.fold_of), to score the
    # adaptation on files it was not estimated on (voice_levers.py --mllr-cv)
    exclude = int(argv[argv.index("--exclude-fold") + 1]) if "--exclude-fold" in argv else None
    model = find_model("en")
    def decoder(**kw):
        return Decoder(hmm=model.hmm, dict=model.dictionary, lm=None, samprate=16000, logfn="/dev/null",
                       bestpath=False, **kw)
    prime = NOISE_PRIME and "--no-prime" not in argv            # --no-prime: features from the initial state
    fe = Cepstra.of(decoder(), prime)               # the recogniser's features (fbcli/voice/decoder.py)
    cb_of = ciphone_ids(model.hmm)
    means0 = read_gauden(str(Path(model.hmm, "means")))
    var = np.maximum(read_gauden(str(Path(model.hmm, "variances"))), VARFLOOR)
    known = model.words()
    data = []                                       # (cepstra, features, words) of the calib sentences
    for s in sets:
        fxs = evaluate.fixtures(s)
        for fx in fxs:
            if fx.part != "calib" or not fx.in_grammar or (exclude is not None and fold_of(fx) == exclude):
                continue
            text = words_of(fx.utterance, known)
            if text is None:
                continue
            for c in conditions:
                cep = fe(denoise.prepare(evaluate.noisy(fx, c, fxs))[0].samples)
                data.append((cep, features(cep), text))
    A = np.stack([np.eye(means0.shape[3])] * means0.shape[1])
    b = np.zeros((means0.shape[1], means0.shape[3]))
    for it in range(iterations):
        dec = decoder(**({"mllr": str(out)} if it else {}))
        utts = [(f, al) for cep, f, text in data if (al := align(dec, cep, text))]
        stats = accumulate(utts, transform_means(means0, A, b), var, cb_of, silence)   # posteriors: the model as adapted so far
        A, b = estimate(stats, means0, var)
        write_mllr(out, A, b)
        frames = sum(len(al) for _, al in utts)
        print(f"iteration {it + 1}: {len(utts)} of {len(data)} sentences aligned ({frames} phones); "
              f"|A - I| {np.abs(A - np.eye(A.shape[1])).max():.3f}, |b| {np.abs(b).max():.3f} -> {out}",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
