"""Triangulation speed against the peers, measured side by side in one run.

    python benchmarks/bench_triangulate.py [--quick]

Prints, for the earcut fixtures, the sum of per-fixture median times of earclip_exact, the
pure-Python earcut-py port and mapbox_earcut (C++), and their ratios; then random star polygons
of 10^3, 10^4, 10^5 vertices and a square with 10^3 square holes, with the log-log slope.
Times are CPU seconds (time.process_time), medians. Ratios are the figures to read: the machine is shared and absolute times drift.
"""
import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import earcut_py_runner, load_fixtures, mapbox_runner  # noqa: E402

from earclip_exact import triangulate  # noqa: E402
from earclip_exact.errors import InvalidPolygonError  # noqa: E402


def median_time(fn, repeat=5, budget=2.0):
    """Median CPU time (time.process_time) of fn() over up to `repeat` runs (fewer past the budget)."""
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
        if sum(times) > budget:
            break
    return statistics.median(times)


def ours_runner(rings):
    def run():
        try:
            triangulate(rings)
        except InvalidPolygonError:
            pass
    return run


def fixture_table():
    totals = {"earclip_exact": 0.0, "earcut-py": 0.0, "mapbox_earcut": 0.0}
    per_fixture = []
    for name, rings in load_fixtures().items():
        t_ours = median_time(ours_runner(rings), repeat=9)
        totals["earclip_exact"] += t_ours
        peer = earcut_py_runner(rings)
        if peer:
            totals["earcut-py"] += median_time(peer)
        peer = mapbox_runner(rings)
        t_mapbox = median_time(peer, repeat=9) if peer else float("nan")
        totals["mapbox_earcut"] += t_mapbox if peer else 0.0
        per_fixture.append((t_ours, t_mapbox, name, sum(len(r) for r in rings)))
    ours = totals["earclip_exact"]
    print("fixtures that dominate earclip_exact's total (median CPU ms: ours, mapbox_earcut):")
    for t_ours, t_mapbox, name, n in sorted(per_fixture, reverse=True)[:6]:
        print(f"  {name:24s} n = {n:6d}  {t_ours * 1e3:8.2f}  {t_mapbox * 1e3:8.2f}  "
              f"({100 * t_ours / ours:4.1f}% of ours)")
    print("earcut fixtures (59), sum of per-fixture medians:")
    for name, t in totals.items():
        ratio = f"{ours / t:8.2f}x" if t else "      --"
        print(f"  {name:14s} {t * 1000:10.1f} ms   earclip_exact / this = {ratio}")


def star_polygon(n, seed=1):
    """A random star-shaped polygon of n vertices around the origin (fixed seed)."""
    rng = np.random.default_rng(seed)
    angles = np.sort(rng.uniform(0, 2 * math.pi, n))
    radii = rng.uniform(0.2, 1.0, n)
    return [np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])]


def square_with_holes(h, seed=1):
    """A square with h small square holes on a jittered grid (fixed seed)."""
    side = int(math.ceil(math.sqrt(h)))
    rng = np.random.default_rng(seed)
    rings = [[(0.0, 0.0), (float(side), 0.0), (float(side), float(side)), (0.0, float(side))]]
    for k in range(h):
        i, j = divmod(k, side)
        x, y = i + 0.25 + rng.uniform(0, 0.25), j + 0.25 + rng.uniform(0, 0.25)
        rings.append([(x, y), (x, y + 0.3), (x + 0.3, y + 0.3), (x + 0.3, y)])
    return rings


def series(label, make, sizes, repeat=3):
    print(f"{label}:")
    rows = []
    for n in sizes:
        rings = make(n)
        count = sum(len(r) for r in rings)
        ours = median_time(ours_runner(rings), repeat=repeat, budget=30)
        peer = mapbox_runner(rings)
        theirs = median_time(peer, repeat=repeat) if peer else float("nan")
        rows.append((count, ours))
        print(f"  n = {count:8d}  earclip_exact {ours:8.3f} s  mapbox_earcut {theirs:8.3f} s  "
              f"ratio {ours / theirs:7.2f}x")
    if len(rows) > 1:
        (n0, t0), (n1, t1) = rows[0], rows[-1]
        print(f"  log-log slope {math.log(t1 / t0) / math.log(n1 / n0):.2f}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="stars to 10^4 and 10^2 holes only (the full run adds 10^5 stars, 10^3 holes)")
    quick = parser.parse_args(argv).quick
    t0 = time.perf_counter()
    fixture_table()
    series("random star polygons", star_polygon, [1000, 10000] if quick else [1000, 10000, 100000])
    series("square with square holes", square_with_holes, [100] if quick else [100, 1000])
    print(f"(benchmark ran {time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main(sys.argv[1:])
