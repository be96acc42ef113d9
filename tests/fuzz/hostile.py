"""Hostile files built by code: each asks for far more time or memory than its size.

Every builder returns the bytes of a file (at most 2 MB) that once made some
command hang, blow memory or print far more than the file holds. The resource
tests (``test_resources.py``) and ``tools/fuzz --resources`` run every command
on each of them.
"""
from __future__ import annotations

import struct

from motn_struct import keyframed_record, motn_file, motn_file_blocks

MAX_ENTRIES = 4094


def overlapping_sampled_run(entries: int = MAX_ENTRIES) -> bytes:
    """Issue 15 point 3: entries at 8-byte steps inside a run of overlapping sampled
    records, each running ~1.1 MB into a sea of 0-frame sampled headers (so every
    coherence chain walks its full length before it breaks)."""
    chunk = struct.pack("<4H", 1000, 0x8000, 1120, 0x1234)
    sea = struct.pack("<H", 0x8000) * (560 * 1000)
    return motn_file([(f"S{i}", i) for i in range(entries)], [chunk] * entries + [sea])


def tailed_extra_blocks(entries: int = MAX_ENTRIES) -> bytes:
    """Issue 15 point 4: every entry has its own 16-byte extra block holding an opcode of
    unknown size (0x1d), so every block has a tail that ends at the next block."""
    rec = keyframed_record(3, [(0, 0x08)], [([1], [1, 1, 1], [[1], [2], [3]])])
    block = struct.pack("<3I", 0, 0, 0) + bytes([0x1D, 0, 0, 0])
    return motn_file_blocks([(f"E{i}", 0, i) for i in range(entries)], [rec], [block] * entries)


def _kf(frames: int, bones: int, keys_per_track: int = 0) -> bytes:
    inner = list(range(1, keys_per_track + 1))
    track = (inner, [3] * (keys_per_track + 2), [[0x3C00, 0x3C00, 0x3C00]] * (keys_per_track + 2))
    return keyframed_record(frames, [(b % 128, 0x1F8) for b in range(bones)], [track] * (6 * bones),
                            wide_counts=keys_per_track > 255)


def aliased_heavy_record(entries: int = MAX_ENTRIES) -> bytes:
    """Issue 15 point 1: every entry points at one heavy keyframed record (110 KB in the
    attack: `motn dump` reached 8 GB; CSV and --dashgl ran past 300 s)."""
    rec = _kf(32767, 6, 600)
    return motn_file([(f"A{i}", 0) for i in range(entries)], [rec])


def wide_prop_record(nodes: int = 100) -> bytes:
    """Issue 15 point 2: 100 prop nodes without arrays, frame count 0x7FFF: 3.3 KB that
    expand to about 10 million floats in `motn dump`."""
    head = struct.pack("<6H", 0x7FFF, 0xFFFF, 0x3C00, 0, nodes, 0)
    node = struct.pack("<H3H6H6H", 0, 0x3C00, 0x3C00, 0x3C00, 0, 0, 0, 0x4000, 0, 0,
                       0, 0x3800, 0, 0, 0, 0)
    return motn_file([("PROP", 0)], [head + node * nodes])


def many_long_tracks() -> bytes:
    """Issue 15 point 5: 254 tracks x 32,767 frames in under 4 KB (`sample` printed
    241.6 MB, `plot` took 12.5 s)."""
    rec = keyframed_record(32767, [(b, 0x1F8 if b < 42 else 0x30) for b in range(43)],
                           [([], [1, 1], [[0x3C00], [0x4000]])] * 254)
    return motn_file([("LONG", 0)], [rec])


def long_name(length: int = 1 << 20) -> bytes:
    """Issue 15 point 5: a 1 MiB sequence name (`plot` took 76.5 s and 705 MiB)."""
    rec = keyframed_record(30, [(0, 0x1C0)], [([15], [1, 1, 1], [[0x3C00], [0x4000], [0x3C00]])] * 3)
    return motn_file([("N" * length, 0)], [rec])


def distinct_heavy_records(count: int = 26) -> bytes:
    """Issue 15 point 5: distinct maximal keyframed records filling about 2 MB (`dump`
    took 17.2 s and 1.7 GB with 34 in 2.07 MB)."""
    recs = []
    for i in range(count):
        recs.append(_kf(32767 - i, 1, 1500))
    return motn_file([(f"D{i}", i) for i in range(count)], recs)


def non_finite_values() -> bytes:
    """Issue 15 point 10: NaN and infinity in a sampled record's root position and in keys."""
    sampled = struct.pack("<HHHIHH", 2, 0x8000, 32, 0x80000000, 21, 0) + (
        struct.pack("<3H", 0x7E00, 0x7C00, 0xFC00) + bytes(26)) * 2
    rec = keyframed_record(10, [(0, 0x1C0)], [([4], [1, 1, 1], [[0x3C00], [0x7E00], [0x7C00]])] * 3)
    return motn_file([("S", 0), ("K", 1)], [sampled, rec], extra=bytes(16))


def overlapping_long_block4(entries: int = MAX_ENTRIES) -> bytes:
    """Keyframed headers at 12-byte steps, each claiming a 64 KB block 4 that runs over
    the headers after it: reading every claimed block 4 is entries x 64 KB (the loader
    peaked at 375 MiB with 600 entries before it stopped reading at the next record)."""
    chunk = struct.pack("<6H", 0, 0x0001, 14, 14, 14, 0xFFFE)
    return motn_file([(f"K{i}", i) for i in range(entries)], [chunk] * entries + [bytes(1 << 16)])


#: The builders tools/fuzz --resources runs every command on.
WORST_CASES = ("overlapping_sampled_run", "tailed_extra_blocks", "aliased_heavy_record",
               "wide_prop_record", "many_long_tracks", "long_name", "distinct_heavy_records",
               "non_finite_values")
