"""``earclip-exact triangulate-many IN OUT``: every polygon of a GeoJSON or GeoParquet file.

Reads GeoJSON FeatureCollections, GeoJSON lines and GeoParquet; writes GeoParquet, GeoJSON
lines, GeoJSON or ``.npz`` (by OUT's suffix). Each row keeps its attributes and gets the
triangles of its polygon (a MultiPolygon), a status (ok, rejected, input_error, missing) and the
error message. Chunks of polygons run through ``triangulate_many`` here (``--threads``) or, with
``--scheduler ADDRESS`` or ``--workers N``, as Dask tasks on a cluster, a bounded number at a time,
written in input order. Exit 0 when the run finished, rejected polygons included (their statuses
are in the output); 2 for unusable input or options.
"""
import argparse
import sys
import time

from ..fill_rules import FILL_RULES
from ..batch import triangulate_many
from ..errors import InputError


EXIT_CODES = """exit codes:
  0  the run finished (rejected polygons included: their statuses are in OUT)
  2  unusable input or options: unreadable IN, an unknown suffix, a bad option
  3  an internal error: a bug, please report it with the input"""


def add_parser(subparsers):
    p = subparsers.add_parser(
        "triangulate-many", help="triangulate every polygon of a GeoJSON / GeoParquet file",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXIT_CODES,
        description="Triangulate every polygon of IN and write its triangles, status and error "
                    "to OUT. IN: GeoJSON FeatureCollection (.geojson, .json), GeoJSON lines "
                    "(.geojsonl, .jsonl, .ndjson, .geojsons) or GeoParquet (.parquet); '-' reads "
                    "GeoJSON from standard input. OUT: GeoParquet (.parquet), GeoJSON lines, "
                    "GeoJSON (.geojson) or .npz (the batch arrays). Exit 0 even when some "
                    "polygons are rejected: their statuses are in the output.")
    p.add_argument("input", metavar="IN", help="the polygons: GeoJSON, GeoJSON lines or GeoParquet; '-' reads GeoJSON from standard input")
    p.add_argument("output", metavar="OUT", help="where to write: .parquet, GeoJSON lines, .geojson or .npz (by suffix)")
    p.add_argument("--threads", type=int, default=1, help="threads (here, or per Dask task)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="run the chunks on the Dask cluster at this address (tcp://host:port)")
    where.add_argument("--workers", type=int, metavar="N",
                       help="run the chunks on a local Dask cluster of N worker processes")
    p.add_argument("--chunk-size", type=int, default=10000, metavar="ROWS",
                   help="polygons a chunk (a Dask task; a GeoParquet row group), default 10000")
    p.add_argument("--fill-rule", choices=FILL_RULES,
                   help="take the rings as given and fill by this rule (crossings allowed)")
    p.add_argument("--refine", action="store_true", help="flip to the constrained Delaunay triangulation")
    p.add_argument("--geometry-collection", action="store_true",
                   help="write each polygon's triangles as a GeometryCollection, not a MultiPolygon")
    p.add_argument("--status-column", default="status", metavar="NAME",
                   help="name of the output column holding each polygon's status (default status)")
    p.add_argument("--error-column", default="error", metavar="NAME",
                   help="name of the output column holding each polygon's error message (default error)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar or lines")
    p.set_defaults(run=run)
    return p


def run(args):
    for name in ("threads", "chunk_size", "workers"):
        value = getattr(args, name)
        if value is not None and value < 1:
            raise InputError(f"--{name.replace('_', '-')} must be at least 1, got {value}")
    try:
        import pyarrow  # noqa: F401
        import shapely  # noqa: F401

        from ..io import geofiles
    except ImportError as exc:
        raise InputError(f"triangulate-many needs the [geo] extra ({exc.name} is missing): "
                         f"pip install 'earclip-exact[geo]'") from None
    options = {"fill_rule": args.fill_rule, "refine": args.refine, "threads": args.threads}
    started = time.perf_counter()
    source = geofiles.open_source(args.input)
    source.check_new_columns(args.status_column, args.error_column)
    if args.status_column == args.error_column:
        raise InputError("--status-column and --error-column must differ")
    sink = geofiles.open_sink(args.output, source.crs, source.geometry_name, args.status_column,
                              args.error_column, args.geometry_collection)
    progress = Progress(source.total, enabled=not args.no_progress)
    tally = Tally()
    try:
        chunks = source.chunks(args.chunk_size)
        if args.scheduler or args.workers:
            results = _on_dask(chunks, options, sink, args)
        else:
            results = (triangulate_chunk(c, options, sink.wants_wkb, args.geometry_collection)
                       for c in chunks)
        for result in results:
            sink.write(result)
            tally.add(result.batch)
            progress.update(len(result.batch))
        sink.close()
    finally:
        progress.close()
    print(tally.summary(time.perf_counter() - started, args.output), file=sys.stderr)
    return 0


def _on_dask(chunks, options, sink, args):
    """Yield the chunks' results in order, with at most two tasks a worker in flight."""
    try:
        from ..dask import connect
    except ImportError:
        raise InputError("--scheduler / --workers need the [dask] extra: "
                         "pip install 'earclip-exact[dask]'") from None
    from collections import deque

    try:
        context = connect(args.scheduler, args.workers)
        client = context.__enter__()
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError(f"cannot reach the Dask scheduler ({exc})",
                         where=args.scheduler or "local cluster") from None
    try:
        window = 2 * max(1, len(client.scheduler_info().get("workers", {})) or args.workers or 1)
        pending = deque()
        for chunk in chunks:
            pending.append(client.submit(triangulate_chunk, chunk, options, sink.wants_wkb,
                                         args.geometry_collection, pure=False))
            if len(pending) >= window:
                yield pending.popleft().result()
        while pending:
            yield pending.popleft().result()
    finally:
        context.__exit__(None, None, None)


def triangulate_chunk(chunk, options, want_wkb=False, geometry_collection=False):
    """Triangulate one chunk of a file (here or on a Dask worker): its ``ChunkResult``."""
    from ..io.geofiles import ChunkResult
    if chunk.wkb is not None:
        import shapely
        polygons = shapely.from_wkb(chunk.wkb, on_invalid="ignore")
    else:
        polygons = chunk.geometries
    batch = triangulate_many(polygons, **options)
    wkb = None
    if want_wkb:
        import shapely
        wkb = shapely.to_wkb(batch.to_shapely(geometry_collection))
    return ChunkResult(chunk.attributes, batch, batch.status_labels(), batch.error_messages(), wkb)


class Tally:
    """Polygons, triangles and statuses of the whole run."""

    def __init__(self):
        self.counts = {"ok": 0, "rejected": 0, "input_error": 0, "missing": 0}
        self.triangles = 0

    def add(self, batch):
        for name, count in batch.counts().items():
            self.counts[name] += count
        self.triangles += len(batch.triangles)

    def summary(self, seconds, output):
        polygons = sum(self.counts.values())
        rate = f", {polygons / seconds:,.0f} polygons/s" if seconds > 0 and polygons else ""
        c = self.counts
        return (f"{polygons} polygons: {c['ok']} triangulated, {c['rejected']} rejected, "
                f"{c['input_error']} input errors, {c['missing']} missing; {self.triangles} "
                f"triangles; {seconds:.2f} s{rate}; written to {output}")


class Progress:
    """A tqdm bar on a terminal when tqdm is installed; else a plain line now and then."""

    def __init__(self, total, enabled=True):
        self.total, self.done, self.bar, self.enabled = total, 0, None, enabled
        self.last = 0.0
        if enabled and sys.stderr.isatty():
            try:
                from tqdm import tqdm
                self.bar = tqdm(total=total, unit=" polygons", file=sys.stderr, dynamic_ncols=True)
            except ImportError:
                pass

    def update(self, count):
        self.done += count
        if self.bar is not None:
            self.bar.update(count)
        elif self.enabled and (time.monotonic() - self.last > 5 or self.done == self.total):
            self.last = time.monotonic()
            of = f"/{self.total}" if self.total is not None else ""
            print(f"triangulate-many: {self.done}{of} polygons", file=sys.stderr, flush=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()
