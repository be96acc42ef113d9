"""Synthetic MOTN files that look like the game's data: the ``realistic`` profile.

    m = generate_realistic(seed=7, sequences=200)   # a MotnFile; same arguments, same bytes

Every choice is drawn from the statistics in ``motn_kaitai/data/realistic-profile.json``
(made by ``tools/corpus-stats`` from the retail motion.bin; it holds counts, shares and
quantiles only):

- rigs in the real file's proportions, each record with one of the bone/channel layouts
  the real file uses for that rig (so only its bone ids per rig occur);
- frame counts, and per bone channel the share of channels that are unused (every key
  code 0), constant, or moving (per track of the layout, for the common layouts), with the
  channel's level, span and key density;
- whole-record motion (``motion``): a bone's axes pose together on shared frames, mirrored
  limbs lean on each other, records are busy or static as wholes; each moving track is a
  dense curve through its bone's poses, and its keys are the frames a key-reducing exporter
  keeps (``exporter``: where the cubic through the keys so far misses the curve most, the
  bone's other axes' frames first), values and slopes taken from the curve there (slopes
  per second at 30 fps, so slope / finite difference is about 30); flat tangents (code 1)
  on a few tracks each, mostly at extrema, split tangents (code 3) and leading/trailing
  code-0 keys (where the curve rests at 0) in the real shares;
- loops that close (``*_LP`` names: periodic curves), mirrored ``_L``/``_R`` entries and
  aliases sharing a record (every file has a mirrored pair, a loop, and from five records
  on a sampled and a prop record), one
  large alias group (as the game's fallback entries), extra-data blocks with pre-commands
  and event lists of known-size event types;
- a few sampled and prop records with smooth contents.

Only Python's ``random.Random`` makes choices, and curves use only IEEE-exact arithmetic
(+, -, *, /), so the bytes do not depend on the platform's math library.
"""
from __future__ import annotations

import bisect
import math
import random
import struct
from dataclasses import dataclass
from statistics import NormalDist
from typing import Any

import numpy as np

from ..authoring import keyframed_record
from ..bones import MIRRORED_BONES
from ..encode import many_track_arrays
from ..errors import MotnError
from ..layout import (ENTRY_SIZE, EXTRA_COMMAND_SIZES, HEADER_SIZE, NAME_POINTER_SIZE,
                      NOT_KEYFRAMED_BIT, PROP_NODE_SIZE, PROP_RIG_WORD, RECORD_HEADER, SLOTS,
                      TRAILER_LEN, Axis, Channel, event_arg_size)
from ..model import MotnFile, Record, Sequence, Track
from ..writer import encode_record
from .exporter import reduce_keys
from .motion import (AGAINST_LAST, AS_ONE, BONE_KEYS, CODE3_TOPUP, CONTEXT_RETURN, CONTEXT_SPAN,
                     CONTEXT_STATE, CONTEXT_STILL, DENSITY_WEIGHTS, END_EASE, FLAT_ENDS,
                     MIDDLE_ENDS_FLAT, MIDDLE_FLAT, MIDDLE_STILL, MONOTONE, MONOTONE_RATES,
                     RECORD_FRAMES, RETURN_WEIGHTS, SETTLE, SPAN_KEYS, SPAN_WEIGHTS, SPLIT_CONSTANT,
                     START_EASE, STATE_WEIGHTS, STILL_WEIGHTS, BonePoses, RecordStyle, Spline, blend,
                     code3_slopes, dense_curves, gap_scale, pose_frames, quantile_draw, quantile_rank,
                     walk)
from .stats import SLOT_FIELDS, layout_name, load_profile, rig_class, slot_name

__all__ = ["generate_realistic", "DEFAULT_SEQUENCES"]

#: Sequences in a realistic file when neither a count nor a target size is given.
DEFAULT_SEQUENCES = 120
#: Frames between the poses of a sampled or prop record's arrays (drawn uniformly).
SMOOTH_SPACING = (6, 12)
#: Frames per second: slopes are per second (docs/SEMANTICS.md).
FPS = 30.0
_TWO_PI = 2.0 * np.pi


def _quantile(rng: random.Random, points: list[float], probabilities: list[float]) -> float:
    """A draw from the distribution given by its quantiles (piecewise-linear inverse CDF)."""
    return quantile_draw(rng.random(), points, probabilities)


def _pick(rng: random.Random, weights: dict[str, float]) -> str:
    keys = list(weights)
    return rng.choices(keys, weights=[weights[k] for k in keys])[0]


#: First and last codes in the order a rising ``flat`` draw meets them (code 1 last).
_END_ORDER = (0, 2, 3, 1)


def _end_code(u: float, shares: list[float]) -> int:
    """The code at ``u`` of the profile's first/last-code shares, code 1 at the top: records
    with many flat inner tangents start and end flat more often, and the shares stay."""
    total = sum(shares)
    acc = 0.0
    for code in _END_ORDER:
        acc += shares[code] / total
        if u < acc:
            return code
    return _END_ORDER[-1]


@dataclass
class _Keys:
    """A track's keys before encoding (values in metres or radians, slopes per second; a
    code of None: 2 or 3, whichever the encoded slopes allow)."""

    bone: int
    channel: Channel
    axis: Axis
    frames: list[int]
    values: list[float]
    slope_in: list[float]
    slope_out: list[float]
    codes: list[int | None]


