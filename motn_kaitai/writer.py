"""Turn a :class:`~motn_kaitai.model.MotnFile` back into MOTN bytes.

The writer lays the file out from the model alone, following the format's
rules (docs/FORMAT.md, docs/WRITING.md); it does not use the generated
parser, so a round trip through both checks two implementations against each
other.

    to_bytes(model) -> bytes
    write(model, "out.motn")          # atomic: temp file + os.replace
    rebuild("motion.bin", "copy.bin")  # load and write back; byte-identical

>>> from motn_kaitai import load, sample_path
>>> data = sample_path().read_bytes()
>>> to_bytes(load(data)) == data
True

Every check runs before any byte is written; a problem raises
:class:`~motn_kaitai.errors.MotnError` naming the sequence, track and key.
"""
from __future__ import annotations

import os
import struct
from dataclasses import dataclass
from typing import BinaryIO

import numpy as np

from .errors import MotnError
from .kinds import decode_kind, encode_kind
from .layout import (ATTRIBUTES_HIGH_SHIFT, BLOCK1_OFS, BONE_SHIFT, CHANNEL_BITS, ENTRY_SIZE,
                     FRAME_COUNT_MASK, HEADER_RESERVED_LEN, HEADER_SIZE,
                     MAX_BONE_ID, MAX_ENTRIES, MAX_FRAME_COUNT,
                     NAME_POINTER_SIZE, NOT_KEYFRAMED_BIT, SLOT_INDEX, SLOTS as SLOTS_IN_ORDER,
                     TRAILER_LEN, WIDE_COUNTS_BIT,
                     U2_MAX, U4_MAX, code_bytes, frame_width, wide_key_counts)
from .model import MotnFile, Record, Sequence, Track
from .output import write_atomic
from .validate import check_identity, check_keys, table_keeps_rules, track_label

__all__ = ["to_bytes", "write", "write_bytes", "rebuild", "encode_record", "encode_model", "difference",
           "record_order", "extra_order", "check_extra", "MAX_FRAME_COUNT", "MAX_BONE_ID", "MAX_ENTRIES"]

#: Channel slot (block-1 bit order: px py pz rx ry rz) of each (channel, axis).
SLOTS = SLOT_INDEX


def _err(reason: str, *, sequence: str | int | None, field: str | None = None) -> MotnError:
    return MotnError(reason, sequence=sequence, field=field)


def _track_label(i: int, track: Track) -> str:
    return track_label(i, track.bone_id, track.channel, track.axis)


def _block1(tracks: list[Track], sequence, strict: bool) -> list[int]:
    """Block-1 words (without the terminator): one per bone, its tracks' channel bits merged."""
    words: list[int] = []
    prev_bone, prev_slot = -1, -1
    for i, track in enumerate(tracks):
        key = (track.channel, track.axis)
        try:
            slot = check_identity(lambda: _track_label(i, track),  # noqa: B023 - called at once
                                  track.bone_id, track.channel, track.axis)
        except MotnError as exc:
            raise exc.with_context(sequence=sequence) from None
        bone = track.bone_id
        if bone == prev_bone:
            if slot <= prev_slot:
                label = _track_label(i, track)
                what = "repeats" if slot == prev_slot else "comes after a later channel of"
                raise _err(f"{label} {what} bone {bone}; a bone's tracks go px py pz rx ry rz, "
                           f"each once", sequence=sequence, field="channel_set.raw")
            words[-1] |= CHANNEL_BITS[key]
        else:
            if strict and bone < prev_bone:
                label = _track_label(i, track)
                raise _err(f"{label}: bone {bone} comes after bone {prev_bone}; bones must ascend "
                           f"and each bone's tracks must be together", sequence=sequence,
                           field="channel_set.bone_id")
            words.append(int(bone) << BONE_SHIFT | CHANNEL_BITS[key])
        prev_bone, prev_slot = bone, slot
    return words


