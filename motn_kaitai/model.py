"""The in-memory model of a MOTN file: dataclasses with numpy arrays.

A :class:`MotnFile` holds :class:`Sequence` entries (table order); each names
a :class:`Record` (several entries may share one); a keyframed record holds
:class:`Track` objects, one per animated bone channel and axis.

The model stores what the file stores (frame numbers, 2-bit key codes and the
raw block-5 words), so writing it back is exact; decoded values in real units
are derived from the words.
"""
from __future__ import annotations

import difflib
import functools
import hashlib
import itertools
import weakref
from dataclasses import dataclass, field
from collections.abc import Callable, Iterator
from typing import Protocol, cast

import numpy as np

from . import evaluate, kinds
from .bones import bone_name
from .decode import KeyTable, decode_keyframed, table_from_tracks
from .encode import encode_key, track_arrays
from .errors import MotnError
from .evaluate import Code0Rule
from .extra import ExtraBlock, ExtraEvent, decode_extra, encode_extra
from .layout import (AXES, CHANNEL_BITS, CHANNELS, FRAME_COUNT_MASK, KINDS, RIG_ID_MASK,
                     ROTATION_UNITS, SLOT_INDEX, SLOTS, TRAILER_LEN, WIDE_COUNTS_BIT, Axis,
                     Channel, RecordKind, RotationUnit, half_to_float, rotation_scale)
from .validate import check_identity, check_keys

__all__ = ["Track", "TrackView", "FrameTrack", "Record", "Sequence", "MotnFile", "KeySource",
           "tracks_from_table", "frame_tracks", "SampleTable", "track_label", "resolve_bone",
           "close_matches",
           "BUILD_STAMP", "KINDS", "CHANNELS", "AXES", "CHANNEL_BITS", "ROTATION_UNITS",
           "UNIT_NAMES", "rotation_scale"]

#: The words for the units, for messages and labels.
UNIT_NAMES = {"m": "metres", "rad": "radians", "deg": "degrees", "rev": "revolutions"}

#: Default trailer of a new file: a 32-byte ctime-style build stamp like the
#: retail file's (which reads "Fri Nov 12 16:10:23 1999"), dated at the epoch
#: so that writing a model never depends on the clock.
BUILD_STAMP = b"Thu Jan  1 00:00:00 1970\n".ljust(TRAILER_LEN, b"\0")


class Track:
    """One animated channel of one bone: its keys as stored in the file.

    Attributes:
        bone_id:      bone (node) id, 0-127.
        channel:      ``"pos"`` or ``"rot"``.
        axis:         ``"x"``, ``"y"`` or ``"z"``.
        frames:       int array, one frame number per key, 0 .. frame_count-1,
                      non-decreasing (a repeated frame is a step).
        flags:        uint8 array, the 2-bit code per key (high << 1 | low),
                      which is also the number of block-5 words of the key.
        words:        uint16 array, the raw block-5 words of all keys in file
                      order; key j owns ``words[word_offsets[j]:word_offsets[j+1]]``.
        word_offsets: int array of ``len(frames) + 1`` offsets into ``words``.
        rig:          the record's rig id (bone names depend on it).

    The tracks of a loaded record are :class:`TrackView` objects: light views on
    the record's key table whose arrays are slices of it, made when read (values
    and slopes read-only, computed once per table). Assigning an attribute of a
    view turns it into a plain track with its own arrays.
    """

    __slots__ = ("bone_id", "channel", "axis", "frames", "flags", "words", "word_offsets", "rig",
                 "_rows", "_i")

    bone_id: int
    channel: Channel
    axis: Axis
    frames: np.ndarray
    flags: np.ndarray
    words: np.ndarray
    word_offsets: np.ndarray
    rig: int
    _rows: _Rows  # a TrackView's table rows and index (unset on a plain Track)
    _i: int

    def __init__(self, bone_id: int, channel: Channel, axis: Axis, frames: np.ndarray,
                 flags: np.ndarray, words: np.ndarray, word_offsets: np.ndarray,
                 rig: int = 0) -> None:
        self.bone_id, self.channel, self.axis, self.rig = bone_id, channel, axis, rig
        self.frames, self.flags, self.words, self.word_offsets = frames, flags, words, word_offsets

    @property
    def num_keys(self) -> int:
        """Number of keys, the implicit first and last included."""
        return int(len(self.frames))

    def key_words(self, j: int) -> np.ndarray:
        """The raw block-5 words of key ``j``."""
        return self.words[self.word_offsets[j]:self.word_offsets[j + 1]]

    @property
    def bone_name(self) -> str | None:
        """The bone's name on the standard human rig (see :mod:`motn_kaitai.bones`), else None."""
        return bone_name(self.bone_id, self.rig)

    @property
    def is_rotation(self) -> bool:
        return self.channel == "rot"

    @property
    def values(self) -> np.ndarray:
        """Per key, the value (the key's last word) in metres or radians.
        Code-0 keys store none and give 0 (see docs/SEMANTICS.md)."""
        return self.values_in()

    @property
    def slope_in(self) -> np.ndarray:
        """Per key, the incoming slope per second (metres/s or radians/s); 0 for codes 0 and 1."""
        return self.slopes_in()[0]

    @property
    def slope_out(self) -> np.ndarray:
        """Per key, the outgoing slope per second (metres/s or radians/s); 0 for codes 0 and 1."""
        return self.slopes_in()[1]

    def values_in(self, unit: RotationUnit = "rad") -> np.ndarray:
        """Per-key values with rotations in ``unit``: ``"rad"``, ``"deg"`` or ``"rev"``
        (revolutions, the file's unit). Positions are always metres."""
        factor = rotation_scale(unit)  # checks the unit on position tracks too
        scale = factor if self.is_rotation else 1.0
        words = np.asarray(self.words, dtype=np.uint16)
        flags = np.asarray(self.flags)
        if len(words) == 0:
            return np.zeros(len(flags))
        # The value is the last word of each key; keys without words (code 0) give 0.
        raw = half_to_float(words[np.maximum(np.asarray(self.word_offsets[1:]) - 1, 0)])
        raw[flags == 0] = 0.0
        return raw * scale if scale != 1.0 else raw

    def slopes_in(self, unit: RotationUnit = "rad") -> tuple[np.ndarray, np.ndarray]:
        """Per-key (slope_in, slope_out) per second, rotations in ``unit`` (see :meth:`values_in`).
        Code 3 stores [in, out, value], code 2 [slope, value] (both sides); codes 0 and 1 are flat."""
        factor = rotation_scale(unit)  # checks the unit on position tracks too
        scale = factor if self.is_rotation else 1.0
        words = half_to_float(self.words)
        flags = np.asarray(self.flags)
        start = np.asarray(self.word_offsets[:-1])
        s_in = np.zeros(len(flags))
        has = flags >= 2
        s_in[has] = words[start[has]]
        s_out = s_in.copy()
        three = flags == 3
        s_out[three] = words[start[three] + 1]
        if scale != 1.0:
            s_in *= scale
            s_out *= scale
        return s_in, s_out

    def __repr__(self) -> str:
        return (f"Track(bone_id={self.bone_id}, channel={self.channel!r}, axis={self.axis!r}, "
                f"keys={self.num_keys})")

    def _key_fields(self, j: int, unit: RotationUnit) -> list[float]:
        values, (s_in, s_out) = self.values_in(unit), self.slopes_in(unit)
        return [float(values[j]), float(s_in[j]), float(s_out[j])]

    def _rebuilt(self, frames, codes, key_words: list[list[int]]) -> Track:
        codes = np.asarray(codes, dtype=np.uint8)
        words = np.array([w for ws in key_words for w in ws], dtype=np.uint16)
        offsets = np.concatenate(([0], np.cumsum(codes, dtype=np.int64)))
        return Track(self.bone_id, self.channel, self.axis, np.asarray(frames, dtype=np.int64),
                     codes, words, offsets, self.rig)

    def _all_key_words(self) -> list[list[int]]:
        ofs = np.asarray(self.word_offsets).tolist()
        words = np.asarray(self.words).tolist()
        return [words[a:b] for a, b in zip(ofs, ofs[1:])]

    def _check_index(self, j: int, *, end: bool = False) -> int:
        if isinstance(j, bool) or not isinstance(j, (int, np.integer)):
            raise TypeError(f"key index must be an int, not {type(j).__name__}")
        n = self.num_keys + (1 if end else 0)
        if not -n <= j < n:
            raise IndexError(f"key {j} is out of range for a track of {self.num_keys} keys")
        return int(j) % n

    def with_key(self, j: int, *, frame: int | None = None, value: float | None = None,
                 slope_in: float | None = None, slope_out: float | None = None,
                 unit: RotationUnit = "rad") -> Track:
        """A copy with key ``j`` changed: its frame, and/or its value and slopes (per second;
        rotations in ``unit``), re-encoded to binary16. The key keeps its code when the
        code can hold the new values, else gets the smallest that can (as ``motn pack``
        does with an edited dump). Fields not given keep their decoded values."""
        j = self._check_index(j)
        frames = np.array(self.frames, dtype=np.int64)
        codes = np.array(self.flags, dtype=np.uint8)
        key_words = self._all_key_words()
        if frame is not None:
            if isinstance(frame, bool) or not isinstance(frame, (int, np.integer)):
                raise TypeError(f"frame must be an int, not {type(frame).__name__}")
            frames[j] = frame
        if (value, slope_in, slope_out) != (None, None, None):
            old = self._key_fields(j, unit)
            given = [old[f] if x is None else float(x) for f, x in enumerate((value, slope_in, slope_out))]
            scale = rotation_scale(unit) if self.is_rotation else 1.0
            codes[j], key_words[j] = encode_key(*given, code=int(codes[j]), scale=scale,
                                                keep_code=False)
        return self._rebuilt(frames, codes, key_words)

    def insert_key(self, j: int, frame: int, value: float = 0.0, slope_in: float = 0.0,
                   slope_out: float | None = None, *, unit: RotationUnit = "rad") -> Track:
        """A copy with a new key before key ``j`` (``j == num_keys`` appends), at ``frame``,
        with the smallest code that holds its value and slopes (``slope_out`` defaults
        to ``slope_in``)."""
        j = self._check_index(j, end=True)
        scale = rotation_scale(unit) if self.is_rotation else 1.0
        code, words = encode_key(float(value), float(slope_in),
                                 float(slope_in if slope_out is None else slope_out),
                                 code=1, scale=scale, keep_code=False)
        frames = np.insert(np.asarray(self.frames, dtype=np.int64), j, frame)
        codes = np.insert(np.asarray(self.flags, dtype=np.uint8), j, code)
        key_words = self._all_key_words()
        key_words.insert(j, words)
        return self._rebuilt(frames, codes, key_words)

    def remove_key(self, j: int) -> Track:
        """A copy without key ``j``."""
        j = self._check_index(j)
        key_words = self._all_key_words()
        del key_words[j]
        return self._rebuilt(np.delete(np.asarray(self.frames, dtype=np.int64), j),
                             np.delete(np.asarray(self.flags, dtype=np.uint8), j), key_words)

    @classmethod
    def from_values(cls, bone_id: int, channel: Channel, axis: Axis, frames, values, slope_in=None,
                    slope_out=None, codes=None, rig: int = 0) -> Track:
        """A track from frames and values in real units (metres, radians, per second),
        encoded to binary16 with round-to-nearest-even; see
        :func:`motn_kaitai.encode.track_arrays` for the arguments. ``rig`` is the
        record's rig id (kept for bone names)."""
        frame_arr, code_arr, words, offsets = track_arrays(bone_id, channel, axis, frames, values,
                                                           slope_in, slope_out, codes)
        return cls(bone_id=int(bone_id), channel=channel, axis=axis, frames=frame_arr,
                   flags=code_arr, words=words, word_offsets=offsets, rig=rig)


