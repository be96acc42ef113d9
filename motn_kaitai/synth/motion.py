"""Whole-record motion for the realistic profile: the curves and key frames of a record's tracks.

Game motion is made per record and per bone, not per track (docs/REALISM.md measures it):
an animator poses whole bones on shared frames, so a bone's axes are keyed together and move
together, mirrored limbs move in or out of phase, poses hold and then change fast, clips ease
and settle at their ends, and whole records are busy or static, dense or sparse. This module
draws that structure; ``realistic`` turns its key frames, values and slopes into keys.

- :class:`RecordStyle`: a record's latent draws (how busy, dense and wide it is, how often it
  holds, how many code-3 keys); the per-track draws of ``realistic`` are blended with them by
  :func:`blend`, which keeps every per-slot distribution of the profile exact while making
  the tracks of one record alike.
- :func:`pose_frames`: a bone's pose frames, bursty (a few frames apart, then long gaps).
- :class:`BonePoses`: a bone's latent pose values on those frames, shared by its axes (and
  partly by its mirror and the whole record), with holds, returns and end holds.
- :class:`Spline`: the C1 cubic through an axis's poses (:func:`smooth_slopes`, eased per
  pose), evaluated at every frame by :func:`dense_curves` (the library's own Hermite segment,
  :func:`motn_kaitai.evaluate.hermite_cubic`): the dense curve whose keys ``exporter`` keeps
  where a key-reducing exporter would.

Only ``random.Random`` and IEEE-exact arithmetic (+, -, *, /) are used, so the bytes do not
depend on the platform's math library. The constants below are shape parameters set against
``tools/realism``: numbers of our own, not figures of the game's file.
"""
from __future__ import annotations

import bisect
import random
from dataclasses import dataclass

import numpy as np

from ..evaluate import cubic_at, cubic_slope_at, hermite_cubic

__all__ = ["RecordStyle", "blend", "gap_scale", "pose_frames", "BonePoses", "Spline", "dense_curves",
           "quantile_draw", "quantile_rank", "quantile_mean", "code3_slopes", "smooth_slopes"]

#: Weight of the record's latent in a bone's draw, and of the bone's in a track's (state:
#: unused or used; still: constant or moving; density: keys per frame; span: how far it moves).
STATE_WEIGHTS = (0.8, 0.6)
STILL_WEIGHTS = (0.8, 0.6)
DENSITY_WEIGHTS = (0.6, 0.6)
SPAN_WEIGHTS = (0.45, 0.45)
#: Weight of a record's context (its frame count's and track count's ranks) in its state
#: draw: long records and records of many tracks leave fewer tracks unused.
CONTEXT_STATE = 0.4
#: Weight of a record's frame count's rank in its span draw: short clips move less.
CONTEXT_SPAN = 0.3
#: Weight of a record's frame count's rank in its still draw: long clips keep fewer tracks
#: constant (the game's moving share, median per record, rises from 0.49 below 16 frames to
#: 0.78 from 60; docs/REALISM.md).
CONTEXT_STILL = 0.3
#: Weight of a record's frame count's rank in its return draw: long clips return to their
#: first value more often (the game's tracks back within 2 % of their range: 17 % below 16
#: frames, 32 % from 40; docs/REALISM.md).
CONTEXT_RETURN = 0.15
#: Weight of a track's span draw in its density draw: tracks that move far take more keys.
SPAN_KEYS = 0.4
#: A track's slope at its first and last frame against its curve's: clips start about as fast
#: as they move and slow into their last frame (the last step a third of the mean at the median).
START_EASE, END_EASE = (0.4, 1.0), (0.0, 0.6)
#: Share of its last move that a clip keeps (it settles into its last pose), unless it loops or
#: returns to its first.
SETTLE = (0.0, 0.6)
#: Pose gaps: short (1-3 frames) with the record's burst share, else medium, sometimes long.
SHORT_GAP, MEDIUM_GAP, LONG_GAP = (1, 3), (4, 10), (11, 24)
#: Share of a bone's latent that comes from the record's, of an axis's from its bone's, and of
#: a mirrored limb's from its partner's.
RECORD_SHARE, BONE_SHARE, MIRROR_SHARE = (0.2, 0.7), (0.1, 0.9), 0.85
#: Pose gaps against key gaps (1: a bone poses about as often as its tracks key), the mean
#: gap of :func:`pose_frames` at scale 1, and the bounds of the scale.
POSES_PER_KEY, MEAN_GAP, GAP_SCALE_RANGE = 0.7, 7.3, (0.3, 4.0)
#: Ranges of a record's style draws: share of short pose gaps, chance of a hold and of an end
#: hold.
BURST, HOLD, END_HOLD = (0.0, 0.3), (0.0, 0.6), (0.3, 0.95)
#: Weight of the record's latent in a bone's return draw, and of the bone's in a track's: the
#: game's records return to their first pose as wholes or not at all (docs/REALISM.md).
RETURN_WEIGHTS = (0.9, 0.9)
#: Where, as a share of its poses, a returning axis is back at its first pose.
RETURN_AT = (0.4, 1.0)
#: Share of its end-to-start drift that a walk gives back, drawn per walk (above 1 it swings
#: back past its start: motion that goes out and comes back).
BRIDGE = (0.0, 1.5)
#: How far a mirrored limb's axis leans on its partner's same axis, and how often in phase.
MIRROR_AXIS_SHARE, MIRROR_IN_PHASE = (0.6, 1.0), 0.65
#: How much more a frame weighs, when an exporter chooses a track's keys, that its bone's
#: other axes already key (synth/exporter.py).
BONE_KEYS = 0.3
#: How much of a pose's speed carries to the next (the rest is drawn afresh).
WALK_MEMORY = 0.6
#: Pose noise on top of the walk, relative to its range (turns between poses).
WALK_JITTER = 0.9
#: A bone poses on the record's frames with this probability (else on frames of its own).
RECORD_FRAMES = 0.75
#: Per-record code-3 rate relative to the profile's share: quantiles of the multiplier (a third
#: of the records have none, a few have many), its probabilities, and its mean (to divide by).
CODE3_RATE = ([0.0, 0.0, 0.3, 1.0, 2.3, 4.0, 12.0, 20.0],
              [0.0, 0.36, 0.5, 0.75, 0.9, 0.95, 0.99, 1.0])
