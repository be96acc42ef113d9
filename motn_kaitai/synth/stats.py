"""Statistics of a MOTN file: the realistic generator's model, and the figures that compare
a generated corpus with the game's file.

    from motn_kaitai import load, stats
    real = load("motion.bin")
    profile = stats.build_profile(real)     # what tools/corpus-stats stores as package data
    figures = stats.measure(real)           # what tools/corpus-compare prints

Both look only at distinct records the sequence table names (orphans excluded) and at the
extra-data blocks. ``build_profile`` keeps statistics only (counts, shares, quantiles, bone
and channel sets, loadings of factor models of which tracks records leave unused or
constant): no bytes, names or curves of the measured file.
"""
from __future__ import annotations

import json
import re
import struct
from collections import Counter
from statistics import NormalDist
from typing import Any

import numpy as np

from ..bones import HUMAN_RIGS
from ..decode import KeyTable
from ..evaluate import record_table
from ..layout import (EXTRA_COMMAND_SIZES, EXTRA_HEADER_SIZE, SLOTS, event_arg_size,
                     half_to_float)
from ..model import MotnFile, Record

__all__ = ["build_profile", "measure", "key_arrays", "rig_class", "QUANTILES", "PROFILE_VERSION",
           "mirror_name", "MEASURES"]

#: Bumped when the profile's layout changes (the generator refuses other versions).
PROFILE_VERSION = 3
#: Layouts of at least this many records carry their own unused and constant shares per track.
LAYOUT_SHARES_MIN = 20
#: Layouts of at least this many records also carry a factor model of which tracks a record
#: leaves unused or constant (``state_factors``), with this many factors.
STATE_FACTORS_MIN = 100
STATE_FACTORS = 8
#: A frame count this share of the keyframed records have, or more, is stored with its share
#: (animators favour round lengths: 28, 20, 30, 60 frames ... docs/REALISM.md).
COMMON_FRAME_COUNT = 0.01
#: Frame counts that start the bands of ``density_by_length`` (after the first, from 2).
LENGTH_BANDS = (16, 26, 36, 60)
#: Frame counts that start the bands of ``ends_only_by_length`` (after the first, from 2).
SHORT_BANDS = (8, 12, 16, 20, 26)
#: A common frame count whose records are out-and-back poses this often or more keeps its own
#: share of them (``middle_pose``).
MIDDLE_POSE_MIN = 0.05
#: The probabilities at which the profile stores each distribution's quantiles.
QUANTILES = (0.0, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99, 1.0)
#: The probabilities of the per-slot quantiles (level, span, density).
SLOT_QUANTILES = (0.05, 0.25, 0.5, 0.75, 0.95)
#: The fields of a per-slot entry of the profile, in order.
SLOT_FIELDS = ("tracks", "zero", "constant", "level", "span", "density", "returns")
#: Per-slot names in block-1 order.
SLOT_NAMES = tuple(f"{channel}.{axis}" for channel, axis in SLOTS)
_MIRROR = re.compile(r"(?<![A-Z])([LR])(?=_|$|[0-9])")


def rig_class(rig: int) -> str:
    """The profile's key for a rig: ``"human"`` for the standard human rigs, else the rig id."""
    return "human" if rig in HUMAN_RIGS else str(rig)


def mirror_name(name: str) -> str:
    """``name`` with every stand-alone L and R swapped (A_WALK_L_02 -> A_WALK_R_02)."""
    return _MIRROR.sub(lambda m: "R" if m.group(1) == "L" else "L", name)


def _q(values, probabilities=QUANTILES) -> list[float]:
    a = np.asarray(values, dtype=np.float64)
    if a.size == 0:
        return []
    return [float(f"{x:.4g}") for x in np.quantile(a, probabilities)]


def layout_name(rig: int, index: int) -> str:
    """The profile's key for a rig's layout (its index among the rig's, most used first) in
    ``state_factors``: ``"0.1"``."""
    return f"{rig}.{index}"


def slot_name(cls: str, bone: int, slot: int) -> str:
    """The profile's key for a track: ``"human:9:rot.x"``; other rigs pool per channel
    (``"other:rot.x"``)."""
    return f"human:{bone}:{SLOT_NAMES[slot]}" if cls == "human" else f"other:{SLOT_NAMES[slot]}"


def _slot_order(key: str):
    parts = key.split(":")
    return (parts[0] != "human", int(parts[1]) if len(parts) == 3 else 0, parts[-1])


def _share(n: float, d: float) -> float:
    return round(float(n) / float(d), 4) if d else 0.0


# --------------------------------------------------------------------------- per-key arrays

