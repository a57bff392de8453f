"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 788 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.73609, 0.72645, -0.072461, 9.490849, 0.051231, 2.509288],
    "scale": [11.721508, 0.176833, 0.024337, 3.035937, 0.071385, 0.522202],
    "weights": [1.860209, -0.49625, -0.087053, -0.302509, -0.200602, -1.207318],
    "bias": -0.314659,
    "bands": [
        [9.0, 1.0, 1.0, 0.034569],
        [17.0, 0.976933, 0.994759, 0.034569],
        [30.0, 0.961274, 0.991091, 0.035216],
        [math.inf, 0.981823, 0.995886, 0.270832],
    ],
}
