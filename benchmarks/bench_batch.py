"""Batch throughput: polygons per second of triangulate_many against its peers, in one run.

Inputs: a generated city of building footprints (``fuzz.city``, fixed seed: rectangles, L and U
shapes, courtyards as holes, shared walls, collinear points along walls, a few bow-ties) and
every glyph of a font (DejaVuSans: Debian's fonts-dejavu-core or matplotlib's copy; one polygon
per outer contour with its holes). Measured on the same polygons in the same run:

- ``triangulate_many`` on the numpy array of shapely geometries, 1 and 2 threads;
- mapbox_earcut called in a Python loop (ragged slices in, indices out);
- ``shapely.constrained_delaunay_triangles`` on the same array;
- the city through Dask, 1 and 2 worker processes on a local cluster, GeoParquet in and out
  (``dask_geopandas.read_parquet`` -> ``earclip_exact.dask.triangulate`` -> ``to_parquet``),
  with each worker's peak resident memory against the size of a partition.

Checks (never asserted, reported): threads=2 and Dask give exactly the 1-thread result; a
random sample equals per-polygon ``triangulate`` and is valid and conforming by the validator;
the same sample of mapbox_earcut's output judged by the validator, for comparison.

    python benchmarks/bench_batch.py                      # 10^5 footprints
    python benchmarks/bench_batch.py --count 1000000      # the README's report
    python benchmarks/bench_batch.py --count 20000 --no-glyphs --workers 1 2
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter,
                                epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("--count", type=int, default=100000, help="building footprints (default 10^5)")
    p.add_argument("--seed", type=int, default=0, help="city seed (default 0)")
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2], help="thread counts (1 2)")
    p.add_argument("--workers", type=int, nargs="*", default=[1, 2],
                   help="Dask worker processes (1 2); none to skip Dask")
    p.add_argument("--partition", type=int, default=12500,
                   help="GeoParquet row group / Dask partition, in polygons (default 12500)")
    p.add_argument("--font", default=None, help="a TrueType font (default DejaVuSans.ttf)")
    p.add_argument("--glyph-limit", type=int, default=None, help="at most this many glyph polygons")
    p.add_argument("--no-glyphs", action="store_true", help="the city only")
    p.add_argument("--sample", type=int, default=500,
                   help="polygons checked against per-polygon triangulate and the validator")
    return p.parse_args(argv)


def timed(fn):
    start = time.perf_counter()
    value = fn()
    return time.perf_counter() - start, value


def ragged_of(geometries):
    import shapely
    _, coords, (ring_offsets, polygon_offsets) = shapely.to_ragged_array(geometries)
    return coords, ring_offsets.astype(np.int64), polygon_offsets.astype(np.int64)


def mapbox_loop(coords, ring_offsets, polygon_offsets):
    """mapbox_earcut on each polygon, in a Python loop; returns the list of index arrays."""
    import mapbox_earcut
    out = []
    for p in range(len(polygon_offsets) - 1):
        r0, r1 = polygon_offsets[p], polygon_offsets[p + 1]
        first = ring_offsets[r0]
        ends = (ring_offsets[r0 + 1:r1 + 1] - first).astype(np.uint32)
        out.append(mapbox_earcut.triangulate_float64(coords[first:ring_offsets[r1]], ends))
    return out


def same_batches(a, b):
    return all(np.array_equal(getattr(a, k), getattr(b, k)) for k in
               ("vertices", "triangles", "vertex_offsets", "triangle_offsets", "status", "n_input")) \
        and {i: str(e) for i, e in a.errors.items()} == {i: str(e) for i, e in b.errors.items()}


def check_sample(geometries, batch, mapbox, sample, seed):
    """Differences from per-polygon triangulate; valid+conforming counts for us and mapbox."""
    from earclip_exact import triangulate
    from earclip_exact.errors import InputError, InvalidPolygonError
    from earclip_exact.validator import validate
    rng = np.random.default_rng(seed)
    picks = rng.choice(len(geometries), size=min(sample, len(geometries)), replace=False)
    differences = ours_good = theirs_good = judged = 0
    for i in picks.tolist():
        g = geometries[i]
        rings = [list(g.exterior.coords)] + [list(r.coords) for r in g.interiors]
        try:
            want = triangulate(g)
        except (InvalidPolygonError, InputError) as exc:
            got = batch[i]
            differences += not (type(got) is type(exc) and str(got) == str(exc))
            continue
        got = batch[i]
        differences += not (np.array_equal(got.triangles, want.triangles)
                            and np.array_equal(got.vertices, want.vertices))
        judged += 1
        report = validate(rings, got.triangles)
        ours_good += report.valid and report.conforming
        if mapbox is not None:
            report = validate(rings, np.asarray(mapbox[i], dtype=np.int64).reshape(-1, 3))
            theirs_good += report.valid and report.conforming
    return differences, judged, ours_good, theirs_good


def start_rss_sampler(dask_worker):
    """On a worker: sample its resident memory every 20 ms; return the current RSS in MB."""
    import threading

    import psutil
    process = psutil.Process()
    dask_worker.earclip_peak_rss = process.memory_info().rss

    def sample():
        while not getattr(dask_worker, "earclip_stop", False):
            dask_worker.earclip_peak_rss = max(dask_worker.earclip_peak_rss, process.memory_info().rss)
            time.sleep(0.02)

    threading.Thread(target=sample, daemon=True).start()
    return dask_worker.earclip_peak_rss / 2 ** 20


def stop_rss_sampler(dask_worker):
    """On a worker: stop sampling; return the peak resident memory seen, in MB."""
    dask_worker.earclip_stop = True
    return dask_worker.earclip_peak_rss / 2 ** 20


def run_dask(geometries, workers, partition, batch):
    """GeoParquet in, triangles out, on a local cluster; (seconds, differences, rss, partition MB)."""
    import dask_geopandas
    import geopandas
    import shapely
    from distributed import Client, LocalCluster

    from earclip_exact.dask import triangulate as dask_triangulate
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as tmp:
        source = os.path.join(tmp, "city.parquet")
        frame = geopandas.GeoDataFrame({"id": np.arange(len(geometries))}, geometry=geometries,
                                       crs="EPSG:25832")
        frame.to_parquet(source, row_group_size=partition)
        want = shapely.to_wkb(batch.to_shapely())
        wkb_in = shapely.to_wkb(geometries[:partition])
        partition_mb = (sum(map(len, wkb_in)) + sum(len(b) for b in want[:partition] if b)) / 2 ** 20
        for count in workers:
            target = os.path.join(tmp, f"out-{count}")
            with LocalCluster(n_workers=count, threads_per_worker=1, processes=True,
                              host="127.0.0.1", dashboard_address=":0") as cluster, \
                    Client(cluster) as client:
                base = client.run(start_rss_sampler)
                lazy = dask_triangulate(dask_geopandas.read_parquet(source, split_row_groups=True))
                seconds, _ = timed(lambda: lazy.to_parquet(target))
                peaks = client.run(stop_rss_sampler)
            got = geopandas.read_parquet(target).sort_values("id")
            differences = int(np.sum(shapely.to_wkb(got.geometry.values) != want))
            rows.append((count, seconds, differences, max(base.values()), max(peaks.values()),
                         partition_mb, lazy.npartitions))
    return rows


def bench(name, geometries, args, table, notes):
    import shapely

    from earclip_exact import triangulate_many
    count = len(geometries)
    print(f"{name}: {count} polygons ...", file=sys.stderr, flush=True)
    results = {}
    for threads in args.threads:
        seconds, batch = timed(lambda: triangulate_many(geometries, threads=threads))
        results[threads] = (seconds, batch)
        print(f"  earclip_exact threads={threads}: {seconds:.2f} s", file=sys.stderr, flush=True)
    base_seconds, base = results[args.threads[0]]
    identical = all(same_batches(base, b) for _, b in results.values())
    try:
        ragged = ragged_of(geometries)
        earcut_seconds, mapbox = timed(lambda: mapbox_loop(*ragged))
    except ImportError:
        earcut_seconds, mapbox = None, None
    cdt_count = count
    try:
        cdt_seconds, _ = timed(lambda: shapely.constrained_delaunay_triangles(geometries))
    except shapely.errors.GEOSException as exc:  # one bad polygon stops shapely's whole call
        valid = geometries[shapely.is_valid(geometries)]
        cdt_count = len(valid)
        cdt_seconds, _ = timed(lambda: shapely.constrained_delaunay_triangles(valid))
        notes.append(f"{name}: shapely.constrained_delaunay_triangles raises on the whole array "
                     f"({exc}); timed on the {cdt_count} polygons shapely.is_valid accepts")
    differences, judged, ours, theirs = check_sample(geometries, base, mapbox, args.sample, args.seed)
    rate = count / base_seconds
    for threads, (seconds, _) in results.items():
        table.append((name, f"earclip_exact, {threads} thread{'s' * (threads > 1)}", count / seconds,
                      seconds, f"{base_seconds / seconds:.2f}x 1 thread"))
    if earcut_seconds is not None:
        table.append((name, "mapbox_earcut, Python loop", count / earcut_seconds, earcut_seconds,
                      f"earclip_exact 1 thread = {rate / (count / earcut_seconds):.2f}x it"))
    table.append((name, "shapely.constrained_delaunay_triangles", cdt_count / cdt_seconds,
                  cdt_seconds, f"earclip_exact 1 thread = {rate / (cdt_count / cdt_seconds):.2f}x it"))
    counts = base.counts()
    notes.append(f"{name}: {counts['ok']} triangulated, {counts['rejected']} rejected, "
                 f"{counts['input_error']} input errors; thread counts give identical results: "
                 f"{identical}; sample of {min(args.sample, count)}: {differences} differences from "
                 f"per-polygon triangulate, {ours}/{judged} valid and conforming"
                 + (f" (mapbox_earcut on the same: {theirs}/{judged})" if mapbox is not None else ""))
    return base


def main(argv=None):
    args = parse_args(argv)
    from earclip_exact.batch import _fallback_many_f64, _many_f64
    from fuzz.city import city_geometries
    compiled = _many_f64() is not _fallback_many_f64
    table, notes = [], []
    seconds, city = timed(lambda: city_geometries(args.count, seed=args.seed))
    print(f"city of {args.count} footprints generated in {seconds:.1f} s", file=sys.stderr)
    batch = bench("city", city, args, table, notes)
    if args.workers:
        for count, seconds, differences, base, peak, partition_mb, parts in run_dask(
                city, args.workers, args.partition, batch):
            one = next((r for r in table if r[1] == "Dask, 1 worker"), None)
            speedup = f"{one[3] / seconds:.2f}x 1 worker" if one else "1 worker"
            table.append(("city", f"Dask, {count} worker{'s' * (count > 1)}", args.count / seconds,
                          seconds, speedup))
            notes.append(f"Dask {count} worker(s), {parts} partitions of {args.partition}: "
                         f"{differences} differences from triangulate_many; worker peak resident "
                         f"memory {peak:.0f} MB ({peak - base:.0f} MB above its {base:.0f} MB at the "
                         f"start) for partitions of about "
                         f"{partition_mb:.1f} MB (input and output WKB)")
    if not args.no_glyphs:
        from glyphs import default_font, glyph_polygons
        font = args.font or default_font()
        if font is None:
            notes.append("glyphs: no font found (install fonts-dejavu-core or matplotlib)")
        else:
            import shapely
            polygons = glyph_polygons(font)[:args.glyph_limit]
            glyphs = np.array([shapely.Polygon(p[0], p[1:]) for p in polygons], dtype=object)
            bench(f"glyphs of {os.path.basename(font)}", glyphs, args, table, notes)
    print(f"\ncompiled batch entry (triangulate_many_f64): {'yes' if compiled else 'no, the pure-Python stand-in'}")
    print("\n| input | triangulator | polygons/s | seconds | ratio |")
    print("|---|---|---:|---:|---|")
    for name, who, rate, seconds, ratio in table:
        print(f"| {name} | {who} | {rate:,.0f} | {seconds:.2f} | {ratio} |")
    print()
    for note in notes:
        print(f"- {note}")


if __name__ == "__main__":
    main()
