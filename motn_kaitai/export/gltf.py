"""glTF 2.0 export of MOTN sequences: ``motn export`` (docs/EXPORT.md).

Every exported animation holds a key at every integer frame 0..frame_count-1 (time
frame/30 s), each the value of :meth:`Sequence.sample` there, so any glTF reader (Blender's
importer drops CUBICSPLINE tangents) plays the motion as the library evaluates it.

Flat (no rig): one node per animated MOTN bone (per prop node for prop records), children
of one root node per rig id; position channels become translations (metres), rotation
channels rotations q = qz ⊗ qy ⊗ qx, prop scales scales. Channels as stored; IK targets
are not solved. With a rig (:mod:`.rig`) the nodes are the rig's joints in a skin and the
two-bone chains are solved so their ends reach the IK targets.

>>> from motn_kaitai import load, sample_path
>>> doc = build_flat([load(sample_path())["GEN_CODES"]])
>>> doc.json["animations"][0]["name"], doc.json["asset"]["version"]
('GEN_CODES', '2.0')
"""
from __future__ import annotations

import base64
import struct
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import orjson

from ..bones import bone_name
from ..errors import MotnError
from ..layout import HINGE_AXIS, HalfRule
from ..model import Sequence
from ..rotation import euler_quaternions
from . import rotations

if TYPE_CHECKING:
    from .rig import Rig

__all__ = ["FPS", "HINGE_AXIS", "MOTN_AXES", "FACING", "FLAT_NOTE", "RIG_NOTE", "MAX_GLTF_SAMPLES",
           "NodeMotion", "SequenceMotion", "GltfDocument", "sequence_motion", "sequence_motions",
           "build_flat", "build_rigged", "gltf_chunks", "check_size"]

#: Frames per second of MOTN motion (a key at every frame, time frame/FPS).
FPS = 30
#: How MOTN coordinates map to glTF's, written to ``asset.extras.motn_axes``.
MOTN_AXES = "identity: MOTN x, y, z are glTF x, y, z (both +Y up, right-handed, metres)"
#: Which way a character faces in MOTN (and so glTF) coordinates (docs/EXPORT.md).
FACING = "-Z"
#: The flat export's label (asset extras and docs).
FLAT_NOTE = "channels as stored; IK targets are not solved"
#: Samples (tracks x frames, summed over the sequences) one export writes at most, so a
#: hostile file's shared heavy records cannot blow memory (about 60 bytes of peak memory
#: each). The retail file: 3,610,034.
MAX_GLTF_SAMPLES = 8_000_000
#: Euler rule written to the asset extras.
EULER_RULE = "R = Rz*Ry*Rx (X applied first), q = qz*qy*qx, local transform T*R"

_FLOAT = 5126  # glTF componentType FLOAT


@dataclass
class NodeMotion:
    """One node's animated transform over a sequence: arrays of frame_count rows or None."""
    index: int                  # MOTN bone id, or the prop node's index
    name: str
    translation: np.ndarray | None = None   # (F, 3) metres
    rotation: np.ndarray | None = None      # (F, 4) x, y, z, w
    scale: np.ndarray | None = None         # (F, 3) factors


@dataclass
class SequenceMotion:
    """The per-node transforms of one sequence, from :meth:`Sequence.sample`."""
    name: str
    kind: str
    rig: int
    frame_count: int
    group: str                  # "rig:N" for skeleton records, "prop:NAME" for prop records
    nodes: list[NodeMotion] = field(default_factory=list)
    extras: dict[str, Any] = field(default_factory=dict)


def node_name(index: int, rig: int, prop: bool = False) -> str:
    """A node's name: the bone's name, else ``bone_<id>``; ``node_<i>`` for a prop node."""
    if prop:
        return f"node_{index}"
    return bone_name(index, rig) or f"bone_{index}"


