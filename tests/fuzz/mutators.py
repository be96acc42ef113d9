"""Structured mutations of valid MOTN files, shared by tests/fuzz and tools/fuzz.

A :class:`FileMap` names every structure of an intact file (header fields,
table entries, name pointers, names, record fields and blocks, extra data,
trailer) from :mod:`motn_kaitai.checks`. A mutator takes a :class:`Chooser`
(random.Random in tools/fuzz, hypothesis draws in the tests, so failures
shrink) and returns a :class:`Mutation`: the damaged bytes, a readable
description, and which record starts and entries the damage can reach.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass, field
from typing import Protocol
from collections.abc import Callable, Sequence

from motn_kaitai import checks

#: The build stamp that ends every base file.
TRAILER_LEN = 32

#: Values that tend to break parsers: sign and width boundaries.
INTERESTING = (0, 0x7F, 0x80, 0xFF, 0x7FFF, 0x8000, 0xFFFF, 0xFFFFFFFF)


class Chooser(Protocol):
    """The randomness a mutator needs (random.Random has both)."""

    def choice(self, seq: Sequence): ...

    def randint(self, a: int, b: int) -> int: ...


@dataclass(frozen=True)
class Field:
    """A named span of an intact file: ``width`` 1/2/4 for a number, 0 for a blob."""

    name: str
    start: int
    end: int
    width: int = 0
    record: int | None = None   # start of the record it belongs to
    entry: int | None = None    # table index of the entry it belongs to


@dataclass
class FileMap:
    """Every structure of an intact file, for aiming mutations."""

    data: bytes
    layout: checks.Layout
    fields: list[Field]
    record_starts: list[int]
    entry_records: list[int]          # absolute record start of each entry
    boundaries: list[int]             # structure starts and ends, for truncation

    @classmethod
    def of(cls, data: bytes) -> FileMap:
        layout = checks.check_header(data)
        fields: list[Field] = [Field(f"header.{n}", 4 * i, 4 * i + 4, 4) for i, n in enumerate(
            ("ofs_sequence_table", "ofs_name_table", "ofs_data", "attributes", "len_file"))]
        fields.append(Field("header.reserved", 20, 32))
        entry_records = []
        for i in range(layout.num_entries):
            at = layout.ofs_table + 8 * i
            entry_records.append(checks.entry_offsets(data, layout, i)[0])
            fields.append(Field("entry.ofs_record_rel", at, at + 4, 4, entry=i))
            fields.append(Field("entry.ofs_extra", at + 4, at + 8, 4, entry=i))
            ptr_at = layout.ofs_names + 4 * i
            fields.append(Field("name_pointer", ptr_at, ptr_at + 4, 4, entry=i))
            (ptr,) = struct.unpack_from("<I", data, ptr_at)
            end = data.index(b"\0", ptr) + 1
            fields.append(Field("name", ptr, end, entry=i))
        extras = sorted({checks.entry_offsets(data, layout, i)[1] for i in range(layout.num_entries)})
        for a, b in zip(extras, extras[1:] + [layout.ofs_names]):
            if layout.table_end <= a < b:
                fields.append(Field("extra_block", a, b))
        starts = sorted(set(entry_records))
        shapes, errors = checks.check_record_spans(data, starts)
        if errors:
            raise ValueError(f"base file is not intact: {next(iter(errors.values()))}")
        bounds = {0, 32, layout.table_end, layout.ofs_names, layout.strings_start,
                  layout.ofs_data, layout.size}
        for s in starts:
            fields.extend(_record_fields(data, shapes[s]))
            bounds.update((s, shapes[s].end))
        last = max(sh.end for sh in shapes.values())
        if last < layout.size:
            fields.append(Field("trailer", last, layout.size))
        bounds.update(f.start for f in fields)
        return cls(data, layout, fields, starts, entry_records, sorted(bounds))

    def entries_of(self, record_start: int) -> list[int]:
        """The table indices of the entries that use the record at ``record_start``."""
        return [i for i, r in enumerate(self.entry_records) if r == record_start]


def _record_fields(data: bytes, shape: checks.RecordShape) -> list[Field]:
    r = shape.start
    out = [Field("record.frame_info", r, r + 2, 2, record=r),
           Field("record.rig_info", r + 2, r + 4, 2, record=r)]
    if shape.kind == "keyframed":
        b = struct.unpack_from("<4H", data, r + 4)
        for i, name in enumerate(("ofs_block2", "ofs_block3", "ofs_block4", "ofs_block5")):
            out.append(Field(f"keyframed.{name}", r + 4 + 2 * i, r + 6 + 2 * i, 2, record=r))
        for w in range(r + 12, r + b[0], 2):
            out.append(Field("keyframed.block1_word", w, w + 2, 2, record=r))
        spans = [("block2", b[0], b[1], 1), ("block3", b[1], b[2], 1), ("block4", b[2], b[3], 1)]
        for name, lo, hi, _width in spans:
            if hi > lo:
                out.append(Field(f"keyframed.{name}", r + lo, r + hi, 0, record=r))
        if shape.end > r + b[3]:
            out.append(Field("keyframed.block5", r + b[3], shape.end, 0, record=r))
    elif shape.kind == "sampled":
        out.append(Field("sampled.len_frame", r + 4, r + 6, 2, record=r))
        out.append(Field("sampled.header", r + 6, r + 14, 0, record=r))
        if shape.end > r + 14:
            out.append(Field("sampled.frames", r + 14, shape.end, 0, record=r))
    else:
        out.append(Field("prop.header", r + 4, r + 8, 0, record=r))
        out.append(Field("prop.num_nodes", r + 8, r + 10, 2, record=r))
        if shape.end > r + 12:
            out.append(Field("prop.nodes", r + 12, shape.end, 0, record=r))
    return out


@dataclass
class Mutation:
    """Damaged bytes, what was done, and what the damage can reach."""

    data: bytes
    description: str
    records: set[int] = field(default_factory=set)   # record starts whose bytes changed
    entries: set[int] = field(default_factory=set)   # entries whose table/name bytes changed
    structural: bool = False   # header/region damage: the file may be rejected as a whole

    @property
    def local(self) -> bool:
        """Damage confined to records and entries: the file must still load."""
        return not self.structural


def _put(buf: bytearray, at: int, width: int, value: int) -> None:
    value &= (1 << (8 * width)) - 1
    buf[at:at + width] = value.to_bytes(width, "little")


def _touch(m: Mutation, fm: FileMap, f: Field) -> None:
    if f.record is not None:
        m.records.add(f.record)
    elif f.name == "extra_block":
        m.entries.update(i for i in range(fm.layout.num_entries)
                         if checks.entry_offsets(fm.data, fm.layout, i)[1] == f.start)
    elif f.entry is not None:
        m.entries.add(f.entry)
        if f.name == "name":  # its NUL also delimits the name that follows
            m.entries.update(g.entry for g in fm.fields if g.name == "name" and g.start == f.end)
    else:
        m.structural = True


def _field_at(fm: FileMap, chooser: Chooser, numeric: bool = False) -> Field:
    pool = [f for f in fm.fields if f.width] if numeric else fm.fields
    return chooser.choice(pool)


def bit_flip(fm: FileMap, chooser: Chooser) -> Mutation:
    """Flip one bit in one structure."""
    f = _field_at(fm, chooser)
    at = chooser.randint(f.start, f.end - 1)
    bit = chooser.randint(0, 7)
    buf = bytearray(fm.data)
    buf[at] ^= 1 << bit
    m = Mutation(bytes(buf), f"flip bit {bit} at 0x{at:x} ({f.name})")
    _touch(m, fm, f)
    return m


def interesting_value(fm: FileMap, chooser: Chooser) -> Mutation:
    """Write a boundary value (or the file length +-1) into a numeric field or any byte run."""
    values = INTERESTING + (fm.layout.size - 1, fm.layout.size, fm.layout.size + 1)
    value = chooser.choice(values)
    if chooser.randint(0, 3):
        f = _field_at(fm, chooser, numeric=True)
        at, width = f.start, f.width
    else:
        f = _field_at(fm, chooser)
        width = chooser.choice((1, 2, 4))
        at = chooser.randint(f.start, max(f.start, f.end - width))
        width = min(width, fm.layout.size - at)
    buf = bytearray(fm.data)
    _put(buf, at, width, value)
    m = Mutation(bytes(buf), f"write 0x{value:x} as u{8 * width} at 0x{at:x} ({f.name})")
    _touch(m, fm, f)
    if at + width > f.end:
        m.structural = True
    return m


def truncate(fm: FileMap, chooser: Chooser) -> Mutation:
    """Cut the file at a structure boundary (or one byte either side)."""
    cut = chooser.choice(fm.boundaries) + chooser.choice((-1, 0, 1))
    cut = max(0, min(cut, fm.layout.size - 1))
    return Mutation(fm.data[:cut], f"truncate to {cut} bytes", structural=True)


def truncate_fixed_length(fm: FileMap, chooser: Chooser) -> Mutation:
    """Cut at a boundary but patch len_file, so the header still matches the size."""
    m = truncate(fm, chooser)
    buf = bytearray(m.data)
    if len(buf) >= 20:
        _put(buf, 16, 4, len(buf))
    return Mutation(bytes(buf), m.description + " with len_file patched", structural=True)


def shuffle_offsets(fm: FileMap, chooser: Chooser) -> Mutation:
    """Permute entries' record offsets, name pointers, or one record's block offsets."""
    buf = bytearray(fm.data)
    kind = chooser.choice(("records", "names", "blocks"))
    n = fm.layout.num_entries
    if kind == "blocks":
        keyed = [s for s in fm.record_starts if struct.unpack_from("<H", buf, s + 2)[0] < 0x8000]
        if keyed:
            r = chooser.choice(keyed)
            vals = list(struct.unpack_from("<4H", buf, r + 4))
            i, j = chooser.randint(0, 3), chooser.randint(0, 3)
            vals[i], vals[j] = vals[j], vals[i]
            struct.pack_into("<4H", buf, r + 4, *vals)
            return Mutation(bytes(buf), f"swap block offsets {i + 2} and {j + 2} of record 0x{r:x}",
                            records={r})
        kind = "records"
    base = fm.layout.ofs_table if kind == "records" else fm.layout.ofs_names
    stride = 8 if kind == "records" else 4
    i, j = chooser.randint(0, n - 1), chooser.randint(0, n - 1)
    a, b = base + stride * i, base + stride * j
    buf[a:a + 4], buf[b:b + 4] = fm.data[b:b + 4], fm.data[a:a + 4]
    return Mutation(bytes(buf), f"swap {kind} offsets of entries {i} and {j}", entries={i, j})


def overlap_offsets(fm: FileMap, chooser: Chooser) -> Mutation:
    """Point an entry (record or name) into the middle of another structure, or make
    two block offsets of a record equal."""
    buf = bytearray(fm.data)
    n = fm.layout.num_entries
    i = chooser.randint(0, n - 1)
    kind = chooser.choice(("record", "name", "block"))
    if kind == "block":
        r = fm.entry_records[i]
        if struct.unpack_from("<H", buf, r + 2)[0] < 0x8000:
            k = chooser.randint(0, 2)
            (v,) = struct.unpack_from("<H", buf, r + 4 + 2 * k)
            struct.pack_into("<H", buf, r + 6 + 2 * k, v)
            return Mutation(bytes(buf), f"set ofs_block{k + 3} = ofs_block{k + 2} in record 0x{r:x}",
                            records={r})
        kind = "record"
    size = fm.layout.size
    if kind == "record" and chooser.randint(0, 7) == 0:
        # The trailer and the file's last bytes: where no record can start, yet an entry
        # may point (audit once never judged such an entry).
        target, delta = chooser.choice((size - TRAILER_LEN, size - 4, size - 2)), 0
    else:
        target = chooser.choice(fm.record_starts if kind == "record" else
                                [f.start for f in fm.fields if f.name == "name"])
        delta = chooser.choice((1, 2, 4, 6, 12, 14, 16))
    if kind == "record":
        struct.pack_into("<I", buf, fm.layout.ofs_table + 8 * i, target + delta - fm.layout.ofs_data)
    else:
        struct.pack_into("<I", buf, fm.layout.ofs_names + 4 * i, target + delta)
    return Mutation(bytes(buf), f"point entry {i}'s {kind} at 0x{target:x}+{delta}", entries={i})


def havoc(fm: FileMap, chooser: Chooser) -> Mutation:
    """Several of the other mutations stacked."""
    parts = []
    m = Mutation(fm.data, "")
    for _ in range(chooser.randint(2, 4)):
        step = chooser.choice((bit_flip, interesting_value, shuffle_offsets, overlap_offsets))
        sub = step(FileMap(m.data, fm.layout, fm.fields, fm.record_starts, fm.entry_records,
                           fm.boundaries), chooser)
        parts.append(sub.description)
        m = Mutation(sub.data, "", m.records | sub.records, m.entries | sub.entries,
                     m.structural or sub.structural)
    m.description = "; ".join(parts)
    return m


MUTATORS: dict[str, Callable[[FileMap, Chooser], Mutation]] = {
    "bit_flip": bit_flip,
    "interesting_value": interesting_value,
    "truncate": truncate,
    "truncate_fixed_length": truncate_fixed_length,
    "shuffle_offsets": shuffle_offsets,
    "overlap_offsets": overlap_offsets,
    "havoc": havoc,
}
