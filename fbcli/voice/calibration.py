"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Fitted on 838 decoded rows of the calibration part of the fixtures (espeak-ng, flite /
festival voices, people; clean, white and babble noise at 20, 10, 5 dB); bench/voice.py reports
on the held part. bands: (estimated SNR below, act, act_risky, confirm).
"""
import math

CALIBRATION = {
    "features": ['ratio', 'phone_error', 'word_ratio_min', 'frames_per_phone', 'uncovered'],
    "mean": [-23.993386, 0.763157, -0.067811, 9.866567, 0.050632],
    "scale": [11.115816, 0.190707, 0.025325, 3.535972, 0.068813],
    "weights": [0.914299, -0.793167, 0.191645, 0.178312, -0.413365],
    "bias": -0.783549,
    "bands": [
        [9.0, 0.872695, 0.968477, 0.023417],
        [17.0, 0.878778, 0.97014, 0.037659],
        [30.0, 0.963057, 0.991513, 0.039649],
        [math.inf, 0.927089, 0.982755, 0.143091],
    ],
}
