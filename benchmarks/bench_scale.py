"""Scale: CPU time against n, log-log slope, peak memory, and ratios to mapbox_earcut and Triangle.

    python benchmarks/bench_scale.py [--max-n N] [--series star holes comb spiral collinear coast]
                                     [--method auto|earclip|monotone] [--check-max-n N]
                                     [--peer-limit S] [--no-rss]

Inputs are generated with a fixed seed: random star polygons of 10^3 ... --max-n vertices; a
square with 10^2 ... 10^5 small square holes (n = 4h + 4); a long comb and a spiral (few ears);
a square with about n exactly collinear vertices along its edges; and a coastline-like ring, a
noisy fractal circle (radius 1 plus 1/f-spectrum noise over 2^k harmonics at n equally spaced
angles, one inverse FFT, so the ring is simple and star-shaped but rough at every scale).

Times are CPU seconds of this process (time.process_time; the machine is shared, and CPU time
is inflated less than wall time by other load), the median of 3 runs up to 10^4 vertices and one
run above. A peer (mapbox_earcut, Triangle) is skipped at a size where its time at the previous
size, extrapolated with its measured slope (2 when unknown), exceeds --peer-limit seconds
(default 60), and marked as such. Results up to --check-max-n vertices are validated (valid and
conforming) with the independent validator; larger ones by a light edge check (every interior
edge shared by two opposite triangles, every loop edge once).

Memory beyond the input and the output arrays, two ways: tracemalloc's peak of Python and numpy
allocations during a second call (it does not see the compiled core's C++ allocations), less the
output triangle array; and the growth of the maximum resident set size (getrusage ru_maxrss)
across one call in a fresh subprocess that has loaded the input from an .npz file and warmed up
the extension first, less the output array: on Linux the high-water mark is reset just before
the call (writing 5 to /proc/self/clear_refs) and VmHWM minus VmRSS is taken; elsewhere the
ru_maxrss growth (which shows 0 when an earlier peak was higher). It sees every allocation, at
page granularity. Both are given in bytes per input vertex.
"""
import argparse
import math
import statistics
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


