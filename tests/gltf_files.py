"""Helpers of the glTF export tests: reading an exported file back (our own small reader,
not the exporter's code), the fixed set of real-file sequences, and the rotation matrices
of MOTN's Euler rule written independently of the exporter (R = Rz·Ry·Rx)."""
from __future__ import annotations

import base64
import json
import os
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
RIG_FILE = ROOT / "motn_kaitai" / "data" / "human-rig.json"

#: Real-file sequences of every kind: keyframed human rigs 0 and 0xd, sampled rigs 0 and 0xd
#: (with hinge bones), a prop record, a keyframed record of another rig (a cat).
REAL_FLAT = ["A_WALK_L_02", "YKI_AKI_DAMEGE_HAN_TOP_K", "AKI_AKI_YS00_R_ST", "EXB_YKI_AKI_STANDBY1",
             "TMN_NOBORI_HARD", "CAT_CAT_BASE"]
#: The human ones, exported with the synthetic rig.
REAL_RIG = REAL_FLAT[:4]
#: glTF -> Blender axes (Blender's importer: (x, y, z) -> (x, -z, y)).
TO_BLENDER = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def read_gltf(path: Path) -> tuple[dict, bytes]:
    """(JSON, buffer) of a .glb or a .gltf whose buffer is a data URI."""
    data = path.read_bytes()
    if data[:4] == b"glTF":
        magic, version, total = struct.unpack_from("<4sII", data)
        assert version == 2 and total == len(data)
        length, kind = struct.unpack_from("<I4s", data, 12)
        assert kind == b"JSON"
        doc = json.loads(data[20:20 + length])
        at = 20 + length
        buffer = b""
        if at < len(data):
            blen, bkind = struct.unpack_from("<I4s", data, at)
            assert bkind == b"BIN\0"
            buffer = data[at + 8:at + 8 + blen]
        return doc, buffer
    doc = json.loads(data)
    uri = doc["buffers"][0]["uri"] if doc.get("buffers") else ""
    prefix = "data:application/octet-stream;base64,"
    assert not uri or uri.startswith(prefix)
    return doc, base64.b64decode(uri[len(prefix):]) if uri else b""


def accessor(doc: dict, buffer: bytes, index: int) -> np.ndarray:
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    assert acc["componentType"] == 5126
    columns = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[acc["type"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    values = np.frombuffer(buffer, "<f4", acc["count"] * columns, start).astype(np.float64)
    return values.reshape(acc["count"], columns) if columns > 1 else values


def euler_matrices(euler: np.ndarray) -> np.ndarray:
    """(n, 3, 3) matrices Rz(z)·Ry(y)·Rx(x)."""
    n = len(euler)
    out = np.empty((n, 3, 3))
    for i, (x, y, z) in enumerate(euler):
        cx, sx, cy, sy, cz, sz = np.cos(x), np.sin(x), np.cos(y), np.sin(y), np.cos(z), np.sin(z)
        rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
        ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
        rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
        out[i] = rz @ ry @ rx
    return out


def quaternion_matrices(q: np.ndarray, order: str = "xyzw") -> np.ndarray:
    """(n, 3, 3) matrices of quaternions given as x, y, z, w (glTF) or w, x, y, z (Blender)."""
    q = np.asarray(q, dtype=np.float64)
    if order == "wxyz":
        q = q[:, [1, 2, 3, 0]]
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    x, y, z, w = q.T
    return np.stack([np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
                     np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
                     np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], 1)


def rotation_angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The angle (radians) between rotation matrices, frame by frame."""
    rel = np.einsum("nji,njk->nik", a, b)
    cos = (np.trace(rel, axis1=1, axis2=2) - 1.0) / 2.0
    # sin from the skew part: accurate for small angles, where arccos of float32 data is not
    sin = np.linalg.norm(np.stack([rel[:, 2, 1] - rel[:, 1, 2], rel[:, 0, 2] - rel[:, 2, 0],
                                   rel[:, 1, 0] - rel[:, 0, 1]], axis=1), axis=1) / 2.0
    return np.arctan2(sin, cos)


def expected_flat(seq) -> dict[int, dict[str, np.ndarray]]:
    """Per node (bone id, or prop node), what Sequence.sample() says under the documented
    mapping: "translation" (F, 3), "rotation" (F, 3, 3) matrices, "scale" (F, 3)."""
    values = seq.sample()
    frames = seq.frame_count
    parts: dict[int, dict[str, np.ndarray]] = {}
    for track, row in zip(seq.tracks, values):
        index = track.node_index if seq.kind == "prop" else track.bone_id
        axis = "z" if getattr(track, "hinge", False) else track.axis
        node = parts.setdefault(index, {})
        fill = 1.0 if track.channel == "scale" else 0.0
        vec = node.setdefault(track.channel, np.full((frames, 3), fill))
        vec[:, "xyz".index(axis)] = row
    out: dict[int, dict[str, np.ndarray]] = {}
    for index, node in parts.items():
        out[index] = {}
        if "pos" in node:
            out[index]["translation"] = node["pos"]
        if "rot" in node:
            out[index]["rotation"] = euler_matrices(node["rot"])
        if "scale" in node:
            out[index]["scale"] = node["scale"]
    return out


def need(what: str, reason: str) -> None:
    """Skip (fail under CI=true) because ``what`` is not installed."""
    message = f"{what} is not available: {reason}"
    if os.environ.get("CI"):
        pytest.fail(message + "; CI must not skip the glTF checks")
    pytest.skip(message)


def validator_command() -> list[str]:
    """The gltf-validator command (node tools/gltf-validate.js), or skip."""
    node = shutil.which("node")
    if node is None:
        need("node", "no node on PATH")
    if not (ROOT / "tools" / "node_modules" / "gltf-validator").is_dir():
        need("gltf-validator", "run npm ci --prefix tools")
    return [str(node), str(ROOT / "tools" / "gltf-validate.js")]


def validate(paths: list[Path]) -> list[dict]:
    """gltf-validator's summary of each file (errors, warnings, messages)."""
    done = subprocess.run(validator_command() + [str(p) for p in paths], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode in (0, 1), done.stderr
    return [json.loads(line) for line in done.stdout.splitlines()]
