"""Vectorized decoding of keyframed records: the numpy fast path beside the generated parser.

:func:`decode_keyframed` reads one keyframed record's five blocks with a few
whole-array numpy operations (counts -> cumulative offsets, 2-bit codes ->
word counts -> word offsets) instead of one Python object per key, and checks
the same consistency rules as ``motn.ksy``: block ends, the block-1
terminator, reserved channel bits, unused code bits, alignment bytes and
frame numbers <= ``frame_count - 1``. A violation raises :class:`MotnError`
naming the absolute offset and the ksy field (e.g.
``keyframed_body.check_block3_end``).

The result is a :class:`KeyTable`: flat arrays for every key of every track
of the record. ``tests/test_decode.py`` checks it field for field against the
generated parser on every keyframed record of the real file.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

from .errors import MotnError

#: Shifts that pick the six channel bits of a block-1 word, in track order
#: (pos x 0x100, pos y 0x80, pos z 0x40, rot x 0x20, rot y 0x10, rot z 0x08).
_CHANNEL_SHIFTS = np.array([8, 7, 6, 5, 4, 3], dtype=np.uint16)
#: Shifts of the four 2-bit codes of a block-4 byte, first key in the top bits.
_CODE_SHIFTS = np.array([6, 4, 2, 0], dtype=np.uint8)
#: Sum of the four 2-bit codes of every byte value: block-5 words a block-4 byte accounts for.
CODE_SUM = ((np.arange(256)[:, None] >> _CODE_SHIFTS.astype(np.int64)) & 3).sum(axis=1).astype(np.int64)

TWO_PI = 2.0 * np.pi
#: decode_many splits its batch when the records' headers promise more work (elements)
#: than max(8 x file size, this).
BATCH_MIN_WORK = 1 << 22


@dataclass(eq=False)
class KeyTable:
    """Every key of one keyframed record, as flat arrays (file order).

    Attributes:
        frame_count:  the record's frame count.
        bone:         per track, the bone id.
        slot:         per track, 0..5 = pos x, pos y, pos z, rot x, rot y, rot z.
        key_offsets:  ``n_tracks + 1`` offsets: track i owns keys
                      ``key_offsets[i]:key_offsets[i+1]``.
        frames:       per key, its frame number.
        flags:        per key, its 2-bit code (= its number of block-5 words).
        word_offsets: ``n_keys + 1`` offsets into ``words``.
        words:        the block-5 words, uint16.
        end:          absolute offset just after block 5.
        start:        absolute offset of the record (None when not from a file).
    """

    frame_count: int
    bone: np.ndarray
    slot: np.ndarray
    key_offsets: np.ndarray
    frames: np.ndarray
    flags: np.ndarray
    word_offsets: np.ndarray
    words: np.ndarray
    end: int = 0
    start: int | None = None

    @property
    def n_tracks(self) -> int:
        return int(len(self.bone))

    @property
    def is_rotation_key(self) -> np.ndarray:
        """Per key, whether it belongs to a rotation track."""
        return np.repeat(self.slot >= 3, np.diff(self.key_offsets))

    def value_words(self) -> np.ndarray:
        """Per key, the value word (the last word), 0 for code-0 keys."""
        return key_value_words(self.flags, self.word_offsets, self.words)

    def values(self) -> np.ndarray:
        """Per key, the value in API units (metres, radians); code-0 keys give 0.
        (As computed by ``decode_many(..., with_values=True)`` if it made this table.)"""
        cached = getattr(self, "_values", None)
        if cached is not None:
            return cached[0]
        return to_api_units(half_to_float(self.value_words()), self.is_rotation_key)

    def slopes(self) -> tuple[np.ndarray, np.ndarray]:
        """Per key, (slope_in, slope_out) per second in API units; 0 for codes 0 and 1."""
        cached = getattr(self, "_values", None)
        if cached is not None:
            return cached[1], cached[2]
        s_in, s_out = key_slope_words(self.flags, self.word_offsets, self.words)
        rot = self.is_rotation_key
        return (to_api_units(half_to_float(s_in), rot), to_api_units(half_to_float(s_out), rot))


def half_to_float(words: np.ndarray) -> np.ndarray:
    """IEEE binary16 bits -> float64, exactly (subnormals included)."""
    return np.asarray(words, dtype=np.uint16).view(np.float16).astype(np.float64)


def to_api_units(file_values: np.ndarray, is_rotation: np.ndarray | bool) -> np.ndarray:
    """File units (metres, revolutions) -> API units (metres, radians)."""
    return np.where(is_rotation, file_values * TWO_PI, file_values)


def key_value_words(flags: np.ndarray, word_offsets: np.ndarray, words: np.ndarray) -> np.ndarray:
    """Per key, its last word (the value), or 0 where the key stores no words."""
    if len(words) == 0:
        return np.zeros(len(flags), dtype=np.uint16)
    idx = np.asarray(word_offsets[1:], dtype=np.int64) - 1
    return np.where(flags != 0, words[np.clip(idx, 0, None)], 0).astype(np.uint16)


def key_slope_words(flags: np.ndarray, word_offsets: np.ndarray,
                    words: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per key, (slope_in, slope_out) words: code 3 = [in, out, value], code 2 = [slope, value]
    (both sides), codes 0 and 1 = 0 (flat)."""
    n = len(flags)
    if len(words) == 0:
        zero = np.zeros(n, dtype=np.uint16)
        return zero, zero.copy()
    start = np.asarray(word_offsets[:-1], dtype=np.int64)
    has = flags >= 2
    last = len(words) - 1
    s_in = np.where(has, words[np.minimum(start, last)], 0).astype(np.uint16)
    s_out = np.where(has, words[np.minimum(start + (flags == 3), last)], 0).astype(np.uint16)
    return s_in, s_out


