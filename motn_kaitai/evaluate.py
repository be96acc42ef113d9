"""Curve evaluation: every channel of a keyframed record at every integer frame.

Between keys k and k+1 (frames f0 < f1, values v0, v1, out-slope m0 of k,
in-slope m1 of k+1, slopes per second at 30 frames per second) the curve is
the cubic Hermite segment (docs/SEMANTICS.md; the memory-read trace of the game
playing A_WALK_L_02 in the shenmuedojo forum's "Shenmue Animation Debug Thread",
thread 3054, shows it fetching both tangents of the two bracketing keys)::

    d = f1 - f0,  u = (t - f0) / d
    value(t) = h00(u) v0 + h10(u) m0 d/30 + h01(u) v1 + h11(u) m1 d/30

Keys on the same frame are a step: at that frame the later key wins. After
the last key the value holds. At a key's frame the result is exactly the
stored value. All tracks of a record are evaluated together with a handful
of numpy operations (one ``searchsorted`` over every (track, frame) pair).
"""
from __future__ import annotations

from typing import Literal, Protocol, cast, get_args
from collections.abc import Sequence as Seq

import numpy as np

from .decode import KeyTable, key_slope_words, key_value_words
from .errors import MotnError
from .layout import (FIRST_ROTATION_SLOT, FPS, HALF_RULES, TWO_PI, HalfRule, RotationUnit,
                     half_to_float, rotation_scale)

__all__ = ["sample_record", "sample_many", "sample_table", "sample_tables", "record_table",
           "hermite_cubic", "cubic_at", "cubic_slope_at",
           "CODE0_RULES", "METHODS", "MAX_SAMPLE_VALUES", "FPS", "Code0Rule", "Method"]

#: What a code-0 key (no words stored) means when evaluating:
#: ``"zero"``: a key of value 0 with flat tangents (the best-supported reading,
#: docs/SEMANTICS.md, and what DashGL's Tool-ShenmueMotn and ShenmueDK do);
#: ``"skip"``: not a key at all: the curve runs between the neighbouring valued
#: keys and holds the nearest one before the first / after the last (a track
#: with no valued key is 0). Use it to test the "channel not driven" reading.
Code0Rule = Literal["zero", "skip"]
CODE0_RULES: tuple[Code0Rule, ...] = get_args(Code0Rule)
#: How keys are joined: cubic Hermite with the stored slopes, or straight lines.
Method = Literal["hermite", "linear"]
METHODS: tuple[Method, ...] = get_args(Method)
#: Most values one sample() returns (64 MiB of float64): frame and track counts come from
#: the file, so a few hostile bytes must not ask for gigabytes.
MAX_SAMPLE_VALUES = 1 << 23
#: (track, frame) pairs evaluated at once; bounds the temporaries.
_CHUNK_VALUES = 1 << 16
#: Frames per pass of the segment-wise (fast) path; bounds its temporaries (4 MiB arrays).
_FAST_CHUNK = 1 << 19


def hermite_cubic(dv, m0, m1):
    """The cubic Hermite segment as a polynomial in u = (t - f0) / d: the coefficients
    (c1, c2, c3) of ``v0 + c1 u + c2 u^2 + c3 u^3`` from the value change ``dv = v1 - v0``
    and the end slopes scaled to the segment (``m0 = slope_out0 * d``, ``m1 = slope_in1 * d``,
    slopes per frame). The one home of the formula: the library's evaluation and the
    realistic generator both use it (numpy arrays or floats)."""
    return m0, 3 * dv - 2 * m0 - m1, m0 + m1 - 2 * dv


def cubic_at(u, v0, c1, c2, c3):
    """The segment's value at ``u`` (Horner: exactly ``v0`` at u = 0)."""
    return ((c3 * u + c2) * u + c1) * u + v0


def cubic_slope_at(u, c1, c2, c3):
    """d value / d u at ``u`` (divide by the segment's frames for a slope per frame)."""
    return (3 * c3 * u + 2 * c2) * u + c1


