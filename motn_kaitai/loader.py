"""``load``: a MOTN file into the model, lazily.

Loading reads the header through the generated parser (so its ``valid``
rules apply), the sequence and name tables, and the extent of every record;
it decodes no keys. A keyframed record's tracks are decoded the first time
they are touched (:attr:`Record.tracks`), by the numpy fast path in
:mod:`motn_kaitai.decode` (or, with ``parser="kaitai"``, through the
generated parser's objects).

What a writer needs to rebuild the file byte for byte is kept as well: the
extra-data blocks, unreferenced ("orphan") records found on the data-section
chain, the raw bytes of records the model does not interpret or that are
damaged, the trailer, and every padding region.
"""
from __future__ import annotations

import bisect
import os
import struct
import weakref
from pathlib import Path
from typing import BinaryIO, Literal, get_args

import numpy as np

from . import checks, decode, filekeys, spec
from .errors import MotnError
from .layout import (ENTRY_SIZE, FRAME_COUNT_MASK, NAME_POINTER_SIZE, NOT_KEYFRAMED_BIT,
                     TRAILER_LEN, WIDE_COUNTS_BIT, RecordKind, record_extent,
                     record_extent_arrays, record_kind)
from .model import MotnFile, Record, Sequence, Track, tracks_from_table

__all__ = ["load", "decode_all", "read_source", "tracks_from_table", "tracks_from_kaitai",
           "FileSpan", "LoadedMotnFile", "PARSERS", "Parser", "FileSource"]

FileSource = str | os.PathLike | bytes | bytearray | memoryview | BinaryIO

#: The two implementations that read keys: vectorized numpy, or the generated parser's objects.
Parser = Literal["numpy", "kaitai"]
PARSERS: tuple[Parser, ...] = get_args(Parser)


def read_source(src: FileSource) -> bytes:
    """The bytes of a path, a bytes-like object or a binary file object."""
    if isinstance(src, (bytes, bytearray, memoryview)):
        return bytes(src)
    if isinstance(src, (str, os.PathLike)):
        return Path(src).read_bytes()
    if hasattr(src, "read"):
        data = src.read()
        if not isinstance(data, (bytes, bytearray)):
            raise TypeError("load() needs a binary file object (opened with 'rb')")
        return bytes(data)
    raise TypeError(f"load() takes a path, bytes or a binary file object, not {type(src).__name__}")


def load(src: FileSource, *, parser: Parser = "numpy") -> MotnFile:
    """Load a MOTN file (path, bytes, or binary file object) into a :class:`MotnFile`.

    Nothing is decoded beyond the tables: each keyframed record decodes its
    tracks on first access. A damaged record does not stop the load; touching
    it raises :class:`MotnError` naming the sequence, offset and field.

    Args:
        src:    the file.
        parser: ``"numpy"`` (default) reads tables and keys with vectorized
                numpy; ``"kaitai"`` reads them through the generated parser's
                objects (slower; the reference the numpy path is tested against).
    """
    if parser not in PARSERS:
        raise ValueError(f"parser must be one of {PARSERS}, not {parser!r}")
    data = read_source(src)
    layout = checks.check_header(data)  # offsets, count vs table sizes, before any work
    root = spec.parse(data)
    header = root.header
    entry_errors: dict[int, MotnError] = {}
    if parser == "kaitai":
        rel_ofs, extra_ofs, names, last_name_end = _tables_kaitai(root, data, layout, entry_errors)
    else:
        rel_ofs, extra_ofs, names, last_name_end = _tables_numpy(data, layout, entry_errors)

    extra_blocks, extra_by_ofs = _extra_blocks(data, header, extra_ofs, entry_errors)
    ofs_data = header.ofs_data
    abs_ofs = rel_ofs + ofs_data
    tables = _walk_records(data, ofs_data, _distinct(abs_ofs), parser)
    tables.names, tables.abs_ofs, tables.entry_errors = names, abs_ofs.tolist(), entry_errors
    tables.extra_ofs, tables.extra_by_ofs = extra_ofs.tolist(), extra_by_ofs
    if last_name_end is None:
        last_name_end = header.ofs_name_table + NAME_POINTER_SIZE * len(names)
    name_padding = data[last_name_end:header.ofs_data] if last_name_end <= header.ofs_data else None
    return LoadedMotnFile(tables, extra_blocks, tables.trailer, header.attributes_high,
                          bytes(header.reserved), name_padding)


