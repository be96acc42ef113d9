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
from dataclasses import dataclass, field

import numpy as np

from .errors import MotnError
from .spec import CHECK_MESSAGES
from .layout import (BLOCK1_OFS, CHANNEL_SHIFTS, CODE_SHIFTS, CODE_SUM, FIRST_ROTATION_SLOT,
                     FRAME_COUNT_MASK, MIN_OFS_BLOCK2, NOT_KEYFRAMED_BIT,
                     RECORD_HEADER, RESERVED_CHANNEL_BITS, SLOT_INDEX, BONE_SHIFT, WIDE_COUNTS_BIT,
                     code_bytes, count_width, frame_width, half_to_float, record_extent,
                     to_api_units)

__all__ = ["KeyTable", "decode_keyframed", "table_from_tracks", "keyframed_extent",
           "record_header", "half_to_float", "to_api_units", "key_value_words", "key_slope_words",
           "CODE_SUM"]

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
    #: (values, slope_in, slope_out) per key in API units, when ``filekeys.decode_many(...,
    #: with_values=True)`` computed them in its pass; else None (computed on demand).
    cached_values: tuple[np.ndarray, np.ndarray, np.ndarray] | None = field(default=None,
                                                                             repr=False)
    #: (batch, k0, k1, t0) when these keys are rows k0:k1 (tracks from t0) of a whole-file decode
    #: (:class:`motn_kaitai.filekeys.FileKeys`), whose values and slopes are computed
    #: for all its keys at once; else None.
    batch: tuple | None = field(default=None, repr=False)

    @property
    def n_tracks(self) -> int:
        return int(len(self.bone))

    @property
    def is_rotation_key(self) -> np.ndarray:
        """Per key, whether it belongs to a rotation track."""
        return np.repeat(self.slot >= FIRST_ROTATION_SLOT, np.diff(self.key_offsets))

    def value_words(self) -> np.ndarray:
        """Per key, the value word (the last word), 0 for code-0 keys."""
        return key_value_words(self.flags, self.word_offsets, self.words)

    def values(self) -> np.ndarray:
        """Per key, the value in API units (metres, radians); code-0 keys give 0.
        Computed once (or by ``filekeys.decode_many(..., with_values=True)`` in its pass);
        read-only, as the tracks' ``values`` are slices of it."""
        cached = self.cached_values if self.cached_values is not None else self._compute_values()
        return cached[0]

    def slopes(self) -> tuple[np.ndarray, np.ndarray]:
        """Per key, (slope_in, slope_out) per second in API units; 0 for codes 0 and 1.
        Computed once, read-only (see :meth:`values`)."""
        cached = self.cached_values if self.cached_values is not None else self._compute_values()
        return cached[1], cached[2]

    def _compute_values(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if self.batch is not None:
            keys, k0, k1, _ = self.batch
            s_in, s_out = keys.slopes()
            self.cached_values = (keys.values()[k0:k1], s_in[k0:k1], s_out[k0:k1])
            return self.cached_values
        rot = self.is_rotation_key
        s_in, s_out = key_slope_words(self.flags, self.word_offsets, self.words)
        values, s_in, s_out = (to_api_units(half_to_float(w), rot)
                               for w in (self.value_words(), s_in, s_out))
        for a in (values, s_in, s_out):
            a.flags.writeable = False
        self.cached_values = (values, s_in, s_out)
        return self.cached_values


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

def _check_failed(field: str, pos: int) -> MotnError:
    """The error of a ``check_*`` rule of motn.ksy, worded as the generated parser's is."""
    return _fail(CHECK_MESSAGES[field], pos, field)


def _need(data_len: int, pos: int, size: int, field: str) -> None:
    if pos + size > data_len:
        raise _fail(f"data ends early: {size} bytes needed at 0x{pos:x}, file has {data_len}",
                    pos, field)


def record_header(data: bytes, ofs: int) -> tuple[int, int, int, int, int, int]:
    """The six u16 of a record header at ``ofs``: frame word, rig word, block 2-5 offsets."""
    _need(len(data), ofs, RECORD_HEADER["keyframed"], "record.frame_info")
    return struct.unpack_from("<6H", data, ofs)


def keyframed_extent(data: bytes, ofs: int) -> int | None:
    """Where a keyframed record at ``ofs`` ends, from its block offsets and block-4 codes
    alone (no tracks decoded); None if the header is not self-consistent."""
    if ofs + RECORD_HEADER["keyframed"] > len(data):
        return None
    rig_info = struct.unpack_from("<H", data, ofs + 2)[0]
    return None if rig_info & NOT_KEYFRAMED_BIT else record_extent(data, ofs)


def decode_keyframed(data: bytes, ofs: int) -> KeyTable:
    """Decode the keyframed record at absolute offset ``ofs`` of ``data``.

    Raises MotnError (offset, ksy field) at the first rule the record breaks,
    checking blocks in file order as the generated parser does. One function on purpose:
    the checks and the decoding of each block share its locals, block by block in file
    order, and this is the per-record hot path (docs/PERFORMANCE.md).
    """
    n = len(data)
    frame_info, _rig, b2, b3, b4, b5 = record_header(data, ofs)
    fc = frame_info & FRAME_COUNT_MASK
    wide_counts = bool(frame_info & WIDE_COUNTS_BIT)
    u2_frames = frame_width(fc) == 2
    # Offsets, validated like keyframed_body.ofs_block2..5.
    for name, value, low in (("ofs_block2", b2, MIN_OFS_BLOCK2), ("ofs_block3", b3, b2),
                             ("ofs_block4", b4, b3), ("ofs_block5", b5, b4)):
        if value < low:
            raise _fail(f"validation failed: {name} = {value} is below {low}",
                        ofs + 4 + 2 * ("ofs_block2", "ofs_block3", "ofs_block4",
                                       "ofs_block5").index(name),
                        f"keyframed_body.{name}")

    # Block 1: nonzero bone words, then one 0 word ending exactly at ofs_block2.
    len1 = b2 - BLOCK1_OFS
    _need(n, ofs + BLOCK1_OFS, len1, "keyframed_body.block1")
    w1 = np.frombuffer(data, "<u2", len1 // 2, ofs + BLOCK1_OFS)
    zeros = np.flatnonzero(w1 == 0)
    reserved = np.flatnonzero(w1 & RESERVED_CHANNEL_BITS)
    k = int(zeros[0]) if len(zeros) else len(w1)
    if len(reserved) and reserved[0] < k:
        i = int(reserved[0])
        raise _fail(f"channel bits 0-2 set in block-1 word 0x{int(w1[i]):04x}",
                    ofs + BLOCK1_OFS + 2 * i, "channel_set.check_reserved_bits")
    if not len(zeros):
        raise _fail("block 1 has no 0 terminator before ofs_block2", ofs + b2,
                    "channel_list.channel_sets")
    if 2 * (k + 1) != len1:
        raise _fail("words follow the block-1 terminator before ofs_block2",
                    ofs + BLOCK1_OFS + 2 * (k + 1), "channel_list.check_block1_end")
    words1 = w1[:k]
    bone_idx, slot = np.nonzero((words1[:, None] >> CHANNEL_SHIFTS) & 1)
    bone = (words1 >> BONE_SHIFT)[bone_idx].astype(np.int64)
    slot = slot.astype(np.int64)
    n_tracks = len(slot)

    # Block 2: per track the number of intermediate keys.
    pos = ofs + b2
    width2 = count_width(frame_info)
    _need(n, pos, width2 * n_tracks, "keyframed_body.num_inner_keys")
    inner_counts = np.frombuffer(data, "<u2" if wide_counts else np.uint8, n_tracks, pos).astype(np.int64)
    pos += width2 * n_tracks
    if u2_frames and (pos - ofs) % 2:
        pos = _skip_alignment_byte(data, n, pos, "keyframed_body.pad_block3")
    if pos != ofs + b3:
        raise _check_failed("keyframed_body.check_block2_end", pos)

    # Block 3: intermediate frame numbers, <= fc - 1.
    n_inner = int(inner_counts.sum())
    width3 = frame_width(fc)
    _need(n, pos, width3 * n_inner, "track_frames.inner")
    inner = np.frombuffer(data, "<u2" if u2_frames else np.uint8, n_inner, pos).astype(np.int64)
    bad = np.flatnonzero(inner > fc - 1)
    if len(bad):
        i = int(bad[0])
        raise _fail(f"validation failed: frame {int(inner[i])} is above frame_count - 1 = {fc - 1}",
                    pos + width3 * i, "track_frames.inner")
    pos += width3 * n_inner
    if pos != ofs + b4:
        raise _check_failed("keyframed_body.check_block3_end", pos)

    # Block 4: 2-bit codes, ceil(n_keys / 4) bytes per track.
    n_keys = inner_counts + 2
    key_offsets = np.zeros(n_tracks + 1, dtype=np.int64)
    np.cumsum(n_keys, out=key_offsets[1:])
    total_keys = int(key_offsets[-1])
    n_bytes = code_bytes(n_keys)
    byte_offsets = np.zeros(n_tracks + 1, dtype=np.int64)
    np.cumsum(n_bytes, out=byte_offsets[1:])
    len4 = int(byte_offsets[-1])
    _need(n, pos, len4, "track_codes.packed")
    block4 = np.frombuffer(data, np.uint8, len4, pos)
    all_codes = ((block4[:, None] >> CODE_SHIFTS) & 3).ravel()
    key_local = np.arange(total_keys, dtype=np.int64) - np.repeat(key_offsets[:-1], n_keys)
    flags = all_codes[np.repeat(4 * byte_offsets[:-1], n_keys) + key_local]
    n_words = int(flags.sum(dtype=np.int64))
    if int(all_codes.sum(dtype=np.int64)) != n_words:
        used = np.zeros(len(all_codes), dtype=bool)
        used[np.repeat(4 * byte_offsets[:-1], n_keys) + key_local] = True
        first = int(np.flatnonzero(~used & (all_codes != 0))[0])
        raise _check_failed("track_codes.check_unused_bits", pos + first // 4)
    pos += len4
    if (pos - ofs) % 2:
        pos = _skip_alignment_byte(data, n, pos, "keyframed_body.pad_block5")
    if pos != ofs + b5:
        raise _check_failed("keyframed_body.check_block4_end", pos)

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
    n = len(tracks)
    key_offsets = np.zeros(n + 1, dtype=np.int64)
    np.cumsum([len(t.frames) for t in tracks], out=key_offsets[1:])
    cat = (lambda arrs, dt: np.concatenate(arrs).astype(dt) if arrs else np.zeros(0, dt))
    flags = cat([np.asarray(t.flags) for t in tracks], np.uint8)
    word_offsets = np.zeros(len(flags) + 1, dtype=np.int64)
    np.cumsum(flags, out=word_offsets[1:])
    return KeyTable(frame_count,
                    np.array([t.bone_id for t in tracks], dtype=np.int64),
                    np.array([SLOT_INDEX[(t.channel, t.axis)] for t in tracks], dtype=np.int64),
                    key_offsets, cat([np.asarray(t.frames) for t in tracks], np.int64), flags,
                    word_offsets, cat([np.asarray(t.words) for t in tracks], np.uint16), end)