def coastline(n, seed=1):
    """A noisy fractal circle of n vertices: r = 1 + noise with amplitude ~ 1/f (fixed seed).

    The noise has harmonics f = 1 ... n/4 with amplitude 1/f and random phases (one inverse
    FFT); the radii are scaled into [0.2, 1], so the ring is simple and star-shaped."""
    rng = np.random.default_rng(seed)
    theta = np.arange(n) * (2 * math.pi / n)
    spectrum = np.zeros(n // 2 + 1, dtype=complex)
    f = np.arange(1, n // 4 + 1)
    spectrum[f] = np.exp(2j * math.pi * rng.uniform(0, 1, len(f))) / f
    r = np.fft.irfft(spectrum, n)
    r = 0.2 + 0.8 * (r - r.min()) / (r.max() - r.min())
    return [np.column_stack([r * np.cos(theta), r * np.sin(theta)])]


def holes_n(n):
    """A square with about n/4 square holes (indexed by vertex count)."""
    return square_with_holes(max(1, n // 4 - 1))


FAMILIES = {
    "star": ("random star polygon", star_polygon),
    "holes": ("square with n/4 - 1 square holes", holes_n),
    "comb": ("comb (n/4 teeth)", comb),
    "spiral": ("thick spiral strip", spiral),
    "collinear": ("square with n/4 collinear vertices a side", collinear_square),
    "coast": ("coastline-like noisy fractal circle", coastline),
}


def cpu_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times)


RSS_CHILD = r"""
import resource, sys, numpy as np
from earclip_exact import triangulate
triangulate([[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]], method=sys.argv[2])
data = np.load(sys.argv[1])
v, ends = data["vertices"], data["ends"]
rings = np.split(v, ends[:-1])


def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) * 1024


try:  # Linux: reset the high-water mark to the current RSS, so the peak is this call's
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")
    base, how = status("VmRSS:"), "hwm"
except OSError:
    base, how = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024, "maxrss"
t = triangulate(rings, method=sys.argv[2])
peak = status("VmHWM:") if how == "hwm" else resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(peak - base - np.asarray(t.triangles).nbytes, how)
"""


def rss_delta(rings, method):
    """Bytes of max-RSS growth across one call in a fresh subprocess, less the output array."""
    import os
    import subprocess
    import tempfile
    arrays = [np.asarray(r, dtype=np.float64) for r in rings]
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "input.npz")
        np.savez(path, vertices=np.vstack(arrays), ends=np.cumsum([len(a) for a in arrays]))
        out = subprocess.run([sys.executable, "-c", RSS_CHILD, path, method], capture_output=True,
                             text=True, timeout=3600)
    if out.returncode:
        return None
    return max(0, int(out.stdout.strip().splitlines()[-1].split()[0]))


class Peer:
    """A peer's runs along one series, skipped once the extrapolated time exceeds the limit."""

    def __init__(self, make_runner, limit):
        self.make_runner, self.limit, self.rows = make_runner, limit, []

    def run(self, rings, n, repeat):
        if self.rows:
            (n1, t1) = self.rows[-1]
            k = (math.log(t1 / self.rows[-2][1]) / math.log(n1 / self.rows[-2][0])
                 if len(self.rows) > 1 and self.rows[-2][1] > 0 and t1 > 0 else 2.0)
            if t1 * (n / n1) ** max(k, 1.0) > self.limit:
                return None
        fn = self.make_runner(rings)
        if fn is None:
            return float("nan")
        t = cpu_time(fn, repeat)
        self.rows.append((n, t))
        return t


def fmt_peer(t, ours):
    if t is None:
        return f"{'skipped (> limit)':>28s}"
    return f"{t:9.4f} s (ours {ours / t:7.3f}x)"


def light_check(rings, tris):
    from bench_methods import Prepared, edges_close_up
    return "edges ok" if edges_close_up(Prepared(rings), np.asarray(tris)) else "EDGES BROKEN"


def slope_of(rows):
    rows = [(n, t) for n, t in rows if t and t > 0]
    if len(rows) < 2:
        return "n/a"
    (n0, t0), (n1, t1) = rows[0], rows[-1]
    return f"{math.log(t1 / t0) / math.log(n1 / n0):.2f}"


def run_series(key, sizes, args):
    label, make = FAMILIES[key]
    print(f"{key}: {label} (method {args.method!r})", flush=True)
    mapbox, tri = Peer(mapbox_runner, args.peer_limit), Peer(triangle_runner, args.peer_limit)
    rows = []
    if key == "holes" and 40004 <= max(sizes):  # the square with 10^4 holes
        sizes = sorted(set(sizes) | {40004})
    for n in sizes:
        rings = make(n)
        count = sum(len(r) for r in rings)
        repeat = 3 if count <= 10000 else 1
        result = triangulate(rings, method=args.method)
        out_bytes = np.asarray(result.triangles).nbytes
        ours = cpu_time(lambda: triangulate(rings, method=args.method), repeat)
        tracemalloc.start()
        triangulate(rings, method=args.method)
        peak = max(0, tracemalloc.get_traced_memory()[1] - out_bytes)
        tracemalloc.stop()
        rss = None if args.no_rss else rss_delta(rings, args.method)
        tm = mapbox.run(rings, count, repeat)
        tt = tri.run(rings, count, repeat)
        if count <= args.check_max_n:
            report = validate(rings, result.triangles)
            check = "valid" if report.valid and report.conforming else "INVALID"
        else:
            check = light_check(rings, result.triangles)
        rows.append((count, ours))
        rss_s = "   n/a" if rss is None else f"{rss / count:6.1f}"
        print(f"  n = {count:8d}  {ours:8.4f} s  mem B/vertex: tracemalloc {peak / count:6.1f} "
              f"rss {rss_s}  mapbox_earcut {fmt_peer(tm, ours)}  Triangle {fmt_peer(tt, ours)}  "
              f"{len(result.triangles)} triangles, {check}", flush=True)
    print(f"  log-log slope {slope_of(rows)} (ours), mapbox_earcut {slope_of(mapbox.rows)}, "
          f"Triangle {slope_of(tri.rows)}", flush=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=1000000)
    parser.add_argument("--series", nargs="*", default=list(FAMILIES), choices=list(FAMILIES))
    parser.add_argument("--method", default="auto", choices=["auto", "earclip", "monotone"])
    parser.add_argument("--check-max-n", type=int, default=100000,
                        help="validate results up to this many vertices (larger: the edge check)")
    parser.add_argument("--peer-limit", type=float, default=60.0,
                        help="skip a peer whose extrapolated time exceeds this (seconds)")
    parser.add_argument("--no-rss", action="store_true", help="skip the subprocess max-RSS measurement")
    args = parser.parse_args(argv)
    sizes = [n for n in (1000, 10000, 100000, 1000000) if n <= args.max_n]
    t0 = time.perf_counter()
    for key in args.series:
        run_series(key, sizes, args)
    print(f"(benchmark ran {time.perf_counter() - t0:.0f} s wall)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