def key_arrays(tables: list[KeyTable]) -> dict[str, np.ndarray]:
    """Every key of the tables as flat arrays (file units: metres, revolutions; slopes per
    second), with per-key track number, first/last flags and the track's slot and bone."""
    cat = np.concatenate
    n_keys = cat([np.diff(t.key_offsets) for t in tables] or [np.zeros(0, np.int64)])
    track = np.repeat(np.arange(len(n_keys)), n_keys)
    flags = cat([np.asarray(t.flags) for t in tables]).astype(np.int64)
    words = cat([np.asarray(t.words) for t in tables]).astype(np.uint16)
    wo = np.zeros(len(flags) + 1, dtype=np.int64)
    np.cumsum(flags, out=wo[1:])
    start = wo[:-1]
    value = np.zeros(len(flags))
    has = flags > 0
    value[has] = half_to_float(words[start[has] + flags[has] - 1])
    slope = np.zeros(len(flags))
    two = flags >= 2
    slope[two] = half_to_float(words[start[two]])
    slope_out = slope.copy()
    three = flags == 3
    slope_out[three] = half_to_float(words[start[three] + 1])
    first = np.r_[True, track[1:] != track[:-1]] if len(track) else np.zeros(0, bool)
    last = np.r_[track[1:] != track[:-1], True] if len(track) else np.zeros(0, bool)
    return {"track": track, "code": flags, "frame": cat([np.asarray(t.frames) for t in tables]
                                                         ).astype(np.int64),
            "value": value, "slope": slope, "slope_out": slope_out, "first": first, "last": last,
            "slot": np.repeat(cat([np.asarray(t.slot) for t in tables]), n_keys),
            "n_keys": n_keys}


def _records(motn: MotnFile) -> tuple[list[Record], dict[int, list[str]]]:
    """Distinct referenced records (table order of first use) and the names of each."""
    names: dict[int, list[str]] = {}
    recs: list[Record] = []
    for s in motn.sequences:
        if id(s.record) not in names:
            names[id(s.record)] = []
            recs.append(s.record)
        names[id(s.record)].append(s.name)
    return recs, names


def _keyframed(recs: list[Record]) -> list[Record]:
    return [r for r in recs if r.kind == "keyframed" and r.error is None]


def _layout(table: KeyTable) -> list[list[int]]:
    """[[bone, 6-bit mask (bit 5 = pos x)], ...] of a record."""
    masks: dict[int, int] = {}
    for bone, slot in zip(np.asarray(table.bone).tolist(), np.asarray(table.slot).tolist()):
        masks[bone] = masks.get(bone, 0) | 1 << (5 - slot)
    return [[b, m] for b, m in masks.items()]


# --------------------------------------------------------------------------- the profile

def _track_shapes(k: dict[str, np.ndarray], frame_counts: np.ndarray):
    """Per track: all keys code 0, number of keys, value range, first value, frame count, and
    whether it ends where it began with a slope or a flat tangent at both ends (a return:
    its first and last codes not 0, its last value its first)."""
    n = k["n_keys"]
    ko = np.r_[0, np.cumsum(n)]
    nonzero = np.add.reduceat(k["code"] > 0, ko[:-1]) if len(n) else np.zeros(0)
    vmax = np.maximum.reduceat(k["value"], ko[:-1]) if len(n) else np.zeros(0)
    vmin = np.minimum.reduceat(k["value"], ko[:-1]) if len(n) else np.zeros(0)
    first_value = k["value"][ko[:-1]] if len(n) else np.zeros(0)
    ends = (k["code"][ko[:-1]] > 0) & (k["code"][ko[1:] - 1] > 0) if len(n) else np.zeros(0, bool)
    back = ends & (k["value"][ko[1:] - 1] == first_value) if len(n) else np.zeros(0, bool)
    return nonzero == 0, n, vmax - vmin, first_value, frame_counts, ends, back


