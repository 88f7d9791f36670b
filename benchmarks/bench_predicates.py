"""Benchmark of the predicates against naive float determinants measured side by side in one run.

Run: ``python benchmarks/bench_predicates.py`` (``--quick`` for a smaller run). Every figure is
the median of several repeats (the machine may be shared and noisy); ratios compare timings taken
in the same run. Nothing here is asserted: this is a report, not a test.

Inputs: "random" points have full 53-bit significands (built from random integers and exponents,
not numpy's uniform(), whose values are multiples of 2**-52 and whose differences are exact);
"Kettner" is the 256 x 256 grid of configuration (a) of Kettner et al., (0.5, 0.5) + ulp steps
against (12, 12), (24, 24), where the filter can decide almost nothing.
"""
import argparse
import math
import statistics
import sys
import time
from fractions import Fraction

import numpy as np

from predicates import incircle, incircle_batch, orient2d, orient2d_batch
from predicates import _exact, _expansion, batch, core


def median_time(function, repeats):
    """Median wall time of `function()` over `repeats` runs, in seconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def full_significand(rng, shape, low=-63, high=-53):
    """Random doubles +-m * 2**e, m a 53-bit significand, e in [low, high): magnitudes in [2**-11, 1)."""
    m = rng.integers(2 ** 52, 2 ** 53, size=shape).astype(np.float64)
    return np.ldexp(m * rng.choice([-1.0, 1.0], size=shape), rng.integers(low, high, size=shape))


def kettner_grid():
    xs = [0.5]
    for _ in range(255):
        xs.append(math.nextafter(xs[-1], math.inf))
    p = np.array([(x, y) for x in xs for y in xs])
    n = len(p)
    return p, np.tile([12.0, 12.0], (n, 1)), np.tile([24.0, 24.0], (n, 1))


def naive_orient2d_numpy(a, b, c):
    return np.sign((a[:, 0] - c[:, 0]) * (b[:, 1] - c[:, 1]) - (a[:, 1] - c[:, 1]) * (b[:, 0] - c[:, 0]))


def naive_incircle_numpy(a, b, c, d):
    adx, ady = a[:, 0] - d[:, 0], a[:, 1] - d[:, 1]
    bdx, bdy = b[:, 0] - d[:, 0], b[:, 1] - d[:, 1]
    cdx, cdy = c[:, 0] - d[:, 0], c[:, 1] - d[:, 1]
    return np.sign((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy)
                   + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy)
                   + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady))


def naive_orient2d(a, b, c):
    d = (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0])
    return (d > 0) - (d < 0)


def naive_incircle(a, b, c, d):
    adx, ady = a[0] - d[0], a[1] - d[1]
    bdx, bdy = b[0] - d[0], b[1] - d[1]
    cdx, cdy = c[0] - d[0], c[1] - d[1]
    det = ((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy)
           + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy)
           + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady))
    return (det > 0) - (det < 0)


def undecided_share(filter_rows, arrays):
    """Fraction of rows the stage-A filter leaves to the exact path."""
    n = len(arrays[0])
    signs = np.empty(n, dtype=np.int8)
    columns = [p[:, k] for p in arrays for k in (0, 1)]
    with np.errstate(all="ignore"):
        filter_rows(*columns, signs)
    return float(np.mean(signs == 0))


def python_expansion_orient2d(ax, ay, bx, by, cx, cy):
    """Shewchuk's exact stage in pure Python floats (for the ARCHITECTURE comparison only)."""
    e = []
    for p, q, s in ((ax, by, 1), (ay, bx, -1), (bx, cy, 1), (by, cx, -1), (cx, ay, 1), (cy, ax, -1)):
        x, y = _expansion.two_product_presplit(p, _expansion.split(p), q, _expansion.split(q))
        for b in (s * y, s * x):
            h, q_ = [], b
            for component in e:
                q_, hi = _expansion.two_sum(q_, component)
                h.append(hi)
            h.append(q_)
            e = h
    for component in reversed(e):
        if component:
            return (component > 0) - (component < 0)
    return 0


def fraction_orient2d(ax, ay, bx, by, cx, cy):
    ax, ay, bx, by, cx, cy = map(Fraction, (ax, ay, bx, by, cx, cy))
    det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx)
    return (det > 0) - (det < 0)