# --- tables ------------------------------------------------------------------------------------

def _distinct(values: np.ndarray) -> np.ndarray:
    """The distinct values, sorted (np.unique, at a tenth of its cost on a table of offsets)."""
    values = np.sort(values)
    keep = np.ones(len(values), dtype=bool)
    np.not_equal(values[1:], values[:-1], out=keep[1:])
    return values[keep]


#: What the table readers return: record offsets (relative to the data section) and
#: extra-data offsets as int64 arrays, the names, and where the last good name ends
#: (None when no name is good).
_EntryTables = tuple[np.ndarray, np.ndarray, list[str], "int | None"]


def _tables_numpy(data: bytes, layout: checks.Layout, entry_errors: dict[int, MotnError]
                  ) -> _EntryTables:
    """The tables; a damaged name (pointer outside the name area or into another name,
    no NUL, not ASCII) damages only its entry, which gets the name ``#<index>``."""
    n = layout.num_entries
    pairs = np.frombuffer(data, "<u4", 2 * n, layout.ofs_table).reshape(n, 2).astype(np.int64)
    ptrs = np.frombuffer(data, "<u4", n, layout.ofs_names).astype(np.int64)
    fast = _names_fast(data, ptrs, layout.strings_start, layout.ofs_data)
    if fast is not None:
        names, last_end = fast
    else:
        names, ends = _names_checked(data, layout, entry_errors)
        last_end = max(ends, default=None)
    return pairs[:, 0], pairs[:, 1], names, last_end


def _names_fast(data: bytes, ptrs: np.ndarray, lo: int, hi: int
                ) -> tuple[list[str], int | None] | None:
    """All names at once and the end of the last, when every name passes
    :func:`checks.check_name` (pointer in [lo, hi) at the start of a string, NUL before
    ``hi``, ASCII); None otherwise, and the name-by-name path then finds the damaged ones."""
    if len(ptrs) == 0:
        return [], None
    if int(ptrs.min()) < lo or int(ptrs.max()) >= hi:
        return None
    region = data[lo:hi]
    buf = np.frombuffer(region, np.uint8)
    rel = ptrs - lo
    if np.any((rel > 0) & (buf[np.maximum(rel - 1, 0)] != 0)):
        return None  # a pointer into the middle of a name
    nuls = np.flatnonzero(buf == 0)
    if len(nuls) == 0:
        return None
    at = np.searchsorted(nuls, rel)
    if int(at.max()) >= len(nuls):
        return None
    try:
        text = region.decode("ascii")
    except UnicodeDecodeError:
        return None
    stops = nuls[at]
    last_end = int(stops.max()) + lo + 1
    if len(nuls) >= len(rel) and np.array_equal(rel, _string_starts(nuls, len(rel))):
        return text.split("\0", len(rel))[:len(rel)], last_end  # the usual packed table
    return [text[a:b] for a, b in zip(rel.tolist(), stops.tolist())], last_end


def _string_starts(nuls: np.ndarray, n: int) -> np.ndarray:
    """Where the first ``n`` NUL-terminated strings of a region start."""
    starts = np.zeros(n, dtype=np.int64)
    starts[1:] = nuls[:n - 1] + 1
    return starts


def _names_checked(data: bytes, layout: checks.Layout, entry_errors: dict[int, MotnError]
                   ) -> tuple[list[str], list[int]]:
    names, ends = [], []
    for i in range(layout.num_entries):
        try:
            name = checks.check_name(data, layout, i)
        except MotnError as exc:
            entry_errors[i] = exc
            names.append(f"#{i}")
            continue
        names.append(name)
        ends.append(struct.unpack_from("<I", data, layout.ofs_names + NAME_POINTER_SIZE * i)[0]
                    + len(name) + 1)
    return names, ends


