"""Decoded views of the two non-keyframed record kinds: sampled and prop.

Both are pure functions of a record's bytes (as in ``Record.raw``): the
structure comes from the generated parser of motn.ksy (``sampled_body`` and
``prop_body``), the arrays are numpy arrays in real units.

>>> from motn_kaitai import load, sample_path
>>> from motn_kaitai.kinds import decode_prop
>>> record = load(sample_path())["GEN_PROP"].record
>>> prop = decode_prop(record.raw)
>>> prop.nodes[0].rotations.shape  # (frames + 1, 3) radians
(6, 3)

Units: int16 angles are 16-bit turns (0x10000 = 360 degrees) and become
radians; binary16 words become floats (scales as factors, positions in
metres).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from io import BytesIO

import numpy as np
from kaitaistruct import KaitaiStream

from .errors import MotnError
from .layout import half_to_float, record_kind
from .spec import Motn, wrap_kaitai_error

__all__ = ["SampledRecord", "PropNode", "PropRecord", "decode_sampled", "decode_prop",
           "decode_kind", "ANGLE_TO_RADIANS"]

#: Radians per unit of a 16-bit angle (0x10000 = 360 degrees).
ANGLE_TO_RADIANS = 2.0 * math.pi / 65536.0


def _half(words) -> np.ndarray:
    """binary16 bit patterns (any int sequence) as float64 values."""
    return half_to_float(words)


def _parse(raw: bytes, expected: str, frame_count: int | None):
    """The generated record parsed from ``raw`` (record offset 0), checked to be of ``expected`` kind."""
    try:
        record = Motn.Record(0, KaitaiStream(BytesIO(bytes(raw))), None, None)
    except Exception as exc:
        raise wrap_kaitai_error(exc) from exc
    if record.kind.name != expected:
        raise MotnError(f"record is {record.kind.name}, not {expected} (rig word 0x{record.rig_info:04x})",
                        offset=0, field="record.rig_info")
    if frame_count is not None and frame_count != record.num_frames:
        raise MotnError(f"record has {record.num_frames} frames, expected {frame_count}",
                        offset=0, field="record.frame_info")
    return record, record._io.pos()


@dataclass(eq=False)
class SampledRecord:
    """A sampled record (rig word 0x8000 | rig): one fixed-size frame per frame.

    Attributes:
        frame_count:  number of frames.
        rig:          rig id (bits 0-14 of the rig word).
        len_frame:    bytes per frame (the stride at record offset 0x04).
        channel_mask: the 32-bit mask at 0x06 (meaning unknown).
        unknown_0a:   the word at 0x0A (21 in the retail file).
        unknown_0c:   the word at 0x0C (0 in the retail file).
        frames:       uint8 array (frame_count, len_frame), the frames' bytes.
        len_record:   bytes the record occupies: 0x0E + frame_count * len_frame.
    """

    frame_count: int
    rig: int
    len_frame: int
    channel_mask: int
    unknown_0a: int
    unknown_0c: int
    frames: np.ndarray
    len_record: int

    @property
    def root_position(self) -> np.ndarray:
        """(frame_count, 3) float array: the first three binary16 words of each
        frame, root x, y, z in metres (inferred from the values: y is about the
        hip height)."""
        words = self.frames[:, :6].copy().view("<u2")
        return _half(words).reshape(self.frame_count, 3)

    @property
    def words(self) -> np.ndarray:
        """(frame_count, len_frame // 2) uint16 array: each frame as 16-bit words
        (their layout after the root position is not known)."""
        n = self.len_frame // 2
        return self.frames[:, :2 * n].copy().view("<u2").reshape(self.frame_count, n)

    def to_dict(self) -> dict:
        """JSON-ready data (for ``motn dump``): header fields, root positions in
        metres and each frame's words."""
        return {"kind": "sampled", "frame_count": self.frame_count, "rig": self.rig,
                "len_frame": self.len_frame, "channel_mask": self.channel_mask,
                "unknown_0a": self.unknown_0a, "unknown_0c": self.unknown_0c,
                "root_position": self.root_position.tolist(),
                "frame_words": self.words.tolist()}

    def __repr__(self) -> str:
        return f"SampledRecord(frames={self.frame_count}, rig={self.rig}, len_frame={self.len_frame})"


def decode_sampled(raw: bytes, frame_count: int | None = None) -> SampledRecord:
    """Decode a sampled record from its bytes (trailing bytes are ignored).

    ``frame_count``, if given, must match the record's. Raises MotnError.
    """
    record, end = _parse(raw, "sampled", frame_count)
    body = record.body
    fc = record.num_frames
    frames = np.frombuffer(bytes(raw), dtype=np.uint8, count=fc * body.len_frame,
                           offset=0x0E).reshape(fc, body.len_frame)
    return SampledRecord(frame_count=fc, rig=record.rig_id, len_frame=body.len_frame,
                         channel_mask=body.channel_mask, unknown_0a=body.unknown_0a,
                         unknown_0c=body.unknown_0c, frames=frames, len_record=end)


@dataclass(eq=False)
class PropNode:
    """One node of a prop record.

    Attributes:
        scale:        (3,) constant scale x, y, z.
        scales:       (frame_count + 1, 3) per-frame scales, or None if the
                      node has no scale array.
        angle:        (3,) constant angles x, y, z in radians.
        angle_arrays: per axis, the (frame_count + 1,) per-frame angles in
                      radians, or None where the axis has no array.
        position:     (3,) constant position x, y, z in metres.
        num_samples:  samples per array, the record's frame_count + 1.
    """

    scale: np.ndarray
    scales: np.ndarray | None
    angle: np.ndarray
    angle_arrays: list[np.ndarray | None]
    position: np.ndarray
    num_samples: int

    @property
    def rotations(self) -> np.ndarray:
        """(frame_count + 1, 3) radians: each axis's array, or its constant where it has none."""
        return np.stack([a if a is not None else np.full(self.num_samples, self.angle[i])
                         for i, a in enumerate(self.angle_arrays)], axis=1)

    def to_dict(self) -> dict:
        """JSON-ready data: constants, which axes have arrays, per-frame rotations and scales."""
        return {"scale": self.scale.tolist(), "angle": self.angle.tolist(),
                "position": self.position.tolist(),
                "animated_axes": ["xyz"[i] for i, a in enumerate(self.angle_arrays) if a is not None],
                "rotations": self.rotations.tolist(),
                "scales": None if self.scales is None else self.scales.tolist()}

    def __repr__(self) -> str:
        animated = "".join("xyz"[i] for i, a in enumerate(self.angle_arrays) if a is not None)
        return f"PropNode(rot arrays={animated or '-'}, scales={'yes' if self.scales is not None else 'no'})"


@dataclass(eq=False)
class PropRecord:
    """A prop/object record (rig word 0xffff).

    Attributes:
        frame_count: number of frames; arrays have frame_count + 1 samples.
        unknown_04:  the word at 0x04 (0x3c00, binary16 1.0, in the retail file).
        nodes:       the nodes in file order.
        len_record:  bytes the record occupies.
    """

    frame_count: int
    unknown_04: int
    nodes: list[PropNode]
    len_record: int

    def to_dict(self) -> dict:
        """JSON-ready data (for ``motn dump``): per node the constants and the
        per-frame rotations (radians) and scales."""
        return {"kind": "prop", "frame_count": self.frame_count, "unknown_04": self.unknown_04,
                "nodes": [node.to_dict() for node in self.nodes]}

    def __repr__(self) -> str:
        return f"PropRecord(frames={self.frame_count}, nodes={len(self.nodes)})"


def decode_prop(raw: bytes, frame_count: int | None = None) -> PropRecord:
    """Decode a prop record from its bytes (trailing bytes are ignored).

    ``frame_count``, if given, must match the record's. Raises MotnError.
    """
    record, end = _parse(raw, "prop", frame_count)
    body = record.body
    nodes = []
    for node, arrays in zip(body.nodes, body.arrays):
        scales = None
        if node.ofs_scales:
            scales = _half(arrays.scales).reshape(-1, 3)
        angle_arrays = [np.asarray(a.samples, dtype=np.float64) * ANGLE_TO_RADIANS
                        if a.ofs_angles else None for a in arrays.angles]
        nodes.append(PropNode(
            scale=_half(node.scale),
            scales=scales,
            angle=np.array([r.angle for r in node.rotation], dtype=np.float64) * ANGLE_TO_RADIANS,
            angle_arrays=angle_arrays,
            position=_half([p.position for p in node.position]),
            num_samples=body.num_samples))
    return PropRecord(frame_count=record.num_frames, unknown_04=body.unknown_04, nodes=nodes,
                      len_record=end)


def decode_kind(raw: bytes, frame_count: int | None = None) -> SampledRecord | PropRecord | None:
    """The decoded view of a sampled or prop record; None for a keyframed one."""
    if len(raw) < 4:
        raise MotnError(f"record is {len(raw)} bytes, shorter than its 4-byte start", offset=0,
                        field="record.rig_info")
    kind = record_kind(int.from_bytes(bytes(raw[2:4]), "little"))
    if kind == "prop":
        return decode_prop(raw, frame_count)
    if kind == "sampled":
        return decode_sampled(raw, frame_count)
    return None
