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

import os
import struct
from pathlib import Path
from typing import BinaryIO, Union

import numpy as np

from . import checks, decode, spec
from .errors import MotnError
from .model import CHANNEL_BITS, MotnFile, Record, Sequence, Track

Source = Union[str, os.PathLike, bytes, bytearray, memoryview, BinaryIO]

#: Length of the build stamp that ends the retail file, used only when the
#: last record's extent is unknown.
TRAILER_LEN = 32
PARSERS = ("numpy", "kaitai")
_SLOTS = [("pos", "x"), ("pos", "y"), ("pos", "z"), ("rot", "x"), ("rot", "y"), ("rot", "z")]
assert [CHANNEL_BITS[s] for s in _SLOTS] == sorted(CHANNEL_BITS.values(), reverse=True)


def read_source(src: Source) -> bytes:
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


def load(src: Source, *, parser: str = "numpy") -> MotnFile:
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
        rel_ofs, extra_ofs, names, name_ends = _tables_kaitai(root, len(data))
    else:
        rel_ofs, extra_ofs, names, name_ends = _tables_numpy(data, layout, entry_errors)

    extra_blocks, extra_by_ofs = _extra_blocks(data, header, extra_ofs, entry_errors)
    ofs_data = header.ofs_data
    abs_ofs = [ofs_data + r for r in rel_ofs]
    records, by_ofs, trailer = _walk_records(data, ofs_data, set(abs_ofs), parser)
    get_extra = extra_by_ofs.get
    sequences = list(map(Sequence, names, map(by_ofs.__getitem__, abs_ofs),
                         [get_extra(eo, b"") for eo in extra_ofs], range(len(names))))
    for i, err in entry_errors.items():
        sequences[i].error = err
    last_name_end = max(name_ends, default=header.ofs_name_table + 4 * len(names))
    name_padding = data[last_name_end:header.ofs_data] if last_name_end <= header.ofs_data else None
    return MotnFile(sequences, records, extra_blocks, trailer,
                    attributes_high=header.attributes_high,
                    header_padding=bytes(header.reserved), name_padding=name_padding)


# --- tables ------------------------------------------------------------------------------------

def _tables_numpy(data: bytes, layout: checks.Layout, entry_errors: dict[int, MotnError]
                  ) -> tuple[list[int], list[int], list[str], list[int]]:
    """The tables; a damaged name (pointer outside the name area or into another name,
    no NUL, not ASCII) damages only its entry, which gets the name ``#<index>``."""
    n = layout.num_entries
    pairs = np.frombuffer(data, "<u4", 2 * n, layout.ofs_table).reshape(n, 2)
    ptrs = np.frombuffer(data, "<u4", n, layout.ofs_names).astype(np.int64)
    fast = _names_fast(data, ptrs, layout.strings_start, layout.ofs_data)
    if fast is not None:
        names, ends = fast
    else:
        names, ends = _names_checked(data, layout, entry_errors)
    return pairs[:, 0].tolist(), pairs[:, 1].tolist(), names, ends


def _names_fast(data: bytes, ptrs: np.ndarray, lo: int, hi: int
                ) -> tuple[list[str], list[int]] | None:
    """All names at once, when every name passes :func:`checks.check_name` (pointer in
    [lo, hi) at the start of a string, NUL before ``hi``, ASCII); None otherwise, and
    the name-by-name path then finds the damaged ones."""
    if len(ptrs) == 0:
        return [], []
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
    stops = nuls[at].tolist()
    return [text[a:b] for a, b in zip(rel.tolist(), stops)], [b + lo + 1 for b in stops]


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
        ends.append(struct.unpack_from("<I", data, layout.ofs_names + 4 * i)[0] + len(name) + 1)
    return names, ends


def _tables_kaitai(root, size: int) -> tuple[list[int], list[int], list[str], list[int]]:
    try:
        entries = root.entries
        names = [e.name for e in entries]
        pointers = root.ofs_names
    except Exception as exc:  # noqa: BLE001 - every parser failure becomes MotnError
        raise spec.wrap_kaitai_error(exc, io_size=size) from exc
    ends = [p + len(nm) + 1 for p, nm in zip(pointers, names)]
    return ([e.ofs_record_rel for e in entries], [e.ofs_extra for e in entries], names, ends)


