"""Rig files for ``motn export --rig`` and the two-bone IK solver (docs/EXPORT.md).

A rig file is JSON (schema: :func:`rig_schema`, ``motn schema --rig``)::

    {"format": "motn-rig", "version": 1, "name": "...", "motn_rigs": [0, 1, ...],
     "bones": {"0": {"parent": null, "translation": [0, 0, 0], "rotation": [0, 0, 0, 1]}, ...},
     "chains": [{"upper": 5, "hinge": 7, "end": 9, "target": 8, "bend": -1}, ...]}

Per MOTN bone id: its parent (null: a child of the armature), its bind translation in the
parent's frame (metres) and bind rotation (quaternion x, y, z, w). A bone's local transform
is T·R: T its bind translation, or its position channels where the sequence has them; R
its bind rotation followed by its rotation channels (R_bind · R_channel). A chain bends at
``hinge`` about the hinge's local Z (the sign of the angle is ``bend``) and turns ``upper``
so that ``end`` reaches the world position of ``target``.

>>> rig = rig_from_dict({"format": "motn-rig", "version": 1, "bones": {
...     "0": {"parent": None, "translation": [0, 1, 0], "rotation": [0, 0, 0, 1]}}})
>>> sorted(rig.bones)
[0]
"""
from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..bones import bone_name
from . import rotations

if TYPE_CHECKING:
    from .gltf import SequenceMotion

__all__ = ["RIG_FORMAT", "RIG_VERSION", "RigError", "Bone", "Chain", "Rig", "Pose", "load_rig",
           "rig_from_dict", "rig_schema", "rig_schema_json", "solve", "check_fits", "MAX_BONE_ID"]

RIG_FORMAT = "motn-rig"
RIG_VERSION = 1
#: Bone ids are MOTN block-1 ids (7 bits).
MAX_BONE_ID = 127
#: How far a bind rotation may be from unit length (it is normalised within this).
UNIT_TOLERANCE = 1e-3
#: Distance (metres) below which a target counts as reached.
REACH_TOLERANCE = 1e-6


class RigError(ValueError):
    """A rig file that cannot be used; the message names the field (``bones.7.parent``)."""


@dataclass(frozen=True)
class Bone:
    """One joint of a rig."""
    id: int
    name: str
    parent: int | None
    translation: tuple[float, float, float]
    rotation: tuple[float, float, float, float]  # x, y, z, w


@dataclass(frozen=True)
class Chain:
    """A two-bone chain: ``upper`` → ``hinge`` → ``end``, solved to reach ``target``."""
    upper: int
    hinge: int
    end: int
    target: int
    bend: int  # +1 or -1: the sign of the hinge angle about its Z


@dataclass
class Rig:
    """A loaded rig: bones parents first, chains in file order."""
    name: str
    bones: dict[int, Bone]
    chains: list[Chain] = field(default_factory=list)
    motn_rigs: frozenset[int] | None = None

    def children(self, bone: int) -> list[int]:
        return [b.id for b in self.bones.values() if b.parent == bone]


# --------------------------------------------------------------------------- loading

