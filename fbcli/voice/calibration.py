"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 892 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.63524, 0.721279, -0.072167, 9.446225, 0.043913, 2.521649],
    "scale": [11.89382, 0.182165, 0.021974, 3.010584, 0.062211, 0.524616],
    "weights": [1.591391, -0.50404, -0.150216, -0.096816, -0.414233, -1.04191],
    "bias": -0.247661,
    "bands": [
        [9.0, 1.0, 1.0, 0.065593],
        [17.0, 0.943045, 0.986703, 0.065593],
        [30.0, 0.968694, 0.992841, 0.068538],
        [math.inf, 0.989425, 0.997621, 0.285032],
    ],
}
