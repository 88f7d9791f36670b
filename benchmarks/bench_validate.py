"""How long exact validation takes, against the time mapbox_earcut takes to triangulate.

Run: python benchmarks/bench_validate.py [--repeat N] [--glyphs N] [--star-sizes ...] [--fan-sizes ...]

Every ratio is validation time over mapbox_earcut's triangulation time, both measured in this
run, in CPU seconds (time.process_time: robust on a busy machine), best of N.
1. The earcut fixtures: each validated alone (``validate``), totals over all of them and over the
   ones earcut gets right; then all of them in one ``validate_many`` call.
2. Font glyphs (benchmarks/glyphs.py: DejaVu Sans, one polygon per outer contour with its holes):
   earcut polygon by polygon against ``validate`` polygon by polygon and one ``validate_many``.
3. Random stars (sorted random angles, random radii; earcut's triangulation is a web of long
   slivers): growth, ratio and log-log slope. mapbox_earcut is quadratic on them (11 s at
   10^5), so larger stars are the fans below.
4. Fans: a random star with its centre as a vertex, triangulated as the fan from the centre (n - 2
   slivers, all meeting at one point: the worst case for bounding-box candidates), up to 10^6
   vertices: validation time and log-log slope, no earcut ratio.
Peak memory (3, 4): measured in a fresh process per size: the growth of the peak resident set
during the validation (Python and C++ allocations together: the compiled sweep's memory is not
seen by tracemalloc) and tracemalloc's peak (Python and numpy allocations only), both per
triangle, beyond the input. Nothing here is asserted; the numbers are printed.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, HERE)

from earclip_exact.validator import validate, validate_many  # noqa: E402

FIXTURES = os.path.join(HERE, "..", "tests", "data", "earcut")


def best_time(function, repeat):
    """Best CPU time of `repeat` calls, and the last result."""
    best, result = math.inf, None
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


def random_star(n, seed=1):
    """A star-shaped ring of n vertices: sorted random angles, random radii in [0.2, 1]."""
    rng = np.random.default_rng(seed)
    angle = np.sort(rng.uniform(0, 2 * np.pi, n))
    radius = rng.uniform(0.2, 1.0, n)
    return [np.stack([radius * np.cos(angle), radius * np.sin(angle)], axis=1)]


def fan(n, seed=1):
    """(rings, triangles): a random star with its centre as vertex 0, and the fan from it."""
    rng = np.random.default_rng(seed)
    angle = np.sort(rng.uniform(0.01, 2 * np.pi - 0.01, n - 1))
    radius = rng.uniform(0.2, 1.0, n - 1)
    ring = np.vstack([[0.0, 0.0], np.stack([radius * np.cos(angle), radius * np.sin(angle)], axis=1)])
    k = np.arange(1, n - 1)
    return [ring], np.stack([np.zeros(n - 2, dtype=np.int64), k, k + 1], axis=1)


def columns(polygons, triangulations):
    """The batch form of polygons with triangulations indexing their own input vertices."""
    blocks = [np.array([p for ring in rings for p in ring], dtype=np.float64).reshape(-1, 2) for rings in polygons]
    sizes = np.array([len(b) for b in blocks])
    vo = np.concatenate([[0], np.cumsum(sizes)])
    to = np.concatenate([[0], np.cumsum([len(t) for t in triangulations])])
    tri = np.concatenate([np.asarray(t, dtype=np.int64).reshape(-1, 3) + vo[i] for i, t in enumerate(triangulations)])
    return tri, np.concatenate(blocks), vo, to


def bench_polygons(label, named, repeat, show_rows):
    """Per polygon: earcut, then validate; totals and one validate_many call."""
    rows = []
    for name, rings in named:
        t_earcut, triangles = best_time(lambda: earcut(rings), repeat)
        t_validate, report = best_time(lambda: validate(rings, triangles), repeat)
        rows.append((name, len(triangles), t_earcut, t_validate, report.valid, triangles))
    if show_rows:
        print(f"{'fixture':28s} {'triangles':>9s} {'earcut ms':>10s} {'validate ms':>12s} {'ratio':>7s}  verdict")
        for name, m, te, tv, valid, _ in rows:
            print(f"{name:28s} {m:9d} {te * 1e3:10.3f} {tv * 1e3:12.3f} {tv / te:7.1f}  {'valid' if valid else 'INVALID'}")
    for what, chosen in (("all", rows), ("earcut right", [r for r in rows if r[4]])):
        te, tv = sum(r[2] for r in chosen), sum(r[3] for r in chosen)
        print(f"{label}, {what} ({len(chosen)}): earcut {te * 1e3:.1f} ms, validate {tv * 1e3:.1f} ms, ratio {tv / te:.2f}")
    te = sum(r[2] for r in rows)
    batch = columns([rings for _, rings in named], [r[5] for r in rows])
    t_many, reports = best_time(lambda: validate_many([rings for _, rings in named], *batch), repeat)
    valid = sum(r.valid for r in reports)
    print(f"{label}, all in one validate_many call: {t_many * 1e3:.1f} ms, ratio {t_many / te:.2f} "
          f"({valid} valid of {len(reports)})")


def load_fixtures():
    named = []
    for name in sorted(os.listdir(FIXTURES)):
        if name.endswith(".json") and name != "expected.json":
            with open(os.path.join(FIXTURES, name), encoding="utf-8") as handle:
                rings = json.load(handle)
            if rings:
                named.append((name, rings))
    return named


def slope(sizes, times):
    """Least-squares slope of log(time) over log(size)."""
    return float(np.polyfit(np.log(sizes), np.log(times), 1)[0])


def memory_child(kind, n):
    """Run in a fresh process: peak-RSS growth and tracemalloc peak of one validation, as JSON.

    The peak resident set (VmHWM) is reset after the input is built (Linux: /proc/self/clear_refs),
    so the growth is the validation's own peak above the resident input.
    """
    import tracemalloc
    if kind == "star":
        rings = random_star(n)
        triangles = earcut(rings)
    else:
        rings, triangles = fan(n)
    validate([[[0, 0], [1, 0], [0, 1]]], [[0, 1, 2]])  # import and warm up everything first

    def status(key):
        with open("/proc/self/status", encoding="ascii") as handle:
            return next(int(line.split()[1]) * 1024 for line in handle if line.startswith(key))
    with open("/proc/self/clear_refs", "w", encoding="ascii") as handle:
        handle.write("5")
    before = status("VmRSS:")
    report = validate(rings, triangles)
    growth = status("VmHWM:") - before
    tracemalloc.start()
    validate(rings, triangles)
    traced = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    print(json.dumps({"rss_growth": growth, "traced": traced, "triangles": len(triangles), "valid": report.valid}))


def memory(kind, n):
    out = subprocess.run([sys.executable, __file__, "--memory-child", kind, str(n)], capture_output=True, text=True)
    if out.returncode:
        return None
    return json.loads(out.stdout.strip().splitlines()[-1])


def bench_growth(kind, sizes, repeat):
    print(f"\n{kind + ' vertices':>15s} {'triangles':>9s} {'earcut ms':>10s} {'validate ms':>12s} {'ratio':>7s} "
          f"{'us/tri':>7s} {'RSS B/tri':>9s} {'traced B/tri':>12s}")
    times = []
    for n in sizes:
        if kind == "star":
            rings = random_star(n)
            t_earcut, triangles = best_time(lambda: earcut(rings), 1 if n > 20000 else repeat)
        else:
            (rings, triangles), t_earcut = fan(n), math.nan
        t_validate, report = best_time(lambda: validate(rings, triangles), max(1, repeat if n <= 10 ** 5 else 1))
        times.append(t_validate)
        mem = memory(kind, n)
        m = max(len(triangles), 1)
        rss = f"{mem['rss_growth'] / m:9.0f}" if mem else f"{'-':>9s}"
        traced = f"{mem['traced'] / m:12.0f}" if mem else f"{'-':>12s}"
        print(f"{n:15d} {len(triangles):9d} {t_earcut * 1e3:10.1f} {t_validate * 1e3:12.1f} "
              f"{t_validate / t_earcut:7.2f} {t_validate / m * 1e6:7.2f} {rss} {traced}"
              f"  {'valid' if report.valid else 'INVALID'}")
    if len(sizes) > 1:
        print(f"{kind}: log-log slope of the validation time from {sizes[0]} to {sizes[-1]} vertices: "
              f"{slope(sizes, times):.2f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--glyphs", type=int, default=1500, help="glyphs of DejaVu Sans (0: skip, -1: all)")
    parser.add_argument("--star-sizes", default="1000,10000,100000", help="random stars triangulated by earcut")
    parser.add_argument("--fan-sizes", default="1000,10000,100000,1000000", help="fans of random stars")
    parser.add_argument("--memory-child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.memory_child:
        memory_child(args.memory_child[0], int(args.memory_child[1]))
        return
    bench_polygons("earcut fixtures", load_fixtures(), args.repeat, show_rows=True)
    if args.glyphs:
        import glyphs
        font = glyphs.default_font()
        if font is not None:
            polygons = glyphs.glyph_polygons(font)
            polygons = polygons if args.glyphs < 0 else polygons[:args.glyphs]
            named = {f"glyph-{k}": rings for k, rings in enumerate(polygons)}
            print()
            bench_polygons(f"glyphs ({len(named)} polygons)", named, args.repeat, show_rows=False)
        else:
            print("\nglyphs: skipped (needs fontTools and matplotlib)")
    if args.star_sizes:
        bench_growth("star", [int(s) for s in args.star_sizes.split(",")], args.repeat)
    if args.fan_sizes:
        bench_growth("fan", [int(s) for s in args.fan_sizes.split(",")], args.repeat)


if __name__ == "__main__":
    main()