#: Per-record code-1 rate relative to the profile's share (quantiles and probabilities):
#: some records key mostly flat tangents, others hardly any.
CODE1_RATE = ([0.25, 0.45, 0.7, 1.0, 1.4, 1.8, 2.3], [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0])
#: Per record, the chance that a track keys frames of its own (quantiles, probabilities):
#: most records key a bone's axes together, a few key each axis apart.
APART = ([0.0, 0.0, 0.05, 0.2, 0.9], [0.0, 0.4, 0.7, 0.88, 1.0])
#: A pose's tangent is at most this many times the gentler secant beside it (3 keeps a
#: cubic monotone between monotone poses; 2 measured closer to the game's curves).
CLAMP = 2.0
#: A key segment's slopes in units of its step over its length: up to this length a cubic
#: whose slopes follow its step stays between its two keys (Fritsch-Carlson's 3).
MONOTONE = 3.0
#: Share of the inner and of the last segments whose slopes are held to MONOTONE, and how far
#: (same units) the slope into a last segment may point against its step: the keys of a
#: sampled curve overshoot their last key twice as often as the game's (docs/REALISM.md).
MONOTONE_RATES, AGAINST_LAST = (0.25, 0.6), 0.3
#: Share of records whose constant tracks may start on a code-3 key: the game's such tracks
#: (5 % of its constant ones) sit in a fifth of its records, about three to a record.
SPLIT_CONSTANT = 0.27
#: Out-and-back records (keys at the ends and the middle only, the profile's
#: ``middle_pose``): the share of their tracks whose middle key is flat, how far their end
#: codes lean to flat (a ``flat`` draw at least this), and how far their tracks lean to
#: constant (latent units: the game's are 65 % constant, 20 % moving, 16 % unused).
MIDDLE_FLAT, MIDDLE_ENDS_FLAT, MIDDLE_STILL = 0.94, 0.9, 2.0
#: Per record, the chance that a bone keys all its moving axes on the same frames (quantiles,
#: probabilities): a third of the game's records have no such bone, a tenth mostly such bones.
TOGETHER = ([0.0, 0.0, 0.1, 0.35, 0.7, 1.0], [0.0, 0.3, 0.5, 0.75, 0.9, 1.0])
#: Per record, the share of inner keys whose tangent is the keys' own secant, neighbour to
#: neighbour (quantiles, probabilities): a quarter of the game's records have hardly any
#: such key, a tenth mostly such keys (docs/REALISM.md).
SECANT_RATE = ([0.0, 0.0, 0.03, 0.18, 0.5, 0.75, 0.9], [0.0, 0.2, 0.3, 0.5, 0.75, 0.9, 1.0])
#: A pose's tangent against its smooth one, drawn per pose of a bone (quantiles,
#: probabilities): an animator eases into some poses and pushes through others, so curves
#: change speed at their poses as the game's do (rougher than one smooth spline; the keys
#: still sample the curve, so their slopes agree with it: docs/REALISM.md).
POSE_EASE = ([0.0, 0.3, 0.8, 1.0, 1.3, 2.0], [0.0, 0.1, 0.25, 0.5, 0.8, 1.0])
#: Share of records that key every moving track on the same frames (the game's file: 4.3 %
#: of its records key 80 % of their moving tracks or more on one set of inner frames).
AS_ONE = 0.03
#: Weight of the record's ``flat`` draw in a track's first and last codes.
FLAT_ENDS = 0.6
#: Code-3 keys among the inner ones that are not code 1, on top of the profile's share: what
#: the records that key flat tangents and the sparse records take back (tools/corpus-compare).
CODE3_TOPUP = 1.2
#: Code-3 keys: share whose two slopes are equal, and quantiles of out / in for the others.
CODE3_EQUAL = 0.27
CODE3_RATIO = ([0.02, 0.03, 0.27, 0.67, 1.35, 8.0, 16.0], [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0])


