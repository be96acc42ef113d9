"""Every exported glTF file imported by real Blender (bpy 5.0.1, headless, one process for
all files): each animated node's transform at every frame equals Sequence.sample() under
the documented mappings, and with the synthetic rig each IK chain's end reaches its target.

Blender's importer (facts measured with bpy 5.0.1, issue 23): it keeps the scene's frame
rate (tools/blender-import sets 30 fps first) and places keys at t*fps; each glTF animation
becomes an action of its name; nodes become Empties in quaternion mode, node extras custom
properties; location (x, y, z) -> (x, -z, y), quaternion (w, x, y, z) -> (w, x, -z, y).

bpy pins its own numpy, so it lives in its own venv (.ci/run makes .venv-blender); the
importer runs there in a subprocess. Set MOTN_BLENDER_PYTHON to use another interpreter.
"""
from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import motn_kaitai
from gltf_files import (REAL_FLAT, REAL_RIG, RIG_FILE, ROOT, TO_BLENDER, expected_flat,
                        need, quaternion_matrices, rotation_angles)
from motn_kaitai.export import gltf
from motn_kaitai.export import rig as rigs

#: Longest sequence checked in Blender. glTF times are float32: at frame f the time's rounding
#: is about f/30 * 2^-24 s, so keys far out land off the integer frames (GEN_FRAMES_MAX's last
#: key, 32,766, lands 0.004 frames late); the real file's longest sequence has 410 frames.
MAX_FRAMES = 2000
TRANSLATION_TOL = 1e-5
ROTATION_TOL = 1e-4
REACH_TOL = 1e-3
C = TO_BLENDER