def build_profile(motn: MotnFile, size: int | None = None) -> dict[str, Any]:
    """The realistic generator's parameters measured on ``motn`` (see docs/WRITING.md);
    ``size`` is the measured file's length, kept for reference."""
    recs, names = _records(motn)
    kf = _keyframed(recs)
    tables = [record_table(r) for r in kf]
    k = key_arrays(tables)
    fc_per_track = np.repeat([r.frame_count for r in kf], [t.n_tracks for t in tables])
    all_zero, n_keys, span, level, fcs, ends, back = _track_shapes(k, fc_per_track)
    rot_track = np.concatenate([np.asarray(t.slot) >= 3 for t in tables])
    level = np.where(rot_track, level * 2 * np.pi, level)  # API units: metres, radians
    span = np.where(rot_track, span * 2 * np.pi, span)
    track_class = np.repeat([rig_class(r.rig) for r in kf], [t.n_tracks for t in tables])
    bones = np.concatenate([np.asarray(t.bone) for t in tables])
    slots = np.concatenate([np.asarray(t.slot) for t in tables])

    rig_list, state_factors = _rig_layouts(kf, tables, all_zero, span)

    slot_stats = _slot_stats(track_class, bones, slots, all_zero, n_keys, span, level, fcs,
                             ends, back)

    codes, repeated, n = _code_stats(k, all_zero, n_keys, span)

    # names and sharing
    entries = [s.name for s in motn.sequences]
    groups = [len(v) for v in names.values()]
    pairs = [v for v in names.values() if len(v) == 2]
    mirrored = sum(mirror_name(a) == b for a, b in pairs)
    small = Counter(g for g in groups if g <= 8)
    big = [g for g in groups if g > 8]

    kinds = Counter(r.kind for r in recs)
    sampled = [r.sampled for r in recs if r.kind == "sampled" and r.error is None]
    props = [r.prop for r in recs if r.kind == "prop" and r.error is None]

    return {
        "about": ("Statistics of a MOTN file, computed by tools/corpus-stats for the realistic "
                  "profile of `motn generate` (docs/WRITING.md). Only counts, shares, quantiles, "
                  "bone/channel sets and the loadings of factor models of track states are "
                  "stored: no bytes, names or curves of the measured file."),
        "version": PROFILE_VERSION,
        "quantiles": list(QUANTILES),
        "slot_quantiles": list(SLOT_QUANTILES),
        "slot_fields": list(SLOT_FIELDS),
        "source": {"bytes": size, "entries": len(entries), "records": len(recs)},
        "fps": 30,
        "frame_count": _q([r.frame_count for r in kf]),
        **_frame_counts([r.frame_count for r in kf]),
        "rigs": rig_list,
        "state_factors": state_factors,
        "slots": slot_stats,
        **_length_stats(kf, tables, all_zero, span, n_keys, fcs),
        "middle_pose": _middle_pose(kf, tables, all_zero, span),
        "codes": codes,
        "repeated_frames_per_key": round(float(repeated) / max(n, 1), 6),
        "kinds": {kind: _share(kinds.get(kind, 0), len(recs)) for kind in ("keyframed", "sampled", "prop")},
        "sampled": {"len_frame": dict(Counter(str(s.len_frame) for s in sampled)),
                    "rigs": dict(Counter(str(s.rig) for s in sampled)),
                    "frame_count": _q([s.frame_count for s in sampled])},
        "prop": {"nodes": _q([len(p.nodes) for p in props]),
                 "frame_count": _q([r.frame_count for r in recs if r.kind == "prop"])},
        "names": {"loop": _share(sum(e.endswith("_LP") for e in entries), len(entries)),
                  "sharing": {str(g): _share(c, len(groups)) for g, c in sorted(small.items())},
                  "mirrored_pairs": _share(mirrored, len(pairs)),
                  "largest_group": _share(max(big, default=0), len(entries))},
        "extra": _extra_profile(motn, entries),
    }


def _length_stats(kf: list[Record], tables: list[KeyTable], all_zero, span, n_keys, fcs
                  ) -> dict[str, Any]:
    """By length band: the share of records keyed only at their ends (short clips often are,
    as wholes), and inner keys per frame against the median (the ends-only records aside)."""
    moving_track = ~all_zero & (span > 0)
    record_of = np.repeat(np.arange(len(kf)), [t.n_tracks for t in tables])
    has_moving = np.bincount(record_of, weights=moving_track, minlength=len(kf)) > 0
    inner_moving = np.bincount(record_of, weights=moving_track & (n_keys > 2), minlength=len(kf))
    ends_only = has_moving & (inner_moving == 0)
    short = np.searchsorted(SHORT_BANDS, [r.frame_count for r in kf], side="right")
    ends_only_share = [_share(np.sum(ends_only & (short == b)), np.sum(has_moving & (short == b)))
                       for b in range(len(SHORT_BANDS) + 1)]
    moving = moving_track & (fcs > 2) & ~ends_only[record_of]
    per_frame = np.maximum(n_keys - 2, 0) / np.maximum(fcs - 2, 1)
    band = np.searchsorted(LENGTH_BANDS, fcs, side="right")
    overall = float(np.median(per_frame[moving])) or 1.0
    ratio = [_share(float(np.median(per_frame[moving & (band == b)])), overall)
             if np.any(moving & (band == b)) else 1.0 for b in range(len(LENGTH_BANDS) + 1)]
    return {"density_by_length": {"bands": list(LENGTH_BANDS), "ratio": ratio},
            "ends_only_by_length": {"bands": list(SHORT_BANDS), "share": ends_only_share}}


