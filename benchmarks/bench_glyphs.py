"""Small polygons: every glyph outline of DejaVu Sans, timed per call against mapbox_earcut.

    python benchmarks/bench_glyphs.py [--font PATH] [--segments K] [--rounds R] [--no-check]

The font is the DejaVuSans.ttf that matplotlib ships (or --font). Every glyph of its ``glyf``
table (composites resolved by fontTools) is read as contours of on- and off-curve points; each
quadratic piece is flattened at the fixed subdivision t = 1/K, 2/K, ..., 1 (K = --segments,
default 4; implied on-curve midpoints between consecutive off-curve points as TrueType defines
them); consecutive repeated points are dropped, and contours with fewer than 3 points or zero
area are skipped (and counted).

Polygons, by a documented rule rather than exact containment: TrueType winds outer contours
clockwise, so a contour of negative signed area (the shoelace sum, exact on these coordinates:
font units times multiples of 1/K^2) is an outer ring, one of positive area a hole; each hole
goes to the outer ring of smallest area whose interior contains the hole's first vertex
(even-odd ray cast in floats; this only builds the input, it decides nothing in the
triangulator). A hole that no outer contains becomes its own polygon (it is then simply a
polygon of the other orientation). One polygon per outer contour with its holes.

Timed, on the same float64 arrays (the (n, 2) vertices and the uint32 ring ends prepared once,
outside the timing): ``earclip_exact.triangulate_float64(vertices, ring_ends)``,
``earclip_exact.triangulate([ring arrays])`` (method "auto", the default) and
``mapbox_earcut.triangulate_float64(vertices, ring_ends)``. Each round calls every method once
on every polygon (one loop per method, the methods in turn, so that drift on this shared machine
hits all of them alike); the figure is the median over --rounds rounds of each loop's CPU time
(time.process_time) and, for scale, its wall time. Python call overhead is included, as the
issue asks. Rejections (an exception) are counted per method. Afterwards, untimed, every result
of every method is checked once with ``earclip_exact.validate`` (valid and conforming).
"""
import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np


def default_font():
    import matplotlib
    return Path(matplotlib.__file__).parent / "mpl-data" / "fonts" / "ttf" / "DejaVuSans.ttf"


def flatten_contour(points, on_curve, segments):
    """The polyline of one closed TrueType contour (quadratic pieces at t = k/segments)."""
    pts = [tuple(map(float, p)) for p in points]
    on = [bool(f & 1) for f in on_curve]
    n = len(pts)
    if n == 0:
        return []
    # Expand to a strict on/off alternation by inserting implied on-curve midpoints.
    seq = []
    for i in range(n):
        seq.append((pts[i], on[i]))
        j = (i + 1) % n
        if not on[i] and not on[j]:
            seq.append((((pts[i][0] + pts[j][0]) / 2, (pts[i][1] + pts[j][1]) / 2), True))
    if not any(o for _, o in seq):  # all off-curve: cannot happen after expansion unless n == 1
        return []
    start = next(k for k, (_, o) in enumerate(seq) if o)
    seq = seq[start:] + seq[:start]
    out = []
    m = len(seq)
    k = 0
    while k < m:
        p0 = seq[k][0]
        out.append(p0)
        nxt = seq[(k + 1) % m]
        if nxt[1]:
            k += 1
            continue
        c = nxt[0]
        p1 = seq[(k + 2) % m][0]
        for s in range(1, segments):
            t = s / segments
            a, b, d = (1 - t) * (1 - t), 2 * t * (1 - t), t * t
            out.append((a * p0[0] + b * c[0] + d * p1[0], a * p0[1] + b * c[1] + d * p1[1]))
        k += 2
    dedup = []
    for p in out:
        if not dedup or dedup[-1] != p:
            dedup.append(p)
    while len(dedup) > 1 and dedup[0] == dedup[-1]:
        dedup.pop()
    return dedup


def signed_area(ring):
    x = np.asarray([p[0] for p in ring])
    y = np.asarray([p[1] for p in ring])
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def inside(point, ring):
    """Even-odd ray cast (floats; used only to group contours into polygons)."""
    x, y = point
    c = False
    n = len(ring)
    for i in range(n):
        (x1, y1), (x2, y2) = ring[i], ring[i - 1]
        if (y1 > y) != (y2 > y) and x < (x2 - x1) * (y - y1) / (y2 - y1) + x1:
            c = not c
    return c


