"""Decoded views of the two non-keyframed record kinds: sampled and prop.

Both are pure functions of a record's bytes (as in ``Record.raw``), with an
exact inverse (``encode_sampled``, ``encode_prop``: decoded arrays -> record
bytes; ``encode(decode(raw)) == raw`` for every record of the retail file).
The layouts are those of ``sampled_body`` and ``prop_body`` in motn.ksy; the
evidence behind them is in docs/SEMANTICS.md.

>>> from motn_kaitai import load, sample_path
>>> from motn_kaitai.kinds import decode_prop
>>> record = load(sample_path())["GEN_PROP"].record
>>> prop = decode_prop(record.raw)
>>> prop.nodes[0].rotations.shape  # (frames + 1, 3) radians
(6, 3)

Both views offer ``channels()`` (what ``Record.tracks`` turns into
:class:`motn_kaitai.model.FrameTrack` objects, one key per frame, so the
exports treat every kind alike) and ``set_values`` to change the data.

Units: int16 angles are 16-bit turns (0x10000 = 360 degrees); binary16 words
are floats (scales as factors, positions in metres). Like keyframed tracks,
angles come in radians unless a ``unit`` ("rad", "deg", "rev") says otherwise.

A sampled hinge bone (7, 14, 28, 34 store one angle) turns about its local z:
its column has ``axis="z"`` (``layout.HINGE_AXIS``) and ``hinge=True``. Angle
triples compose as R = Rz·Ry·Rx, as in keyframed records (docs/SEMANTICS.md,
"Rotations, axes and sides"; ``tools/evidence`` section 13).

Not decided by the file (and so not guessed silently):

- whether the sampled word at 0x0C holds mask bits 48-63 (0 in the retail
  file; the frame layout does not read it).
"""
from __future__ import annotations

import math
import struct
from dataclasses import dataclass

import numpy as np

from .errors import MotnError
from .layout import (
    FRAME_COUNT_MASK,
    HINGE_AXIS,
    HalfRule,
    NOT_KEYFRAMED_BIT,
    PROP_RIG_WORD,
    RIG_ID_MASK,
    U2_MAX,
    U4_MAX,
    WIDE_COUNTS_BIT,
    half_to_float,
    record_kind,
    rotation_scale,
)

__all__ = ["SampledRecord", "PropNode", "PropRecord", "Channel", "Column", "decode_sampled",
           "decode_prop", "decode_kind", "encode_sampled", "encode_prop", "encode_kind",
           "sampled_columns", "angle_words", "half_words", "decode_words",
           "ANGLE_TO_RADIANS", "HINGE_BONES",
           "MASK_BONES"]

#: Radians per unit of a 16-bit angle (0x10000 = 360 degrees).
ANGLE_TO_RADIANS = 2.0 * math.pi / 65536.0
#: Bones whose sampled frames hold one angle, not three (knees 7/14, elbows 28/34 by their
#: place between the leg and arm bones; docs/SEMANTICS.md).
HINGE_BONES = frozenset({7, 14, 28, 34})
#: Bones the sampled mask covers (32 bits at 0x06, 16 at 0x0A).
MASK_BONES = 48
#: Per-frame angle, binary16 word: the two encodings of a FrameTrack.
ENCODINGS = ("angle16", "binary16")


def _half(words, half: HalfRule = "ieee") -> np.ndarray:
    """binary16 bit patterns (any int sequence) as float64 values (``half``: the decoding,
    :func:`motn_kaitai.layout.half_to_float`)."""
    return half_to_float(words, half)


def half_words(values) -> np.ndarray:
    """Floats as binary16 bit patterns (uint16), round to nearest even; MotnError if a
    finite value does not fit binary16."""
    v = np.asarray(values, dtype=np.float64)
    with np.errstate(over="ignore"):
        h = v.astype(np.float16)
    bad = np.isfinite(v) & ~np.isfinite(h)
    if bad.any():
        raise MotnError(f"value {v[bad][0]!r} is too large for binary16 (max 65504)")
    return h.view(np.uint16).copy()