def _extra_blocks(data: bytes, header, extra_ofs: list[int], entry_errors: dict[int, MotnError]
                  ) -> tuple[list[bytes], dict[int, bytes]]:
    """Extra blocks tile [end of sequence table, name table): block i runs from its offset
    to the next distinct one. Bytes before the first referenced offset form a leading,
    unreferenced block, so the region is always covered. An offset outside the region
    damages only the entries that hold it."""
    lo = header.ofs_sequence_table + 8 * header.num_entries
    hi = header.ofs_name_table
    for i, o in enumerate(extra_ofs):
        if not lo <= o <= hi:
            entry_errors.setdefault(i, MotnError(
                f"extra-data offset 0x{o:x} is outside the extra region [0x{lo:x}, 0x{hi:x}]",
                offset=header.ofs_sequence_table + 8 * i + 4, field="entry.ofs_extra", sequence=i))
    distinct = sorted({o for o in extra_ofs if lo <= o <= hi})
    bounds = distinct + [hi]
    by_ofs = {o: data[o:e] for o, e in zip(bounds, bounds[1:])}
    blocks = [by_ofs[o] for o in distinct]
    if distinct and distinct[0] > lo or not distinct and hi > lo:
        blocks.insert(0, data[lo:distinct[0] if distinct else hi])
    return blocks, by_ofs


# --- records -----------------------------------------------------------------------------------


def _extent(data: bytes, ofs: int, kind: str) -> int | None:
    """End of the record at ``ofs`` from its header alone, or None when unknown."""
    if kind == "keyframed":
        return decode.keyframed_extent(data, ofs)
    if kind == "sampled" and ofs + 6 <= len(data):
        frame_info, _, stride = struct.unpack_from("<3H", data, ofs)
        end = ofs + 0x0E + (frame_info & 0x7FFF) * stride
        return end if end <= len(data) else None
    return None  # prop records: the extent needs the node arrays (see the coverage issue)


_CODE_SUM32 = decode.CODE_SUM.astype(np.int32)


def _headers(data: bytes, starts: list[int]) -> tuple[list[int], list[int], list[int | None]]:
    """For records at ``starts`` (each with 4 header bytes in the file): frame word, rig word
    and extent (as :func:`_extent`), vectorized over all records."""
    n = len(data)
    u8 = np.frombuffer(data, np.uint8)
    S = np.asarray(starts, dtype=np.int64)
    full = S + 12 <= n
    hb = u8[np.minimum(S[:, None] + np.arange(12), n - 1)].astype(np.int64)
    h = hb[:, 0::2] | (hb[:, 1::2] << 8)
    fi, ri, b2, b3, b4, b5 = h.T
    keyframed = (ri & 0x8000) == 0
    ok = full & keyframed & (14 <= b2) & (b2 <= b3) & (b3 <= b4) & (b4 <= b5) & (S + b5 <= n)
    len4 = np.where(ok, b5 - b4, 0)
    sums = np.zeros(len(S), dtype=np.int64)  # block-4 code sum = block-5 words
    has = len4 > 0
    if has.any():
        codes = _CODE_SUM32[u8[decode._ranges((S + b4)[has], len4[has])]]
        seg_start = np.cumsum(len4[has]) - len4[has]
        sums[has] = np.add.reduceat(codes, seg_start)
    kf_end = S + b5 + 2 * sums
    sampled = (ri & 0x8000 != 0) & (ri != 0xFFFF) & full
    sp_end = S + 0x0E + (fi & 0x7FFF) * b2  # b2 is the frame stride in a sampled record
    ends = np.where(ok, kf_end, np.where(sampled & (sp_end <= n), sp_end, -1)).tolist()
    return fi.tolist(), ri.tolist(), [None if e < 0 else e for e in ends]


