"""Batch polar decomposition of 10⁶ random 2x2 matrices: polar2d against the usual ways.

Prints, from one run (medians over several repeats):

* ``p2.polar(M)`` (closed form via atan2, the default) and ``method="normalize"``;
* numpy's batched SVD polar: ``U, s, Vt = svd(M)``, ``R = U Vt``, ``S = Vt^T diag(s) Vt``;
* ``scipy.linalg.polar`` called in a Python loop on a sample, scaled to 10⁶;
* a memory-bound floor: copying the bytes of ``M`` into arrays the size of ``R`` and
  ``S`` (preallocated: the strict floor; and into new arrays, which also pays for the
  first touch of fresh pages, as any function returning new arrays does).

Targets (issue 2): polar2d at least 10x faster than batched SVD, within 3x of the
(preallocated) copy floor.

Run: ``MPLBACKEND=Agg .venv/bin/python benchmarks/bench_polar.py [--n N] [--repeats K]``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np

try:
    from _common import format_table, missing_rows
except ImportError:  # imported as benchmarks.bench_polar
    from benchmarks._common import format_table, missing_rows

N_DEFAULT = 1_000_000
SCIPY_SAMPLE = 2000
SEED = 20261214
SVD_TARGET = 10.0  # polar2d at least this many times faster than batched SVD
FLOOR_TARGET = 3.0  # polar2d within this factor of the copy floor
OURS = "polar2d polar() (atan2)"
FLOOR = "copy floor (preallocated)"
FLOOR_NEW = "copy floor (new arrays)"
SVD = "numpy batched SVD polar"
NORMALIZE = "polar2d polar(method='normalize')"


def random_matrices(n: int, seed: int = SEED) -> np.ndarray:
    """``n`` random 2x2 matrices, entries standard normal (about half have det < 0)."""
    return np.random.default_rng(seed).standard_normal((n, 2, 2))


def svd_polar(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Polar factors from numpy's batched SVD (R orthogonal, S positive semidefinite)."""
    U, s, Vt = np.linalg.svd(M)
    R = U @ Vt
    S = (Vt.swapaxes(-1, -2) * s[..., None, :]) @ Vt
    return R, S


def scipy_loop(M: np.ndarray) -> list:
    """``scipy.linalg.polar`` on each matrix in a Python loop (what many people write)."""
    from scipy.linalg import polar

    return [polar(m) for m in M]


def _check(M: np.ndarray, R: np.ndarray, S: np.ndarray, what: str) -> None:
    """Guard against timing a wrong answer: M = R S, R rotation-like, S symmetric."""
    k = slice(0, 10_000)
    np.testing.assert_allclose(R[k] @ S[k], M[k], atol=1e-9, err_msg=what)
    np.testing.assert_allclose(S[k], S[k].swapaxes(-1, -2), atol=1e-9, err_msg=what)


def _cases(M: np.ndarray, scipy_sample: int) -> tuple[list, list[dict]]:
    """The timed cases ``(name, fn, scale, note)``; rows for the ones that cannot run."""
    R_out, S_out = np.empty_like(M), np.empty_like(M)

    def copy_prealloc():
        np.copyto(R_out, M)
        np.copyto(S_out, M)

    cases = [
        (FLOOR, copy_prealloc, 1.0, "np.copyto into 2 preallocated arrays"),
        (FLOOR_NEW, lambda: (M.copy(), M.copy()), 1.0, "M.copy() twice"),
    ]
    skipped: list[dict] = []
    try:
        import polar2d as p2
    except Exception as exc:  # the math is not there yet: say so, time the rest
        p2 = None
        skipped.append({"case": "polar2d", "note": f"not available: {exc!r}"})
    if p2 is not None:
        variants = [
            (OURS, {"method": "atan2"}, "the default"),
            (NORMALIZE, {"method": "normalize"}, "no trigonometry"),
            ("polar2d polar(allow_reflection=True)", {"allow_reflection": True}, "as SVD"),
        ]
        for case, kw, note in variants:
            try:
                R, S = p2.polar(M, **kw)
                _check(M, R, S, case)
                del R, S
            except Exception as exc:
                skipped.append({"case": case, "note": f"failed: {exc!r}"[:120]})
                continue
            cases.append((case, lambda kw=kw: p2.polar(M, **kw), 1.0, note))
    R, S = svd_polar(M)
    _check(M, R, S, SVD)
    del R, S
    cases.append((SVD, lambda: svd_polar(M), 1.0, "R = U Vt, S = V diag(s) Vt"))
    try:
        import scipy.linalg  # noqa: F401

        sample = M[:scipy_sample]
        scale = len(M) / scipy_sample
        cases.append(
            (
                f"scipy.linalg.polar loop ({scipy_sample} scaled)",
                lambda: scipy_loop(sample),
                scale,
                f"{scipy_sample} matrices x{scale:g}",
            )
        )
    except ImportError as exc:
        skipped.append({"case": "scipy.linalg.polar", "note": f"not available: {exc!r}"})
    return cases, skipped


