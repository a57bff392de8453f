"""How sure the recogniser is, from what the decoder offers and what the audio says (pure numpy).

A grammar search always returns *some* sentence of the grammar. Whether the speech was
that sentence is judged from six pieces of evidence about one utterance (`Evidence`):

* `ratio`: the per-speech-frame log-likelihood ratio of the grammar path against a free
  phone loop over the same audio (pocketsphinx path scores, log base 1.0001);
* `phone_error`: the edit distance between the phones of the grammar's hypothesis (its
  words' pronunciations) and the phones the free phone loop heard, over the hypothesis'
  phones. Speech the grammar explains is heard as roughly the same phones either way;
  "ten of clubs" forced into "then upwards" is not;
* `word_ratio_min`: the worst word's per-frame ratio against the phone loop over that
  word's own frames (one word bent to fit is enough to doubt the whole);
* `frames_per_phone`: speech frames over the hypothesis' phones (speaking rate against
  what the hypothesis needs: a short hypothesis stretched over long speech is suspect);
* `uncovered`: seconds of speech that no recognised word covers;
* `log_phones`: ln of the hypothesis' phone count (its words' pronunciations). The other
  measures mean less for a short hypothesis — "closer", "slower" — than for a long one: a
  grammar path of three phones fits almost any short sound, so the weight the fit gives the
  ratio depends on the length (this session's calibration part: short right ones scored like
  out-of-grammar speech, and were asked about, not acted on).

A logistic of these (weights in fbcli/voice/calibration.py, fitted by
scripts/calibrate_voice.py on the calibration part of the fixtures only) gives the
confidence c in [0, 1]. Then three outcomes (`decide`): act when c >= the act threshold,
confirm ("Did you say …? yes / no") when c >= the confirm threshold, refuse below. The
thresholds follow the estimated SNR (one pair per band of `calibration.SNR_BANDS`), and a
risky intent (far, fast, or a new command while holding) needs the stricter `act_risky`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

FEATURES = ("ratio", "phone_error", "word_ratio_min", "frames_per_phone", "uncovered", "log_phones")
OUTCOMES = ("act", "confirm", "refuse")


@dataclass(frozen=True)
class Evidence:
    """What one decoded utterance says about whether it was the hypothesis (module docstring)."""

    ratio: float
    phone_error: float
    word_ratio_min: float
    frames_per_phone: float
    uncovered: float
    log_phones: float
    snr_db: float = float("inf")

    def vector(self) -> np.ndarray:
        """The features in FEATURES order, clipped to ranges the calibration saw."""
        return np.array([
            min(max(self.ratio, -40.0), 40.0),
            min(max(self.phone_error, 0.0), 1.5),
            min(max(self.word_ratio_min, -40.0), 40.0),
            min(max(self.frames_per_phone, 0.0), 40.0),
            min(max(self.uncovered, 0.0), 2.0),
            min(max(self.log_phones, 0.0), 5.0),
        ])


def edit_distance(a: Sequence[str], b: Sequence[str]) -> int:
    """Levenshtein distance between two phone sequences."""
    prev = list(range(len(b) + 1))
    for i, x in enumerate(a, 1):
        cur = [i]
        for j, y in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (x != y)))
        prev = cur
    return prev[-1]


def word_ratios(words: Sequence[tuple[int, int, float]], phones: Sequence[tuple[int, int, float]],
                n_frames: int) -> list[float]:
    """Per-frame score of each grammar word (start, end, acoustic score) against the phone
    loop's score over the same frames (the loop's phone scores spread evenly over their frames).
    Scores in the decoder's log units; the result per frame."""
    per_frame = np.zeros(max(n_frames, 1) + 1)
    for start, end, score in phones:
        if end >= start:
            per_frame[start:end + 1] = score / (end - start + 1)
    return [(score - float(per_frame[start:end + 1].sum())) / max(end - start + 1, 1)
            for start, end, score in words]


