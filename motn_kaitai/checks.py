"""Cheap consistency checks on raw MOTN bytes, run before any real work.

Each check reads a few fixed fields with :mod:`struct` (block 2 and block 4
with numpy) and raises :class:`MotnError` naming the absolute offset, the
``motn.ksy`` field and, where given, the sequence. They exist so that a count
or offset read from a hostile file is bounded by the bytes actually there
before the generated parser allocates, loops or scans on it:

- :func:`check_header`: region offsets inside the file and in order, the
  entry count fits the sequence and name-pointer tables;
- :func:`check_entry`: an entry's record and extra-data offsets land in
  their regions (records are 2-byte aligned);
- :func:`check_name`: a name pointer lands at the start of a string in the
  name area and the string has its NUL before the data section;
- :func:`check_record`: a record's header and block offsets are in order,
  every block is exactly as long as its counts say, and the record ends
  inside its limit;
- :func:`check_record_spans`: records that overlap: an entry pointing into
  the middle of another record, or a record overrunning the next one.

File-level problems (header) make the whole file unreadable; everything
else concerns one entry or record, so a loader keeps the error on that
sequence and carries on.
"""
from __future__ import annotations

import bisect
import struct
from dataclasses import dataclass
from collections.abc import Iterable

import numpy as np

from .errors import MotnError
from .layout import (BLOCK1_OFS, CHANNEL_MASK, CODE_SUM, ENTRY_COUNT_MASK, ENTRY_SIZE,
                     FRAME_COUNT_MASK, HEADER_SIZE, MIN_OFS_BLOCK2, NAME_POINTER_SIZE, PROP_NODE_SIZE,
                     RECORD_HEADER, RESERVED_CHANNEL_BITS, TRAILER_LEN, code_bytes, count_width,
                     frame_width, keyframed_end, prop_nodes_end, record_kind, sampled_end)

__all__ = ["Layout", "RecordShape", "check_header", "entry_offsets", "check_entry", "check_name",
           "record_kind", "check_record", "check_record_spans", "MAX_CHAIN"]

#: Chain steps followed from a record end when judging an overlap (orphans are few).
MAX_CHAIN = 32

_POPCOUNT = np.array([bin(i).count("1") for i in range(1 << 9)], dtype=np.int64)


@dataclass(frozen=True)
class Layout:
    """The file regions that :func:`check_header` validated (absolute offsets)."""

    size: int
    ofs_table: int
    ofs_names: int
    ofs_data: int
    num_entries: int
    attributes: int

    @property
    def table_end(self) -> int:
        """End of the sequence table; the extra-data blocks follow."""
        return self.ofs_table + ENTRY_SIZE * self.num_entries

    @property
    def strings_start(self) -> int:
        """End of the name pointer table; the NUL-terminated names follow."""
        return self.ofs_names + NAME_POINTER_SIZE * self.num_entries


@dataclass(frozen=True)
class RecordShape:
    """What :func:`check_record` learnt about a record without decoding it.

    ``end`` is the exact end for keyframed and sampled records; for props
    it is the end of the node records (their arrays follow), and ``exact``
    is False.
    """

    start: int
    kind: str
    num_frames: int
    num_tracks: int
    end: int
    exact: bool = True


def _error(reason: str, offset: int, field: str, sequence: str | int | None) -> MotnError:
    return MotnError(reason, offset=offset, field=field, sequence=sequence)


