"""The decisions of issue 23 and the evidence that holds them: the Euler order, the hinge
axis, which way characters face, the side names per rig and the game's binary16 decoding
(docs/SEMANTICS.md, "Axes, sides and the Euler order"; tools/evidence sections 13-15)."""
from __future__ import annotations

import importlib.machinery
import importlib.util
import re
from pathlib import Path

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import bones, layout, rotation

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def real(real_bytes):
    return motn_kaitai.load(real_bytes)


@pytest.fixture(scope="module")
def evidence():
    """tools/evidence as a module (its arm fit is the one the docs quote)."""
    loader = importlib.machinery.SourceFileLoader("motn_evidence", str(ROOT / "tools" / "evidence"))
    spec = importlib.util.spec_from_loader("motn_evidence", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


# --- rotations ----------------------------------------------------------------------------------

def test_euler_matrices_are_rz_ry_rx_of_right_hand_rotations():
    x, y, z = 0.3, -1.1, 2.0
    rx = np.array([[1, 0, 0], [0, np.cos(x), -np.sin(x)], [0, np.sin(x), np.cos(x)]])
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    rz = np.array([[np.cos(z), -np.sin(z), 0], [np.sin(z), np.cos(z), 0], [0, 0, 1]])
    assert np.allclose(rotation.euler_matrices([x, y, z]), rz @ ry @ rx)
    assert np.allclose(rotation.euler_matrices([x, y, z], "xyz"), rx @ ry @ rz)
    # A quarter turn about z takes x to y (right-hand rule).
    assert np.allclose(rotation.axis_matrices("z", np.pi / 2) @ [1, 0, 0], [0, 1, 0])
    with pytest.raises(ValueError, match="order"):
        rotation.euler_matrices([x, y, z], "zzx")


def test_euler_quaternions_match_the_matrices():
    angles = np.random.default_rng(23).uniform(-4, 4, size=(200, 3))
    q = rotation.euler_quaternions(angles)
    assert q.shape == (200, 4) and np.allclose(np.linalg.norm(q, axis=1), 1)
    x, y, z, w = q.T
    from_q = np.stack([  # the rotation matrix of a unit quaternion (x, y, z, w)
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]).transpose(2, 0, 1)
    assert np.allclose(from_q, rotation.euler_matrices(angles))
    # One axis alone: the quaternion of a rotation about that axis.
    assert np.allclose(rotation.euler_quaternions([0, 0, np.pi]), [0, 0, 1, 0])


# --- bone names per rig --------------------------------------------------------------------------

def test_side_names_per_rig():
    # Rig 0 order: 25-30 the left arm, 31-36 the right; the legs as ShenmueDK names them.
    assert [bones.bone_name(b, 0) for b in (29, 35, 8, 15)] == [
        "LeftHandIKTarget", "RightHandIKTarget", "RightFootIKTarget", "LeftFootIKTarget"]
    assert bones.bone_name(34, 0xD) == "RightElbow" and bones.bone_name(28, 0xD) == "LeftElbow"
    # Rigs 4, 5, 7 number the arms the other way round; the legs stay.
    for rig in (4, 5, 7):
        assert bones.bone_name(25, rig) == "RightShoulder" and bones.bone_name(36, rig) == "LeftHand"
        assert bones.bone_name(29, rig) == "RightHandIKTarget" and bones.bone_name(5, rig) == "RightUpperLeg"
    # No-toe layouts: rig 0's ids less one from 10, less two from 16; 0x13 with swapped arms.
    assert [bones.bone_name(b, 0xF) for b in (8, 9, 14, 15, 18, 21, 27, 33)] == [
        "RightFootIKTarget", "RightFoot", "LeftFootIKTarget", "LeftFoot", "UpperTorsoIKTarget",
        "HeadLookAtTarget", "LeftHandIKTarget", "RightHandIKTarget"]
    assert bones.bone_name(33, 0x13) == "LeftHandIKTarget" and bones.bone_name(35, 9) is None
    assert bones.bone_name(10, 0xB) is None and bones.bone_name(35, 0x10) is None
    assert bones.bone_name(0, 0x15) is None and bones.bone_name(33, 0) is None
    assert [r for r in range(0x20) if bones.named_rig(r)] == sorted(bones.HUMAN_RIGS | bones.NO_TOE_RIGS)
    # Names back to ids, per rig.
    assert [bones.bone_id("righthandiktarget", r) for r in (0, 4, 0xF, 0x13, 0x10)] == [35, 29, 33, 27, None]


# --- half floats -----------------------------------------------------------------------------------

def test_game_half_decoding_differs_from_ieee_only_off_the_normal_range():
    words = np.arange(1 << 16, dtype=np.uint16)
    ieee, game = layout.half_to_float(words), layout.half_to_float(words, rule="game")
    exponent = words & layout.HALF_EXP_MASK
    normal = (exponent != 0) & (exponent != layout.HALF_EXP_MASK)
    assert np.array_equal(ieee[normal], game[normal])
    assert np.all(np.isfinite(game))                      # Inf/NaN words become numbers
    assert game[0x7C00] == 65536.0 and game[0x8000] == 0.0 and game[0x0000] == 0.0
    # A subnormal word: IEEE 1023 * 2^-24; the game 2^-15 * (1 + 1023/1024).
    assert ieee[0x03FF] == 1023 * 2.0 ** -24 and game[0x03FF] == 2.0 ** -15 * (1 + 1023 / 1024)
    assert game[0x83FF] == -game[0x03FF]
    with pytest.raises(ValueError, match="half rule"):
        layout.half_to_float(words, rule="dc")


def test_one_word_of_the_real_file_decodes_differently(real):
    differing = []
    for s in {id(s.record): s for s in real.sequences if s.kind == "keyframed"}.values():
        for t in s.tracks:
            w = np.asarray(t.words, dtype=np.uint16)
            diff = layout.half_to_float(w) != layout.half_to_float(w, rule="game")
            differing += [(s.name, t.bone_id, t.channel, t.axis, int(x)) for x in w[diff]]
    assert differing == [("AKI_AKI_KONGO_TYUKEN_C_MID", 25, "rot", "y", 0x83FF)]


# --- the real file holds the decisions ----------------------------------------------------------

def _positions(seq, x, bone):
    return {t.axis: x[i] for i, t in enumerate(seq.tracks) if t.bone_id == bone and t.channel == "pos"}


def test_characters_face_minus_z(real):
    """Forward is -z: the head-look target sits in front of the head in every base pose, and
    forward walks move the root toward -z (backward ones toward +z)."""
    bases = [s for s in real.sequences if s.kind == "keyframed" and s.name.endswith("_BASE")
             and bones.bone_name(23, s.rig) == "HeadLookAtTarget"]
    assert len(bases) >= 10
    for s in bases:
        head = _positions(s, s.sample(), 23)
        assert head["z"][0] < -0.1 and abs(head["x"][0]) < 0.01, s.name
    forward = backward = 0
    for s in real.sequences:
        if (s.kind == "keyframed" and bones.named_rig(s.rig) and re.search(r"WALK|RUN", s.name)
                and not re.search(r"TURN|SIDE|\d{3}|_[LR]$", s.name)):
            z = _positions(s, s.sample(), 0).get("z")
            if z is not None and abs(z[-1] - z[0]) > 0.2:  # a walk, not a settling step
                back = bool(re.search(r"_(B|LB|RB|BP|BS|BL|BR|B\d+)(_|$)", s.name))
                if z[-1] < z[0]:
                    forward += 1
                    assert not back, s.name
                else:
                    backward += 1
                    assert back, s.name
    assert forward >= 60 and backward >= 10


def _right_of(p, a: str, b: str) -> bool:
    """Is bone a right of bone b (median over frames) for the facing from the chest target
    to the head-look target? Right of a horizontal facing (fx, fz) is (-fz, fx)."""
    fx = p["HeadLookAtTarget"]["x"] - p["UpperTorsoIKTarget"]["x"]
    fz = p["HeadLookAtTarget"]["z"] - p["UpperTorsoIKTarget"]["z"]
    return bool(np.median((p[a]["x"] - p[b]["x"]) * -fz + (p[a]["z"] - p[b]["z"]) * fx) > 0)


def test_side_names_hold_on_the_real_file(real):
    """With forward from the chest target (20) to the head-look target (23), the bones named
    Right... are right of the ones named Left... in the records of every named rig."""
    held = total = 0
    for s in {id(s.record): s for s in real.sequences if s.kind == "keyframed"}.values():
        ids = {bones.bone_name(b, s.rig): b for b in (8, 15, 20, 23, 29, 35)}
        need = ["RightFootIKTarget", "LeftFootIKTarget", "RightHandIKTarget", "LeftHandIKTarget",
                "UpperTorsoIKTarget", "HeadLookAtTarget"]
        if not set(need) <= set(ids) or s.record.error is not None:
            continue
        x = s.sample()
        p = {name: _positions(s, x, ids[name]) for name in need}
        if not all(len(v) == 3 for v in p.values()):
            continue
        total += 1
        held += _right_of(p, "RightFootIKTarget", "LeftFootIKTarget") and \
            _right_of(p, "RightHandIKTarget", "LeftHandIKTarget")
        if s.rig in bones.ARMS_SWAPPED_RIGS:  # few records: each one must hold
            assert _right_of(p, "RightHandIKTarget", "LeftHandIKTarget"), s.name
    assert total >= 1200 and held / total > 0.88   # 1,143 of 1,273 (most of the rest lie down)


@pytest.mark.parametrize("pattern, bone", [("AKI_AKI_YS{}_R_NEW_ST", 35), ("SIN_NOZ_YS{}_R_ST", 33)])
def test_pointing_right_moves_the_right_hand_target_to_plus_x(real, pattern, bone):
    """The pointing poses YS00/45/90_R of rig 0 and of rig 0xF (the no-toe layout): the
    target named RightHandIKTarget turns from ahead (-z) toward +x as the angle grows."""
    angles = []
    for a in ("00", "45", "90"):
        seq = real[pattern.format(a)]
        hand = _positions(seq, seq.sample(), bone)
        assert bones.bone_name(bone, seq.rig) == "RightHandIKTarget"
        angles.append(np.degrees(np.arctan2(hand["x"][-1], -hand["z"][-1])))
    assert 0 < angles[0] < angles[1] < angles[2] < 90


def test_only_rz_ry_rx_with_a_z_hinge_fits_the_pointing_arm(real, evidence):
    """Sampled arm angles against the keyframed twins' hand IK target: a least-squares arm
    fit has physical bone lengths under one hypothesis of 432 (tools/evidence section 13)."""
    poses = evidence._pointing_poses(real)
    hinges = [t for t in real["AKI_AKI_YS00_R_ST"].tracks if t.hinge]
    assert [(t.bone_id, t.axis) for t in hinges] == [(34, layout.HINGE_AXIS)]
    fits = []
    for chest in evidence._axis_frames():
        for order in evidence.ORDERS:
            for axis in "xyz":
                res, sol = evidence._arm_fit(poses, chest, order, axis)
                if 0.1 < sol[6] < 0.5 and 0.1 < sol[7] < 0.5 and np.linalg.norm(sol[3:6]) < 0.4:
                    fits.append((order, axis, res, sol))
    assert len(fits) == 1
    order, axis, res, sol = fits[0]
    assert (order, axis) == (layout.EULER_ORDER, layout.HINGE_AXIS) and res < 0.002
    assert abs(sol[6] - 0.2425) < 0.01 and abs(sol[7] - 0.2507) < 0.01  # the arm's two lengths


def test_sampling_with_the_game_half_rule(real):
    """``half="game"`` samples through the game's decoding: the same curves wherever no word is
    subnormal, and the one subnormal value word of the real file moves by ~2e-7 rad."""
    from motn_kaitai import evaluate
    walk = real["A_WALK_L_02"].record
    assert np.allclose(evaluate.sample_record(walk, half="game"), evaluate.sample_record(walk),
                       rtol=0, atol=1e-12)
    seq = real["AKI_AKI_KONGO_TYUKEN_C_MID"]
    ieee, game = evaluate.sample_record(seq.record), evaluate.sample_record(seq.record, half="game")
    row = next(i for i, t in enumerate(seq.tracks) if (t.bone_id, t.channel, t.axis) == (25, "rot", "y"))
    diff = np.abs(game - ieee)
    assert np.all(np.delete(diff, row, axis=0) < 1e-12)
    assert 1e-7 < diff[row, 1] < 3e-7 and diff[row].argmax() == 1   # the key at frame 1
    with pytest.raises(ValueError, match="half"):
        evaluate.sample_record(walk, half="dc")


def test_sequences_and_tracks_take_the_half_rule(real):
    seq = real["AKI_AKI_KONGO_TYUKEN_C_MID"]
    track = next(t for t in seq.tracks if (t.bone_id, t.channel, t.axis) == (25, "rot", "y"))
    ieee, game = track.values_in("rev"), track.values_in("rev", half="game")
    assert ieee[1] == -1023 * 2.0 ** -24 and game[1] == -(2.0 ** -15) * (1 + 1023 / 1024)
    assert np.array_equal(np.delete(ieee, 1), np.delete(game, 1))
    assert np.array_equal(track.values_in(half="game"), track.values_in("rad", half="game"))
    assert np.array_equal(seq.sample(half="game"), evaluate_game(seq))
    # Sampled records: the root position words are binary16 and follow the rule too.
    sampled = real["EXB_YKI_AKI_STANDBY1"]
    assert np.array_equal(sampled.sample(half="game"), sampled.sample())  # no subnormal there
    with pytest.raises(ValueError, match="half"):
        sampled.sample(half="dc")


def evaluate_game(seq):
    from motn_kaitai import evaluate
    return evaluate.sample_record(seq.record, half="game")


def test_motn_sample_takes_the_half_rule(real_path, capsys):
    from motn_kaitai.cli import main
    name = "AKI_AKI_KONGO_TYUKEN_C_MID"
    outs = []
    for extra in ([], ["--half", "game"]):
        assert main(["sample", str(real_path), name, "--bone", "25", "--channel", "rot",
                     "--axis", "y", "--unit", "rev", "--csv", *extra]) == 0
        outs.append(capsys.readouterr().out.splitlines())
    assert outs[0][0] == outs[1][0] and outs[0][1:] != outs[1][1:]
    changed = [i for i, (a, b) in enumerate(zip(outs[0], outs[1])) if a != b]
    assert changed and all(abs(float(outs[0][i].split(",")[-1]) - float(outs[1][i].split(",")[-1]))
                           < 1e-7 for i in changed)


def test_targets_turn_with_the_root_by_the_right_hand_rule(real):
    """IK targets are in the motion's space: after a left turn by ry they keep their offsets
    along the root's turned right, Ry(ry)·x, and not along Ry(-ry)·x."""
    offsets = {1: [], -1: []}
    for name in ("AKI_AKI_TURN045_L", "AKI_AKI_TURN090_L", "AKI_AKI_TURN180_L"):
        s = real[name]
        last = {(t.bone_id, t.channel, t.axis): row[-1] for t, row in zip(s.tracks, s.sample())}
        assert last[0, "rot", "y"] > 0.5   # a left turn is a positive ry
        for sign in offsets:
            right = rotation.euler_matrices([0, sign * last[0, "rot", "y"], 0]) @ [1, 0, 0]
            offsets[sign].append([np.dot([last[b, "pos", a] - last[0, "pos", a] for a in "xyz"], right)
                                  for b in (8, 15, 29, 35)])
    kept, transposed = np.array(offsets[1]), np.array(offsets[-1])
    assert np.ptp(kept, axis=0).max() < 0.01 and np.all(np.sign(kept) == [1, -1, -1, 1])
    assert np.ptp(transposed, axis=0).max() > 0.2
