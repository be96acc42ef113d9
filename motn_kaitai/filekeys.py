"""Every keyframed record of a file decoded in one vectorized pass, into file-wide key arrays.

:func:`decode_file` reads the five blocks of all the records it is given with
a fixed number of whole-array numpy operations (none per record, none per
track), checking the rules :func:`motn_kaitai.decode.decode_keyframed` checks.
The result, :class:`FileKeys`, holds one array per quantity for the whole
batch (tracks of record ``r`` are ``track_bounds[r]:track_bounds[r+1]``, keys
of track ``t`` are ``key_bounds[t]:key_bounds[t+1]``, words of key ``k`` are
``word_bounds[k]:word_bounds[k+1]``); :meth:`FileKeys.table` gives one
record's :class:`~motn_kaitai.decode.KeyTable` as views into them.

Records outside the common case (u2 key counts or frame numbers, odd offsets)
and records that break a rule are decoded one by one by ``decode_keyframed``,
so their tables and errors are exactly its. Work is bounded by the records'
headers; :func:`decode_many` splits batches whose headers promise more than a
multiple of the file size (overlapping records).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from . import decode
from .errors import MotnError
from .layout import RECORD_HEADER, ranges

#: decode_many splits its batch when the records' headers promise more work (elements)
#: than max(8 x file size, this).
BATCH_MIN_WORK = 1 << 22
#: Bit masks of the six channel bits of a block-1 word, in track order
#: (pos x 0x100, pos y 0x80, pos z 0x40, rot x 0x20, rot y 0x10, rot z 0x08).
_CHANNEL_MASKS = np.array([0x100, 0x80, 0x40, 0x20, 0x10, 0x08], dtype=np.int64)
#: Row r: which bit pairs of a track's last block-4 byte are keys when it holds r of them.
#: (Four bools as the bytes of one uint32.)
_LAST_BYTE_KEYS = (np.arange(4)[None, :] < np.arange(5)[:, None]).view("<u4").reshape(-1)
_CODE_SUM_U8 = decode.CODE_SUM.astype(np.uint8)
#: Offset into :func:`_unit_table` of a rotation key's word (positions use 0).
_ROTATION_HALF = 1 << 16


@lru_cache(maxsize=1)
def _unit_table() -> np.ndarray:
    """Every binary16 word's value in API units: entries 0..65535 as metres, the next
    65536 as revolutions turned into radians (so one gather decodes and scales a key,
    with exactly the arithmetic of ``to_api_units(half_to_float(w), rot)``)."""
    halves = decode.half_to_float(np.arange(1 << 16, dtype=np.uint16))
    with np.errstate(invalid="ignore"):  # the NaN words
        return np.concatenate([decode.to_api_units(halves, False),
                               decode.to_api_units(halves, True)])


@lru_cache(maxsize=1)
def _code_table() -> np.ndarray:
    """Per block-4 byte value, its four 2-bit codes (first key in the top bits) as the
    bytes of one uint32, so one gather unpacks a whole byte."""
    b = np.arange(256)
    codes = np.stack([(b >> 6) & 3, (b >> 4) & 3, (b >> 2) & 3, b & 3], axis=1).astype(np.uint8)
    return codes.reshape(-1).view("<u4")


#: Per track: key bounds, word start, word end, bone, slot (FileKeys.track_lists).
_TrackLists = tuple[tuple[int, ...], tuple[int, ...], tuple[int, ...], tuple[int, ...],
                    tuple[int, ...]]


def _ranges(starts: np.ndarray, counts: np.ndarray, total: int) -> np.ndarray:
    """Concatenated ``arange(s, s + c)`` for every (s, c); ``total`` = counts.sum()."""
    return ranges(starts, counts) if total else np.ones(0, dtype=np.int64)


def _read_only(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


def _bounds(counts: np.ndarray) -> np.ndarray:
    """``len(counts) + 1`` cumulative offsets starting at 0."""
    out = np.zeros(len(counts) + 1, dtype=np.int64)
    np.cumsum(counts, out=out[1:])
    return out


class FileKeys:
    """The keys of a batch of keyframed records, as file-wide arrays.

    Attributes (per record ``r``, per track ``t``, per key ``k``):
        starts:       absolute offset of each record.
        frame_counts: per record, its frame count.
        ends:         per record, the absolute offset just after block 5.
        track_bounds: ``R + 1`` offsets into the per-track arrays.
        bone, slot:   per track, the bone id and 0..5 (pos x..z, rot x..z).
        key_bounds:   ``T + 1`` offsets into the per-key arrays.
        frames:       per key, its frame number (int64).
        flags:        per key, its 2-bit code = its number of words (uint8).
        word_at:      per key, where its words start in ``file_words`` (int64).
        file_words:   the file as little-endian u16 words (one copy of it), plus one
                      0 word at the end (``zero_word``) that keys without a word point
                      to; block-5 words are sliced from it, never gathered.
        slow:         record index -> KeyTable or MotnError for records
                      decoded one by one (their rows in the arrays are empty).
    """

    def __init__(self, starts, frame_counts, ends, track_bounds, bone, slot, key_bounds,
                 frames, flags, word_at, file_words,
                 slow: dict[int, decode.KeyTable | MotnError]) -> None:
        self.starts, self.frame_counts, self.ends = starts, frame_counts, ends
        self.track_bounds, self.bone, self.slot = track_bounds, bone, slot
        self.key_bounds, self.frames, self.flags = key_bounds, frames, flags
        self.word_at, self.file_words = word_at, file_words
        self.slow = slow
        self._values: np.ndarray | None = None
        self._slopes: tuple[np.ndarray, np.ndarray] | None = None
        self._rotation_offset: np.ndarray | None = None
        self._track_lists: _TrackLists | None = None
        self._record_lists: tuple[list[int], ...] | None = None

    def __len__(self) -> int:
        return len(self.starts)

    @property
    def zero_word(self) -> int:
        """Index of the 0 word after the file in ``file_words``."""
        return len(self.file_words) - 1

    def _units(self, at: np.ndarray, keys: np.ndarray | None = None) -> np.ndarray:
        """API-unit values of the words at ``at`` (int64, one per key or per key of
        ``keys``; overwritten: it is the scratch for the table index), rotation keys
        in radians."""
        if self._rotation_offset is None:
            self._rotation_offset = np.repeat(np.where(self.slot >= 3, _ROTATION_HALF, 0),
                                              np.diff(self.key_bounds))
        offset = self._rotation_offset if keys is None else self._rotation_offset[keys]
        np.add(self.file_words.take(at), offset, out=at)
        return _unit_table().take(at)

    def values(self) -> np.ndarray:
        """Per key, its value in API units (0 for code-0 keys), computed once for the batch
        (read-only: tables and tracks hand out slices of it)."""
        if self._values is None:
            flags = self.flags
            last = self.word_at + flags
            last -= 1  # a code-0 key's points at the word before it: its value is set to 0
            values = self._units(last)
            values[flags == 0] = 0.0
            self._values = _read_only(values)
        return self._values

    def slopes(self) -> tuple[np.ndarray, np.ndarray]:
        """Per key, (slope_in, slope_out) in API units (0 for codes 0 and 1), computed once."""
        if self._slopes is None:
            flags = self.flags
            slope_in = self._units(np.where(flags >= 2, self.word_at, self.zero_word))
            # Only code 3 stores a second slope; code 2's one word is both.
            slope_out = slope_in.copy()
            three = np.flatnonzero(flags == 3)
            slope_out[three] = self._units(self.word_at[three] + 1, three)
            self._slopes = (_read_only(slope_in), _read_only(slope_out))
        return self._slopes

    def track_lists(self) -> _TrackLists:
        """Per track of the batch, made once (what the track views read): key bounds
        (``T + 1``), first word and end of words in ``file_words``, bone, slot. Tuples of
        ints, which the cyclic collector untracks, so its passes do not walk them."""
        if self._track_lists is None:
            kb, flags = self.key_bounds, self.flags
            first, last = kb[:-1], kb[1:] - 1  # every track has a first and a last key
            if len(first):
                word_start = self.word_at[first]
                word_end = self.word_at[last] + flags[last]
            else:
                word_start = word_end = np.zeros(0, np.int64)
            self._track_lists = (tuple(kb.tolist()), tuple(word_start.tolist()),
                                 tuple(word_end.tolist()), tuple(self.bone.tolist()),
                                 tuple(self.slot.tolist()))
        return self._track_lists

    def table(self, r: int, with_values: bool = False) -> decode.KeyTable | MotnError:
        """Record ``r``'s KeyTable (views into the batch arrays), or its MotnError; with
        ``with_values``, the batch's values and slopes are computed now (else when first
        asked for); the table's are slices of them."""
        slow = self.slow.get(r)
        if slow is not None:
            return slow
        if self._record_lists is None:  # plain ints: reading numpy scalars one by one is slow
            tb = self.track_bounds
            kb = self.key_bounds[tb]
            first_word = self.word_at[np.minimum(kb[:-1], len(self.word_at) - 1)] \
                if len(self.word_at) else np.zeros(len(tb) - 1, np.int64)
            self._record_lists = (tb.tolist(), kb.tolist(), first_word.tolist(),
                                  self.ends.tolist(), self.starts.tolist(),
                                  self.frame_counts.tolist())
        tb, kb, first_word, ends, starts, frame_counts = self._record_lists
        t0, t1, k0, k1, end = tb[r], tb[r + 1], kb[r], kb[r + 1], ends[r]
        w1 = end // 2  # u16 index after block 5 (records here are 2-aligned)
        w0 = first_word[r] if k1 > k0 else w1
        word_offsets = np.empty(k1 - k0 + 1, dtype=np.int64)
        np.subtract(self.word_at[k0:k1], w0, out=word_offsets[:-1])
        word_offsets[-1] = w1 - w0
        table = decode.KeyTable(frame_counts[r], self.bone[t0:t1], self.slot[t0:t1],
                                self.key_bounds[t0:t1 + 1] - k0, self.frames[k0:k1],
                                self.flags[k0:k1], word_offsets, self.file_words[w0:w1], end,
                                starts[r])
        table.batch = (self, k0, k1, t0)
        if with_values:
            table.values()
        return table


