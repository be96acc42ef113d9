"""A two-sample test of realism: can a classifier tell a file's keyframed records from another's?

    from motn_kaitai.synth import realism
    real = realism.features(load("motion.bin"))          # numbers only: per record, per track
    fake = realism.features(generate(1, profile="realistic", target_size=1_826_800))
    realism.two_sample_auc(real.records, fake.records, real.record_groups, fake.record_groups)

The features are statistics of the curves and keys, never the curves themselves: key timing
(density, spacing, bursts), key schedules shared with the bone's other axes and with the rest of
the record, curve texture (holds, energy above 3 Hz, roughness, extrema, returns to the start
value, easing at the ends), slopes (codes, code-3 in/out, stored slope against the curve, by
the curve's range and by the slope),
correlation with the bone's other axes and with the mirrored limb, and per record the
composition (unused, constant and moving tracks, keys per frame, code shares) with the spread of
its tracks' figures. ``tools/realism`` prints the table that docs/REALISM.md quotes.

The classifier (scikit-learn's histogram gradient boosting, the ``realism`` extra) is trained
with cross-validation grouped by record: a group is a record with every record named by a
mirrored ``_L``/``_R`` or alias name of it, so a motion and its mirror never sit on both sides
of a split. A track inherits its record's group.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..bones import MIRRORED_BONES
from ..evaluate import sample_many
from ..model import MotnFile, Record

__all__ = ["Features", "features", "two_sample_auc", "split_halves", "TRACK_FEATURES",
           "RECORD_FEATURES"]

#: Frames per second of the game's curves: energy "above 3 Hz" is per this rate.
FPS = 30.0
#: A frame "holds" when it moves less than this share of its track's range.
HOLD_SHARE = 0.005

#: Per moving track, in column order.
TRACK_FEATURES = (
    "slot", "log_frames", "keys_per_frame", "gap_cv", "gap_min_share", "gap_max_share",
    "shared_with_bone", "shared_with_record", "hold_share", "longest_hold", "energy_3hz",
    "end_return", "start_ease", "end_ease", "roughness", "extrema_per_frame", "code1_share",
    "code3_share", "first_code", "last_code", "code3_log_out_in", "keys_at_extrema",
    "slope_error", "peak_position", "step_kurtosis", "bone_correlation", "mirror_correlation",
    "log_range", "key_curve_gap",
)
#: Spread of these track features is summarised per record (quartiles).
_SPREAD = ("keys_per_frame", "gap_cv", "shared_with_bone", "hold_share", "energy_3hz",
           "end_return", "roughness", "bone_correlation", "slope_error", "code3_share")
#: Per record, in column order.
RECORD_FEATURES = (
    "log_frames", "log_tracks", "unused_share", "constant_share", "moving_share",
    "keys_per_frame", "code1_share", "code3_share", "schedule_concurrency", "moving_bones_share",
    "mirror_correlation",
) + tuple(f"{name}_{q}" for name in _SPREAD for q in ("q25", "q50", "q75"))


@dataclass
class Features:
    """The feature rows of one file's keyframed records (numbers only)."""

    records: np.ndarray                     #: (n_records, len(RECORD_FEATURES))
    tracks: np.ndarray                      #: (n_moving_tracks, len(TRACK_FEATURES))
    record_groups: np.ndarray               #: group id of each record row
    track_groups: np.ndarray                #: group id (of its record) of each track row
    names: list[str] = field(default_factory=list)   #: a name of each record row


_MIRROR = re.compile(r"(?<![A-Z])[LR](?=_|$|[0-9])")


def _groups(motn: MotnFile) -> tuple[list[Record], list[int], list[str]]:
    """Distinct keyframed records the table names, a group id each (mirrored and alias names
    joined), and a name each."""
    parent: dict[int, int] = {}

    def find(i: int) -> int:
        while parent.setdefault(i, i) != i:
            i = parent[i]
        return i

    by_id: dict[int, Record] = {}
    first_name: dict[int, str] = {}
    by_stem: dict[str, int] = {}
    for seq in motn.sequences:
        rec = seq.record
        if rec.kind != "keyframed":
            continue
        by_id.setdefault(id(rec), rec)
        first_name.setdefault(id(rec), seq.name)
        stem = _MIRROR.sub("*", seq.name)  # A_WALK_L_02 and A_WALK_R_02 share a stem
        other = by_stem.setdefault(stem, id(rec))
        parent[find(id(rec))] = find(other)
    ids = list(by_id)
    roots = {r: k for k, r in enumerate(dict.fromkeys(find(i) for i in ids))}
    return [by_id[i] for i in ids], [roots[find(i)] for i in ids], [first_name[i] for i in ids]