def _middle_pose(kf: list[Record], tables: list[KeyTable], all_zero: np.ndarray,
                 span: np.ndarray) -> dict[str, float]:
    """Per common frame count (``"rest"``: the others), the share of records whose moving
    tracks all key their first frame, the middle one ((frames - 1) // 2) and their last,
    nothing else: an out-and-back pose (44 % of the game's 60-frame clips, docs/REALISM.md).
    Frame counts below MIDDLE_POSE_MIN share of such records are pooled into ``"rest"``."""
    moving = ~all_zero & (span > 0)
    start = 0
    found: Counter = Counter()
    total: Counter = Counter()
    for r, t in zip(kf, tables):
        mid = (r.frame_count - 1) // 2
        offsets = np.asarray(t.key_offsets)
        frames = np.asarray(t.frames)
        tracks = [i for i in range(t.n_tracks) if moving[start + i]]
        hit = bool(tracks) and r.frame_count > 2 and all(
            frames[offsets[i]:offsets[i + 1]].tolist() == [0, mid, r.frame_count - 1]
            for i in tracks)
        total[r.frame_count] += 1
        found[r.frame_count] += hit
        start += t.n_tracks
    common = {fc for fc, n in total.items() if n >= COMMON_FRAME_COUNT * len(kf)}
    out = {str(fc): _share(found[fc], total[fc]) for fc in sorted(common)
           if found[fc] >= MIDDLE_POSE_MIN * total[fc]}
    rest = [fc for fc in total if str(fc) not in out]
    out["rest"] = _share(sum(found[fc] for fc in rest), sum(total[fc] for fc in rest))
    return out


def _frame_counts(counts: list[int]) -> dict[str, Any]:
    """The common frame counts with their shares, and quantiles of the others."""
    c = Counter(counts)
    common = {fc: n for fc, n in sorted(c.items()) if n >= COMMON_FRAME_COUNT * len(counts)}
    return {"frame_count_common": {str(fc): _share(n, len(counts)) for fc, n in common.items()},
            "frame_count_rest": _q([fc for fc in counts if fc not in common])}


def _rig_layouts(kf: list[Record], tables: list[KeyTable], all_zero: np.ndarray,
                 span: np.ndarray) -> tuple[list[dict[str, Any]], dict[str, list[list[float]]]]:
    """Per rig, how many records use it and their bone/channel layouts, most common first;
    a layout of at least LAYOUT_SHARES_MIN records also has, per track in layout order, the
    share of its records that leave the track unused and, of the others, constant. Second,
    per layout of at least STATE_FACTORS_MIN records (key ``layout_name``), the loadings of
    ``_state_loadings``."""
    rigs: dict[int, Counter] = {}
    states: dict[tuple, list[np.ndarray]] = {}
    lengths: dict[tuple, list[int]] = {}
    start = 0
    for r, t in zip(kf, tables):
        lay = tuple(map(tuple, _layout(t)))
        rigs.setdefault(r.rig, Counter())[lay] += 1
        order = {(b, s): i for i, (b, s) in enumerate(zip(np.asarray(t.bone).tolist(),
                                                          np.asarray(t.slot).tolist()))}
        pick = [start + order[(b, s)] for b, m in lay for s in range(6) if m >> (5 - s) & 1]
        states.setdefault((r.rig, lay), []).append(
            np.where(all_zero[pick], 0, np.where(span[pick] > 0, 2, 1)))
        lengths.setdefault((r.rig, lay), []).append(r.frame_count)
        start += t.n_tracks
    all_lengths = np.sort([r.frame_count for r in kf])
    rig_list = []
    factors: dict[str, list[list[float]]] = {}
    for rig, c in sorted(rigs.items()):
        layouts = []
        for i, (lay, n) in enumerate(c.most_common()):
            entry: dict[str, Any] = {"records": n, "bones": [list(b) for b in lay]}
            if n >= LAYOUT_SHARES_MIN:
                a = np.array(states[(rig, lay)])
                used = (a > 0).sum(axis=0)
                entry["zero"] = [_share(x, n) for x in (a == 0).sum(axis=0)]
                entry["constant"] = [_share(x, u) for x, u in zip((a == 1).sum(axis=0), used)]
            if n >= STATE_FACTORS_MIN:
                fc = np.asarray(lengths[(rig, lay)])
                ranks = (np.searchsorted(all_lengths, fc, "left")
                         + np.searchsorted(all_lengths, fc, "right")) / (2 * len(all_lengths))
                factors[layout_name(rig, i)] = _state_loadings(np.array(states[(rig, lay)]), ranks)
            layouts.append(entry)
        rig_list.append({"rig": rig, "records": sum(c.values()), "layouts": layouts})
    return rig_list, factors