def mpq_orient2d(ax, ay, bx, by, cx, cy):
    return _exact.orient2d_floats(ax, ay, bx, by, cx, cy)


def report(rows):
    width = max(len(r[0]) for r in rows)
    for name, value, note in rows:
        print(f"{name:<{width}}  {value:>12}  {note}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="10**5 points and fewer repeats")
    args = parser.parse_args(argv)
    n = 10 ** 5 if args.quick else 10 ** 6
    repeats = 5 if args.quick else 9
    scalar_n = 20000 if args.quick else 100000
    rng = np.random.default_rng(2026)
    rows = []

    # -- batch orient2d --------------------------------------------------------------------
    a, b, c = (full_significand(rng, (n, 2)) for _ in range(3))
    t_naive = median_time(lambda: naive_orient2d_numpy(a, b, c), repeats)
    t_batch = median_time(lambda: orient2d_batch(a, b, c), repeats)
    rows.append(("batch orient2d, random, ns/row", f"{t_batch / n * 1e9:.1f}",
                 f"naive numpy {t_naive / n * 1e9:.1f} ns/row; ratio {t_batch / t_naive:.2f} (target <= 1.5)"))
    share = undecided_share(batch._orient2d_filter, (a, b, c))
    rows.append(("  rows needing the exact path", f"{share:.2e}", f"of {n} random rows"))

    ka, kb, kc = kettner_grid()
    kn = len(ka)
    t_knaive = median_time(lambda: naive_orient2d_numpy(ka, kb, kc), repeats)
    t_kbatch = median_time(lambda: orient2d_batch(ka, kb, kc), repeats)
    kshare = undecided_share(batch._orient2d_filter, (ka, kb, kc))
    rows.append(("batch orient2d, Kettner grid, ns/row", f"{t_kbatch / kn * 1e9:.0f}",
                 f"naive numpy {t_knaive / kn * 1e9:.1f} ns/row; ratio {t_kbatch / t_knaive:.0f}"))
    rows.append(("  rows needing the exact path", f"{kshare:.3f}", f"of {kn} grid rows"))
    rows.append(("  cost per undecided row, us", f"{t_kbatch / (kshare * kn) * 1e6:.2f}",
                 f"whole batch call / undecided rows (target <= 1.5); "
                 f"{t_kbatch / (kshare * kn) / (t_knaive / kn):.0f}x a naive numpy row"))

    # -- the exact fallbacks compared, per undecided Kettner row -----------------------------
    columns = [p[:, k].copy() for p in (ka, kb, kc) for k in (0, 1)]
    t_vec = median_time(lambda: batch._orient2d_exact_rows(columns), repeats)
    sample = np.stack(columns, axis=1)[:: 16].tolist()  # 4096 rows for the row-by-row methods
    per_row = {
        "vectorized expansions (numpy)": t_vec / kn,
        "Python integers (as_integer_ratio)": median_time(
            lambda: [core._float_orient_exact(*r) for r in sample], repeats) / len(sample),
        "gmpy2 mpq": median_time(lambda: [mpq_orient2d(*r) for r in sample], repeats) / len(sample),
        "pure-Python expansions": median_time(
            lambda: [python_expansion_orient2d(*r) for r in sample], repeats) / len(sample),
        "fractions.Fraction": median_time(
            lambda: [fraction_orient2d(*r) for r in sample], max(3, repeats // 3)) / len(sample),
    }
    for name, seconds in per_row.items():
        rows.append((f"  exact orient2d: {name}, us/row", f"{seconds * 1e6:.2f}", ""))

    # -- scalar orient2d -------------------------------------------------------------------
    triples = list(zip(map(tuple, a[:scalar_n].tolist()), map(tuple, b[:scalar_n].tolist()),
                       map(tuple, c[:scalar_n].tolist())))
    t_snaive = median_time(lambda: [naive_orient2d(p, q, r) for p, q, r in triples], repeats)
    t_scalar = median_time(lambda: [orient2d(p, q, r) for p, q, r in triples], repeats)
    rows.append(("scalar orient2d, random, ns/call", f"{t_scalar / scalar_n * 1e9:.0f}",
                 f"naive Python {t_snaive / scalar_n * 1e9:.0f} ns/call; ratio "
                 f"{t_scalar / t_snaive:.2f} (target <= 3)"))
    grid = [(tuple(p), (12.0, 12.0), (24.0, 24.0)) for p in ka[:: 4].tolist()]
    t_gnaive = median_time(lambda: [naive_orient2d(p, q, r) for p, q, r in grid], repeats)
    t_grid = median_time(lambda: [orient2d(p, q, r) for p, q, r in grid], repeats)
    rows.append(("scalar orient2d, Kettner grid, ns/call", f"{t_grid / len(grid) * 1e9:.0f}",
                 f"naive Python {t_gnaive / len(grid) * 1e9:.0f} ns/call; ratio {t_grid / t_gnaive:.1f}"))

    # -- incircle --------------------------------------------------------------------------
    ni = n // 4
    ia, ib, ic, id_ = (full_significand(rng, (ni, 2)) for _ in range(4))
    t_inaive = median_time(lambda: naive_incircle_numpy(ia, ib, ic, id_), repeats)
    t_ibatch = median_time(lambda: incircle_batch(ia, ib, ic, id_), repeats)
    rows.append(("batch incircle, random, ns/row", f"{t_ibatch / ni * 1e9:.1f}",
                 f"naive numpy {t_inaive / ni * 1e9:.1f} ns/row; ratio {t_ibatch / t_inaive:.2f}"))
    rows.append(("  rows needing the exact path", f"{undecided_share(batch._incircle_filter, (ia, ib, ic, id_)):.2e}", ""))
    # near-cocircular: the unit circle through (1, 0), (0, 1), (-1, 0) against a 64 x 64 ulp grid
    # around (0.6, 0.8), which lies within an ulp of that circle
    xs, ys = [0.6 - 32 * 2.0 ** -53], [0.8 - 32 * 2.0 ** -53]
    for _ in range(63):
        xs.append(math.nextafter(xs[-1], 1.0))
        ys.append(math.nextafter(ys[-1], 1.0))
    cd = np.array([(x, y) for x in xs for y in ys])
    ca, cb, cc = (np.tile(p, (len(cd), 1)) for p in ([1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]))
    ishare = undecided_share(batch._incircle_filter, (ca, cb, cc, cd))
    t_icirc = median_time(lambda: incircle_batch(ca, cb, cc, cd), repeats)
    rows.append(("batch incircle, near-cocircular, us/undecided row",
                 f"{t_icirc / (ishare * len(cd)) * 1e6:.2f}", f"{ishare:.2f} of {len(cd)} rows undecided"))
    quads = [tuple(map(tuple, q)) for q in zip(ia[:scalar_n // 2].tolist(), ib[:scalar_n // 2].tolist(),
                                               ic[:scalar_n // 2].tolist(), id_[:scalar_n // 2].tolist())]
    t_isnaive = median_time(lambda: [naive_incircle(*q) for q in quads], repeats)
    t_iscalar = median_time(lambda: [incircle(*q) for q in quads], repeats)
    rows.append(("scalar incircle, random, ns/call", f"{t_iscalar / len(quads) * 1e9:.0f}",
                 f"naive Python {t_isnaive / len(quads) * 1e9:.0f} ns/call; ratio {t_iscalar / t_isnaive:.2f}"))
    hard = [tuple(map(tuple, q)) for q in zip(ca.tolist(), cb.tolist(), cc.tolist(), cd.tolist())]
    t_iint = median_time(lambda: [core._float_incircle_exact(*(v for p in q for v in p)) for q in hard],
                         repeats) / len(hard)
    t_impq = median_time(lambda: [_exact.incircle_exact(*(_exact.point_to_exact(p) for p in q))
                                  for q in hard], repeats) / len(hard)
    rows.append(("  exact incircle: Python integers, us/row", f"{t_iint * 1e6:.2f}", ""))
    rows.append(("  exact incircle: gmpy2 mpq, us/row", f"{t_impq * 1e6:.2f}", ""))

    print(f"predicates benchmark: {n} random rows, median of {repeats} repeats, "
          f"Python {sys.version.split()[0]}, numpy {np.__version__}")
    report(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