def _tables_kaitai(root, data: bytes, layout: checks.Layout, entry_errors: dict[int, MotnError]
                   ) -> _EntryTables:
    """The tables through the generated parser's objects. A name is held to the same
    rule as on the numpy path (:func:`checks.check_name`, before the parser reads it):
    a damaged one damages only its entry, which gets the name ``#<index>``, so both
    parsers accept and reject the same files and give the same names."""
    try:
        entries = root.entries
        pointers = root.ofs_names
        rel_ofs = [e.ofs_record_rel for e in entries]
        extra_ofs = [e.ofs_extra for e in entries]
    except Exception as exc:
        raise spec.wrap_kaitai_error(exc, io_size=len(data)) from exc
    names, ends = [], []
    for i, entry in enumerate(entries):
        try:
            checks.check_name(data, layout, i)
            name = entry.name
        except MotnError as exc:
            entry_errors[i] = exc
            names.append(f"#{i}")
            continue
        except Exception as exc:  # noqa: BLE001 - a parser failure damages this entry alone
            entry_errors[i] = spec.wrap_kaitai_error(exc, sequence=i)
            names.append(f"#{i}")
            continue
        names.append(name)
        ends.append(pointers[i] + len(name) + 1)
    return (np.array(rel_ofs, dtype=np.int64), np.array(extra_ofs, dtype=np.int64), names,
            max(ends, default=None))


def _extra_blocks(data: bytes, header, extra_ofs: np.ndarray,
                  entry_errors: dict[int, MotnError]) -> tuple[list[bytes], dict[int, bytes]]:
    """Extra blocks tile [end of sequence table, name table): block i runs from its offset
    to the next distinct one. Bytes before the first referenced offset form a leading,
    unreferenced block, so the region is always covered. An offset outside the region
    damages only the entries that hold it."""
    lo = header.ofs_sequence_table + ENTRY_SIZE * header.num_entries
    hi = header.ofs_name_table
    inside = (lo <= extra_ofs) & (extra_ofs <= hi)
    for i in np.flatnonzero(~inside).tolist():
        o = int(extra_ofs[i])
        entry_errors.setdefault(i, MotnError(
            f"extra-data offset 0x{o:x} is outside the extra region [0x{lo:x}, 0x{hi:x}]",
            offset=header.ofs_sequence_table + ENTRY_SIZE * i + 4, field="entry.ofs_extra",
            sequence=i))
    distinct = _distinct(extra_ofs[inside]).tolist()
    bounds = distinct + [hi]
    by_ofs = {o: data[o:e] for o, e in zip(bounds, bounds[1:])}
    blocks = list(by_ofs.values())
    if distinct and distinct[0] > lo or not distinct and hi > lo:
        blocks.insert(0, data[lo:distinct[0] if distinct else hi])
    return blocks, by_ofs


# --- records -----------------------------------------------------------------------------------


