"""Keys as a key-reducing exporter keeps them: the realistic profile's key frames.

A record's moving tracks are dense curves first (:func:`dense_curves`: every frame of each
track's pose spline); :func:`reduce_keys` then keeps, track by track, the frames where the
cubic through the keys kept so far misses the curve most, until the track has as many keys as
its drawn density asks. The bone's other axes pull its choice (a bone's axes are keyed
together, docs/REALISM.md), unless the track keys on its own: their mean miss at a frame
adds to the track's, a frame they already keep weighs more, and so does a posed frame.

All tracks of a record are reduced at once (numpy over a tracks x frames array), coarse to
fine: each round a track splits its segments between keys at their worst frame, the worst
segments first, as many as it still wants keys, so it takes a handful of rounds, not one per
key, and its keys spread over the clip before they crowd where it moves most. Only +, -, *,
/ and comparisons decide anything, so the frames do not depend on the platform's math library.
"""
from __future__ import annotations

import numpy as np

from ..evaluate import cubic_at, cubic_slope_at, hermite_cubic

__all__ = ["dense_curves", "reduce_keys"]

#: Weight of the bone's mean miss at a frame beside the track's own (so that a bone's axes,
#: even those with a key or two, pick the frames where the bone as a whole moves).
BONE_MISS = 1.0
#: How much more a posed frame weighs (an animator's keys survive the export).
POSE_KEYS = 0.3
#: Among frames that miss the curve equally (a flat stretch), the one farthest from a key wins.
_TIE = 1e-6


def dense_curves(knots: list[list[int]], values: list[list[float]], slopes: list[list[float]],
                 frame_count: int) -> tuple[np.ndarray, np.ndarray]:
    """(values, slopes per frame), each tracks x frames, of the C1 cubics through each track's
    ``knots`` (ascending, from 0 to frame_count - 1) with the given values and slopes per
    frame: the library's Hermite segment at every integer frame."""
    rows = len(knots)
    f = frame_count
    lengths = np.array([len(k) for k in knots], dtype=np.int64)
    first = np.r_[0, np.cumsum(lengths)[:-1]]
    row_of_knot = np.repeat(np.arange(rows, dtype=np.int64), lengths)
    knot = np.concatenate([np.asarray(k, dtype=np.int64) for k in knots])
    value = np.concatenate([np.asarray(v, dtype=np.float64) for v in values])
    slope = np.concatenate([np.asarray(s, dtype=np.float64) for s in slopes])
    frames = np.arange(f, dtype=np.int64)
    wanted = (np.arange(rows, dtype=np.int64)[:, None] * f + frames).ravel()
    seg = np.searchsorted(row_of_knot * f + knot, wanted, side="right") - 1
    row = wanted // f
    seg = np.clip(seg, first[row], first[row] + lengths[row] - 2)
    k0, k1 = knot[seg], knot[seg + 1]
    d = (k1 - k0).astype(np.float64)
    u = (wanted - row * f - k0) / d
    v0 = value[seg]
    c1, c2, c3 = hermite_cubic(value[seg + 1] - v0, slope[seg] * d, slope[seg + 1] * d)
    return (cubic_at(u, v0, c1, c2, c3).reshape(rows, f),
            (cubic_slope_at(u, c1, c2, c3) / d).reshape(rows, f))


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
                poses: np.ndarray | None = None) -> np.ndarray:
    """Which frames each track keys (tracks x frames, bool).

    Args:
        values, slopes: the dense curves (:func:`dense_curves`).
        inner_keys:     per track, the keys it wants between its first and last frame
                        (frames it is ``forced`` to key count towards them).
        forced:         frames a track must key (its code-0 runs), tracks x frames.
        bone_of_row:    a bone index per track, tracks of one bone in adjacent rows.
        bone_weight:    per track, how much more a frame weighs that its bone's other axes
                        already key (0: the track keys on its own).
        poses:          frames the animator posed (tracks x frames, bool): they weigh
                        POSE_KEYS times more, so keys fall on them rather than a frame beside.
    """
    rows, f = values.shape
    keys2 = forced.copy()
    keys2[:, 0] = keys2[:, -1] = True
    if f < 3 or rows == 0:
        return keys2
    span = values.max(axis=1) - values.min(axis=1)
    span[span <= 0] = 1.0
    inv_span = 1.0 / span
    have = keys2.sum(axis=1)
    need = np.minimum(np.maximum(inner_keys - (have - 2), 0), f - have)
    new_bone = np.r_[True, bone_of_row[1:] != bone_of_row[:-1]]
    bone_frame = ((np.cumsum(new_bone) - 1)[:, None] * f + np.arange(f)).ravel()  # a bone's frame
    bone_keys = np.zeros(int(bone_frame[-1]) + 1, dtype=bool)
    bone_keys[bone_frame[keys2.ravel()]] = True
    tie = _TIE / f
    bone_rows = np.repeat(np.diff(np.r_[np.flatnonzero(new_bone), rows]), f)  # per bone frame
    weight_on = np.repeat(bone_weight > 0, f)
    keys = keys2.ravel()  # a view: setting its frames sets keys2's
    curve, curve_slopes = values.ravel(), slopes.ravel()
    index = np.arange(rows * f)
    row_of = index // f
    inv_span = np.repeat(inv_span, f)
    weight = np.repeat(bone_weight, f)
    posed = 1.0 + POSE_KEYS * poses.ravel() if poses is not None else 1.0
    while need.any():
        fit, prev, gap = _fit(curve, curve_slopes, keys, index)
        into = index - prev
        middle = np.minimum(into, gap - into)  # frames to the nearer key
        miss = np.abs(curve - fit) * inv_span
        shared = (np.bincount(bone_frame, weights=miss) / bone_rows)[bone_frame]
        score = (miss + BONE_MISS * weight_on * shared + tie * middle) * \
            (1.0 + weight * bone_keys[bone_frame]) * posed
        score[keys] = -1.0
        starts = np.flatnonzero(keys)  # each key starts a segment, a row's are contiguous
        best = np.maximum.reduceat(score, starts)
        seg_row = row_of[starts]
        at_best = score == best[np.cumsum(keys) - 1]
        where = np.minimum.reduceat(np.where(at_best, index, rows * f), starts)
        # a track splits its segments worst first, as many as it still needs: coarse to fine,
        # a key in each stretch before a second in any (the game's keys spread so, REALISM.md)
        take = best > 0
        if (np.bincount(seg_row[take], minlength=rows) > need).any():
            order = np.lexsort((-best, seg_row))
            ranked = np.empty_like(order)
            ranked[order] = np.arange(len(order)) - np.searchsorted(seg_row[order], seg_row[order])
            take &= ranked < need[seg_row]
        taken = np.bincount(seg_row[take], minlength=rows)
        if not take.any():
            break
        added = where[take]
        keys[added] = True
        bone_keys[bone_frame[added]] = True
        need -= taken
    return keys2
