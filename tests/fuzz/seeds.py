"""Intact files the fuzzers mutate: small ones built by code, and the real file by path.

The small files come from ``motn_kaitai.generate(seed)`` + ``to_bytes`` when
the writer provides them, and always from :mod:`motn_struct` (keyframed
records with u1 and u2 frames, aliases, a sampled and a prop record), so
every record kind and layout rule is covered even without the generator.
"""
from __future__ import annotations

import struct
from functools import cache

import motn_kaitai
from corpus import real_file_path

from motn_struct import keyframed_record, motn_file

#: Seeds passed to motn_kaitai.generate for the generated bases.
GENERATED_SEEDS = (1, 2, 3)


def sampled_record(frame_count: int, len_frame: int, rig: int = 0) -> bytes:
    """A sampled record: 14-byte header, then one ``len_frame``-byte frame per frame."""
    head = struct.pack("<HHHIHH", frame_count, 0x8000 | rig, len_frame, 0x80000000, 21, 0)
    return head + bytes((i * 7) & 0xFF for i in range(frame_count * len_frame))


def prop_record(frame_count: int, num_nodes: int) -> bytes:
    """A prop record: 12-byte header and ``num_nodes`` 32-byte node records (constants only)."""
    head = struct.pack("<6H", frame_count, 0xFFFF, 0x3C00, 0, num_nodes, 0)
    node = struct.pack("<H3H6H6H", 0, 0x3C00, 0x3C00, 0x3C00, 0, 0, 0, 0x4000, 0, 0,
                       0, 0x3800, 0, 0, 0, 0)
    return head + node * num_nodes


def struct_built() -> bytes:
    """Keyframed records (u1 and u2 frames, all key codes), a sampled and a prop record."""
    walk = keyframed_record(
        12, [(0, 0x1C0), (3, 0x38), (9, 0x1F8)],
        [([3, 5], [1, 2, 3, 0], [[0x3C00], [0x3800, 0x3C00], [0x3400, 0x3500, 0x3600], []])]
        + [([], [1, 1], [[0x3000 + i], [0x3100 + i]]) for i in range(5)]
        + [([4], [3, 2, 1], [[1, 2, 3], [4, 5], [6]])] * 3
        + [([7, 7], [1, 1, 1, 1], [[7], [8], [9], [10]])] * 3)
    long = keyframed_record(300, [(1, 0x38)],
                            [([100, 299], [1, 1, 1, 1], [[1], [2], [3], [4]]),
                             ([256], [1, 3, 1], [[5], [6, 7, 8], [9]]),
                             ([], [1, 1], [[8], [9]])])
    tiny = keyframed_record(2, [(0, 0x08)], [([], [1, 1], [[0x3C00], [0x4000]])])
    records = [walk, long, sampled_record(3, 32), prop_record(4, 2), tiny]
    entries = [("WALK_L", 0), ("WALK_R", 0), ("LONG", 1), ("SAMPLED", 2), ("PROP", 3),
               ("TINY", 4), ("TINY_ALIAS", 4)]
    return motn_file(entries, records, extra=struct.pack("<3I", 0x121, 0, 0) + b"\0" * 4)


@cache
def small_files() -> tuple[tuple[str, bytes], ...]:
    """(label, bytes) of the small intact bases."""
    out = [("struct_built", struct_built())]
    generate = getattr(motn_kaitai, "generate", None)
    to_bytes = getattr(motn_kaitai, "to_bytes", None)
    if generate is not None and to_bytes is not None:
        out += [(f"generate({s})", to_bytes(generate(s))) for s in GENERATED_SEEDS]
    return tuple(out)


def real_file() -> bytes | None:
    """The real motion.bin's bytes, read from its path (never copied), or None if absent."""
    path = real_file_path()
    return path.read_bytes() if path.is_file() else None
