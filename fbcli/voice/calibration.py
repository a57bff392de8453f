"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 898 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.726141, 0.732069, -0.071903, 9.405353, 0.046481, 2.531228],
    "scale": [11.589218, 0.168127, 0.022092, 2.988126, 0.063093, 0.520681],
    "weights": [1.485807, -0.622113, -0.092508, -0.260069, -0.194643, -1.056038],
    "bias": -0.313671,
    "bands": [
        [9.0, 1.0, 1.0, 0.065988],
        [17.0, 0.960672, 0.990948, 0.065988],
        [30.0, 0.964258, 0.991797, 0.071722],
        [math.inf, 0.965126, 0.992002, 0.272206],
    ],
}