@dataclass(frozen=True)
class Calibration:
    """A fitted logistic over FEATURES (standardised by `mean` / `scale`) and the outcome bands."""

    mean: tuple[float, ...]
    scale: tuple[float, ...]
    weights: tuple[float, ...]
    bias: float
    bands: tuple[tuple[float, float, float, float], ...]   # (snr_below, act, act_risky, confirm)

    def confidence(self, e: Evidence) -> float:
        """c = 1 / (1 + exp(-(w . (x - mean) / scale + b)))."""
        z = float(np.dot(self.weights, (e.vector() - np.asarray(self.mean)) / np.asarray(self.scale))) + self.bias
        if z < -60:
            return 0.0
        return 1.0 / (1.0 + math.exp(-z))

    def band(self, snr_db: float) -> tuple[float, float, float]:
        """(act, act_risky, confirm) thresholds for a recording of estimated SNR `snr_db`:
        the first band whose `snr_below` the SNR is under (the last band has +inf)."""
        for below, act, risky, conf in self.bands:
            if snr_db < below:
                return act, risky, conf
        return self.bands[-1][1:]

    def decide(self, confidence: float, snr_db: float, risky: bool = False) -> str:
        """"act", "confirm" or "refuse". An act threshold of 1.0 never acts (a band the
        calibration had no rows for: at best a confirmation)."""
        act, act_risky, conf = self.band(snr_db)
        needed = act_risky if risky else act
        if needed < 1.0 and confidence >= needed:
            return "act"
        if confidence >= conf:
            return "confirm"
        return "refuse"

    def to_json(self) -> dict[str, Any]:
        return {"features": list(FEATURES), "mean": list(self.mean), "scale": list(self.scale),
                "weights": list(self.weights), "bias": self.bias, "bands": [list(b) for b in self.bands]}

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> "Calibration":
        if list(d["features"]) != list(FEATURES):
            raise ValueError(f"calibration is for features {d['features']}, not {list(FEATURES)}")
        return cls(tuple(d["mean"]), tuple(d["scale"]), tuple(d["weights"]), float(d["bias"]),
                   tuple(tuple(float(x) for x in b) for b in d["bands"]))


def fit_logistic(x: np.ndarray, y: np.ndarray, l2: float = 1.0, iterations: int = 50
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Standardise `x` and fit a logistic regression with an L2 penalty by Newton's method.

    Returns (mean, scale, weights, bias) for Calibration."""
    mean = x.mean(axis=0)
    scale = x.std(axis=0)
    scale[scale == 0] = 1.0
    z = np.hstack([(x - mean) / scale, np.ones((len(x), 1))])
    w = np.zeros(z.shape[1])
    penalty = np.eye(z.shape[1]) * l2
    penalty[-1, -1] = 0.0                    # the bias is not shrunk
    for _ in range(iterations):
        p = 1.0 / (1.0 + np.exp(-np.clip(z @ w, -60, 60)))
        grad = z.T @ (p - y) + penalty @ w
        hess = (z * (p * (1 - p))[:, None]).T @ z + penalty
        step = np.linalg.solve(hess, grad)
        w -= step
        if np.max(np.abs(step)) < 1e-8:
            break
    return mean, scale, w[:-1], float(w[-1])


RISKY_LENGTH_M = 0.10     # a stated move of 10 cm or more
RISKY_PERCENT = 50.0      # a stated speed or force change of 50 % or more
RISKY_LEVEL = 5           # "very much", "a great deal"


def is_risky(intent: Any, holding: bool = False) -> bool:
    """Far or fast, or a new command while holding: such an intent needs the act_risky band."""
    kind = getattr(intent, "kind", None)
    if kind == "command":
        return holding
    if kind != "correction":
        return False
    d = intent.to_json()
    if (d.get("level") or 0) >= RISKY_LEVEL:
        return True
    amount = d.get("amount")
    if amount:
        unit, value = amount.get("unit"), abs(float(amount.get("value") or 0))
        metres = {"mm": 0.001, "cm": 0.01, "m": 1.0}.get(unit)
        if metres is not None and value * metres >= RISKY_LENGTH_M:
            return True
        if unit == "%" and value >= RISKY_PERCENT:
            return True
    return False
