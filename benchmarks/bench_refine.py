"""Refinement cost against triangulation cost, and quality before/after, on the earcut fixtures.

    python benchmarks/bench_refine.py [--quick] [--svg DIR]

Prints the sum over the fixtures that ``triangulate`` accepts of the median time of
``triangulate(rings)`` and of ``refine`` on its result, their ratio (earcut's README gives about
40% for its own float refine), the per-fixture ratio for the larger fixtures, and Shewchuk's
Triangle (``-p``, C) on the same fixtures for scale. Then a markdown table of quality figures
before and after refinement. ``--svg DIR`` writes before/after pictures of two fixtures.
Ratios are the figures to read: the machine is shared and absolute times drift.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import load_fixtures, median_time  # noqa: E402

from earclip_exact import triangulate  # noqa: E402
from earclip_exact.errors import InvalidPolygonError  # noqa: E402
from earclip_exact.mesh.quality import quality_report  # noqa: E402
from earclip_exact.mesh.refinement import refine  # noqa: E402

QUALITY_FIXTURES = ["dude", "water3", "eberly-3", "issue35", "hilbert", "water-huge3"]
PICTURE_FIXTURES = ["dude", "eberly-3"]
LARGE = 1000  # per-fixture ratios are printed from this many triangles up


def accepted_fixtures(quick):
    out = {}
    for name, rings in load_fixtures().items():
        if quick and name == "water-huge3":
            continue
        try:
            out[name] = (rings, triangulate(rings))
        except InvalidPolygonError:
            pass
    return out


def triangle_runner(rings):
    """A zero-argument callable running Triangle's CDT on the rings, or None if not installed."""
    try:
        import triangle
    except ImportError:
        return None
    index, segments = {}, set()
    for ring in rings:
        ids = [index.setdefault(tuple(p), len(index)) for p in ring]
        segments |= {(min(a, b), max(a, b)) for a, b in zip(ids, ids[1:] + ids[:1]) if a != b}
    if not segments:
        return None
    data = {"vertices": np.array(list(index), float), "segments": np.array(sorted(segments))}
    return lambda: triangle.triangulate(data, "pQ")


def timing_table(fixtures, repeat):
    totals = {"triangulate": 0.0, "refine": 0.0, "triangle": 0.0}
    rows = []
    for name, (rings, base) in fixtures.items():
        t_tri = median_time(lambda: triangulate(rings), repeat=repeat)
        t_ref = median_time(lambda: refine(base), repeat=repeat)
        totals["triangulate"] += t_tri
        totals["refine"] += t_ref
        peer = triangle_runner(rings)
        if peer:
            totals["triangle"] += median_time(peer, repeat=repeat)
        if len(base.triangles) >= LARGE:
            rows.append((name, len(base.triangles), t_tri, t_ref))
    print(f"{len(fixtures)} fixtures accepted by triangulate")
    print(f"  triangulate total   {totals['triangulate'] * 1e3:9.1f} ms")
    print(f"  refine total        {totals['refine'] * 1e3:9.1f} ms")
    print(f"  refine / triangulate  {totals['refine'] / totals['triangulate']:.2f}"
          "   (earcut README: ~0.40 for its float refine)")
    if totals["triangle"]:
        print(f"  Triangle -p (C) total {totals['triangle'] * 1e3:7.1f} ms"
              f"   (triangulate + refine) / Triangle = "
              f"{(totals['triangulate'] + totals['refine']) / totals['triangle']:.0f}x")
    print("\nlarger fixtures:  name  triangles  triangulate ms  refine ms  ratio")
    for name, m, t_tri, t_ref in rows:
        print(f"  {name:18} {m:7d} {t_tri * 1e3:10.1f} {t_ref * 1e3:10.1f}   {t_ref / t_tri:.2f}")


def quality_table(fixtures):
    print("\n| fixture | triangles | min angle before | min angle after | median aspect before"
          " | median aspect after | angles < 10 deg before | after | edge length after / before |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name in QUALITY_FIXTURES:
        if name not in fixtures:
            continue
        rings, base = fixtures[name]
        b, a = quality_report(base), quality_report(refine(base))
        print(f"| {name} | {b['triangles']} | {b['min_angle']:.2f} | {a['min_angle']:.2f} "
              f"| {b['aspect_median']:.2f} | {a['aspect_median']:.2f} "
              f"| {b['angle_histogram'][0]} | {a['angle_histogram'][0]} "
              f"| {a['total_edge_length'] / b['total_edge_length']:.2f} |")


def write_pictures(fixtures, directory):
    from earclip_exact.io.render import render_svg
    directory.mkdir(parents=True, exist_ok=True)
    for name in PICTURE_FIXTURES:
        rings, base = fixtures[name]
        for label, t in (("before", base), ("after", refine(base))):
            r = quality_report(t)
            title = (f"{name}: {label} refinement, min angle {r['min_angle']:.1f} deg, "
                     f"median aspect {r['aspect_median']:.2f}")
            path = directory / f"{name}-{label}.svg"
            path.write_text(render_svg(rings, t.triangles, title=title, width=600))
            print(f"wrote {path}")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="skip water-huge3, one run each")
    parser.add_argument("--svg", type=Path, help="write before/after SVG pictures here")
    args = parser.parse_args(argv)
    fixtures = accepted_fixtures(args.quick)
    timing_table(fixtures, repeat=1 if args.quick else 5)
    quality_table(fixtures)
    if args.svg:
        write_pictures(fixtures, args.svg)
    return 0


if __name__ == "__main__":
    sys.exit(main())