def _walk_records(data: bytes, ofs_data: int, starts: np.ndarray, parser: str) -> _Tables:
    """Records in data-section order, orphans included, and the trailer; ``starts`` are
    the distinct record offsets of the entries, sorted.

    Gaps between a record's end and the next referenced record are parsed as
    orphan records; bytes that do not parse become one damaged orphan. A keyframed
    record right where the last one ended and inside its span (the common case) gets no
    object here: :class:`_Tables` makes it when it is first asked for.
    """
    size = len(data)
    n_inside = int(np.searchsorted(starts, size - 4, side="right"))  # 4 header bytes in the file
    by_ofs: dict[int, Record] = {}
    for s in starts[n_inside:].tolist():
        by_ofs[s] = Record("keyframed", 0, raw=b"", data_ofs=s - ofs_data, error=MotnError(
            "record offset is past the end of the file", offset=s, field="entry.record"))
    keys = FileKeySet(data) if parser == "numpy" else None  # decodes them together

    s_arr = starts[:n_inside]
    limit = np.append(s_arr[1:], size)  # a record must end by the next one
    fi_arr, ri_arr, e_arr = record_extent_arrays(data, s_arr, limit)
    if np.any(e_arr[:-1] > s_arr[1:]):
        bogus = _bogus_starts(data, s_arr.tolist(), ofs_data)
        by_ofs.update(bogus)
        if bogus:
            s_arr = s_arr[~np.isin(s_arr, list(bogus))]
            limit = np.append(s_arr[1:], size)
            fi_arr, ri_arr, e_arr = record_extent_arrays(data, s_arr, limit)
    inside, extents = s_arr.tolist(), e_arr.tolist()
    frame_words, rig_words = fi_arr.tolist(), ri_arr.tolist()
    tables = _Tables(data, ofs_data, parser, keys, inside, extents, frame_words, rig_words)
    n_inside = len(inside)
    # Which records are in the common case given that the one before is too (then it
    # starts where that one ends); a run of them needs no work here.
    prev_end = np.concatenate(([ofs_data], e_arr[:-1])) if n_inside else e_arr
    common = ((ri_arr & NOT_KEYFRAMED_BIT) == 0) & (e_arr >= 0) & (e_arr <= limit)
    in_run = common & (s_arr == prev_end)
    run_end = np.append(np.flatnonzero(~in_run), n_inside).tolist()  # i -> next not in a run
    is_common = common.tolist()
    order: list[Record | int] = []
    made: list[Record] = []  # the records made here that are in ``order``
    pos = end = ofs_data
    i = 0
    while i < n_inside:
        start = inside[i]
        if pos == start and is_common[i]:
            j = run_end[bisect.bisect_right(run_end, i)]
            order.extend(range(i, j))
            if keys is not None:
                keys.starts += inside[i:j]
            pos = end = extents[j - 1]
            i = j
            continue
        nxt = inside[i + 1] if i + 1 < n_inside else None
        orphans = _orphans(data, pos, start, ofs_data, parser, keys)
        e = extents[i]
        rec, e = _referenced(data, start, nxt, None if e < 0 else e, frame_words[i],
                             rig_words[i], ofs_data, parser, keys)
        order += orphans
        order.append(rec)
        made += orphans
        by_ofs[start] = rec
        pos = end = e
        i += 1
    tables.order, tables.by_ofs, tables.trailer = order, by_ofs, data[end:]
    _remember_originals(data, ofs_data, by_ofs.values())
    _remember_originals(data, ofs_data, made)
    return tables


class _Tables:
    """What ``load`` read, from which the loaded file makes its Sequence and Record objects
    when first asked for (each once; entries that share a record share its object)."""

    def __init__(self, data: bytes, ofs_data: int, parser: str, keys: FileKeySet | None,
                 inside: list[int], extents: list[int], frame_words: list[int],
                 rig_words: list[int]) -> None:
        self.data, self.ofs_data, self.parser, self.keys = data, ofs_data, parser, keys
        self.inside, self.extents = inside, extents  # extents: -1 where unknown
        self.frame_words, self.rig_words = frame_words, rig_words
        self.made: dict[int, Record] = {}  # index in inside -> the record made
        self.order: list[Record | int] = []  # data-section order; ints index inside
        self.by_ofs: dict[int, Record] = {}  # records made at load, by start
        self.trailer = b""
        self.names: list[str] = []
        self.abs_ofs: list[int] = []
        self.extra_ofs: list[int] = []  # absolute offset of each entry's extra block
        self.extra_by_ofs: dict[int, bytes] = {}  # the extra block at each offset
        self._extras: list[bytes] | None = None
        self.entry_errors: dict[int, MotnError] = {}
        self.sequences: dict[int, Sequence] = {}  # index -> the sequence made
        self.owner: weakref.ref[MotnFile] | None = None  # the file they belong to

    def record(self, i: int) -> Record:
        """The common-case keyframed record ``inside[i]``."""
        rec = self.made.get(i)
        if rec is None:
            start, e = self.inside[i], self.extents[i]
            assert e >= 0  # common-case records have an extent
            rec = self.made[i] = Record.loaded_keyframed(
                self.data, start, e, self.frame_words[i], self.rig_words[i],
                start - self.ofs_data, FileSpan(self.data, start, e, self.parser, self.keys))
        return rec

    @property
    def extras(self) -> list[bytes]:
        """Each entry's extra block (b"" for an offset outside the region)."""
        if self._extras is None:
            get = self.extra_by_ofs.get
            self._extras = [get(eo, b"") for eo in self.extra_ofs]
        return self._extras

    def extra(self, i: int) -> bytes:
        return self.extra_by_ofs.get(self.extra_ofs[i], b"")

    def record_at(self, start: int) -> Record:
        rec = self.by_ofs.get(start)
        # Not made at load: a common-case record, found in the sorted starts.
        return rec if rec is not None else self.record(bisect.bisect_left(self.inside, start))

    def sequence(self, i: int) -> Sequence:
        seq = self.sequences.get(i)
        if seq is None:
            seq = self.sequences[i] = Sequence(self.names[i], self.record_at(self.abs_ofs[i]),
                                               self.extra(i), i)
            seq.error = self.entry_errors.get(i)
            seq.extra_ofs = self.extra_ofs[i]
            seq._owner = self.owner  # so `seq.record = ...` keeps the file in step
        return seq

    def all_sequences(self) -> list[Sequence]:
        made = self.sequences
        seqs = list(map(Sequence, self.names, map(self.record_at, self.abs_ofs), self.extras,
                        range(len(self.names))))
        for i, err in self.entry_errors.items():
            seqs[i].error = err
        for seq, eo in zip(seqs, self.extra_ofs):
            seq.extra_ofs = eo
            seq._owner = self.owner  # as MotnFile.__post_init__ does
        for i, seq in made.items():
            seqs[i] = seq
        self.sequences = dict(enumerate(seqs))
        return seqs

    def all_records(self) -> list[Record]:
        record = self.record
        return [r if isinstance(r, Record) else record(r) for r in self.order]

    def renamed(self) -> bool:
        """Whether a sequence made so far has a name other than the one loaded."""
        names = self.names
        return any(seq.name != names[i] for i, seq in self.sequences.items())


