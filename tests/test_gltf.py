"""glTF export (docs/EXPORT.md): the documents read back with our own reader reproduce
Sequence.sample() at every frame under the documented mappings; gltf-validator reports no
error and no warning; with the synthetic rig the IK ends reach their targets."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import motn_kaitai
from gltf_files import (REAL_FLAT, REAL_RIG, RIG_FILE, ROOT, accessor, euler_matrices, expected_flat,
                        quaternion_matrices, read_gltf, rotation_angles, validate)
from motn_kaitai.export import gltf
from motn_kaitai.rotation import euler_quaternions
from motn_kaitai.export import rig as rigs

TRANSLATION_TOL = 1e-5   # metres
ROTATION_TOL = 1e-4      # radians
REACH_TOL = 1e-3         # metres


@pytest.fixture(scope="module")
def real(real_path):
    return motn_kaitai.load(real_path)


@pytest.fixture(scope="module")
def human_rig():
    return rigs.load_rig(RIG_FILE)


def write(doc, path, fmt):
    path.write_bytes(b"".join(gltf.gltf_chunks(doc, fmt)))
    return path


def animations_by_name(doc):
    return {a["name"]: a for a in doc["animations"]}


def check_flat(path, sequences):
    """Every animated node of every animation equals the sequence's samples."""
    doc, buffer = read_gltf(path)
    assert doc["asset"]["extras"]["motn_note"] == "channels as stored; IK targets are not solved"
    assert doc["asset"]["extras"]["motn_axes"].startswith("identity")
    nodes = doc["nodes"]
    animations = animations_by_name(doc)
    for seq in sequences:
        if not seq.tracks:
            assert seq.name not in animations
            continue
        anim = animations[seq.name]
        expected = expected_flat(seq)
        seen = set()
        for channel in anim["channels"]:
            sampler = anim["samplers"][channel["sampler"]]
            times = accessor(doc, buffer, sampler["input"])
            assert np.allclose(times * 30, np.arange(seq.frame_count), atol=1e-4)
            acc = doc["accessors"][sampler["input"]]
            assert acc["min"] == [0.0] and np.isclose(acc["max"][0], (seq.frame_count - 1) / 30)
            assert sampler["interpolation"] in ("LINEAR", "STEP")
            node = nodes[channel["target"]["node"]]
            index = node["extras"].get("motn_bone_id", node["extras"].get("motn_prop_node"))
            path_ = channel["target"]["path"]
            values = accessor(doc, buffer, sampler["output"])
            seen.add((index, path_))
            if path_ == "rotation":
                got = quaternion_matrices(values)
                assert rotation_angles(got, expected[index]["rotation"]).max() < ROTATION_TOL, (seq.name, index)
            else:
                want = expected[index][path_]
                assert np.abs(values - want).max() < TRANSLATION_TOL, (seq.name, index, path_)
        # every MOTN channel is an animation channel, and nothing else is
        assert seen == {(i, p) for i, parts in expected.items() for p in parts}


def test_flat_sample_reproduces_sample_values(tmp_path):
    motn = motn_kaitai.load(motn_kaitai.sample_path())
    seqs = [s for s in motn if s.error is None]
    doc = gltf.build_flat(seqs)
    assert doc.left_out == [("GEN_NO_TRACKS", "it has no tracks (glTF has no empty animation)")]
    check_flat(write(doc, tmp_path / "sample.gltf", "gltf"), seqs)
    check_flat(write(doc, tmp_path / "sample.glb", "glb"), seqs)


def test_flat_real_reproduces_sample_values(real, tmp_path):
    seqs = [real[n] for n in REAL_FLAT]
    assert {s.kind for s in seqs} == {"keyframed", "sampled", "prop"}
    check_flat(write(gltf.build_flat(seqs), tmp_path / "real.glb", "glb"), seqs)


