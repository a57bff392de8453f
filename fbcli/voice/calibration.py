"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 474 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white10, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-24.62081, 0.736703, -0.071227, 9.651377, 0.053207, 2.481937],
    "scale": [11.960068, 0.185529, 0.02322, 3.037012, 0.069159, 0.540964],
    "weights": [1.557201, -0.598514, 0.051037, -0.414295, -0.281786, -1.102976],
    "bias": -0.505975,
    "bands": [
        [9.0, 1.0, 1.0, 0.020155],
        [17.0, 0.952158, 0.988913, 0.020155],
        [30.0, 0.778518, 0.94031, 0.038004],
        [math.inf, 0.954979, 0.98959, 0.209416],
    ],
}