class _Rows:
    """What the views on one key table share: the table, the key arrays they slice, and
    per track its key and word bounds, bone and slot as plain lists (a list item is much
    cheaper to read than a numpy element); values and slopes once first read.

    A table that is rows of a whole-file decode (``table.batch``) is viewed through the
    file-wide arrays and lists, made once for the whole file: the views of a record then
    cost no per-record arrays or lists, and view ``i`` is track ``i`` of the file."""

    __slots__ = ("table", "rig", "keys", "word_start", "word_end", "bones", "slots", "frames",
                 "flags", "all_words", "word_at", "_values_of", "values", "slope_in",
                 "slope_out")

    def __init__(self, table: KeyTable, rig: int) -> None:
        self.table, self.rig = table, rig
        batch = table.batch
        if batch is not None:
            keys = batch[0]
            (self.keys, self.word_start, self.word_end, self.bones,
             self.slots) = keys.track_lists()
            self.frames, self.flags, self.all_words = keys.frames, keys.flags, keys.file_words
            self.word_at = keys.word_at
            self._values_of = keys
        else:
            ko, wo = table.key_offsets, table.word_offsets
            self.keys = ko.tolist()
            self.word_start, self.word_end = wo[ko[:-1]].tolist(), wo[ko[1:]].tolist()
            self.bones, self.slots = table.bone.tolist(), table.slot.tolist()
            self.frames, self.flags, self.all_words = table.frames, table.flags, table.words
            self.word_at = wo
            self._values_of = table
        self.values: np.ndarray | None = None
        self.slope_in: np.ndarray | None = None
        self.slope_out: np.ndarray | None = None

    def first_track(self) -> int:
        """Index, in the lists, of the table's first track."""
        batch = self.table.batch
        return batch[3] if batch is not None else 0

    def read_values(self) -> np.ndarray:
        self.values = self._values_of.values()
        return self.values

    def read_slopes(self) -> tuple[np.ndarray, np.ndarray]:
        self.slope_in, self.slope_out = self._values_of.slopes()
        return self.slope_in, self.slope_out


def _view_attribute(name: str, doc: str, read: Callable[[TrackView], object]) -> property:
    """A TrackView attribute: read from the table; assigning it makes the track plain."""
    slot = getattr(Track, name)

    def set_(self: TrackView, value: object) -> None:
        self._own()
        slot.__set__(self, value)

    return property(read, set_, doc=doc)


def _frames(self: TrackView) -> np.ndarray:
    r, i = self._rows, self._i
    return r.frames[r.keys[i]:r.keys[i + 1]]


def _flags(self: TrackView) -> np.ndarray:
    r, i = self._rows, self._i
    return r.flags[r.keys[i]:r.keys[i + 1]]


def _words(self: TrackView) -> np.ndarray:
    r, i = self._rows, self._i
    return r.all_words[r.word_start[i]:r.word_end[i]]