def features(motn: MotnFile, *, limit: int | None = None, seed: int = 0) -> Features:
    """Feature rows of the keyframed records of ``motn`` (at most ``limit`` records, drawn
    at random with ``seed``: a quick sample for tests)."""
    records, groups, names = _groups(motn)
    order = np.arange(len(records))
    if limit is not None and limit < len(records):
        order = np.sort(np.random.default_rng(seed).choice(len(records), limit, replace=False))
    chosen = [records[i] for i in order]
    with np.errstate(all="ignore"):
        curves = sample_many(chosen)
    rec_rows: list[list[float]] = []
    track_rows: list[list[float]] = []
    track_groups: list[int] = []
    for i, rec, values in zip(order, chosen, curves):
        rows = _track_rows(rec, values)
        rec_rows.append(_record_row(rec, values, rows))
        track_rows.extend(r for r in rows if r is not None)
        track_groups.extend([groups[i]] * sum(r is not None for r in rows))
    width = len(TRACK_FEATURES)
    return Features(records=np.asarray(rec_rows, dtype=np.float64),
                    tracks=np.asarray(track_rows, dtype=np.float64).reshape(-1, width),
                    record_groups=np.asarray([groups[i] for i in order]),
                    track_groups=np.asarray(track_groups, dtype=np.int64),
                    names=[names[i] for i in order])


# --------------------------------------------------------------------------- tracks

def _corr(a: np.ndarray, b: np.ndarray) -> float:
    sa, sb = a.std(), b.std()
    if sa <= 0 or sb <= 0:
        return 0.0
    return float(abs(np.mean((a - a.mean()) * (b - b.mean())) / (sa * sb)))


def _longest_run(mask: np.ndarray) -> int:
    """Length of the longest run of True in ``mask``."""
    if not mask.any():
        return 0
    edges = np.diff(np.r_[0, mask.astype(np.int8), 0])
    return int((np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1)).max())


def _energy_above(row: np.ndarray, hz: float) -> float:
    """Share of the detrended curve's spectral energy above ``hz`` (frames at FPS)."""
    n = len(row)
    if n < 8:
        return 0.0
    line = row[0] + (row[-1] - row[0]) * np.arange(n) / (n - 1)
    power = np.abs(np.fft.rfft(row - line)) ** 2
    freqs = np.fft.rfftfreq(n, 1.0 / FPS)
    total = power[1:].sum()
    return float(power[freqs > hz].sum() / total) if total > 0 else 0.0


def _track_rows(rec: Record, values: np.ndarray) -> list[list[float] | None]:
    """One feature row per moving track of ``rec`` (None for unused or constant tracks)."""
    tracks = rec.tracks
    fc = rec.frame_count
    inner = [set(np.asarray(t.frames, dtype=np.int64)[1:-1].tolist()) for t in tracks]
    moving = [bool(np.ptp(values[i]) > 1e-9) if fc > 1 else False for i in range(len(tracks))]
    by_bone: dict[tuple[int, str], list[int]] = {}
    for i, t in enumerate(tracks):
        by_bone.setdefault((t.bone_id, t.channel), []).append(i)
    slot_of = {(t.bone_id, t.channel, t.axis): i for i, t in enumerate(tracks)}
    counts = np.zeros(max(fc, 1), dtype=np.int64)
    for i, s in enumerate(inner):
        if moving[i] and s:
            counts[list(s)] += 1
    rows: list[list[float] | None] = []
    for i, t in enumerate(tracks):
        if not moving[i]:
            rows.append(None)
            continue
        siblings = [j for j in by_bone[(t.bone_id, t.channel)] if j != i and moving[j]]
        mirror = slot_of.get((MIRRORED_BONES.get(t.bone_id, -1), t.channel, t.axis))
        rows.append(_track_row(t, values[i], fc, inner, i, siblings, counts,
                               values[mirror] if mirror is not None and moving[mirror] else None,
                               values))
    return rows


