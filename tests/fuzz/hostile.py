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