def _state_loadings(states: np.ndarray, frame_ranks: np.ndarray) -> list[list[float]]:
    """Loadings (STATE_FACTORS per row) of a Gaussian factor model of a layout's records: row
    0 their frame-count rank, then per track "unused", then per track "constant, given it is
    used", each a latent normal that is below its threshold when the answer is yes.

    Real records leave tracks unused or constant in groups (a hinge's other axes, a still
    arm, a whole still record) and long records fewer of them: a record-level draw per track
    or bone misses that (docs/REALISM.md). The correlations are those of the states' normal
    scores (a two-valued score's mean on each side of its threshold; "constant" only where
    the track is used), divided by the scores' variances, their first-order attenuation;
    principal-axis factoring, each factor's largest loading positive. Statistics only.
    """
    normal = NormalDist()
    n, tracks = states.shape
    frame = np.array([normal.inv_cdf(min(max(u, 1e-6), 1 - 1e-6)) for u in frame_ranks])
    columns, masks = [frame], [np.ones(n, dtype=bool)]
    for answer, seen in ((states == 0, np.ones_like(states, dtype=bool)), (states == 1, states > 0)):
        for t in range(tracks):
            yes, mask = answer[:, t], seen[:, t]
            p = float(yes[mask].mean()) if mask.any() else 0.0
            if not 0.0 < p < 1.0:
                columns.append(np.zeros(n))
                masks.append(np.zeros(n, dtype=bool))
                continue
            cut = normal.inv_cdf(p)
            density = normal.pdf(cut)
            columns.append(np.where(mask, np.where(yes, -density / p, density / (1 - p)), 0.0))
            masks.append(mask)
    score, seen_m = np.array(columns).T, np.array(masks, dtype=np.float64).T
    both = seen_m.T @ seen_m
    cov = score.T @ score / np.maximum(both, 1.0)
    var = np.diag(cov).copy()
    live = (var > 1e-9) & (np.diag(both) > 0)
    corr = np.where(np.outer(live, live) & (both >= 10),
                    cov / np.maximum(np.outer(var, var), 1e-12), 0.0)
    corr = np.clip(corr, -0.98, 0.98)
    np.fill_diagonal(corr, 1.0)
    k = min(STATE_FACTORS, len(corr))
    communality = np.full(len(corr), 0.5)
    for _ in range(60):
        reduced = corr.copy()
        np.fill_diagonal(reduced, communality)
        values, vectors = np.linalg.eigh(reduced)
        loadings = vectors[:, ::-1][:, :k] * np.sqrt(np.maximum(values[::-1][:k], 0.0))
        communality = np.minimum((loadings ** 2).sum(axis=1), 0.95)
    scale = np.sqrt(communality / np.maximum((loadings ** 2).sum(axis=1), 1e-12))
    loadings = loadings * scale[:, None] * live[:, None]
    signs = np.sign(loadings[np.abs(loadings).argmax(axis=0), np.arange(k)])
    loadings = loadings * np.where(signs == 0, 1.0, signs)
    return [[round(float(x), 2) + 0.0 for x in row] for row in loadings]


def _slot_stats(track_class, bones, slots, all_zero, n_keys, span, level, fcs, ends, back
                ) -> dict[str, Any]:
    """Per slot (a human-rig bone's channel; other rigs pooled per channel): how its tracks
    look (counts, shares of empty and constant tracks, quantiles of level, span, key density,
    and the share of moving tracks with nonzero end codes that end on their first value)."""
    slot_key = np.array([slot_name(c, b, s) for c, b, s in
                         zip(track_class.tolist(), bones.tolist(), slots.tolist())])
    inner_per_frame = np.maximum(n_keys - 2, 0) / np.maximum(fcs - 2, 1)
    slot_stats: dict[str, Any] = {}
    for key in sorted(set(slot_key.tolist()), key=_slot_order):
        sel = slot_key == key
        valued = sel & ~all_zero
        moving = valued & (span > 0)
        slot_stats[key] = [int(sel.sum()), _share(np.sum(sel & all_zero), sel.sum()),
                           _share(np.sum(valued & (span == 0)), valued.sum()),
                           _q(level[valued], SLOT_QUANTILES), _q(span[moving], SLOT_QUANTILES),
                           _q(inner_per_frame[moving & (fcs > 2)], SLOT_QUANTILES),
                           _share(np.sum(moving & back), np.sum(moving & ends))]
    return slot_stats


