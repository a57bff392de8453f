"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 651 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; clean, white and babble noise at 20, 10, 5 dB); bench/voice.py reports
on the held part. bands: (estimated SNR below, act, act_risky, confirm).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered'],
    "mean": [-25.716675, 0.75886, -0.067101, 9.494437, 0.043825],
    "scale": [11.422825, 0.179204, 0.026144, 3.282828, 0.060826],
    "weights": [1.009624, -0.753776, 0.28468, 0.077532, -0.462177],
    "bias": -0.89193,
    "bands": [
        [9.0, 0.836062, 0.958082, 0.010991],
        [17.0, 0.836752, 0.958284, 0.039874],
        [30.0, 0.814841, 0.951744, 0.023452],
        [math.inf, 0.958552, 0.990444, 0.084795],
    ],
}
