"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 793 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-25.245046, 0.725592, -0.072158, 9.450345, 0.04971, 2.529288],
    "scale": [11.239073, 0.170115, 0.023126, 3.025585, 0.06882, 0.527129],
    "weights": [1.797937, -0.574143, -0.08574, -0.389274, -0.058976, -1.302564],
    "bias": -0.492024,
    "bands": [
        [9.0, 1.0, 1.0, 0.022701],
        [17.0, 0.9721, 0.993637, 0.022701],
        [30.0, 0.930522, 0.983613, 0.080875],
        [math.inf, 0.96538, 0.992062, 0.183004],
    ],
}