def load_rig(path: str | Path) -> Rig:
    """Read and check a rig file; RigError (naming the file and field) if it is not usable."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise RigError(f"cannot read the rig file {path}: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        obj = json.loads(text, parse_constant=float)  # NaN/Infinity: reported by field below
    except (ValueError, RecursionError) as exc:
        raise RigError(f"rig file {path}: not JSON: {exc}") from None
    try:
        return rig_from_dict(obj)
    except RigError as exc:
        raise RigError(f"rig file {path}: {exc}") from None


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise RigError(f"{where}: {json.dumps(value)[:40]} is not a number")
    number = float(value)
    if not math.isfinite(number):
        raise RigError(f"{where}: {value} is not a finite number")
    return number


def _numbers(value: Any, count: int, where: str) -> tuple[float, ...]:
    if not isinstance(value, list) or len(value) != count:
        raise RigError(f"{where}: must be a list of {count} numbers")
    return tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(value))


def _bone_id(value: Any, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= MAX_BONE_ID:
        raise RigError(f"{where}: {json.dumps(value)[:40]} is not a bone id (0-{MAX_BONE_ID})")
    return value


def _bone(key: str, entry: Any) -> Bone:
    where = f"bones.{key}"
    if not re.fullmatch(r"0|[1-9][0-9]{0,2}", key) or int(key) > MAX_BONE_ID:
        raise RigError(f"{where}: the key must be a bone id 0-{MAX_BONE_ID} written in decimal")
    if not isinstance(entry, dict):
        raise RigError(f"{where}: must be an object")
    unknown = sorted(set(entry) - {"parent", "translation", "rotation", "name"})
    if unknown:
        raise RigError(f"{where}.{unknown[0]}: unknown field")
    for needed in ("parent", "translation", "rotation"):
        if needed not in entry:
            raise RigError(f"{where}.{needed}: missing")
    parent = None if entry["parent"] is None else _bone_id(entry["parent"], f"{where}.parent")
    tx, ty, tz = _numbers(entry["translation"], 3, f"{where}.translation")
    rotation = _numbers(entry["rotation"], 4, f"{where}.rotation")
    norm = math.sqrt(sum(v * v for v in rotation))
    if abs(norm - 1.0) > UNIT_TOLERANCE:
        raise RigError(f"{where}.rotation: not a unit quaternion (length {norm:.6g})")
    name = entry.get("name")
    if name is not None and (not isinstance(name, str) or not name):
        raise RigError(f"{where}.name: must be a non-empty string")
    bone_id = int(key)
    rx, ry, rz, rw = (v / norm for v in rotation)
    return Bone(bone_id, name or bone_name(bone_id) or f"bone_{bone_id}", parent, (tx, ty, tz),
                (rx, ry, rz, rw))


def rig_from_dict(obj: Any) -> Rig:
    """A :class:`Rig` from a parsed rig file; RigError naming the first bad field."""
    if not isinstance(obj, dict):
        raise RigError("the rig file must be a JSON object")
    if obj.get("format") != RIG_FORMAT:
        raise RigError(f"format: must be {RIG_FORMAT!r}")
    if obj.get("version") != RIG_VERSION:
        raise RigError(f"version: must be {RIG_VERSION}")
    unknown = sorted(set(obj) - {"format", "version", "name", "description", "motn_rigs", "bones", "chains"})
    if unknown:
        raise RigError(f"{unknown[0]}: unknown field")
    name = obj.get("name", "rig")
    if not isinstance(name, str):
        raise RigError("name: must be a string")
    bones_obj = obj.get("bones")
    if not isinstance(bones_obj, dict) or not bones_obj:
        raise RigError("bones: must be an object with at least one bone")
    bones = {b.id: b for b in (_bone(k, v) for k, v in bones_obj.items())}
    if len(bones) != len(bones_obj):
        raise RigError("bones: the same bone id is written twice")
    ordered = _parents_first(bones)
    chains = [_chain(i, c, ordered) for i, c in enumerate(_list(obj.get("chains", []), "chains"))]
    rigs = obj.get("motn_rigs")
    motn_rigs = None
    if rigs is not None:
        motn_rigs = frozenset(_rig_id(v, f"motn_rigs[{i}]") for i, v in enumerate(_list(rigs, "motn_rigs")))
    return Rig(name, ordered, chains, motn_rigs)


def _list(value: Any, where: str) -> list:
    if not isinstance(value, list):
        raise RigError(f"{where}: must be a list")
    return value


def _rig_id(value: Any, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= 0x7FFF:
        raise RigError(f"{where}: {json.dumps(value)[:40]} is not a MOTN rig id (0-32767)")
    return value


def _parents_first(bones: dict[int, Bone]) -> dict[int, Bone]:
    """The bones ordered so every parent comes before its children; RigError if not a tree."""
    for b in bones.values():
        if b.parent is not None and b.parent not in bones:
            raise RigError(f"bones.{b.id}.parent: bone {b.parent} is not in the rig")
        if b.parent == b.id:
            raise RigError(f"bones.{b.id}.parent: a bone cannot be its own parent")
    ordered: dict[int, Bone] = {}
    pending = sorted(bones)
    while pending:
        ready = [i for i in pending if bones[i].parent is None or bones[i].parent in ordered]
        if not ready:
            raise RigError(f"bones.{pending[0]}.parent: the parents form a cycle "
                           f"({', '.join(map(str, pending[:6]))}); a rig must be a tree")
        for i in ready:
            ordered[i] = bones[i]
        pending = [i for i in pending if i not in ordered]
    return ordered


def _chain(i: int, entry: Any, bones: dict[int, Bone]) -> Chain:
    where = f"chains[{i}]"
    if not isinstance(entry, dict):
        raise RigError(f"{where}: must be an object")
    ids = {}
    for part in ("upper", "hinge", "end", "target"):
        if part not in entry:
            raise RigError(f"{where}.{part}: missing")
        ids[part] = _bone_id(entry[part], f"{where}.{part}")
        if ids[part] not in bones:
            raise RigError(f"{where}.{part}: bone {ids[part]} is not in the rig")
    bend = entry.get("bend")
    if bend not in (1, -1) or isinstance(bend, bool):
        raise RigError(f"{where}.bend: must be 1 or -1 (the sign of the hinge angle about Z)")
    if bones[ids["hinge"]].parent != ids["upper"] or bones[ids["end"]].parent != ids["hinge"]:
        raise RigError(f"{where}: upper, hinge and end must be parent, child and grandchild")
    u, v = _hinge_vectors(bones[ids["hinge"]], bones[ids["end"]])
    if math.hypot(u[0] * v[0] + u[1] * v[1], u[1] * v[0] - u[0] * v[1]) < 1e-9:
        raise RigError(f"{where}: the hinge's Z axis lies along the bones, so it cannot bend them")
    return Chain(ids["upper"], ids["hinge"], ids["end"], ids["target"], int(bend))


def _hinge_vectors(hinge: Bone, end: Bone) -> tuple[np.ndarray, np.ndarray]:
    """u, v of the law of cosines: the hinge's offset seen in the hinge's bind frame, and
    the end's offset in the hinge's frame."""
    u = rotations.rotate(rotations.conjugate(np.array(hinge.rotation)), np.array(hinge.translation))
    return u, np.array(end.translation)


def check_fits(rig: Rig, motion: SequenceMotion) -> None:
    """RigError unless ``rig`` has every bone ``motion`` animates (and it is a skeleton)."""
    if motion.kind == "prop":
        raise RigError(f"{motion.name} is a prop record (its nodes are not bones); "
                       "export it without --rig")
    for node in motion.nodes:
        if node.index not in rig.bones:
            raise RigError(f"bones.{node.index}: missing; {motion.name} animates bone "
                           f"{node.index} ({node.name})")


# --------------------------------------------------------------------------- solving

@dataclass
class Pose:
    """A sequence on a rig: per bone, local and world transforms at every frame."""
    local_t: dict[int, np.ndarray]
    local_r: dict[int, np.ndarray]
    world_t: dict[int, np.ndarray]
    world_r: dict[int, np.ndarray]
    animated_t: set[int]            # bones whose translation the sequence animates
    animated_r: set[int]            # bones whose rotation it animates or the solver sets
    unreachable: dict[int, int]     # chain target -> frames it could not be reached
    solved: list[int]               # targets whose chains were solved


def forward(rig: Rig, local_t: dict[int, np.ndarray], local_r: dict[int, np.ndarray],
            frames: int) -> tuple[dict[int, np.ndarray], dict[int, np.ndarray]]:
    """World (armature-space) translations and rotations of every bone."""
    world_t: dict[int, np.ndarray] = {}
    world_r: dict[int, np.ndarray] = {}
    for b in rig.bones.values():
        if b.parent is None:
            world_t[b.id], world_r[b.id] = local_t[b.id], local_r[b.id]
        else:
            pt, pr = world_t[b.parent], world_r[b.parent]
            world_t[b.id] = pt + rotations.rotate(pr, local_t[b.id])
            world_r[b.id] = rotations.multiply(pr, local_r[b.id])
    return world_t, world_r


def solve(rig: Rig, motion: SequenceMotion) -> Pose:
    """``motion`` on ``rig``: channels as local transforms, then each chain whose target the
    sequence animates solved (hinge angle by the law of cosines, upper bone turned onto the
    target; an unreachable target gets the limb at full stretch pointing at it)."""
    check_fits(rig, motion)
    frames = motion.frame_count
    local_t: dict[int, np.ndarray] = {}
    local_r: dict[int, np.ndarray] = {}
    by_id = {n.index: n for n in motion.nodes}
    for b in rig.bones.values():
        node = by_id.get(b.id)
        bind_r = np.broadcast_to(np.array(b.rotation), (frames, 4))
        local_t[b.id] = (node.translation if node is not None and node.translation is not None
                         else np.broadcast_to(np.array(b.translation), (frames, 3)))
        local_r[b.id] = (rotations.multiply(bind_r, node.rotation)
                         if node is not None and node.rotation is not None else bind_r)
    animated_t = {n.index for n in motion.nodes if n.translation is not None}
    animated_r = {n.index for n in motion.nodes if n.rotation is not None}
    unreachable: dict[int, int] = {}
    solved: list[int] = []
    world_t, world_r = forward(rig, local_t, local_r, frames)
    moved: set[int] = set()  # bones the chains solved so far turned (and their descendants)
    for chain in rig.chains:
        if chain.target not in animated_t:
            continue
        if moved & (_ancestors(rig, chain.upper) | _ancestors(rig, chain.target)):
            world_t, world_r = forward(rig, local_t, local_r, frames)
            moved.clear()
        missed = _solve_chain(rig, chain, local_t, local_r, world_t, world_r)
        unreachable[chain.target] = int(missed)
        solved.append(chain.target)
        animated_r.update((chain.upper, chain.hinge))
        moved.update((chain.upper, chain.hinge))
    world_t, world_r = forward(rig, local_t, local_r, frames)
    return Pose(local_t, local_r, world_t, world_r, animated_t, animated_r, unreachable, solved)


def _ancestors(rig: Rig, bone: int) -> set[int]:
    """``bone`` and the bones above it."""
    found: set[int] = set()
    at: int | None = bone
    while at is not None:
        found.add(at)
        at = rig.bones[at].parent
    return found


def _solve_chain(rig: Rig, chain: Chain, local_t, local_r, world_t, world_r) -> int:
    """Set the hinge's and the upper bone's local rotations of ``chain`` (in place); the
    number of frames whose target is out of reach."""
    hinge, end = rig.bones[chain.hinge], rig.bones[chain.end]
    t_h, t_e = local_t[chain.hinge], local_t[chain.end]
    u, v = _hinge_vectors(hinge, end)
    p_u = world_t[chain.upper]
    p_t = world_t[chain.target]
    d2 = np.sum((p_t - p_u) ** 2, axis=-1)
    a = u[0] * v[0] + u[1] * v[1]
    b = u[1] * v[0] - u[0] * v[1]
    m = math.hypot(a, b)
    k = (d2 - u @ u - v @ v) / 2.0 - u[2] * v[2]
    cos = k / m
    missed = np.abs(cos) > 1.0 + 1e-12
    theta = math.atan2(b, a) + chain.bend * np.arccos(np.clip(cos, -1.0, 1.0))
    bend = rotations.axis_angle(np.array([0.0, 0.0, 1.0]), theta)
    local_r[chain.hinge] = rotations.multiply(np.array(hinge.rotation), bend)
    # where the end is now, with the upper bone as stored; turn it onto the target
    offset = t_h + rotations.rotate(local_r[chain.hinge], t_e)
    p_e = p_u + rotations.rotate(world_r[chain.upper], offset)
    turn = rotations.between(p_e - p_u, p_t - p_u)
    new_world = rotations.multiply(turn, world_r[chain.upper])
    parent = rig.bones[chain.upper].parent
    parent_r = world_r[parent] if parent is not None else rotations.IDENTITY
    local_r[chain.upper] = rotations.normalize(rotations.multiply(rotations.conjugate(parent_r), new_world))
    return int(np.count_nonzero(missed))


# --------------------------------------------------------------------------- schema

def rig_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a rig file; :func:`rig_from_dict` checks more
    (a tree, unit rotations, chains that are parent, child and grandchild)."""
    number = {"type": "number"}
    bone_id = {"type": "integer", "minimum": 0, "maximum": MAX_BONE_ID}
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": f"urn:motn-kaitai:rig-schema:{RIG_VERSION}",
        "title": "motn-kaitai rig file",
        "description": "A skeleton for `motn export --rig`: per MOTN bone id a parent, a bind "
                       "translation (metres, in the parent's frame) and a bind rotation "
                       "(quaternion x, y, z, w); two-bone IK chains (docs/EXPORT.md).",
        "type": "object",
        "required": ["format", "version", "bones"],
        "additionalProperties": False,
        "properties": {
            "format": {"const": RIG_FORMAT},
            "version": {"const": RIG_VERSION},
            "name": {"type": "string"},
            "description": {"type": "string"},
            "motn_rigs": {"type": "array", "items": {"type": "integer", "minimum": 0, "maximum": 0x7FFF},
                          "description": "the MOTN rig ids this rig is made for: with no SEQ named, "
                                         "`motn export --rig` exports the sequences of these rigs"},
            "bones": {
                "type": "object", "minProperties": 1,
                "propertyNames": {"pattern": "^(0|[1-9][0-9]?|1[01][0-9]|12[0-7])$"},
                "additionalProperties": {
                    "type": "object", "required": ["parent", "translation", "rotation"],
                    "additionalProperties": False,
                    "properties": {
                        "parent": {"oneOf": [bone_id, {"type": "null"}],
                                   "description": "null: a child of the armature"},
                        "translation": {"type": "array", "items": number, "minItems": 3, "maxItems": 3},
                        "rotation": {"type": "array", "items": number, "minItems": 4, "maxItems": 4,
                                     "description": "unit quaternion x, y, z, w"},
                        "name": {"type": "string", "minLength": 1},
                    },
                },
            },
            "chains": {
                "type": "array",
                "items": {
                    "type": "object", "required": ["upper", "hinge", "end", "target", "bend"],
                    "additionalProperties": False,
                    "properties": {"upper": bone_id, "hinge": bone_id, "end": bone_id,
                                   "target": bone_id, "bend": {"enum": [1, -1]}},
                },
            },
        },
    }


def rig_schema_json() -> str:
    """:func:`rig_schema` as indented JSON text."""
    return json.dumps(rig_schema(), indent=2) + "\n"