class TrackView(Track):
    """A :class:`Track` that is a view on track ``i`` of a record's key table: nothing is
    copied or computed until an attribute is read, and then only a slice is made (values
    and slopes are sliced from the table's, computed once for the whole table, or the
    whole file after ``decode_all``; read-only, as they are shared). Assign a new array to
    edit (the track then holds its own arrays, and values follow them)."""

    __slots__ = ()

    bone_id = _view_attribute("bone_id", "bone (node) id, 0-127",
                              lambda self: self._rows.bones[self._i])
    channel = _view_attribute("channel", '"pos" or "rot"',
                              lambda self: SLOTS[self._rows.slots[self._i]][0])
    axis = _view_attribute("axis", '"x", "y" or "z"',
                           lambda self: SLOTS[self._rows.slots[self._i]][1])
    rig = _view_attribute("rig", "the record's rig id", lambda self: self._rows.rig)
    frames = _view_attribute("frames", "per key, its frame number", _frames)
    flags = _view_attribute("flags", "per key, its 2-bit code", _flags)
    words = _view_attribute("words", "the raw block-5 words of all keys", _words)
    word_offsets = _view_attribute("word_offsets", "len(frames) + 1 offsets into words",
                                   lambda self: self._local_word_offsets())

    def _local_word_offsets(self) -> np.ndarray:
        r, i = self._rows, self._i
        k0, k1, w0 = r.keys[i], r.keys[i + 1], r.word_start[i]
        offsets = np.empty(k1 - k0 + 1, dtype=np.int64)
        np.subtract(r.word_at[k0:k1], w0, out=offsets[:-1])
        offsets[-1] = r.word_end[i] - w0
        offsets.flags.writeable = False
        return offsets

    @property
    def num_keys(self) -> int:
        """Number of keys, the implicit first and last included."""
        return self._rows.keys[self._i + 1] - self._rows.keys[self._i]

    @property
    def values(self) -> np.ndarray:
        """Per key, the value (the key's last word) in metres or radians.
        Code-0 keys store none and give 0 (see docs/SEMANTICS.md)."""
        r, i = self._rows, self._i
        v = r.values
        if v is None:
            v = r.read_values()
        return v[r.keys[i]:r.keys[i + 1]]

    @property
    def slope_in(self) -> np.ndarray:
        """Per key, the incoming slope per second (metres/s or radians/s); 0 for codes 0 and 1."""
        r, i = self._rows, self._i
        s = r.slope_in
        if s is None:
            s = r.read_slopes()[0]
        return s[r.keys[i]:r.keys[i + 1]]

    @property
    def slope_out(self) -> np.ndarray:
        """Per key, the outgoing slope per second (metres/s or radians/s); 0 for codes 0 and 1."""
        r, i = self._rows, self._i
        s = r.slope_out
        if s is None:
            s = r.read_slopes()[1]
        return s[r.keys[i]:r.keys[i + 1]]

    def values_in(self, unit: RotationUnit = "rad") -> np.ndarray:
        """Per-key values with rotations in ``unit`` (see :meth:`Track.values_in`)."""
        return self.values if unit == "rad" else super().values_in(unit)

    def slopes_in(self, unit: RotationUnit = "rad") -> tuple[np.ndarray, np.ndarray]:
        """Per-key (slope_in, slope_out) per second (see :meth:`Track.slopes_in`)."""
        return (self.slope_in, self.slope_out) if unit == "rad" else super().slopes_in(unit)

    def _own(self) -> None:
        """Become a plain Track holding (copies of) the arrays it viewed."""
        fields = {name: getattr(self, name) for name in ("bone_id", "channel", "axis", "rig")}
        for name in ("frames", "flags", "words", "word_offsets"):
            fields[name] = np.array(getattr(self, name))
        self.__class__ = Track  # type: ignore[assignment]  # the same slots: a plain Track now
        for name, value in fields.items():
            setattr(self, name, value)


def tracks_from_table(table: KeyTable, rig: int) -> list[Track]:
    """Track objects over a record's :class:`~motn_kaitai.decode.KeyTable`: track i is a
    :class:`TrackView` of rows ``key_offsets[i]:key_offsets[i+1]`` of the table's key
    arrays, made without copying or slicing anything."""
    rows = _Rows(table, rig)
    t0 = rows.first_track()
    out: list[Track] = list(map(TrackView.__new__, itertools.repeat(TrackView, table.n_tracks)))
    for view, i in zip(out, range(t0, t0 + len(out))):
        view._rows = rows
        view._i = i
    return out


def _same_tracks(a: list[Track], b: list[Track]) -> bool:
    """Whether two track lists hold the same keys, field by field."""
    if not isinstance(a, list) or len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if not isinstance(x, Track) or (x.bone_id, x.channel, x.axis, x.rig) != \
                (y.bone_id, y.channel, y.axis, y.rig):
            return False
        for name in ("frames", "flags", "words", "word_offsets"):
            u, v = np.asarray(getattr(x, name)), np.asarray(getattr(y, name))
            if u.shape != v.shape or not np.array_equal(u, v):
                return False
    return True


class FrameTrack(Track):
    """One channel of a sampled or prop record: one key per frame, no slopes.

    It has a keyframed :class:`Track`'s attributes, read as follows: ``frames``
    is 0, 1, 2, ...; ``flags`` is 1 for every key (one stored word, the value);
    ``words`` holds one 16-bit word per key, an int16 angle
    (``encoding="angle16"``, 0x10000 = 360 degrees) or a binary16 float
    (``"binary16"``); slopes are 0. A constant channel of a prop node repeats
    its one stored word. For a sampled record ``words`` is a view of the
    record's frames (the ``words`` array of its ``SampledRecord``); to change
    data use the views' ``set_values`` (``Sequence.sampled``, ``Sequence.prop``).

    Extra attributes:
        encoding:   ``"angle16"`` or ``"binary16"``.
        hinge:      a sampled hinge bone (7, 14, 28, 34): one angle whose axis the
                    file does not decide; ``axis`` is ``"x"`` by convention.
        node_index: for prop records, the node's index in the record (then
                    ``bone_id`` is -1: prop nodes are not skeleton bones); None
                    for sampled records.
        constant:   the channel is one stored constant, not a per-frame array.
    """

    __slots__ = ("encoding", "hinge", "node_index", "constant")

    def __init__(self, bone_id: int, channel: Channel, axis: Axis, frames: np.ndarray,
                 flags: np.ndarray, words: np.ndarray, word_offsets: np.ndarray, rig: int = 0,
                 *, encoding: str = "angle16", hinge: bool = False,
                 node_index: int | None = None, constant: bool = False) -> None:
        super().__init__(bone_id, channel, axis, frames, flags, words, word_offsets, rig)
        self.encoding = encoding
        self.hinge = hinge
        self.node_index = node_index
        self.constant = constant

    @property
    def bone_name(self) -> str | None:
        return None if self.node_index is not None else bone_name(self.bone_id, self.rig)

    def values_in(self, unit: str = "rad") -> np.ndarray:
        """Per-key values: rotations in ``unit`` ("rad", "deg", "rev"), positions in
        metres, scales as factors."""
        return kinds.decode_words(self.words, self.encoding, unit)

    def slopes_in(self, unit: str = "rad") -> tuple[np.ndarray, np.ndarray]:
        """Zero slopes (a per-frame channel has none)."""
        rotation_scale(unit)
        n = len(self.frames)
        return np.zeros(n), np.zeros(n)

    def __repr__(self) -> str:
        who = f"node={self.node_index}" if self.node_index is not None else f"bone_id={self.bone_id}"
        return (f"FrameTrack({who}, channel={self.channel!r}, axis={self.axis!r}"
                f"{', hinge' if self.hinge else ''}, keys={self.num_keys})")


def frame_tracks(view: kinds.SampledRecord | kinds.PropRecord, rig: int = 0) -> list[FrameTrack]:
    """The :class:`FrameTrack` objects of a sampled or prop view, one per channel."""
    out = []
    shared: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
    for c in view.channels():
        n = len(c.words)
        if n not in shared:
            # One read-only set of frames/flags/offsets for every track of the view: a hostile
            # frame count times hundreds of channels must not cost memory per track.
            arrays = (np.arange(n, dtype=np.int64), np.ones(n, dtype=np.uint8),
                      np.arange(n + 1, dtype=np.int64))
            for a in arrays:
                a.flags.writeable = False
            shared[n] = arrays
        frames, flags, offsets = shared[n]
        # "scale" (prop nodes) is outside keyframed Track's channel set: FrameTrack allows it.
        out.append(FrameTrack(c.bone_id, cast(Channel, c.channel), cast(Axis, c.axis),
                              frames, flags, c.words, offsets,
                              rig, encoding=c.encoding, hinge=c.hinge, node_index=c.node_index,
                              constant=c.constant))
    return out