def _code_stats(k: dict[str, np.ndarray], all_zero, n_keys, span) -> tuple[dict[str, Any], int, int]:
    """Shares of the block-4 codes by key position, the code-0 runs, codes at extrema and
    code-3 slopes; with the count of repeated inner frames and the number of keys."""
    code, first, last = k["code"], k["first"], k["last"]
    inner_keys = ~first & ~last
    valued_track = np.repeat(~all_zero, n_keys)
    moving_track = np.repeat(~all_zero & (span > 0), n_keys)
    n = len(code)
    prv, nxt = np.maximum(np.arange(n) - 1, 0), np.minimum(np.arange(n) + 1, n - 1)

    def shares(sel):
        c = np.bincount(code[sel], minlength=4)
        return [_share(x, c.sum()) for x in c]

    # code 0 inside valued tracks: leading and trailing runs
    lead = first & (code == 0) & valued_track
    trail = last & (code == 0) & valued_track
    ext = inner_keys & moving_track & (code > 0) & (code[prv] > 0) & (code[nxt] > 0) & (
        ((k["value"] >= k["value"][prv]) & (k["value"] >= k["value"][nxt]))
        | ((k["value"] <= k["value"][prv]) & (k["value"] <= k["value"][nxt])))
    moving_inner = inner_keys & moving_track & (code > 0)
    # a moving track's last code given its first: the ends of a track are alike
    last_given_first = np.zeros((4, 4), dtype=np.int64)
    np.add.at(last_given_first, (code[first & moving_track], code[last & moving_track]), 1)
    codes = {
        "first": shares(first & moving_track), "inner": shares(inner_keys & moving_track),
        "last_given_first": [[_share(x, row.sum()) for x in row] for row in last_given_first],
        "last": shares(last & moving_track),
        "constant_first": shares(first & valued_track & ~moving_track),
        "constant_last": shares(last & valued_track & ~moving_track),
        "leading_zero": _share(lead.sum(), np.sum(first & moving_track)),
        "trailing_zero": _share(trail.sum(), np.sum(last & moving_track)),
        "zero_run_longer": _share(np.sum(lead & (code[nxt] == 0) & ~last[nxt])
                                  + np.sum(trail & (code[prv] == 0) & ~first[prv]),
                                  lead.sum() + trail.sum()),
        "code1_at_extrema": _share(np.sum(ext & (code == 1)), np.sum(moving_inner & (code == 1))),
        "code2_at_extrema": _share(np.sum(ext & (code == 2)), np.sum(moving_inner & (code == 2))),
        "code3_first_in_zero": _share(np.sum(first & (code == 3) & (k["slope"] == 0)),
                                      np.sum(first & (code == 3))),
        "code3_last_out_zero": _share(np.sum(last & (code == 3) & (k["slope_out"] == 0)),
                                      np.sum(last & (code == 3))),
    }
    # flat tangents belong to tracks: most moving tracks have none, the others a few
    track_of_key = np.repeat(np.arange(len(n_keys)), n_keys)
    flat_keys = np.bincount(track_of_key[moving_inner & (code == 1)], minlength=len(n_keys))
    keyed_inside = np.bincount(track_of_key[inner_keys & moving_track], minlength=len(n_keys)) > 0
    codes["code1_tracks"] = _share(int(np.sum(keyed_inside & (flat_keys > 0))),
                                   int(keyed_inside.sum()))
    codes["code1_keys"] = _q(flat_keys[keyed_inside & (flat_keys > 0)])
    repeated = np.sum(inner_keys & (k["frame"] == k["frame"][prv]) & ~first)
    return codes, int(repeated), n


def parse_extra(block: bytes) -> dict[str, Any] | None:
    """An extra-data block's header flags, pre-command opcodes and events
    ``[(frame, type, param), ...]`` (None for the event list of a block that ends with the
    end word), or None where a size is unknown."""
    if len(block) < EXTRA_HEADER_SIZE + 4:
        return None
    flags = struct.unpack_from("<I", block, 0)[0]
    pos, commands = EXTRA_HEADER_SIZE, []
    while pos < len(block):
        op = block[pos]
        if op in (0, 8):
            break
        size = EXTRA_COMMAND_SIZES[op & 0x1F]
        if not size:
            return None
        commands.append(op)
        pos += size
    if pos >= len(block):
        return None
    if block[pos] == 0:
        return {"flags": flags, "commands": commands, "events": None}
    pos += 4
    events: list[tuple[int, int, int]] = []
    while pos + 4 <= len(block):
        frame, kind, param = struct.unpack_from("<HBB", block, pos)
        if frame == 0 and kind == 0 and param == 0:
            return {"flags": flags, "commands": commands, "events": events}
        size = event_arg_size(kind)
        if size < 0:
            return None
        events.append((frame, kind, param))
        pos += 4 + size
    return None