class Sampleable(Protocol):
    """What evaluation needs of a record (:class:`motn_kaitai.model.Record` is one)."""

    @property
    def kind(self) -> str: ...

    @property
    def frame_count(self) -> int: ...

    @property
    def key_table(self) -> KeyTable: ...


def record_table(record: Sampleable) -> KeyTable:
    """The record's key table (:attr:`motn_kaitai.model.Record.key_table`): the decoded
    one while its tracks are untouched, else gathered afresh from its tracks."""
    return record.key_table


def sample_record(record: Sampleable, *, code0: Code0Rule = "zero", unit: RotationUnit = "rad",
                  method: Method = "hermite", half: HalfRule = "ieee") -> np.ndarray:
    """Evaluate every track of a keyframed record at frames 0 .. frame_count-1.

    Returns a float64 array (n_tracks, frame_count), rows in track order;
    positions in metres, rotations in ``unit`` ("rad", "deg" or "rev").
    ``half`` is the binary16 decoding of the words: ``"ieee"`` (IEEE 754) or
    ``"game"`` (the game's bit shift; it differs on subnormal and Inf/NaN words only,
    docs/SEMANTICS.md "Half floats").
    Raises MotnError if the record is damaged, ValueError for a
    non-keyframed record.
    """
    if record.kind != "keyframed":
        raise ValueError(f"sample() evaluates keyframed records; this one is {record.kind}")
    return sample_table(record.key_table, record.frame_count, code0=code0, unit=unit,
                        method=method, half=half)


def sample_many(records: Seq[Sampleable], *, code0: Code0Rule = "zero", unit: RotationUnit = "rad",
                method: Method = "hermite", half: HalfRule = "ieee") -> list[np.ndarray]:
    """:func:`sample_record` for many keyframed records in one vectorized pass
    (the same results; much faster than a loop for a whole file)."""
    return sample_tables([r.key_table for r in records], [r.frame_count for r in records],
                         code0=code0, unit=unit, method=method, half=half)


def sample_tables(tables: list[KeyTable], frame_counts: list[int], *, code0: Code0Rule = "zero",
                  unit: RotationUnit = "rad", method: Method = "hermite",
                  half: HalfRule = "ieee") -> list[np.ndarray]:
    """:func:`sample_table` for many tables at once.

    Per segment the cubic's coefficients are computed once, then expanded to
    every frame the segment covers with ``np.repeat`` (no search per frame).
    Tables whose frames are not well formed (first key at 0, last at
    frame_count - 1, never decreasing), the ``"skip"`` code-0 rule and the
    ``"game"`` binary16 rule take the general path.
    """
    _check_options(code0, unit, method, half)
    fcs = [max(int(fc), 0) for fc in frame_counts]
    for t, fc in zip(tables, fcs):
        _check_size(t.n_tracks, fc, t.start)
    out: list[np.ndarray | None] = [None] * len(tables)
    idx = []
    for i, (t, fc) in enumerate(zip(tables, fcs)):
        if (code0 != "zero" or half != "ieee" or fc == 0 or t.n_tracks == 0
                or len(t.frames) != t.key_offsets[-1]
                or (t.key_offsets[1:] <= t.key_offsets[:-1]).any()):  # a track with no keys
            out[i] = _sample_general(t, fc, code0, unit, method, half)
        else:
            idx.append(i)
    if idx:
        chosen = [tables[i] for i in idx]
        keys = _Segments.of(chosen, [fcs[i] for i in idx])
        bad = keys.malformed_tables()
        if bad:  # frames not well formed: those tables take the general path
            for j in bad:
                out[idx[j]] = _sample_general(chosen[j], fcs[idx[j]], code0, unit, method, half)
            good = [i for j, i in enumerate(idx) if j not in bad]
            rest = sample_tables([tables[i] for i in good], [fcs[i] for i in good], code0=code0,
                                 unit=unit, method=method) if good else []
            for i, x in zip(good, rest):
                out[i] = x
        else:
            acc = keys.expand(*keys.cubics(chosen, rotation_scale(unit), method))
            pos = 0
            for i in idx:
                size = tables[i].n_tracks * fcs[i]
                out[i] = acc[pos:pos + size].reshape(tables[i].n_tracks, fcs[i])
                pos += size
    return cast("list[np.ndarray]", out)  # every entry is set above


