"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 777 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-22.497863, 0.731611, -0.072238, 9.565266, 0.051712, 2.504983],
    "scale": [12.48183, 0.179611, 0.023672, 2.912975, 0.072, 0.527899],
    "weights": [1.930582, -0.539872, -0.045848, -0.271786, -0.159436, -1.216457],
    "bias": -0.260001,
    "bands": [
        [9.0, 1.0, 1.0, 0.05228],
        [17.0, 0.977166, 0.994813, 0.05228],
        [30.0, 0.968649, 0.99283, 0.089431],
        [math.inf, 0.981354, 0.995778, 0.26383],
    ],
}