def angle_words(radians) -> np.ndarray:
    """Angles in radians as int16 16-bit turns (rounded, wrapped to [-180, 180) degrees)."""
    turns = np.rint(np.asarray(radians, dtype=np.float64) / ANGLE_TO_RADIANS)
    if not np.isfinite(turns).all():
        raise MotnError("an angle is not finite")
    return ((turns.astype(np.int64) + 0x8000) % 0x10000 - 0x8000).astype(np.int16)


def _check_unit(unit: str) -> float:
    return rotation_scale(unit) / (2.0 * math.pi)  # radians -> unit


def decode_words(words, encoding: str, unit: str = "rad", half: HalfRule = "ieee") -> np.ndarray:
    """Per-frame words as values: ``"angle16"`` int16 angles in ``unit`` ("rad", "deg",
    "rev"), ``"binary16"`` floats (metres, scale factors) decoded by ``half``."""
    factor = rotation_scale(unit)
    if encoding == "angle16":
        return np.asarray(words, dtype=np.uint16).view(np.int16).astype(np.float64) * (factor / 65536.0)
    return _half(words, half)


def _repeated(word: int, n: int) -> np.ndarray:
    """``n`` times one uint16 word as a read-only array with stride 0 (no memory per
    sample; np.broadcast_to does the same at several times the cost)."""
    one = np.array([word], dtype=np.uint16)
    out = np.ndarray((n,), np.uint16, buffer=one, strides=(0,))
    out.flags.writeable = False
    return out


@dataclass(eq=False)
class Channel:
    """One per-frame channel of a sampled or prop record (what a
    :class:`motn_kaitai.model.FrameTrack` is made of).

    Attributes:
        bone_id:    the bone (sampled), or -1 (prop: see ``node_index``).
        channel:    ``"pos"``, ``"rot"`` or (prop) ``"scale"``.
        axis:       ``"x"``, ``"y"`` or ``"z"`` (``"z"`` for a hinge: its rotation axis).
        words:      uint16 array, one word per sample (for a sampled record a view of
                    the record's words: writing into it changes the record).
        encoding:   ``"angle16"`` or ``"binary16"``.
        hinge:      a sampled hinge bone's one angle (a rotation about z).
        node_index: the prop node, or None.
        constant:   a prop channel stored as one constant (its word repeated here).
    """

    bone_id: int
    channel: str
    axis: str
    words: np.ndarray
    encoding: str
    hinge: bool = False
    node_index: int | None = None
    constant: bool = False


# --- sampled --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Column:
    """One 16-bit word of a sampled frame: which bone, channel and axis it is.

    ``encoding`` is "binary16" for the root position and "angle16" otherwise;
    ``hinge`` marks the one-angle bones (a rotation about z, ``layout.HINGE_AXIS``)."""

    bone_id: int
    channel: str
    axis: str
    encoding: str
    hinge: bool = False


def sampled_columns(mask: int) -> list[Column]:
    """The words of a sampled frame for a 48-bit bone mask (bit n = bone n): root
    position x, y, z (binary16), root rotation x, y, z, then per masked bone in id
    order 3 angles, or 1 for a hinge bone."""
    cols = [Column(0, "pos", a, "binary16") for a in "xyz"]
    cols += [Column(0, "rot", a, "angle16") for a in "xyz"]
    for bone in range(MASK_BONES):
        if mask >> bone & 1:
            if bone in HINGE_BONES:
                cols.append(Column(bone, "rot", HINGE_AXIS, "angle16", hinge=True))
            else:
                cols += [Column(bone, "rot", a, "angle16") for a in "xyz"]
    return cols


