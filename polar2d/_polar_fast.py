"""The blocked batch kernel behind :func:`polar2d.polar` on large batches.

It computes what the readable closed form in :mod:`polar2d.polar` computes -- knob
vector, angle, ``R``, ``S = R^T M`` -- but over the batch in blocks of ``_BLOCK``
matrices: a block's dozen temporaries stay in the CPU cache, so the elementwise steps
run at cache speed, and the batch is read and the factors written once each, by
matrix products with the constant matrices below (exact: their entries are 0, +-1
and 1/2). ``tests/test_polar_fast.py`` checks it against the readable form.
"""

import numpy as np

from .knob import knob_theta
from .linalg2 import SQUARE_SAFE_MAX, SQUARE_SAFE_MIN, pow2_exponent, scale_back

__all__ = ["rotation_form"]

_BLOCK = 4096
# [x, y, u, v] = _TO_KNOB @ [m11, m12, m21, m22]: the knob vector [m11 + m22, m21 - m12]
# and its partner [m11 - m22, m12 + m21]
_TO_KNOB = np.array(
    [[1.0, 0.0, 0.0, 1.0], [0.0, -1.0, 1.0, 0.0], [1.0, 0.0, 0.0, -1.0], [0.0, 1.0, 1.0, 0.0]]
)
# R = [[c, -s], [s, c]], flattened, is [c, s] @ _FROM_CS
_FROM_CS = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, -1.0, 1.0, 0.0]])
# S = [[(h + p) / 2, q / 2], [q / 2, (h - p) / 2]], flattened, is [h, p, q] @ _FROM_HPQ
_FROM_HPQ = np.array([[0.5, 0.0, 0.0, 0.5], [0.5, 0.0, 0.0, -0.5], [0.0, 0.5, 0.5, 0.0]])


def rotation_form(M, method):
    """``(R, S)`` for validated ``(..., 2, 2)`` float64 `M`: R a rotation, S symmetric.

    Matrices whose largest entry is outside [SQUARE_SAFE_MIN, SQUARE_SAFE_MAX] are
    factored after an exact power-of-two scaling (R does not change; S scales back).
    An S beyond the float64 range raises ``ValueError``.
    """
    batch = M.shape[:-2]
    flat = np.ascontiguousarray(M).reshape(-1, 4)
    R = np.empty_like(flat)
    S = np.empty_like(flat)
    _blocks(flat, method, R, S)
    return R.reshape(batch + (2, 2)), S.reshape(batch + (2, 2))


def _blocks(flat, method, R, S):
    """Run the closed form over ``flat`` (k, 4) block by block, into R and S (k, 4)."""
    n = len(flat)
    buf = np.empty((10, min(n, _BLOCK)))
    for i in range(0, n, _BLOCK):
        j = min(i + _BLOCK, n)
        _closed_form_block(flat[i:j], method, R[i:j], S[i:j], buf)


def _closed_form_block(Mf, method, Rf, Sf, buf):
    """Rotation form of one block of flattened matrices ``Mf`` (k, 4); writes R and S.

    With ``c = cos(theta)``, ``s = sin(theta)`` of the knob angle, ``S = R^T M`` is
    ``[[(h + p) / 2, q / 2], [q / 2, (h - p) / 2]]`` where ``h = c x + s y`` is its trace,
    ``p = c u + s v`` and ``q = c v - s u``. ``buf`` is scratch space (10, >= k).
    """
    b = buf[:, : len(Mf)]
    xyuv, cs, hpq, t = b[0:4], b[4:6], b[6:9], b[9]
    x, y, u, v = xyuv
    c, s = cs
    h, p, q = hpq
    with np.errstate(over="ignore", invalid="ignore"):  # out of range: rescaled below
        np.matmul(_TO_KNOB, Mf.T, out=xyuv)
        # t = max(|x|, |y|, |u|, |v|) is within a factor 2 of the largest entry of M
        # (h is free scratch space until the closed form below)
        np.abs(x, out=t)
        for w in (y, u, v):
            np.abs(w, out=h)
            np.maximum(t, h, out=t)
    if t.min() >= SQUARE_SAFE_MIN and t.max() <= SQUARE_SAFE_MAX:
        odd = None
    else:
        odd = ~((t >= SQUARE_SAFE_MIN) & (t <= SQUARE_SAFE_MAX)) & (t != 0)
    if odd is not None and odd.any():
        _rescaled(Mf, odd, method, Rf, Sf)
        keep = ~odd
        if keep.any():
            Rk, Sk = np.empty((keep.sum(), 4)), np.empty((keep.sum(), 4))
            _closed_form_block(Mf[keep], method, Rk, Sk, buf)
            Rf[keep], Sf[keep] = Rk, Sk
        return
    if method == "atan2":
        # + 0.0 turns -0.0 into +0.0; theta* as polar2d.knob computes it
        x += 0.0
        knob_theta(x, y, out=t)
        np.cos(t, out=c)
        np.sin(t, out=s)
        np.multiply(c, x, out=h)
        np.multiply(s, y, out=t)
        h += t
    else:
        # normalise: (c, s) = (x, y) / h with h = |(x, y)|
        with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
            np.multiply(x, x, out=h)
            np.multiply(y, y, out=t)
            h += t
            np.sqrt(h, out=h)
            np.divide(1.0, h, out=t)
            np.multiply(x, t, out=c)
            np.multiply(y, t, out=s)
        if not (h.min() > SQUARE_SAFE_MIN and h.max() < SQUARE_SAFE_MAX):
            _mend_normalize(x, y, h, c, s)
    # S = R^T M
    with np.errstate(under="ignore"):
        np.multiply(c, u, out=p)
        np.multiply(s, v, out=t)
        p += t
        np.multiply(c, v, out=q)
        np.multiply(s, u, out=t)
        q -= t
    np.matmul(cs.T, _FROM_CS, out=Rf)
    np.matmul(hpq.T, _FROM_HPQ, out=Sf)


def _rescaled(Mf, rows, method, Rf, Sf):
    """Factor the matrices ``Mf[rows]`` as ``2^-e M`` (largest entry in [0.5, 1)), which
    has the same R, and scale their S back by ``2^e``."""
    Mr = Mf[rows]
    e = pow2_exponent(Mr, axes=-1)
    Rr, Sr = np.empty_like(Mr), np.empty_like(Mr)
    _blocks(np.ldexp(Mr, -e[:, None]), method, Rr, Sr)
    Rf[rows] = Rr
    Sf[rows] = scale_back(Sr, e[:, None], "the stretch S of M")


def _mend_normalize(x, y, h, c, s):
    """Where ``x^2 + y^2`` under- or overflowed, or the knob is degenerate (h = 0):
    normalise again after an exact power-of-two scaling; h = 0 gives R = I."""
    bad = ~((h > SQUARE_SAFE_MIN) & (h < SQUARE_SAFE_MAX))
    xb, yb = x[bad], y[bad]
    e = pow2_exponent(np.stack([xb, yb]), axes=0)
    xs, ys = np.ldexp(xb, -e), np.ldexp(yb, -e)
    hs = np.hypot(xs, ys)
    ok = hs > 0
    hs[~ok] = 1.0
    cb = np.where(ok, xs / hs, 1.0)
    sb = np.where(ok, ys / hs, 0.0)
    c[bad], s[bad] = cb, sb
    with np.errstate(under="ignore"):
        h[bad] = cb * xb + sb * yb