def _walk_records(data: bytes, ofs_data: int, starts: set[int],
                  parser: str) -> tuple[list[Record], dict[int, Record], bytes]:
    """Records in data-section order, orphans included, and the trailer.

    Gaps between a record's end and the next referenced record are parsed as
    orphan records; bytes that do not parse become one damaged orphan.
    """
    size = len(data)
    inside = sorted(s for s in starts if s + 4 <= size)
    by_ofs: dict[int, Record] = {}
    for s in starts - set(inside):
        by_ofs[s] = Record("keyframed", 0, raw=b"", data_ofs=s - ofs_data, error=MotnError(
            "record offset is past the end of the file", offset=s, field="entry.record"))
    records: list[Record] = []
    pos = ofs_data
    end = ofs_data
    parser = _Decoder(data, parser)  # one decoder for all records of this file
    frame_words, rig_words, extents = _headers(data, inside) if inside else ([], [], [])
    if any(e is not None and e > nxt for e, nxt in zip(extents, inside[1:])):
        # Records overlap: find which entries point into the middle of another record
        # (only in damaged files, so the slower record-by-record checks are affordable).
        shapes, span_errors = checks.check_record_spans(data, inside)
        bogus = {}
        for st, err in span_errors.items():
            outer = next(((a, sh.end) for a, sh in shapes.items() if a < st < sh.end), None)
            if outer is not None:  # also when the start itself is not a valid record
                err = MotnError(f"record offset 0x{st:x} points into the middle of the record at "
                                f"0x{outer[0]:x}..0x{outer[1]:x}", offset=st,
                                field="entry.ofs_record_rel")
            if err.field == "entry.ofs_record_rel":
                bogus[st] = err
        for st, err in bogus.items():
            fi, ri = struct.unpack_from("<2H", data, st)
            by_ofs[st] = Record(checks.record_kind(ri), fi & 0x7FFF, rig_info=ri, raw=b"",
                                data_ofs=st - ofs_data, error=err)
        if bogus:
            inside = [st for st in inside if st not in bogus]
            frame_words, rig_words, extents = _headers(data, inside) if inside else ([], [], [])
    n_inside = len(inside)
    for i, start in enumerate(inside):
        nxt = inside[i + 1] if i + 1 < n_inside else None
        frame_info, rig_info, e = frame_words[i], rig_words[i], extents[i]
        if pos == start and not rig_info & 0x8000 and e is not None and e <= (nxt or size):
            # The common case, inline: a keyframed record right where the last one ended.
            rec = Record("keyframed", frame_info & 0x7FFF, rig_info=rig_info,
                         wide_key_counts=frame_info > 0x7FFF, data_ofs=start - ofs_data,
                         decoder=parser)
            rec._span = (start, e)
            records.append(rec)
            by_ofs[start] = rec
            pos = end = e
            continue
        while pos < start:  # unreferenced bytes: orphan records
            o_rig = struct.unpack_from("<H", data, pos + 2)[0] if pos + 4 <= start else 0
            o_kind = checks.record_kind(o_rig)
            o_end = _extent(data, pos, o_kind) if pos + 4 <= start else None
            if o_end is not None and pos < o_end <= start:
                records.append(_make_record(data, pos, o_end, o_kind, ofs_data, parser))
            else:
                o_end = start
                records.append(_damaged(data, pos, o_end, ofs_data, MotnError(
                    "unreferenced bytes that do not parse as a record", offset=pos,
                    field="record")))
            pos = o_end
        kind = checks.record_kind(rig_info)
        limit = nxt if nxt is not None else size
        if e is not None and e > limit:
            # Blocks run into the next record: damaged, reported when touched (the decode
            # error first if there is one), and written back as the bytes up to the next record.
            rec = (_make_record(data, start, limit, kind, ofs_data, parser, frame_info, rig_info)
                   if kind == "keyframed"
                   else _damaged(data, start, limit, ofs_data, MotnError(
                       "the record runs past the next record", offset=start, field="record")))
            e = limit
        elif e is None:
            if nxt is None:
                limit = size - TRAILER_LEN if size - TRAILER_LEN >= start + 4 else size
            if kind == "keyframed":
                rec = _damaged(data, start, limit, ofs_data, _header_error(data, start))
            else:
                rec = _make_record(data, start, limit, kind, ofs_data, parser, frame_info, rig_info)
            e = limit
        else:
            rec = _make_record(data, start, e, kind, ofs_data, parser, frame_info, rig_info)
        records.append(rec)
        by_ofs[start] = rec
        pos = end = e
    return records, by_ofs, data[end:]


def _header_error(data: bytes, ofs: int) -> MotnError:
    """The error a keyframed record with an inconsistent header raises."""
    try:
        decode.decode_keyframed(data, ofs)
    except MotnError as exc:
        return exc
    return MotnError("inconsistent keyframed record header", offset=ofs, field="keyframed_body")


def _damaged(data: bytes, start: int, end: int, ofs_data: int, error: MotnError) -> Record:
    fc, rig_info = struct.unpack_from("<2H", data, start) if start + 4 <= end else (0, 0)
    return Record(checks.record_kind(rig_info), fc & 0x7FFF, rig_info=rig_info, raw=data[start:end],
                  data_ofs=start - ofs_data, error=error)


def _make_record(data: bytes, start: int, end: int, kind: str, ofs_data: int, parser: "_Decoder",
                 frame_info: int | None = None, rig_info: int | None = None) -> Record:
    if frame_info is None or rig_info is None:
        frame_info, rig_info = struct.unpack_from("<2H", data, start)
    if kind != "keyframed":
        return Record(kind, frame_info & 0x7FFF, rig_info=rig_info, raw=data[start:end],
                      data_ofs=start - ofs_data)
    decoder = parser
    rec = Record(kind, frame_info & 0x7FFF, rig_info=rig_info,
                 wide_key_counts=bool(frame_info & 0x8000), data_ofs=start - ofs_data,
                 decoder=decoder)
    rec._span = (start, end)
    return rec


