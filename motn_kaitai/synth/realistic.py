"""Synthetic MOTN files that look like the game's data: the ``realistic`` profile.

    m = generate_realistic(seed=7, sequences=200)   # a MotnFile; same arguments, same bytes

Every choice is drawn from the statistics in ``motn_kaitai/data/realistic-profile.json``
(made by ``tools/corpus-stats`` from the retail motion.bin; it holds counts, shares and
quantiles only):

- rigs in the real file's proportions, each record with one of the bone/channel layouts
  the real file uses for that rig (so only its bone ids per rig occur);
- frame counts, and per bone channel the share of channels that are unused (every key
  code 0), constant, or moving, with the channel's level, span and key density;
- smooth curves: a cubic spline through random knots a few frames apart, keys placed where
  the curve departs most from the keys so far (as a key-reducing exporter does), values and
  slopes taken from the curve (slopes per second at 30 fps, so slope / finite difference
  is about 30); flat tangents (code 1) mostly at extrema, split tangents (code 3) and
  leading/trailing code-0 keys in the real shares;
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
import random
import struct
from typing import Any

import numpy as np

from ..authoring import keyframed_record, track_from_values
from ..errors import MotnError
from ..layout import (ENTRY_SIZE, HEADER_SIZE, NAME_POINTER_SIZE, NOT_KEYFRAMED_BIT,
                     PROP_NODE_SIZE, PROP_RIG_WORD, RECORD_HEADER, SLOTS, TRAILER_LEN)
from ..model import MotnFile, Record, Sequence, Track
from ..layout import EXTRA_COMMAND_SIZES, event_arg_size
from .stats import SLOT_FIELDS, load_profile, rig_class, slot_name
from ..writer import encode_record

__all__ = ["generate_realistic", "DEFAULT_SEQUENCES"]

#: Sequences in a realistic file when neither a count nor a target size is given.
DEFAULT_SEQUENCES = 120
#: Frames per second: slopes are per second (docs/SEMANTICS.md).
FPS = 30.0
#: Frames between the knots of a generated curve (drawn uniformly in this range).
KNOT_SPACING = (4, 10)
_TWO_PI = 2.0 * np.pi


def _quantile(rng: random.Random, points: list[float], probabilities: list[float]) -> float:
    """A draw from the distribution given by its quantiles (piecewise-linear inverse CDF)."""
    if not points:
        return 0.0
    u = rng.random() * (probabilities[-1] - probabilities[0]) + probabilities[0]
    i = min(max(bisect.bisect_right(probabilities, u) - 1, 0), len(points) - 2)
    p0, p1 = probabilities[i], probabilities[i + 1]
    t = (u - p0) / (p1 - p0) if p1 > p0 else 0.0
    return points[i] + t * (points[i + 1] - points[i])


def _pick(rng: random.Random, weights: dict[str, float]) -> str:
    keys = list(weights)
    return rng.choices(keys, weights=[weights[k] for k in keys])[0]


def _hermite(f: np.ndarray, k0: np.ndarray, k1: np.ndarray, v0, v1, m0, m1) -> np.ndarray:
    """Cubic Hermite between keys at frames k0 < k1 (slopes per frame), at frames f."""
    d = np.asarray(k1 - k0, dtype=np.float64)
    u = (f - k0) / d
    u2 = u * u
    u3 = u2 * u
    return ((2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * m0 * d
            + (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * m1 * d)


class _Curve:
    """A C1 cubic spline through knots (value, slope per frame), evaluated at integer frames."""

    def __init__(self, knots: list[int], values: list[float], slopes: list[float]) -> None:
        self.knots = np.asarray(knots, dtype=np.int64)
        self.values = np.asarray(values, dtype=np.float64)
        self.slopes = np.asarray(slopes, dtype=np.float64)

    def at(self, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(values, slopes per frame) at ``frames``."""
        seg = np.clip(np.searchsorted(self.knots, frames, side="right") - 1, 0, len(self.knots) - 2)
        k0, k1 = self.knots[seg], self.knots[seg + 1]
        v0, v1 = self.values[seg], self.values[seg + 1]
        m0, m1 = self.slopes[seg], self.slopes[seg + 1]
        d = (k1 - k0).astype(np.float64)
        u = (frames - k0) / d
        u2 = u * u
        value = _hermite(frames, k0, k1, v0, v1, m0, m1)
        # derivative of the Hermite basis, per frame
        slope = ((6 * u2 - 6 * u) * (v0 - v1) / d + (3 * u2 - 4 * u + 1) * m0
                 + (3 * u2 - 2 * u) * m1)
        return value, slope


