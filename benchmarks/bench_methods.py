"""Ear clipping against the monotone sweep: the compiled core's entry points timed directly.

    python benchmarks/bench_methods.py [--max-n N] [--series star holes comb spiral collinear
                                        zigzag fixtures] [--check-max-n N] [--repeat R]

For every input the strict pre-pass (``_core.boundary_f64``) runs once, untimed beyond its own
column; then the same loops go to ``_core.triangulate_loops_f64`` (bridges and ear clipping) and
to ``_core.triangulate_loops_monotone_f64`` (the sweep of csrc/monotone.hpp), each timed as the
median of --repeat runs. mapbox_earcut and Triangle (when installed) run on the same rings in the
same process, for scale. Times are CPU seconds of this process (time.process_time; every method
runs on one thread), so that other load on the machine inflates them less than wall time. Inputs up to --check-max-n vertices are validated (valid and conforming)
with the independent validator; larger ones by a light edge check (every interior edge shared by
two opposite triangles, the loop edges once). A method that fails (for instance the ear clipper while it is a
stub on main) is shown as n/a with its message. The log-log slope per family is taken between the
smallest and the largest size.
"""
import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_scale import collinear_square, comb, spiral, triangle_runner  # noqa: E402
from bench_triangulate import square_with_holes, star_polygon  # noqa: E402
from common import load_fixtures, mapbox_runner  # noqa: E402

from earclip_exact import validate  # noqa: E402
from earclip_exact.triangulator import _core, core  # noqa: E402
from earclip_exact.triangulator.inputs import read_polygon  # noqa: E402


def median_time(fn, repeat=3, budget=20.0):
    """Median CPU time of fn() over up to `repeat` runs (fewer when they exceed the budget)."""
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
        if sum(times) > budget:
            break
    return statistics.median(times)


