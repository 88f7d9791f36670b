"""Methods compared: ear clipping, the monotone sweep and auto, with and without refine, beside
mapbox_earcut and Triangle, on the same inputs, judged by the exact validator.

    python benchmarks/bench_compare_methods.py [--quick] [--max-n N] [--families ...]
                                               [--glyph-step K] [--check-max-n N]

Configurations: ``triangulate(rings, method=m)`` and ``triangulate(rings, method=m,
refine=True)`` for m in earclip, monotone, auto; ``mapbox_earcut.triangulate_float64``
(ear clipping in C++); Triangle (``triangle.triangulate(..., "p")``: Shewchuk's constrained
Delaunay triangulation of the segments, no quality switch, so no new vertices on well-formed
input; its hole points are the centroids of the largest triangle of each hole ring, found
untimed by earclip_exact).

Families: the 59 earcut fixtures; DejaVu Sans glyph polygons (bench_glyphs.py's reader; every
--glyph-step-th polygon, default 4, 1 = all); random stars, combs, spirals, squares with n/4 - 1
holes and the coastline-like fractal circle (bench_scale.py's generators) at 10^3 ... --max-n
vertices. Per configuration and row: CPU time (time.process_time, one call a polygon, summed
over the family's polygons; the median of 3 such runs up to 10^4 vertices a row); triangle
count; minimum angle; share of the 3m angles under 10 degrees; total edge length (each edge
once), all from ``earclip_exact.quality_report`` (floats, reporting only); and how many results
failed (an exception) or were not valid and conforming by ``earclip_exact.validate`` (up to
--check-max-n vertices; larger results are counted only). Triangle runs in a child process (it
can crash the interpreter on some degenerate fixtures); a crash, or more than 30 s on one polygon, is
counted as a failure and the child restarted after that polygon.

--quick: glyph step 20, sizes 10^3 and 10^4 only, no Triangle crash isolation beyond that.
The machine is shared: compare columns of one run, not runs.
"""
import argparse
import json
import math
import select
import statistics
import subprocess
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

CONFIGS = [(m, r) for m in ("earclip", "monotone", "auto") for r in (False, True)]


def label(cfg):
    return f"{cfg[0]}{'+refine' if cfg[1] else ''}" if isinstance(cfg, tuple) else cfg


def families(args):
    from bench_scale import FAMILIES as SCALE
    from common import load_fixtures
    sizes = [n for n in (1000, 10000, 100000, 1000000) if n <= args.max_n]
    out = []
    if "fixtures" in args.families:
        out.append(("earcut fixtures (59)", list(load_fixtures().values())))
    if "glyphs" in args.families:
        from bench_glyphs import default_font, glyph_polygons
        polys, _ = glyph_polygons(default_font(), 4)
        polys = polys[::args.glyph_step]
        out.append((f"DejaVu Sans glyphs ({len(polys)} polygons, every {args.glyph_step}th)", polys))
    for key in ("star", "comb", "spiral", "holes", "coast"):
        if key in args.families:
            for n in sizes:
                out.append((f"{SCALE[key][0]}, n = {n}", [SCALE[key][1](n)]))
    return out


def to_arrays(rings):
    arrays = [np.asarray(r, dtype=np.float64).reshape(-1, 2) for r in rings]
    return arrays, np.vstack(arrays), np.cumsum([len(a) for a in arrays]).astype(np.uint32)


def hole_points(rings):
    from earclip_exact import triangulate
    pts = []
    for r in rings[1:]:
        t = triangulate([r])
        v = np.asarray(t.vertices, dtype=float)
        tri = np.asarray(t.triangles).reshape(-1, 3)
        c = v[tri]
        d1, d2 = c[:, 1] - c[:, 0], c[:, 2] - c[:, 0]
        area = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
        pts.append(c[int(np.argmax(area))].mean(axis=0))
    return pts


TRIANGLE_TIMEOUT = 30.0  # seconds a polygon before Triangle counts as failed

TRIANGLE_CHILD = r"""
import json, sys, time, numpy as np, triangle
for line in sys.stdin:
    job = json.loads(line)
    data = {"vertices": np.array(job["v"], dtype=float), "segments": np.array(job["s"], dtype=np.int32)}
    if job["h"]:
        data["holes"] = np.array(job["h"], dtype=float)
    times = []
    for _ in range(job["repeat"]):
        t0 = time.process_time()
        out = triangle.triangulate(data, "p")
        times.append(time.process_time() - t0)
    print(json.dumps({"t": sorted(times)[len(times) // 2], "v": out["vertices"].tolist(),
                      "tri": out.get("triangles", np.zeros((0, 3), int)).tolist()}), flush=True)
"""


def triangle_jobs(polys, repeat):
    jobs = []
    for rings in polys:
        arrays, v, ends = to_arrays(rings)
        # Triangle crashes on repeated vertices: merge exactly equal points, drop the segments
        # that become zero-length or repeated.
        unique, inverse = np.unique(v, axis=0, return_inverse=True)
        inverse = inverse.ravel()
        seg, start, seen = [], 0, set()
        for a in arrays:
            k = len(a)
            for i in range(k):
                p, q = int(inverse[start + i]), int(inverse[start + (i + 1) % k])
                if p != q and (min(p, q), max(p, q)) not in seen:
                    seen.add((min(p, q), max(p, q)))
                    seg.append((p, q))
            start += k
        v = unique
        try:
            holes = [list(map(float, p)) for p in hole_points(rings)]
        except Exception:  # noqa: BLE001  (a hole ours rejects: Triangle gets no hole point)
            holes = []
        jobs.append({"v": v.tolist(), "s": seg, "h": holes, "repeat": repeat})
    return jobs