def _extra_profile(motn: MotnFile, entries: list[str]) -> dict[str, Any]:
    blocks = [parse_extra(b) for b in motn.extra_blocks]
    known = [b for b in blocks if b is not None]
    lists = [b for b in known if b["events"] is not None]
    minimal = sum(bytes(b) == bytes(16) for b in motn.extra_blocks)
    uses = Counter(id(s.extra) for s in motn.sequences)
    types = Counter(t for b in lists for _, t, _ in b["events"])
    params = {str(t): dict(Counter(str(p) for b in lists for _, tt, p in b["events"] if tt == t)
                           .most_common(4)) for t, _ in types.most_common(12)}
    fcs = {id(s.extra): s.frame_count for s in motn.sequences}
    rel = [f / max(fcs.get(id(blk), 1) - 1, 1) for blk, b in zip(motn.extra_blocks, blocks)
           if b is not None and b["events"] for f, _, _ in b["events"]]
    return {
        "blocks_per_entry": _share(len(motn.extra_blocks), len(entries)),
        "shared_entries": _share(sum(c for c in uses.values() if c > 1), len(entries)),
        "minimal": _share(minimal, len(blocks)),
        "event_list": _share(len(lists), len(known)),
        "events": _q([len(b["events"]) for b in lists]),
        "event_types": {str(t): _share(c, sum(types.values())) for t, c in types.most_common(12)},
        "event_params": params,
        "event_frame": _q(np.clip(rel, 0, 1)),
        "flags": {str(f): _share(c, len(known)) for f, c in
                  Counter(b["flags"] for b in known).most_common(8)},
        "commands": {" ".join(map(str, c)) if c else "": _share(n, len(known)) for c, n in
                     Counter(tuple(b["commands"]) for b in known).most_common(10)},
    }


# --------------------------------------------------------------------------- comparison figures

#: (key, label) of the figures `measure` returns, in the order tools/corpus-compare prints them.
MEASURES = (
    ("frames_median", "frames per record, median"),
    ("frames_p90", "frames per record, 90th percentile"),
    ("tracks_median", "tracks per record, median"),
    ("bones_median", "bones per record, median"),
    ("other_rigs", "records on rigs other than 0 and 0xD, %"),
    ("code0", "key code 0, % of keys"),
    ("code1", "key code 1, % of keys"),
    ("code2", "key code 2, % of keys"),
    ("code3", "key code 3, % of keys"),
    ("zero_tracks", "tracks with every key code 0, %"),
    ("keys_median", "keys per valued track, median"),
    ("density_median", "inner keys per frame (moving tracks), median"),
    ("slope_ratio", "slope / neighbour difference per frame, median"),
    ("lerp_ratio", "|value - linear interpolation| / span, median"),
    ("repeated_per_1k", "repeated frames per 1,000 keys"),
    ("entries_per_record", "entries per record"),
    ("loops_closed", "_LP loops closing within 1 degree, %"),
    ("event_lists", "extra blocks with an event list, %"),
    ("events_median", "events per event list, median"),
)


def measure(motn: MotnFile) -> dict[str, float]:
    """The comparison figures of a file (see :data:`MEASURES`)."""
    recs, names = _records(motn)
    kf = _keyframed(recs)
    tables = [record_table(r) for r in kf]
    k = key_arrays(tables)
    code, frame, value = k["code"], k["frame"], k["value"]
    first, last = k["first"], k["last"]
    n = len(code)
    prv, nxt = np.maximum(np.arange(n) - 1, 0), np.minimum(np.arange(n) + 1, n - 1)
    inner = ~first & ~last
    both = inner & (code[prv] > 0) & (code[nxt] > 0) & (frame[nxt] > frame[prv])
    gap = np.where(frame[nxt] > frame[prv], frame[nxt] - frame[prv], 1)
    lerp = value[prv] + (value[nxt] - value[prv]) * (frame - frame[prv]) / gap
    dv = np.abs(value[nxt] - value[prv])
    sel = both & (code == 2) & (dv > 0)
    per_frame = (value[nxt] - value[prv]) / gap
    fc_tracks = np.repeat([r.frame_count for r in kf], [t.n_tracks for t in tables])
    all_zero, n_keys, span, *_ = _track_shapes(k, fc_tracks)
    moving = ~all_zero & (span > 0) & (fc_tracks > 2)
    counts = np.bincount(code, minlength=4)
    blocks = [parse_extra(b) for b in motn.extra_blocks]
    known = [b for b in blocks if b is not None]
    lists = [b["events"] for b in known if b["events"] is not None]
    out = {
        "frames_median": _med([r.frame_count for r in kf]),
        "frames_p90": float(np.percentile([r.frame_count for r in kf], 90)) if kf else float("nan"),
        "tracks_median": _med([t.n_tracks for t in tables]),
        "bones_median": _med([len(set(np.asarray(t.bone).tolist())) for t in tables]),
        "other_rigs": 100.0 * sum(r.rig not in (0, 0xD) for r in kf) / max(len(kf), 1),
        **{f"code{c}": 100.0 * counts[c] / max(n, 1) for c in range(4)},
        "zero_tracks": 100.0 * float(np.mean(all_zero)) if len(all_zero) else float("nan"),
        "keys_median": _med(n_keys[~all_zero]),
        "density_median": _med((n_keys[moving] - 2) / (fc_tracks[moving] - 2)),
        "slope_ratio": _med(k["slope"][sel & (per_frame != 0)] / per_frame[sel & (per_frame != 0)]),
        "lerp_ratio": _med(np.abs(value[sel] - lerp[sel]) / dv[sel]),
        "repeated_per_1k": 1000.0 * np.sum(inner & (frame == frame[prv])) / max(n, 1),
        "entries_per_record": len(motn.sequences) / max(len(recs), 1),
        "loops_closed": _loops_closed(motn),
        "event_lists": 100.0 * len(lists) / max(len(known), 1),
        "events_median": _med([len(e) for e in lists]),
    }
    return {key: float(v) for key, v in out.items()}


