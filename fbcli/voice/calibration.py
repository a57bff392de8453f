"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 471 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; conditions clean, white10, babble10); bench/voice.py reports on the held
part. bands: (estimated SNR below, act, act_risky, confirm); act 1.0: never acts (too few rows).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered', 'log_phones'],
    "mean": [-24.551904, 0.734627, -0.071366, 9.638181, 0.051614, 2.483032],
    "scale": [11.951802, 0.185861, 0.023399, 3.05605, 0.067638, 0.542952],
    "weights": [1.643706, -0.632368, 0.101764, -0.389035, -0.367901, -1.104373],
    "bias": -0.527196,
    "bands": [
        [9.0, 1.0, 1.0, 0.016613],
        [17.0, 0.959002, 0.990551, 0.016613],
        [30.0, 0.808253, 0.949727, 0.113925],
        [math.inf, 0.950533, 0.988521, 0.19553],
    ],
}