def quantile_draw(u: float, points: list[float], probabilities: list[float]) -> float:
    """The value at probability ``u`` of the distribution given by its quantiles
    (piecewise-linear inverse CDF; ``u`` is mapped onto the probabilities' range)."""
    if not points:
        return 0.0
    u = u * (probabilities[-1] - probabilities[0]) + probabilities[0]
    i = min(max(bisect.bisect_right(probabilities, u) - 1, 0), len(points) - 2)
    p0, p1 = probabilities[i], probabilities[i + 1]
    t = (u - p0) / (p1 - p0) if p1 > p0 else 0.0
    return points[i] + t * (points[i + 1] - points[i])


def quantile_rank(x: float, points: list[float], probabilities: list[float]) -> float:
    """The probability, in [0, 1], at which :func:`quantile_draw` gives ``x`` (its inverse:
    the piecewise-linear CDF; 0 below the first point, 1 above the last)."""
    if not points or x <= points[0]:
        return 0.0
    if x >= points[-1]:
        return 1.0
    i = bisect.bisect_right(points, x) - 1
    p = probabilities[i] + (probabilities[i + 1] - probabilities[i]) * (x - points[i]) / (
        points[i + 1] - points[i])
    return (p - probabilities[0]) / (probabilities[-1] - probabilities[0])


def quantile_mean(points: list[float], probabilities: list[float]) -> float:
    """The mean of the distribution :func:`quantile_draw` draws from."""
    span = probabilities[-1] - probabilities[0]
    return sum((p1 - p0) * (x0 + x1) / 2 for x0, x1, p0, p1 in
               zip(points, points[1:], probabilities, probabilities[1:])) / span


def blend(shared: float, own: float, weight: float) -> float:
    """A uniform draw that leans on ``shared`` by ``weight`` (a copula of two uniforms).

    ``x = weight * shared + (1 - weight) * own`` has a trapezoidal distribution; its CDF maps
    it back to a uniform, so a quantile drawn with the result keeps its distribution exactly,
    while draws blended with the same ``shared`` value are alike.
    """
    a, b = weight, 1.0 - weight
    lo, hi = (a, b) if a < b else (b, a)
    x = a * shared + b * own
    if lo <= 0.0:
        return x
    if x < lo:
        return x * x / (2 * a * b)
    if x <= hi:
        return (x - lo / 2) / hi
    return 1.0 - (1.0 - x) * (1.0 - x) / (2 * a * b)


