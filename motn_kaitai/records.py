"""Records: the bytes one or more sequence entries point at, decoded on first use, with
the provenance digests that prove a loaded record unchanged (so it is written back byte
for byte)."""
from __future__ import annotations

import functools
import hashlib
from typing import Protocol

import numpy as np

from . import kinds
from .decode import KeyTable, decode_keyframed, table_from_tracks
from .errors import MotnError
from .layout import FRAME_COUNT_MASK, KINDS, RIG_ID_MASK, SLOT_INDEX, WIDE_COUNTS_BIT, RecordKind
from .tracks import Track, TrackView, frame_tracks, tracks_from_table
from .validate import check_identity, check_keys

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
    def loaded_span(self) -> tuple[int, int] | None:
        """Absolute (start, end) of :attr:`original` in the loaded file (any kind), else None."""
        return None if self._origin is None else (self._origin[1], self._origin[2])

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
        prop record one :class:`~motn_kaitai.tracks.FrameTrack` per channel (one key per frame), made afresh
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