def glyph_polygons(font_path, segments=4):
    """(polygons, stats): polygons as lists of rings (lists of (x, y)), one per outer contour."""
    from fontTools.ttLib import TTFont
    font = TTFont(str(font_path))
    glyf = font["glyf"]
    polygons, stats = [], {"glyphs": 0, "empty glyphs": 0, "contours": 0, "skipped contours": 0,
                           "orphan holes": 0}
    for name in font.getGlyphOrder():
        glyph = glyf[name]
        coords, ends, flags = glyph.getCoordinates(glyf)
        stats["glyphs"] += 1
        if not len(ends):
            stats["empty glyphs"] += 1
            continue
        rings, start = [], 0
        for end in ends:
            ring = flatten_contour(coords[start:end + 1], flags[start:end + 1], segments)
            start = end + 1
            stats["contours"] += 1
            if len(ring) < 3 or signed_area(ring) == 0:
                stats["skipped contours"] += 1
                continue
            rings.append(ring)
        areas = [signed_area(r) for r in rings]
        outers = [k for k, a in enumerate(areas) if a < 0]
        groups = {k: [rings[k]] for k in outers}
        for k, a in enumerate(areas):
            if a < 0:
                continue
            hosts = [o for o in outers if inside(rings[k][0], rings[o])]
            if hosts:
                groups[min(hosts, key=lambda o: -areas[o])].append(rings[k])
            else:
                stats["orphan holes"] += 1
                groups[k] = [rings[k]]
        polygons.extend(groups[k] for k in sorted(groups))
    return polygons, stats


class Prepared:
    def __init__(self, rings):
        self.rings = rings
        self.arrays = [np.asarray(r, dtype=np.float64) for r in rings]
        self.vertices = np.ascontiguousarray(np.vstack(self.arrays))
        self.ends = np.cumsum([len(r) for r in rings]).astype(np.uint32)
        self.n = len(self.vertices)


def runners():
    import earclip_exact
    out = {
        "earclip_exact.triangulate_float64": lambda p: earclip_exact.triangulate_float64(p.vertices, p.ends),
        "earclip_exact.triangulate": lambda p: earclip_exact.triangulate(p.arrays).triangles,
    }
    try:
        import mapbox_earcut
        out["mapbox_earcut.triangulate_float64"] = (
            lambda p: mapbox_earcut.triangulate_float64(p.vertices, p.ends))
    except ImportError:
        pass
    return out


def time_loop(fn, polys):
    rejected = 0
    c0, w0 = time.process_time(), time.perf_counter()
    for p in polys:
        try:
            fn(p)
        except Exception:  # noqa: BLE001  (a rejection or a failure: counted, not timed apart)
            rejected += 1
    return time.process_time() - c0, time.perf_counter() - w0, rejected


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--font", type=Path, default=None, help="a TrueType font (default: matplotlib's DejaVuSans.ttf)")
    parser.add_argument("--segments", type=int, default=4, help="line segments per quadratic piece (default 4)")
    parser.add_argument("--rounds", type=int, default=7, help="timed rounds; the median is reported (default 7)")
    parser.add_argument("--no-check", action="store_true", help="skip validating the results")
    args = parser.parse_args(argv)
    font = args.font or default_font()
    polygons, stats = glyph_polygons(font, args.segments)
    polys = [Prepared(r) for r in polygons]
    sizes = np.array([p.n for p in polys])
    holes = sum(len(p.rings) - 1 for p in polys)
    print(f"font {font.name}: {stats['glyphs']} glyphs ({stats['empty glyphs']} empty), "
          f"{stats['contours']} contours ({stats['skipped contours']} degenerate, skipped; "
          f"{stats['orphan holes']} holes outside every outer), K = {args.segments}")
    print(f"{len(polys)} polygons, {holes} holes, {sizes.sum()} vertices; vertices a polygon: "
          f"median {int(np.median(sizes))}, max {sizes.max()}")
    methods = runners()
    cpu = {m: [] for m in methods}
    wall = {m: [] for m in methods}
    rejected = {}
    for _ in range(args.rounds):
        for name, fn in methods.items():
            c, w, r = time_loop(fn, polys)
            cpu[name].append(c)
            wall[name].append(w)
            rejected[name] = r
    ref = "mapbox_earcut.triangulate_float64"
    ref_cpu = statistics.median(cpu[ref]) if ref in cpu else float("nan")
    print(f"\nmedian of {args.rounds} rounds, one call per polygon (CPU time; wall for scale):")
    print(f"  {'method':36s} {'CPU total':>10s} {'per call':>9s} {'wall':>9s} {'/ mapbox':>9s} {'rejected':>8s}")
    for name in methods:
        c, w = statistics.median(cpu[name]), statistics.median(wall[name])
        print(f"  {name:36s} {c * 1e3:8.1f} ms {c / len(polys) * 1e6:6.1f} us {w * 1e3:7.1f} ms "
              f"{c / ref_cpu:8.2f}x {rejected[name]:8d}", flush=True)
    if args.no_check:
        return 0
    import earclip_exact
    print("\nvalidation (untimed, earclip_exact.validate: valid and conforming):")
    for name, fn in methods.items():
        bad = failed = 0
        for p in polys:
            try:
                tri = np.asarray(fn(p), dtype=np.int64).reshape(-1, 3)
            except Exception:  # noqa: BLE001
                failed += 1
                continue
            report = earclip_exact.validate(p.rings, tri)
            if not (report.valid and report.conforming):
                bad += 1
        print(f"  {name:36s} {len(polys) - bad - failed} valid, {bad} invalid, {failed} rejected/failed",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
