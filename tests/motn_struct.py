"""A tiny MOTN builder on ``struct`` for spec tests, independent of the package's writer.

It lays a file out exactly as docs/FORMAT.md describes, from explicit fields,
so tests state their inputs instead of pasting bytes.
"""
from __future__ import annotations

import struct


def keyframed_record(frame_count: int, bones: list[tuple[int, int]],
                     tracks: list[tuple[list[int], list[int], list[list[int]]]],
                     wide_counts: bool = False) -> bytes:
    """bones: (bone_id, channel bits); tracks: (inner frames, codes, words per key).

    ``wide_counts`` sets bit 15 of the frame word and writes u2 block-2 counts
    (the ShenmueDK/DashGL rule; the retail file never uses it)."""
    block1 = b"".join(struct.pack("<H", bone << 9 | bits) for bone, bits in bones) + b"\0\0"
    u2_frames = frame_count > 255
    count_fmt = "<H" if wide_counts else "<B"
    block2 = b"".join(struct.pack(count_fmt, len(inner)) for inner, _, _ in tracks)
    ofs2 = 12 + len(block1)
    ofs3 = ofs2 + len(block2)
    pad3 = b"\0" if u2_frames and ofs3 % 2 else b""
    ofs3 += len(pad3)
    fmt = "<H" if u2_frames else "<B"
    block3 = b"".join(struct.pack(fmt, f) for inner, _, _ in tracks for f in inner)
    ofs4 = ofs3 + len(block3)
    block4 = b""
    for _, codes, _ in tracks:
        packed = bytearray((len(codes) + 3) // 4)
        for j, code in enumerate(codes):
            packed[j // 4] |= code << (6 - 2 * (j % 4))
        block4 += bytes(packed)
    pad5 = b"\0" if (ofs4 + len(block4)) % 2 else b""
    ofs5 = ofs4 + len(block4) + len(pad5)
    block5 = b"".join(struct.pack("<H", w) for _, _, keys in tracks for key in keys for w in key)
    frame_word = frame_count | (0x8000 if wide_counts else 0)
    header = struct.pack("<6H", frame_word, 0, ofs2, ofs3, ofs4, ofs5)
    return header + block1 + block2 + pad3 + block3 + block4 + pad5 + block5


def motn_file(entries: list[tuple[str, int]], records: list[bytes],
              extra: bytes = b"\0" * 12) -> bytes:
    """entries: (name, index into records); one shared extra block."""
    return motn_file_blocks([(name, r, 0) for name, r in entries], records, [extra])


def motn_file_blocks(entries: list[tuple[str, int, int]], records: list[bytes],
                     extras: list[bytes], trailer: bytes | None = None) -> bytes:
    """entries: (name, index into records, index into extras); extra blocks back to back."""
    n = len(entries)
    ofs_table = 0x20
    extra_ofs = []
    pos = ofs_table + 8 * n
    for block in extras:
        extra_ofs.append(pos)
        pos += len(block)
    extra = b"".join(extras)
    ofs_names = pos
    pointers = []
    pos = ofs_names + 4 * n
    for name, _, _ in entries:
        pointers.append(pos)
        pos += len(name) + 1
    strings = b"".join(name.encode("ascii") + b"\0" for name, _, _ in entries)
    names_end = ofs_names + 4 * n + len(strings)
    ofs_data = (names_end + 3) & ~3
    rec_ofs = []
    pos = 0
    for rec in records:
        rec_ofs.append(pos)
        pos += len(rec)
    data = b"".join(records)
    if trailer is None:
        trailer = b"Fri Nov 12 16:10:23 1999\n".ljust(32, b"\0")
    size = ofs_data + len(data) + len(trailer)
    out = struct.pack("<5I", ofs_table, ofs_names, ofs_data, n + 1, size) + b"\0" * 12
    out += b"".join(struct.pack("<2I", rec_ofs[r], extra_ofs[x]) for _, r, x in entries)
    out += extra
    out += b"".join(struct.pack("<I", p) for p in pointers) + strings
    out += b"\0" * (ofs_data - names_end) + data + trailer
    assert len(out) == size
    return out