def decode_many(data: bytes, offsets: list[int], *,
                with_values: bool = False) -> list[decode.KeyTable | MotnError]:
    """``decode_keyframed`` for many records at once: one pass of whole-file numpy
    (:func:`decode_file`); the tables are views into its arrays.

    With ``with_values``, every key's value and slopes (API units) are computed
    in the same pass and kept on the tables for ``values()`` / ``slopes()``.

    Returns, per offset, its KeyTable or the MotnError that
    ``decode_keyframed`` raises for it. Records outside the common case
    (u2 key counts or frame numbers) and records that break a rule are handed
    to ``decode_keyframed`` one by one, so errors are the same.
    """
    out: list[decode.KeyTable | MotnError] = []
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
    ofs = np.asarray(offsets, dtype=np.int64).reshape(-1)
    if len(ofs) <= 1:
        return [list(offsets)] if len(ofs) else []
    ok = (ofs >= 0) & (ofs + RECORD_HEADER["keyframed"] <= n)
    u8 = np.frombuffer(data, np.uint8)
    hb = u8[np.where(ok, ofs, 0)[:, None] + np.arange(8, 12)].astype(np.int64)  # ofs_block4, 5
    b4, b5 = hb[:, 0] | (hb[:, 1] << 8), hb[:, 2] | (hb[:, 3] << 8)
    work = np.where(ok & (b5 >= b4), b5 + 24 * (b5 - b4), 0)
    budget = max(8 * n, BATCH_MIN_WORK)
    if int(work.sum()) <= budget:
        return [ofs.tolist()]
    out: list[list[int]] = []
    chunk: list[int] = []
    acc = 0
    for o, w in zip(ofs.tolist(), work.tolist()):
        if chunk and acc + w > budget:
            out.append(chunk)
            chunk, acc = [], 0
        chunk.append(o)
        acc += w
    return out + [chunk]