def _check_size(n_tracks: int, frame_count: int, offset: int | None) -> None:
    """Frame and track counts come from the file: refuse a result too large to allocate."""
    if n_tracks * frame_count > MAX_SAMPLE_VALUES:
        raise MotnError(f"sampling {n_tracks} tracks at {frame_count} frames would make "
                        f"{n_tracks * frame_count:,} values, more than the {MAX_SAMPLE_VALUES:,} "
                        f"this allows (the retail file's largest record needs 25,830)",
                        offset=offset, field="record.frame_info")


class _Segments:
    """The keys of many tables back to back, as segments: key k runs to key k+1 of its
    track over ``d[k]`` frames (the last key of a track covers its own frame only)."""

    def __init__(self, frames: np.ndarray, n_keys: np.ndarray, keys_per_table: np.ndarray,
                 fc_of_key: np.ndarray) -> None:
        n = len(frames)
        self.frames, self.n_keys, self.keys_per_table, self.fc_of_key = \
            frames, n_keys, keys_per_table, fc_of_key
        ends = np.cumsum(n_keys) - 1
        self.is_last = np.zeros(n, dtype=bool)
        self.is_last[ends] = True
        self.is_first = np.zeros(n, dtype=bool)
        self.is_first[ends - n_keys + 1] = True
        self.nxt = np.minimum(np.arange(1, n + 1), n - 1)
        self.d = np.where(self.is_last, 0, frames[self.nxt] - frames)
        #: Keys that start a segment of at least one frame (the cubics and their expansion).
        self.seg = ~self.is_last & (self.d > 0)

    @classmethod
    def of(cls, tables: list[KeyTable], frame_counts: list[int]) -> _Segments:
        keys_per_table = np.array([len(t.frames) for t in tables])
        if len(tables) == 1:  # one table (Sequence.sample): its arrays as they are
            ko = tables[0].key_offsets
            return cls(tables[0].frames.astype(np.int64, copy=False), ko[1:] - ko[:-1],
                       keys_per_table, np.int64(frame_counts[0]))
        return cls(np.concatenate([t.frames for t in tables]).astype(np.int64),
                   np.concatenate([np.diff(t.key_offsets) for t in tables]), keys_per_table,
                   np.repeat(np.array(frame_counts), keys_per_table))

    def malformed_tables(self) -> set[int]:
        """Tables whose tracks do not start at 0, end at frame_count - 1 and never go back."""
        bad_key = (self.is_first & (self.frames != 0)) \
            | (self.is_last & (self.frames != self.fc_of_key - 1)) | (self.d < 0)
        if not bad_key.any():
            return set()
        table_of_key = np.repeat(np.arange(len(self.keys_per_table)), self.keys_per_table)
        return set(table_of_key[bad_key].tolist())

    def cubics(self, tables: list[KeyTable], scale: float, method: str
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per segment the cubic's coefficients (v0, c1, c2, c3) in u = (t - f0) / d."""
        cat = np.concatenate if len(tables) > 1 else (lambda arrays: arrays[0])
        n = len(self.frames)
        if scale == TWO_PI:  # radians: the tables' own values and slopes (the same arithmetic)
            values = cat([t.values() for t in tables])
            s_in, s_out = (cat([t.slopes()[side] for t in tables]) for side in (0, 1))
        else:
            flags = cat([t.flags for t in tables])
            words = cat([t.words for t in tables])
            word_offsets = np.zeros(n + 1, dtype=np.int64)
            np.cumsum(flags, out=word_offsets[1:])
            rot_track = cat([t.slot >= FIRST_ROTATION_SLOT for t in tables])
            key_scale = np.repeat(np.where(rot_track, scale, 1.0), self.n_keys)
            values = half_to_float(key_value_words(flags, word_offsets, words)) * key_scale
            s_in_w, s_out_w = key_slope_words(flags, word_offsets, words)
            s_in = half_to_float(s_in_w) * key_scale
            s_out = half_to_float(s_out_w) * key_scale
        d, nxt, seg = self.d, self.nxt, self.seg
        dv = np.where(seg, values[nxt] - values, 0.0)
        if method == "linear":
            return values, dv, np.zeros(n), np.zeros(n)
        m0 = np.where(seg, s_out * d / FPS, 0.0)
        m1 = np.where(seg, s_in[nxt] * d / FPS, 0.0)
        c1, c2, c3 = hermite_cubic(dv, m0, m1)
        return values, c1, c2, c3

    def expand(self, values: np.ndarray, c1: np.ndarray, c2: np.ndarray, c3: np.ndarray
               ) -> np.ndarray:
        """Every segment's cubic at each frame it covers, all tracks back to back."""
        n = len(self.frames)
        d, seg = self.d, self.seg
        counts = np.where(self.is_last, 1, d)
        inv_d = np.where(seg, 1.0 / np.where(d > 0, d, 1), 0.0)
        q_end = np.cumsum(counts)
        q_start = q_end - counts
        total = int(q_end[-1]) if n else 0
        acc = np.empty(total)
        # Whole segments at a time, about _FAST_CHUNK frames per pass, so the temporaries stay
        # a few chunk-sized arrays however large the output.
        cuts = [0, n] if total <= _FAST_CHUNK else \
            [0] + np.searchsorted(q_end, np.arange(_FAST_CHUNK, total, _FAST_CHUNK)).tolist() + [n]
        for s0, s1 in zip(cuts, cuts[1:]):
            if s1 <= s0:
                continue
            cnt = counts[s0:s1]
            q0, q1 = int(q_start[s0]), int(q_end[s1 - 1])
            # u = (frame - f0) / d per frame; cubic_at's Horner, in place (no temporaries).
            u = np.arange(q0, q1, dtype=np.float64)
            u -= q_start[s0:s1].astype(np.float64).repeat(cnt)
            u *= inv_d[s0:s1].repeat(cnt)
            a = c3[s0:s1].repeat(cnt)
            a *= u
            a += c2[s0:s1].repeat(cnt)
            a *= u
            a += c1[s0:s1].repeat(cnt)
            a *= u
            a += values[s0:s1].repeat(cnt)
            acc[q0:q1] = a
        return acc


def _check_options(code0: str, unit: str, method: str, half: str = "ieee") -> None:
    if half not in HALF_RULES:
        raise ValueError(f"half must be one of {HALF_RULES}, not {half!r}")
    if code0 not in CODE0_RULES:
        raise ValueError(f"code0 must be one of {CODE0_RULES}, not {code0!r}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, not {method!r}")
    rotation_scale(unit)


def sample_table(table: KeyTable, frame_count: int, *, code0: Code0Rule = "zero", unit: RotationUnit = "rad",
                 method: Method = "hermite", half: HalfRule = "ieee") -> np.ndarray:
    """:func:`sample_record` on a :class:`KeyTable`."""
    return sample_tables([table], [frame_count], code0=code0, unit=unit, method=method,
                         half=half)[0]


def _sample_general(table: KeyTable, frame_count: int, code0: str, unit: str,
                    method: str, half: HalfRule = "ieee") -> np.ndarray:
    """Any table (frames in any order, any code-0 rule): one searchsorted over (track, frame)."""
    scale = rotation_scale(unit)
    n_tracks = table.n_tracks
    fc = max(int(frame_count), 0)
    _check_size(n_tracks, fc, None)
    out = np.zeros((n_tracks, fc))
    if n_tracks == 0 or fc == 0:
        return out
    flags = table.flags
    frames = table.frames.astype(np.int64)
    values = half_to_float(key_value_words(flags, table.word_offsets, table.words), half)
    s_in_w, s_out_w = key_slope_words(flags, table.word_offsets, table.words)
    s_in, s_out = half_to_float(s_in_w, half), half_to_float(s_out_w, half)
    key_offsets = table.key_offsets
    if code0 == "skip":
        keep = flags != 0
        kept = np.zeros(len(flags) + 1, dtype=np.int64)
        np.cumsum(keep, out=kept[1:])
        key_offsets = kept[key_offsets]
        frames, values, s_in, s_out = frames[keep], values[keep], s_in[keep], s_out[keep]
    n_keys = np.diff(key_offsets)
    track_of_key = np.repeat(np.arange(n_tracks, dtype=np.int64), n_keys)
    # Frames are <= fc - 1 (the spec checks it); clip anyway so tracks never mix.
    stride = fc + 1
    combined = track_of_key * stride + np.clip(frames, 0, fc - 1)
    if len(combined) > 1 and np.any(combined[1:] < combined[:-1]):
        # Decreasing frames (the spec does not forbid them): evaluate keys in frame order.
        order = np.argsort(combined, kind="stable")
        combined, frames, values, s_in, s_out = (combined[order], frames[order], values[order],
                                                 s_in[order], s_out[order])
    if len(values) == 0:
        return out
    # Evaluate a bounded number of (track, frame) pairs at a time: the temporaries are
    # a dozen arrays of that size, so memory stays near the output's own size.
    rows = max(1, _CHUNK_VALUES // fc)
    for t0 in range(0, n_tracks, rows):
        t1 = min(n_tracks, t0 + rows)
        out[t0:t1] = _sample_rows(t0, t1, fc, stride, key_offsets, combined, frames, values,
                                  s_in, s_out, method)
    if scale != 1.0:
        out[table.slot >= FIRST_ROTATION_SLOT] *= scale
    return out


def _sample_rows(t0: int, t1: int, fc: int, stride: int, key_offsets: np.ndarray,
                 combined: np.ndarray, frames: np.ndarray, values: np.ndarray, s_in: np.ndarray,
                 s_out: np.ndarray, method: str) -> np.ndarray:
    """Rows ``t0:t1`` of :func:`sample_table`'s result (before the rotation unit scale)."""
    n_rows = t1 - t0
    t = np.arange(fc, dtype=np.int64)
    query = (np.arange(t0, t1, dtype=np.int64)[:, None] * stride + t).ravel()
    first = np.repeat(key_offsets[t0:t1], fc)
    last = np.repeat(key_offsets[t0 + 1:t1 + 1], fc) - 1
    empty = last < first
    k = np.clip(np.searchsorted(combined, query, side="right") - 1, first, np.maximum(last, first))
    k1 = np.minimum(k + 1, np.maximum(last, first))
    k = np.minimum(k, len(values) - 1)
    k1 = np.minimum(k1, len(values) - 1)
    tt = np.tile(t, n_rows).astype(np.float64)
    f0 = frames[k].astype(np.float64)
    f1 = frames[k1].astype(np.float64)
    v0, v1 = values[k], values[k1]
    d = f1 - f0
    inside = (k < last) & (d > 0) & (tt > f0)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = np.where(inside, (tt - f0) / np.where(d > 0, d, 1.0), 0.0)
    if method == "linear":
        curve = v0 + (v1 - v0) * u
    else:
        curve = cubic_at(u, v0, *hermite_cubic(v1 - v0, s_out[k] * d / FPS, s_in[k1] * d / FPS))
    result = np.where(inside, curve, v0)
    result[empty] = 0.0
    return result.reshape(n_rows, fc)