#: MotnFile._origin of a loaded file until its objects exist (then the loaded state).
_PENDING_ORIGIN = ("pending",)


class LoadedMotnFile(MotnFile):
    """A :class:`MotnFile` read by :func:`load`: its Sequence and Record objects are made
    when first asked for (``sequences``, ``records``, a lookup by name or index makes
    only that sequence and its record), so loading costs no object per entry or record.
    Otherwise it is a MotnFile: every attribute reads and assigns as documented there."""

    def __init__(self, tables: _Tables, extra_blocks: list[bytes], trailer: bytes,
                 attributes_high: int, header_padding: bytes, name_padding: bytes | None) -> None:
        self._lazy: _Tables | None = tables
        tables.owner = weakref.ref(self)
        self.extra_blocks, self.trailer = extra_blocks, trailer
        self.attributes_high, self.header_padding = attributes_high, header_padding
        self.name_padding = name_padding
        self._origin = _PENDING_ORIGIN
        self._loaded_state = (list(extra_blocks), trailer, attributes_high, header_padding,
                              name_padding)

    def _materialize(self) -> None:
        """Make every Sequence and Record object, and remember the loaded state (from the
        tables, not the objects: those made already may have been edited since)."""
        lz = self._lazy
        if lz is None:
            return
        self._lazy = None
        seqs, records = lz.all_sequences(), lz.all_records()
        self.__dict__["sequences"], self.__dict__["records"] = seqs, records
        if self._origin is _PENDING_ORIGIN:
            extras, *rest = self._loaded_state
            entries = [(s, name, lz.record_at(o), bytes(x))
                       for s, name, o, x in zip(seqs, lz.names, lz.abs_ofs, lz.extras)]
            self._origin = (lz.data, (entries, list(records), [bytes(b) for b in extras],
                                      *[bytes(r) if isinstance(r, bytes) else r for r in rest]))

    def _get(name: str):  # type: ignore[misc]  # a property factory, not a method
        def get(self: LoadedMotnFile):
            if self._lazy is not None:
                self._materialize()
            return self.__dict__[name]

        def set_(self: LoadedMotnFile, value) -> None:
            if self._lazy is not None:
                self._materialize()
            self.__dict__[name] = value
        return property(get, set_)

    sequences = _get("sequences")
    records = _get("records")
    del _get

    def __len__(self) -> int:
        lz = self._lazy
        return len(lz.names) if lz is not None else len(self.sequences)

    @property
    def names(self) -> list[str]:
        lz = self._lazy
        if lz is not None and not lz.renamed():
            return list(lz.names)
        return [s.name for s in self.sequences]

    def __getitem__(self, key: str | int) -> Sequence:
        lz = self._lazy
        if lz is None or isinstance(key, bool) or not isinstance(key, (int, str)):
            return super().__getitem__(key)
        n = len(lz.names)
        if isinstance(key, int):
            return lz.sequence(key % n) if -n <= key < n else super().__getitem__(key)
        if lz.renamed():
            return super().__getitem__(key)
        try:
            return lz.sequence(lz.names.index(key))
        except ValueError:
            return super().__getitem__(key)

    def unchanged_original(self) -> bytes | None:
        self._materialize()
        return super().unchanged_original()


