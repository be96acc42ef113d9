"""motn_kaitai: Shenmue MOTN motion files, built on the parser generated from motn.ksy.

The game's file loads as ``motn_kaitai.load("motion.bin")``; the bundled sample the same way:

>>> import motn_kaitai
>>> f = motn_kaitai.load(motn_kaitai.sample_path())
>>> seq = f["GEN_CODES"]
>>> seq.kind, seq.frame_count, seq.tracks[0]
('keyframed', 40, Track(bone_id=0, channel='pos', axis='x', keys=16))
>>> seq.sample().shape  # every track at every frame
(5, 40)
"""
from ._version import __version__
from .errors import MotnError
from .loader import decode_all, load
from .model import MotnFile, Record, Sequence, Track
from .writer import to_bytes, write
from .synth import generate, sample_path

__all__ = ["MotnError", "MotnFile", "Record", "Sequence", "Track", "load", "decode_all", "to_bytes",
           "write", "generate", "sample_path", "model_from_dump", "pack_dump", "__version__"]

#: Names of the dump reader (docs/DUMP-JSON.md), imported on first use: `motn` starts faster.
_FROM_PACK = ("model_from_dump", "pack_dump")


def __getattr__(name: str):
    if name in _FROM_PACK:
        from .export import pack
        return getattr(pack, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
