"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 889 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.480073, 0.723064, -0.072511, 9.480034, 0.044927, 2.51845],
    "scale": [11.835629, 0.174405, 0.022597, 2.995412, 0.062437, 0.524772],
    "weights": [1.648549, -0.446286, -0.089386, -0.106895, -0.30175, -0.985332],
    "bias": -0.306015,
    "bands": [
        [9.0, 1.0, 1.0, 0.075785],
        [17.0, 0.981366, 0.995781, 0.075785],
        [30.0, 0.977163, 0.994812, 0.072044],
        [math.inf, 0.989994, 0.99775, 0.152253],
    ],
}