@dataclass(eq=False)
class SampledRecord:
    """A sampled record (rig word 0x8000 | rig): one fixed-size frame per frame.

    Attributes:
        frame_count: number of frames.
        rig:         rig id (bits 0-14 of the rig word).
        mask:        the 48-bit bone mask (bits 0-31 from 0x06, 32-47 from 0x0A).
        unknown_0c:  the word at 0x0C (0 in the retail file; perhaps mask bits 48-63).
        words:       uint16 array (frame_count, n_columns): each frame's words,
                     column j described by ``columns[j]``. Edit it (or use
                     :meth:`set_values`) and the writer writes the change.
        trailing:    bytes after the record's frames in the given raw bytes (kept so
                     writing is exact; empty for every record of the retail file).
        frame_info_high: bit 15 of the frame word (never set in the retail file; kept).
    """

    frame_count: int
    rig: int
    mask: int
    unknown_0c: int
    words: np.ndarray
    trailing: bytes = b""
    frame_info_high: int = 0

    @property
    def columns(self) -> list[Column]:
        """What each word of a frame is (see :func:`sampled_columns`)."""
        return sampled_columns(self.mask)

    @property
    def bone_ids(self) -> list[int]:
        """The masked bones in id order (bone 0, the root, is always there)."""
        return [b for b in range(MASK_BONES) if self.mask >> b & 1]

    @property
    def len_frame(self) -> int:
        return 2 * self.words.shape[1]

    @property
    def len_record(self) -> int:
        """Bytes the record occupies: 0x0E + frame_count * len_frame."""
        return 0x0E + self.frame_count * self.len_frame

    @property
    def root_position(self) -> np.ndarray:
        """(frame_count, 3) root x, y, z in metres (y is about the hip height)."""
        return _half(self.words[:, :3])

    def channels(self) -> list[Channel]:
        """One channel per column, in frame order (root px, py, pz, rx, ry, rz, then the
        masked bones); each channel's ``words`` is a view of this record's ``words``."""
        return [Channel(c.bone_id, c.channel, c.axis, self.words[:, j], c.encoding, hinge=c.hinge)
                for j, c in enumerate(self.columns)]

    def values(self, unit: str = "rad", half: HalfRule = "ieee") -> np.ndarray:
        """(n_columns, frame_count) float array: positions in metres (binary16, decoded by
        ``half``), angles in ``unit``."""
        factor = rotation_scale(unit)
        out = self.words.view(np.int16).astype(np.float64).T * (factor / 65536.0)
        out[:3] = _half(self.words[:, :3], half).T
        return out

    def set_values(self, column: int, values, unit: str = "rad") -> None:
        """Set column ``column`` (an index into :attr:`columns`) to ``values``, one
        per frame: metres for the root position, angles in ``unit`` otherwise."""
        v = np.asarray(values, dtype=np.float64)
        if v.shape != (self.frame_count,):
            raise ValueError(f"need {self.frame_count} values, got shape {v.shape}")
        if self.columns[column].encoding == "binary16":
            self.words[:, column] = half_words(v)
        else:
            self.words[:, column] = angle_words(v / _check_unit(unit)).view(np.uint16)

    def to_dict(self) -> dict:
        """The header fields, for ``motn dump`` (the frames are the tracks)."""
        return {"kind": "sampled", "frame_count": self.frame_count, "rig": self.rig,
                "len_frame": self.len_frame, "mask": self.mask, "bone_ids": self.bone_ids,
                "hinge_bones": sorted(HINGE_BONES & set(self.bone_ids)),
                "unknown_0c": self.unknown_0c}

    def __repr__(self) -> str:
        return (f"SampledRecord(frames={self.frame_count}, rig={self.rig}, "
                f"bones={self.bone_ids}, len_frame={self.len_frame})")


def _checked_frame_count(frame_word: int, rig_word: int, kind: str, frame_count: int | None,
                         base: int) -> int:
    """The record's frame count, after checking its kind and the expected count."""
    if record_kind(rig_word) != kind:
        raise MotnError(f"record is {record_kind(rig_word)}, not {kind} (rig word 0x{rig_word:04x})",
                        offset=base + 2, field="record.rig_info")
    fc = frame_word & FRAME_COUNT_MASK
    if frame_count is not None and frame_count != fc:
        raise MotnError(f"record has {fc} frames, expected {frame_count}", offset=base,
                        field="record.frame_info")
    return fc