def _bogus_starts(data: bytes, inside: list[int], ofs_data: int) -> dict[int, Record]:
    """Records overlap: the damaged records of the entries that point into the middle of
    another record (only in damaged files, so the record-by-record checks are affordable)."""
    shapes, span_errors = checks.check_record_spans(data, inside)
    bogus = {}
    shape_starts = sorted(shapes)
    reach = np.maximum.accumulate([shapes[a].end for a in shape_starts]).tolist() \
        if shape_starts else []
    for st, err in span_errors.items():
        # The first good record that covers st: the first whose running end passes st.
        k = bisect.bisect_right(reach, st)
        outer = ((shape_starts[k], shapes[shape_starts[k]].end)
                 if k < len(shape_starts) and shape_starts[k] < st else None)
        if outer is not None:  # also when the start itself is not a valid record
            err = MotnError(f"record offset 0x{st:x} points into the middle of the record at "
                            f"0x{outer[0]:x}..0x{outer[1]:x}", offset=st,
                            field="entry.ofs_record_rel")
        if err.field == "entry.ofs_record_rel":
            bogus[st] = err
    out = {}
    for st, err in bogus.items():
        fi, ri = struct.unpack_from("<2H", data, st)
        out[st] = Record(record_kind(ri), fi & FRAME_COUNT_MASK, rig_info=ri, raw=b"",
                         data_ofs=st - ofs_data, error=err)
    return out


def _orphans(data: bytes, pos: int, start: int, ofs_data: int, parser: str,
             keys: FileKeySet | None) -> list[Record]:
    """The unreferenced records in [pos, start): each that parses, then one damaged
    record for bytes that do not."""
    out = []
    while pos < start:
        o_rig = struct.unpack_from("<H", data, pos + 2)[0] if pos + 4 <= start else 0
        o_kind = record_kind(o_rig)
        o_end = record_extent(data, pos) if pos + 4 <= start else None
        if o_end is not None and pos < o_end <= start:
            out.append(_make_record(data, pos, o_end, o_kind, ofs_data, parser, keys=keys))
        else:
            o_end = start
            out.append(_damaged(data, pos, o_end, ofs_data, MotnError(
                "unreferenced bytes that do not parse as a record", offset=pos, field="record")))
        pos = o_end
    return out


def _referenced(data: bytes, start: int, nxt: int | None, e: int | None, frame_info: int,
                rig_info: int, ofs_data: int, parser: str,
                keys: FileKeySet | None) -> tuple[Record, int]:
    """The record an entry points at (outside the common case) and where it ends: its
    extent ``e`` from the header, else the next record (or the trailer)."""
    size = len(data)
    kind = record_kind(rig_info)
    limit = nxt if nxt is not None else size
    if e is not None and e > limit:
        # Blocks run into the next record: damaged, reported when touched (the decode
        # error first if there is one), and written back as the bytes up to the next record.
        rec = (_make_record(data, start, limit, kind, ofs_data, parser, frame_info, rig_info,
                            keys=keys)
               if kind == "keyframed"
               else _damaged(data, start, limit, ofs_data, MotnError(
                   "the record runs past the next record", offset=start, field="record")))
        return rec, limit
    if e is None:
        if nxt is None:
            limit = size - TRAILER_LEN if size - TRAILER_LEN >= start + 4 else size
        if kind == "keyframed":
            return _damaged(data, start, limit, ofs_data, _header_error(data, start)), limit
        return _make_record(data, start, limit, kind, ofs_data, parser, frame_info, rig_info,
                            keys=keys), limit
    return _make_record(data, start, e, kind, ofs_data, parser, frame_info, rig_info,
                        keys=keys), e