def test_flat_nodes_only_for_animated_bones_under_one_root_per_rig(real):
    doc = gltf.build_flat([real["A_WALK_L_02"]]).json
    roots = doc["scenes"][0]["nodes"]
    assert [doc["nodes"][r]["name"] for r in roots] == ["MOTN_rig_0"]
    ids = [doc["nodes"][c]["extras"]["motn_bone_id"] for c in doc["nodes"][roots[0]]["children"]]
    animated = sorted({t.bone_id for t in real["A_WALK_L_02"].tracks})
    assert ids == animated
    names = [doc["nodes"][c]["name"] for c in doc["nodes"][roots[0]]["children"]]
    assert names[0] == "Root" and "bone_4" not in names


def test_hinge_angle_is_a_rotation_about_z(real):
    seq = real["EXB_YKI_AKI_STANDBY1"]
    motion = gltf.sequence_motion(seq)
    knee = next(n for n in motion.nodes if n.index == 7)
    angle = next(row for t, row in zip(seq.tracks, seq.sample()) if t.bone_id == 7)
    assert np.abs(knee.rotation[:, :2]).max() < 1e-12  # no x or y part
    assert np.allclose(2 * np.arctan2(knee.rotation[:, 2], knee.rotation[:, 3]), angle)


def test_quaternion_rule_is_z_y_x():
    rng = np.random.default_rng(7)
    euler = rng.uniform(-np.pi, np.pi, (200, 3))
    q = euler_quaternions(euler)
    assert rotation_angles(quaternion_matrices(q), euler_matrices(euler)).max() < 1e-12
    # and it is not another order (x applied last would differ)
    assert rotation_angles(quaternion_matrices(q), np.transpose(euler_matrices(-euler), (0, 2, 1))).max() > 0.1


def test_quaternions_are_continuous(real):
    for node in gltf.sequence_motion(real["A_WALK_L_02"]).nodes:
        if node.rotation is not None and len(node.rotation) > 1:
            assert (np.sum(node.rotation[1:] * node.rotation[:-1], axis=1) >= 0).all()


def test_validator_flat_and_rigged(real, human_rig, tmp_path):
    motn = motn_kaitai.load(motn_kaitai.sample_path())
    files = [write(gltf.build_flat([s for s in motn if s.error is None]), tmp_path / "sample.gltf", "gltf")]
    for name in REAL_FLAT:
        files.append(write(gltf.build_flat([real[name]]), tmp_path / f"{name}.glb", "glb"))
    files.append(write(gltf.build_flat([real[n] for n in REAL_FLAT]), tmp_path / "all-kinds.gltf", "gltf"))
    files.append(write(gltf.build_rigged(human_rig, [real[n] for n in REAL_RIG]), tmp_path / "rig.glb", "glb"))
    files.append(write(gltf.build_rigged(human_rig, [real["A_WALK_L_02"]]), tmp_path / "rig.gltf", "gltf"))
    for report in validate(files):
        assert report["errors"] == 0 and report["warnings"] == 0, report


def test_validator_conformance_files(tmp_path):
    from motn_kaitai.synth import conformance
    files = []
    for case in conformance.suite_files():
        motn = motn_kaitai.load(case.data)
        errors = []
        motions = gltf.sequence_motions(motn, errors)
        if any(m.nodes for m in motions):
            files.append(write(gltf.build_flat(motions), tmp_path / f"{case.name}.glb", "glb"))
    assert files
    for report in validate(files):
        assert report["errors"] == 0 and report["warnings"] == 0, report


# --------------------------------------------------------------------------- the rig


def chain_lengths(rig, chain):
    return (np.linalg.norm(rig.bones[chain.hinge].translation), np.linalg.norm(rig.bones[chain.end].translation))


