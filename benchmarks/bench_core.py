"""The compiled core's bridging and clipping alone: triangulate_loops on a boundary already built.

    python benchmarks/bench_core.py [--repeat 3] [--n 100000] [--holes 10000]

Times ``earclip_exact.triangulator.core.triangulate_loops`` (the median of --repeat calls) on
the boundary loops of: the earcut fixtures (tests/data/earcut, the sum of per-fixture medians),
a comb and a spiral of --n vertices, and a square with --holes holes; beside it mapbox_earcut on
the same rings (its whole triangulation, for scale) when installed. Every core result is checked
with the validator once (not timed).
"""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_scale import comb, spiral  # noqa: E402
from bench_triangulate import square_with_holes  # noqa: E402
from common import load_fixtures, mapbox_runner, median_time  # noqa: E402

from earclip_exact import validate  # noqa: E402
from earclip_exact.triangulator.boundary import build_boundary  # noqa: E402
from earclip_exact.triangulator.inputs import read_polygon  # noqa: E402
from earclip_exact.triangulator.core import triangulate_loops  # noqa: E402



def measure(rings, repeat):
    """Seconds of (core, mapbox or None) for one polygon; the core's result validated."""
    boundary = build_boundary(read_polygon(rings))
    tris = triangulate_loops(boundary.points, boundary.loops)
    rep = boundary.representative
    report = validate(rings, [(rep[a], rep[b], rep[c]) for a, b, c in tris.tolist()])
    if not report.valid:
        raise SystemExit(f"invalid triangulation: {report}")
    core = median_time(lambda: triangulate_loops(boundary.points, boundary.loops), repeat)
    runner = mapbox_runner(rings)
    return (core, median_time(runner, repeat) if runner else None)


def line(label, times):
    names = ("core", "mapbox_earcut (whole)")
    return f"{label}: " + ", ".join(f"{name} {t * 1e3:.2f} ms" for name, t in zip(names, times) if t is not None)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--n", type=int, default=100_000)
    parser.add_argument("--holes", type=int, default=10_000)
    args = parser.parse_args(argv)
    totals, skipped = [0.0, 0.0], 0
    for name, rings in load_fixtures().items():
        try:
            times = measure(rings, args.repeat)
        except Exception as error:  # rejected under the strict rule: no triangulation to time
            skipped += 1
            print(f"  skipped {name}: {type(error).__name__}")
            continue
        totals = [None if t is None or s is None else s + t for s, t in zip(totals, times)]
    print(line(f"earcut fixtures, sum of medians ({skipped} skipped)", totals))
    for label, rings in ((f"comb {args.n}", comb(args.n)), (f"spiral {args.n}", spiral(args.n)),
                         (f"square with {args.holes} holes", square_with_holes(args.holes))):
        rings = [[(float(x), float(y)) for x, y in ring] for ring in rings]
        print(line(label, measure(rings, args.repeat)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