class _Realistic:
    def __init__(self, seed: int, profile: dict[str, Any]) -> None:
        self.rng = random.Random(seed)
        self.p = profile
        self.q = profile["quantiles"]
        self.sq = profile["slot_quantiles"]
        self.slots = {k: dict(zip(SLOT_FIELDS, v)) for k, v in profile["slots"].items()}

    # --- curves and keys --------------------------------------------------------------------
    def curve(self, fc: int, level: float, span: float, loop: bool, flat_start: bool,
              flat_end: bool, zero_start: int = 0, zero_end: int = 0) -> _Curve:
        """A spline through random knots 4-10 frames apart spanning ``span`` from ``level``;
        ``zero_start``/``zero_end`` knots at either end are 0 and flat (code-0 runs)."""
        rng = self.rng
        knots = [0]
        while knots[-1] < fc - 1:
            knots.append(min(knots[-1] + rng.randint(*KNOT_SPACING), fc - 1))
        if len(knots) > 2 and knots[-1] - knots[-2] < 3:
            del knots[-2]  # no short last segment: it would make a steep end
        raw = [rng.uniform(-0.5, 0.5) for _ in knots]
        if loop:
            raw[-1] = raw[0]
        lo, hi = min(raw), max(raw)
        scale = span / (hi - lo) if hi > lo else 0.0
        values = [level + (r - raw[0]) * scale for r in raw]
        slopes = []
        for i in range(len(knots)):  # Catmull-Rom tangents, per frame
            a, b = max(i - 1, 0), min(i + 1, len(knots) - 1)
            if loop and i in (0, len(knots) - 1):
                a, b = len(knots) - 2, 1
                slope = ((values[b] - values[0]) / (knots[b] - knots[0])
                         + (values[-1] - values[a]) / (knots[-1] - knots[a])) / 2
            else:
                slope = (values[b] - values[a]) / (knots[b] - knots[a]) if b > a else 0.0
            slopes.append(slope)
        if loop:
            slopes[-1] = slopes[0]
        if flat_start:
            slopes[0] = 0.0
        if flat_end:
            slopes[-1] = 0.0
        zero_start, zero_end = min(zero_start, len(knots) - 1), min(zero_end, len(knots) - 1)
        for i in list(range(zero_start)) + list(range(len(knots) - zero_end, len(knots))):
            values[i] = slopes[i] = 0.0
        return _Curve(knots, values, slopes)

    def key_frames(self, curve: _Curve, fc: int, n_inner: int, forced: list[int]) -> list[int]:
        """Keys where the curve departs most from the Hermite through the keys so far
        (after the first, last and ``forced`` frames)."""
        v, m = (a.tolist() for a in curve.at(np.arange(fc)))
        keys = sorted({0, fc - 1, *forced})
        err = [0.0] * fc

        def update(k0: int, k1: int) -> None:  # the error between two adjacent keys
            d = k1 - k0
            v0, v1, m0, m1 = v[k0], v[k1], m[k0] * d, m[k1] * d
            for f in range(k0 + 1, k1):  # plain floats: these spans are a few frames long
                u = (f - k0) / d
                u2 = u * u
                u3 = u2 * u
                approx = ((2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * m0
                          + (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * m1)
                err[f] = abs(approx - v[f])
            err[k0] = err[k1] = -1.0

        for k0, k1 in zip(keys, keys[1:]):
            update(k0, k1)
        for _ in range(min(n_inner, max(fc - 2, 0)) - len(keys) + 2):
            best = max(range(fc), key=err.__getitem__)
            if err[best] < 0:
                break
            i = bisect.bisect(keys, best)
            keys.insert(i, best)
            update(keys[i - 1], best)
            update(best, keys[i + 1])
        return keys

    def track(self, bone: int, slot: int, fc: int, rig: int, loop: bool) -> Track:
        rng = self.rng
        cls = rig_class(rig)
        stats = self.slots.get(slot_name(cls, bone, slot)) or self.slots[slot_name("other", bone, slot)]
        channel, axis = SLOTS[slot]
        if rng.random() < stats["zero"]:
            return track_from_values(bone, channel, axis, [0, fc - 1], [0.0, 0.0], codes=[0, 0], rig=rig)
        level = _quantile(rng, stats["level"], self.sq)
        if fc < 2 or rng.random() < stats["constant"] or not stats["span"]:
            codes = self.p["codes"]
            first = int(_pick(rng, dict(zip("0123", codes["constant_first"]))))
            last = int(_pick(rng, dict(zip("0123", codes["constant_last"]))))
            value = 0.0 if 0 in (first, last) else level
            return track_from_values(bone, channel, axis, [0, fc - 1], [value, value],
                                     codes=[first, last], rig=rig)
        span = _quantile(rng, stats["span"], self.sq)
        density = _quantile(rng, stats["density"], self.sq)
        return self.moving_track(bone, channel, axis, fc, rig, loop, level, span, density)

    def moving_track(self, bone, channel, axis, fc, rig, loop, level, span, density) -> Track:
        rng = self.rng
        codes = self.p["codes"]
        first = int(_pick(rng, dict(zip("0123", codes["first"]))))
        last = int(_pick(rng, dict(zip("0123", codes["last"]))))
        if loop:
            last = first
        run = codes["zero_run_longer"]
        zero_start = 0 if first else 2 if fc > 12 and rng.random() < run else 1
        zero_end = (zero_start if loop else 0 if last else 2 if fc > 12 and rng.random() < run
                    else 1)
        curve = self.curve(fc, level, span, loop, first == 1, last == 1, zero_start, zero_end)
        zero_frames = set(curve.knots[:zero_start].tolist()) | (
            set(curve.knots[len(curve.knots) - zero_end:].tolist()) if zero_end else set())
        n_inner = int(density * max(fc - 2, 0) + rng.random())
        frames = self.key_frames(curve, fc, n_inner, sorted(zero_frames))
        fr = np.asarray(frames)
        values, slopes = curve.at(fr)
        values, slopes = values.tolist(), (slopes * FPS).tolist()
        n = len(frames)
        c = [2] * n
        inner = codes["inner"]
        ext_share = inner[1] * codes["code1_at_extrema"] + inner[2] * codes["code2_at_extrema"]
        p1_ext = inner[1] * codes["code1_at_extrema"] / max(ext_share, 1e-9)
        p1_other = inner[1] * (1 - codes["code1_at_extrema"]) / max(1 - ext_share, 1e-9)
        for j in range(1, n - 1):
            extremum = (values[j] - values[j - 1]) * (values[j + 1] - values[j]) <= 0
            if rng.random() < (p1_ext if extremum else p1_other):
                c[j] = 1
            elif rng.random() < inner[3] / max(inner[2] + inner[3], 1e-9):
                c[j] = 3
        c[0], c[-1] = first, last
        for j, f in enumerate(frames):  # code-0 runs where the curve was made 0 and flat
            if f in zero_frames:
                c[j] = 0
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
                else:  # a kink: the two sides differ a little
                    s_in[j] = slopes[j] * rng.uniform(0.6, 1.0)
                    s_out[j] = slopes[j] * rng.uniform(1.0, 1.4)
        if n > 3 and rng.random() < self.p["repeated_frames_per_key"] * n * 1.3:
            j = rng.randrange(1, n - 2)  # a step: a second key on the same frame
            frames.insert(j + 1, frames[j])
            values.insert(j + 1, values[j] + span * rng.uniform(-0.1, 0.1))
            s_in.insert(j + 1, 0.0)
            s_out.insert(j + 1, 0.0)
            c.insert(j + 1, 1)
        # code 2 needs equal slopes after rounding; code 3 different ones: let the encoder choose
        # between 1/2/3 only where the draw said "valued with a slope"
        enc_codes = [cc if cc in (0, 1) else None for cc in c]
        track = track_from_values(bone, channel, axis, frames, values, s_in, s_out,
                                  codes=_resolve_codes(enc_codes, s_in, s_out, channel), rig=rig)
        return track

    # --- records ------------------------------------------------------------------------------
    def frame_count(self) -> int:
        return max(2, int(round(_quantile(self.rng, self.p["frame_count"], self.q))))

    def keyframed(self, loop: bool) -> Record:
        rng = self.rng
        rigs = self.p["rigs"]
        rig_entry = rng.choices(rigs, weights=[r["records"] for r in rigs])[0]
        layouts = rig_entry["layouts"]
        layout = rng.choices(layouts, weights=[lay["records"] for lay in layouts])[0]
        rig = int(rig_entry["rig"])
        fc = self.frame_count()
        tracks = [self.track(bone, slot, fc, rig, loop)
                  for bone, mask in layout["bones"] for slot in range(6) if mask >> (5 - slot) & 1]
        return keyframed_record(fc, tracks, rig=rig)

    def sampled(self) -> Record:
        """Header (frames, 0x8000|rig, stride, u4 mask, 21, 0), then per frame a binary16 root
        position and int16 angles, all smooth."""
        rng = self.rng
        sp = self.p["sampled"]
        stride = int(_pick(rng, sp["len_frame"]))
        rig = int(_pick(rng, sp["rigs"]))
        fc = max(2, int(round(_quantile(rng, sp["frame_count"], self.q))))
        n_angles = (stride - 6) // 2
        frames = np.arange(fc)
        root = [self.curve(fc, lv, sp_, False, False, False).at(frames)[0]
                for lv, sp_ in ((0.0, 0.1), (1.0, 0.05), (0.0, 0.6))]
        angles = [self.curve(fc, rng.uniform(-0.3, 0.3), rng.uniform(0.0, 0.4), False, False,
                             False).at(frames)[0] for _ in range(n_angles)]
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
        pp = self.p["prop"]
        fc = max(2, int(round(_quantile(rng, pp["frame_count"], self.q))))
        n_nodes = max(1, int(round(_quantile(rng, pp["nodes"], self.q))))
        n = fc + 1
        frames = np.arange(n)
        nodes, arrays = bytearray(), bytearray()
        ofs = RECORD_HEADER["prop"] + PROP_NODE_SIZE * n_nodes
        for k in range(n_nodes):
            scale_ofs = 0
            if k == 0:
                scale_ofs = ofs + len(arrays)
                scale = self.curve(n, 1.0, 0.1, False, True, True).at(frames)[0]
                arrays += np.repeat(scale, 3).astype("<f2").tobytes()
            node = struct.pack("<H3e", scale_ofs, 1.0, 1.0, 1.0)
            for _ in range(3):
                if rng.random() < 0.5:
                    angle_ofs = ofs + len(arrays)
                    a = self.curve(n, rng.uniform(-1, 1), rng.uniform(0.1, 1.5), False, True,
                                   True).at(frames)[0]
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
        kinds = self.p["kinds"]
        kind = "keyframed" if loop else _pick(self.rng, kinds)
        return self.keyframed(loop) if kind == "keyframed" else getattr(self, kind)()

    # --- extra data -----------------------------------------------------------------------------
    def extra(self, fc: int) -> bytes:
        rng = self.rng
        ep = self.p["extra"]
        if rng.random() < ep["minimal"]:
            return bytes(16)
        flags = int(_pick(rng, ep["flags"]))
        head = struct.pack("<3I", flags, 0, 0)
        cmds = b""
        for op in map(int, _pick(rng, ep["commands"]).split()):
            cmds += bytes([op]) + bytes(EXTRA_COMMAND_SIZES[op & 0x1F] - 1)
        if rng.random() >= ep["event_list"]:
            return head + cmds + bytes(4)
        n = max(0, int(round(_quantile(rng, ep["events"], self.q))))
        frames = sorted(int(_quantile(rng, ep["event_frame"], self.q) * (fc - 1)) for _ in range(n))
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


def _resolve_codes(codes: list[int | None], s_in: list[float], s_out: list[float], channel: str):
    """Codes for track_from_values: 0 and 1 as drawn; elsewhere 2 when the two slopes round to
    the same binary16 word, else 3 (a code 2 or 3 whose slopes round to 0 stays 2 or 3)."""
    scale = 1.0 / _TWO_PI if channel == "rot" else 1.0
    out = []
    for c, a, b in zip(codes, s_in, s_out):
        if c is not None:
            out.append(c)
        else:
            out.append(2 if np.float16(a * scale) == np.float16(b * scale) else 3)
    return out


def _name_group(rng: random.Random, profile: dict[str, Any], k: int) -> list[str]:
    """The entry names of record number ``k``: one name, a mirrored _L/_R pair, or aliases."""
    size = int(_pick(rng, profile["names"]["sharing"]))
    base = f"GEN_MOTION_{k:04d}"
    if size == 2 and rng.random() < profile["names"]["mirrored_pairs"]:
        return [base + "_L", base + "_R"]
    return [base] + [f"{base}_ALIAS_{i}" for i in range(1, size)]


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
    fallback = int(round(g.p["names"]["largest_group"] * expected))
    ep = g.p["extra"]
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
            names = _name_group(rng, g.p, k)
            if k == 1:  # every file shows a mirrored pair and a loop, however small
                names = [f"GEN_MOTION_{k:04d}_L", f"GEN_MOTION_{k:04d}_R"]
            loop = k == 2 or rng.random() < g.p["names"]["loop"] * len(names)
            if loop:
                names = [n + "_LP" for n in names]
        if k in (3, 4) and not loop:  # every file of five records or more has both rare kinds
            rec = g.sampled() if k == 3 else g.prop()
        else:
            rec = g.keyframed(False) if k == 0 else g.record(loop)
        if sequences is not None:
            names = names[:sequences - len(entries)]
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