@dataclass
class RecordStyle:
    """A record's latent draws, each a uniform in [0, 1) unless said otherwise."""

    state: float      #: low: many unused tracks
    still: float      #: low: many constant tracks among the used ones (a static record)
    density: float    #: low: few keys per frame
    span: float       #: low: small moves
    burst: float      #: share of short pose gaps
    hold: float       #: chance that a pose holds the previous one
    end_hold: float   #: chance that a bone settles into a hold at the end
    ret: float        #: low: tracks return to their first value at the end
    code3: float      #: multiplier of the profile's code-3 share (0 for a third of records)
    code1: float = 1.0  #: multiplier of the profile's code-1 (flat tangent) share
    flat: float = 0.5   #: the uniform behind ``code1``: high, flat first and last keys too
    apart: float = 0.0  #: chance that a track keys frames of its own, not its bone's
    together: float = 0.0  #: chance that a bone keys all its moving axes on the same frames
    ends_only: bool = False  #: every track keyed at its first and last frame only
    secant: float = 0.0  #: share of inner keys whose tangent is the keys' own secant
    as_one: bool = False  #: every moving track keyed on the same frames
    split_constant: bool = False  #: its constant tracks may start on a code-3 key
    middle: bool = False  #: out and back: every moving track keyed at its ends and middle only

    @classmethod
    def draw(cls, rng: random.Random) -> RecordStyle:
        code3 = quantile_draw(rng.random(), *CODE3_RATE) / 1.12  # 1.12: the table's mean
        flat = rng.random()
        code1 = quantile_draw(flat, *CODE1_RATE) / quantile_mean(*CODE1_RATE)
        return cls(state=rng.random(), still=rng.random(), density=rng.random(), span=rng.random(),
                   burst=rng.uniform(*BURST), hold=rng.uniform(*HOLD),
                   end_hold=rng.uniform(*END_HOLD), ret=rng.random(), code3=code3,
                   code1=code1, flat=flat,
                   apart=quantile_draw(rng.random(), *APART),
                   together=quantile_draw(rng.random(), *TOGETHER),
                   secant=quantile_draw(rng.random(), *SECANT_RATE))


def gap_scale(keys_per_frame: float) -> float:
    """How much longer than :func:`pose_frames`'s own gaps a bone's pose gaps are, so that
    it poses about as often as its tracks key (dense keys carry detail, sparse ones do not)."""
    if keys_per_frame <= 0.0:
        return GAP_SCALE_RANGE[1]
    return min(max(POSES_PER_KEY / (keys_per_frame * MEAN_GAP), GAP_SCALE_RANGE[0]),
               GAP_SCALE_RANGE[1])


def pose_frames(rng: random.Random, frame_count: int, burst: float, scale: float = 1.0
                ) -> list[int]:
    """Frames 0 .. frame_count - 1 with poses between: gaps short with share ``burst``,
    else medium, one in five of those long, medium and long ones ``scale`` times as long."""
    last = frame_count - 1
    frames = [0]
    while frames[-1] < last:
        r = rng.random()
        if r < burst:
            step = rng.randint(*SHORT_GAP)
        else:
            gap = LONG_GAP if r > 1 - (1 - burst) * 0.2 else MEDIUM_GAP
            step = max(1, int(rng.randint(*gap) * scale + 0.5))
        frames.append(min(frames[-1] + step, last))
    if len(frames) > 2 and frames[-1] - frames[-2] < 2:
        del frames[-2]  # no one-frame last segment: it would make a steep end
    if len(frames) == 2 and last > 1:  # a pose between: a return or a loop has somewhere to go
        frames.insert(1, rng.randint(1, last - 1))
    return frames


def walk(rng: random.Random, frames: list[int]) -> list[float]:
    """Pose values on ``frames`` that move with a wandering speed (not white noise: a pose
    a frame after another is near it), pulled part of the way back to where they began
    (motion goes out and comes back), scaled into [-0.5, 0.5]."""
    speed, value, out = 0.0, 0.0, [0.0]
    for f0, f1 in zip(frames, frames[1:]):
        speed = WALK_MEMORY * speed + (1 - WALK_MEMORY) * rng.uniform(-1.0, 1.0)
        value += speed * (f1 - f0)
        out.append(value)
    pull, length = rng.uniform(*BRIDGE) * out[-1], frames[-1] - frames[0]
    if length > 0:
        out = [v - pull * (f - frames[0]) / length for v, f in zip(out, frames)]
    size = max(out) - min(out)
    out = [v + WALK_JITTER * size * rng.uniform(-0.5, 0.5) for v in out]
    lo, hi = min(out), max(out)
    scale = 1.0 / (hi - lo) if hi > lo else 0.0
    return [(v - lo) * scale - 0.5 for v in out]


