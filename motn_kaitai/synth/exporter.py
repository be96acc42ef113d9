"""Keys as a key-reducing exporter keeps them: the realistic profile's key frames.

A record's moving tracks are dense curves first
(:func:`~motn_kaitai.synth.motion.dense_curves`: every frame of each track's pose spline);
:func:`reduce_keys` then keeps, track by track, the frames where the
cubic through the keys kept so far misses the curve most, until the track has as many keys as
its drawn density asks. The bone's other axes pull its choice (a bone's axes are keyed
together, docs/REALISM.md), unless the track keys on its own: their mean miss at a frame
adds to the track's, and a frame they already keep weighs more. A bone keyed as one
(``together``) keys all its moving axes on the frames their mean miss chooses.

All tracks of a record are reduced at once (numpy over a tracks x frames array), coarse to
fine: each round a track splits its segments between keys at their worst frame, the worst
segments first, as many as it still wants keys, so it takes a handful of rounds, not one per
key, and its keys spread over the clip before they crowd where it moves most. Only +, -, *,
/ and comparisons decide anything, so the frames do not depend on the platform's math library.
"""
from __future__ import annotations

import numpy as np

from ..evaluate import cubic_at, hermite_cubic

__all__ = ["reduce_keys"]

#: Weight of the bone's mean miss at a frame beside the track's own (so that a bone's axes,
#: even those with a key or two, pick the frames where the bone as a whole moves).
BONE_MISS = 1.0
#: How much more a frame weighs that some track of the record already keys (the game's
#: records key many tracks on the same frames: schedule concurrency, docs/REALISM.md).
RECORD_KEYS = 0.3
#: Among frames that miss the curve equally (a flat stretch), the one farthest from a key wins.
_TIE = 1e-6


def _fit(values: np.ndarray, slopes: np.ndarray, keys: np.ndarray, index: np.ndarray
         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The cubic through the keys (the curve's value and slope there) at every frame, and the
    previous and next key of every frame, all flattened: every row starts and ends with a
    key, so the running max/min of key positions never crosses from one row to the next."""
    prev = np.maximum.accumulate(np.where(keys, index, 0))
    nxt = np.minimum.accumulate(np.where(keys, index, len(index))[::-1])[::-1]
    gap = nxt - prev
    d = np.maximum(gap, 1).astype(np.float64)
    v0 = values[prev]
    c1, c2, c3 = hermite_cubic(values[nxt] - v0, slopes[prev] * d, slopes[nxt] * d)
    return cubic_at((index - prev) / d, v0, c1, c2, c3), prev, gap


def reduce_keys(values: np.ndarray, slopes: np.ndarray, inner_keys: np.ndarray,
                forced: np.ndarray, bone_of_row: np.ndarray, bone_weight: np.ndarray,
                together: np.ndarray) -> np.ndarray:
    """Which frames each track keys (tracks x frames, bool).

    Args:
        values, slopes: the dense curves (:func:`~motn_kaitai.synth.motion.dense_curves`).
        inner_keys:     per track, the keys it wants between its first and last frame
                        (frames it is ``forced`` to key count towards them).
        forced:         frames a track must key (its code-0 runs), tracks x frames.
        bone_of_row:    a bone index per track, tracks of one bone in adjacent rows.
        bone_weight:    per track, how much more a frame weighs that its bone's other axes
                        already key (0: the track keys on its own).
        together:       per track, True where its bone keys all such axes on the same frames
                        (the bone's mean miss chooses them, as many as those axes want on
                        average).
    """
    rows, f = values.shape
    keep = forced.copy()
    keep[:, 0] = keep[:, -1] = True
    if f < 3 or rows == 0:
        return keep
    span = values.max(axis=1) - values.min(axis=1)
    span[span <= 0] = 1.0
    inv_span = 1.0 / span
    have = keep.sum(axis=1)
    need = np.minimum(np.maximum(inner_keys - (have - 2), 0), f - have)
    new_bone = np.r_[True, bone_of_row[1:] != bone_of_row[:-1]]
    bone_index = np.cumsum(new_bone) - 1
    any_together = bool(together.any())
    if any_together:  # a bone keyed as one: its axes want the same number of keys
        n_together = np.bincount(bone_index, weights=together)
        mean_need = np.bincount(bone_index, weights=need * together) / np.maximum(n_together, 1)
        need = np.where(together, (mean_need[bone_index] + 0.5).astype(np.int64), need)
        need = np.minimum(need, f - have)
    bone_frame = (bone_index[:, None] * f + np.arange(f)).ravel()  # a bone's frame
    bone_keys = np.zeros(int(bone_frame[-1]) + 1, dtype=bool)
    bone_keys[bone_frame[keep.ravel()]] = True
    tie = _TIE / f
    bone_rows = np.repeat(np.diff(np.r_[np.flatnonzero(new_bone), rows]), f)  # per bone frame
    weight_on = np.repeat(bone_weight > 0, f)
    keys = keep.ravel()  # a view: setting its frames sets keep's
    curve, curve_slopes = values.ravel(), slopes.ravel()
    index = np.arange(rows * f)
    row_of = index // f
    inv_span = np.repeat(inv_span, f)
    weight = np.repeat(bone_weight, f)
    joined = np.repeat(together, f)
    together_frame = bone_frame * 2 + joined  # a bone's frame among its together rows
    n_joined = np.bincount(together_frame, minlength=2 * (int(bone_frame[-1]) + 1))
    record_keys = keep.any(axis=0)  # frames some track of the record keys
    frame_of = index % f
    while need.any():
        fit, prev, gap = _fit(curve, curve_slopes, keys, index)
        into = index - prev
        middle = np.minimum(into, gap - into)  # frames to the nearer key
        miss = np.abs(curve - fit) * inv_span
        shared = (np.bincount(bone_frame, weights=miss) / bone_rows)[bone_frame]
        score = (miss + BONE_MISS * weight_on * shared + tie * middle) * \
            (1.0 + weight * bone_keys[bone_frame]) * (1.0 + RECORD_KEYS * record_keys[frame_of])
        if any_together:  # together rows score alike: their mean, so they pick alike
            mean = np.bincount(together_frame, weights=score,
                               minlength=len(n_joined)) / np.maximum(n_joined, 1)
            score = np.where(joined, mean[together_frame], score)
        score[keys] = -1.0
        added, seg_row = _splits(score, keys, index, row_of, need)
        if not len(added):
            break
        keys[added] = True
        bone_keys[bone_frame[added]] = True
        record_keys[frame_of[added]] = True
        need -= np.bincount(seg_row, minlength=rows)
    return keep


def _splits(score: np.ndarray, keys: np.ndarray, index: np.ndarray, row_of: np.ndarray,
            need: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The frames this round adds (each segment's best frame, its segments worst first, as
    many as its track still needs), and the track of each."""
    rows = len(need)
    starts = np.flatnonzero(keys)  # each key starts a segment, a row's are contiguous
    best = np.maximum.reduceat(score, starts)
    seg_row = row_of[starts]
    at_best = score == best[np.cumsum(keys) - 1]
    where = np.minimum.reduceat(np.where(at_best, index, len(index)), starts)
    # coarse to fine: a key in each stretch before a second in any (the game's keys spread
    # so, REALISM.md)
    take = best > 0
    if (np.bincount(seg_row[take], minlength=rows) > need).any():
        order = np.lexsort((-best, seg_row))
        ranked = np.empty_like(order)
        ranked[order] = np.arange(len(order)) - np.searchsorted(seg_row[order], seg_row[order])
        take &= ranked < need[seg_row]
    return where[take], seg_row[take]