@dataclass
class _Moving:
    """A moving track before its keys are chosen (``_Realistic.keyed`` chooses them for all
    of a record's moving tracks at once)."""

    bone: int
    channel: Channel
    axis: Axis
    span: float
    first: int                #: its first key's code
    last: int                 #: its last key's code
    spline: Spline            #: the dense curve, through its bone's poses
    zero_frames: list[int]    #: frames of its leading/trailing code-0 runs (keyed, value 0)
    n_inner: int              #: keys it wants between the first and the last
    apart: bool               #: it keys on its own, not leaning on its bone's other axes
    together: bool = False    #: its bone keys all its moving axes on the same frames


@dataclass
class _BoneDraws:
    """What the tracks of one bone share: its poses and its latent draws (state, still,
    density, span, return; blended once more per track)."""

    poses: BonePoses
    state: float
    still: float
    density: float
    span: float
    ret: float


def limit_overshoot(frames: list[int], values: list[float], s_in: list[float],
                    s_out: list[float], codes: list[int], i: int, limit: float,
                    against: float | None = None) -> None:
    """Cut back, in place, the slopes (per second) of segment ``i`` (keys ``i`` and
    ``i + 1``), in units of its step over its length: where both follow the step, to a
    length of at most ``limit`` (3: the cubic stays between the keys, Fritsch-Carlson);
    with ``against``, a first slope pointing against the step to at most that. A key of
    one slope (codes 0-2) keeps it one; a split key (code 3) changes the segment's side."""
    h = frames[i + 1] - frames[i]
    step = values[i + 1] - values[i]
    if h <= 0 or step == 0:
        return
    a = s_out[i] / FPS * h / step
    b = s_in[i + 1] / FPS * h / step
    if against is not None and a < -against:
        scales = [(i, "out", -against / a)]
    elif a >= 0 and b >= 0 and a * a + b * b > limit * limit:
        k = limit / (a * a + b * b) ** 0.5
        scales = [(i, "out", k), (i + 1, "in", k)]
    else:
        return
    for j, side, k in scales:
        if codes[j] != 3 or side == "in":
            s_in[j] *= k
        if codes[j] != 3 or side == "out":
            s_out[j] *= k


def _drawn_state(state: float, still: float, zero: float, constant: float) -> int:
    """A track's state from its two uniforms and its shares: 0 unused (``state`` below the
    unused share), 1 constant (``still`` below the constant share, given it is used), 2
    moving."""
    return 0 if state < zero else 1 if still < constant else 2


_SQRT2 = math.sqrt(2.0)
#: Draws an out-and-back record's track states may take until one of its tracks moves.
MIDDLE_TRIES = 8