def test_ik_ends_reach_targets(real, human_rig):
    reports = {}
    doc = gltf.build_rigged(human_rig, [real[n] for n in REAL_RIG], reports)
    assert len(doc.json["animations"]) == len(REAL_RIG)
    solved = 0
    for name in REAL_RIG:
        pose = rigs.solve(human_rig, gltf.sequence_motion(real[name]))
        for chain in human_rig.chains:
            if chain.target not in pose.solved:
                continue
            solved += 1
            l1, l2 = chain_lengths(human_rig, chain)
            d = np.linalg.norm(pose.world_t[chain.target] - pose.world_t[chain.upper], axis=1)
            reachable = (d > abs(l1 - l2) + 1e-4) & (d < l1 + l2 - 1e-4)
            miss = np.linalg.norm(pose.world_t[chain.end] - pose.world_t[chain.target], axis=1)
            assert miss[reachable].max(initial=0) < REACH_TOL, (name, chain.target)
            far = d >= l1 + l2 + 1e-4
            assert pose.unreachable[chain.target] >= far.sum()
            assert reports[name].get(chain.target, 0) == pose.unreachable[chain.target]
            # out of reach: the limb at full stretch, pointing at the target
            if far.any():
                reach = pose.world_t[chain.end][far] - pose.world_t[chain.upper][far]
                aim = pose.world_t[chain.target][far] - pose.world_t[chain.upper][far]
                assert np.allclose(np.linalg.norm(reach, axis=1), l1 + l2, atol=1e-6)
                cos = np.sum(reach * aim, axis=1) / np.linalg.norm(reach, axis=1) / np.linalg.norm(aim, axis=1)
                assert (cos > 1 - 1e-9).all()
    assert solved >= 8  # the two keyframed sequences each solve four chains


def test_ik_hinge_bends_about_z_with_the_rig_sign(real, human_rig):
    pose = rigs.solve(human_rig, gltf.sequence_motion(real["A_WALK_L_02"]))
    for chain in human_rig.chains:
        q = pose.local_r[chain.hinge]
        assert np.abs(q[:, :2]).max() < 1e-12
        angle = 2 * np.arctan2(q[:, 2], q[:, 3])
        angle = (angle + np.pi) % (2 * np.pi) - np.pi
        assert (np.sign(angle[np.abs(angle) > 1e-9]) == chain.bend).all(), chain


def test_rig_channels_are_local_rotations(real, human_rig):
    seq = real["A_WALK_L_02"]
    pose = rigs.solve(human_rig, gltf.sequence_motion(seq))
    chain_bones = {b for c in human_rig.chains for b in (c.upper, c.hinge)}
    for index, parts in expected_flat(seq).items():
        if "rotation" in parts and index not in chain_bones:
            got = quaternion_matrices(pose.local_r[index])
            bind = quaternion_matrices(np.array([human_rig.bones[index].rotation]))
            assert rotation_angles(got, bind @ parts["rotation"]).max() < ROTATION_TOL
        if "translation" in parts:
            assert np.abs(pose.local_t[index] - parts["translation"]).max() < TRANSLATION_TOL


def test_whole_real_file_with_rig_reaches_targets_mostly(real, human_rig):
    """The synthetic rig's proportions fit the file's human motions: the share of frames
    whose targets are out of reach stays small (figures in docs/EXPORT.md)."""
    frames = missed = 0
    for seq in list(real)[::10]:
        if seq.kind != "keyframed" or seq.rig not in human_rig.motn_rigs:
            continue
        pose = rigs.solve(human_rig, gltf.sequence_motion(seq))
        frames += seq.frame_count * len(pose.solved)
        missed += sum(pose.unreachable.values())
    assert frames > 10_000
    assert missed / frames < 0.12


# --------------------------------------------------------------------------- rig files


def good_rig():
    return json.loads(RIG_FILE.read_text())


@pytest.mark.parametrize("edit, field", [
    (lambda r: r["bones"]["5"].update(parent=7), "bones.5.parent: the parents form a cycle"),
    (lambda r: r["bones"]["5"].update(parent=99), "bones.5.parent: bone 99 is not in the rig"),
    (lambda r: r["bones"]["9"]["translation"].__setitem__(1, float("nan")), "bones.9.translation[1]"),
    (lambda r: r["bones"]["9"]["rotation"].__setitem__(0, float("inf")), "bones.9.rotation[0]"),
    (lambda r: r["bones"]["9"].update(rotation=[0, 0, 0, 2]), "bones.9.rotation: not a unit quaternion"),
    (lambda r: r["bones"]["9"].update(translation=[0, 1]), "bones.9.translation: must be a list of 3"),
    (lambda r: r["bones"].update({"200": r["bones"]["9"]}), "bones.200"),
    (lambda r: r["chains"][0].update(bend=0), "chains[0].bend"),
    (lambda r: r["chains"][0].update(hinge=9), "chains[0]: upper, hinge and end"),
    (lambda r: r.update(format="other"), "format"),
    (lambda r: r["bones"]["1"].update(colour=1), "bones.1.colour: unknown field"),
])
def test_bad_rig_names_the_field(tmp_path, edit, field):
    rig = good_rig()
    edit(rig)
    path = tmp_path / "rig.json"
    path.write_text(json.dumps(rig))
    with pytest.raises(rigs.RigError) as err:
        rigs.load_rig(path)
    assert field in str(err.value)
    assert "\n" not in str(err.value)