def _fail(reason: str, offset: int, field: str) -> MotnError:
    return MotnError(reason, offset=offset, field=field)



def _skip_alignment_byte(data: bytes, n: int, pos: int, field: str) -> int:
    """Check the zero alignment byte at ``pos`` and return the position after it."""
    _need(n, pos, 1, field)
    if data[pos] != 0:
        raise _fail(f"validation failed: alignment byte is {data[pos]}, not 0", pos, field)
    return pos + 1

def _need(data_len: int, pos: int, size: int, field: str) -> None:
    if pos + size > data_len:
        raise _fail(f"data ends early: {size} bytes needed at 0x{pos:x}, file has {data_len}",
                    pos, field)


def record_header(data: bytes, ofs: int) -> tuple[int, int, int, int, int, int]:
    """The six u16 of a record header at ``ofs``: frame word, rig word, block 2-5 offsets."""
    _need(len(data), ofs, 12, "record.frame_info")
    return struct.unpack_from("<6H", data, ofs)


def keyframed_extent(data: bytes, ofs: int) -> int | None:
    """Where a keyframed record at ``ofs`` ends, from its block offsets and block-4 codes
    alone (no tracks decoded); None if the header is not self-consistent."""
    n = len(data)
    if ofs + 12 > n:
        return None
    _, rig_info, b2, b3, b4, b5 = struct.unpack_from("<6H", data, ofs)
    if rig_info & 0x8000 or not (14 <= b2 <= b3 <= b4 <= b5) or ofs + b5 > n:
        return None
    block4 = np.frombuffer(data, np.uint8, b5 - b4, ofs + b4)
    return ofs + b5 + 2 * int(CODE_SUM[block4].sum())


