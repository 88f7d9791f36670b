"""Benchmark of the fill-rule pipeline's intersection step (exact segment arrangement).

Times ``arrangement.split_edges`` (all crossings, exact) and ``build_fill_boundary`` (arrangement,
winding numbers, boundary) on the earcut fixtures and on random crossing polygons, with
shapely's float noding (``shapely.node``) of the same rings as the peer, measured in the same run.

Run: ``python benchmarks/bench_fillrule.py [--sizes 1000 10000 100000] [--long 1000]``.
"""
import argparse
import json
import math
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import median_time  # noqa: E402

from earclip_exact.triangulator.arrangement import split_edges
from earclip_exact.triangulator.fillrule import build_fill_boundary, read_rings_as_given
from earclip_exact.triangulator.inputs import read_polygon

FIXTURES = Path(__file__).resolve().parent.parent / "tests" / "data" / "earcut"


def noisy_circle(n, seed, wiggle=1.5):
    """A closed ring of n float vertices around a circle whose angle steps back now and then.

    Angle steps are uniform in [1 - wiggle, 1 + wiggle] times 2 pi / n and the radius jitters by
    a few steps, so neighbouring edges cross: about a constant number of crossings per vertex.
    """
    rng = random.Random(seed)
    step = 2 * math.pi / n
    angle, ring = 0.0, []
    for _ in range(n):
        angle += step * rng.uniform(1 - wiggle, 1 + wiggle)
        r = 1 + 3 * step * rng.uniform(-1, 1)
        ring.append((r * math.cos(angle), r * math.sin(angle)))
    return [ring]


def random_points_ring(n, seed):
    """n uniform random vertices in the unit square joined in random order: O(n^2) crossings."""
    rng = random.Random(seed)
    return [[(rng.random(), rng.random()) for _ in range(n)]]


def split_step(rings):
    points, _, edges = read_rings_as_given(read_polygon(rings))
    return lambda: split_edges(list(points), edges), (points, edges)


def crossings_of(rings):
    points, _, edges = read_rings_as_given(read_polygon(rings))
    return split_edges(list(points), edges)[1]


def shapely_node(rings):
    try:
        import shapely
    except ImportError:
        return None
    lines = shapely.MultiLineString([[tuple(p) for p in r] + [tuple(r[0])] for r in rings if len(r) > 1])
    return lambda: shapely.node(lines)


def measure(name, rings, boundary=True):
    n = sum(map(len, rings))
    run, _ = split_step(rings)
    t_split = median_time(run, repeat=3, budget=5.0)
    k = crossings_of(rings)
    t_boundary = median_time(lambda: build_fill_boundary(read_polygon(rings), "nonzero"), repeat=3, budget=5.0) if boundary else float("nan")
    peer = shapely_node(rings)
    t_peer = median_time(peer, repeat=3, budget=5.0) if peer is not None else float("nan")
    print(f"{name:28s} {n:8d} {k:9d} {t_split:10.3f} {t_boundary:10.3f} {t_peer:10.4f} "
          f"{t_split / t_peer if t_peer == t_peer and t_peer > 0 else float('nan'):9.1f}", flush=True)
    return n, k, t_split


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="*", default=[1000, 10000, 100000])
    parser.add_argument("--long", type=int, nargs="*", default=[300, 1000])
    parser.add_argument("--no-fixtures", action="store_true")
    args = parser.parse_args(argv)
    print(f"{'input':28s} {'vertices':>8s} {'crossings':>9s} {'split s':>10s} {'boundary s':>10s} "
          f"{'shapely s':>10s} {'ratio':>9s}")
    if not args.no_fixtures:
        total_split = total_n = 0
        for path in sorted(FIXTURES.glob("*.json")):
            if path.stem == "expected":
                continue
            rings = json.loads(path.read_text())
            if sum(map(len, rings)) >= 1000:
                n, k, t = measure(path.stem, rings)
            else:
                run, _ = split_step(rings)
                n, t = sum(map(len, rings)), median_time(run, repeat=3, budget=5.0)
            total_split += t
            total_n += n
        print(f"{'all earcut fixtures (split)':28s} {total_n:8d} {'':9s} {total_split:10.3f}")
    for n in args.sizes:
        measure("noisy circle", noisy_circle(n, seed=n), boundary=n <= 10 ** 5)
    for n in args.long:
        measure("random points (long edges)", random_points_ring(n, seed=n), boundary=False)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