def check_header(data: bytes) -> Layout:
    """Validate the 32-byte header against the file's length; return the layout.

    Raises MotnError naming the header field for a file too short for the
    header, region offsets outside the file or out of order, a zero entry
    count, a wrong ``len_file``, or more entries than the sequence table
    and the name pointer table have room for.
    """
    size = len(data)
    if size < HEADER_SIZE:
        raise _error(f"file is {size} bytes, shorter than the {HEADER_SIZE}-byte header",
                     size, "file_header", None)
    ofs_table, ofs_names, ofs_data, attributes, len_file = struct.unpack_from("<5I", data, 0)
    previous = ("the header end", HEADER_SIZE)
    for i, (name, value) in enumerate((("ofs_sequence_table", ofs_table),
                                       ("ofs_name_table", ofs_names), ("ofs_data", ofs_data))):
        if value > size:
            raise _error(f"{name} 0x{value:x} is past the end of the {size}-byte file",
                         4 * i, f"file_header.{name}", None)
        if value < previous[1]:
            raise _error(f"{name} 0x{value:x} is before {previous[0]} 0x{previous[1]:x}",
                         4 * i, f"file_header.{name}", None)
        previous = (name, value)
    if attributes & ENTRY_COUNT_MASK == 0:
        raise _error("entry count field (low 12 bits of attributes) is 0, meaning -1 entries",
                     12, "file_header.attributes", None)
    if len_file != size:
        raise _error(f"len_file says {len_file} bytes but the file has {size}",
                     16, "file_header.len_file", None)
    layout = Layout(size, ofs_table, ofs_names, ofs_data, (attributes & ENTRY_COUNT_MASK) - 1,
                    attributes)
    if layout.table_end > ofs_names:
        raise _error(f"{layout.num_entries} entries need {ENTRY_SIZE * layout.num_entries} bytes "
                     f"of sequence table from 0x{ofs_table:x}, but the name table starts at "
                     f"0x{ofs_names:x}", 12, "file_header.attributes", None)
    if layout.strings_start > ofs_data:
        raise _error(f"{layout.num_entries} name pointers need "
                     f"{NAME_POINTER_SIZE * layout.num_entries} bytes "
                     f"from 0x{ofs_names:x}, but the data section starts at 0x{ofs_data:x}",
                     12, "file_header.attributes", None)
    return layout


def entry_offsets(data: bytes, layout: Layout, index: int) -> tuple[int, int]:
    """The (absolute record offset, absolute extra-data offset) of entry ``index``, unchecked."""
    rel, extra = struct.unpack_from("<2I", data, layout.ofs_table + ENTRY_SIZE * index)
    return layout.ofs_data + rel, extra


def check_entry(data: bytes, layout: Layout, index: int,
                sequence: str | int | None = None) -> tuple[int, int]:
    """Validate entry ``index``'s offsets; return (absolute record offset, extra offset).

    The record must start inside the data section, on an even offset, with
    room for a record header; the extra-data block must start inside the
    region between the sequence table and the name table.
    """
    seq = index if sequence is None else sequence
    at = layout.ofs_table + ENTRY_SIZE * index
    ofs_record, ofs_extra = entry_offsets(data, layout, index)
    if ofs_record + 4 > layout.size:  # the frame and rig words
        raise _error(f"record offset 0x{ofs_record - layout.ofs_data:x} (absolute 0x{ofs_record:x}) "
                     f"leaves no room for a record header in the {layout.size}-byte file",
                     at, "entry.ofs_record_rel", seq)
    if ofs_record % 2:
        raise _error(f"record offset 0x{ofs_record:x} is odd; records are 2-byte aligned",
                     at, "entry.ofs_record_rel", seq)
    if not layout.table_end <= ofs_extra < layout.ofs_names:
        raise _error(f"extra-data offset 0x{ofs_extra:x} is outside the extra-data region "
                     f"[0x{layout.table_end:x}, 0x{layout.ofs_names:x})",
                     at + 4, "entry.ofs_extra", seq)
    return ofs_record, ofs_extra


def check_name(data: bytes, layout: Layout, index: int) -> str:
    """Validate name pointer ``index`` and return the name.

    The pointer must land at the start of a string (right after the pointer
    table or after another name's NUL), the NUL must come before the data
    section, and the bytes must be ASCII.
    """
    at = layout.ofs_names + NAME_POINTER_SIZE * index
    (ptr,) = struct.unpack_from("<I", data, at)
    if not layout.strings_start <= ptr < layout.ofs_data:
        raise _error(f"name pointer 0x{ptr:x} is outside the name area "
                     f"[0x{layout.strings_start:x}, 0x{layout.ofs_data:x})",
                     at, "motn.ofs_names", index)
    if ptr != layout.strings_start and data[ptr - 1] != 0:
        raise _error(f"name pointer 0x{ptr:x} points into the middle of another name",
                     at, "motn.ofs_names", index)
    end = data.find(b"\0", ptr, layout.ofs_data)
    if end < 0:
        raise _error(f"name at 0x{ptr:x} has no NUL terminator before the data section "
                     f"at 0x{layout.ofs_data:x}", ptr, "entry.name", index)
    raw = data[ptr:end]
    if not raw.isascii():
        bad = next(i for i, b in enumerate(raw) if b > 0x7F)
        raise _error(f"name at 0x{ptr:x} has non-ASCII byte 0x{raw[bad]:02x}",
                     ptr + bad, "entry.name", index)
    return raw.decode("ascii")