def _track_row(t, row: np.ndarray, fc: int, inner: list[set[int]], i: int, siblings: list[int],
               counts: np.ndarray, mirror_row: np.ndarray | None, values: np.ndarray
               ) -> list[float]:
    frames = np.asarray(t.frames, dtype=np.int64)
    flags = np.asarray(t.flags, dtype=np.int64)
    span = float(np.ptp(row))
    gaps = np.diff(frames)
    gaps = gaps[gaps > 0]
    if not len(gaps):
        gaps = np.array([fc], dtype=np.int64)
    mean_gap = float(gaps.mean())
    own = inner[i]
    sib_frames = set().union(*(inner[j] for j in siblings)) if siblings else set()
    shared_bone = len(own & sib_frames) / len(own) if own else 0.0
    shared_rec = (float(np.mean([counts[f] > 1 for f in own])) if own else 0.0)
    step = np.diff(row)
    hold = np.abs(step) < HOLD_SHARE * span
    d2 = np.diff(step)
    mean_step = np.abs(step).mean() if len(step) else 0.0
    extrema = int(np.sum(step[1:] * step[:-1] < 0)) if len(step) > 1 else 0
    codes_inner = flags[1:-1]
    s_in = np.asarray(t.slope_in, dtype=np.float64)
    s_out = np.asarray(t.slope_out, dtype=np.float64)
    three = (flags == 3) & (np.abs(s_in) > 1e-9) & (np.abs(s_out) > 1e-9)
    ratio = float(np.median(np.log(np.abs(s_out[three]) / np.abs(s_in[three])))) if three.any() else 0.0
    key_vals = row[np.clip(frames, 0, fc - 1)]
    at_ext = 0.0
    if len(frames) > 2:
        at_ext = float(np.mean((key_vals[1:-1] - key_vals[:-2]) * (key_vals[2:] - key_vals[1:-1]) <= 0))
    grad = np.gradient(row) if len(row) > 1 else np.zeros(1)
    two = (flags >= 2) & (frames > 0) & (frames < fc - 1)
    slope_err = 0.0
    if two.any():
        slope_err = float(np.median(np.abs(s_in[two] / FPS - grad[frames[two]])) / span)
    # the stored slope against the curve's central difference, relative to the slope: keys
    # sampled from a curve agree with it, keys with tangents of their own less so
    agree = two & (np.abs(s_in) > 1e-9)
    key_gap = -1.0
    if agree.any():
        at, stored = frames[agree], s_in[agree] / FPS
        central = (row[at + 1] - row[at - 1]) / 2
        key_gap = float(np.median(np.abs(central - stored) / np.abs(stored)))
    centred = step - step.mean() if len(step) else step
    var = float(np.mean(centred ** 2)) if len(step) > 3 else 0.0
    kurt = float(np.mean(centred ** 4) / var ** 2) if var > 0 else 0.0  # bursts of motion
    bone_corr = max((_corr(row, values[j]) for j in siblings), default=0.0)
    return [
        float(_slot(t)), float(np.log(fc)), len(frames) / fc, float(gaps.std() / mean_gap),
        float(gaps.min() / mean_gap), float(gaps.max() / fc),
        shared_bone, shared_rec, float(hold.mean()), _longest_run(hold) / fc, _energy_above(row, 3.0),
        abs(row[-1] - row[0]) / span, abs(row[1] - row[0]) / (mean_step or 1.0),
        abs(row[-1] - row[-2]) / (mean_step or 1.0), float(np.abs(d2).sum() / (np.abs(step).sum() or 1.0)),
        extrema / fc, float(np.mean(codes_inner == 1)) if len(codes_inner) else 0.0,
        float(np.mean(codes_inner == 3)) if len(codes_inner) else 0.0, float(flags[0]), float(flags[-1]),
        ratio, at_ext, slope_err, float(np.argmax(np.abs(row - row[0])) / fc), kurt, bone_corr,
        _corr(row, mirror_row) if mirror_row is not None else -1.0, float(np.log(span)),
        key_gap,
    ]


def _slot(t) -> int:
    return (0 if t.channel == "pos" else 3) + "xyz".index(t.axis)