class KeySource(Protocol):
    """Where a keyframed record's keys come from when it is decoded on first use
    (the loader gives each record one over its span of the file)."""

    @property
    def span(self) -> tuple[int, int]:
        """Absolute (start, end) of the record's bytes: end is where the next one starts."""

    def key_table(self) -> KeyTable:
        """Decode the record's keys; raises MotnError naming offset and field."""

    def raw(self) -> bytes:
        """The bytes of the span (a damaged record is written back from them)."""


#: What a record's key table was gathered from: per track (track, frames, flags, words),
#: or, for tracks made as views on the table, the tuple of those tracks.
_Snapshot = list[tuple[Track, np.ndarray, np.ndarray, np.ndarray]] | tuple[Track, ...]


def _snapshot(tracks: list[Track]) -> _Snapshot:
    return [(t, t.frames, t.flags, t.words) for t in tracks]


def _unchanged(tracks: list[Track], snapshot: _Snapshot, table: KeyTable) -> bool:
    if isinstance(snapshot, tuple):  # views: unchanged while they are still views of the table
        return len(snapshot) == len(tracks) and all(
            t is s and type(t) is TrackView and t._rows.table is table
            for t, s in zip(tracks, snapshot))
    return len(snapshot) == len(tracks) and all(
        t is s[0] and t.frames is s[1] and t.flags is s[2] and t.words is s[3]
        for t, s in zip(tracks, snapshot))


#: Record._pristine of a record whose tracks were made from its loaded bytes: the digest of
#: what those bytes say is taken when the writer first asks (not on the hot path of reading).
_FROM_ORIGIN = b"from-origin"


def _key_digest(bone, slot, rigs, key_offsets, frames, flags, words) -> bytes:
    """A digest of a record's key fields, each as int64 (no wrapping, so an out-of-range
    edit never looks unchanged)."""
    h = hashlib.blake2b(digest_size=20)
    for arr in (bone, slot, rigs, key_offsets, frames, flags, words):
        a = np.asarray(arr)
        if a.size and a.dtype.kind not in "iub":
            raise TypeError("key fields must hold integers")
        h.update(a.astype(np.int64).tobytes())
        h.update(b"|")
    return h.digest()


def _table_digest(table: KeyTable, rig: int) -> bytes:
    """:func:`_tracks_digest` of the tracks :func:`tracks_from_table` makes, from the table."""
    return _key_digest(table.bone, table.slot, np.full(len(table.bone), rig), table.key_offsets,
                       table.frames, table.flags, table.words)


def _tracks_digest(tracks: list[Track]) -> bytes:
    """A digest of every key field of ``tracks`` (bones, channels and axes, rigs, frames,
    codes, words), so an edit made in place in any array is seen. (``word_offsets``
    follow from the codes and are checked by the writer when it lays a record out.)"""
    cat = (lambda arrs: np.concatenate(arrs) if arrs else np.zeros(0, np.int64))
    key_offsets = np.zeros(len(tracks) + 1, dtype=np.int64)
    np.cumsum([len(t.frames) for t in tracks], out=key_offsets[1:])
    return _key_digest([t.bone_id for t in tracks],
                       [SLOT_INDEX.get((t.channel, t.axis), -1) for t in tracks],
                       [t.rig for t in tracks], key_offsets,
                       cat([np.asarray(t.frames) for t in tracks]),
                       cat([np.asarray(t.flags) for t in tracks]),
                       cat([np.asarray(t.words) for t in tracks]))