def test_non_finite_literal_in_rig_file(tmp_path):
    path = tmp_path / "rig.json"
    path.write_text(RIG_FILE.read_text().replace('"translation": [\n    0.0,\n    1.02', '"translation": [\n    1e999,\n    1.02', 1))
    with pytest.raises(rigs.RigError, match=r"bones.0.translation\[0\]: inf is not a finite number"):
        rigs.load_rig(path)


def test_rig_missing_a_bone_the_sequence_animates(real, human_rig):
    with pytest.raises(rigs.RigError, match=r"bones.19: missing; CAT_CAT_BASE animates bone 19 \(bone_19\)"):
        gltf.build_rigged(human_rig, [real["CAT_CAT_BASE"]])
    with pytest.raises(rigs.RigError, match="prop record"):
        gltf.build_rigged(human_rig, [real["TMN_NOBORI_HARD"]])


def test_rig_schema_accepts_the_synthetic_rig_and_refuses_a_bad_one():
    jsonschema = pytest.importorskip("jsonschema")
    schema = rigs.rig_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.validate(good_rig(), schema)
    bad = good_rig()
    bad["bones"]["5"]["translation"] = [0, 0]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, schema)


def test_synthetic_rig_is_what_make_rig_writes():
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "make-rig"), "--check"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_synthetic_rig_covers_every_human_bone_of_the_real_file(real, human_rig):
    animated = {t.bone_id for s in real if s.kind != "prop" and s.rig in human_rig.motn_rigs
                for t in s.tracks}
    assert animated <= set(human_rig.bones)


def test_export_size_is_bounded_before_any_work(monkeypatch):
    """A hostile file's entries can share one heavy record: the samples an export would
    write are counted first and refused over the limit, naming it."""
    motn = motn_kaitai.load(motn_kaitai.sample_path())
    seqs = [s for s in motn if s.error is None]
    total = sum(s.frame_count * len(s.tracks) for s in seqs)
    monkeypatch.setattr(gltf, "MAX_GLTF_SAMPLES", total - 1)
    with pytest.raises(motn_kaitai.MotnError, match=f"samples to export: {total:,} is more than the limit"):
        gltf.check_size(seqs)
    monkeypatch.setattr(gltf, "MAX_GLTF_SAMPLES", total)
    gltf.check_size(seqs)


def test_a_motion_without_frames_is_left_out():
    empty = gltf.SequenceMotion("EMPTY", "prop", 0x7FFF, 0, "prop:EMPTY",
                                [gltf.NodeMotion(0, "node_0", rotation=np.zeros((0, 4)))])
    doc = gltf.build_flat([empty])
    assert doc.left_out == [("EMPTY", "it has no frames (glTF has no empty animation)")]
    assert "animations" not in doc.json


def test_half_rule_reaches_the_export(real):
    """--half game samples with the game's binary16 rule (one subnormal word in the real file)."""
    seq = real["AKI_AKI_KONGO_TYUKEN_C_MID"]
    ieee, game = gltf.sequence_motion(seq), gltf.sequence_motion(seq, "game")
    differ = [a.index for a, b in zip(ieee.nodes, game.nodes)
              if a.rotation is not None and np.abs(a.rotation - b.rotation).max() > 1e-12]
    assert differ == [25]
    want = euler_matrices(np.stack([row for t, row in zip(seq.tracks, seq.sample(half="game"))
                                    if t.bone_id == 25 and t.channel == "rot"], axis=1))
    got = quaternion_matrices(next(n for n in game.nodes if n.index == 25).rotation)
    assert rotation_angles(got, want).max() < 1e-12
