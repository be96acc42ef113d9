"""Bone (node) names of the human rigs, per rig.

A MOTN bone id is the index of a node in the rig's node layout (the game matches
block-1 ``bone`` against that index: LemonHaze420/shenmue, ``src/s1/motion_parse.cpp``,
``MOTN_LoadAnimation``), so what an id means depends on the record's rig. The public
per-rig layouts (``src/s1/motion.hpp``, ``kMotionRigTypes``) give three human layouts,
and the real file bears out each fact used here (docs/SEMANTICS.md, "Bone names",
``tools/evidence`` sections 8, 12-14):

- the 37-node human layout of rig 0 (rigs 0-3, 6, 8, 0xA, 0xC, 0xD): :data:`HUMAN_BONES`;
- the same layout with the two arm chains the other way round (rigs 4, 5, 7:
  :data:`ARMS_SWAPPED_RIGS`): ids 25-30 are the right arm there, 31-36 the left;
- a 35-node layout without toe nodes (rigs 9, 0xB, 0xE, 0xF, 0x13): ids 0-9 are
  the same bones, every id from 10 up is another node, so only ids 0-9 are named.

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
#: Rigs of the 37-node layout whose arm ids are the other way round: 25-30 right, 31-36 left.
ARMS_SWAPPED_RIGS = frozenset({0x4, 0x5, 0x7})
#: Rigs with the 35-node human layout (no toe nodes): only ids below 10 mean the same bones.
NO_TOE_RIGS = frozenset({0x9, 0xB, 0xE, 0xF, 0x13})
#: The arm ids, two chains of six: id and id + 6 are the same bone on the two sides.
ARM_IDS = range(25, 37)
#: On the no-toe layout, ids from here up are other nodes than on the 37-node one.
NO_TOE_FIRST_SHIFTED_ID = 10


def bone_name(bone_id: int, rig: int = 0) -> str | None:
    """The name of ``bone_id`` on rig ``rig``, or None where no layout here names it."""
    if rig in NO_TOE_RIGS:
        return HUMAN_BONES.get(bone_id) if bone_id < NO_TOE_FIRST_SHIFTED_ID else None
    if rig not in HUMAN_RIGS:
        return None
    if rig in ARMS_SWAPPED_RIGS and bone_id in ARM_IDS:
        bone_id += 6 if bone_id < 31 else -6  # the same bone of the other chain
    return HUMAN_BONES.get(bone_id)


def named_rig(rig: int) -> bool:
    """True when :func:`bone_name` names bones of ``rig`` (a human layout known here)."""
    return rig in HUMAN_RIGS or rig in NO_TOE_RIGS
