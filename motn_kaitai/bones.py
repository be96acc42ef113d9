"""Bone (node) names for the standard human rig.

The names are those of the ``IKBoneID`` enum in ShenmueDK
(https://github.com/Shenmue-Mods/ShenmueDK, ``include/shendk/types/model.h``),
which numbers bones as MOTN block 1 does. One correction comes from the real
file: ShenmueDK names 33 ``LeftHandIKTarget`` and 35 ``LeftHandIKTarget_Dupe``,
but 35 is the id with position channels in the records of the human rig
(the mirror of 29, ``RightHandIKTarget``), while 33 has none there; so 35 is
named ``LeftHandIKTarget`` and 33 is left unnamed. ``tools/evidence`` prints
the record counts behind this (docs/SEMANTICS.md quotes them).

The hinge bones 7/14/28/34, which only sampled records carry (one angle each), are
named from the file: 7/14 sit between upper leg and foot and bend one way only
(-68..-20 and -65..-17 degrees), 28/34 between arm and hand-IK target and bend the
other way (+32..+102, +23..+132): knees and elbows (docs/SEMANTICS.md, "Bone names").
Ids 4, 10, 11 and 17 stay unnamed: see docs/SEMANTICS.md for why.

Ids are per rig: the rig ids 0-0xD use this id set, other rigs (cat, dog, ...)
use different ids that no public source names, so :func:`bone_name` returns
None for them, as for any id not in the list.
"""
from __future__ import annotations

#: MOTN bone id -> name, after ShenmueDK's IKBoneID, with 35 (not 33) as the left-hand IK target.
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
    25: "RightShoulder",
    26: "RightArm",
    28: "RightElbow",
    29: "RightHandIKTarget",
    30: "RightHand",
    31: "LeftShoulder",
    32: "LeftArm",
    34: "LeftElbow",
    35: "LeftHandIKTarget",
    36: "LeftHand",
}

#: Rig ids whose records use the standard human id set (in the real file, rigs 0-0xD all
#: animate subsets of it; tools/evidence prints the counts). Other rigs use other ids.
HUMAN_RIGS = frozenset(range(0x0E))


def bone_name(bone_id: int, rig: int = 0) -> str | None:
    """The name of ``bone_id`` on rig ``rig``, or None where no source names it."""
    if rig not in HUMAN_RIGS:
        return None
    return HUMAN_BONES.get(bone_id)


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