def decode_sampled(raw: bytes, frame_count: int | None = None, *, base: int = 0) -> SampledRecord:
    """Decode a sampled record from its bytes.

    ``frame_count``, if given, must match the record's. ``base`` is the record's
    absolute offset, for the offsets in errors. Raises MotnError naming the field.
    """
    raw = bytes(raw)
    if len(raw) < 0x0E:
        raise MotnError(f"a sampled record needs a 14-byte header, got {len(raw)} bytes",
                        offset=base, field="sampled_body.unknown_0c")
    fi, ri, stride, m_lo, m_hi, w0c = struct.unpack_from("<3HI2H", raw)
    fc = _checked_frame_count(fi, ri, "sampled", frame_count, base)
    mask = m_lo | m_hi << 32
    n_cols = len(sampled_columns(mask))
    if stride != 2 * n_cols:
        raise MotnError(f"len_frame is {stride}, but the mask 0x{mask:012x} selects {n_cols} "
                        f"words ({2 * n_cols} bytes) per frame", offset=base + 4,
                        field="sampled_body.check_len_frame")
    end = 0x0E + fc * stride
    if len(raw) < end:
        raise MotnError(f"{fc} frames of {stride} bytes need {end} bytes, the record has "
                        f"{len(raw)}", offset=base + len(raw), field="sampled_body.frames")
    words = np.frombuffer(raw, dtype="<u2", count=fc * n_cols, offset=0x0E) \
        .astype(np.uint16).reshape(fc, n_cols)
    return SampledRecord(frame_count=fc, rig=ri & RIG_ID_MASK, mask=mask, unknown_0c=w0c,
                         words=words, trailing=raw[end:], frame_info_high=fi & WIDE_COUNTS_BIT)


def encode_sampled(view: SampledRecord) -> bytes:
    """The bytes of a sampled record (the inverse of :func:`decode_sampled`)."""
    words = np.asarray(view.words)
    n_cols = len(sampled_columns(view.mask))
    if words.ndim != 2 or words.shape != (view.frame_count, n_cols):
        raise MotnError(f"words must be ({view.frame_count}, {n_cols}) for mask "
                        f"0x{view.mask:012x}, got {words.shape}", field="sampled_body.frames")
    if not 0 <= view.mask < 1 << MASK_BONES or not 0 <= view.frame_count <= FRAME_COUNT_MASK:
        raise MotnError("mask or frame count out of range", field="sampled_body.mask_bones_0_31")
    if 2 * n_cols > U2_MAX:
        raise MotnError("frame too long", field="sampled_body.len_frame")
    head = struct.pack("<3HI2H", view.frame_count | view.frame_info_high,
                       NOT_KEYFRAMED_BIT | view.rig, 2 * n_cols,
                       view.mask & U4_MAX, view.mask >> 32, view.unknown_0c)
    return head + words.astype("<u2").tobytes() + bytes(view.trailing)


# --- prop -----------------------------------------------------------------------------------------

