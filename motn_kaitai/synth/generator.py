"""Synthetic MOTN files that exercise every branch of the format.

>>> from motn_kaitai import to_bytes
>>> m = generate(seed=7)  # a MotnFile; write(m, "synthetic.motn") saves it
>>> to_bytes(m) == to_bytes(generate(seed=7))  # same seed, same file
True

Every file holds a fixed set of coverage sequences (below) with seeded
contents, plus ``num_random`` random sequences:

- frame counts 1, 2, 255, 256 (with and without the block-3 alignment byte)
  and 32767 (the maximum);
- u2 key counts: a track with more than 255 intermediate keys, and a record
  with bit 15 of the frame word set although its counts are small;
- every 2-bit code in every position of a code byte, and every code as the
  first and as the last key;
- tracks with 0 and with many intermediate keys, and repeated frames (steps);
- all 63 non-empty channel masks of a bone (full triples and odd ones),
  over bone ids 0 .. 127 (both ends included), and a record with no tracks;
- rig ids 0, 0xD and 0x14;
- many sequences, records shared by 2 and 3 names, a 247-character name,
  an orphan (unreferenced) record;
- a sampled record (rig words 0x8000 and 0x800D) and a prop record
  (0xffff) as raw bytes laid out as in docs/FORMAT.md;
- extra-data blocks: 12-byte header then the end word, pre-commands, event
  lists; blocks shared by several entries, and two equal blocks kept apart.

Values are random but plausible (positions within 2 m, rotations within
pi) and always representable in binary16. Only Python's ``random.Random``
(whose sequence is stable across versions) drives the choices.
"""
from __future__ import annotations

import random
import struct
from importlib import resources
from pathlib import Path

import numpy as np

from ..authoring import keyframed_record, track_from_values
from ..errors import MotnError
from ..layout import (NOT_KEYFRAMED_BIT, PROP_NODE_SIZE, PROP_RIG_WORD, RECORD_HEADER, SLOTS, Axis, Channel,
                     TRAILER_LEN)
from ..model import MotnFile, Record, Sequence, Track
from ..writer import encode_record

__all__ = ["generate", "PROFILES", "COVERAGE_FIXED", "sample_model", "sample_path", "SAMPLE_SEED",
           "SAMPLE_RANDOM"]

#: Seed and random-sequence count of the bundled sample (tools/make-sample).
SAMPLE_SEED = 1999
SAMPLE_RANDOM = 8
#: (channel, axis) in block-1 bit order.
_SLOTS = SLOTS


def _mask_channels(mask: int) -> list[tuple[Channel, Axis]]:
    """The (channel, axis) pairs of a 6-bit mask, bit 5 = pos x ... bit 0 = rot z."""
    return [ca for i, ca in enumerate(_SLOTS) if mask >> (5 - i) & 1]