def _med(values) -> float:
    a = np.asarray(values, dtype=np.float64)
    return float(np.median(a)) if a.size else float("nan")


def _loops_closed(motn: MotnFile) -> float:
    """% of keyframed *_LP sequences whose every rotation channel ends within 1 degree of its
    start (code0 = "zero", as docs/SEMANTICS.md measures it)."""
    loops = [s for s in motn.sequences if s.name.endswith("_LP") and s.kind == "keyframed"
             and s.error is None and s.record.error is None]
    if not loops:
        return float("nan")
    closed = 0
    for s in loops:
        table = record_table(s.record)
        values = s.sample(unit="deg")
        rot = np.asarray(table.slot) >= 3
        closed += bool(np.all(np.abs(values[rot, -1] - values[rot, 0]) <= 1.0))
    return 100.0 * closed / len(loops)


# --------------------------------------------------------------------------- the package data file

#: Where the profile ships: motn_kaitai/data/realistic-profile.json (made by tools/corpus-stats).
PROFILE_FILE = "realistic-profile.json"


def profile_json(profile: dict[str, Any]) -> str:
    """The profile as the package data file stores it: JSON, one line per slot, layout or
    small table, so a diff of the file reads."""
    def one(v):
        return json.dumps(v, separators=(", ", ": "))

    lines = ["{"]
    items = list(profile.items())
    for n, (key, value) in enumerate(items):
        end = "," if n < len(items) - 1 else ""
        if key == "slots":
            lines.append('  "slots": {')
            slot_items = list(value.items())
            lines += [f"    {json.dumps(k)}: {one(v)}" + ("," if i < len(slot_items) - 1 else "")
                      for i, (k, v) in enumerate(slot_items)]
            lines.append("  }" + end)
        elif key == "state_factors":  # one line per variable of a layout's model
            lines.append('  "state_factors": {')
            for i, (name, rows) in enumerate(value.items()):
                lines.append(f"    {json.dumps(name)}: [")
                lines += [f"      {one(r)}" + ("," if j < len(rows) - 1 else "")
                          for j, r in enumerate(rows)]
                lines.append("    ]" + ("," if i < len(value) - 1 else ""))
            lines.append("  }" + end)
        elif key == "rigs":
            lines.append('  "rigs": [')
            lines += [f"    {one(v)}" + ("," if i < len(value) - 1 else "") for i, v in enumerate(value)]
            lines.append("  ]" + end)
        elif isinstance(value, dict):
            lines.append(f"  {json.dumps(key)}: {{")
            sub = list(value.items())
            lines += [f"    {json.dumps(k)}: {one(v)}" + ("," if i < len(sub) - 1 else "")
                      for i, (k, v) in enumerate(sub)]
            lines.append("  }" + end)
        else:
            lines.append(f"  {json.dumps(key)}: {one(value)}{end}")
    lines.append("}")
    return "\n".join(lines) + "\n"


def load_profile(path=None) -> dict[str, Any]:
    """The realistic profile: the bundled one, or a file written by tools/corpus-stats."""
    if path is None:
        from importlib import resources
        text = resources.files("motn_kaitai").joinpath("data").joinpath(PROFILE_FILE).read_text("utf-8")
    else:
        from pathlib import Path
        text = Path(path).read_text("utf-8")
    profile = json.loads(text)
    if profile.get("version") != PROFILE_VERSION:
        from ..errors import MotnError
        raise MotnError(f"realistic profile version {profile.get('version')!r}; this library reads "
                        f"version {PROFILE_VERSION} (rerun tools/corpus-stats)")
    return profile
