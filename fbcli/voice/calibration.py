"""The confidence's fitted numbers (fbcli/voice/confidence.py), written by scripts/calibrate_voice.py.

Provisional: the per-frame ratio alone (R0 -3.5, width 1.5), one band for every SNR.
"""
CALIBRATION = {
    "features": ["ratio", "phone_error", "word_ratio_min", "frames_per_phone", "uncovered"],
    "mean": [-3.5, 0.0, 0.0, 0.0, 0.0],
    "scale": [1.5, 1.0, 1.0, 1.0, 1.0],
    "weights": [1.0, 0.0, 0.0, 0.0, 0.0],
    "bias": 0.0,
    "bands": [[1e309, 0.5, 0.5, 0.5]],
}
