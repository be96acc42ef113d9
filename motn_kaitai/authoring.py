"""Build model objects from values in real units, for writing new files.

    from motn_kaitai import MotnFile, Sequence, write
    from motn_kaitai.authoring import track_from_values, keyframed_record

    ry = track_from_values(0, "rot", "y", frames=[0, 15, 29], values=[0.0, 1.2, 3.14159])
    rec = keyframed_record(30, [ry])
    write(MotnFile([Sequence("MY_TURN", rec)]), "my.motn")

Units are the library's: positions in metres, rotations in radians, slopes
per second (30 frames per second). Rotations are stored in revolutions
(radians / 2 pi). Every value and slope is encoded to IEEE binary16 with
round-to-nearest-even (numpy's float64 -> float16 conversion), so loading
the written file gives back exactly :func:`encoded` of what was given.
"""
from __future__ import annotations

import numpy as np

from .errors import MotnError
from .model import AXES, CHANNELS, Record, Track

__all__ = ["track_from_values", "keyframed_record", "encode_half", "encoded", "choose_codes"]

TWO_PI = 2.0 * np.pi
#: Block-1 slot order of a bone's channels: px py pz rx ry rz.
_SLOT = {(c, a): 3 * CHANNELS.index(c) + AXES.index(a) for c in CHANNELS for a in AXES}


def encode_half(values, *, rotation: bool, what: str = "value") -> np.ndarray:
    """Values in API units -> binary16 words (uint16), round-to-nearest-even.

    Rotations (radians) are divided by 2 pi first. Raises MotnError for a
    non-finite value or one too large for binary16 (|v| >= 65520 in file
    units rounds to infinity).
    """
    arr = np.asarray(values, dtype=np.float64)
    if arr.ndim != 1:
        raise MotnError(f"{what}s must be a 1-D array, got shape {arr.shape}", field="key.words")
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        j = int(bad[0])
        raise MotnError(f"key {j}: {what} {arr[j]} is not finite", field="key.words")
    file_units = arr / TWO_PI if rotation else arr
    with np.errstate(over="ignore"):
        half = file_units.astype(np.float16)
    bad = np.flatnonzero(~np.isfinite(half))
    if bad.size:
        j = int(bad[0])
        unit = " (radians; stored as revolutions)" if rotation else ""
        raise MotnError(f"key {j}: {what} {arr[j]}{unit} overflows binary16 (max 65504 in file units)",
                        field="key.words")
    return half.view(np.uint16)


def encoded(values, *, rotation: bool) -> np.ndarray:
    """What ``values`` read back as after writing: float64 of their binary16 encoding."""
    words = encode_half(values, rotation=rotation)
    out = words.view(np.float16).astype(np.float64)
    return out * TWO_PI if rotation else out


def choose_codes(slope_in_words: np.ndarray, slope_out_words: np.ndarray) -> np.ndarray:
    """Per key: code 1 when both encoded slopes are 0, 2 when they are equal, else 3."""
    s_in = np.asarray(slope_in_words, dtype=np.uint16).view(np.float16)
    s_out = np.asarray(slope_out_words, dtype=np.uint16).view(np.float16)
    return np.where((s_in == 0) & (s_out == 0), 1, np.where(s_in == s_out, 2, 3)).astype(np.uint8)


def _fail(label: str, reason: str, field: str) -> MotnError:
    return MotnError(f"{label}: {reason}", field=field)


