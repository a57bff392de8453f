"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 773 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-22.166548, 0.730809, -0.072204, 9.593642, 0.05185, 2.498765],
    "scale": [12.61706, 0.180456, 0.023342, 3.07638, 0.072419, 0.530629],
    "weights": [1.929971, -0.502117, -0.006846, -0.305089, -0.103707, -1.219258],
    "bias": -0.225938,
    "bands": [
        [9.0, 1.0, 1.0, 0.054511],
        [17.0, 0.975406, 0.994406, 0.054511],
        [30.0, 0.966414, 0.992305, 0.081438],
        [math.inf, 0.982559, 0.996055, 0.270995],
    ],
}
