"""Tracks: a bone's channel axis as keys (``Track``, ``TrackView`` on a decoded key table)
or as stored per-frame values (``FrameTrack``, sampled and prop records)."""
from __future__ import annotations

import itertools
from collections.abc import Callable
from typing import cast

import numpy as np

from . import kinds
from .bones import bone_name
from .decode import KeyTable
from .encode import encode_key, track_arrays
from .layout import SLOTS, Axis, Channel, HalfRule, RotationUnit, half_to_float, rotation_scale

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

    def values_in(self, unit: RotationUnit = "rad", half: HalfRule = "ieee") -> np.ndarray:
        """Per-key values with rotations in ``unit``: ``"rad"``, ``"deg"`` or ``"rev"``
        (revolutions, the file's unit). Positions are always metres. ``half`` is the
        binary16 decoding: ``"ieee"`` or the game's ``"game"`` (docs/SEMANTICS.md)."""
        factor = rotation_scale(unit)  # checks the unit on position tracks too
        scale = factor if self.is_rotation else 1.0
        words = np.asarray(self.words, dtype=np.uint16)
        flags = np.asarray(self.flags)
        if len(words) == 0:
            return np.zeros(len(flags))
        # The value is the last word of each key; keys without words (code 0) give 0.
        raw = half_to_float(words[np.maximum(np.asarray(self.word_offsets[1:]) - 1, 0)], half)
        raw[flags == 0] = 0.0
        return raw * scale if scale != 1.0 else raw

    def slopes_in(self, unit: RotationUnit = "rad", half: HalfRule = "ieee"
                  ) -> tuple[np.ndarray, np.ndarray]:
        """Per-key (slope_in, slope_out) per second, rotations in ``unit``, words decoded by
        ``half`` (see :meth:`values_in`). Code 3 stores [in, out, value], code 2 [slope,
        value] (both sides); codes 0 and 1 are flat."""
        factor = rotation_scale(unit)  # checks the unit on position tracks too
        scale = factor if self.is_rotation else 1.0
        words = half_to_float(self.words, half)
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

    def values_in(self, unit: RotationUnit = "rad", half: HalfRule = "ieee") -> np.ndarray:
        """Per-key values with rotations in ``unit`` (see :meth:`Track.values_in`)."""
        if unit == "rad" and half == "ieee":
            return self.values
        return super().values_in(unit, half)

    def slopes_in(self, unit: RotationUnit = "rad", half: HalfRule = "ieee"
                  ) -> tuple[np.ndarray, np.ndarray]:
        """Per-key (slope_in, slope_out) per second (see :meth:`Track.slopes_in`)."""
        if unit == "rad" and half == "ieee":
            return self.slope_in, self.slope_out
        return super().slopes_in(unit, half)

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
        hinge:      a sampled hinge bone (7, 14, 28, 34): one angle, a rotation
                    about the bone's z (``axis`` is ``"z"``, ``layout.HINGE_AXIS``).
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

    def values_in(self, unit: str = "rad", half: HalfRule = "ieee") -> np.ndarray:
        """Per-key values: rotations in ``unit`` ("rad", "deg", "rev"), positions in
        metres, scales as factors (binary16 words decoded by ``half``)."""
        return kinds.decode_words(self.words, self.encoding, unit, half)

    def slopes_in(self, unit: str = "rad", half: HalfRule = "ieee") -> tuple[np.ndarray, np.ndarray]:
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