def sequence_motion(seq: Sequence, half: HalfRule = "ieee") -> SequenceMotion:
    """The nodes ``seq`` animates and their transforms at every frame (MotnError, naming the
    sequence, if it is damaged or a value is not finite); ``half`` is the binary16 rule of
    :meth:`Sequence.sample` ("ieee", or "game": the game's decoding)."""
    tracks = seq.tracks
    values = seq.sample(half=half)
    frames = seq.frame_count
    prop = seq.kind == "prop"
    bad = ~np.isfinite(values).all(axis=1) if len(values) else np.zeros(0, bool)
    if bad.any():
        t = tracks[int(np.argmax(bad))]
        raise MotnError(f"track {t.bone_id if not prop else getattr(t, 'node_index', -1)} "
                        f"{t.channel}.{t.axis} has a non-finite value", sequence=seq.name)
    motion = SequenceMotion(seq.name, seq.kind, seq.rig, frames,
                            f"prop:{seq.name}" if prop else f"rig:{seq.rig}")
    # rows of each (node, channel) gathered into one array per channel, converted at once
    slots: dict[str, dict[int, int]] = {"pos": {}, "rot": {}, "scale": {}}
    placed: list[tuple[str, int, int, int]] = []  # channel, node, axis column, track row
    for row, track in enumerate(tracks):
        index = int(getattr(track, "node_index", -1)) if prop else int(track.bone_id)
        axis = HINGE_AXIS if getattr(track, "hinge", False) else track.axis
        table = slots[track.channel]
        table.setdefault(index, len(table))
        placed.append((track.channel, index, "xyz".index(axis), row))
    arrays = {channel: np.full((len(table), frames, 3), 1.0 if channel == "scale" else 0.0)
              for channel, table in slots.items()}
    for channel, index, column, row in placed:
        arrays[channel][slots[channel][index], :, column] = values[row]
    quats = rotations.continuous(euler_quaternions(arrays["rot"]))
    for index in sorted(set().union(*slots.values())):
        node = NodeMotion(index, node_name(index, seq.rig, prop))
        if index in slots["pos"]:
            node.translation = arrays["pos"][slots["pos"][index]]
        if index in slots["rot"]:
            node.rotation = quats[slots["rot"][index]]
        if index in slots["scale"]:
            node.scale = arrays["scale"][slots["scale"][index]]
        motion.nodes.append(node)
    return motion


def sequence_motions(sequences: Iterable[Sequence], errors: list[str],
                     half: HalfRule = "ieee") -> list[SequenceMotion]:
    """The motions of the sequences that are not damaged; a message per damaged one (naming
    it, its field and offset) is appended to ``errors``."""
    motions = []
    for seq in sequences:
        try:
            motions.append(sequence_motion(seq, half))
        except MotnError as exc:
            errors.append(str(exc.with_context(sequence=seq.name)))
    return motions


def check_size(sequences: Iterable[Sequence]) -> None:
    """Refuse up front an export of more than :data:`MAX_GLTF_SAMPLES` samples."""
    total = 0
    for seq in sequences:
        try:
            total += seq.frame_count * len(seq.tracks)
        except MotnError:
            continue  # a damaged sequence is reported where it is exported
    if total > MAX_GLTF_SAMPLES:
        raise MotnError(f"samples to export: {total:,} is more than the limit of "
                        f"{MAX_GLTF_SAMPLES:,} (motn_kaitai.export.gltf.MAX_GLTF_SAMPLES); "
                        "name the sequences to export (motn export FILE SEQ...)")


# --------------------------------------------------------------------------- the document

@dataclass
class GltfDocument:
    """A glTF document: its JSON object, its one binary buffer, and the sequences left out
    (name, reason): glTF has no empty animation, so a sequence without tracks has none."""
    json: dict[str, Any]
    buffer: bytes
    left_out: list[tuple[str, str]] = field(default_factory=list)


class Builder:
    """Accumulates nodes, accessors and the binary buffer of one glTF document."""

    def __init__(self, extras: dict[str, Any]) -> None:
        from .._version import __version__
        self.doc: dict[str, Any] = {
            "asset": {"version": "2.0", "generator": f"motn-kaitai {__version__}", "extras": extras},
            "scene": 0, "scenes": [{"name": "MOTN", "nodes": []}], "nodes": [],
            "animations": [], "accessors": [], "bufferViews": [], "buffers": []}
        self.chunks: list[bytes] = []
        self.length = 0
        self.times: dict[int, int] = {}
        self.left_out: list[tuple[str, str]] = []

    def node(self, node: dict[str, Any], parent: int | None = None) -> int:
        """Add a node (under ``parent``, else a scene root); its index."""
        index = len(self.doc["nodes"])
        self.doc["nodes"].append(node)
        if parent is None:
            self.doc["scenes"][0]["nodes"].append(index)
        else:
            self.doc["nodes"][parent].setdefault("children", []).append(index)
        return index

    def accessor(self, data: np.ndarray, kind: str, bounds: bool = False) -> int:
        """Add float data (rows of ``kind``: SCALAR, VEC3, VEC4, MAT4) as a buffer view and
        accessor; its accessor index. ``bounds`` writes min/max (required on inputs)."""
        data = np.ascontiguousarray(data, dtype="<f4")
        raw = data.tobytes()
        view = {"buffer": 0, "byteOffset": self.length, "byteLength": len(raw)}
        self.doc["bufferViews"].append(view)
        self.chunks.append(raw)
        self.length += len(raw)  # float32 data keeps every offset a multiple of 4
        columns = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[kind]
        acc: dict[str, Any] = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": _FLOAT,
                               "count": len(raw) // (4 * columns), "type": kind}
        if bounds:
            flat = data.reshape(-1, columns)
            acc["min"] = [float(v) for v in flat.min(axis=0)]
            acc["max"] = [float(v) for v in flat.max(axis=0)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def time_accessor(self, frame_count: int) -> int:
        """The input accessor of frames 0..frame_count-1 at FPS (shared by equal lengths)."""
        if frame_count not in self.times:
            times = np.arange(frame_count, dtype=np.float64) / FPS
            self.times[frame_count] = self.accessor(times, "SCALAR", bounds=True)
        return self.times[frame_count]

    def animation(self, name: str, frame_count: int, targets: list[tuple[int, str, np.ndarray]],
                  extras: dict[str, Any]) -> None:
        """One animation of ``targets`` (node, path, values at every frame), LINEAR keys;
        none (noted in ``left_out``) when there is no target."""
        if not targets or frame_count < 1:
            self.left_out.append((name, "it has no tracks (glTF has no empty animation)" if not targets
                                  else "it has no frames (glTF has no empty animation)"))
            return
        time = self.time_accessor(frame_count)
        samplers, channels = [], []
        for node, path, values in targets:
            kind = "VEC4" if path == "rotation" else "VEC3"
            samplers.append({"input": time, "output": self.accessor(values, kind),
                             "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": node, "path": path}})
        self.doc["animations"].append({"name": name, "channels": channels, "samplers": samplers,
                                       "extras": extras})

    def finish(self) -> GltfDocument:
        """The document with its buffer (buffers[0].uri is set only when written as .gltf)."""
        self.doc["buffers"] = [{"byteLength": self.length}]
        for key in ("animations", "accessors", "bufferViews"):
            if not self.doc[key]:
                del self.doc[key]
        return GltfDocument(self.doc, b"".join(self.chunks), self.left_out)