class BonePoses:
    """A bone's latent pose values on its pose frames, in [-0.5, 0.5] before scaling.

    Each axis is a mix of this latent and a latent of its own (:meth:`axis`), so axes move
    together; a mirrored limb's latent leans on its partner's, with either sign.
    """

    def __init__(self, rng: random.Random, frames: list[int], style: RecordStyle,
                 record: list[float] | None, partner: BonePoses | None) -> None:
        self.rng, self.frames = rng, frames
        n = len(frames)
        own = walk(rng, frames)
        if record is not None:
            w = rng.uniform(*RECORD_SHARE)
            own = [w * r + (1 - w) * o for r, o in zip(record, own)]
        #: The mirrored limb's poses (on the same frames), whose axes this bone's lean on.
        self.partner = partner
        if partner is not None:
            sign = 1.0 if rng.random() < 0.5 else -1.0
            own = [MIRROR_SHARE * sign * m + (1 - MIRROR_SHARE) * o
                   for m, o in zip(partner.latent, own)]
        self.latent: list[float] = own
        #: Each axis's raw poses as drawn, by (channel, axis), for the mirrored limb.
        self.axes: dict[tuple[str, str], list[float]] = {}
        #: Pose i repeats pose i - 1 (a hold): the bone's axes hold together.
        self.held = [False] + [rng.random() < style.hold for _ in range(n - 1)]
        #: The pose a return is back at the first by (the bone's axes return together).
        self.return_at = int(n * rng.uniform(*RETURN_AT) + 0.5)
        if n > 3 and rng.random() < style.end_hold:
            self.held[-1] = True
        if n > 1 and all(self.held[1:]):  # a bone that never leaves its first pose is constant
            self.held[rng.randrange(1, n)] = False
        #: Each pose's tangent against its smooth one (the bone's axes ease together).
        self.ease = [quantile_draw(rng.random(), *POSE_EASE) for _ in range(n)]

    def axis(self, loop: bool, key: tuple[str, str], moving_ends: tuple[bool, bool] = (False, False),
             returns: bool = False) -> tuple[list[float], list[bool]]:
        """One axis's raw poses and which of them hold: the bone's latent mixed with the axis's
        own (and, for a mirrored limb, with its partner's same axis, in or out of phase),
        holds applied, a loop (or a return, when ``returns``) closing on the first pose
        exactly. ``moving_ends``: the
        first or the last key has a slope (code 2 or 3), so the bone's holds at that end
        do not reach this axis (the game's tracks that hold at an end key it flat)."""
        rng = self.rng
        w = rng.uniform(*BONE_SHARE)
        sign = 1.0 if rng.random() < 0.5 else -1.0
        free = [sign * w * v + (1 - w) * o for v, o in zip(self.latent, walk(rng, self.frames))]
        other = self.partner.axes.get(key) if self.partner is not None else None
        if other is not None:
            lean = rng.uniform(*MIRROR_AXIS_SHARE) * (1.0 if rng.random() < MIRROR_IN_PHASE else -1.0)
            free = [lean * m + (1 - abs(lean)) * v for m, v in zip(other, free)]
        self.axes[key] = free
        held = self.held[:]
        n = len(held)
        for moving, inward in zip(moving_ends, (range(1, n), range(n - 1, 0, -1))):
            if not moving:
                continue
            for i in inward:  # the end's run of holds, from the end in
                if not held[i]:
                    break
                held[i] = False
        raw = self._closed(self._holding(free, held), loop, held, returns)
        if max(raw) == min(raw):  # holds and the return left nothing to move: no holds then
            held = [False] * len(held)
            raw = self._closed(free, loop, held, returns)
        return raw, held

    def _holding(self, raw: list[float], held: list[bool]) -> list[float]:
        out = raw[:]
        for i in range(1, len(out)):
            if held[i]:
                out[i] = out[i - 1]
        return out

    def _closed(self, raw: list[float], loop: bool, held: list[bool], returns: bool
                ) -> list[float]:
        """The last pose (and the hold it ends) back at the first, for a loop or a return."""
        if not (loop or returns) or len(raw) < 3:
            return raw
        j = len(raw) - 1
        while j > 1 and held[j]:
            j -= 1
        if not loop:  # a return may come back part-way through, and rests there
            j = min(j, max(2, self.return_at))
        return raw[:j] + [raw[0]] * (len(raw) - j)