def zigzag(n):
    """A strip whose lower and upper sides zigzag: a split or merge vertex every other vertex."""
    k = max(2, n // 2)
    lower = [(float(i), 0.0 if i % 2 == 0 else 1.0) for i in range(k)]
    upper = [(float(i), 3.0 if i % 2 == 0 else 2.0) for i in range(k - 1, -1, -1)]
    return [lower + upper]


def holes_n(n):
    """A square with about n/4 square holes (the series is indexed by vertex count)."""
    return square_with_holes(max(1, n // 4 - 1))


FAMILIES = {
    "star": ("random star polygon", star_polygon),
    "holes": ("square with n/4 square holes", holes_n),
    "comb": ("comb (n/4 teeth)", comb),
    "spiral": ("thick spiral strip", spiral),
    "collinear": ("square with n/4 collinear vertices a side", collinear_square),
    "zigzag": ("zigzag strip (splits and merges)", zigzag),
}


class Prepared:
    """Flat arrays and the pre-pass's loops of one polygon."""

    def __init__(self, rings):
        self.rings = rings
        polygon = read_polygon(rings)
        self.xy = polygon.float_xy()
        if self.xy is None:
            raise ValueError("benchmark inputs must be float64 in the safe domain")
        self.starts = np.array(polygon.ring_starts, dtype=np.int64)
        self.outer = np.array(polygon.is_outer, dtype=np.uint8)
        self.count = len(polygon.xs)
        result = _core.boundary_f64(self.xy, self.starts, self.outer)
        if len(result) == 3:
            raise ValueError(f"the pre-pass rejects the input: {result}")
        self.ids = np.frombuffer(result[0], dtype=np.int64).copy()
        self.offsets = np.frombuffer(result[1], dtype=np.int64).copy()

    def prepass(self):
        return _core.boundary_f64(self.xy, self.starts, self.outer)

    def earclip(self):
        return _core.triangulate_loops_f64(self.xy, self.ids, self.offsets)

    def monotone(self):
        return _core.triangulate_loops_monotone_f64(self.xy, self.ids, self.offsets)


def edges_close_up(prepared, tris):
    """A light check for inputs too large for the validator: every directed triangle edge occurs
    once, and its reverse occurs exactly when it is not a loop edge (the loop edges bound the
    triangles, every other edge is shared by two triangles turning opposite ways)."""
    n = np.int64(prepared.count)
    directed = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    keys = directed[:, 0] * n + directed[:, 1]
    reverse = directed[:, 1] * n + directed[:, 0]
    nxt = prepared.ids.copy()
    for a, b in zip(prepared.offsets[:-1], prepared.offsets[1:]):
        nxt[a:b] = np.roll(prepared.ids[a:b], -1)
    loop_keys = prepared.ids * n + nxt
    if len(np.unique(keys)) != len(keys) or len(np.unique(loop_keys)) != len(loop_keys):
        return False
    is_loop = np.isin(keys, loop_keys)
    has_reverse = np.isin(reverse, keys)
    return bool(np.all(is_loop != has_reverse) and np.all(np.isin(loop_keys, keys)))


def run_method(prepared, fn, repeat, check):
    """(seconds, triangle count, note) of one method; seconds is None when the method fails."""
    result = fn()
    if core.is_failure(result):
        return None, 0, str(result[2])
    tris = core.triangles_of(result)
    if check:
        report = validate(prepared.rings, tris.tolist())
        note = "valid" if report.valid and report.conforming else "INVALID"
    else:
        note = "edges ok" if edges_close_up(prepared, tris) else "EDGES BROKEN"
    seconds = median_time(fn, repeat=repeat, budget=20.0)
    return seconds, len(tris), note


def fmt(seconds):
    return "     n/a" if seconds is None or math.isnan(seconds) else f"{seconds:8.4f}"


def peers(rings, repeat, mapbox_max_n):
    count = sum(len(r) for r in rings)
    mapbox = mapbox_runner(rings) if count <= mapbox_max_n else None
    tri = triangle_runner(rings)
    tm = median_time(mapbox, repeat=repeat, budget=20.0) if mapbox else float("nan")
    tt = median_time(tri, repeat=repeat, budget=20.0) if tri else float("nan")
    return tm, tt


def slope(rows, k):
    pts = [(n, r[k]) for n, r in rows if r[k] is not None and r[k] > 0]
    if len(pts) < 2:
        return "n/a"
    (n0, t0), (n1, t1) = pts[0], pts[-1]
    return f"{math.log(t1 / t0) / math.log(n1 / n0):.2f}"


def run_family(key, sizes, repeat, check_max_n, mapbox_max_n):
    label, make = FAMILIES[key]
    print(f"{key}: {label}", flush=True)
    print("         n   pre-pass   earclip  monotone   mapbox  Triangle   tris  checks", flush=True)
    rows = []
    for n in sizes:
        prepared = Prepared(make(n))
        check = prepared.count <= check_max_n
        tp = median_time(prepared.prepass, repeat=repeat, budget=20.0)
        te, _, ne = run_method(prepared, prepared.earclip, repeat, check)
        tm, count, nm = run_method(prepared, prepared.monotone, repeat, check)
        tb, tt = peers(prepared.rings, repeat, mapbox_max_n)
        rows.append((prepared.count, (tp, te, tm, tb, tt)))
        notes = f"monotone {nm}, earclip {ne}"
        print(f"  {prepared.count:8d} {fmt(tp)}  {fmt(te)}  {fmt(tm)} {fmt(tb)} {fmt(tt)} "
              f"{count:7d}  {notes}", flush=True)
    if len(rows) > 1:
        print(f"  log-log slope: pre-pass {slope(rows, 0)}, earclip {slope(rows, 1)}, "
              f"monotone {slope(rows, 2)}, mapbox {slope(rows, 3)}, Triangle {slope(rows, 4)}",
              flush=True)


def run_fixtures(repeat):
    """Sums of per-fixture medians over the earcut fixtures the pre-pass accepts."""
    sums = [0.0, 0.0, 0.0, 0.0]
    accepted, earclip_ok, invalid = 0, True, []
    for name, rings in load_fixtures().items():
        try:
            prepared = Prepared(rings)
        except ValueError:
            continue
        accepted += 1
        te, _, _ = run_method(prepared, prepared.earclip, repeat, False)
        tm, _, note = run_method(prepared, prepared.monotone, repeat, True)
        if note != "valid":
            invalid.append(name)
        mapbox = mapbox_runner(rings)  # not Triangle: it crashes on some fixtures
        tb = median_time(mapbox, repeat=repeat) if mapbox else float("nan")
        earclip_ok &= te is not None
        sums[0] += te or 0.0
        sums[1] += tm
        sums[2] += tb
        sums[3] += median_time(prepared.prepass, repeat=repeat)
    print(f"earcut fixtures ({accepted} accepted), sums of medians: pre-pass {sums[3]:.4f} s, "
          f"earclip {sums[0]:.4f} s{'' if earclip_ok else ' (n/a)'}, monotone {sums[1]:.4f} s, "
          f"mapbox_earcut {sums[2]:.4f} s; monotone invalid on {invalid or 'none'}", flush=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=1000000)
    parser.add_argument("--series", nargs="*", default=list(FAMILIES) + ["fixtures"])
    parser.add_argument("--check-max-n", type=int, default=20000,
                        help="validate results up to this many vertices (larger: the edge check)")
    parser.add_argument("--mapbox-max-n", type=int, default=100000,
                        help="run mapbox_earcut up to this many vertices (it is quadratic on stars)")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    sizes = [n for n in (1000, 10000, 100000, 1000000) if n <= args.max_n]
    for key in args.series:
        if key == "fixtures":
            run_fixtures(args.repeat)
        elif key in FAMILIES:
            run_family(key, sizes, args.repeat, args.check_max_n, args.mapbox_max_n)
        else:
            parser.error(f"unknown series {key!r}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
