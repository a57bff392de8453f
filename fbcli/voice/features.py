"""An utterance's cepstra, made once by pocketsphinx's own front end and fed to every search.

pocketsphinx's decoder computes the features of each search itself, and its front end keeps noise
statistics (`remove_noise`) from one utterance to the next: decoding the grammar search and then the
phone loop, or one recording after another, started each from what came before. Here the features
are computed once per utterance by a front end of its own (the C `fe_*` functions of the Python
extension, through ctypes, configured from the decoder's own configuration, so they are the
decoder's features: tests/test_voice_adapt.py), from one defined state, and both searches decode
them with `process_cep` (batch CMN and the deltas stay the decoder's).

The state: the noise statistics start as pocketsphinx initialises them (from the first frame, the
noise at 1/20 of its power, rising with a 2 s time constant), then, when `prime` is set, the
utterance is run through once to settle them and its cepstra made on the second pass — the
statistics a recogniser that had just heard this recording would have, not those of whatever it
heard before.
"""
from __future__ import annotations

import ctypes
import glob

import numpy as np

P = ctypes.POINTER


def _library():
    import pocketsphinx  # lazy: the optional voice extra
    lib = ctypes.CDLL(glob.glob(pocketsphinx.__path__[0] + "/_pocketsphinx*.so")[0])
    lib.ps_config_parse_json.restype = ctypes.c_void_p
    lib.ps_config_parse_json.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
    lib.ps_config_free.argtypes = [ctypes.c_void_p]
    lib.fe_init_auto_r.restype = ctypes.c_void_p
    lib.fe_init_auto_r.argtypes = [ctypes.c_void_p]
    lib.fe_get_output_size.argtypes = [ctypes.c_void_p]
    lib.fe_start_utt.argtypes = [ctypes.c_void_p]
    lib.fe_process_frames.argtypes = [ctypes.c_void_p, P(P(ctypes.c_int16)), P(ctypes.c_size_t),
                                      P(P(ctypes.c_float)), P(ctypes.c_int32)]
    lib.fe_end_utt.argtypes = [ctypes.c_void_p, P(ctypes.c_float), P(ctypes.c_int32)]
    lib.fe_free.argtypes = [ctypes.c_void_p]
    return lib


class Cepstra:
    """pocketsphinx's MFCC front end configured as a decoder is (`config_json`: its Config.dumps())."""

    def __init__(self, config_json: str, prime: bool = False):
        self.lib = _library()
        self.config = self.lib.ps_config_parse_json(None, config_json.encode())
        if not self.config:
            raise ValueError("pocketsphinx cannot read the decoder's configuration")
        self.prime = prime
        fe = self.lib.fe_init_auto_r(self.config)
        self.ncep = self.lib.fe_get_output_size(fe)
        self.lib.fe_free(fe)

    @classmethod
    def of(cls, decoder, prime: bool = False) -> "Cepstra":
        """The front end of a pocketsphinx Decoder."""
        return cls(decoder.config.dumps(), prime)

    def __call__(self, samples: np.ndarray) -> np.ndarray:
        """(frames, ncep) float32 cepstra of a whole utterance (16-bit samples), as
        acmod_process_full_raw makes them, from the initial noise statistics (settled on the
        utterance first when `prime`)."""
        fe = self.lib.fe_init_auto_r(self.config)
        try:
            x = np.ascontiguousarray(samples, dtype=np.int16)
            if self.prime:
                self._run(fe, x)
            return self._run(fe, x)
        finally:
            self.lib.fe_free(fe)

    def _run(self, fe, x: np.ndarray) -> np.ndarray:
        lib = self.lib
        n, nfr = ctypes.c_size_t(len(x)), ctypes.c_int32(0)
        lib.fe_process_frames(fe, None, ctypes.byref(n), None, ctypes.byref(nfr))
        out = np.zeros((nfr.value + 1, self.ncep), dtype=np.float32)
        rows = (P(ctypes.c_float) * len(out))(*[r.ctypes.data_as(P(ctypes.c_float)) for r in out])
        ptr = ctypes.pointer(x.ctypes.data_as(P(ctypes.c_int16)))
        n, k, tail = ctypes.c_size_t(len(x)), ctypes.c_int32(nfr.value), ctypes.c_int32(0)
        lib.fe_start_utt(fe)
        lib.fe_process_frames(fe, ptr, ctypes.byref(n), rows, ctypes.byref(k))
        lib.fe_end_utt(fe, rows[k.value], ctypes.byref(tail))
        return out[:k.value + tail.value]

    def close(self) -> None:
        if self.config:
            self.lib.ps_config_free(self.config)
            self.config = None
