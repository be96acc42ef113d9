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
import re
import weakref
from dataclasses import dataclass, field
from collections.abc import Iterable, Iterator

import numpy as np

from . import evaluate
from .bones import bone_id
from .errors import MotnError
from .evaluate import Code0Rule
from .extra import ExtraBlock, ExtraEvent, decode_extra, encode_extra
from .layout import (AXES, CHANNEL_BITS, CHANNELS, HALF_RULES, KINDS, ROTATION_UNITS, TRAILER_LEN,
                     HalfRule, RecordKind, RotationUnit, rotation_scale)
from .records import KeySource, Record
from .tracks import FrameTrack, Track, TrackView, frame_tracks, tracks_from_table

# Tracks and records have modules of their own (tracks.py, records.py); this module is
# where the file model is imported from, so it names them too.
__all__ = ["Track", "TrackView", "FrameTrack", "Record", "Sequence", "MotnFile", "KeySource",
           "tracks_from_table", "frame_tracks", "SampleTable", "track_label", "resolve_bone",
           "close_matches", "select", "lookup", "value_unit",
           "BUILD_STAMP", "KINDS", "CHANNELS", "AXES", "CHANNEL_BITS", "ROTATION_UNITS",
           "UNIT_NAMES", "rotation_scale"]

#: The words for the units, for messages and labels.
UNIT_NAMES = {"m": "metres", "rad": "radians", "deg": "degrees", "rev": "revolutions"}

#: Default trailer of a new file: a 32-byte ctime-style build stamp like the
#: retail file's (which reads "Fri Nov 12 16:10:23 1999"), dated at the epoch
#: so that writing a model never depends on the clock.
BUILD_STAMP = b"Thu Jan  1 00:00:00 1970\n".ljust(TRAILER_LEN, b"\0")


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

    def sample(self, *, code0: Code0Rule = "zero", unit: RotationUnit = "rad",
               half: HalfRule = "ieee") -> np.ndarray:
        """Every track at every frame: a float array (n_tracks, frame_count), rows in
        :attr:`tracks` order; positions in metres, rotations in ``unit`` ("rad",
        "deg", "rev"), prop scales as factors.

        Keyframed: cubic Hermite between keys with the stored slopes, steps at
        repeated frames, hold after the last key; see
        :func:`motn_kaitai.evaluate.sample_record` for ``code0`` ("zero" or "skip").
        Sampled and prop records store every frame, so this is their stored
        values (``code0`` does not apply). A prop array has one sample more
        (frame ``frame_count``), which is in its tracks but not here. A sampled
        hinge bone's one angle is a rotation about z (row axis "z", track
        ``hinge=True``); triples compose as Rz·Ry·Rx (docs/SEMANTICS.md).
        ``half`` is the binary16 decoding: ``"ieee"`` (default) or the game's
        ``"game"``, which differs on subnormal and Inf/NaN words only.
        Row i is ``tracks[i]``; :meth:`sample_table` gives the same values with
        their labels.
        """
        if self.error is not None:
            raise self.error
        try:
            if self.kind == "keyframed":
                return evaluate.sample_record(self.record, code0=code0, unit=unit, half=half)
            if code0 not in evaluate.CODE0_RULES:
                raise ValueError(f"code0 must be one of {evaluate.CODE0_RULES}, not {code0!r}")
            if half not in HALF_RULES:
                raise ValueError(f"half must be one of {HALF_RULES}, not {half!r}")
            view = self.sampled if self.kind == "sampled" else self.prop
            return view.values(unit, half)[:, :self.frame_count]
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

    def sample_table(self, *, code0: Code0Rule = "zero", unit: RotationUnit = "rad",
                     half: HalfRule = "ieee") -> SampleTable:
        """:meth:`sample` with its labels: a :class:`SampleTable` whose ``values`` row i
        is ``tracks[i]`` labelled ``labels[i]`` (``"9:RightFoot.rot.x"``)."""
        values = self.sample(code0=code0, unit=unit, half=half)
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
    if isinstance(bone, bool) or not isinstance(bone, (int, str)):
        raise TypeError(f"bone must be an id or a name, not {type(bone).__name__}")
    if isinstance(bone, int) or bone.isdigit():
        return int(bone)
    found = bone_id(bone, rig)
    if found is None:
        raise KeyError(f"no bone named {bone!r} on rig {rig}")
    return found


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

    def merge(self, part: MotnFile, *, add: bool = False, unalias: bool = False):
        """Put the sequences of ``part`` in place of their namesakes (record and extra data;
        an edited record shared with aliases changes for them too, unless ``unalias``); a
        name this file lacks is a ValueError unless ``add``. Returns the
        :class:`~motn_kaitai.merge.MergeReport` (docs/DUMP-JSON.md, "Patching a file")."""
        from .merge import merge
        return merge(self, part, add=add, unalias=unalias)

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


def value_unit(channel: str, unit: RotationUnit = "rad") -> str:
    """The unit of a channel's values: ``"m"`` for positions, ``unit`` for rotations
    (slopes are that unit per second)."""
    return unit if channel == "rot" else "" if channel == "scale" else "m"


def select(motn_file: MotnFile, names: Iterable[str | int] | None = None) -> list[Sequence]:
    """The sequences named by ``names`` (names, or table indexes as ints or
    digit strings), in the order given; all sequences when ``names`` is None
    or empty. An unknown name raises KeyError listing close matches."""
    if not names:
        return list(motn_file.sequences)
    chosen = []
    for key in names:
        chosen.append(lookup(motn_file, key))
    return chosen


def lookup(motn_file: MotnFile, key: str | int) -> Sequence:
    """One sequence by name, or by table index (an int or a string of digits
    that is not itself a name; negative indexes count from the end, as in Python)."""
    if isinstance(key, bool) or not isinstance(key, (int, str)):
        raise TypeError(f"a sequence is named by a name or an index, not {type(key).__name__}")
    if isinstance(key, int) or (re.fullmatch(r"-?[0-9]+", key) and key not in motn_file.names):
        i, n = int(key), len(motn_file.sequences)
        if not -n <= i < n:
            raise KeyError(f"no sequence #{i}; the file has {n}"
                           + (f" (0..{n - 1}, or -{n}..-1 from the end)" if n else ""))
        return motn_file.sequences[i]
    return motn_file[key]
