"""An independent reference for the polar factors, built on the SVD.

Written differently from polar2d on purpose: no knob angle, no atan2. From
``M = U diag(sigma) V^T`` the classical factors are ``U V^T`` and ``V diag(sigma) V^T``;
the rotation form flips the direction of the smallest singular value when
``det(U V^T) = -1``.
"""

import numpy as np


def svd_polar(M, rotation_form=True):
    M = np.asarray(M, dtype=float)
    U, sigma, Vt = np.linalg.svd(M)
    n = M.shape[-1]
    d = np.ones(M.shape[:-2] + (n,))
    if rotation_form:
        d[..., -1] = np.sign(np.linalg.det(U @ Vt))
    R = (U * d[..., None, :]) @ Vt
    V = np.swapaxes(Vt, -1, -2)
    S = (V * (d * sigma)[..., None, :]) @ Vt
    return R, S