def run(n: int = N_DEFAULT, repeats: int = 5, scipy_sample: int = SCIPY_SAMPLE) -> list[dict]:
    """Time every way on the same ``n`` matrices; one row per way, then the two ratios.

    The cases are timed round-robin (one call of each per round, ``repeats`` rounds after
    a warm-up round), so that load from other processes falls on all of them alike; the
    ratios are medians of the per-round ratios.
    """
    M = random_matrices(n)
    cases, skipped = _cases(M, scipy_sample)
    samples: dict[str, list[float]] = {name: [] for name, *_ in cases}
    for rnd in range(repeats + 1):
        for name, fn, scale, _note in cases:
            t0 = time.perf_counter()
            fn()
            if rnd:  # round 0 warms up caches, allocator and imports
                samples[name].append((time.perf_counter() - t0) * scale)
    ours = samples.get(OURS)
    rows = []
    for name, _fn, _scale, note in cases:
        ts = samples[name]
        med = statistics.median(ts)
        rows.append(
            {
                "case": name,
                "median_ms": 1e3 * med,
                "min_ms": 1e3 * min(ts),
                "ns/matrix": 1e9 * med / n,
                "x polar2d": statistics.median(a / b for a, b in zip(ts, ours, strict=True))
                if ours
                else float("nan"),
                "note": note,
            }
        )
    rows.extend(skipped)
    if ours:
        svd_ratio = statistics.median(a / b for a, b in zip(samples[SVD], ours, strict=True))
        rows.append(
            {
                "case": f"SVD / polar2d (target >= {SVD_TARGET:g})",
                "ratio": svd_ratio,
                "note": "met" if svd_ratio >= SVD_TARGET else "MISSED",
            }
        )
        # against both floors: the strict one, and the one that, like polar(), returns
        # new arrays and so also pays for the first touch of their pages
        for label, key in (("polar2d", OURS), ("polar2d normalize", NORMALIZE)):
            for floor in (FLOOR, FLOOR_NEW):
                if key not in samples or floor not in samples:
                    continue
                ratio = statistics.median(
                    a / b for a, b in zip(samples[key], samples[floor], strict=True)
                )
                rows.append(
                    {
                        "case": f"{label} / {floor} (target <= {FLOOR_TARGET:g})",
                        "ratio": ratio,
                        "note": "met" if ratio <= FLOOR_TARGET else "MISSED",
                    }
                )
    return rows


def problems(rows: list[dict]) -> list[str]:
    """What in ``rows`` is not a measurement: every way timed, and the SVD ratio."""
    out = missing_rows(rows, "case", [FLOOR, FLOOR_NEW, OURS, NORMALIZE, SVD], "median_ms")
    ratio = f"SVD / polar2d (target >= {SVD_TARGET:g})"
    return out + missing_rows(rows, "case", [ratio], "ratio")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=N_DEFAULT, help="number of matrices (10⁶)")
    ap.add_argument("--repeats", type=int, default=5, help="timed rounds (5)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    rows = run(args.n, args.repeats)
    title = (
        f"Batch polar decomposition, {args.n:,} random 2x2 float64 matrices "
        f"(numpy {np.__version__}; 'x polar2d' = time / polar2d default)"
    )
    print(format_table(rows, title))
    print(f"({time.perf_counter() - t0:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