@dataclass(eq=False)
class PropNode:
    """One node of a prop record, as stored (raw words; properties give real units).

    Attributes:
        scale_words:       (3,) uint16, constant scale x, y, z (binary16).
        scale_array_words: (num_samples, 3) uint16 per-frame scales, or None.
        angle_words:       (3,) int16 constant angles x, y, z.
        angle_array_words: per axis, a (num_samples,) int16 array or None.
        position_words:    (3,) uint16 constant position x, y, z (binary16 metres).
        num_samples:       samples per array, the record's frame_count + 1.
    """

    scale_words: np.ndarray
    scale_array_words: np.ndarray | None
    angle_words: np.ndarray
    angle_array_words: list[np.ndarray | None]
    position_words: np.ndarray
    num_samples: int

    @property
    def scale(self) -> np.ndarray:
        return _half(self.scale_words)

    @property
    def scales(self) -> np.ndarray | None:
        return None if self.scale_array_words is None else _half(self.scale_array_words)

    @property
    def angle(self) -> np.ndarray:
        """(3,) constant angles in radians."""
        return np.asarray(self.angle_words, dtype=np.float64) * ANGLE_TO_RADIANS

    @property
    def angle_arrays(self) -> list[np.ndarray | None]:
        """Per axis the (num_samples,) angles in radians, or None."""
        return [None if a is None else np.asarray(a, dtype=np.float64) * ANGLE_TO_RADIANS
                for a in self.angle_array_words]

    @property
    def position(self) -> np.ndarray:
        return _half(self.position_words)

    @property
    def rotations(self) -> np.ndarray:
        """(num_samples, 3) radians: each axis's array, or its constant where it has none."""
        return np.stack([a if a is not None else np.full(self.num_samples, self.angle[i])
                         for i, a in enumerate(self.angle_arrays)], axis=1)

    def channel_words(self, channel: str, axis: int) -> tuple[np.ndarray, bool]:
        """The per-sample uint16 words of one channel and whether it is a constant."""
        n = self.num_samples
        # A constant is one word seen n times (read-only, stride 0: no memory per sample).
        if channel == "pos":
            return _repeated(self.position_words[axis], n), True
        if channel == "rot":
            a = self.angle_array_words[axis]
            if a is None:
                return _repeated(int(np.int16(self.angle_words[axis]).view(np.uint16)), n), True
            return np.asarray(a, dtype=np.int16).view(np.uint16), False
        if self.scale_array_words is None:
            return _repeated(self.scale_words[axis], n), True
        return np.asarray(self.scale_array_words[:, axis], dtype=np.uint16), False

    def to_dict(self) -> dict:
        """Which channels have arrays (the values are the tracks)."""
        return {"animated_axes": ["xyz"[i] for i, a in enumerate(self.angle_array_words)
                                  if a is not None],
                "has_scale_array": self.scale_array_words is not None}

    def __repr__(self) -> str:
        animated = "".join("xyz"[i] for i, a in enumerate(self.angle_array_words) if a is not None)
        return (f"PropNode(rot arrays={animated or '-'}, "
                f"scales={'yes' if self.scale_array_words is not None else 'no'})")


#: Track order within a prop node: position, rotation, scale; x, y, z each.
PROP_CHANNELS = ("pos", "rot", "scale")


@dataclass(eq=False)
class PropRecord:
    """A prop/object record (rig word 0xffff).

    Attributes:
        frame_count: number of frames; arrays have frame_count + 1 samples
                     (frames 0 .. frame_count).
        unknown_04:  the word at 0x04 (0x3c00, binary16 1.0, in the retail file).
        unknown_06:  the word at 0x06 (0 in the retail file).
        unknown_0a:  the word at 0x0A (0 in the retail file).
        nodes:       the nodes in file order.
        trailing:    bytes after the record's arrays in the given raw bytes.
        frame_info_high: bit 15 of the frame word (never set in the retail file; kept).
    """

    frame_count: int
    unknown_04: int
    nodes: list[PropNode]
    unknown_06: int = 0
    unknown_0a: int = 0
    trailing: bytes = b""
    frame_info_high: int = 0

    @property
    def num_samples(self) -> int:
        return self.frame_count + 1

    @property
    def len_record(self) -> int:
        """Bytes the record occupies."""
        n = 12 + 32 * len(self.nodes)
        for node in self.nodes:
            n += (6 if node.scale_array_words is not None else 0) * self.num_samples
            n += sum(2 * self.num_samples for a in node.angle_array_words if a is not None)
        return n

    def channels(self) -> list[Channel]:
        """Per node, 9 channels: pos x/y/z (constants, binary16 metres), rot x/y/z
        (int16 angles), scale x/y/z (binary16 factors); ``num_samples`` words each
        (frames 0 .. frame_count). ``node_index`` names the node; ``bone_id`` is -1."""
        out = []
        for i, node in enumerate(self.nodes):
            for channel in PROP_CHANNELS:
                for a in range(3):
                    words, const = node.channel_words(channel, a)
                    out.append(Channel(-1, channel, "xyz"[a], words,
                                       "angle16" if channel == "rot" else "binary16",
                                       node_index=i, constant=const))
        return out

    def values(self, unit: str = "rad", half: HalfRule = "ieee") -> np.ndarray:
        """(9 * n_nodes, num_samples) float array in channel order (see :meth:`channels`);
        binary16 words decoded by ``half``."""
        chans = self.channels()
        if not chans:
            return np.zeros((0, self.num_samples))
        return np.stack([decode_words(c.words, c.encoding, unit, half) for c in chans])

    def set_values(self, node: int, channel: str, axis: str, values, unit: str = "rad") -> None:
        """Set one channel of node ``node`` to ``values`` (``num_samples`` of them):
        angles in ``unit``, scales as factors. An angle or scale array is created
        where the node had a constant. Positions are constants only (the format's
        position arrays are not known), so they take one value."""
        n = self.nodes[node]
        a = "xyz".index(axis)
        v = np.asarray(values, dtype=np.float64)
        if channel == "pos":
            if v.size != 1 and not (v.size and np.all(v == v.flat[0])):
                raise MotnError("a prop node's position is a constant (no position arrays are "
                                "known); pass one value", field="prop_position_axis.ofs_positions")
            n.position_words[a] = half_words(v.flat[0])
            return
        if v.shape != (self.num_samples,):
            raise ValueError(f"need {self.num_samples} values (frames 0..{self.frame_count}), "
                             f"got shape {v.shape}")
        if channel == "rot":
            n.angle_array_words[a] = angle_words(v / _check_unit(unit))
        elif channel == "scale":
            if n.scale_array_words is None:
                n.scale_array_words = np.tile(n.scale_words, (self.num_samples, 1)).astype(np.uint16)
            n.scale_array_words[:, a] = half_words(v)
        else:
            raise ValueError(f"channel must be one of {PROP_CHANNELS}, not {channel!r}")

    def to_dict(self) -> dict:
        """The header fields and which node channels are arrays (values are the tracks)."""
        return {"kind": "prop", "frame_count": self.frame_count, "num_samples": self.num_samples,
                "unknown_04": self.unknown_04, "nodes": [node.to_dict() for node in self.nodes]}

    def __repr__(self) -> str:
        return f"PropRecord(frames={self.frame_count}, nodes={len(self.nodes)})"