class _Realistic:
    """The generator's state: one seeded ``random.Random`` and the profile's tables.

    Attributes:
        rng:            every choice is drawn from it (the same seed, the same bytes).
        profile:        the whole profile (``realistic-profile.json``).
        quantiles:      the probabilities of the profile's file-wide quantile lists.
        slot_quantiles: the probabilities of the per-slot quantile lists (level, span, density).
        slots:          per slot name (``stats.slot_name``) its fields (``stats.SLOT_FIELDS``).
        codes:          the key-code shares of the profile.
    """

    def __init__(self, seed: int, profile: dict[str, Any]) -> None:
        self.rng = random.Random(seed)
        self.profile = profile
        self.quantiles: list[float] = profile["quantiles"]
        self.slot_quantiles: list[float] = profile["slot_quantiles"]
        self.slots = {k: dict(zip(SLOT_FIELDS, v)) for k, v in profile["slots"].items()}
        self.codes: dict[str, Any] = profile["codes"]
        moving = [v for v in self.slots.values() if v["density"]]
        weight = sum(v["tracks"] for v in moving) or 1
        self.layout_sizes = [(sum(bin(m).count("1") for _, m in lay["bones"]), lay["records"])
                             for rig in profile["rigs"] for lay in rig["layouts"]]
        self.pooled_density = [sum(v["tracks"] * v["density"][q] for v in moving) / weight
                               for q in range(len(self.slot_quantiles))]
        self.state_factors = {name: np.asarray(rows, dtype=np.float64)
                              for name, rows in profile.get("state_factors", {}).items()}

    # --- curves of sampled and prop records ---------------------------------------------------
    def curve(self, fc: int, level: float, span: float, flat_start: bool, flat_end: bool) -> Spline:
        """A smooth spline through random poses 6-12 frames apart spanning ``span`` from
        ``level`` (the sampled and prop records' arrays)."""
        rng = self.rng
        knots = [0]
        while knots[-1] < fc - 1:
            knots.append(min(knots[-1] + rng.randint(*SMOOTH_SPACING), fc - 1))
        if len(knots) > 2 and knots[-1] - knots[-2] < 3:
            del knots[-2]
        raw = [rng.uniform(-0.5, 0.5) for _ in knots]
        lo, hi = min(raw), max(raw)
        scale = span / (hi - lo) if hi > lo else 0.0
        return Spline.through(knots, [level + (r - raw[0]) * scale for r in raw], loop=False,
                              flat_start=flat_start, flat_end=flat_end, held=[False] * len(knots))

    # --- keyframed records --------------------------------------------------------------------
    def keys_per_frame(self, u: float, rig: int | None = None, bone: int | None = None) -> float:
        """The keys per frame at probability ``u`` of a bone's rotation (else position)
        tracks, or with no bone of all the profile's slots pooled."""
        if bone is not None and rig is not None:
            for slot in (3, 4, 5, 0, 1, 2):
                stats = self.slots.get(slot_name(rig_class(rig), bone, slot))
                if stats and stats["density"]:
                    return quantile_draw(u, stats["density"], self.slot_quantiles)
        return quantile_draw(u, self.pooled_density, self.slot_quantiles)

    def by_length(self, table: str, field: str, fc: int) -> float:
        """The profile's ``table[field]`` entry for the length band of ``fc`` frames
        (``density_by_length`` ratios, ``ends_only_by_length`` shares)."""
        entry = self.profile[table]
        return float(entry[field][bisect.bisect_right(entry["bands"], fc)])

    def bone_draws(self, bone: int, rig: int, fc: int, style: RecordStyle,
                   shared_frames: list[int], shared_latent: list[float],
                   done: dict[int, BonePoses]) -> _BoneDraws:
        """A bone's latent draws and its poses (on the record's frames or its own, as often
        as its tracks key; leaning on its mirror's when that was drawn on the same frames)."""
        rng = self.rng
        state = blend(style.state, rng.random(), STATE_WEIGHTS[0])
        still = blend(style.still, rng.random(), STILL_WEIGHTS[0])
        density = blend(style.density, rng.random(), DENSITY_WEIGHTS[0])
        span = blend(style.span, rng.random(), SPAN_WEIGHTS[0])
        ret = blend(style.ret, rng.random(), RETURN_WEIGHTS[0])
        partner = done.get(MIRRORED_BONES.get(bone, -1)) if rig_class(rig) == "human" else None
        if partner is not None:  # a mirrored limb poses on its partner's frames
            frames = partner.frames
            on_record = frames is shared_frames
        else:
            on_record = rng.random() < RECORD_FRAMES or style.middle
            frames = shared_frames if on_record else pose_frames(
                rng, fc, style.burst, gap_scale(self.keys_per_frame(density, rig, bone)))
        poses = BonePoses(rng, frames, style, shared_latent if on_record else None, partner)
        done[bone] = poses
        return _BoneDraws(poses, state, still, density, span, ret)

    def track(self, bone: int, slot: int, fc: int, rig: int, loop: bool, style: RecordStyle,
              draws: _BoneDraws, shares: tuple[float, float] | None = None,
              state_draw: tuple[float, float] | None = None) -> _Keys | _Moving:
        """One track: unused (every key code 0), constant or moving, as the layout's shares
        for the track say where the profile has them (``shares``: unused, constant), else the
        slot's. ``state_draw`` (uniforms for unused, constant) comes from the layout's factor
        model where it has one; else the bone's and the record's latent state tip the choice.
        Either way the shares stay."""
        rng = self.rng
        stats = self.slots.get(slot_name(rig_class(rig), bone, slot)) or \
            self.slots[slot_name("other", bone, slot)]
        zero, constant = shares if shares is not None else (stats["zero"], stats["constant"])
        channel, axis = SLOTS[slot]
        state = blend(draws.state, rng.random(), STATE_WEIGHTS[1])
        still = blend(draws.still, rng.random(), STILL_WEIGHTS[1])  # constant, given it is used
        if state_draw is not None:
            state, still = state_draw
        drawn = _drawn_state(state, still, zero, constant)
        if drawn == 0:
            return _Keys(bone, channel, axis, [0, fc - 1], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0, 0])
        level = _quantile(rng, stats["level"], self.slot_quantiles)
        if fc < 2 or drawn == 1 or not stats["span"]:
            codes = self.codes
            shares = codes["constant_first"]  # code 3 only in the records that split them
            split = shares[3] / SPLIT_CONSTANT if style.split_constant else 0.0
            first = 3 if rng.random() < split else \
                int(_pick(rng, dict(zip("012", shares[:3]))))
            last = int(_pick(rng, dict(zip("0123", codes["constant_last"]))))
            value = 0.0 if 0 in (first, last) else level
            return _Keys(bone, channel, axis, [0, fc - 1], [value, value], [0.0, 0.0], [0.0, 0.0],
                         [first, last])
        u_span = blend(draws.span, rng.random(), SPAN_WEIGHTS[1])
        span = quantile_draw(u_span, stats["span"], self.slot_quantiles)
        u_density = blend(u_span, blend(draws.density, rng.random(), DENSITY_WEIGHTS[1]), SPAN_KEYS)
        density = quantile_draw(u_density, stats["density"], self.slot_quantiles) * \
            self.by_length("density_by_length", "ratio", fc)  # long clips key sparsely
        returns = blend(draws.ret, rng.random(), RETURN_WEIGHTS[1]) < stats["returns"] or style.middle
        return self.moving_track(bone, channel, axis, fc, rig, loop, level, span, density,
                                 style, draws, returns)

    def moving_spline(self, fc: int, level: float, span: float, loop: bool, first: int, last: int,
                      draws: _BoneDraws, key: tuple[str, str], returns: bool,
                      ends_only: bool = False) -> tuple[Spline, list[int]]:
        """The axis's curve through its bone's poses, scaled to ``span`` from ``level`` (back
        at its first value at the end when it ``returns``), and the frames of its
        leading/trailing code-0 runs (poses made 0 and flat)."""
        rng = self.rng
        run = self.codes["zero_run_longer"]
        longer = 12 if not ends_only else fc  # a run of two needs a key inside
        zero_start = 0 if first else 2 if fc > longer and rng.random() < run else 1
        zero_end = (zero_start if loop else 0 if last else 2 if fc > longer and rng.random() < run
                    else 1)
        poses = draws.poses
        returns = returns and not (loop or zero_start or zero_end or ends_only)
        raw, held = poses.axis(loop, key, (first in (2, 3), last in (2, 3)), returns)
        n = len(poses.frames)
        zero_start, zero_end = min(zero_start, n - 1), min(zero_end, n - 1)
        if not (loop or returns) and n > 2:  # the clip settles: its last move is short
            raw[-1] = raw[-2] + (raw[-1] - raw[-2]) * rng.uniform(*SETTLE)
        lo, hi = min(raw), max(raw)
        scale = span / (hi - lo) if hi > lo else 0.0
        # a code-0 run holds the value 0: the curve starts (ends) there, it does not jump
        start = zero_start - 1 if zero_start else 0
        values = [(0.0 if zero_start else level) + (r - raw[start]) * scale for r in raw]
        end = n - zero_end
        if zero_end and not loop and end > start:
            f0, f1, v1 = poses.frames[start], poses.frames[end], values[end]
            values = [v - v1 * min(max((f - f0) / (f1 - f0), 0.0), 1.0)
                      for v, f in zip(values, poses.frames)]
        spline = Spline.through(poses.frames, values, loop=loop, flat_start=first == 1,
                                flat_end=last == 1, held=held, ease=poses.ease)
        if not loop:  # clips ease into their last frame more than out of their first
            spline.slopes[0] *= rng.uniform(*START_EASE)
            spline.slopes[-1] *= rng.uniform(*END_EASE)
        zeros = list(range(zero_start)) + list(range(n - zero_end, n))
        for i in zeros:
            spline.values[i] = spline.slopes[i] = 0.0
        return spline, sorted({poses.frames[i] for i in zeros})

    def moving_track(self, bone, channel, axis, fc, rig, loop, level, span, density,
                     style: RecordStyle, draws: _BoneDraws, returns: bool) -> _Moving:
        """A moving track before its keys are chosen: end codes as the profile's shares say
        (the last given the first), its curve through its bone's poses, how many keys it
        wants, whether it keys apart."""
        rng = self.rng
        codes = self.codes
        first = _end_code(blend(style.flat, rng.random(), FLAT_ENDS), codes["first"])
        if first == 3 and rng.random() >= style.code3:  # code 3 keys keep to their records
            first = 2
        row = list(codes["last_given_first"][first])  # the last leans on the first
        if style.ends_only and first == 0:  # code 0 at both ends and no key between: unused
            row[0] = 0.0
        last = _end_code(rng.random(), row)
        if last == 3 and first != 3 and rng.random() >= style.code3:
            last = 2
        if loop:
            last = first
        apart = rng.random() < style.apart
        spline, zero_frames = self.moving_spline(fc, level, span, loop, first, last, draws,
                                                 (channel, axis), returns, style.ends_only)
        n_inner = 0 if style.ends_only or style.middle else \
            int(density * max(fc - 2, 0) + rng.random())
        return _Moving(bone, channel, axis, span, first, last, spline, zero_frames, n_inner, apart)

    def keyed(self, plans: list[_Moving], fc: int, style: RecordStyle) -> list[_Keys]:
        """The keys of a record's moving tracks: the frames an exporter keeps of their dense
        curves (:func:`~motn_kaitai.synth.exporter.reduce_keys`), values and slopes from the curves there."""
        values, slopes = dense_curves([p.spline for p in plans], fc)
        forced = np.zeros((len(plans), fc), dtype=bool)
        for row, p in enumerate(plans):
            forced[row, p.zero_frames] = True
        if style.middle:
            forced[:, (fc - 1) // 2] = True
        # a record keyed as one: all its moving tracks one "bone", keyed on the same frames
        bones = np.array([0 if style.as_one else p.bone for p in plans], dtype=np.int64)
        together = np.array([style.as_one or p.together for p in plans], dtype=bool)
        weight = np.array([0.0 if p.apart and not p.together else BONE_KEYS for p in plans])
        keep = reduce_keys(values, slopes, np.array([p.n_inner for p in plans], dtype=np.int64),
                           forced, bones, weight, together)
        if fc > 2:  # inside, the curve's central difference: what a frame-sampling exporter sees
            slopes[:, 1:-1] = (values[:, 2:] - values[:, :-2]) / 2
        rows, cols = np.nonzero(keep)  # row-major: each row's frames ascending
        ends = np.cumsum(np.bincount(rows, minlength=len(plans))).tolist()
        frames, at, per_second = cols.tolist(), values[rows, cols].tolist(), \
            (slopes[rows, cols] * FPS).tolist()
        return [self.finish(p, values[row], slopes[row], frames[a:b], at[a:b], per_second[a:b],
                            style)
                for row, (p, a, b) in enumerate(zip(plans, [0, *ends], ends))]

    def finish(self, p: _Moving, curve: np.ndarray, curve_slopes: np.ndarray, frames: list[int],
               values: list[float], slopes: list[float], style: RecordStyle) -> _Keys:
        """A moving track's keys on ``frames`` (the curve's values and slopes per second
        there): codes as the profile's shares say, slopes flat for codes 0 and 1, split for
        code 3, now and then a step."""
        rng = self.rng
        fc = len(curve)
        if max(values) == min(values) and fc > 2:  # a return or a loop closed on too few keys:
            away = np.abs(curve[1:-1] - values[0])  # key where the curve is farthest from them
            frames = sorted({*frames, int(np.argmax(away)) + 1})
            values = curve[frames].tolist()
            slopes = (curve_slopes[frames] * FPS).tolist()
        for j in range(1, len(slopes) - 1):  # some keys take the keys' secant, not the curve's
            df = frames[j + 1] - frames[j - 1]
            if rng.random() < style.secant and df > 0:
                slopes[j] = (values[j + 1] - values[j - 1]) / df * FPS
        c = self.inner_codes(values, style, slopes)
        if style.middle and len(c) == 3 and rng.random() < MIDDLE_FLAT:
            c[1] = 1
        c[0], c[-1] = p.first, p.last
        zero = set(p.zero_frames)
        for j, f in enumerate(frames):  # code-0 runs where the curve was made 0 and flat
            if f in zero:
                c[j] = 0
        s_in, s_out = self.key_slopes(c, values, slopes)
        for i in range(len(frames) - 1):  # some segments kept between their keys
            last = i == len(frames) - 2
            if rng.random() < MONOTONE_RATES[last]:
                limit_overshoot(frames, values, s_in, s_out, c, i, MONOTONE,
                                AGAINST_LAST if last else None)
        if len(frames) > 3 and rng.random() < self.profile["repeated_frames_per_key"] * len(frames) * 1.3:
            j = rng.randrange(1, len(frames) - 2)  # a step: a second key on the same frame
            frames.insert(j + 1, frames[j])
            values.insert(j + 1, values[j] + p.span * rng.uniform(-0.1, 0.1))
            s_in.insert(j + 1, 0.0)
            s_out.insert(j + 1, 0.0)
            c.insert(j + 1, 1)
        # code 2 needs equal slopes after rounding: let the encoder choose between 2 and 3
        # where the draw said "one slope" (code 3 stays 3, equal slopes or not)
        return _Keys(p.bone, p.channel, p.axis, frames, values, s_in, s_out,
                     [cc if cc != 2 else None for cc in c])

    def inner_codes(self, values: list[float], style: RecordStyle, slopes: list[float]
                    ) -> list[int]:
        """Codes of the keys between the first and the last: flat tangents (1) on a few
        tracks (the profile's share, tipped by the record's rate), a few keys each and
        mostly at extrema, keys whose ``slopes`` are 0 first (the game hardly ever stores a
        flat tangent as code 2: they are code 1 on any track); split tangents (3) at the
        record's own rate; else one slope (2)."""
        rng = self.rng
        codes = self.codes
        n = len(values)
        c = [2] * n
        flat = {j for j in range(1, n - 1) if slopes[j] == 0.0}
        if n > 2 and rng.random() < min(codes["code1_tracks"] * style.code1, 0.95):
            wanted = int(quantile_draw(rng.random(), codes["code1_keys"], self.quantiles)
                         + rng.random()) - len(flat)
            turns = [j for j in range(1, n - 1) if j not in flat and
                     (values[j] - values[j - 1]) * (values[j + 1] - values[j]) <= 0]
            others = [j for j in range(1, n - 1) if j not in turns and j not in flat]
            rng.shuffle(turns)
            rng.shuffle(others)
            for _ in range(max(wanted, 0 if flat else 1)):  # a turn, as the profile's share
                pool = turns if rng.random() < codes["code1_at_extrema"] else others  # says
                if pool:
                    c[pool.pop()] = 1
        for j in flat:
            c[j] = 1
        inner = codes["inner"]
        p3 = min(inner[3] / max(inner[2] + inner[3], 1e-9) * style.code3 * CODE3_TOPUP, 0.9)
        for j in range(1, n - 1):
            if c[j] == 2 and rng.random() < p3:
                c[j] = 3
        return c

    def key_slopes(self, c: list[int], values: list[float], slopes: list[float]
                   ) -> tuple[list[float], list[float]]:
        """(in, out) slopes per key: flat for codes 0 and 1 (code 0 also zeroes the value),
        split about the curve's slope for code 3."""
        rng = self.rng
        codes = self.codes
        n = len(c)
        s_in, s_out = list(slopes), list(slopes)
        for j in range(n):
            if c[j] in (0, 1):
                s_in[j] = s_out[j] = 0.0
                if c[j] == 0:
                    values[j] = 0.0
            elif c[j] == 3:
                if j == 0 and rng.random() < codes["code3_first_in_zero"]:
                    s_in[j] = 0.0
                elif j == n - 1 and rng.random() < codes["code3_last_out_zero"]:
                    s_out[j] = 0.0
                else:
                    s_in[j], s_out[j] = code3_slopes(rng, slopes[j])
        return s_in, s_out

    # --- records ------------------------------------------------------------------------------
    def frame_count(self) -> tuple[int, float]:
        """A record's frame count (a common one with its share, else from the others'
        quantiles) and its rank among the profile's (long records are busier)."""
        rng = self.rng
        u = rng.random()
        acc = 0.0
        fc = None
        for value, share in self.profile["frame_count_common"].items():
            acc += share
            if u < acc:
                fc = int(value)
                break
        if fc is None:
            rest = (u - acc) / (1.0 - acc) if acc < 1.0 else 0.0
            fc = max(2, int(round(quantile_draw(rest, self.profile["frame_count_rest"],
                                                self.quantiles))))
        return fc, quantile_rank(fc + rng.uniform(-0.5, 0.5), self.profile["frame_count"],
                                 self.quantiles)

    def size_rank(self, tracks: int) -> float:
        """A uniform draw at the rank of ``tracks`` among the profile's layouts (by records):
        records with many tracks leave fewer of them unused."""
        below = sum(w for n, w in self.layout_sizes if n < tracks)
        equal = sum(w for n, w in self.layout_sizes if n == tracks)
        total = sum(w for _, w in self.layout_sizes) or 1
        return (below + self.rng.random() * equal) / total

    def state_draws(self, loadings: np.ndarray, u_frames: float, still: float = 0.0
                    ) -> list[tuple[float, float]]:
        """Per track of a layout the uniforms of its unused and constant choices, drawn from
        the layout's factor model (``loadings``, ``stats._state_loadings``) given the
        record's frame-count rank; ``still`` lowers the constant latents (more constant)."""
        rng, normal = self.rng, NormalDist()
        frame, rows = loadings[0], loadings[1:]
        # the factors given the frame rank's normal score: mean frame * z, covariance
        # I - frame frame^T, whose square root is I - c frame frame^T
        z = normal.inv_cdf(min(max(u_frames, 1e-6), 1 - 1e-6))
        norm2 = float(frame @ frame)
        c = (1 - np.sqrt(1 - norm2)) / norm2 if 0 < norm2 < 1 else 0.0
        g = np.array([rng.gauss(0.0, 1.0) for _ in frame])
        factors = frame * z + g - c * frame * float(frame @ g)
        own = np.array([rng.gauss(0.0, 1.0) for _ in rows])
        latent = rows @ factors + np.sqrt(np.maximum(1 - (rows ** 2).sum(axis=1), 0.0)) * own
        half = len(rows) // 2
        latent[half:] -= still
        u = [0.5 * (1.0 + math.erf(x / _SQRT2)) for x in latent.tolist()]  # normal.cdf, faster
        return list(zip(u[:half], u[half:]))

    def keyframed(self, loop: bool) -> Record:
        rng = self.rng
        rigs = self.profile["rigs"]
        rig_entry = rng.choices(rigs, weights=[r["records"] for r in rigs])[0]
        layouts = rig_entry["layouts"]
        index = rng.choices(range(len(layouts)), weights=[lay["records"] for lay in layouts])[0]
        layout = layouts[index]
        rig = int(rig_entry["rig"])
        fc, u_frames = self.frame_count()
        style = RecordStyle.draw(rng)
        # a pose at each end, nothing between
        style.ends_only = rng.random() < self.by_length("ends_only_by_length", "share", fc)
        style.as_one = rng.random() < AS_ONE
        style.split_constant = rng.random() < SPLIT_CONSTANT
        middle = self.profile.get("middle_pose", {})
        style.middle = fc > 2 and not style.ends_only and \
            rng.random() < middle.get(str(fc), middle.get("rest", 0.0))
        if style.middle:  # out to a pose and back: flat keys, mostly
            style.flat = max(style.flat, MIDDLE_ENDS_FLAT)
        n_tracks = sum(bin(mask).count("1") for _, mask in layout["bones"])
        context = blend(self.size_rank(n_tracks), u_frames, 0.5)
        style.state = blend(context, style.state, CONTEXT_STATE)
        style.span = blend(u_frames, style.span, CONTEXT_SPAN)
        style.still = blend(u_frames, style.still, CONTEXT_STILL)
        style.ret = blend(1.0 - u_frames, style.ret, CONTEXT_RETURN)
        shared_frames = [0, (fc - 1) // 2, fc - 1] if style.middle else pose_frames(
            rng, fc, style.burst, gap_scale(self.keys_per_frame(style.density)))
        shared_latent = walk(rng, shared_frames)
        done: dict[int, BonePoses] = {}
        drawn: list[_Keys | _Moving] = []
        shares = iter(zip(layout["zero"], layout["constant"]) if "zero" in layout else [])
        loadings = self.state_factors.get(layout_name(rig_entry["rig"], index))
        state_list: list[tuple[float, float]] = []
        if loadings is not None:  # the layout's factor model, where the profile has one
            state_list = self.state_draws(loadings, u_frames, MIDDLE_STILL if style.middle else 0.0)
            # every one of the game's out-and-back clips moves: draw again until one of ours does
            for _ in range(MIDDLE_TRIES if style.middle and "zero" in layout else 0):
                if any(_drawn_state(*u, zero, constant) == 2 for u, zero, constant
                       in zip(state_list, layout["zero"], layout["constant"])):
                    break
                state_list = self.state_draws(loadings, u_frames, MIDDLE_STILL)
        states = iter(state_list)
        for bone, mask in layout["bones"]:
            draws = self.bone_draws(bone, rig, fc, style, shared_frames, shared_latent, done)
            drawn += [self.track(bone, slot, fc, rig, loop, style, draws, next(shares, None),
                                 next(states, None))
                      for slot in range(6) if mask >> (5 - slot) & 1]
        plans = [t for t in drawn if isinstance(t, _Moving)]
        together = {bone: rng.random() < style.together for bone, _ in layout["bones"]}
        for p in plans:
            p.together = together[p.bone]
        keyed = iter(self.keyed(plans, fc, style) if plans else [])
        tracks = [next(keyed) if isinstance(t, _Moving) else t for t in drawn]
        arrays = many_track_arrays([k.channel == "rot" for k in tracks], [k.frames for k in tracks],
                                   [k.values for k in tracks], [k.slope_in for k in tracks],
                                   [k.slope_out for k in tracks], [k.codes for k in tracks])
        return keyframed_record(fc, [Track(k.bone, k.channel, k.axis, *a, rig=rig)
                                     for k, a in zip(tracks, arrays)], rig=rig)

    def sampled(self) -> Record:
        """Header (frames, 0x8000|rig, stride, u4 mask, 21, 0), then per frame a binary16 root
        position and int16 angles, all smooth."""
        rng = self.rng
        sp = self.profile["sampled"]
        stride = int(_pick(rng, sp["len_frame"]))
        rig = int(_pick(rng, sp["rigs"]))
        fc = max(2, int(round(_quantile(rng, sp["frame_count"], self.quantiles))))
        n_angles = (stride - 6) // 2
        root = [self.curve(fc, lv, sp_, False, False).dense()
                for lv, sp_ in ((0.0, 0.1), (1.0, 0.05), (0.0, 0.6))]
        angles = [self.curve(fc, rng.uniform(-0.3, 0.3), rng.uniform(0.0, 0.4), False,
                             False).dense() for _ in range(n_angles)]
        # The bone mask must select exactly the frame's words (kinds.sampled_columns): the
        # retail file's two masks, bones 31/32/34/36 (16 words) and the rig-0xd set (49 words).
        mask = {32: 0x80000000 | 21 << 32, 98: 0xD62552A2 | 21 << 32}[stride]
        out = bytearray(struct.pack("<3HI2H", fc, NOT_KEYFRAMED_BIT | rig, stride,
                                    mask & 0xFFFFFFFF, mask >> 32, 0))
        for i in range(fc):
            out += np.array([r[i] for r in root], dtype="<f2").tobytes()
            out += struct.pack(f"<{n_angles}h", *(_angle16(a[i]) for a in angles))
        return Record("sampled", fc, rig_info=NOT_KEYFRAMED_BIT | rig, raw=bytes(out))

    def prop(self) -> Record:
        """Header (frames, 0xffff, 0x3c00, 0, nodes, 0), 32-byte nodes, then the smooth arrays
        the nodes point at: (frames + 1) x 3 scales for the first node, (frames + 1) int16
        angles per animated axis."""
        rng = self.rng
        pp = self.profile["prop"]
        fc = max(2, int(round(_quantile(rng, pp["frame_count"], self.quantiles))))
        n_nodes = max(1, int(round(_quantile(rng, pp["nodes"], self.quantiles))))
        n = fc + 1
        nodes, arrays = bytearray(), bytearray()
        ofs = RECORD_HEADER["prop"] + PROP_NODE_SIZE * n_nodes
        for k in range(n_nodes):
            scale_ofs = 0
            if k == 0:
                scale_ofs = ofs + len(arrays)
                scale = self.curve(n, 1.0, 0.1, True, True).dense()
                arrays += np.repeat(scale, 3).astype("<f2").tobytes()
            node = struct.pack("<H3e", scale_ofs, 1.0, 1.0, 1.0)
            for _ in range(3):
                if rng.random() < 0.5:
                    angle_ofs = ofs + len(arrays)
                    a = self.curve(n, rng.uniform(-1, 1), rng.uniform(0.1, 1.5), True,
                                   True).dense()
                    arrays += struct.pack(f"<{n}h", *(_angle16(x) for x in a))
                    node += struct.pack("<Hh", angle_ofs, 0)
                else:
                    node += struct.pack("<Hh", 0, _angle16(rng.uniform(-0.5, 0.5)))
            for _ in range(3):
                node += struct.pack("<He", 0, rng.uniform(-0.5, 0.5))
            nodes += node
        raw = struct.pack("<6H", fc, PROP_RIG_WORD, 0x3C00, 0, n_nodes, 0) + bytes(nodes) + bytes(arrays)
        return Record("prop", fc, rig_info=PROP_RIG_WORD, raw=raw)

    def record(self, loop: bool) -> Record:
        kinds = self.profile["kinds"]
        kind = "keyframed" if loop else _pick(self.rng, kinds)
        return self.keyframed(loop) if kind == "keyframed" else getattr(self, kind)()

    # --- extra data -----------------------------------------------------------------------------
    def extra(self, fc: int) -> bytes:
        rng = self.rng
        ep = self.profile["extra"]
        if rng.random() < ep["minimal"]:
            return bytes(16)
        flags = int(_pick(rng, ep["flags"]))
        head = struct.pack("<3I", flags, 0, 0)
        cmds = b""
        for op in map(int, _pick(rng, ep["commands"]).split()):
            cmds += bytes([op]) + bytes(EXTRA_COMMAND_SIZES[op & 0x1F] - 1)
        if rng.random() >= ep["event_list"]:
            return head + cmds + bytes(4)
        n = max(0, int(round(_quantile(rng, ep["events"], self.quantiles))))
        frames = sorted(int(_quantile(rng, ep["event_frame"], self.quantiles) * (fc - 1)) for _ in range(n))
        events = b"\x08\0\0\0"
        for f in frames:
            kind = int(_pick(rng, ep["event_types"]))
            params = ep["event_params"].get(str(kind)) or {"0": 1}
            param = int(_pick(rng, params))
            if kind == 0 and param == 0 and f == 0:
                param = 1  # the zero word would end the list
            events += struct.pack("<HBB", f, kind, param) + bytes(event_arg_size(kind))
        return head + cmds + events + bytes(4)


def _angle16(radians: float) -> int:
    """A 16-bit angle (0x10000 = one turn), wrapped into int16."""
    v = int(round(radians / _TWO_PI * 65536.0)) & 0xFFFF
    return v - 0x10000 if v >= 0x8000 else v


def _name_group(rng: random.Random, profile: dict[str, Any], k: int) -> list[str]:
    """The entry names of record number ``k``: one name, a mirrored _L/_R pair, or aliases."""
    size = int(_pick(rng, profile["names"]["sharing"]))
    base = f"GEN_MOTION_{k:04d}"
    if size == 2 and rng.random() < profile["names"]["mirrored_pairs"]:
        return [base + "_L", base + "_R"]
    return [base] + [f"{base}_ALIAS_{i}" for i in range(1, size)]


def _fit_names(names: list[str], room: int, k: int, loop: bool) -> list[str]:
    """At most ``room`` of ``names``; half a mirrored pair becomes one plain name."""
    if len(names) <= room:
        return names
    if names[0].endswith(("_L", "_L_LP")):
        return [f"GEN_MOTION_{k:04d}" + ("_LP" if loop else "")]
    return names[:room]


#: Bytes per entry of the game's file, to size the fallback alias group for a target size.
_BYTES_PER_ENTRY = 1170


def generate_realistic(seed: int = 0, *, sequences: int | None = None,
                       target_size: int | None = None,
                       profile: dict[str, Any] | None = None) -> MotnFile:
    """A MOTN model drawn from the statistics of the game's file (see the module doc).

    Args:
        seed:        the random seed; the same arguments always give the same bytes.
        sequences:   number of table entries (default :data:`DEFAULT_SEQUENCES` when no
                     ``target_size`` is given).
        target_size: add sequences until the file is at least this many bytes (and, with
                     ``sequences``, stop at whichever limit comes first).
        profile:     the statistics (default: the bundled ``realistic-profile.json``).
    """
    if sequences is not None and sequences < 1:
        raise MotnError(f"sequences must be at least 1, not {sequences}")
    if target_size is not None and target_size < 1:
        raise MotnError(f"target size must be at least 1 byte, not {target_size}")
    if sequences is None and target_size is None:
        sequences = DEFAULT_SEQUENCES
    g = _Realistic(seed, profile or load_profile())
    rng = g.rng
    expected = sequences if sequences is not None else (target_size or 0) // _BYTES_PER_ENTRY
    fallback = int(round(g.profile["names"]["largest_group"] * expected))
    ep = g.profile["extra"]
    records: list[Record] = []
    entries: list[Sequence] = []
    blocks: list[bytes] = []
    size = HEADER_SIZE + TRAILER_LEN
    k = 0
    while not ((sequences is not None and len(entries) >= sequences)
               or (target_size is not None and size >= target_size)):
        loop = False
        if k == 0 and fallback >= 2:  # the game's file names one record by many fallback entries
            names = ["GEN_FALLBACK"] + [f"GEN_FALLBACK_{i}" for i in range(1, fallback)]
        else:
            names = _name_group(rng, g.profile, k)
            if k == 1:  # every file shows a mirrored pair and a loop, however small
                names = [f"GEN_MOTION_{k:04d}_L", f"GEN_MOTION_{k:04d}_R"]
            # records 3 and 4 are the rare kinds, never loops (a loop is keyframed)
            loop = k == 2 or (k not in (3, 4)
                              and rng.random() < g.profile["names"]["loop"] * len(names))
            if loop:
                names = [n + "_LP" for n in names]
        if k in (3, 4):  # every file of five records or more has both rare kinds
            rec = g.sampled() if k == 3 else g.prop()
        else:
            rec = g.keyframed(False) if k == 0 else g.record(loop)
        if sequences is not None:
            names = _fit_names(names, sequences - len(entries), k, loop)
        records.append(rec)
        size += len(encode_record(rec))
        for name in names:
            # entries share blocks (often those of one record): reuse a recent one sometimes
            if blocks and rng.random() < ep["shared_entries"] / 2:
                extra = rng.choice(blocks[-4:])
            else:
                extra = g.extra(rec.frame_count)
                blocks.append(extra)
                size += len(extra)
            entries.append(Sequence(name=name, record=rec, extra=extra))
            size += ENTRY_SIZE + NAME_POINTER_SIZE + len(name) + 1
        k += 1
    rng.shuffle(entries)  # table order differs from data order, as in the game's file
    for i, s in enumerate(entries):
        s.index = i
    used: list[bytes] = []
    for s in entries:  # file order of the blocks: first use
        if not any(s.extra is u for u in used):
            used.append(s.extra)
    trailer = f"motn-kaitai realistic {seed}\n".encode("ascii")[:TRAILER_LEN - 1].ljust(TRAILER_LEN, b"\0")
    return MotnFile(sequences=entries, records=records, extra_blocks=used, trailer=trailer)