class _Decoder:
    """Decodes a keyframed record's tracks on first access (see Record.tracks); one per file.

    Each record keeps its absolute span in the file as ``record._span`` (start,
    and the start of the next record). On failure the record keeps those bytes
    in ``raw``, so a damaged record is still written back as it was.
    """

    __slots__ = ("data", "parser")

    def __init__(self, data: bytes, parser: str) -> None:
        self.data, self.parser = data, parser

    @staticmethod
    def span(record: Record) -> tuple[int, int]:
        return record._span

    def __call__(self, record: Record) -> list[Track]:
        start, end = self.span(record)
        try:
            if record.key_table is not None:  # filled by decode_all
                tracks = tracks_from_table(record.key_table, record.rig)
            elif self.parser == "numpy":
                table = decode.decode_keyframed(self.data, start)
                _check_end(table.end, start, end)
                tracks = tracks_from_table(table, record.rig)
                record.key_table = table
            else:
                tracks = self._kaitai(record, start, end)
            _attach(record, record.key_table, tracks)
            return tracks
        except MotnError:
            record.raw = self.data[start:end]
            raise

    def _kaitai(self, record: Record, start: int, end: int) -> list[Track]:
        root = spec.parse(self.data)
        try:
            rec, rec_end = spec.parse_record(root, start)
            tracks = tracks_from_kaitai(rec, record.rig)
        except Exception as exc:  # noqa: BLE001 - every parser failure becomes MotnError
            raise spec.wrap_kaitai_error(exc) from exc
        _check_end(rec_end, start, end)
        record.key_table = decode.table_from_tracks(tracks, record.frame_count, rec_end)
        record.key_table.start = start
        return tracks


def _check_end(table_end: int, start: int, end: int) -> None:
    if table_end > end:
        raise MotnError(f"the record runs past the next record or the end of the file (its blocks "
                        f"end at 0x{table_end:x}, the next record starts at 0x{end:x})",
                        offset=start, field="keyframed_body.keys")


def decode_all(motn_file: MotnFile, *, with_values: bool = False,
               records: list[Record] | None = None) -> None:
    """Decode every not yet decoded keyframed record of a loaded file (or just ``records``
    of it) in one vectorized pass (:func:`motn_kaitai.decode.decode_many`). Track objects
    are still made on first access; damaged records get their error, raised when touched."""
    chosen = motn_file.records if records is None else list({id(r): r for r in records}.values())
    todo = [r for r in chosen
            if r.kind == "keyframed" and r.key_table is None and r.error is None
            and isinstance(r._decoder, _Decoder) and r._decoder.parser == "numpy"]
    by_data: dict[int, list[Record]] = {}
    for r in todo:
        by_data.setdefault(id(r._decoder), []).append(r)
    for group in by_data.values():
        dec = group[0]._decoder
        data = dec.data
        spans = [dec.span(r) for r in group]
        results = decode.decode_many(data, [a for a, _ in spans], with_values=with_values)
        for r, res, (start, end) in zip(group, results, spans):
            if isinstance(res, decode.KeyTable):
                try:
                    _check_end(res.end, start, end)
                    r.key_table = res
                    continue
                except MotnError as exc:
                    res = exc
            r.error = res
            r.raw = data[start:end]


def _attach(record: Record, table: decode.KeyTable, tracks: list[Track]) -> None:
    """Keep the table on the record, with what the tracks were made of (see
    evaluate.record_table, which re-gathers the table once tracks are edited)."""
    table.source = [(t, t.frames, t.flags, t.words) for t in tracks]
    record.key_table = table


def tracks_from_table(table: decode.KeyTable, rig: int) -> list[Track]:
    """Track objects over a record's :class:`~motn_kaitai.decode.KeyTable` (views, no copies)."""
    ko = table.key_offsets
    n_keys = np.diff(ko)
    # Per-track word offsets starting at 0: n_keys + 1 entries per track, back to back.
    firsts = ko[:-1]
    idx = np.arange(int(ko[-1]) + len(n_keys)) - np.repeat(firsts + np.arange(len(n_keys)), n_keys + 1) \
        + np.repeat(firsts, n_keys + 1)
    local = table.word_offsets[idx] - np.repeat(table.word_offsets[firsts], n_keys + 1)
    wo = table.word_offsets.tolist()
    kol = ko.tolist()
    frames, flags, words = table.frames, table.flags, table.words
    out = []
    for i, (bone, slot) in enumerate(zip(table.bone.tolist(), table.slot.tolist())):
        a, b = kol[i], kol[i + 1]
        channel, axis = _SLOTS[slot]
        out.append(Track(bone, channel, axis, frames[a:b], flags[a:b], words[wo[a]:wo[b]],
                         local[a + i:b + i + 1], rig))
    return out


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
