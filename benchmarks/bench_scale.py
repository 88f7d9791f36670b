"""Scale: time against n, log-log slope, peak memory, and ratios to mapbox_earcut and Triangle.

    python benchmarks/bench_scale.py [--max-n N] [--series star holes comb spiral collinear]

Inputs are generated with a fixed seed: random star polygons of 10^3 ... --max-n vertices; a
square with 10^2 ... 10^4 small square holes; a long comb and a spiral (few ears); a square with
about n exactly collinear vertices along its edges. Peak memory is tracemalloc's peak of Python
allocations during a second triangulate call (tracing slows Python down, so the time comes from a
first, untraced call), against the 16 bytes a vertex of float64 input coordinates.
"""
import argparse
import math
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_triangulate import square_with_holes, star_polygon  # noqa: E402
from common import mapbox_runner  # noqa: E402

from earclip_exact import triangulate, validate  # noqa: E402


def comb(n):
    """A comb with n/4 teeth: one ear per tooth tip, long thin reflex chains."""
    teeth = max(1, n // 4)
    ring = [(0.0, 0.0), (float(2 * teeth), 0.0)]
    for k in range(teeth - 1, -1, -1):
        ring += [(2.0 * k + 2, 10.0), (2.0 * k + 1, 10.0), (2.0 * k + 1, 1.0), (2.0 * k, 1.0)]
    ring[-1] = (0.0, 10.0)
    return [ring]


def spiral(n):
    """A thick spiral strip of about n vertices (few ears at any time)."""
    m = max(8, n // 2)
    t = np.linspace(0.0, 6 * math.pi, m)
    outer = np.column_stack([(1 + t) * np.cos(t), (1 + t) * np.sin(t)])
    inner = np.column_stack([(0.5 + t) * np.cos(t), (0.5 + t) * np.sin(t)])
    return [np.vstack([outer, inner[::-1]])]


def collinear_square(n):
    """A square with n/4 exactly collinear (integer) vertices on each side."""
    k = max(1, n // 4)
    ring = [(float(i), 0.0) for i in range(k)] + [(float(k), float(i)) for i in range(k)]
    ring += [(float(k - i), float(k)) for i in range(k)] + [(0.0, float(k - i)) for i in range(k)]
    return [ring]


def triangle_runner(rings):
    try:
        import triangle
    except ImportError:
        return None
    vertices = np.array([p for r in rings for p in r], dtype=np.float64).reshape(-1, 2)
    segments, start = [], 0
    for r in rings:
        n = len(r)
        segments += [(start + i, start + (i + 1) % n) for i in range(n)]
        start += n
    holes = []
    data = {"vertices": vertices, "segments": np.array(segments)}
    if len(rings) > 1:
        for r in rings[1:]:  # a point inside each (convex, small) hole
            holes.append(np.mean(np.asarray(r, dtype=float), axis=0))
        data["holes"] = np.array(holes)
    return lambda: triangle.triangulate(data, "p")


def timed(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def run_series(name, make, sizes, check):
    print(f"{name}:")
    rows = []
    for n in sizes:
        rings = make(n)
        count = sum(len(r) for r in rings)
        t0 = time.perf_counter()
        result = triangulate(rings)
        ours = time.perf_counter() - t0
        tracemalloc.start()  # a second run for memory: tracing slows Python code down
        triangulate(rings)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        mapbox = mapbox_runner(rings)
        tm = timed(mapbox) if mapbox else float("nan")
        tri = triangle_runner(rings)
        tt = timed(tri) if tri else float("nan")
        valid = ""
        if check:
            report = validate(rings, result.triangles)
            valid = "valid" if report.valid and report.conforming else "INVALID"
        rows.append((count, ours))
        print(f"  n = {count:8d}  {ours:8.2f} s  peak {peak / (16 * count):6.1f}x input  "
              f"mapbox_earcut {tm:7.3f} s (ours {ours / tm:6.1f}x)  Triangle {tt:7.3f} s "
              f"(ours {ours / tt:6.1f}x)  {valid}", flush=True)
    if len(rows) > 1:
        (n0, t0), (n1, t1) = rows[0], rows[-1]
        print(f"  log-log slope {math.log(t1 / t0) / math.log(n1 / n0):.2f} "
              f"from n = {n0} to {n1}", flush=True)


def main(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("--max-n", type=int, default=100000)
    parser.add_argument("--series", nargs="*", default=["star", "holes", "comb", "spiral", "collinear"])
    parser.add_argument("--no-check", action="store_true", help="skip validating each result")
    args = parser.parse_args(argv)
    sizes = [n for n in (1000, 10000, 100000, 1000000) if n <= args.max_n]
    check = not args.no_check
    if "star" in args.series:
        run_series("random star polygons", star_polygon, sizes, check)
    if "holes" in args.series:
        run_series("square with h square holes (n = 4h + 4)", square_with_holes,
                   [h for h in (100, 1000, 10000) if 4 * h <= args.max_n], check)
    if "comb" in args.series:
        run_series("comb", comb, sizes, check)
    if "spiral" in args.series:
        run_series("spiral", spiral, sizes, check)
    if "collinear" in args.series:
        run_series("square with collinear vertices", collinear_square, sizes, check)


if __name__ == "__main__":
    main()