def decode_keyframed(data: bytes, ofs: int) -> KeyTable:
    """Decode the keyframed record at absolute offset ``ofs`` of ``data``.

    Raises MotnError (offset, ksy field) at the first rule the record breaks,
    checking blocks in file order as the generated parser does.
    """
    n = len(data)
    frame_info, _rig, b2, b3, b4, b5 = record_header(data, ofs)
    fc = frame_info & 0x7FFF
    wide_counts = bool(frame_info & 0x8000)
    u2_frames = fc > 255
    # Offsets, validated like keyframed_body.ofs_block2..5.
    for name, value, low in (("ofs_block2", b2, 14), ("ofs_block3", b3, b2),
                             ("ofs_block4", b4, b3), ("ofs_block5", b5, b4)):
        if value < low:
            raise _fail(f"validation failed: {name} = {value} is below {low}",
                        ofs + 4 + 2 * ("ofs_block2", "ofs_block3", "ofs_block4",
                                       "ofs_block5").index(name),
                        f"keyframed_body.{name}")

    # Block 1: nonzero bone words, then one 0 word ending exactly at ofs_block2.
    len1 = b2 - 12
    _need(n, ofs + 12, len1, "keyframed_body.block1")
    w1 = np.frombuffer(data, "<u2", len1 // 2, ofs + 12)
    zeros = np.flatnonzero(w1 == 0)
    reserved = np.flatnonzero(w1 & 7)
    k = int(zeros[0]) if len(zeros) else len(w1)
    if len(reserved) and reserved[0] < k:
        i = int(reserved[0])
        raise _fail(f"channel bits 0-2 set in block-1 word 0x{int(w1[i]):04x}",
                    ofs + 12 + 2 * i, "channel_set.check_reserved_bits")
    if not len(zeros):
        raise _fail("block 1 has no 0 terminator before ofs_block2", ofs + b2,
                    "channel_list.channel_sets")
    if 2 * (k + 1) != len1:
        raise _fail("words follow the block-1 terminator before ofs_block2",
                    ofs + 12 + 2 * (k + 1), "channel_list.check_block1_end")
    words1 = w1[:k]
    bone_idx, slot = np.nonzero((words1[:, None] >> _CHANNEL_SHIFTS) & 1)
    bone = (words1 >> 9)[bone_idx].astype(np.int64)
    slot = slot.astype(np.int64)
    n_tracks = len(slot)

    # Block 2: per track the number of intermediate keys.
    pos = ofs + b2
    width2 = 2 if wide_counts else 1
    _need(n, pos, width2 * n_tracks, "keyframed_body.num_inner_keys")
    inner_counts = np.frombuffer(data, "<u2" if wide_counts else np.uint8, n_tracks, pos).astype(np.int64)
    pos += width2 * n_tracks
    if u2_frames and (pos - ofs) % 2:
        pos = _skip_alignment_byte(data, n, pos, "keyframed_body.pad_block3")
    if pos != ofs + b3:
        raise _fail("block 2 does not end exactly at `ofs_block3`", pos,
                    "keyframed_body.check_block2_end")

    # Block 3: intermediate frame numbers, <= fc - 1.
    n_inner = int(inner_counts.sum())
    width3 = 2 if u2_frames else 1
    _need(n, pos, width3 * n_inner, "track_frames.inner")
    inner = np.frombuffer(data, "<u2" if u2_frames else np.uint8, n_inner, pos).astype(np.int64)
    bad = np.flatnonzero(inner > fc - 1)
    if len(bad):
        i = int(bad[0])
        raise _fail(f"validation failed: frame {int(inner[i])} is above frame_count - 1 = {fc - 1}",
                    pos + width3 * i, "track_frames.inner")
    pos += width3 * n_inner
    if pos != ofs + b4:
        raise _fail("block 3 does not end exactly at `ofs_block4`", pos,
                    "keyframed_body.check_block3_end")

    # Block 4: 2-bit codes, ceil(n_keys / 4) bytes per track.
    n_keys = inner_counts + 2
    key_offsets = np.zeros(n_tracks + 1, dtype=np.int64)
    np.cumsum(n_keys, out=key_offsets[1:])
    total_keys = int(key_offsets[-1])
    n_bytes = (n_keys + 3) // 4
    byte_offsets = np.zeros(n_tracks + 1, dtype=np.int64)
    np.cumsum(n_bytes, out=byte_offsets[1:])
    len4 = int(byte_offsets[-1])
    _need(n, pos, len4, "track_codes.packed")
    block4 = np.frombuffer(data, np.uint8, len4, pos)
    all_codes = ((block4[:, None] >> _CODE_SHIFTS) & 3).ravel()
    key_local = np.arange(total_keys, dtype=np.int64) - np.repeat(key_offsets[:-1], n_keys)
    flags = all_codes[np.repeat(4 * byte_offsets[:-1], n_keys) + key_local]
    n_words = int(flags.sum(dtype=np.int64))
    if int(all_codes.sum(dtype=np.int64)) != n_words:
        used = np.zeros(len(all_codes), dtype=bool)
        used[np.repeat(4 * byte_offsets[:-1], n_keys) + key_local] = True
        first = int(np.flatnonzero(~used & (all_codes != 0))[0])
        raise _fail("a bit pair after the last key is set", pos + first // 4,
                    "track_codes.check_unused_bits")
    pos += len4
    if (pos - ofs) % 2:
        pos = _skip_alignment_byte(data, n, pos, "keyframed_body.pad_block5")
    if pos != ofs + b5:
        raise _fail("block 4 (and its alignment byte) does not end exactly at `ofs_block5`", pos,
                    "keyframed_body.check_block4_end")

    # Block 5: as many u16 words per key as its code.
    _need(n, pos, 2 * n_words, "key.words")
    words = np.frombuffer(data, "<u2", n_words, pos).astype(np.uint16)
    word_offsets = np.zeros(total_keys + 1, dtype=np.int64)
    np.cumsum(flags, out=word_offsets[1:])

    # Frames: key 0 at 0, the last key at fc - 1, the intermediate ones from block 3.
    frames = np.full(total_keys, fc - 1, dtype=np.int64)
    is_inner = np.ones(total_keys, dtype=bool)
    is_inner[key_offsets[:-1]] = False
    is_inner[key_offsets[1:] - 1] = False
    frames[key_offsets[:-1]] = 0
    frames[is_inner] = inner
    return KeyTable(fc, bone, slot, key_offsets, frames, flags.astype(np.uint8), word_offsets,
                    words, pos + 2 * n_words, ofs)


def table_from_tracks(tracks, frame_count: int, end: int = 0) -> KeyTable:
    """A :class:`KeyTable` gathered from Track objects (e.g. a generated or edited model)."""
    slots = {("pos", "x"): 0, ("pos", "y"): 1, ("pos", "z"): 2,
             ("rot", "x"): 3, ("rot", "y"): 4, ("rot", "z"): 5}
    n = len(tracks)
    key_offsets = np.zeros(n + 1, dtype=np.int64)
    np.cumsum([len(t.frames) for t in tracks], out=key_offsets[1:])
    cat = (lambda arrs, dt: np.concatenate(arrs).astype(dt) if arrs else np.zeros(0, dt))
    flags = cat([np.asarray(t.flags) for t in tracks], np.uint8)
    word_offsets = np.zeros(len(flags) + 1, dtype=np.int64)
    np.cumsum(flags, out=word_offsets[1:])
    return KeyTable(frame_count,
                    np.array([t.bone_id for t in tracks], dtype=np.int64),
                    np.array([slots[(t.channel, t.axis)] for t in tracks], dtype=np.int64),
                    key_offsets, cat([np.asarray(t.frames) for t in tracks], np.int64), flags,
                    word_offsets, cat([np.asarray(t.words) for t in tracks], np.uint16), end)


def _ranges(starts: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """Concatenated ``arange(s, s + c)`` for every (s, c), vectorized."""
    counts = np.asarray(counts, dtype=np.int64)
    total = int(counts.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    seg_start = np.cumsum(counts) - counts
    return np.arange(total, dtype=np.int64) + np.repeat(np.asarray(starts, dtype=np.int64) - seg_start,
                                                        counts)


def decode_many(data: bytes, offsets: list[int], *,
                with_values: bool = False) -> list[KeyTable | MotnError]:
    """:func:`decode_keyframed` for many records at once: one pass of whole-file numpy
    (:func:`motn_kaitai.filekeys.decode_file`); the tables are views into its arrays.

    With ``with_values``, every key's value and slopes (API units) are computed
    in the same pass and kept on the tables for ``values()`` / ``slopes()``.

    Returns, per offset, its KeyTable or the MotnError that
    :func:`decode_keyframed` raises for it. Records outside the common case
    (u2 key counts or frame numbers) and records that break a rule are handed
    to :func:`decode_keyframed` one by one, so errors are the same.
    """
    from .filekeys import decode_file  # filekeys builds on this module
    out: list[KeyTable | MotnError] = []
    for chunk in batches(data, offsets):
        keys = decode_file(data, chunk)
        out += [keys.table(i, with_values) for i in range(len(chunk))]
    return out


def batches(data: bytes, offsets: list[int]) -> list[list[int]]:
    """``offsets`` cut into consecutive batches whose headers promise at most
    max(8 x file size, BATCH_MIN_WORK) elements of work each.

    Work per record is bounded by its header (block offsets; block 4 gives at most 4 keys
    and 12 words per byte). Records of a damaged file may overlap, so bound the batch too.
    """
    n = len(data)
    O = np.asarray(offsets, dtype=np.int64).reshape(-1)
    if len(O) <= 1:
        return [list(offsets)] if len(O) else []
    ok = (O >= 0) & (O + 12 <= n)
    u8 = np.frombuffer(data, np.uint8)
    hb = u8[np.where(ok, O, 0)[:, None] + np.arange(8, 12)].astype(np.int64)
    b4, b5 = hb[:, 0] | (hb[:, 1] << 8), hb[:, 2] | (hb[:, 3] << 8)
    work = np.where(ok & (b5 >= b4), b5 + 24 * (b5 - b4), 0)
    budget = max(8 * n, BATCH_MIN_WORK)
    if int(work.sum()) <= budget:
        return [O.tolist()]
    out: list[list[int]] = []
    chunk: list[int] = []
    acc = 0
    for o, w in zip(O.tolist(), work.tolist()):
        if chunk and acc + w > budget:
            out.append(chunk)
            chunk, acc = [], 0
        chunk.append(o)
        acc += w
    return out + [chunk]