def decode_prop(raw: bytes, frame_count: int | None = None, *, base: int = 0) -> PropRecord:
    """Decode a prop record from its bytes (``base``: its absolute offset, for errors).

    ``frame_count``, if given, must match the record's. Raises MotnError naming
    the offset and the motn.ksy field.
    """
    raw = bytes(raw)
    if len(raw) < 12:
        raise MotnError(f"a prop record needs a 12-byte header, got {len(raw)} bytes",
                        offset=base, field="prop_body.num_nodes")
    fi, ri, u04, u06, n_nodes, u0a = struct.unpack_from("<6H", raw)
    fc = _checked_frame_count(fi, ri, "prop", frame_count, base)
    ns = fc + 1
    if len(raw) < 12 + 32 * n_nodes:
        raise MotnError(f"{n_nodes} node records need {12 + 32 * n_nodes} bytes, the record has "
                        f"{len(raw)}", offset=base + 8, field="prop_body.nodes")
    pos = 12 + 32 * n_nodes
    nodes = []

    def take(ofs: int, count: int, dtype: str, what: str, at: int) -> np.ndarray:
        nonlocal pos
        if ofs != pos:
            raise MotnError(f"node {k}'s {what} array offset is 0x{ofs:x}, but its arrays "
                            f"continue at 0x{pos:x}", offset=base + at,
                            field="prop_node_arrays.check_scales_start" if what == "scale"
                            else "prop_angle_array.check_start")
        end = pos + 2 * count
        if end > len(raw):
            raise MotnError(f"node {k}'s {what} array runs past the record's end",
                            offset=base + pos, field="prop_node_arrays.scales" if what == "scale"
                            else "prop_angle_array.samples")
        a = np.frombuffer(raw, dtype=dtype, count=count, offset=pos).copy()
        pos = end
        return a

    for k in range(n_nodes):
        at = 12 + 32 * k
        w = struct.unpack_from("<16H", raw, at)
        if w[10] or w[12] or w[14]:
            raise MotnError(f"node {k} has a position array offset; position arrays are not "
                            f"known", offset=base + at + 20, field="prop_node_arrays.check_position_array")
        scales = take(w[0], 3 * ns, "<u2", "scale", at).astype(np.uint16).reshape(ns, 3) \
            if w[0] else None
        arrays: list[np.ndarray | None] = []
        for i in range(3):
            ofs = w[4 + 2 * i]
            arrays.append(take(ofs, ns, "<i2", "xyz"[i] + " angle", at + 8 + 4 * i)
                          .astype(np.int16) if ofs else None)
        nodes.append(PropNode(
            scale_words=np.array(w[1:4], dtype=np.uint16), scale_array_words=scales,
            angle_words=np.array(w[5:10:2], dtype=np.uint16).view(np.int16),
            angle_array_words=arrays,
            position_words=np.array(w[11:16:2], dtype=np.uint16), num_samples=ns))
    return PropRecord(frame_count=fc, unknown_04=u04, nodes=nodes, unknown_06=u06, unknown_0a=u0a,
                      trailing=raw[pos:], frame_info_high=fi & WIDE_COUNTS_BIT)