def _remember_originals(data: bytes, ofs_data: int, records) -> None:
    """Give each record the span of the file it came from (Record.original), so the
    writer can write an unedited record back byte for byte."""
    for rec in records:  # a record already remembered keeps its origin
        start = ofs_data + rec.data_ofs
        span = rec.span
        rec.remember_origin(data, start, span[1] if span is not None else start + len(rec.raw or b""))


def _header_error(data: bytes, ofs: int) -> MotnError:
    """The error a keyframed record with an inconsistent header raises."""
    try:
        decode.decode_keyframed(data, ofs)
    except MotnError as exc:
        return exc
    return MotnError("inconsistent keyframed record header", offset=ofs, field="keyframed_body")


def _damaged(data: bytes, start: int, end: int, ofs_data: int, error: MotnError) -> Record:
    fc, rig_info = struct.unpack_from("<2H", data, start) if start + 4 <= end else (0, 0)
    return Record(record_kind(rig_info), fc & FRAME_COUNT_MASK, rig_info=rig_info,
                  raw=data[start:end], data_ofs=start - ofs_data, error=error)


def _make_record(data: bytes, start: int, end: int, kind: RecordKind, ofs_data: int, parser: str,
                 frame_info: int | None = None, rig_info: int | None = None, *,
                 keys: FileKeySet | None = None) -> Record:
    if frame_info is None or rig_info is None:
        frame_info, rig_info = struct.unpack_from("<2H", data, start)
    if kind != "keyframed":
        return Record(kind, frame_info & FRAME_COUNT_MASK, rig_info=rig_info,
                      raw=data[start:end], data_ofs=start - ofs_data)
    return Record(kind, frame_info & FRAME_COUNT_MASK, rig_info=rig_info,
                  wide_key_counts=bool(frame_info & WIDE_COUNTS_BIT), data_ofs=start - ofs_data,
                  source=FileSpan(data, start, end, parser, keys))


class FileKeySet:
    """The keyframed records of one loaded file, decoded together.

    The first few records asked for are decoded one by one (a user who looks at
    one sequence pays for one record); the next request decodes every record of
    the file not yet decoded in one vectorized pass (:mod:`motn_kaitai.filekeys`),
    and later requests only take their table from it (made when asked for).
    """

    #: Records decoded one by one before the rest are decoded together.
    ONE_BY_ONE = 4

    __slots__ = ("data", "starts", "singles", "found", "fresh")

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.starts: list[int] = []  # of the keyframed records (repeats allowed)
        self.singles = 0
        self.found: dict[int, tuple[filekeys.FileKeys, int]] | None = None
        self.fresh: dict[int, tuple[filekeys.FileKeys, int]] | None = None

    def _decode_every(self) -> dict[int, tuple[filekeys.FileKeys, int]]:
        """Every record of the file decoded in one pass (the work bounded per batch), by
        record start: its batch and index in it."""
        found: dict[int, tuple[filekeys.FileKeys, int]] = {}
        starts = sorted(set(self.starts))
        for chunk in filekeys.batches(self.data, starts):
            keys = filekeys.decode_file(self.data, chunk)
            found.update(zip(chunk, zip([keys] * len(chunk), range(len(chunk)))))
        return found

    def decode_rest(self) -> dict[int, tuple[filekeys.FileKeys, int]]:
        """Decode every record of the file in one pass; returns, by record start, its
        batch and index in it (the tables and tracks handed out view these arrays)."""
        if self.found is None:
            self.found = self._decode_every()
        return self.found

    def fresh_table(self, start: int) -> decode.KeyTable:
        """The record's keys decoded afresh from the file's bytes, in a second one-pass
        decode of the file made once (what the writer compares edits against: the arrays
        the tracks view may have been edited in place)."""
        if self.fresh is None:
            self.fresh = self._decode_every()
        return _table_at(self.fresh, start)

    def table(self, start: int) -> decode.KeyTable:
        if self.found is None and self.singles < self.ONE_BY_ONE:
            self.singles += 1
            return decode.decode_keyframed(self.data, start)
        return _table_at(self.decode_rest(), start)