def _pack_codes(n_keys: np.ndarray, codes: np.ndarray) -> bytes:
    """Block 4: per track, 2-bit codes four per byte, first key in the top bits, unused pairs 0."""
    n_bytes = code_bytes(n_keys)
    if not n_bytes.size:
        return b""
    byte_starts = np.concatenate(([0], np.cumsum(n_bytes)[:-1]))
    j = np.arange(len(codes)) - np.repeat(np.concatenate(([0], np.cumsum(n_keys)[:-1])), n_keys)
    index = np.repeat(byte_starts, n_keys) + j // 4
    packed = np.bincount(index, weights=codes << (6 - 2 * (j % 4)), minlength=int(n_bytes.sum()))
    return packed.astype(np.uint8).tobytes()


def _encode_keyframed(record: Record, sequence, strict: bool) -> bytes:
    frame_count = record.frame_count
    if record.rig_info & NOT_KEYFRAMED_BIT or not 0 <= record.rig_info <= U2_MAX:
        raise _err(f"rig_info 0x{record.rig_info:x} of a keyframed record must fit 15 bits "
                   f"(bit 15 marks the other kinds)", sequence=sequence, field="record.rig_info")
    keys = None if record.has_tracks else _table_parts(record, strict)
    if keys is None:
        keys = _track_parts(record, sequence, strict)
    block1, n_keys, frames, codes, words = keys
    inner_counts = n_keys - 2
    if inner_counts.size and inner_counts.max() > U2_MAX:
        i = int(np.argmax(inner_counts))
        raise _err(f"{_track_label(i, record.tracks[i])}: {int(inner_counts[i])} intermediate keys "
                   f"do not fit u16", sequence=sequence, field="keyframed_body.num_inner_keys")
    wide = wide_key_counts(record.wide_key_counts, inner_counts)
    u2_frames = frame_width(frame_count) == 2
    parts = [struct.pack(f"<{len(block1) + 1}H", *block1, 0)]
    ofs2 = BLOCK1_OFS + len(parts[0])
    parts.append(inner_counts.astype("<u2" if wide else "u1").tobytes())
    ofs = ofs2 + len(parts[-1])
    if u2_frames and ofs % 2:
        parts.append(b"\0")
        ofs += 1
    ofs3 = ofs
    inner = np.ones(len(frames), dtype=bool)
    if len(frames):
        ends = np.cumsum(n_keys)
        inner[ends - n_keys] = False
        inner[ends - 1] = False
    parts.append(frames[inner].astype("<u2" if u2_frames else "u1").tobytes())
    ofs4 = ofs3 + len(parts[-1])
    parts.append(_pack_codes(n_keys, codes))
    ofs = ofs4 + len(parts[-1])
    if ofs % 2:
        parts.append(b"\0")
        ofs += 1
    ofs5 = ofs
    if ofs5 > U2_MAX:
        raise _err(f"the record needs block 5 at offset 0x{ofs5:x}, beyond the u16 block offsets "
                   f"(max 0xffff); split its tracks over smaller records", sequence=sequence,
                   field="keyframed_body.ofs_block5")
    parts.append(words.astype("<u2").tobytes())
    head = struct.pack("<6H", frame_count | (WIDE_COUNTS_BIT if wide else 0), record.rig_info,
                       ofs2, ofs3, ofs4, ofs5)
    return head + b"".join(parts)