def track_from_values(bone_id: int, channel: str, axis: str, frames, values, slope_in=None,
                      slope_out=None, codes=None, rig: int = 0) -> Track:
    """A :class:`Track` from frames and values in real units.

    Args:
        bone_id:   0..127.
        channel:   ``"pos"`` (metres) or ``"rot"`` (radians).
        axis:      ``"x"``, ``"y"`` or ``"z"``.
        frames:    one frame per key, non-decreasing, first 0 and last
                   ``frame_count - 1`` of the record (checked when written);
                   a repeated frame is a step.
        values:    one value per key.
        slope_in, slope_out: per-key slopes per second (units/s); None means
                   0. Give one of them alone for the same slope on both sides.
        codes:     per-key 2-bit codes; None chooses them: 1 where both
                   encoded slopes are 0, 2 where they are equal, else 3.
                   Code 0 (no data, reads as 0) is used only when asked for,
                   and then the key's value and slopes must encode to 0.
        rig:       the record's rig id (kept on the track for bone names).

    Values and slopes are rounded to binary16 (nearest, ties to even).
    Raises MotnError naming the track and key for anything that cannot be
    stored as given.
    """
    label = f"track (bone {bone_id} {channel}.{axis})"
    if (channel, axis) not in _SLOT:
        raise ValueError(f"{label}: channel must be 'pos' or 'rot' and axis 'x', 'y' or 'z'")
    if not isinstance(bone_id, (int, np.integer)) or not 0 <= bone_id <= 127:
        raise _fail(label, f"bone id {bone_id!r} is outside 0..127", "channel_set.bone_id")
    frame_arr = np.asarray(frames)
    if frame_arr.ndim != 1 or (frame_arr.size and not np.issubdtype(frame_arr.dtype, np.integer)):
        raise _fail(label, "frames must be a 1-D array of integers", "track_frames.inner")
    frame_arr = frame_arr.astype(np.int64)
    n = len(frame_arr)
    if n < 2:
        raise _fail(label, f"a track needs at least 2 keys (frame 0 and the last frame), got {n}",
                    "track_frames.inner")
    if frame_arr[0] != 0:
        raise _fail(label, f"key 0 must be at frame 0, got {int(frame_arr[0])}", "track_frames.inner")
    down = np.flatnonzero(np.diff(frame_arr) < 0)
    if down.size:
        j = int(down[0]) + 1
        raise _fail(label, f"key {j}: frame {int(frame_arr[j])} comes after frame "
                    f"{int(frame_arr[j - 1])}; frames must not decrease", "track_frames.inner")
    rotation = channel == "rot"

    def words_of(arr, what):
        if arr is None:
            return np.zeros(n, dtype=np.uint16)
        arr = np.asarray(arr, dtype=np.float64)
        if arr.shape != (n,):
            raise _fail(label, f"{len(arr) if arr.ndim == 1 else arr.shape} {what}s for {n} keys",
                        "key.words")
        try:
            return encode_half(arr, rotation=rotation, what=what)
        except MotnError as exc:
            raise _fail(label, exc.reason, "key.words") from None

    v = words_of(values, "value")
    if slope_in is None and slope_out is not None:
        slope_in = slope_out
    elif slope_out is None and slope_in is not None:
        slope_out = slope_in
    s_in, s_out = words_of(slope_in, "slope_in"), words_of(slope_out, "slope_out")
    if codes is None:
        code_arr = choose_codes(s_in, s_out)
    else:
        code_arr = np.asarray(codes)
        if code_arr.shape != (n,) or not np.issubdtype(code_arr.dtype, np.integer) \
                or np.any((code_arr < 0) | (code_arr > 3)):
            raise _fail(label, f"codes must be {n} integers 0-3", "track_codes.packed")
        code_arr = code_arr.astype(np.uint8)
        hv, hi, ho = (w.view(np.float16) for w in (v, s_in, s_out))
        for j in range(n):
            c = code_arr[j]
            if c == 0 and (hv[j] != 0 or hi[j] != 0 or ho[j] != 0):
                raise _fail(label, f"key {j}: code 0 stores nothing (reads as value 0, slope 0), "
                            f"but value {float(hv[j])} / slopes {float(hi[j])}, {float(ho[j])} "
                            f"were given", "track_codes.packed")
            if c == 1 and (hi[j] != 0 or ho[j] != 0):
                raise _fail(label, f"key {j}: code 1 has a flat tangent, but slopes "
                            f"{float(hi[j])}, {float(ho[j])} were given", "track_codes.packed")
            if c == 2 and hi[j] != ho[j]:
                raise _fail(label, f"key {j}: code 2 stores one slope for both sides, but "
                            f"slope_in {float(hi[j])} != slope_out {float(ho[j])}",
                            "track_codes.packed")
    parts = []
    for j in range(n):
        c = int(code_arr[j])
        parts.append(((), (v[j],), (s_in[j], v[j]), (s_in[j], s_out[j], v[j]))[c])
    words = np.array([w for p in parts for w in p], dtype=np.uint16)
    offsets = np.concatenate(([0], np.cumsum(code_arr, dtype=np.int64)))
    return Track(bone_id=int(bone_id), channel=channel, axis=axis, frames=frame_arr,
                 flags=code_arr, words=words, word_offsets=offsets, rig=rig)


def keyframed_record(frame_count: int, tracks: list[Track], *, rig: int = 0,
                     wide_key_counts: bool = False) -> Record:
    """A keyframed :class:`Record` holding ``tracks``, put in file order.

    File order is by bone id, then px py pz rx ry rz (the writer requires
    it and merges each bone's channels into one block-1 word). ``rig`` is
    the rig id (0..0x7fff) and is copied to each track. The u2 key counts
    (bit 15 of the frame word) are switched on by the writer when a track
    has more than 255 intermediate keys, or always with ``wide_key_counts``.
    """
    if not isinstance(rig, (int, np.integer)) or not 0 <= rig <= 0x7FFF:
        raise MotnError(f"rig {rig!r} is outside 0..0x7fff", field="record.rig_info")
    for t in tracks:
        if (t.channel, t.axis) not in _SLOT:
            raise MotnError(f"track (bone {t.bone_id}): unknown channel/axis {t.channel!r}/{t.axis!r}",
                            field="channel_set.raw")
        t.rig = int(rig)
    ordered = sorted(tracks, key=lambda t: (t.bone_id, _SLOT[(t.channel, t.axis)]))
    return Record("keyframed", frame_count, rig_info=int(rig), tracks=ordered,
                  wide_key_counts=wide_key_counts)