class _Gen:
    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)

    # --- keyframed tracks -------------------------------------------------------------------
    def frames(self, fc: int, n_inner: int, repeats: bool = False) -> list[int]:
        inner = sorted(self.rng.randrange(fc) if fc > 1 else 0 for _ in range(n_inner))
        if fc > 2:  # keep inner keys off the ends, like the retail exporter, unless asked
            inner = [min(max(f, 1), fc - 2) for f in inner]
        if repeats and n_inner >= 2:
            inner[n_inner // 2] = inner[n_inner // 2 - 1]
        return [0, *inner, fc - 1]

    def track(self, bone: int, channel: Channel, axis: Axis, fc: int, n_inner: int, *,
              codes: list[int] | None = None, repeats: bool = False, rig: int = 0,
              code_weights=(1, 3, 4, 1)) -> Track:
        rng = self.rng
        frames = self.frames(fc, n_inner, repeats)
        n = len(frames)
        if codes is None:
            codes = rng.choices(range(4), weights=code_weights, k=n)
        span = np.pi if channel == "rot" else 2.0
        values, s_in, s_out = [], [], []
        for c in codes:
            v = rng.uniform(-span, span) if c else 0.0
            a = rng.choice((-1, 1)) * rng.uniform(0.1, 3 * span) if c >= 2 else 0.0
            b = a if c == 2 else (a + rng.choice((-1, 1)) * rng.uniform(0.1, span) if c == 3 else 0.0)
            values.append(v)
            s_in.append(a)
            s_out.append(b)
        return track_from_values(bone, channel, axis, frames, values, s_in, s_out, codes=codes,
                                 rig=rig)

    def record(self, fc: int, bones: list[tuple[int, int]], *, max_inner: int = 6, rig: int = 0,
               code_weights=(1, 3, 4, 1), **kw) -> Record:
        tracks = [self.track(bone, c, a, fc, self.rng.randint(0, max_inner), rig=rig,
                             code_weights=code_weights)
                  for bone, mask in bones for c, a in _mask_channels(mask)]
        return keyframed_record(fc, tracks, rig=rig, **kw)

    def random_record(self) -> Record:
        rng = self.rng
        fc = rng.choice((1, 2, rng.randint(3, 60), rng.randint(3, 60), rng.randint(200, 300)))
        bones = sorted(rng.sample(range(128), rng.randint(1, 4)))
        masks = [rng.choice((0o70, 0o07, 0o77, 0o77, rng.randint(1, 63))) for _ in bones]
        return self.record(fc, list(zip(bones, masks)), max_inner=min(8, fc),
                           rig=rng.choice((0, 0, 0, 0xD)))

    # --- non-keyframed records (raw bytes) -------------------------------------------------
    def sampled(self, fc: int, rig: int, stride: int, mask: int) -> Record:
        """Header (frames, 0x8000|rig, stride, u4 mask, 21, 0), then fc frames of stride bytes:
        a half-float root position, then int16 angles."""
        rng = self.rng
        out = bytearray(struct.pack("<3HI2H", fc, NOT_KEYFRAMED_BIT | rig, stride, mask, 21, 0))
        for _ in range(fc):
            pos = np.array([rng.uniform(-0.1, 0.1), rng.uniform(1.0, 1.2), rng.uniform(-1, 0)],
                           dtype=np.float16)
            out += pos.tobytes()
            out += struct.pack(f"<{(stride - 6) // 2}h",
                               *(rng.randint(-0x8000, 0x7FFF) for _ in range((stride - 6) // 2)))
        return Record("sampled", fc, rig_info=NOT_KEYFRAMED_BIT | rig, raw=bytes(out))

    def prop(self, fc: int, n_nodes: int) -> Record:
        """Header (frames, 0xffff, 0x3c00, 0, nodes, 0), 32-byte nodes, then the arrays the
        nodes point at (offsets relative to the record): 3 x (fc+1) half scales, (fc+1) int16
        angles."""
        rng = self.rng
        nodes = bytearray()
        arrays = bytearray()
        ofs = RECORD_HEADER["prop"] + PROP_NODE_SIZE * n_nodes
        for k in range(n_nodes):
            scale_ofs = 0
            if k == 0:  # one node with a per-frame scale array
                scale_ofs = ofs + len(arrays)
                arrays += np.array([rng.uniform(0.9, 1.1) for _ in range(3 * (fc + 1))],
                                   dtype=np.float16).tobytes()
            node = struct.pack("<H3e", scale_ofs, 1.0, 1.0, 1.0)
            for _ in range(3):
                if rng.random() < 0.6:
                    angle_ofs = ofs + len(arrays)
                    start = rng.randint(-0x4000, 0x4000)
                    arrays += struct.pack(f"<{fc + 1}h", *(start + 300 * i for i in range(fc + 1)))
                    node += struct.pack("<Hh", angle_ofs, 0)
                else:
                    node += struct.pack("<Hh", 0, rng.randint(-0x8000, 0x7FFF))
            for _ in range(3):
                node += struct.pack("<He", 0, rng.uniform(-1, 1))
            nodes += node
        raw = struct.pack("<6H", fc, PROP_RIG_WORD, 0x3C00, 0, n_nodes, 0) + bytes(nodes) \
            + bytes(arrays)
        return Record("prop", fc, rig_info=PROP_RIG_WORD, raw=raw)

    # --- extra-data blocks -------------------------------------------------------------------
    def extra(self, fc: int, variant: int) -> bytes:
        """A 12-byte header, optional 4-byte pre-commands, then the end word or an event list
        (opcode 8, {u16 frame, u8 type, u8 param, arg}, u32 0)."""
        rng = self.rng
        if variant == 0:
            return bytes(16)
        head = struct.pack("<3I", rng.choice((0x121, 0x1840E1, 0x200121, 0x400E1)), 0,
                           rng.choice((0, 0x7F, 4)))
        cmds = b""
        if variant >= 3:
            cmds = bytes([0x14, rng.randint(1, 9), 0, 0, 0x13, 0, 0, 0, 0x01, 0, 0xFF, 0xFF,
                          0x18, 0, 0, 0])
        if variant == 1:
            return head + cmds + bytes(4)
        events = b"\x08\0\0\0"
        frames = sorted(rng.randrange(max(fc, 1)) for _ in range(rng.randint(1, 4)))
        for f in frames:
            kind = rng.choice((0x04, 0x01, 0x03))
            arg = {0x04: bytes([rng.randint(0, 1), 0, 0, 1]), 0x01: b"", 0x03: bytes(8)}[kind]
            events += struct.pack("<HBB", f, kind, rng.randint(1, 9)) + arg
        return head + cmds + events + bytes(4)


#: The generator's profiles: "coverage" (every branch, this module) and "realistic"
#: (statistics of the game's file, :mod:`motn_kaitai.synth.realistic`).
PROFILES = ("coverage", "realistic")
#: Entries of the fixed coverage set (before the random sequences).
COVERAGE_FIXED = 27


def generate(seed: int = 0, *, num_random: int = 24, profile: str = "coverage",
             sequences: int | None = None, target_size: int | None = None) -> MotnFile:
    """A synthetic, valid MOTN model. The same arguments always give the same bytes.

    ``profile="coverage"`` (the default) covers every branch of the format (see the module
    doc): the fixed coverage set plus ``num_random`` random sequences; ``sequences`` sets the
    total number of entries instead (at least :data:`COVERAGE_FIXED`), and ``target_size``
    adds random sequences until the file has at least that many bytes.

    ``profile="realistic"`` draws a file from the statistics of the game's file
    (:func:`motn_kaitai.synth.realistic.generate_realistic`; ``num_random`` is not used there).
    """
    if profile not in PROFILES:
        raise MotnError(f"profile must be one of {', '.join(PROFILES)}, not {profile!r}")
    if profile == "realistic":
        from .realistic import generate_realistic
        return generate_realistic(seed, sequences=sequences, target_size=target_size)
    if sequences is not None:
        if sequences < COVERAGE_FIXED:
            raise MotnError(f"the coverage profile has {COVERAGE_FIXED} fixed sequences; "
                            f"{sequences} is too few")
        num_random = sequences - COVERAGE_FIXED
    g = _Gen(seed)
    named: list[tuple[str, Record]] = []  # table entries, in the order they are made
    data: list[Record] = []  # records in data-section order
    _coverage_set(g, named, data)
    _random_fill(g, named, data, num_random, sequences, target_size)
    _adder(named, data)("GEN_LAST", g.record(9, [(0, 0o77)]))  # the data section ends keyframed
    return _file(g, seed, named, data)


def _adder(named: list[tuple[str, Record]], data: list[Record]):
    """A function that adds a named record to the table and the data section."""
    def add(name: str, rec: Record) -> Record:
        named.append((name, rec))
        data.append(rec)
        return rec
    return add


def _coverage_set(g: _Gen, named: list[tuple[str, Record]], data: list[Record]) -> None:
    """The fixed sequences every coverage file has (COVERAGE_FIXED of them), in the order
    the random draws must follow so that a seed always gives the same file."""
    rng = g.rng
    add = _adder(named, data)
    fc1 = [g.track(0, c, a, 1, n, codes=None) for (c, a), n in zip(_SLOTS, (0, 0, 2, 0, 1, 0))]
    add("GEN_FRAMES_1", keyframed_record(1, fc1))
    add("GEN_FRAMES_2", g.record(2, [(0, 0o77), (1, 0o07)], max_inner=2))
    add("GEN_FRAMES_255", g.record(255, [(0, 0o70), (9, 0o07)], max_inner=40))
    add("GEN_FRAMES_256_PAD", g.record(256, [(0, 0o70)], max_inner=5))      # 3 tracks: odd
    add("GEN_FRAMES_256", g.record(256, [(0, 0o60)], max_inner=5))          # 2 tracks: even
    add("GEN_FRAMES_MAX", g.record(32767, [(0, 0o44)], max_inner=3))
    wide = [g.track(0, "pos", "z", 400, 300, repeats=True, code_weights=(4, 4, 1, 1)),
            g.track(1, "rot", "y", 400, 4)]
    add("GEN_WIDE_KEY_COUNTS", keyframed_record(400, wide))
    add("GEN_WIDE_FLAG", g.record(10, [(0, 0o07)], max_inner=3, wide_key_counts=True))
    every_position = [(j % 4 + j // 4) % 4 for j in range(16)]
    code_tracks = [g.track(0, "pos", "x", 40, 14, codes=every_position)]
    for c, (ch, ax) in zip(range(4), _SLOTS[1:]):
        code_tracks.append(g.track(0, ch, ax, 40, 2 + c, codes=[c, *rng.choices(range(4), k=2 + c), c]))
    add("GEN_CODES", keyframed_record(40, code_tracks))
    add("GEN_STEPS", keyframed_record(30, [g.track(5, "rot", "x", 30, 8, repeats=True)]))
    add("GEN_MANY_KEYS", keyframed_record(120, [g.track(8, "pos", "y", 120, 118)], rig=0xD))
    add("GEN_NO_TRACKS", keyframed_record(5, []))
    sampled = add("GEN_SAMPLED", g.sampled(3, 0, 32, 0x80000000))
    add("GEN_AFTER_SAMPLED", g.record(12, [(0, 0o77)], max_inner=4))
    add("GEN_SAMPLED_RIG13", g.sampled(2, 0xD, 98, 0xD62552A2))
    add("GEN_PROP", g.prop(5, 3))
    # All 63 masks over bone ids 0..20, 21..41 and 107..127 (ends of the id range included).
    weights = (3, 4, 1, 0)
    add("GEN_MASKS_A", g.record(8, [(b, b + 1) for b in range(21)], max_inner=1, code_weights=weights))
    add("GEN_MASKS_B", g.record(8, [(b, b + 1) for b in range(21, 42)], max_inner=1,
                                code_weights=weights, rig=0x14))
    orphan_owner = add("GEN_MASKS_C", g.record(8, [(b, b - 64) for b in range(107, 128)],
                                               max_inner=1, code_weights=weights))
    data.insert(data.index(orphan_owner) + 1, g.record(6, [(3, 0o07)], max_inner=2))  # orphan
    shared2 = add("GEN_SHARED_L", g.record(20, [(0, 0o77), (12, 0o07)]))
    named.append(("GEN_SHARED_R", shared2))
    shared3 = add("GEN_ALIAS", g.record(16, [(21, 0o07)]))
    named.extend([("GEN_ALIAS_2", shared3), ("GEN_ALIAS_3", shared3)])
    named.append(("GEN_ALIAS_OF_SAMPLED", sampled))
    add("GEN_" + "LONG_NAME_" * 24 + "END", g.record(3, [(0, 0o07)]))


def _random_fill(g: _Gen, named: list[tuple[str, Record]], data: list[Record], num_random: int,
                 sequences: int | None, target_size: int | None) -> None:
    """The random sequences: ``num_random`` of them, or more until ``target_size`` bytes."""
    add = _adder(named, data)
    # a lower bound of the file size: header, trailer, records, table entries and names
    size = 64 + sum(len(encode_record(r)) for r in data) + sum(13 + len(n) for n, _ in named) \
        if target_size else 0
    k = 0
    while k < num_random or (target_size is not None and size < target_size
                             and (sequences is None or k < num_random)):
        rec = add(f"GEN_RANDOM_{k:03d}", g.random_record())
        if target_size:
            size += len(encode_record(rec)) + 13 + len(f"GEN_RANDOM_{k:03d}")
        k += 1


def _file(g: _Gen, seed: int, named: list[tuple[str, Record]], data: list[Record]) -> MotnFile:
    """The file: the table shuffled, extra blocks dealt to the entries, the trailer stamped."""
    rng = g.rng
    rng.shuffle(named)  # table order differs from data order, as in the retail file
    pool = [g.extra(30, v) for v in (0, 1, 1, 2, 3, 3)]
    pool.append(bytes(bytearray(pool[1])))  # equal content, a separate block
    extras = [pool[i % len(pool)] if i < len(pool) else rng.choice(pool) for i in range(len(named))]
    entries = [Sequence(name=name, record=rec, extra=extra, index=i)
               for i, ((name, rec), extra) in enumerate(zip(named, extras))]
    left, right = (next(s for s in entries if s.name == n) for n in ("GEN_SHARED_L", "GEN_SHARED_R"))
    if left.extra is right.extra:  # one record with two blocks, always
        right.extra = next(b for b in pool if b is not left.extra)
        extras[right.index] = right.extra
    used: list[bytes] = []
    for extra in extras:  # file order of the blocks: first use
        if not any(extra is u for u in used):
            used.append(extra)
    trailer = f"motn-kaitai generate {seed}\n".encode("ascii")[:TRAILER_LEN - 1].ljust(TRAILER_LEN, b"\0")
    return MotnFile(sequences=entries, records=data, extra_blocks=used, trailer=trailer)


def sample_model() -> MotnFile:
    """The model of the bundled sample (``generate(SAMPLE_SEED, num_random=SAMPLE_RANDOM)``)."""
    return generate(SAMPLE_SEED, num_random=SAMPLE_RANDOM)


def sample_path() -> Path:
    """Path of the bundled sample file, ``motn_kaitai/data/sample.motn`` (made by tools/make-sample)."""
    return Path(str(resources.files("motn_kaitai").joinpath("data").joinpath("sample.motn")))
