"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 899 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.716138, 0.73208, -0.071833, 9.408197, 0.04683, 2.530857],
    "scale": [11.571201, 0.168166, 0.022105, 2.988001, 0.063411, 0.520374],
    "weights": [1.477633, -0.621878, -0.105132, -0.254417, -0.200223, -1.053317],
    "bias": -0.316378,
    "bands": [
        [9.0, 1.0, 1.0, 0.066013],
        [17.0, 0.952253, 0.988936, 0.066013],
        [30.0, 0.964967, 0.991964, 0.070602],
        [math.inf, 0.964115, 0.991763, 0.267804],
    ],
}