def decode_file(data: bytes, offsets) -> FileKeys:
    """Decode the keyframed records at absolute ``offsets`` of ``data`` in one pass.

    Records the vectorized pass cannot take (or that break a rule) are decoded
    by :func:`motn_kaitai.decode.decode_keyframed`, and land in ``slow``.
    """
    ofs = np.asarray(offsets, dtype=np.int64).reshape(-1)
    # The file as u16 words (records are 2-aligned) and a 0 word after it.
    # (A writable copy: tracks hand out slices of it, as they would of any decoded array.)
    n_words = len(data) // 2
    file_words = np.empty(n_words + 1, dtype="<u2")
    file_words[:n_words] = np.frombuffer(data, "<u2", n_words)
    file_words[n_words] = 0
    todo = np.arange(len(ofs))
    slow_idx: list[int] = []
    # Each try either decodes every remaining record or drops the ones that failed one
    # stage of checks; there are few stages, so this loops a few times at most.
    while True:
        result = _decode_common_case(data, file_words, ofs[todo])
        if not isinstance(result, np.ndarray):
            break
        slow_idx += todo[~result].tolist()
        todo = todo[result]
    slow: dict[int, decode.KeyTable | MotnError] = {}
    for i in slow_idx:
        try:
            slow[i] = decode.decode_keyframed(data, int(ofs[i]))
        except MotnError as exc:
            slow[i] = exc
    if not slow_idx:
        return result
    # Spread the fast records' rows over all records (slow ones get empty rows).
    R = len(ofs)
    nt = np.zeros(R, dtype=np.int64)
    nt[todo] = np.diff(result.track_bounds)
    fc = np.zeros(R, dtype=np.int64)
    fc[todo] = result.frame_counts
    ends = ofs.copy()
    ends[todo] = result.ends
    return FileKeys(ofs, fc, ends, _bounds(nt), result.bone, result.slot, result.key_bounds,
                    result.frames, result.flags, result.word_at, file_words, slow)


