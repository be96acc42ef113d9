"""Rotation matrices and quaternions from MOTN Euler angles.

A node's rotation is R = Rz(z) · Ry(y) · Rx(x): x applied first, each factor the
right-hand-rule rotation about a parent axis, and the node's local transform is
T · R (translate, then rotate). The public reimplementation of the game builds it
so (LemonHaze420/shenmue, ``src/common/matrix_stack.cpp``,
``Matrix4x4::SetViewMatrixFromEuler``), and the real file agrees: of 432 arm
fits (6 orders x 3 hinge axes x 24 chest frames) only Rz·Ry·Rx with the hinge
about Z reproduces the sampled pointing poses' hand IK targets with physical bone
lengths (``tools/evidence`` section 13, docs/SEMANTICS.md "Euler order").

As a quaternion, q = qz ⊗ qy ⊗ qx. Arrays broadcast: angles of shape (..., 3)
give matrices (..., 3, 3) and quaternions (..., 4).
"""
from __future__ import annotations

import numpy as np

from .layout import EULER_ORDER

#: Column of each axis in an (..., 3) array of angles.
_AXIS_INDEX = {"x": 0, "y": 1, "z": 2}


def _check_order(order: str) -> None:
    if sorted(order) != ["x", "y", "z"]:
        raise ValueError(f"order must name x, y and z once each (like {EULER_ORDER!r}), not {order!r}")


def axis_matrices(axis: str, angles) -> np.ndarray:
    """Right-hand-rule rotations by ``angles`` (radians, any shape) about ``axis``: (..., 3, 3)."""
    a = np.asarray(angles, dtype=np.float64)
    c, s = np.cos(a), np.sin(a)
    i = _AXIS_INDEX[axis]
    j, k = (i + 1) % 3, (i + 2) % 3
    m = np.zeros(a.shape + (3, 3))
    m[..., i, i] = 1.0
    m[..., j, j] = c
    m[..., k, k] = c
    m[..., j, k] = -s
    m[..., k, j] = s
    return m


def euler_matrices(angles, order: str = EULER_ORDER) -> np.ndarray:
    """Rotation matrices of (x, y, z) angles (radians, shape (..., 3)) composed in ``order``:
    the default "zyx" is Rz · Ry · Rx (x applied first, the MOTN order)."""
    _check_order(order)
    a = np.asarray(angles, dtype=np.float64)
    out = np.broadcast_to(np.eye(3), a.shape[:-1] + (3, 3)).copy()
    for axis in order:
        out = out @ axis_matrices(axis, a[..., _AXIS_INDEX[axis]])
    return out


def quaternion_product(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p ⊗ q of (x, y, z, w) quaternions."""
    px, py, pz, pw = np.moveaxis(p, -1, 0)
    qx, qy, qz, qw = np.moveaxis(q, -1, 0)
    return np.stack([pw * qx + px * qw + py * qz - pz * qy,
                     pw * qy - px * qz + py * qw + pz * qx,
                     pw * qz + px * qy - py * qx + pz * qw,
                     pw * qw - px * qx - py * qy - pz * qz], axis=-1)


def euler_quaternions(angles, order: str = EULER_ORDER) -> np.ndarray:
    """Unit quaternions (x, y, z, w), glTF's component order, of (x, y, z) angles (radians,
    shape (..., 3)): q = qz ⊗ qy ⊗ qx for the default order, the same rotation as
    :func:`euler_matrices`."""
    _check_order(order)
    a = np.asarray(angles, dtype=np.float64)
    out = np.zeros(a.shape[:-1] + (4,))
    out[..., 3] = 1.0
    for axis in order:
        half = a[..., _AXIS_INDEX[axis]] / 2
        q = np.zeros(half.shape + (4,))
        q[..., _AXIS_INDEX[axis]] = np.sin(half)
        q[..., 3] = np.cos(half)
        out = quaternion_product(out, q)
    return out