def asset_extras(kind: str, note: str) -> dict[str, Any]:
    """The ``asset.extras`` every export writes: axes, facing, Euler rule, frame rate."""
    return {"motn_export": kind, "motn_note": note, "motn_axes": MOTN_AXES,
            "motn_facing": FACING, "motn_euler": EULER_RULE, "motn_hinge_axis": HINGE_AXIS,
            "motn_fps": FPS}


def animation_extras(motion: SequenceMotion) -> dict[str, Any]:
    """The ``extras`` of a sequence's animation: its kind, rig id and frame count."""
    return {"motn_kind": motion.kind, "motn_rig": motion.rig, "motn_frame_count": motion.frame_count,
            **motion.extras}


def build_flat(sequences: Iterable[Sequence | SequenceMotion]) -> GltfDocument:
    """The flat glTF document of ``sequences`` (or their motions), one animation each."""
    motions = [m if isinstance(m, SequenceMotion) else sequence_motion(m) for m in sequences]
    builder = Builder(asset_extras("flat", FLAT_NOTE))
    roots: dict[str, int] = {}
    nodes: dict[tuple[str, int], int] = {}
    for motion in motions:  # one root per rig id (per sequence for props), then its nodes by id
        if motion.group not in roots:
            prop = motion.kind == "prop"
            extras = {"motn_prop": motion.name} if prop else {"motn_rig": motion.rig}
            roots[motion.group] = builder.node(
                {"name": f"MOTN_prop_{motion.name}" if prop else f"MOTN_rig_{motion.rig}",
                 "extras": extras})
    for group, indexes in _group_nodes(motions).items():
        prop = group.startswith("prop:")
        for index, name in indexes:
            extras = {"motn_prop_node": index} if prop else {"motn_bone_id": index}
            nodes[group, index] = builder.node({"name": name, "extras": extras}, roots[group])
    for motion in motions:
        targets = []
        for node in motion.nodes:
            target = nodes[motion.group, node.index]
            for path, values in (("translation", node.translation), ("rotation", node.rotation),
                                 ("scale", node.scale)):
                if values is not None:
                    targets.append((target, path, values))
        builder.animation(motion.name, motion.frame_count, targets, animation_extras(motion))
    return builder.finish()


def _group_nodes(motions: list[SequenceMotion]) -> dict[str, list[tuple[int, str]]]:
    """Per group, its animated nodes (index, name) sorted by index."""
    found: dict[str, dict[int, str]] = {}
    for motion in motions:
        bucket = found.setdefault(motion.group, {})
        for node in motion.nodes:
            bucket.setdefault(node.index, node.name)
    return {group: sorted(bucket.items()) for group, bucket in found.items()}


# --------------------------------------------------------------------------- bytes