def _table_at(found: dict[int, tuple[filekeys.FileKeys, int]], start: int) -> decode.KeyTable:
    """The KeyTable of the record at ``start`` in a one-pass decode; raises its MotnError."""
    keys, i = found[start]
    result = keys.table(i)
    if isinstance(result, MotnError):
        raise result
    return result


class FileSpan:
    """The :class:`~motn_kaitai.model.KeySource` of a loaded keyframed record: its span of
    the file's bytes, decoded on first use by the numpy fast path (with the file's other
    records, see :class:`FileKeySet`) or the generated parser.

    ``end`` is where the next record starts: a record whose blocks run past it is damaged.
    """

    __slots__ = ("data", "start", "end", "parser", "keys")

    def __init__(self, data: bytes, start: int, end: int, parser: str,
                 keys: FileKeySet | None = None) -> None:
        self.data, self.start, self.end, self.parser = data, start, end, parser
        self.keys = keys
        if keys is not None:
            keys.starts.append(start)

    @property
    def span(self) -> tuple[int, int]:
        return self.start, self.end

    @property
    def decoded(self) -> bool:
        """Whether the keys are decoded already (by the file's one-pass decode)."""
        return self.keys is not None and self.keys.found is not None

    def raw(self) -> bytes:
        return self.data[self.start:self.end]

    def pristine_key_table(self) -> decode.KeyTable:
        """The keys the record's bytes hold, decoded afresh (see :meth:`FileKeySet.fresh_table`)."""
        if self.keys is not None:
            return self.keys.fresh_table(self.start)
        return decode.decode_keyframed(self.data, self.start)

    def key_table(self) -> decode.KeyTable:
        if self.parser == "numpy":
            table = (self.keys.table(self.start) if self.keys is not None
                     else decode.decode_keyframed(self.data, self.start))
            _check_end(table.end, self.start, self.end)
            return table
        root = spec.parse(self.data)
        try:
            rec, rec_end = spec.parse_record(root, self.start)
            tracks = tracks_from_kaitai(rec, rec.rig_id)
        except Exception as exc:
            raise spec.wrap_kaitai_error(exc) from exc
        _check_end(rec_end, self.start, self.end)
        table = decode.table_from_tracks(tracks, rec.num_frames, rec_end)
        table.start = self.start
        return table


def _check_end(table_end: int, start: int, end: int) -> None:
    if table_end > end:
        raise MotnError(f"the record runs past the next record or the end of the file (its blocks "
                        f"end at 0x{table_end:x}, the next record starts at 0x{end:x})",
                        offset=start, field="keyframed_body.keys")


def decode_all(motn_file: MotnFile, *, with_values: bool = False) -> None:
    """Decode the keyframed records of a loaded file in one vectorized pass
    (:mod:`motn_kaitai.filekeys`); each record's table and Track objects are made when
    first asked for, and a damaged record raises its error when touched. With
    ``with_values``, every key's value and slopes are computed in the same pass."""
    lazy = getattr(motn_file, "_lazy", None)  # a loaded file whose objects are not made yet
    if isinstance(lazy, _Tables):
        sets = {id(lazy.keys): lazy.keys} if lazy.keys is not None else {}
    else:
        sets = {id(r.source.keys): r.source.keys for r in motn_file.records
                if isinstance(r.source, FileSpan) and r.source.keys is not None}
    for keys in sets.values():
        found = keys.decode_rest()
        if with_values:
            for batch in {id(k): k for k, _ in found.values()}.values():
                batch.values(), batch.slopes()


def tracks_from_kaitai(rec, rig: int) -> list[Track]:
    """Track objects from a generated-parser keyframed record (the slow reference path)."""
    out = []
    for channel_set in rec.body.block1.channel_sets[:-1]:
        for ch in channel_set.channels:
            keys = ch.keys
            flags = np.array([k.code for k in keys], dtype=np.uint8)
            words = np.array([w for k in keys for w in k.words], dtype=np.uint16)
            word_offsets = np.zeros(len(keys) + 1, dtype=np.int64)
            np.cumsum(flags, out=word_offsets[1:])
            out.append(Track(ch.bone_id, ch.channel.name, ch.axis.name,
                             np.array([k.frame for k in keys], dtype=np.int64), flags, words,
                             word_offsets, rig))
    return out