def encode_prop(view: PropRecord) -> bytes:
    """The bytes of a prop record (the inverse of :func:`decode_prop`): node records,
    then each node's arrays in node order (scales, then x, y, z angles)."""
    ns = view.num_samples
    if not 0 <= view.frame_count <= FRAME_COUNT_MASK:
        raise MotnError(f"frame count {view.frame_count} is outside 0..32767", field="record.frame_info")
    pos = 12 + 32 * len(view.nodes)
    heads, arrays = [], []
    for k, node in enumerate(view.nodes):
        fields = [0] * 16
        if node.scale_array_words is not None:
            sa = np.asarray(node.scale_array_words, dtype=np.uint16)
            if sa.shape != (ns, 3):
                raise MotnError(f"node {k}: scale array must be ({ns}, 3), got {sa.shape}",
                                field="prop_node_arrays.scales")
            fields[0] = pos
            arrays.append(sa.astype("<u2").tobytes())
            pos += 6 * ns
        fields[1:4] = [int(x) for x in node.scale_words]
        for i in range(3):
            fields[5 + 2 * i] = int(np.int16(node.angle_words[i]).view(np.uint16))
            a = node.angle_array_words[i]
            if a is not None:
                a = np.asarray(a, dtype=np.int16)
                if a.shape != (ns,):
                    raise MotnError(f"node {k}: {'xyz'[i]} angle array must have {ns} samples, "
                                    f"got {a.shape}", field="prop_angle_array.samples")
                fields[4 + 2 * i] = pos
                arrays.append(a.astype("<i2").tobytes())
                pos += 2 * ns
        fields[11:16:2] = [int(x) for x in node.position_words]
        if pos > U2_MAX and k < len(view.nodes) - 1:
            raise MotnError("prop arrays past offset 0xffff cannot be addressed",
                            field="prop_node.ofs_scales")
        heads.append(struct.pack("<16H", *fields))
    head = struct.pack("<6H", view.frame_count | view.frame_info_high, PROP_RIG_WORD, view.unknown_04,
                       view.unknown_06,
                       len(view.nodes), view.unknown_0a)
    return head + b"".join(heads) + b"".join(arrays) + bytes(view.trailing)


def decode_kind(raw: bytes, frame_count: int | None = None, *, base: int = 0
                ) -> SampledRecord | PropRecord | None:
    """The decoded view of a sampled or prop record; None for a keyframed one."""
    if len(raw) < 4:
        raise MotnError(f"record is {len(raw)} bytes, shorter than its 4-byte start", offset=base,
                        field="record.rig_info")
    kind = record_kind(int.from_bytes(bytes(raw[2:4]), "little"))
    if kind == "prop":
        return decode_prop(raw, frame_count, base=base)
    if kind == "sampled":
        return decode_sampled(raw, frame_count, base=base)
    return None


def encode_kind(view: SampledRecord | PropRecord) -> bytes:
    """:func:`encode_sampled` or :func:`encode_prop`, by the view's type."""
    if isinstance(view, SampledRecord):
        return encode_sampled(view)
    if isinstance(view, PropRecord):
        return encode_prop(view)
    raise TypeError(f"expected a SampledRecord or PropRecord, got {type(view).__name__}")
