"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 891 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.537375, 0.719376, -0.072394, 9.449947, 0.045253, 2.521015],
    "scale": [11.843858, 0.180717, 0.02217, 2.993319, 0.063032, 0.52655],
    "weights": [1.562351, -0.527761, -0.198075, -0.135588, -0.311586, -1.0584],
    "bias": -0.249821,
    "bands": [
        [9.0, 1.0, 1.0, 0.062302],
        [17.0, 0.953028, 0.989122, 0.062302],
        [30.0, 0.970436, 0.993248, 0.070969],
        [math.inf, 0.986345, 0.996921, 0.28105],
    ],
}
