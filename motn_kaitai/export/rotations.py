"""Quaternion arithmetic on arrays of frames, for the glTF export and the IK solver.

Quaternions are ``(..., 4)`` float arrays in glTF's order ``(x, y, z, w)``. MOTN's Euler
triples become quaternions in :func:`motn_kaitai.rotation.euler_quaternions` (the one home
of the rule, q = qz ⊗ qy ⊗ qx); this module composes and applies them.

>>> import numpy as np
>>> q = axis_angle(np.array([0.0, 0.0, 1.0]), np.array([np.pi / 2]))
>>> np.round(rotate(q, np.array([1.0, 0.0, 0.0])), 6) + 0.0
array([[0., 1., 0.]])
"""
from __future__ import annotations

import numpy as np

from ..rotation import quaternion_product

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])


def axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotations by ``angle`` (radians, shape (n,)) about the unit ``axis`` (3,) or (n, 3)."""
    half = np.asarray(angle, dtype=np.float64)[..., None] / 2.0
    axis = np.broadcast_to(np.asarray(axis, dtype=np.float64), half.shape[:-1] + (3,))
    return np.concatenate([axis * np.sin(half), np.cos(half)], axis=-1)


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Hamilton product a ⊗ b (b applied first), broadcast over leading axes."""
    return quaternion_product(np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64))


def conjugate(q: np.ndarray) -> np.ndarray:
    """The inverse of unit quaternions."""
    return np.asarray(q, dtype=np.float64) * np.array([-1.0, -1.0, -1.0, 1.0])


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Vectors ``v`` (..., 3) rotated by unit quaternions ``q`` (..., 4)."""
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    # t = 2 u x v, then v + w t + u x t (u the vector part)
    tx, ty, tz = 2.0 * (y * vz - z * vy), 2.0 * (z * vx - x * vz), 2.0 * (x * vy - y * vx)
    out = np.empty(np.broadcast_shapes(q.shape[:-1] + (3,), v.shape))
    out[..., 0] = vx + w * tx + (y * tz - z * ty)
    out[..., 1] = vy + w * ty + (z * tx - x * tz)
    out[..., 2] = vz + w * tz + (x * ty - y * tx)
    return out


def between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The shortest rotations taking directions ``a`` onto ``b`` (both (n, 3), any length);
    identity where either is zero. Opposite directions turn about an axis normal to ``a``."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    na = np.linalg.norm(a, axis=-1, keepdims=True)
    nb = np.linalg.norm(b, axis=-1, keepdims=True)
    ok = (na[..., 0] > 1e-12) & (nb[..., 0] > 1e-12)
    a = np.where(ok[..., None], a / np.where(na > 0, na, 1.0), [1.0, 0.0, 0.0])
    b = np.where(ok[..., None], b / np.where(nb > 0, nb, 1.0), [1.0, 0.0, 0.0])
    dot = np.sum(a * b, axis=-1)
    axis = np.cross(a, b)
    # opposite: any axis normal to a (cross with x, or with y when a is along x)
    opposite = dot < -1.0 + 1e-12
    helper = np.where(np.abs(a[..., :1]) < 0.9, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    normal = np.cross(a, helper)
    axis = np.where(opposite[..., None], normal / np.linalg.norm(normal, axis=-1, keepdims=True), axis)
    w = np.where(opposite, 0.0, 1.0 + dot)
    q = np.concatenate([axis, w[..., None]], axis=-1)
    return normalize(q)


def normalize(q: np.ndarray) -> np.ndarray:
    """Unit quaternions (glTF requires unit rotations)."""
    q = np.asarray(q, dtype=np.float64)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def continuous(q: np.ndarray) -> np.ndarray:
    """(..., n, 4) quaternions with signs flipped so each is in the hemisphere of the one
    before it along n: the same rotations, and interpolation between frames takes the short way."""
    q = np.array(q, dtype=np.float64)
    if q.shape[-2] > 1:
        flips = np.sum(q[..., 1:, :] * q[..., :-1, :], axis=-1) < 0.0
        odd = np.cumsum(flips, axis=-1) % 2 == 1
        q[..., 1:, :] *= np.where(odd, -1.0, 1.0)[..., None]
    return q


def angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The angle (radians) of the rotation taking unit quaternions ``a`` to ``b``."""
    dot = np.abs(np.sum(normalize(a) * normalize(b), axis=-1))
    return 2.0 * np.arccos(np.clip(dot, 0.0, 1.0))
