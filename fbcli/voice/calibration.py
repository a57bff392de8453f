"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 900 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white20, white10, babble20, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-23.749215, 0.732368, -0.071907, 9.40893, 0.046711, 2.53195],
    "scale": [11.588424, 0.168098, 0.022094, 2.987788, 0.063395, 0.521234],
    "weights": [1.489792, -0.622157, -0.094285, -0.269111, -0.19289, -1.061248],
    "bias": -0.320277,
    "bands": [
        [9.0, 1.0, 1.0, 0.066175],
        [17.0, 0.952328, 0.988954, 0.066175],
        [30.0, 0.964415, 0.991834, 0.070804],
        [math.inf, 0.965425, 0.992072, 0.273641],
    ],
}
