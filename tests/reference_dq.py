"""An independent reference for skinning: dual-quaternion skinning in 3D, from the paper.

Written from Kavan, Collins, Zara and O'Sullivan, "Skinning with dual quaternions"
(I3D 2007), not from polar2d: each bone's rigid transform, embedded in 3D with its
rotation about z, becomes the unit dual quaternion ``q0 + eps q_eps`` with
``q_eps = t q0 / 2`` (Hamilton products written out here; the rotation's quaternion
from scipy). A vertex blends ``b = sum_j w_j q_j``, each ``q_j`` negated first where
its real part points away from the first bone's (``q0_j . q0_1 < 0``), divides by
``|b0|``, and moves ``v`` by the paper's formula

``v' = v + 2 d0 x (d0 x v + a0 v) + 2 (a0 d_eps - a_eps d0 + d0 x d_eps)``

with ``c0 = (a0, d0)`` and ``c_eps = (a_eps, d_eps)`` the normalised parts.
"""

import numpy as np
from scipy.spatial.transform import Rotation


def qmul(p, q):
    """Hamilton product of quaternions (w, x, y, z)."""
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return np.array(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ]
    )


def dual_quaternion(A):
    """``(q0, q_eps)`` of a 3x3 homogeneous rigid transform of the plane, in 3D."""
    A = np.asarray(A, dtype=float)
    R3 = np.eye(3)
    R3[:2, :2] = A[:2, :2]
    x, y, z, w = Rotation.from_matrix(R3).as_quat()  # scipy writes the scalar last
    q0 = np.array([w, x, y, z])
    t = np.array([0.0, A[0, 2], A[1, 2], 0.0])
    return q0, 0.5 * qmul(t, q0)


def dqs(points, weights, transforms):
    """Dual-quaternion skinning of 2D points (n, 2) by weights (n, k), bones (k, 3, 3)."""
    dq = [dual_quaternion(A) for A in transforms]
    pivot = dq[0][0]
    out = []
    for v2, w in zip(
        np.asarray(points, dtype=float), np.asarray(weights, dtype=float), strict=True
    ):
        b0, be = np.zeros(4), np.zeros(4)
        for wj, (q0, qe) in zip(w, dq, strict=True):
            sign = -1.0 if np.dot(q0, pivot) < 0 else 1.0
            b0 += wj * sign * q0
            be += wj * sign * qe
        n = np.linalg.norm(b0)
        c0, ce = b0 / n, be / n
        a0, d0, ae, de = c0[0], c0[1:], ce[0], ce[1:]
        v = np.array([v2[0], v2[1], 0.0])
        v = (
            v
            + 2 * np.cross(d0, np.cross(d0, v) + a0 * v)
            + 2 * (a0 * de - ae * d0 + np.cross(d0, de))
        )
        out.append(v)
    out = np.array(out)
    assert np.allclose(out[:, 2], 0.0, atol=1e-9), "a rotation about z keeps z = 0"
    return out[:, :2]