class Record:
    """One record of the data section; entries that share it share this object.

    Attributes:
        kind:            ``"keyframed"``, ``"sampled"`` or ``"prop"``.
        frame_count:     number of frames.
        rig_info:        the raw u16 at record offset 0x02 (rig id in bits 0-14).
        wide_key_counts: bit 15 of the frame word (u16 block-2 entries).
        raw:             the record's bytes, kept for kinds the model does not
                         interpret and for damaged records (written back as is).
        data_ofs:        offset relative to the data section, when loaded from a file.
        error:           a MotnError if the record is damaged; touching
                         ``tracks`` raises it. Loading is lazy: it is set when
                         the record is first decoded, so use
                         :meth:`MotnFile.damaged` to know what is damaged.
        source:          where a keyframed record's keys are decoded from on first
                         use (:class:`KeySource`), or None for a record built in memory.
        original:        the bytes a loaded record came from (read only; see
                         :meth:`unchanged_original`).
    """

    def __init__(self, kind: RecordKind, frame_count: int, *, rig_info: int = 0,
                 tracks: list[Track] | None = None, wide_key_counts: bool = False,
                 raw: bytes | None = None, data_ofs: int | None = None,
                 error: MotnError | None = None, source: KeySource | None = None) -> None:
        if kind not in KINDS:
            raise ValueError(f"unknown record kind {kind!r}; expected one of {', '.join(KINDS)}")
        self.kind = kind
        self.frame_count = frame_count
        self.rig_info = rig_info
        self.wide_key_counts = wide_key_counts
        self.raw = raw
        self.data_ofs = data_ofs
        self.error = error
        self.source = source
        self._tracks = tracks
        self._table: KeyTable | None = None
        self._table_made_of: _Snapshot | None = None  # tracks the table holds, once both exist
        self._view: kinds.SampledRecord | kinds.PropRecord | None = None
        #: (file bytes, start, end, loaded header) when loaded; see :attr:`original`.
        self._origin: tuple[bytes, int, int, tuple] | None = None

    @classmethod
    def loaded_keyframed(cls, data: bytes, start: int, end: int, frame_info: int, rig_info: int,
                         data_ofs: int, source: KeySource) -> Record:
        """The keyframed record a loader finds at ``data[start:end]`` (frame and rig words as
        read), decoded through ``source``, with that span as its :attr:`original`.

        The same as ``Record("keyframed", ...)`` then :meth:`remember_origin`, in a third of
        the time: the attributes a new Record starts with are copied, then this record's
        (every loaded record is made this way)."""
        rec = cls.__new__(cls)
        attrs = rec.__dict__
        attrs.update(_new_keyframed_attributes())
        fc, wide = frame_info & FRAME_COUNT_MASK, bool(frame_info & WIDE_COUNTS_BIT)
        attrs.update(frame_count=fc, rig_info=rig_info, wide_key_counts=wide, data_ofs=data_ofs,
                     source=source, _origin=(data, start, end, ("keyframed", fc, rig_info, wide)))
        return rec

    def remember_origin(self, data: bytes, start: int, end: int) -> None:
        """Remember where a loader found this record (see :attr:`original`), unless known."""
        if self._origin is None:
            self._set_origin(data, start, end)

    def _set_origin(self, data: bytes, start: int, end: int) -> None:
        """Remember where the loader found this record (see :attr:`original`)."""
        self._origin = (data, start, end,
                        (self.kind, self.frame_count, self.rig_info, self.wide_key_counts))

    @property
    def original(self) -> bytes | None:
        """The bytes this record occupied in the file it was loaded from (up to the next
        record), or None for a record made in memory."""
        if self._origin is None:
            return None
        data, start, end, _ = self._origin
        return data[start:end]

    def unchanged_original(self) -> bytes | None:
        """:attr:`original` while the record still says exactly what those bytes say (same
        kind, frame count, rig word, key-count width, and the same tracks or raw bytes);
        None once anything was edited, or for a record made in memory.

        The writer writes these bytes back as they are, so a loaded file is rebuilt
        byte for byte even where the model cannot express a detail (a bone split
        over two block-1 words, a frame count of 0, a damaged record), whatever was
        touched first."""
        if self._origin is None:
            return None
        data, start, end, header = self._origin
        if (self.kind, self.frame_count, self.rig_info, self.wide_key_counts) != header:
            return None
        original = data[start:end]
        if self.kind != "keyframed" and self.error is None and self._view is not None:
            try:
                return original if kinds.encode_kind(self._view) == original else None
            except MotnError:
                return None  # changed into something the encoder refuses: the writer says why
        if self.kind != "keyframed" or self.error is not None:
            return original if self.raw is not None and bytes(self.raw) == original else None
        if self._tracks is None:
            return original  # no Track objects yet, so nothing was edited
        pristine = getattr(self, "_pristine", None)
        if pristine is _FROM_ORIGIN:
            pristine = self._pristine = self._origin_digest()
        if pristine is None:
            return None
        try:
            now = _tracks_digest(self._tracks)
        except (TypeError, ValueError, KeyError, AttributeError):
            return None  # not even a track list: certainly edited (the writer says how)
        return original if now == pristine else None

    def _origin_digest(self) -> bytes | None:
        """:func:`_table_digest` of the keys the original bytes hold, decoded afresh from
        them (the loaded arrays may have been edited in place since; the file's bytes are
        immutable), through the source's own one-pass decode where it has one."""
        assert self._origin is not None
        data, start, _, _ = self._origin
        fresh = getattr(self.source, "pristine_key_table", None)
        try:
            table = fresh() if fresh is not None else decode_keyframed(data, start)
        except MotnError:
            return None  # cannot happen for bytes that decoded once; never call it unchanged
        return _table_digest(table, self.rig)

    @property
    def rig(self) -> int:
        """Rig (skeleton type) id: bits 0-14 of ``rig_info``."""
        return self.rig_info & RIG_ID_MASK

    @property
    def span(self) -> tuple[int, int] | None:
        """Absolute (start, end) of the record in the file it was loaded from, else None."""
        return self.source.span if self.source is not None else None

    @property
    def has_tracks(self) -> bool:
        """Whether Track objects exist (given, or made by touching :attr:`tracks`)."""
        return self._tracks is not None

    @property
    def is_decoded(self) -> bool:
        """Whether the tracks have been decoded (or were given), or the key table read
        (or decoded with the rest of the file, see :func:`motn_kaitai.loader.decode_all`)."""
        return self._tracks is not None or self._table is not None or \
            bool(getattr(self.source, "decoded", False))

    def provide_key_table(self, table: KeyTable) -> None:
        """Give the record its decoded key table (:func:`motn_kaitai.loader.decode_all`
        decodes many records in one pass)."""
        self._table, self._table_made_of = table, None

    def mark_damaged(self, error: MotnError) -> None:
        """Record that decoding failed: ``error`` is raised when the record is touched, and
        the record keeps the bytes of its span so it is still written back as it was."""
        self.error = error
        if self.source is not None:
            self.raw = self.source.raw()

    @property
    def key_table(self) -> KeyTable:
        """The record's keys as flat arrays (:class:`~motn_kaitai.decode.KeyTable`): the
        decoded table while the tracks are untouched, else gathered afresh from
        :attr:`tracks` (so edited tracks are evaluated as edited)."""
        if self.error is not None:
            raise self.error
        if self._tracks is None and self.kind == "keyframed":
            if self._table is None:
                self._table = self._decode()
            return self._table
        tracks = self.tracks if self.kind == "keyframed" else []  # other kinds: no keys
        if self._table is not None and self._table_made_of is not None \
                and _unchanged(tracks, self._table_made_of, self._table):
            return self._table
        table = table_from_tracks(tracks, self.frame_count)
        span = self.span
        table.start = span[0] if span is not None else None
        self._table, self._table_made_of = table, _snapshot(tracks)
        return table

    def _decode(self) -> KeyTable:
        if self.source is None:
            raise MotnError("record has no tracks and nothing to decode them from")
        try:
            return self.source.key_table()
        except MotnError as exc:
            self.mark_damaged(exc)
            raise

    @property
    def tracks(self) -> list[Track]:
        """The tracks: a keyframed record's, decoded on first access; for a sampled or
        prop record one :class:`FrameTrack` per channel (one key per frame), made afresh
        from :attr:`sampled` / :attr:`prop` on each access."""
        if self.error is not None:
            raise self.error
        if self.kind != "keyframed" and self._tracks is None:
            return list[Track](frame_tracks(self._kind_view(self.kind), self.rig))
        if self._tracks is None:
            if self.kind != "keyframed":
                self._tracks = []
            else:
                table = self.key_table
                self._tracks = tracks_from_table(table, self.rig)
                self._table_made_of = tuple(self._tracks)
                if self._origin is not None:  # what the file says, to tell edits apart later
                    self._pristine = _FROM_ORIGIN  # its digest is taken when asked for
        return self._tracks

    @tracks.setter
    def tracks(self, tracks: list[Track]) -> None:
        """Replace the tracks of a keyframed record (every entry sharing it sees them).

        They are checked against ``frame_count`` (keys from frame 0 to frame_count - 1,
        frames never decrease, codes, words and offsets agree, one track per bone,
        channel and axis) and put in file order. A damaged record given tracks is
        sound again and is written from them.
        """
        if self.kind != "keyframed":
            raise ValueError(f"a {self.kind} record has no tracks (it is written from its raw bytes)")
        self._tracks = _checked_tracks(tracks, self.frame_count, self.rig)
        self._table = self._table_made_of = None
        self.error = None
        self.raw = None
        self.source = None

    def _track_position(self, which) -> int:
        tracks = self.tracks
        if isinstance(which, Track):
            for i, t in enumerate(tracks):
                if t is which:
                    return i
            raise ValueError("that Track is not one of this record's tracks")
        if isinstance(which, tuple):
            for i, t in enumerate(tracks):
                if (t.bone_id, t.channel, t.axis) == which:
                    return i
            raise ValueError(f"the record has no track {which!r} (bone_id, channel, axis)")
        if isinstance(which, bool) or not isinstance(which, (int, np.integer)):
            raise TypeError("a track is given by index, (bone_id, channel, axis) or the Track itself")
        if not -len(tracks) <= which < len(tracks):
            raise IndexError(f"track {which} is out of range for a record of {len(tracks)} tracks")
        return int(which) % len(tracks)

    def replace_track(self, which, track: Track) -> None:
        """Replace one track (by index, ``(bone_id, channel, axis)`` or the Track itself)."""
        tracks = list(self.tracks)
        tracks[self._track_position(which)] = track
        self.tracks = tracks

    def add_track(self, track: Track) -> None:
        """Add a track; it takes its place in file order."""
        self.tracks = [*self.tracks, track]

    def remove_track(self, which) -> Track:
        """Remove one track (as :meth:`replace_track` names it) and return it."""
        tracks = list(self.tracks)
        removed = tracks.pop(self._track_position(which))
        self.tracks = tracks
        return removed

    def copy(self) -> Record:
        """An independent copy (its own tracks and arrays), e.g. to un-share an alias."""
        if self.kind == "keyframed" and self.error is None:
            tracks = [Track(t.bone_id, t.channel, t.axis, np.array(t.frames), np.array(t.flags),
                            np.array(t.words), np.array(t.word_offsets), t.rig) for t in self.tracks]
            return Record(self.kind, self.frame_count, rig_info=self.rig_info, tracks=tracks,
                          wide_key_counts=self.wide_key_counts)
        return Record(self.kind, self.frame_count, rig_info=self.rig_info,
                      wide_key_counts=self.wide_key_counts, raw=self.raw, error=self.error)

    @property
    def sampled(self):
        """A sampled record decoded (:class:`motn_kaitai.kinds.SampledRecord`: bone
        mask, per-frame words by column); None for the other kinds. Raises MotnError if
        damaged. Changes made to it (``words``, ``set_values``) are what the writer writes."""
        return self._kind_view("sampled")

    @property
    def prop(self):
        """A prop record decoded (:class:`motn_kaitai.kinds.PropRecord`: nodes with
        angles, scales, positions); None for the other kinds. Raises MotnError if damaged.
        Changes made to it (``set_values``, the node arrays) are what the writer writes."""
        return self._kind_view("prop")

    def _kind_view(self, kind: str):
        if self.kind != kind:
            return None
        if self.error is not None:
            raise self.error
        view = self._view
        if view is None:
            if self.raw is None:
                raise MotnError(f"{kind} record has no bytes to decode")
            decode = kinds.decode_sampled if kind == "sampled" else kinds.decode_prop
            base = self._origin[1] if self._origin is not None else 0  # absolute offsets in errors
            try:
                view = self._view = decode(self.raw, self.frame_count, base=base)
            except MotnError as exc:
                self.error = exc
                raise
        return view

    def __repr__(self) -> str:
        where = f" at data+0x{self.data_ofs:x}" if self.data_ofs is not None else ""
        return f"Record({self.kind}, frames={self.frame_count}, rig={self.rig}{where})"