def check_record(data: bytes, ofs_record: int, limit: int | None = None,
                 sequence: str | int | None = None) -> RecordShape:
    """Check the record at absolute ``ofs_record`` before it is parsed.

    ``limit`` is the offset the record must not pass (default: end of file).
    For a keyframed record every block must hold exactly what the counts
    before it say: block 1 ends in its 0 word at ``ofs_block2``, block 2
    has one count per track, block 3 the sum of the counts, block 4 the
    packed codes (no bit pair set after a track's last key), and block 5
    (the sum of the codes in words) ends inside the limit. Sampled and prop
    records must fit their frame and node arrays.
    """
    size = len(data)
    limit = size if limit is None else min(limit, size)
    r = ofs_record
    if r + 4 > limit:
        raise _error(f"record at 0x{r:x} has no room for its 4-byte header before 0x{limit:x}",
                     r, "record.frame_info", sequence)
    frame_info, rig_info = struct.unpack_from("<2H", data, r)
    kind = record_kind(rig_info)
    num_frames = frame_info & FRAME_COUNT_MASK
    if r + RECORD_HEADER[kind] > limit:
        raise _error(f"{kind} record at 0x{r:x} needs a {RECORD_HEADER[kind]}-byte header "
                     f"before 0x{limit:x}", r, "record.body", sequence)
    if kind == "sampled":
        (len_frame,) = struct.unpack_from("<H", data, r + 4)
        end = sampled_end(r, num_frames, len_frame)
        if end > limit:
            raise _error(f"{num_frames} frames of {len_frame} bytes end at 0x{end:x}, past 0x{limit:x}",
                         r + 4, "sampled_body.frames", sequence)
        return RecordShape(r, kind, num_frames, 0, end)
    if kind == "prop":
        (num_nodes,) = struct.unpack_from("<H", data, r + 8)
        end = prop_nodes_end(r, num_nodes)
        if end > limit:
            raise _error(f"{num_nodes} node records of {PROP_NODE_SIZE} bytes end at 0x{end:x}, "
                         f"past 0x{limit:x}",
                         r + 8, "prop_body.num_nodes", sequence)
        return RecordShape(r, kind, num_frames, 0, end, exact=False)
    return _check_keyframed(data, r, frame_info, limit, sequence)