def gltf_chunks(doc: GltfDocument, fmt: str) -> Iterator[bytes]:
    """The file's bytes in pieces: ``"gltf"`` (JSON, buffer embedded as a data URI) or
    ``"glb"`` (binary container: JSON chunk, BIN chunk, each padded to 4 bytes)."""
    if fmt == "gltf":
        head = dict(doc.json)
        if doc.buffer:
            uri = "data:application/octet-stream;base64," + base64.b64encode(doc.buffer).decode("ascii")
            head["buffers"] = [{"byteLength": len(doc.buffer), "uri": uri}]
        else:
            head.pop("buffers", None)
        yield orjson.dumps(head, option=orjson.OPT_SERIALIZE_NUMPY)
        return
    if fmt != "glb":
        raise ValueError(f"format must be gltf or glb, not {fmt!r}")
    head = dict(doc.json)
    if not doc.buffer:
        head.pop("buffers", None)
    text = orjson.dumps(head, option=orjson.OPT_SERIALIZE_NUMPY)
    text += b" " * (-len(text) % 4)
    binary = doc.buffer + b"\0" * (-len(doc.buffer) % 4)
    total = 12 + 8 + len(text) + (8 + len(binary) if doc.buffer else 0)
    yield struct.pack("<4sII", b"glTF", 2, total)
    yield struct.pack("<I4s", len(text), b"JSON") + text
    if doc.buffer:
        yield struct.pack("<I4s", len(binary), b"BIN\0")
        yield binary


# --------------------------------------------------------------------------- with a rig

#: The rig export's label (asset extras and docs).
RIG_NOTE = ("rotation channels as local rotations after the bind rotation; two-bone chains "
            "solved so their ends reach the IK targets")


def _matrices(translation: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """(n, 4, 4) matrices T·R."""
    x, y, z, w = (rotation[:, i] for i in range(4))
    m = np.zeros((len(rotation), 4, 4))
    m[:, 0, 0] = 1 - 2 * (y * y + z * z)
    m[:, 0, 1] = 2 * (x * y - z * w)
    m[:, 0, 2] = 2 * (x * z + y * w)
    m[:, 1, 0] = 2 * (x * y + z * w)
    m[:, 1, 1] = 1 - 2 * (x * x + z * z)
    m[:, 1, 2] = 2 * (y * z - x * w)
    m[:, 2, 0] = 2 * (x * z - y * w)
    m[:, 2, 1] = 2 * (y * z + x * w)
    m[:, 2, 2] = 1 - 2 * (x * x + y * y)
    m[:, :3, 3] = translation
    m[:, 3, 3] = 1.0
    return m


def build_rigged(rig: Rig, sequences: Iterable[Sequence | SequenceMotion],
                 reports: dict[str, dict[int, int]] | None = None) -> GltfDocument:
    """The glTF document of ``sequences`` on ``rig``: an armature (a skin of the rig's
    joints, no mesh) and one animation each, with the rig's chains solved. ``reports``
    gets, per sequence, the frames each solved target was out of reach (target id -> count).
    RigError if a sequence animates a bone the rig lacks."""
    from .rig import forward, solve
    motions = [m if isinstance(m, SequenceMotion) else sequence_motion(m) for m in sequences]
    builder = Builder(asset_extras("rig", RIG_NOTE))
    armature = builder.node({"name": "MOTN_armature", "extras": {"motn_rig_name": rig.name}})
    joints: dict[int, int] = {}
    for bone in rig.bones.values():
        node: dict[str, Any] = {"name": bone.name, "extras": {"motn_bone_id": bone.id},
                                "translation": list(bone.translation), "rotation": list(bone.rotation)}
        joints[bone.id] = builder.node(node, armature if bone.parent is None else joints[bone.parent])
    bind_t = {b.id: np.array([b.translation]) for b in rig.bones.values()}
    bind_r = {b.id: np.array([b.rotation]) for b in rig.bones.values()}
    world_t, world_r = forward(rig, bind_t, bind_r, 1)
    order = list(rig.bones)
    world = _matrices(np.concatenate([world_t[i] for i in order]),
                      np.concatenate([world_r[i] for i in order]))
    inverse = np.linalg.inv(world)
    inverse[:, 3, :] = [0.0, 0.0, 0.0, 1.0]  # exactly affine, as glTF requires
    ibm = builder.accessor(np.transpose(inverse, (0, 2, 1)).reshape(-1, 16), "MAT4")  # column-major
    builder.doc["skins"] = [{"name": rig.name, "joints": [joints[i] for i in order],
                             "inverseBindMatrices": ibm}]
    for motion in motions:
        pose = solve(rig, motion)
        missed = {t: n for t, n in pose.unreachable.items() if n}
        if reports is not None:
            reports[motion.name] = missed
        targets = [(joints[b], "translation", pose.local_t[b]) for b in order if b in pose.animated_t]
        targets += [(joints[b], "rotation", rotations.continuous(pose.local_r[b]))
                    for b in order if b in pose.animated_r]
        extras = animation_extras(motion)
        extras["motn_ik_solved"] = pose.solved
        extras["motn_ik_unreachable_frames"] = {str(t): n for t, n in missed.items()}
        builder.animation(motion.name, motion.frame_count, targets, extras)
    return builder.finish()