# --------------------------------------------------------------------------- records

def _record_row(rec: Record, values: np.ndarray, rows: list[list[float] | None]) -> list[float]:
    tracks = rec.tracks
    fc = rec.frame_count
    n = max(len(tracks), 1)
    unused = sum(bool(np.all(np.asarray(t.flags) == 0)) for t in tracks)
    moving = [r for r in rows if r is not None]
    constant = len(tracks) - unused - len(moving)
    flags = np.concatenate([np.asarray(t.flags) for t in tracks]) if tracks else np.zeros(0)
    keys = len(flags)
    counts: dict[int, int] = {}
    for t, r in zip(tracks, rows):
        if r is not None:
            for f in np.asarray(t.frames)[1:-1].tolist():
                counts[f] = counts.get(f, 0) + 1
    c = np.asarray(list(counts.values()), dtype=np.float64)
    concurrency = float((c ** 2).sum() / c.sum() / (c.sum() / max(fc - 2, 1))) if c.size else 0.0
    bones = {t.bone_id for t in tracks}
    moving_bones = {t.bone_id for t, r in zip(tracks, rows) if r is not None}
    col = {name: k for k, name in enumerate(TRACK_FEATURES)}
    mirror = [r[col["mirror_correlation"]] for r in moving if r[col["mirror_correlation"]] >= 0]
    out = [float(np.log(fc)), float(np.log(n)), unused / n, constant / n, len(moving) / n,
           keys / (n * fc), float(np.mean(flags == 1)) if keys else 0.0,
           float(np.mean(flags == 3)) if keys else 0.0, concurrency,
           len(moving_bones) / max(len(bones), 1), float(np.median(mirror)) if mirror else -1.0]
    for name in _SPREAD:
        vals = [r[col[name]] for r in moving]
        out.extend(np.quantile(vals, (0.25, 0.5, 0.75)).tolist() if vals else [-1.0] * 3)
    return out


# --------------------------------------------------------------------------- the test

def two_sample_auc(a: np.ndarray, b: np.ndarray, groups_a: np.ndarray, groups_b: np.ndarray, *,
                   folds: int = 5, seed: int = 0, **model: Any) -> float:
    """ROC AUC of a classifier telling rows of ``a`` from rows of ``b`` under ``folds``-fold
    cross-validation grouped by the given group ids (0.5: it cannot tell them apart).

    Needs scikit-learn (``pip install 'motn-kaitai[realism]'``); ``model`` goes to
    ``HistGradientBoostingClassifier`` (e.g. ``max_iter=60`` for a quick test).
    """
    from sklearn.ensemble import HistGradientBoostingClassifier
    from sklearn.metrics import roc_auc_score
    from sklearn.model_selection import StratifiedGroupKFold

    x = np.nan_to_num(np.vstack([a, b]), nan=0.0, posinf=1e6, neginf=-1e6)
    y = np.r_[np.ones(len(a)), np.zeros(len(b))]
    groups = np.r_[np.asarray(groups_a), np.asarray(groups_b) + int(np.max(groups_a, initial=0)) + 1]
    scores = np.zeros(len(y))
    splitter = StratifiedGroupKFold(n_splits=folds, shuffle=True, random_state=seed)
    for train, test in splitter.split(x, y, groups):
        clf = HistGradientBoostingClassifier(random_state=seed, **model)
        clf.fit(x[train], y[train])
        scores[test] = clf.predict_proba(x[test])[:, 1]
    return float(roc_auc_score(y, scores))


def split_halves(f: Features, seed: int = 0) -> tuple[Features, Features]:
    """Two halves of ``f`` by group, drawn at random: the real-versus-real control."""
    groups = np.unique(f.record_groups)
    pick = set(np.random.default_rng(seed).permutation(groups)[: len(groups) // 2].tolist())

    def part(keep: bool) -> Features:
        rm = np.array([(g in pick) == keep for g in f.record_groups], dtype=bool)
        tm = np.array([(g in pick) == keep for g in f.track_groups], dtype=bool)
        return Features(f.records[rm], f.tracks[tm], f.record_groups[rm], f.track_groups[tm],
                        [n for n, k in zip(f.names, rm) if k])
    return part(True), part(False)