def blender_python() -> str:
    """The interpreter that has bpy, or skip (fail under CI=true) with the reason."""
    python = os.environ.get("MOTN_BLENDER_PYTHON") or str(ROOT / ".venv-blender" / "bin" / "python")
    if not Path(python).exists():
        need("bpy", f"no Python with bpy at {python} (python3.11 -m venv .venv-blender && "
                    ".venv-blender/bin/pip install bpy==5.0.1, or set MOTN_BLENDER_PYTHON)")
    done = subprocess.run([python, "-c", "import bpy; print(bpy.app.version_string)"],
                          capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        need("bpy", f"{python} cannot import bpy: {done.stderr.strip().splitlines()[-1:]}")
    return python


@pytest.fixture(scope="module")
def imported(real_path, tmp_path_factory):
    """The fixed set exported, imported by Blender in one process: (sequences, report)."""
    python = blender_python()
    real = motn_kaitai.load(real_path)
    sample = motn_kaitai.load(motn_kaitai.sample_path())
    rig = rigs.load_rig(RIG_FILE)
    out = tmp_path_factory.mktemp("blender")
    jobs = {
        "sample-flat.gltf": ("flat", [s for s in sample if s.error is None and s.tracks
                                      and s.frame_count <= MAX_FRAMES]),
        "real-flat.glb": ("flat", [real[n] for n in REAL_FLAT]),
        "real-rig.glb": ("rig", [real[n] for n in REAL_RIG]),
    }
    paths = []
    for name, (kind, seqs) in jobs.items():
        doc = gltf.build_flat(seqs) if kind == "flat" else gltf.build_rigged(rig, seqs)
        path = out / name
        path.write_bytes(b"".join(gltf.gltf_chunks(doc, path.suffix[1:])))
        paths.append(path)
    report = out / "blender.json"
    done = subprocess.run([python, str(ROOT / "tools" / "blender-import"), str(report), *map(str, paths)],
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    files = {Path(f["file"]).name: f for f in json.loads(report.read_text())["files"]}
    return jobs, files, rig


def test_blender_version(imported):
    _, files, _ = imported
    assert set(files) == {"sample-flat.gltf", "real-flat.glb", "real-rig.glb"}


@pytest.mark.parametrize("name", ["sample-flat.gltf", "real-flat.glb"])
def test_flat_nodes_in_blender_equal_sample(imported, name):
    jobs, files, _ = imported
    report = files[name]
    objects = {o["name"]: o for o in report["objects"]}
    checked = 0
    for seq in jobs[name][1]:
        action = report["actions"][blender_name(seq.name)]
        assert action["frames"] == seq.frame_count
        expected = expected_flat(seq)
        found = set()
        for obj_name, got in action["objects"].items():
            obj = objects[obj_name]
            parent = objects[obj["parent"]]["props"] if obj["parent"] else {}
            mine = parent.get("motn_prop") == seq.name if seq.kind == "prop" else parent.get("motn_rig") == seq.rig
            if not mine:
                continue
            assert obj["type"] == "EMPTY" and obj["rotation_mode"] == "QUATERNION"
            index = obj["props"].get("motn_bone_id", obj["props"].get("motn_prop_node"))
            found.add(index)
            want = expected[index]
            if "translation" in want:
                loc = np.array(got["location"])
                assert np.abs(loc - want["translation"] @ C.T).max() < TRANSLATION_TOL, (seq.name, index)
            if "rotation" in want:
                rot = quaternion_matrices(np.array(got["rotation"]), "wxyz")
                assert rotation_angles(rot, C @ want["rotation"] @ C.T).max() < ROTATION_TOL, (seq.name, index)
            if "scale" in want:
                scale = np.array(got["scale"])
                assert np.abs(scale - want["scale"][:, [0, 2, 1]]).max() < TRANSLATION_TOL
            checked += 1
        assert found == set(expected), seq.name
    assert checked > 0


def blender_name(name: str) -> str:
    """An action's name in Blender: cut to 63 bytes (Blender's name limit)."""
    return name.encode("utf-8")[:63].decode("utf-8", "ignore")


def blender_world(report, action_name):
    """Per bone name: (frames, 4, 4) world matrices, Blender axes."""
    action = report["actions"][blender_name(action_name)]
    (arm,) = [v for v in action["objects"].values() if v["bones"]]
    return {b: np.array(m) for b, m in arm["bones"].items()}


def bind_worlds(rig):
    """Per bone, its rest rotation in armature space (glTF axes) from the rig file."""
    out = {}
    for bone in rig.bones.values():  # parents first
        own = quaternion_matrices(np.array([bone.rotation]))[0]
        out[bone.id] = own if bone.parent is None else out[bone.parent] @ own
    return out


def gltf_rotations(world, rest, bind_world):
    """World rotations in glTF axes: Blender's bone axes differ from the nodes' but cancel
    in pose·rest⁻¹, the turn from the rest pose, which then applies to the bind rotation."""
    delta = world[:, :3, :3] @ np.linalg.inv(rest[:3, :3])
    return C.T @ delta @ C @ bind_world


def test_rig_in_blender_equals_sample_and_reaches_targets(imported):
    jobs, files, rig = imported
    report = files["real-rig.glb"]
    (rest,) = report["rest"].values()
    rest = {b: np.array(m) for b, m in rest.items()}
    name_of = {b.id: b.name for b in rig.bones.values()}
    chain_bones = {b for c in rig.chains for b in (c.upper, c.hinge)}
    binds = bind_worlds(rig)
    reached = 0
    for seq in jobs["real-rig.glb"][1]:
        world = blender_world(report, seq.name)
        assert len(world) == len(rig.bones)
        heads = {i: world[name_of[i]][:, :3, 3] @ C for i in name_of}     # back to glTF axes
        rots = {i: gltf_rotations(world[name_of[i]], rest[name_of[i]], binds[i]) for i in name_of}
        for index, want in expected_flat(seq).items():
            if "translation" in want:  # root and IK targets: children of the armature
                assert np.abs(heads[index] - want["translation"]).max() < TRANSLATION_TOL, (seq.name, index)
            if "rotation" in want and index not in chain_bones:
                parent = rig.bones[index].parent
                local = rots[index] if parent is None else np.transpose(rots[parent], (0, 2, 1)) @ rots[index]
                bind = quaternion_matrices(np.array([rig.bones[index].rotation]))
                assert rotation_angles(local, bind @ want["rotation"]).max() < ROTATION_TOL, (seq.name, index)
        for chain in rig.chains:
            if chain.target not in {i for i, w in expected_flat(seq).items() if "translation" in w}:
                continue
            l1 = np.linalg.norm(rig.bones[chain.hinge].translation)
            l2 = np.linalg.norm(rig.bones[chain.end].translation)
            d = np.linalg.norm(heads[chain.target] - heads[chain.upper], axis=1)
            reachable = (d > abs(l1 - l2) + 1e-4) & (d < l1 + l2 - 1e-4)
            miss = np.linalg.norm(heads[chain.end] - heads[chain.target], axis=1)
            assert miss[reachable].max(initial=0) < REACH_TOL, (seq.name, chain.target, miss.max())
            hinge = np.transpose(rots[chain.upper], (0, 2, 1)) @ rots[chain.hinge]
            assert np.abs(hinge[:, 2, 2] - 1).max() < 1e-5  # the knee/elbow turns about its Z only
            reached += int(reachable.sum())
    assert reached > 100
