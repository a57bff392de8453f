"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 788 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.726054, 0.725698, -0.072547, 9.484632, 0.050343, 2.508388],
    "scale": [11.66227, 0.1771, 0.024172, 3.020848, 0.070607, 0.517605],
    "weights": [1.807901, -0.515168, -0.131705, -0.299342, -0.187347, -1.209274],
    "bias": -0.315847,
    "bands": [
        [9.0, 1.0, 1.0, 0.037522],
        [17.0, 0.975741, 0.994483, 0.037522],
        [30.0, 0.957825, 0.990271, 0.037216],
        [math.inf, 0.980748, 0.995639, 0.263491],
    ],
}
