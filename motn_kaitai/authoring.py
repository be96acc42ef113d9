"""Build model objects from values in real units, for writing new files.

>>> from motn_kaitai import MotnFile, Sequence, load, to_bytes
>>> from motn_kaitai.authoring import track_from_values, keyframed_record
>>> ry = track_from_values(0, "rot", "y", frames=[0, 15, 29], values=[0.0, 1.2, 3.14159])
>>> rec = keyframed_record(30, [ry])
>>> data = to_bytes(MotnFile([Sequence("MY_TURN", rec)]))  # or write(model, "my.motn")
>>> load(data)["MY_TURN"].tracks[0].values.round(3)
array([0.   , 1.2  , 3.142])

Units are the library's: positions in metres, rotations in radians, slopes
per second (30 frames per second). Rotations are stored in revolutions
(radians / 2 pi). Every value and slope is encoded to IEEE binary16 with
round-to-nearest-even (numpy's float64 -> float16 conversion), so loading
the written file gives back exactly :func:`encoded` of what was given.
"""
from __future__ import annotations

import numpy as np

from .encode import choose_codes, encode_half, encoded
from .errors import MotnError
from .layout import RIG_ID_MASK, SLOT_INDEX, Axis, Channel
from .model import Record, Track

__all__ = ["track_from_values", "keyframed_record", "encode_half", "encoded", "choose_codes"]


def track_from_values(bone_id: int, channel: Channel, axis: Axis, frames, values, slope_in=None,
                      slope_out=None, codes=None, rig: int = 0) -> Track:
    """A :class:`Track` from frames and values in real units (see
    :func:`motn_kaitai.encode.track_arrays` for the arguments); ``rig`` is the record's
    rig id, kept on the track for bone names.

    Values and slopes are rounded to binary16 (nearest, ties to even).
    Raises MotnError naming the track and key for anything that cannot be
    stored as given.
    """
    return Track.from_values(bone_id, channel, axis, frames, values, slope_in, slope_out, codes,
                             rig)


def keyframed_record(frame_count: int, tracks: list[Track], *, rig: int = 0,
                     wide_key_counts: bool = False) -> Record:
    """A keyframed :class:`Record` holding ``tracks``, put in file order.

    File order is by bone id, then px py pz rx ry rz (the writer requires
    it and merges each bone's channels into one block-1 word). ``rig`` is
    the rig id (0..0x7fff) and is copied to each track. The u2 key counts
    (bit 15 of the frame word) are switched on by the writer when a track
    has more than 255 intermediate keys, or always with ``wide_key_counts``.
    """
    if not isinstance(rig, (int, np.integer)) or not 0 <= rig <= RIG_ID_MASK:
        raise MotnError(f"rig {rig!r} is outside 0..0x7fff", field="record.rig_info")
    for t in tracks:
        if (t.channel, t.axis) not in SLOT_INDEX:
            raise MotnError(f"track (bone {t.bone_id}): unknown channel/axis {t.channel!r}/{t.axis!r}",
                            field="channel_set.raw")
        t.rig = int(rig)
    ordered = sorted(tracks, key=lambda t: (t.bone_id, SLOT_INDEX[(t.channel, t.axis)]))
    return Record("keyframed", frame_count, rig_info=int(rig), tracks=ordered,
                  wide_key_counts=wide_key_counts)