@functools.lru_cache(maxsize=1)
def _new_keyframed_attributes() -> dict:
    """The attributes of ``Record("keyframed", 0)``, whatever Record's __init__ sets."""
    return dict(Record("keyframed", 0).__dict__)


@dataclass(eq=False)
class Sequence:
    """A named table entry and the record it points to.

    Attributes:
        name:   the entry's name, e.g. ``"A_WALK_L_02"``.
        record: the :class:`Record` (possibly shared with other entries).
        extra:  the entry's extra-data block bytes (possibly shared).
        index:  position in the sequence table.
        error:  a MotnError if the entry itself is damaged (its name or
                extra-data pointer); touching ``tracks`` or ``sample`` raises it.
        extra_ofs: absolute offset of the extra block when loaded from a file
                (for error messages; the writer lays blocks out afresh).
    """

    name: str
    record: Record
    extra: bytes = b"\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0"
    index: int = -1
    error: MotnError | None = None
    extra_ofs: int | None = None

    def __setattr__(self, name: str, value) -> None:
        if name == "record":
            if not isinstance(value, Record):
                raise TypeError(f"a sequence's record must be a Record, not {type(value).__name__}")
            owner = self.__dict__.get("_owner")
            motn_file = owner() if owner is not None else None
            if motn_file is not None and "record" in self.__dict__ \
                    and self.__dict__["record"] is not value:
                motn_file._assign_record(self, value)  # checks aliases, keeps records in step
        object.__setattr__(self, name, value)

    @property
    def kind(self) -> RecordKind:
        return self.record.kind

    @property
    def rig(self) -> int:
        return self.record.rig

    @property
    def frame_count(self) -> int:
        return self.record.frame_count

    @property
    def data_ofs(self) -> int | None:
        """Offset of the record relative to the data section (None if not from a file)."""
        return self.record.data_ofs

    @property
    def sampled(self):
        """The decoded sampled record (see :attr:`Record.sampled`), or None."""
        try:
            return self.record.sampled
        except MotnError as exc:
            raise exc.with_context(sequence=self.name) from None

    @property
    def prop(self):
        """The decoded prop record (see :attr:`Record.prop`), or None."""
        try:
            return self.record.prop
        except MotnError as exc:
            raise exc.with_context(sequence=self.name) from None

    @property
    def tracks(self) -> list[Track]:
        """The record's tracks; raises MotnError (naming this sequence) if it is damaged."""
        if self.error is not None:
            raise self.error
        try:
            return self.record.tracks
        except MotnError as exc:
            raise exc.with_context(sequence=self.name) from None

    def sample(self, *, code0: Code0Rule = "zero", unit: RotationUnit = "rad") -> np.ndarray:
        """Every track at every frame: a float array (n_tracks, frame_count), rows in
        :attr:`tracks` order; positions in metres, rotations in ``unit`` ("rad",
        "deg", "rev"), prop scales as factors.

        Keyframed: cubic Hermite between keys with the stored slopes, steps at
        repeated frames, hold after the last key; see
        :func:`motn_kaitai.evaluate.sample_record` for ``code0`` ("zero" or "skip").
        Sampled and prop records store every frame, so this is their stored
        values (``code0`` does not apply). A prop array has one sample more
        (frame ``frame_count``), which is in its tracks but not here. Not decided
        by the file for sampled records: the axis of a hinge bone's one angle
        (row axis "x", track ``hinge=True``) and the Euler order of the triples.
        Row i is ``tracks[i]``; :meth:`sample_table` gives the same values with
        their labels.
        """
        if self.error is not None:
            raise self.error
        try:
            if self.kind == "keyframed":
                return evaluate.sample_record(self.record, code0=code0, unit=unit)
            if code0 not in evaluate.CODE0_RULES:
                raise ValueError(f"code0 must be one of {evaluate.CODE0_RULES}, not {code0!r}")
            view = self.sampled if self.kind == "sampled" else self.prop
            return view.values(unit)[:, :self.frame_count]
        except MotnError as exc:
            raise exc.with_context(sequence=self.name) from None

    @property
    def extra_data(self) -> ExtraBlock:
        """This entry's extra-data block decoded (:class:`motn_kaitai.extra.ExtraBlock`:
        header words, commands, events), decoded afresh on each access: to change it,
        edit the result and pass it to :meth:`set_extra`. Raises MotnError if damaged."""
        if self.error is not None:
            raise self.error
        try:
            return decode_extra(self.extra, base=self.extra_ofs or 0)
        except MotnError as exc:
            raise exc.with_context(sequence=self.name) from None

    @property
    def events(self) -> list[ExtraEvent]:
        """The events of this entry's extra block (:class:`motn_kaitai.extra.ExtraEvent`:
        frame, type, param, args); empty when it has no event list."""
        return list(self.extra_data.events or [])

    def set_extra(self, block: ExtraBlock) -> None:
        """Give this entry the extra block ``block`` (an ExtraBlock, e.g. ``extra_data``
        after editing its events); the writer writes it (as a block of its own if other
        entries shared the old one). Raises MotnError if the block cannot be encoded."""
        self.extra = encode_extra(block)

    def track(self, bone: int | str, channel: str, axis: str) -> Track:
        """The track of ``bone`` (an id, or a bone name in any case, e.g. ``"RightFoot"``),
        ``channel`` ("pos" or "rot") and ``axis`` ("x", "y" or "z"); KeyError if this
        sequence does not animate it, ValueError for a channel or axis that does not exist."""
        if channel not in CHANNELS:
            raise ValueError(f"channel must be one of {', '.join(CHANNELS)}, not {channel!r}")
        if axis not in AXES:
            raise ValueError(f"axis must be one of {', '.join(AXES)}, not {axis!r}")
        bone_id = resolve_bone(bone, self.rig)
        for t in self.tracks:
            if t.bone_id == bone_id and t.channel == channel and t.axis == axis:
                return t
        raise KeyError(f"{self.name} has no {channel}.{axis} track for bone {bone_id}")

    def sample_table(self, *, code0: Code0Rule = "zero", unit: RotationUnit = "rad") -> SampleTable:
        """:meth:`sample` with its labels: a :class:`SampleTable` whose ``values`` row i
        is ``tracks[i]`` labelled ``labels[i]`` (``"9:RightFoot.rot.x"``)."""
        values = self.sample(code0=code0, unit=unit)
        tracks = list(self.tracks)
        return SampleTable(self.name, unit, tracks, [track_label(t) for t in tracks],
                           np.arange(self.frame_count), values)

    def __repr__(self) -> str:
        return f"Sequence(#{self.index} {self.name!r}, {self.record!r})"


def track_label(track: Track) -> str:
    """A track's label, ``BONE:NAME.CHANNEL.AXIS`` (``"9:RightFoot.rot.x"``; ``bone`` for an unnamed bone)."""
    node = getattr(track, "node_index", None)
    if node is not None:  # a prop node, not a skeleton bone
        return f"node{node}.{track.channel}.{track.axis}"
    return f"{track.bone_id}:{track.bone_name or 'bone'}.{track.channel}.{track.axis}"


def resolve_bone(bone: int | str, rig: int = 0) -> int:
    """A bone id from an id (int or digit string) or a bone name of ``rig`` in any case."""
    from .bones import HUMAN_BONES
    if isinstance(bone, bool) or not isinstance(bone, (int, str)):
        raise TypeError(f"bone must be an id or a name, not {type(bone).__name__}")
    if isinstance(bone, int) or bone.isdigit():
        return int(bone)
    for bone_id in HUMAN_BONES:
        name = bone_name(bone_id, rig)
        if name is not None and name.lower() == bone.lower():
            return bone_id
    raise KeyError(f"no bone named {bone!r} on rig {rig}")


