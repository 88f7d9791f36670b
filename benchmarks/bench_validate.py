"""How long exact validation takes, against the time mapbox_earcut takes to triangulate.

Run: python benchmarks/bench_validate.py [--repeat N] [--sizes 1000,10000,100000]

Part 1, on every earcut fixture: mapbox_earcut's time to triangulate (best of N) and the
validator's time to validate that result (best of N), both measured in this run, and their ratio;
totals over all fixtures, and over the fixtures where earcut's result is valid.
Part 2, growth: wavy strips with n vertices (n - 2 triangles, all local), then star-shaped
polygons, whose earcut triangulation is a fan of long slivers with overlapping bounding boxes (the
worst case of the bounding-box candidate search). Times are CPU seconds (time.process_time).
Nothing here is asserted; the numbers are printed.
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))

from earclip_exact import validate  # noqa: E402

FIXTURES = os.path.join(HERE, "..", "tests", "data", "earcut")


def best_time(function, repeat):
    """Best CPU time (time.process_time: robust on a busy machine) of `repeat` calls, and the result."""
    best = math.inf
    for _ in range(repeat):
        started = time.process_time()
        result = function()
        best = min(best, time.process_time() - started)
    return best, result


def earcut(rings):
    import mapbox_earcut
    vertices = np.array([p for ring in rings for p in ring], dtype=np.float64).reshape(-1, 2)
    ends = np.cumsum([len(ring) for ring in rings]).astype(np.uint32)
    return mapbox_earcut.triangulate_float64(vertices, ends).reshape(-1, 3)


def star(n):
    """A star-shaped ring of n vertices with alternating radii (float coordinates)."""
    angle = 2 * np.pi * np.arange(n) / n
    radius = np.where(np.arange(n) % 2 == 0, 1.0, 0.6) + 0.05 * np.sin(7 * angle)
    return [np.stack([radius * np.cos(angle), radius * np.sin(angle)], axis=1).tolist()]


def strip(n):
    """A long wavy strip with n vertices: earcut's triangles stay local (no long slivers)."""
    half = n // 2
    x = np.arange(half, dtype=np.float64)
    bottom = np.stack([x, 0.3 * np.sin(x * 0.7)], axis=1)
    top = np.stack([x[::-1], 2.0 + 0.3 * np.cos(x[::-1] * 0.9)], axis=1)
    return [np.concatenate([bottom, top]).tolist()]


def bench_fixtures(repeat):
    rows = []
    for name in sorted(os.listdir(FIXTURES)):
        if not name.endswith(".json") or name == "expected.json":
            continue
        with open(os.path.join(FIXTURES, name), encoding="utf-8") as handle:
            rings = json.load(handle)
        if not rings:
            continue
        t_earcut, triangles = best_time(lambda: earcut(rings), repeat)
        t_validate, report = best_time(lambda: validate(rings, triangles), repeat)
        rows.append((name, len(triangles), t_earcut, t_validate, report.valid))
    print(f"{'fixture':28s} {'triangles':>9s} {'earcut ms':>10s} {'validate ms':>12s} {'ratio':>7s}  verdict")
    for name, m, te, tv, valid in rows:
        print(f"{name:28s} {m:9d} {te * 1e3:10.3f} {tv * 1e3:12.3f} {tv / te:7.1f}  {'valid' if valid else 'INVALID'}")
    for label, chosen in (("all fixtures", rows), ("fixtures earcut gets right", [r for r in rows if r[4]])):
        te = sum(r[2] for r in chosen)
        tv = sum(r[3] for r in chosen)
        print(f"total, {label} ({len(chosen)}): earcut {te * 1e3:.1f} ms, validate {tv * 1e3:.1f} ms, "
              f"ratio {tv / te:.1f}")


def bench_growth(shape, sizes, repeat):
    print(f"\n{shape.__name__ + ' vertices':>15s} {'triangles':>9s} {'earcut ms':>10s} {'validate ms':>12s} "
          f"{'ratio':>7s} {'us/triangle':>12s}")
    for n in sizes:
        rings = shape(n)
        t_earcut, triangles = best_time(lambda: earcut(rings), repeat)
        t_validate, report = best_time(lambda: validate(rings, triangles), max(1, repeat // 2))
        print(f"{n:15d} {len(triangles):9d} {t_earcut * 1e3:10.2f} {t_validate * 1e3:12.1f} "
              f"{t_validate / t_earcut:7.1f} {t_validate / max(len(triangles), 1) * 1e6:12.2f}"
              f"  {'valid' if report.valid else 'INVALID'}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--sizes", default="1000,10000,100000", help="vertex counts of the wavy strips")
    parser.add_argument("--star-sizes", default="1000,3000",
                        help="vertex counts of the stars (earcut fans of long slivers: the worst case)")
    args = parser.parse_args()
    bench_fixtures(args.repeat)
    bench_growth(strip, [int(s) for s in args.sizes.split(",")], args.repeat)
    bench_growth(star, [int(s) for s in args.star_sizes.split(",")], args.repeat)


if __name__ == "__main__":
    main()