def _check_keyframed(data: bytes, r: int, frame_info: int, limit: int,
                     sequence: str | int | None) -> RecordShape:
    b2, b3, b4, b5 = struct.unpack_from("<4H", data, r + 4)
    num_frames = frame_info & FRAME_COUNT_MASK
    field = "keyframed_body."
    previous = ("the block-1 start", MIN_OFS_BLOCK2)
    for i, (name, value) in enumerate((("ofs_block2", b2), ("ofs_block3", b3),
                                       ("ofs_block4", b4), ("ofs_block5", b5))):
        if value < previous[1]:
            raise _error(f"{name} 0x{value:x} is before {previous[0]} 0x{previous[1]:x}",
                         r + 4 + 2 * i, field + name, sequence)
        previous = (name, value)
    if r + b5 > limit:
        raise _error(f"ofs_block5 0x{b5:x} puts block 5 at 0x{r + b5:x}, past 0x{limit:x}",
                     r + 10, field + "ofs_block5", sequence)
    # Block 1: one word per bone, the 0 terminator exactly at ofs_block2.
    len1 = b2 - BLOCK1_OFS
    words = np.frombuffer(data, dtype="<u2", count=len1 // 2, offset=r + BLOCK1_OFS)
    zeros = np.flatnonzero(words == 0)
    if len(zeros) == 0:
        raise _error(f"block 1 has no 0 terminator before ofs_block2 (record+0x{b2:x})",
                     r + BLOCK1_OFS, "channel_list.channel_sets", sequence)
    if zeros[0] != len(words) - 1 or len1 % 2:
        raise _error("block 1's 0 terminator is not its last word before ofs_block2",
                     r + BLOCK1_OFS + 2 * int(zeros[0]), "channel_list.check_block1_end", sequence)
    bones = words[:-1]
    reserved = np.flatnonzero(bones & RESERVED_CHANNEL_BITS)
    if len(reserved):
        raise _error("block-1 word has reserved bits 0-2 set",
                     r + BLOCK1_OFS + 2 * int(reserved[0]), "channel_set.check_reserved_bits",
                     sequence)
    num_tracks = int(_POPCOUNT[(bones & CHANNEL_MASK).astype(np.int64)].sum())
    # Block 2: one count per track (u2 when bit 15 of the frame word is set).
    width = count_width(frame_info)
    end2 = b2 + width * num_tracks
    if frame_width(num_frames) == 2 and end2 % 2:
        end2 += 1
    if end2 != b3:
        raise _error(f"{num_tracks} tracks need block 2 to end at record+0x{end2:x}, "
                     f"but ofs_block3 is 0x{b3:x}", r + 6, field + "check_block2_end", sequence)
    counts = np.frombuffer(data, dtype="<u2" if width == 2 else "u1", count=num_tracks,
                           offset=r + b2).astype(np.int64)
    # Block 3: the intermediate frame numbers.
    end3 = b3 + frame_width(num_frames) * int(counts.sum())
    if end3 != b4:
        raise _error(f"{int(counts.sum())} intermediate keys need block 3 to end at "
                     f"record+0x{end3:x}, but ofs_block4 is 0x{b4:x}",
                     r + 8, field + "check_block3_end", sequence)
    # Block 4: ceil(num_keys / 4) bytes per track, then alignment.
    len4 = int(code_bytes(counts + 2).sum())
    end4 = b4 + len4 + ((b4 + len4) % 2)
    if end4 != b5:
        raise _error(f"the key codes of {num_tracks} tracks need block 4 to end at "
                     f"record+0x{end4:x}, but ofs_block5 is 0x{b5:x}",
                     r + 10, field + "check_block4_end", sequence)
    codes = np.frombuffer(data, dtype="u1", count=len4, offset=r + b4)
    if num_tracks:
        # Bit pairs after each track's last key must be 0, or the word count is garbage.
        num_keys = counts + 2
        last_byte = np.cumsum(code_bytes(num_keys)) - 1
        unused = (1 << (2 * ((4 - num_keys % 4) % 4))) - 1
        bad = np.flatnonzero(codes[last_byte].astype(np.int64) & unused)
        if len(bad):
            raise _error(f"track {int(bad[0])} sets a key-code bit pair after its last key",
                         r + b4 + int(last_byte[bad[0]]), "track_codes.check_unused_bits", sequence)
    end = keyframed_end(r, b5, int(CODE_SUM[codes].sum()))
    if end > limit:
        raise _error(f"block 5 needs words up to 0x{end:x}, past 0x{limit:x}",
                     r + b5, field + "keys", sequence)
    return RecordShape(r, "keyframed", num_frames, num_tracks, end)


class _Chains:
    """Whether the chain of records from a start is coherent (see :func:`check_record_spans`)."""

    def __init__(self, data: bytes, shapes: dict[int, RecordShape], known: set[int],
                 limit: int) -> None:
        self.data, self.shapes, self.known, self.limit = data, shapes, known, limit
        self.data_ends = {len(data), len(data) - TRAILER_LEN}
        self.memo: dict[int, bool | None] = {}

    def coherent(self, s: int) -> bool | None:
        """True if the chain of records from ``s`` reaches a known start (or ends the
        data), False if it breaks, None if a prop record's unknown extent hides it.
        Depends only on the bytes and the known starts, so it is computed once per start
        (a hostile file may pack thousands of starts into one overlapping run)."""
        if s not in self.memo:
            self.memo[s] = self._follow(self.shapes[s])
        return self.memo[s]

    def _follow(self, shape: RecordShape) -> bool | None:
        if not shape.exact:
            return None
        for _ in range(MAX_CHAIN):
            if not shape.exact:
                return True  # the chain reached a sound prop header; its extent is unknown
            p = shape.end
            if p in self.known or p in self.data_ends:
                return True
            try:
                shape = check_record(self.data, p, self.limit)
            except MotnError:
                return False
        return False


def check_record_spans(data: bytes, starts: Iterable[int],
                       limit: int | None = None) -> tuple[dict[int, RecordShape], dict[int, MotnError]]:
    """Check every record start in ``starts`` and how the records tile.

    Returns (shapes of the good records, errors by record start). A start
    that lies inside another record is an error for the entry pointing
    into the middle, unless that record is the coherent one and the outer
    record is the one overrunning it. Coherent means its end leads, record
    by record (through unreferenced ones), to another known start or to the end
    of the last one, as in an intact file. A prop record's extent is not known
    from its header, so it blames no one and no one blames it.
    """
    size = len(data)
    limit = size if limit is None else limit
    known = sorted(set(starts))
    shapes: dict[int, RecordShape] = {}
    errors: dict[int, MotnError] = {}
    for s in known:
        try:
            shapes[s] = check_record(data, s, limit)
        except MotnError as exc:
            errors[s] = exc
    if not shapes:
        return shapes, errors
    chains = _Chains(data, shapes, set(known), limit)
    # Where an intact file's last record may end: the file end, or a 32-byte build stamp
    # (the retail file and the writer's files end in one), or the last start's record end.
    if known[-1] in shapes:
        chains.data_ends.add(shapes[known[-1]].end)
    coherent = chains.coherent

    # Per start, as arrays (index = position in ``known``): failed its own check, or was
    # blamed since; is a keyframed record; its chain is coherent. The pair loop below works
    # on slices, so a run of thousands of mutually overlapping records stays fast.
    failed = np.array([s in errors for s in known], dtype=bool)
    wrapped = np.zeros(len(known), dtype=bool)
    keyframed = np.array([s in shapes and shapes[s].kind == "keyframed" for s in known], dtype=bool)
    coh = np.array([s in shapes and coherent(s) is True for s in known], dtype=bool)
    for i, a in enumerate(known):
        shape = shapes.get(a)
        if shape is None:
            continue
        j = bisect.bisect_left(known, shape.end, i + 1)
        if j == i + 1:
            continue
        outer = coherent(a)
        # A keyframed record that passes every block check is strong evidence on its
        # own (four offsets agree with the counts); sampled and prop headers are not.
        strong = shape.kind == "keyframed"
        bad, sound = failed[i + 1:j], coh[i + 1:j]
        # The first sound inner record that no one blamed: the outer record runs over it.
        over = np.flatnonzero(~bad & sound) if not outer else np.zeros(0, dtype=np.int64)
        stop = int(over[0]) if len(over) else j - i - 1
        if outer or strong:
            # Garbage inside a sound record: the pointer is wrong (said once per start).
            for k in (i + 1 + np.flatnonzero(bad[:stop] & ~wrapped[i + 1:i + 1 + stop])).tolist():
                b = known[k]
                errors[b] = _error(f"record offset 0x{b:x} points into the middle of the "
                                   f"record at 0x{a:x}..0x{shape.end:x} ({errors[b].reason})",
                                   b, "entry.ofs_record_rel", None)
                wrapped[k] = True
            blame = ~bad[:stop] if outer else ~bad[:stop] & ~keyframed[i + 1:i + 1 + stop]
            for k in (i + 1 + np.flatnonzero(blame)).tolist():
                b = known[k]
                errors[b] = _error(f"record offset 0x{b:x} points into the middle of the record "
                                   f"at 0x{a:x}..0x{shape.end:x}", b, "entry.ofs_record_rel", None)
                del shapes[b]
                failed[k] = wrapped[k] = True
        if len(over):
            b = known[i + 1 + stop]
            errors[a] = _error(f"record at 0x{a:x} runs to 0x{shape.end:x}, over the record "
                               f"at 0x{b:x}", a, "record", None)
            del shapes[a]
            failed[i] = True
        # Neither provably sound (a prop's extent is unknown): leave both to the parser.
    return shapes, errors
