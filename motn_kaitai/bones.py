"""Bone (node) names of the human rigs, per rig.

A MOTN bone id is the index of a node in the rig's node layout (the game matches
block-1 ``bone`` against that index: LemonHaze420/shenmue, ``src/s1/motion_parse.cpp``,
``MOTN_LoadAnimation``), so what an id means depends on the record's rig. The public
per-rig layouts (``src/s1/motion.hpp``, ``kMotionRigTypes``) give three human layouts,
and the real file bears out each fact used here (docs/SEMANTICS.md, "Bone names",
``tools/evidence`` sections 8, 12-14):

- the 37-node human layout of rig 0 (rigs 0-3, 6, 8, 0xA, 0xC, 0xD): :data:`HUMAN_BONES`;
- a 35-node layout without the two toe nodes (rigs 9, 0xB, 0xE, 0xF, 0x13:
  :data:`NO_TOE_RIGS`): ids 0-9 are the same bones, 10-15 are rig 0's 11-16 and
  16-34 are rig 0's 18-36 (the real file's SIN and PNW records carry their IK
  targets at 8, 14, 18, 21, 27 and 33);
- on rigs 4, 5, 7 and 0x13 (:data:`ARMS_SWAPPED_RIGS`) the two arm chains are
  numbered the other way round: the right arm comes first.

Other rigs (cat, dog, ...) have layouts this module does not name.

The names follow ShenmueDK's ``IKBoneID`` enum
(https://github.com/Shenmue-Mods/ShenmueDK, ``include/shendk/types/model.h``), with
three corrections from the real file:

- **Sides.** Characters face -z with y up, so their right is +x. The leg names hold
  (4-10 is the right leg), but on rig 0 the arm ids 25-30 are the *left* arm and 31-36
  the *right* one, against ShenmueDK's names: relative to each frame's facing, the hand
  IK target 35 is right of 29 in the records of the rig-0 layout and left of it on
  rigs 4, 5, 7, and the pointing poses ``AKI_AKI_YS{00,45,90}_R_*`` move 35 from
  straight ahead to the right.
- 35, not 33, is the (right) hand's IK target: it has position channels in the
  human-rig records, 33 has none there (33 is a second upper-arm node).
- The hinge bones 7/14/28/34, which only sampled records carry (one angle each, a
  rotation about Z), are the knees and elbows: they sit between upper leg or arm
  and the IK target and bend one way only.

Ids 4, 10, 11 and 17 (the hip-joint offsets and the toes by the layout) stay
unnamed: no record moves them (docs/SEMANTICS.md).
"""
from __future__ import annotations

#: MOTN bone id -> name on the rig-0 layout (rigs 0-3, 6, 8, 0xA, 0xC, 0xD).
HUMAN_BONES: dict[int, str] = {
    0: "Root",
    1: "Hip",
    5: "RightUpperLeg",
    7: "RightKnee",
    8: "RightFootIKTarget",
    9: "RightFoot",
    12: "LeftUpperLeg",
    14: "LeftKnee",
    15: "LeftFootIKTarget",
    16: "LeftFoot",
    18: "Torso",
    20: "UpperTorsoIKTarget",
    21: "Neck",
    23: "HeadLookAtTarget",
    25: "LeftShoulder",
    26: "LeftArm",
    28: "LeftElbow",
    29: "LeftHandIKTarget",
    30: "LeftHand",
    31: "RightShoulder",
    32: "RightArm",
    34: "RightElbow",
    35: "RightHandIKTarget",
    36: "RightHand",
}

#: Rigs with the 37-node human layout (the arms in either order).
HUMAN_RIGS = frozenset({0x0, 0x1, 0x2, 0x3, 0x4, 0x5, 0x6, 0x7, 0x8, 0xA, 0xC, 0xD})
#: Rigs with the 35-node human layout (no toe nodes).
NO_TOE_RIGS = frozenset({0x9, 0xB, 0xE, 0xF, 0x13})
#: Rigs whose arm chains are numbered the other way round (the right arm first).
ARMS_SWAPPED_RIGS = frozenset({0x4, 0x5, 0x7, 0x13})
#: The arm ids on the rig-0 layout, two chains of six: id and id + 6 are the same bone.
ARM_IDS = range(25, 37)
#: Where the no-toe layout's ids fall one behind rig 0's: from 10 (no right toe) and again
#: from 16 (no left toe). It has 35 nodes.
NO_TOE_GAPS = (10, 16)
NO_TOE_NODES = 35


def rig0_bone_id(bone_id: int, rig: int) -> int | None:
    """The id on the rig-0 layout of the bone ``bone_id`` is on ``rig``, or None where the
    rig's layout is not known here (or has no such node)."""
    if rig in NO_TOE_RIGS:
        if not 0 <= bone_id < NO_TOE_NODES:
            return None
        bone_id += sum(bone_id >= gap for gap in NO_TOE_GAPS)
    elif rig not in HUMAN_RIGS:
        return None
    if rig in ARMS_SWAPPED_RIGS and bone_id in ARM_IDS:
        bone_id += 6 if bone_id < 31 else -6  # the same bone of the other chain
    return bone_id


def bone_name(bone_id: int, rig: int = 0) -> str | None:
    """The name of ``bone_id`` on rig ``rig``, or None where no layout here names it."""
    same = rig0_bone_id(bone_id, rig)
    return None if same is None else HUMAN_BONES.get(same)


def named_rig(rig: int) -> bool:
    """True when :func:`bone_name` names bones of ``rig`` (a human layout known here)."""
    return rig in HUMAN_RIGS or rig in NO_TOE_RIGS


#: Ids a layout here can name (the 37-node layout's 0-36).
NAMED_IDS = range(37)


def bone_id(name: str, rig: int = 0) -> int | None:
    """The id of the bone called ``name`` (any case) on rig ``rig``, or None."""
    wanted = name.lower()
    for i in NAMED_IDS:
        found = bone_name(i, rig)
        if found is not None and found.lower() == wanted:
            return i
    return None


def _mirrors() -> dict[int, int]:
    ids = {name: bone for bone, name in HUMAN_BONES.items()}
    out = {}
    for bone, name in HUMAN_BONES.items():
        for a, b in (("Right", "Left"), ("Left", "Right")):
            if name.startswith(a) and name.replace(a, b, 1) in ids:
                out[bone] = ids[name.replace(a, b, 1)]
    return out


#: Human-rig bone id -> the id of its mirror (RightArm <-> LeftArm), from the names above.
MIRRORED_BONES: dict[int, int] = _mirrors()