@dataclass(eq=False)
class SampleTable:
    """Per-frame values of a sequence with their labels (:meth:`Sequence.sample_table`).

    Attributes:
        name:   the sequence name.
        unit:   the rotation unit of the values ("rad", "deg" or "rev"); positions are metres.
        tracks: the tracks, one per row of ``values``.
        labels: one label per track, ``BONE:NAME.CHANNEL.AXIS``.
        frames: the frame numbers 0 .. frame_count-1 (the columns of ``values``).
        values: float array (n_tracks, frame_count).
    """

    name: str
    unit: str
    tracks: list[Track]
    labels: list[str]
    frames: np.ndarray
    values: np.ndarray

    def __getitem__(self, label: str) -> np.ndarray:
        """The row of one label (``table["9:RightFoot.rot.x"]``)."""
        try:
            return self.values[self.labels.index(label)]
        except ValueError:
            raise KeyError(f"no column {label!r}; the labels are {', '.join(self.labels)}") from None

    def __repr__(self) -> str:
        return (f"SampleTable({self.name!r}, {len(self.labels)} tracks x {len(self.frames)} frames, "
                f"unit={self.unit!r})")


def close_matches(key: str, names: list[str]) -> str:
    """``"; close matches: A, B"`` for the names close to ``key`` ignoring case, or ``""``."""
    by_upper: dict[str, str] = {}
    for n in names:
        by_upper.setdefault(n.upper(), n)
    close = [n for n in names if n.upper() == key.upper()]
    close += [by_upper[u] for u in difflib.get_close_matches(key.upper(), list(by_upper), n=5,
                                                             cutoff=0.6) if by_upper[u] not in close]
    return f"; close matches: {', '.join(close[:5])}" if close else ""