_Parts = tuple[list[int], np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _track_parts(record: Record, sequence, strict: bool) -> _Parts:
    """(block-1 words, keys per track, frames, codes, words) from the record's tracks, every
    rule checked track by track (errors name the track and key)."""
    tracks = record.tracks
    block1 = _block1(tracks, sequence, strict)
    try:
        keys = check_keys(tracks, record.frame_count, strict=strict, label=_track_label)
    except MotnError as exc:
        raise exc.with_context(sequence=sequence) from None
    return block1, keys.n_keys, keys.frames, keys.codes, keys.words


#: Block-1 channel bit of each slot (0..5).
_SLOT_BITS = np.array([CHANNEL_BITS[s] for s in SLOTS_IN_ORDER], dtype=np.int64)


def _table_parts(record: Record, strict: bool) -> _Parts | None:
    """:func:`_track_parts` for a record that has a key table and no Track objects (a
    loaded or packed record): checked and gathered with whole-array numpy. None when a rule
    is broken, so the track-by-track path names it."""
    table = record.key_table
    if not table_keeps_rules(table, record.frame_count, strict=strict):
        return None
    bone, slot = np.asarray(table.bone, np.int64), np.asarray(table.slot, np.int64)
    if len(bone):
        starts = np.flatnonzero(np.concatenate(([True], bone[1:] != bone[:-1])))
        block1 = ((bone[starts] << BONE_SHIFT)
                  | np.bitwise_or.reduceat(_SLOT_BITS[slot], starts)).tolist()
    else:
        block1 = []
    return (block1, np.diff(np.asarray(table.key_offsets, np.int64)),
            np.asarray(table.frames, np.int64), np.asarray(table.flags, np.int64),
            np.asarray(table.words, np.int64))


def encode_record(record: Record, *, sequence: str | int | None = None, strict: bool = True) -> bytes:
    """The bytes of one record.

    A record loaded from a file and not edited since (see
    :meth:`Record.unchanged_original`) is written as the bytes it was loaded
    from. Otherwise keyframed records are laid out from their tracks; sampled
    and prop records from their decoded view once it was touched
    (``record.sampled``, ``record.prop``, ``tracks``; see :mod:`motn_kaitai.kinds`),
    else from ``record.raw``; damaged records (``record.error`` set) from
    ``record.raw`` as they are (see :func:`encode_model`).
    """
    if not isinstance(record, Record):
        raise _err(f"expected a Record, got {type(record).__name__}", sequence=sequence)
    original = record.unchanged_original()
    if original is not None:
        return original  # loaded and not edited: its bytes, exactly (even what no rule can say)
    return encode_model(record, sequence=sequence, strict=strict)


def encode_model(record: Record, *, sequence: str | int | None = None, strict: bool = True) -> bytes:
    """The bytes of one record laid out from the model alone (tracks, or ``raw`` for
    the other kinds and damaged records), ignoring any bytes it was loaded from."""
    frame_count = record.frame_count
    if record.error is None and (not isinstance(frame_count, (int, np.integer))
                                 or not 1 <= frame_count <= MAX_FRAME_COUNT):
        raise _err(f"frame count {frame_count!r} is outside 1..{MAX_FRAME_COUNT}", sequence=sequence,
                   field="record.frame_info")
    if record.kind == "keyframed" and record.error is None:
        try:
            return _encode_keyframed(record, sequence, strict)
        except MotnError as exc:
            if record.error is None:  # a decoding failure marks the record damaged: fall back to raw
                raise exc.with_context(sequence=sequence) from None
    view = record._view
    if record.kind != "keyframed" and record.error is None and view is not None:
        # Decoded (and maybe changed through the API): written from the view, which
        # encodes an unchanged record to exactly its original bytes.
        if view.frame_count != frame_count:
            raise _err(f"the {record.kind} view has {view.frame_count} frames, the record says "
                       f"{frame_count}", sequence=sequence, field="record.frame_info")
        if view.trailing:
            raise _trailing_error(record, len(view.trailing), sequence)
        try:
            return encode_kind(view)
        except MotnError as exc:
            raise exc.with_context(sequence=sequence) from None
    if record.raw is None:
        what = "damaged" if record.error is not None else record.kind
        raise _err(f"a {what} record is written from its raw bytes, but raw is None",
                   sequence=sequence, field="record")
    raw = bytes(record.raw)
    if record.error is None:
        if len(raw) < 4:
            raise _err(f"raw bytes of a {record.kind} record are {len(raw)} bytes, shorter than "
                       f"its 4-byte header", sequence=sequence, field="record")
        fc_word, rig_word = struct.unpack_from("<2H", raw)
        if fc_word & FRAME_COUNT_MASK != frame_count or rig_word != record.rig_info:
            raise _err(f"raw bytes start with frame count {fc_word & FRAME_COUNT_MASK} and rig word "
                       f"0x{rig_word:04x}, but the record says {frame_count} and "
                       f"0x{record.rig_info:04x}", sequence=sequence, field="record.frame_info")
        if record.kind != "keyframed" and record._origin is None:  # built in memory: must load
            _check_raw_loads(record, raw, sequence)
    return raw


def _check_raw_loads(record: Record, raw: bytes, sequence: str | int | None) -> None:
    """A sampled or prop record's raw bytes (built in memory) decode as their kind, with
    nothing after the record's end."""
    try:
        view = decode_kind(raw, record.frame_count)
    except MotnError as exc:
        raise exc.with_context(sequence=sequence) from None
    if view is not None and view.trailing:
        raise _trailing_error(record, len(view.trailing), sequence)


def _trailing_error(record: Record, n: int, sequence: str | int | None) -> MotnError:
    """A sampled or prop record with bytes after its end: the loader reads a record's
    extent from its header, so they would come back as another (orphan) record."""
    return _err(f"the {record.kind} record has {n} bytes after its end; they would be read "
                "back as another record, not as part of this one", sequence=sequence,
                field="record")


def record_order(model: MotnFile) -> list[Record]:
    """model.records, then any referenced record missing from it (first use order)."""
    order = list(model.records)
    seen = {id(r) for r in order}
    if len(seen) != len(order):
        raise MotnError("MotnFile.records lists one Record twice")
    for seq in model.sequences:
        if id(seq.record) not in seen:
            seen.add(id(seq.record))
            order.append(seq.record)
    return order


def extra_order(model: MotnFile) -> tuple[list[bytes], list[int]]:
    """The extra blocks to write and each sequence's block index.

    A sequence's ``extra`` is matched to ``model.extra_blocks`` by identity
    (two equal blocks stay two blocks), else by value, else appended. A block no entry
    uses is not written: the format has no place for one (the loader would read it as
    the end of the block before it, changing that entry's data).
    """
    blocks = [bytes(b) for b in model.extra_blocks]
    by_id = {id(b): i for i, b in enumerate(model.extra_blocks)}
    by_value: dict[bytes, int] = {}
    for k, b in enumerate(blocks):
        by_value.setdefault(b, k)
    index = []
    for seq in model.sequences:
        extra = seq.extra
        i = by_id.get(id(extra))
        if i is None:
            if not isinstance(extra, (bytes, bytearray, memoryview)):
                raise _err(f"extra must be bytes, got {type(extra).__name__}", sequence=seq.name,
                           field="entry.ofs_extra")
            extra = bytes(extra)
            i = by_value.get(extra)
            if i is None:
                i = by_value[extra] = len(blocks)
                blocks.append(extra)
        index.append(i)
    used = sorted(set(index))
    if len(used) == len(blocks):
        return blocks, index
    renumber = {old: new for new, old in enumerate(used)}
    return [blocks[i] for i in used], [renumber[i] for i in index]


def _check_trailing_orphans(records: list[Record], sequences: list[Sequence]) -> None:
    """Refuse orphan records after the last record an entry uses: the loader reads the
    bytes after that record as the trailer, so they would come back as trailer bytes."""
    used = {id(s.record) for s in sequences}
    last = max((k for k, r in enumerate(records) if id(r) in used), default=-1)
    if last + 1 < len(records):
        k = last + 1
        where = "the file has no entries" if last < 0 else "it comes after the last record an entry uses"
        raise _err(f"orphan record #{k} cannot be written: {where}, so it would be read back as "
                   "trailer bytes; remove it from MotnFile.records or give it an entry",
                   sequence=f"orphan record #{k}", field="data_section.records")


def check_extra(i: int, block: bytes, names: list[str]) -> None:
    who = names[0] if names else f"extra block #{i}"
    if len(block) % 4 or len(block) < 16 or block[-4:] != b"\0\0\0\0":
        raise _err(f"extra block #{i} is {len(block)} bytes; a block is a 12-byte header and "
                   f"commands, a multiple of 4 bytes ending in u32 0", sequence=who,
                   field="entry.ofs_extra")


def _encode_name(seq: Sequence, i: int) -> bytes:
    """The NUL-terminated ASCII name; errors name the entry by table position ``i``."""
    name = seq.name
    if not isinstance(name, str):
        raise _err(f"name must be a str, got {type(name).__name__}", sequence=i, field="entry.name")
    try:
        raw = name.encode("ascii")
    except UnicodeEncodeError as exc:
        raise _err(f"name {name!r} has a non-ASCII character at {exc.start}", sequence=i,
                   field="entry.name") from None
    if b"\0" in raw:
        raise _err(f"name {name!r} has a NUL at {raw.index(0)}", sequence=i, field="entry.name")
    return raw + b"\0"


def to_bytes(model: MotnFile, *, strict: bool = True) -> bytes:
    """The MOTN bytes of ``model``.

    Layout: 32-byte header, sequence table, extra blocks (``extra_blocks``
    order), name pointers and names, ``name_padding`` (zeros up to a 4-byte
    boundary when None), the records (``records`` order, orphans included,
    then any referenced record missing from it), then ``trailer``.

    ``strict`` (the default) also enforces the conventions every retail
    record follows but the parser does not need: frames never decrease,
    bones ascend, key words are finite binary16, extra blocks are a multiple
    of 4 bytes ending in u32 0, the name padding is zeros up to a 4-byte
    boundary, the trailer is a 32-byte build stamp. :func:`rebuild` turns it off so any file the
    parser accepts is written back exactly.

    Raises MotnError (naming the sequence, track and key) for a model that
    cannot be written, before producing any output; TypeError for something
    that is not a MotnFile of Sequences and Records.
    """
    if not isinstance(model, MotnFile):
        raise TypeError(f"expected a MotnFile, got {type(model).__name__}")
    original = model.unchanged_original()
    if original is not None:
        return original  # loaded and not edited: the file it came from, exactly
    sequences, header_padding = _check_model(model)
    names = [_encode_name(s, i) for i, s in enumerate(sequences)]
    records = record_order(model)
    blobs = _encode_records(records, sequences, strict)
    _check_trailing_orphans(records, sequences)  # after the records' own errors
    blocks, extra_index = extra_order(model)
    if strict:
        users: dict[int, list[str]] = {}  # each block's entries, in one pass
        for s, j in zip(sequences, extra_index):
            users.setdefault(j, []).append(s.name)
        for i, block in enumerate(blocks):
            check_extra(i, block, users.get(i, []))
    tables = _Tables.lay_out(len(sequences), blocks, names, model.name_padding, strict)
    rec_ofs = {}
    pos = 0
    for rec, blob in zip(records, blobs):
        rec_ofs[id(rec)] = pos
        pos += len(blob)
    trailer = bytes(model.trailer)
    if strict and len(trailer) != TRAILER_LEN:
        raise MotnError(f"the trailer is {len(trailer)} bytes; a file ends with a {TRAILER_LEN}-byte "
                        f"build stamp (model.BUILD_STAMP by default)", field="data_section.trailer")
    size = tables.ofs_data + pos + len(trailer)
    if size > U4_MAX:
        raise MotnError(f"the file would be {size:,} bytes; its offsets are u32",
                        field="file_header.len_file")

    n = len(sequences)
    out = bytearray(struct.pack("<5I", HEADER_SIZE, tables.ofs_names, tables.ofs_data,
                                (n + 1) | model.attributes_high << ATTRIBUTES_HIGH_SHIFT, size))
    out += header_padding
    for seq, i in zip(sequences, extra_index):
        out += struct.pack("<2I", rec_ofs[id(seq.record)], tables.extra_ofs[i])
    for block in blocks:
        out += block
    out += struct.pack(f"<{n}I", *tables.pointers)
    for raw in names:
        out += raw
    out += tables.name_padding
    for blob in blobs:
        out += blob
    out += trailer
    assert len(out) == size
    return bytes(out)


def _check_model(model: MotnFile) -> tuple[list[Sequence], bytes]:
    """The model's sequences and header padding, after the checks of the file-level fields."""
    if not isinstance(model, MotnFile):
        raise MotnError(f"expected a MotnFile, got {type(model).__name__}")
    sequences = list(model.sequences)
    n = len(sequences)
    if n > MAX_ENTRIES:
        raise MotnError(f"{n} sequences; the header's 12-bit count holds at most {MAX_ENTRIES}",
                        field="file_header.attributes")
    for seq in sequences:
        if not isinstance(seq, Sequence) or not isinstance(seq.record, Record):
            raise TypeError(f"expected Sequence objects holding a Record, got {seq!r}")
    if not 0 <= model.attributes_high < 1 << (32 - ATTRIBUTES_HIGH_SHIFT):
        raise MotnError(f"attributes_high {model.attributes_high} does not fit 20 bits",
                        field="file_header.attributes")
    header_padding = bytes(model.header_padding)
    if len(header_padding) != HEADER_RESERVED_LEN:
        raise MotnError(f"header_padding must be 12 bytes, got {len(header_padding)}",
                        field="file_header.reserved")
    return sequences, header_padding


def _encode_records(records: list[Record], sequences: list[Sequence], strict: bool) -> list[bytes]:
    """Each record's bytes; errors name the first sequence using the record (or the orphan)."""
    users: dict[int, str] = {}
    for seq in sequences:
        users.setdefault(id(seq.record), seq.name)
    return [encode_record(rec, sequence=users.get(id(rec), f"orphan record #{k}"), strict=strict)
            for k, rec in enumerate(records)]


@dataclass(frozen=True)
class _Tables:
    """Where the extra blocks, the name table and the data section go."""

    extra_ofs: list[int]
    ofs_names: int
    pointers: list[int]
    name_padding: bytes
    ofs_data: int

    @classmethod
    def lay_out(cls, n: int, blocks: list[bytes], names: list[bytes], name_padding: bytes | None,
                strict: bool) -> _Tables:
        pos = HEADER_SIZE + ENTRY_SIZE * n
        extra_ofs = []
        for block in blocks:
            extra_ofs.append(pos)
            pos += len(block)
        ofs_names = pos
        pos = ofs_names + NAME_POINTER_SIZE * n
        pointers = []
        for raw in names:
            pointers.append(pos)
            pos += len(raw)
        padding = b"\0" * (-pos % 4) if name_padding is None else bytes(name_padding)
        ofs_data = pos + len(padding)
        if strict and (ofs_data % 4 or padding.strip(b"\0")):
            raise MotnError(f"name_padding of {len(padding)} bytes puts the data section at "
                            f"0x{ofs_data:x}; it must be zero bytes up to a 4-byte boundary (or None)",
                            field="name_strings.padding")
        return cls(extra_ofs, ofs_names, pointers, padding, ofs_data)


def write(model: MotnFile, path_or_file: str | os.PathLike | BinaryIO, *, strict: bool = True) -> None:
    """Write ``model`` to a path (atomically) or to a binary file object.

    All bytes are built and checked first (see :func:`to_bytes`); a path is
    then written through a temporary file in the same directory that
    replaces the target with ``os.replace``, so a failure leaves no partial
    file and an existing file intact.
    """
    write_bytes(to_bytes(model, strict=strict), path_or_file)


def rebuild(in_path: str | os.PathLike | bytes, out_path: str | os.PathLike | BinaryIO) -> bytes:
    """Load ``in_path`` (a path or the file's bytes) and write it back to ``out_path`` (atomically).

    Whatever the model does not interpret (extra blocks, sampled and prop
    records, damaged and orphan records, padding, the trailer) is carried
    as opaque bytes, and the writer runs with ``strict=False``, so the
    output of any file the loader accepts is byte-identical to the input.
    Returns the bytes written. Raises MotnError (and writes nothing) if the
    output would differ from the input.
    """
    from .loader import load, read_source
    original = read_source(in_path)
    data = to_bytes(load(original), strict=False)
    if data != original:  # the model carries its file's bytes, so this is a writer bug
        raise MotnError("rebuild would not be byte-identical: " + difference(original, data),
                        field="file")
    write_bytes(data, out_path)
    return data


def difference(original: bytes, rebuilt: bytes) -> str:
    """How ``rebuilt`` differs from ``original``, in one line ("" when identical): the
    lengths, the number of differing bytes and the first differing offset."""
    if original == rebuilt:
        return ""
    n = min(len(original), len(rebuilt))
    a = np.frombuffer(original, np.uint8, n)
    b = np.frombuffer(rebuilt, np.uint8, n)
    diff = np.flatnonzero(a != b)
    first = int(diff[0]) if len(diff) else n
    lengths = (f"{len(rebuilt):,} bytes instead of {len(original):,}, "
               if len(rebuilt) != len(original) else "")
    return (f"{lengths}{len(diff):,} of the first {n:,} bytes differ, the first at "
            f"offset 0x{first:x}")


def write_bytes(data: bytes, path_or_file: str | os.PathLike | BinaryIO) -> None:
    """Write finished bytes to a binary file object, or atomically to a path."""
    if hasattr(path_or_file, "write"):
        path_or_file.write(data)
        return
    write_atomic(path_or_file, data)