def _decode_common_case(data: bytes, u16: np.ndarray, ofs: np.ndarray) -> FileKeys | np.ndarray:
    """The vectorized pass over records that are all in the common case; or, as soon as a
    stage of checks fails for some record, the mask of the records that passed it.

    It is one long function on purpose: each stage's arrays feed the next, and splitting it
    would pass a dozen file-wide arrays between calls on the hot path (docs/PERFORMANCE.md)."""
    n = len(data)
    R = len(ofs)
    if R == 0:
        e = np.zeros(0, np.int64)
        return FileKeys(e, e, e, np.zeros(1, np.int64), e, e, np.zeros(1, np.int64), e,
                        np.zeros(0, np.uint8), e, u16, {})
    u8 = np.frombuffer(data, np.uint8)

    # Header: six u16; u1 key counts and frame numbers; offsets ordered and inside the file.
    ok = (ofs >= 0) & (ofs + 12 <= n) & (ofs % 2 == 0)
    if not ok.all():
        return ok
    h = u16[(ofs // 2)[:, None] + np.arange(6)].astype(np.int64)
    fi, b2, b3, b4, b5 = h[:, 0], h[:, 2], h[:, 3], h[:, 4], h[:, 5]
    fc = fi & 0x7FFF
    ok = (fi < 0x8000) & (fc <= 255) & (b2 >= 14) & (b3 >= b2) & (b4 >= b3) & (b5 >= b4) \
        & (ofs + b5 <= n) & (b2 % 2 == 0)
    if not ok.all():
        return ok

    # Block 1: nonzero words without reserved bits, then the 0 terminator as the last word.
    w1n = (b2 - 12) // 2
    n_w1 = int(w1n.sum())
    w1 = u16[_ranges((ofs + 12) // 2, w1n, n_w1)].astype(np.int64)
    last1 = np.zeros(n_w1, dtype=bool)
    last1[np.cumsum(w1n) - 1] = True
    bad1 = ((w1 == 0) != last1) | ((w1 & 7) != 0)
    if bad1.any():
        rec1 = np.repeat(np.arange(R), w1n)
        return np.bincount(rec1[bad1], minlength=R) == 0
    bone_words = w1[~last1]
    widx, slot = np.nonzero(bone_words[:, None] & _CHANNEL_MASKS)  # row-major: track order
    bone = bone_words[widx] >> 9
    nt = np.bincount(np.repeat(np.arange(R), w1n - 1)[widx], minlength=R)
    ok = b3 == b2 + nt  # u1 counts and u1 frames: no alignment byte before block 3
    if not ok.all():
        return ok

    # Block 2 counts; blocks 3 and 4 end where declared; the alignment byte is 0.
    T = int(nt.sum())
    track_bounds = _bounds(nt)
    counts = u8[_ranges(ofs + b2, nt, T)].astype(np.int64)
    count_bounds = _bounds(counts)
    n_inner = count_bounds[track_bounds[1:]] - count_bounds[track_bounds[:-1]]
    n_keys = counts + 2
    nbytes = (n_keys + 3) >> 2  # bytes of 4 codes
    byte_bounds = _bounds(nbytes)
    len4 = byte_bounds[track_bounds[1:]] - byte_bounds[track_bounds[:-1]]
    end4 = b4 + len4
    pad = end4 & 1
    ok = (b4 == b3 + n_inner) & (b5 == end4 + pad)
    ok &= (pad == 0) | (u8[np.minimum(ofs + end4, n - 1)] == 0)
    if not ok.all():
        return ok

    # Block 3 frames, <= frame_count - 1.
    n_inner_all = int(count_bounds[-1])
    inner = u8[_ranges(ofs + b3, n_inner, n_inner_all)]
    if n_inner_all:
        has_inner = n_inner > 0
        top = np.zeros(R, dtype=np.int64)
        top[has_inner] = np.maximum.reduceat(inner, count_bounds[track_bounds[:-1]][has_inner])
        ok = top <= fc - 1
        if not ok.all():
            return ok

    # Block 4 codes: one per key; the bit pairs after a track's last key are 0.
    n_bytes_all = int(byte_bounds[-1])
    block4 = u8[_ranges(ofs + b4, len4, n_bytes_all)]
    all_codes = _code_table().take(block4).view(np.uint8)
    # Every bit pair of a track's bytes is a key, except after the last key in its last byte.
    # (Four bools per byte, handled as one uint32.)
    is_key = np.full(n_bytes_all, _LAST_BYTE_KEYS[4], dtype=np.uint32)
    is_key[byte_bounds[1:] - 1] = _LAST_BYTE_KEYS.take(n_keys - 4 * nbytes + 4)
    flags = np.compress(is_key.view(bool), all_codes)
    key_bounds = _bounds(n_keys)
    K = int(key_bounds[-1])
    code_sums = _bounds(_CODE_SUM_U8.take(block4))
    rec_bytes = byte_bounds[track_bounds]
    nw = code_sums[rec_bytes[1:]] - code_sums[rec_bytes[:-1]]  # words per record, if...
    base = (ofs + b5) // 2  # u16 index of block 5
    ok = ofs + b5 + 2 * nw <= n
    if not ok.all():
        return ok
    # Where each key's words start: a running sum of the codes that jumps to the next
    # record's block 5 at its first key.
    step = np.empty(K, dtype=np.int64)  # step[0] is the first record's block 5, set below
    step[1:] = flags[:-1]
    has = nt > 0
    first = key_bounds[track_bounds[:-1][has]]
    last = key_bounds[track_bounds[1:][has]] - 1
    ends_h = base[has] + nw[has]
    if len(first):
        step[first[0]] = base[has][0]
        step[first[1:]] = base[has][1:] - ends_h[:-1] + flags[last[:-1]]
    word_at = np.cumsum(step, out=step)
    # ...the codes of the keys account for every code of block 4 (unused bit pairs are 0).
    ok[has] = word_at[last] + flags[last] == ends_h
    if not ok.all():
        return ok

    # Frames: 0, the inner ones, frame_count - 1.
    frames = np.empty(K, dtype=np.int64)
    is_inner = np.ones(K, dtype=bool)
    is_inner[key_bounds[:-1]] = False
    is_inner[key_bounds[1:] - 1] = False
    frames[is_inner] = inner
    frames[key_bounds[:-1]] = 0
    frames[key_bounds[1:] - 1] = np.repeat(fc - 1, nt)
    return FileKeys(ofs, fc, ofs + b5 + 2 * nw, track_bounds, bone, slot, key_bounds, frames, flags,
                    word_at, u16, {})