@dataclass(eq=False)
class MotnFile:
    """A whole MOTN file.

    Attributes:
        sequences:       entries in table order.
        records:         every record in data-section order, orphans included.
        extra_blocks:    the extra-data blocks in file order (each entry's
                         ``extra`` is one of these objects).
        trailer:         the bytes after the last record (a 32-byte build stamp;
                         :data:`BUILD_STAMP` by default).
        attributes_high: bits 12-31 of the header's attributes word.
        header_padding:  the 12 bytes at 0x14.
        name_padding:    the bytes between the last name and the data section.
    """

    sequences: list[Sequence]
    records: list[Record] = field(default_factory=list)
    extra_blocks: list[bytes] = field(default_factory=list)
    trailer: bytes = BUILD_STAMP
    attributes_high: int = 0
    header_padding: bytes = b"\0" * 12
    name_padding: bytes | None = None

    #: (file bytes, layout snapshot) when loaded; see :meth:`unchanged_original`.
    _origin: tuple | None = field(default=None, init=False, repr=False, compare=False)

    def _snapshot(self) -> tuple:
        """What decides the file's layout: entries (object, name, record object, extra
        bytes), the record list, the extra blocks, and the bytes around them."""
        return ([(s, s.name, s.record, bytes(s.extra)) for s in self.sequences],
                list(self.records), [bytes(b) for b in self.extra_blocks], bytes(self.trailer),
                self.attributes_high, bytes(self.header_padding),
                None if self.name_padding is None else bytes(self.name_padding))

    def remember_origin(self, data: bytes) -> None:
        """Remember the file this model was loaded from (see :meth:`unchanged_original`)."""
        self._origin = (data, self._snapshot())

    def unchanged_original(self) -> bytes | None:
        """The bytes this model was loaded from, while nothing in it was edited: the same
        entries, names, records, extra blocks, padding and trailer, and every record
        unchanged (:meth:`Record.unchanged_original`); None otherwise.

        The writer returns these bytes as they are, so a file the loader accepts is
        rebuilt byte for byte, table layout included (names shared or out of order,
        damaged entries, pointers into other records), which no layout rule could
        reproduce. Any edit makes the writer lay the whole file out from the model."""
        if self._origin is None:
            return None
        data, (entries, records, extras, *rest) = self._origin
        now = self._snapshot()
        if len(now[0]) != len(entries) or len(now[1]) != len(records) or now[2] != extras \
                or list(now[3:]) != rest:
            return None
        if any(a[0] is not b[0] or a[1] != b[1] or a[2] is not b[2] or a[3] != b[3]
               for a, b in zip(now[0], entries)):
            return None
        if any(a is not b for a, b in zip(now[1], records)):
            return None
        referenced = {id(s.record): s.record for s in self.sequences}
        for r in records:
            referenced.pop(id(r), None)
        if any(r.unchanged_original() is None for r in [*records, *referenced.values()]):
            return None
        return data

    def __post_init__(self) -> None:
        for seq in self.sequences:
            seq._owner = weakref.ref(self)  # so `seq.record = ...` keeps this file in step

    def __len__(self) -> int:
        return len(self.sequences)

    def __iter__(self) -> Iterator[Sequence]:
        return iter(self.sequences)

    @property
    def names(self) -> list[str]:
        return [s.name for s in self.sequences]

    def __getitem__(self, key: str | int) -> Sequence:
        """A sequence by table index (negative counts from the end) or by name;
        KeyError lists close matches, ignoring case."""
        if isinstance(key, bool) or not isinstance(key, (int, str)):
            raise TypeError(f"a sequence is looked up by name or index, not {type(key).__name__}")
        if isinstance(key, int):
            if not -len(self.sequences) <= key < len(self.sequences):
                raise IndexError(f"no sequence #{key}; the file has {len(self.sequences)}")
            return self.sequences[key]
        for seq in self.sequences:
            if seq.name == key:
                return seq
        raise KeyError(f"no sequence named {key!r}{close_matches(key, self.names)}")

    def damaged(self) -> list[tuple[Sequence, MotnError]]:
        """Every damaged sequence with its error, in table order.

        Loading is lazy, so ``Record.error`` is only known for what has been
        decoded; this decodes every sequence's record (tracks, sampled and prop
        views) and is the reliable way to know what is damaged.
        """
        out = []
        for seq in self.sequences:
            try:
                _ = seq.tracks, seq.sampled, seq.prop  # decoded for their errors
            except MotnError as exc:
                out.append((seq, exc))
        return out

    def __repr__(self) -> str:
        referenced = {id(s.record): s.record for s in self.sequences}
        kinds: dict[str, int] = {}
        for r in referenced.values():
            kinds[r.kind] = kinds.get(r.kind, 0) + 1
        orphans = sum(id(r) not in referenced for r in self.records)
        return (f"MotnFile({len(self.sequences)} sequences, {len(referenced)} records"
                + (f" (+{orphans} unreferenced)" if orphans else "") + ": "
                + ", ".join(f"{k} {v}" for k, v in sorted(kinds.items())) + ")")

    @property
    def orphans(self) -> list[Record]:
        """Records in the data section that no entry references."""
        used = {id(s.record) for s in self.sequences}
        return [r for r in self.records if id(r) not in used]

    # --- editing (see docs/WRITING.md "Editing a file") ---------------------------------------

    def _entry(self, key) -> Sequence:
        """An entry by name, table index or the Sequence itself (which must be in this file)."""
        if isinstance(key, Sequence):
            if any(s is key for s in self.sequences):
                return key
            raise ValueError(f"sequence {key.name!r} is not an entry of this file")
        if isinstance(key, bool) or not isinstance(key, (str, int, np.integer)):
            raise TypeError(f"an entry is given by name, index or Sequence, not {type(key).__name__}")
        if isinstance(key, str):
            return self[key]
        if not -len(self.sequences) <= key < len(self.sequences):
            raise IndexError(f"no sequence #{key}; the file has {len(self.sequences)}")
        return self.sequences[int(key)]

    def _check_name(self, name, entry: Sequence | None = None) -> str:
        if not isinstance(name, str):
            raise TypeError(f"a name is a str, not {type(name).__name__}")
        if not name.isascii() or "\0" in name:
            raise ValueError(f"name {name!r} must be ASCII without NUL")
        if any(s.name == name and s is not entry for s in self.sequences):
            raise ValueError(f"there is already a sequence named {name!r}")
        return name

    def _renumber(self) -> None:
        """After the table changed: entries' positions, and zero name padding shorter than
        4 bytes left to the writer (zeros to the 4-byte boundary), as names moved."""
        for i, seq in enumerate(self.sequences):
            seq.index = i
        pad = self.name_padding
        if pad is not None and len(pad) < 4 and not bytes(pad).strip(b"\0"):
            self.name_padding = None

    def _users(self, record: Record) -> list[Sequence]:
        return [s for s in self.sequences if s.record is record]

    def _drop_if_unused(self, record: Record) -> None:
        """Take a record no entry uses any more out of ``records`` (so it is not written as
        an orphan; orphans are the unreferenced records the file came with)."""
        if not self._users(record):
            self.records = [r for r in self.records if r is not record]

    def _place(self, record: Record, instead_of: Record | None = None) -> None:
        """Put ``record`` in ``records``: where ``instead_of`` is, else at the end."""
        if any(r is record for r in self.records):
            return
        for i, r in enumerate(self.records):
            if r is instead_of:
                self.records.insert(i, record)
                return
        self.records.append(record)

    def aliases(self, key) -> list[Sequence]:
        """The other entries that share this entry's record."""
        seq = self._entry(key)
        return [s for s in self._users(seq.record) if s is not seq]

    def add_sequence(self, name: str, record: Record, *, extra: bytes | None = None,
                     index: int | None = None) -> Sequence:
        """Add an entry named ``name`` for ``record`` (a new record goes to the end of the
        data section), before table position ``index`` (default: at the end). ``extra``
        is its extra-data block (default: an empty 16-byte block)."""
        name = self._check_name(name)
        if not isinstance(record, Record):
            raise TypeError(f"record must be a Record, not {type(record).__name__}")
        if extra is None:
            extra = Sequence.extra
        elif not isinstance(extra, bytes):
            raise TypeError(f"extra must be bytes, not {type(extra).__name__}")
        elif len(extra) < 16 or len(extra) % 4 or extra[-4:] != b"\0\0\0\0":
            raise ValueError("an extra block is a 12-byte header and commands: a multiple of 4 "
                             f"bytes, at least 16, ending in u32 0 (got {len(extra)} bytes)")
        seq = Sequence(name, record, extra)
        self.sequences.insert(len(self.sequences) if index is None else index, seq)
        seq._owner = weakref.ref(self)
        self._place(record)
        self._renumber()
        return seq

    def remove_sequence(self, key) -> Sequence:
        """Remove an entry; its record goes too unless another entry uses it."""
        seq = self._entry(key)
        self.sequences = [s for s in self.sequences if s is not seq]
        seq.__dict__.pop("_owner", None)
        self._drop_if_unused(seq.record)
        self._renumber()
        return seq

    def rename_sequence(self, key, name: str) -> None:
        """Give an entry a new name (ASCII, no NUL, not another entry's)."""
        seq = self._entry(key)
        seq.name = self._check_name(name, seq)
        self._renumber()

    def repoint(self, key, target) -> None:
        """Point one entry at another record: a :class:`Record`, or the name/index of an
        entry whose record it then shares (an alias). Its aliases keep the old record;
        a record no entry uses any more is dropped."""
        seq = self._entry(key)
        record = target if isinstance(target, Record) else self._entry(target).record
        self._set_record(seq, record)

    alias = repoint

    def unalias(self, key) -> Record:
        """Give an entry its own copy of the record it shares (placed right after it);
        returns the copy. ValueError if no other entry shares it."""
        seq = self._entry(key)
        if not self.aliases(seq):
            raise ValueError(f"sequence {seq.name!r} does not share its record")
        old = seq.record
        copy = old.copy()
        i = next((k for k, r in enumerate(self.records) if r is old), len(self.records) - 1)
        self.records.insert(i + 1, copy)
        object.__setattr__(seq, "record", copy)
        return copy

    def replace_record(self, key, record: Record) -> None:
        """Put ``record`` in place of a record (given as a Record, or by an entry using it)
        for every entry that uses it, at its place in the data section."""
        if not isinstance(record, Record):
            raise TypeError(f"record must be a Record, not {type(record).__name__}")
        old = key if isinstance(key, Record) else self._entry(key).record
        users = self._users(old)
        if not users and not any(r is old for r in self.records):
            raise ValueError("that record is not part of this file")
        self._place(record, instead_of=old)
        for seq in users:
            object.__setattr__(seq, "record", record)
        self.records = [r for r in self.records if r is not old]

    def _set_record(self, seq: Sequence, record: Record) -> None:
        if not isinstance(record, Record):
            raise TypeError(f"record must be a Record, not {type(record).__name__}")
        old = seq.record
        if old is record:
            return
        self._place(record, instead_of=old)
        object.__setattr__(seq, "record", record)
        self._drop_if_unused(old)

    def _assign_record(self, seq: Sequence, record: Record) -> None:
        """``seq.record = record`` on an entry of this file: refused when other entries share
        the old record (say which, and how to choose), else the new record takes the old
        one's place in the data section."""
        others = self.aliases(seq)
        if others:
            names = ", ".join(s.name for s in others[:3]) + (", ..." if len(others) > 3 else "")
            raise ValueError(
                f"{seq.name!r} shares its record with {len(others)} other entr"
                f"{'y' if len(others) == 1 else 'ies'} ({names}); use "
                f"replace_record({seq.name!r}, rec) to change it for all of them, or "
                f"repoint({seq.name!r}, rec) to re-point {seq.name!r} alone")
        old = seq.record
        self._place(record, instead_of=old)
        seq.__dict__["record"] = record
        self._drop_if_unused(old)


# --- editing ------------------------------------------------------------------------------------
# Records are shared by identity: every entry that uses a record sees an edit to it. Edits are
# checked when made (TypeError for a wrong type, ValueError naming what is wrong), so a model
# edited through this API writes (motn_kaitai.write) without surprises.

def _checked_tracks(tracks, frame_count: int, rig: int) -> list[Track]:
    """``tracks`` as a list in file order (bone, then px py pz rx ry rz), checked by the
    writer's validator (:mod:`motn_kaitai.validate`, strict rules) against the record's
    ``frame_count``; ValueError names the track and key."""
    if isinstance(tracks, (str, bytes, Track)) or not hasattr(tracks, "__iter__"):
        raise TypeError(f"tracks must be a list of Track objects, not {type(tracks).__name__}")
    tracks = list(tracks)
    seen: dict[tuple[int, int], int] = {}
    try:
        for i, t in enumerate(tracks):
            if not isinstance(t, Track):
                raise TypeError(f"tracks[{i}] is a {type(t).__name__}, not a Track")
            key = (int(t.bone_id) if isinstance(t.bone_id, (int, np.integer)) else -1,
                   check_identity(_edit_label(i, t), t.bone_id, t.channel, t.axis))
            if key in seen:
                raise ValueError(f"{_edit_label(i, t)}: tracks[{seen[key]}] is the same bone, "
                                 f"channel and axis")
            seen[key] = i
        check_keys(tracks, frame_count, label=_edit_label)
    except MotnError as exc:
        raise ValueError(exc.reason) from None
    keys = list(seen)  # one per track, in track order
    ordered = [tracks[i] for i in sorted(range(len(tracks)), key=keys.__getitem__)]
    for t in ordered:
        t.rig = rig
    return ordered


def _edit_label(i: int, t: Track) -> str:
    return f"tracks[{i}] (bone {t.bone_id} {t.channel}.{t.axis})"