def run_triangle(polys, repeat):
    """[(seconds, vertices, triangles) or None] per polygon, each in a child, restarted on crash."""
    jobs = triangle_jobs(polys, repeat)
    results, k = [], 0
    while k < len(jobs):
        proc = subprocess.Popen([sys.executable, "-c", TRIANGLE_CHILD], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, text=True)
        while k < len(jobs):
            proc.stdin.write(json.dumps(jobs[k]) + "\n")
            proc.stdin.flush()
            ready, _, _ = select.select([proc.stdout], [], [], TRIANGLE_TIMEOUT)
            line = proc.stdout.readline() if ready else ""
            if not ready:
                proc.kill()  # Triangle runs for minutes on some degenerate fixtures
            if not line:
                results.append(None)  # crashed on this polygon
                k += 1
                break
            r = json.loads(line)
            results.append((r["t"], np.array(r["v"]).reshape(-1, 2), np.array(r["tri"], dtype=np.int64).reshape(-1, 3)))
            k += 1
        proc.stdin.close()
        proc.wait()
    return results


def cpu(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times)


class Row:
    def __init__(self):
        self.time = self.tris = self.under10 = self.angles = 0
        self.min_angle = math.inf
        self.length = 0.0
        self.failed = self.invalid = 0

    def add(self, seconds, vertices, triangles, rings, check, steiner_ok=False):
        from earclip_exact import quality_report, validate
        self.time += seconds
        q = quality_report(SimpleNamespace(vertices=vertices, triangles=triangles))
        self.tris += q["triangles"]
        if q["triangles"]:
            self.min_angle = min(self.min_angle, q["min_angle"])
            self.under10 += q["angle_histogram"][0]
            self.angles += 3 * q["triangles"]
        self.length += q["total_edge_length"]
        if check:
            rep = validate(rings, np.asarray(triangles).tolist(), np.asarray(vertices).tolist()
                           if steiner_ok else None)
            if not (rep.valid and rep.conforming):
                self.invalid += 1

    def cells(self):
        share = 100.0 * self.under10 / self.angles if self.angles else float("nan")
        bad = f"{self.failed}/{self.invalid}"
        return (f"{self.time * 1e3:10.2f} ms {self.tris:9d} {self.min_angle:8.3f} {share:7.2f}% "
                f"{self.length:13.6g} {bad:>7s}")


def run_family(name, polys, args):
    import mapbox_earcut

    from earclip_exact import triangulate
    n = sum(sum(len(r) for r in rings) for rings in polys)
    repeat = 3 if max(sum(len(r) for r in rings) for rings in polys) <= 10000 and len(polys) < 100 else 1
    check = max(sum(len(r) for r in rings) for rings in polys) <= args.check_max_n
    prepared = [(rings,) + to_arrays(rings) for rings in polys]
    rows = {}
    for cfg in CONFIGS:
        row = rows[label(cfg)] = Row()
        for rings, arrays, v, ends in prepared:
            try:
                t = triangulate(arrays, method=cfg[0], refine=cfg[1])
            except Exception:  # noqa: BLE001
                row.failed += 1
                continue
            s = cpu(lambda: triangulate(arrays, method=cfg[0], refine=cfg[1]), repeat)
            row.add(s, np.asarray(t.vertices, dtype=float), t.triangles, rings, check)
    row = rows["mapbox_earcut"] = Row()
    for rings, arrays, v, ends in prepared:
        try:
            tri = np.asarray(mapbox_earcut.triangulate_float64(v, ends), dtype=np.int64).reshape(-1, 3)
        except Exception:  # noqa: BLE001
            row.failed += 1
            continue
        s = cpu(lambda: mapbox_earcut.triangulate_float64(v, ends), repeat)
        row.add(s, v, tri, rings, check)
    if not args.no_triangle:
        row = rows["Triangle (p)"] = Row()
        for rings, res in zip(polys, run_triangle(polys, repeat)):
            if res is None:
                row.failed += 1
                continue
            row.add(res[0], res[1], res[2], rings, check, steiner_ok=True)
    print(f"\n{name}: {len(polys)} polygon(s), {n} vertices"
          f"{'' if check else ' (not validated: above --check-max-n)'}", flush=True)
    print(f"  {'configuration':16s} {'CPU time':>13s} {'triangles':>9s} {'min ang':>8s} "
          f"{'<10 deg':>8s} {'edge length':>13s} {'fail/inv':>7s}")
    for key, r in rows.items():
        print(f"  {key:16s} {r.cells()}", flush=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="glyph step 20, sizes to 10^4")
    parser.add_argument("--max-n", type=int, default=100000)
    parser.add_argument("--families", nargs="*",
                        default=["fixtures", "glyphs", "star", "comb", "spiral", "holes", "coast"])
    parser.add_argument("--glyph-step", type=int, default=4)
    parser.add_argument("--check-max-n", type=int, default=20000)
    parser.add_argument("--no-triangle", action="store_true", help="leave Triangle out")
    args = parser.parse_args(argv)
    if args.quick:
        args.glyph_step, args.max_n = max(args.glyph_step, 20), min(args.max_n, 10000)
    t0 = time.perf_counter()
    print("CPU times; fail/inv = results that raised / that the validator rejects. Shared machine.")
    for name, polys in families(args):
        run_family(name, polys, args)
    print(f"(benchmark ran {time.perf_counter() - t0:.0f} s wall)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
