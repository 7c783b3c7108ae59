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
    from _common import format_table, time_repeats
except ImportError:  # imported as benchmarks.bench_polar
    from benchmarks._common import format_table, time_repeats

N_DEFAULT = 1_000_000
SCIPY_SAMPLE = 2000
SEED = 20261214
SVD_TARGET = 10.0  # polar2d at least this many times faster than batched SVD
FLOOR_TARGET = 3.0  # polar2d within this factor of the copy floor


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


def run(n: int = N_DEFAULT, repeats: int = 7, scipy_sample: int = SCIPY_SAMPLE) -> list[dict]:
    """Time every way on the same ``n`` matrices; return one row per way plus summaries."""
    M = random_matrices(n)
    rows: list[dict] = []
    times: dict[str, float] = {}

    def add(case: str, samples: list[float], note: str = "", scale: float = 1.0) -> None:
        med = statistics.median(samples) * scale
        times[case] = med
        rows.append(
            {
                "case": case,
                "median_ms": 1e3 * med,
                "min_ms": 1e3 * min(samples) * scale,
                "ns/matrix": 1e9 * med / n,
                "repeats": len(samples),
                "note": note,
            }
        )

    # memory-bound floor: read M, write as many bytes as R and S together
    R_out, S_out = np.empty_like(M), np.empty_like(M)

    def copy_prealloc():
        np.copyto(R_out, M)
        np.copyto(S_out, M)

    add("copy floor (preallocated)", time_repeats(copy_prealloc, repeats), "np.copyto x2")
    add("copy floor (new arrays)", time_repeats(lambda: (M.copy(), M.copy()), repeats), "")

    try:
        import polar2d as p2
    except Exception as exc:  # the math is not there yet: say so, time the rest
        p2 = None
        rows.append({"case": "polar2d", "note": f"not available: {exc!r}"})
    if p2 is not None:
        for method in ("atan2", "normalize"):
            case = f"polar2d polar(method={method!r})"
            try:
                R, S = p2.polar(M, method=method)
                _check(M, R, S, case)
                del R, S
                add(case, time_repeats(lambda m=method: p2.polar(M, method=m), repeats))
            except Exception as exc:
                rows.append({"case": case, "note": f"failed: {exc!r}"[:120]})
        case = "polar2d polar(allow_reflection=True)"
        try:
            R, S = p2.polar(M, allow_reflection=True)
            _check(M, R, S, case)
            del R, S
            add(
                case,
                time_repeats(lambda: p2.polar(M, allow_reflection=True), repeats),
                "classical form, as SVD/scipy",
            )
        except Exception as exc:
            rows.append({"case": case, "note": f"failed: {exc!r}"[:120]})

    R, S = svd_polar(M)
    _check(M, R, S, "svd")
    del R, S
    add("numpy batched SVD polar", time_repeats(lambda: svd_polar(M), max(3, repeats // 2)))

    try:
        sample = M[:scipy_sample]
        add(
            f"scipy.linalg.polar loop ({scipy_sample} scaled)",
            time_repeats(lambda: scipy_loop(sample), 3),
            f"x{n / scipy_sample:g}",
            scale=n / scipy_sample,
        )
    except ImportError as exc:
        rows.append({"case": "scipy.linalg.polar", "note": f"not available: {exc!r}"})

    ours = times.get("polar2d polar(method='atan2')")
    floor = times["copy floor (preallocated)"]
    svd = times["numpy batched SVD polar"]
    for row in rows:
        if "median_ms" in row:
            row["x polar2d"] = 1e-3 * row["median_ms"] / ours if ours else float("nan")
    if ours:
        rows.append(
            {
                "case": f"SVD / polar2d (target >= {SVD_TARGET:g})",
                "ratio": svd / ours,
                "note": "met" if svd / ours >= SVD_TARGET else "MISSED",
            }
        )
        rows.append(
            {
                "case": f"polar2d / copy floor (target <= {FLOOR_TARGET:g})",
                "ratio": ours / floor,
                "note": "met" if ours / floor <= FLOOR_TARGET else "MISSED",
            }
        )
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=N_DEFAULT, help="number of matrices (10⁶)")
    ap.add_argument("--repeats", type=int, default=7, help="timed repeats per case (7)")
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