class Spline:
    """A C1 cubic through poses (frame, value, slope per frame), evaluated at integer frames
    with the library's Hermite segment."""

    def __init__(self, knots: list[int], values: list[float], slopes: list[float]) -> None:
        self.knots, self.values, self.slopes = list(knots), list(values), list(slopes)

    @classmethod
    def through(cls, knots: list[int], values: list[float], *, loop: bool, flat_start: bool,
                flat_end: bool, held: list[bool], ease: list[float] | None = None) -> Spline:
        """Smooth tangents (:func:`smooth_slopes`) times ``ease`` per knot, flat where asked
        and at both ends of every hold."""
        slopes = smooth_slopes(knots, values, loop)
        if ease is not None:
            slopes = [s * e for s, e in zip(slopes, ease)]
        for i in range(1, len(knots)):
            if held[i] and values[i] == values[i - 1]:
                slopes[i] = slopes[i - 1] = 0.0
        if flat_start:
            slopes[0] = 0.0
        if flat_end:
            slopes[-1] = 0.0
        if loop:
            slopes[-1] = slopes[0]
        return cls(knots, values, slopes)

    def dense(self) -> np.ndarray:
        """The values at every frame from the first knot (0) to the last
        (:func:`dense_curves` of this one)."""
        return dense_curves([self], self.knots[-1] + 1)[0][0]


def dense_curves(splines: list[Spline], frame_count: int) -> tuple[np.ndarray, np.ndarray]:
    """(values, slopes per frame), each splines x frames, of ``splines`` (knots ascending
    from 0 to frame_count - 1) at every integer frame: the library's Hermite segment, all
    splines in one numpy pass."""
    rows = len(splines)
    f = frame_count
    lengths = np.array([len(s.knots) for s in splines], dtype=np.int64)
    first = np.r_[0, np.cumsum(lengths)[:-1]]
    row_of_knot = np.repeat(np.arange(rows, dtype=np.int64), lengths)
    knot = np.concatenate([np.asarray(s.knots, dtype=np.int64) for s in splines])
    value = np.concatenate([np.asarray(s.values, dtype=np.float64) for s in splines])
    slope = np.concatenate([np.asarray(s.slopes, dtype=np.float64) for s in splines])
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


def smooth_slopes(frames: list[int], values: list[float], loop: bool) -> list[float]:
    """Per point the slope per frame of the secant between its two neighbours (Catmull-Rom,
    as the game's keys mostly have: their slope / neighbour difference per frame is 30 at
    the median, docs/WRITING.md); one-sided at the ends, periodic for a loop; 0 beside a
    step; clamped as animation packages clamp tangents (flat at a turn, at most CLAMP
    times the gentler secant beside it: no overshoot between poses)."""
    n = len(frames)
    if n < 2:
        return [0.0] * n
    # neighbours of each point (itself at the ends): the secant over them
    prev_f, next_f = [frames[0], *frames[:-1]], [*frames[1:], frames[-1]]
    prev_v, next_v = [values[0], *values[:-1]], [*values[1:], values[-1]]
    out = [(v1 - v0) / (f1 - f0) if f1 > f0 else 0.0
           for f0, f1, v0, v1 in zip(prev_f, next_f, prev_v, next_v)]
    if loop and n > 2:
        h = frames[1] - frames[0] + frames[-1] - frames[-2]
        out[0] = out[-1] = (values[1] - values[0] + values[-1] - values[-2]) / h if h > 0 else 0.0
    # clamped: flat at a turn of the poses, and never steeper than CLAMP times the gentler
    # neighbouring secant, so the curve does not overshoot its poses
    secants = [(v1 - v0) / (f1 - f0) if f1 > f0 else 0.0
               for f0, f1, v0, v1 in zip(frames, frames[1:], values, values[1:])]
    # each point's secants before and after (its one secant twice at an open end)
    before = [secants[-1] if loop and n > 2 else secants[0], *secants]
    after = [*secants, secants[0] if loop and n > 2 else secants[-1]]
    for i, (left, right) in enumerate(zip(before, after)):
        if left * right <= 0.0 and (0 < i < n - 1 or (loop and n > 2)):
            out[i] = 0.0
            continue
        limit = CLAMP * (-left if left < 0 else left)
        other = CLAMP * (-right if right < 0 else right)
        limit = other if other < limit else limit
        slope = out[i]
        out[i] = limit if slope > limit else -limit if slope < -limit else slope
    return out


def code3_slopes(rng: random.Random, slope: float) -> tuple[float, float]:
    """(in, out) of a split-tangent key about ``slope``: equal with share CODE3_EQUAL, else
    out / in drawn from CODE3_RATIO (mostly out no larger than in), their mean ``slope``."""
    if rng.random() < CODE3_EQUAL:
        return slope, slope
    ratio = quantile_draw(rng.random(), *CODE3_RATIO)
    s_in = slope * 2.0 / (1.0 + ratio)
    return s_in, s_in * ratio
