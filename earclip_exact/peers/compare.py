"""Certify other triangulators: ``python -m earclip_exact.peers.compare FIXTURES_DIR [--verbose]``.

Runs every installed peer (mapbox_earcut, earcut-py, Triangle, shapely's constrained Delaunay,
manifold3d) on every rings file of a folder, validates each result exactly, and prints per peer
how many results are valid and conforming and how many defects of each kind were found.

Each peer runs in a worker process, so that a crash or a hang of a peer is recorded (``crash``,
``timeout``) instead of stopping the comparison; a peer that raises is recorded as ``error``.
"""
import argparse
import json
import os
import queue
import subprocess
import sys
import threading
import time

PEERS = ("mapbox_earcut", "earcut-py", "triangle", "shapely", "manifold3d")
TIMEOUT = 60.0  # seconds per peer call


# ---- the worker side: runs in a separate process, prints one JSON line per fixture -------------

def run_mapbox_earcut(rings):
    import numpy as np
    import mapbox_earcut
    vertices = np.array([p for ring in rings for p in ring], dtype=np.float64).reshape(-1, 2)
    ends = np.cumsum([len(ring) for ring in rings]).astype(np.uint32)
    return {"triangles": mapbox_earcut.triangulate_float64(vertices, ends).reshape(-1, 3).tolist()}


def run_earcut_py(rings):
    import earcut
    flat, holes = [], []
    for k, ring in enumerate(rings):
        if k:
            holes.append(len(flat) // 2)
        for x, y in ring:
            flat.extend((x, y))
    return {"triangles": earcut.earcut(flat, holes or None, 2)}


def run_triangle(rings):
    """Triangle's constrained Delaunay triangulation of the PSLG ('p' only: no quality Steiner points).

    Triangle wants a clean PSLG: vertices equal in both coordinates are merged and zero-length or
    repeated segments dropped here (it crashes on some otherwise). It needs one point inside each
    hole; shapely's point_on_surface of the hole ring gives it. Triangle may add vertices where
    segments cross; those come back as Steiner points.
    """
    import numpy as np
    import triangle
    index, segments, holes = {}, set(), []
    for k, ring in enumerate(rings):
        ids = [index.setdefault((float(x), float(y)), len(index)) for x, y in ring]
        for a, b in zip(ids, ids[1:] + ids[:1]):
            if a != b:
                segments.add((min(a, b), max(a, b)))
        if k and len(ring) >= 3:
            seed = hole_seed(ring)
            if seed is not None:
                holes.append(seed)
    if len(index) < 3 or not segments:
        return {"triangles": []}
    pslg = {"vertices": np.array(list(index), dtype=np.float64),
            "segments": np.array(sorted(segments), dtype=np.int32)}
    if holes:
        pslg["holes"] = np.array(holes, dtype=np.float64)
    out = triangle.triangulate(pslg, "p")
    return {"vertices": out["vertices"].tolist(), "triangles": out.get("triangles", np.zeros((0, 3))).tolist()}


def hole_seed(ring):
    import shapely
    try:
        point = shapely.Polygon(ring).point_on_surface()
    except Exception:  # an invalid hole: leave it unmarked
        return None
    return None if point.is_empty else [point.x, point.y]


def run_shapely(rings):
    import shapely
    polygon = shapely.Polygon(rings[0], rings[1:])
    result = shapely.constrained_delaunay_triangles(polygon)
    triangles = [list(tri.exterior.coords)[:3] for tri in getattr(result, "geoms", [])]
    return {"triangles": triangles if triangles else [], "clockwise_convention": True}


def run_manifold3d(rings):
    """manifold3d.triangulate on the rings without their closing points; indices mapped back."""
    import numpy as np
    import manifold3d
    polys, rows = [], []
    start = 0
    for ring in rings:
        closed = len(ring) > 1 and ring[0] == ring[-1]
        body = ring[:-1] if closed else ring
        polys.append(np.array(body, dtype=np.float64).reshape(-1, 2))
        rows.extend(range(start, start + len(body)))
        start += len(ring)
    tri = np.asarray(manifold3d.triangulate(polys)).reshape(-1, 3)
    rows = np.array(rows, dtype=np.int64)
    return {"triangles": rows[tri].tolist() if len(tri) else []}


RUNNERS = {"mapbox_earcut": run_mapbox_earcut, "earcut-py": run_earcut_py, "triangle": run_triangle,
           "shapely": run_shapely, "manifold3d": run_manifold3d}
MODULES = {"mapbox_earcut": "mapbox_earcut", "earcut-py": "earcut", "triangle": "triangle",
           "shapely": "shapely", "manifold3d": "manifold3d"}


def worker(peer, paths):
    """Run one peer on each file and print one JSON line per file (the worker process's job)."""
    runner = RUNNERS[peer]
    for path in paths:
        with open(path, encoding="utf-8") as handle:
            rings = json.load(handle)
        started = time.perf_counter()
        try:
            result = runner(rings)
            result["status"] = "ok"
        except Exception as exc:  # the peer refused or failed: record it
            result = {"status": "error", "message": f"{type(exc).__name__}: {exc}"[:300]}
        result["seconds"] = time.perf_counter() - started
        result["path"] = path
        sys.stdout.write(json.dumps(result) + "\n")
        sys.stdout.flush()


# ---- the parent side --------------------------------------------------------------------------

def installed_peers():
    """The peers whose module imports, and the shapely version check for constrained_delaunay_triangles."""
    import importlib
    found = []
    for peer in PEERS:
        try:
            module = importlib.import_module(MODULES[peer])
        except Exception:
            continue
        if peer == "shapely" and not hasattr(module, "constrained_delaunay_triangles"):
            continue
        found.append(peer)
    return found


class Progress:
    """Progress of the comparison on standard error: a live line on a terminal, else a line every few seconds."""

    def __init__(self, stream=None, every=5.0):
        self.stream = sys.stderr if stream is None else stream
        self.every = every
        self.live = self.stream.isatty()
        self.last = 0.0

    def update(self, peer, done, total, started, force=False):
        now = time.monotonic()
        if not (force or self.live or now - self.last >= self.every):
            return
        self.last = now
        line = f"compare: {peer}: {done}/{total} fixtures, {now - started:.0f} s"
        self.stream.write(("\r" + line + " " * 4 + ("\n" if force else "")) if self.live else line + "\n")
        self.stream.flush()


def run_peer(peer, paths, timeout=TIMEOUT, progress=None):
    """Results of one peer on every path: a dict path -> result dict (status ok/error/crash/timeout)."""
    started = time.monotonic()
    results, todo = {}, list(paths)
    while todo:
        proc = subprocess.Popen([sys.executable, "-m", "earclip_exact.peers.compare", "--worker", peer] + todo,
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        lines = queue.Queue()
        reader = threading.Thread(target=pump, args=(proc.stdout, lines), daemon=True)
        reader.start()
        while todo:
            try:
                line = lines.get(timeout=timeout)
            except queue.Empty:
                proc.kill()
                results[todo.pop(0)] = {"status": "timeout", "message": f"no answer in {timeout:g} s"}
                break
            if line is None:  # the worker died on todo[0]
                proc.wait()
                results[todo.pop(0)] = {"status": "crash", "message": f"exit code {proc.returncode}"}
                break
            result = json.loads(line)
            results[result["path"]] = result
            todo.remove(result["path"])
            if progress is not None:
                progress.update(peer, len(results), len(paths), started)
        proc.wait()
    if progress is not None:
        progress.update(peer, len(results), len(paths), started, force=True)
    return results


def pump(stream, lines):
    for line in stream:
        lines.put(line)
    lines.put(None)


def judge(rings, result):
    """Validate one peer result; return (status, report or None, message)."""
    from ..errors import EarclipError
    from ..validator.validation import validate
    if result["status"] != "ok":
        return result["status"], None, result.get("message", "")
    triangles = result["triangles"]
    if result.get("clockwise_convention"):
        triangles = [counter_clockwise(tri) for tri in triangles]
    try:
        report = validate(rings, triangles, result.get("vertices"))
    except EarclipError as exc:
        return "unreadable", None, str(exc)
    return "ok", report, ""


def counter_clockwise(tri):
    """The coordinate triple in counter-clockwise order (exact orient2d); a peer's orientation convention."""
    from predicates import orient2d
    return tri[::-1] if orient2d(*tri) < 0 else tri


def compare(folder, peers=None, timeout=TIMEOUT, verbose=False, out=None, progress=None):
    """Run the peers on the rings files of `folder`; print the table; return the summary dict.

    ``progress`` (a ``Progress``, default: none) reports each peer's advance on standard error;
    the table goes to ``out`` (standard output by default). Each peer's results are certified
    together, in one ``validate_many`` call.
    """
    out = sys.stdout if out is None else out
    paths = sorted(os.path.join(folder, name) for name in os.listdir(folder)
                   if name.endswith(".json") and name != "expected.json")
    fixtures = {}
    for path in paths:
        with open(path, encoding="utf-8") as handle:
            fixtures[path] = json.load(handle)
    summary = {}
    for peer in peers or installed_peers():
        results = run_peer(peer, paths, timeout, progress)
        row = {"fixtures": len(paths), "valid": 0, "conforming": 0, "invalid": 0, "error": 0,
               "crash": 0, "timeout": 0, "unreadable": 0, "kinds": {}, "seconds": 0.0}
        judged = judge_all([fixtures[p] for p in paths], [results[p] for p in paths])
        for path, (status, report, message) in zip(paths, judged):
            row["seconds"] += results[path].get("seconds", 0.0)
            if report is None:
                row[status] += 1
                detail = f"{status}: {message}"
            else:
                row["valid" if report.valid else "invalid"] += 1
                row["conforming"] += report.conforming
                for kind, n in report.counts().items():
                    results_with, total = row["kinds"].get(kind, (0, 0))
                    row["kinds"][kind] = (results_with + 1, total + n)
                detail = ("valid" + ("" if report.conforming else ", not conforming")
                          if report.valid else "INVALID") + (f" {report.counts()}" if report.counts() else "")
            if verbose:
                print(f"  {peer:14s} {os.path.basename(path):28s} {detail}", file=out)
        summary[peer] = row
    print_table(summary, out)
    return summary


def judge_all(polygons, results):
    """``judge`` on every (rings, result) pair, the readable ones certified in one validate_many call."""
    from ..errors import EarclipError
    from ..validator.many import batch_columns, validate_many
    judged, triangulations = [], []
    for rings, result in zip(polygons, results):
        if result["status"] != "ok":
            judged.append((result["status"], None, result.get("message", "")))
            triangulations.append(None)
            continue
        triangles = result["triangles"]
        if result.get("clockwise_convention"):
            triangles = [counter_clockwise(tri) for tri in triangles]
        try:  # an unreadable result is judged alone, so that it cannot spoil the others
            batch_columns([rings], [(triangles, result.get("vertices"))])
        except EarclipError as exc:
            judged.append(("unreadable", None, str(exc)))
            triangulations.append(None)
            continue
        judged.append(None)
        triangulations.append((triangles, result.get("vertices")))
    chosen = [k for k, t in enumerate(triangulations) if t is not None]
    try:
        columns = batch_columns([polygons[k] for k in chosen], [triangulations[k] for k in chosen])
        reports = validate_many([polygons[k] for k in chosen], *columns)
    except EarclipError:  # some polygon is unusable as a whole: judge one by one
        for k in chosen:
            judged[k] = judge(polygons[k], results[k])
        return judged
    for k, report in zip(chosen, reports):
        judged[k] = ("ok", report, "")
    return judged


def print_table(summary, out=None):
    """The peer table, in Markdown (to standard output by default)."""
    out = sys.stdout if out is None else out
    print("| peer | fixtures | valid | conforming | invalid | peer error | crash/timeout | defects: results (count) |",
          file=out)
    print("|---|---|---|---|---|---|---|---|", file=out)
    for peer, row in summary.items():
        kinds = ", ".join(f"{kind} {n} ({total})" for kind, (n, total) in sorted(row["kinds"].items()))
        print(f"| {peer} | {row['fixtures']} | {row['valid']} | {row['conforming']} | {row['invalid']} | "
              f"{row['error'] + row['unreadable']} | {row['crash'] + row['timeout']} | {kinds or '-'} |", file=out)


EXIT_CODES = ("exit codes: 0 the table was printed (whatever the peers got wrong), 2 usage error: "
              "not a folder, no rings files in it, or no peer installed")


def main(argv=None):
    """Run the comparison command line; return the exit code."""
    parser = argparse.ArgumentParser(
        prog="python -m earclip_exact.peers.compare", epilog=EXIT_CODES,
        description="Run every installed peer triangulator (" + ", ".join(PEERS) + ") on a folder of "
                    "rings files, each peer in a worker process (a crash or a hang is recorded), "
                    "validate every result exactly and print a Markdown table per peer. The peers "
                    "come from the peers extra: pip install 'earclip-exact[peers]'. Progress goes "
                    "to standard error.")
    parser.add_argument("folder", nargs="?",
                        help="folder of rings JSON files (earcut's fixtures format: a list of rings of [x, y]), "
                             "e.g. tests/data/earcut")
    parser.add_argument("--peer", action="append", choices=PEERS,
                        help="only this peer (repeatable; default: every installed one)")
    parser.add_argument("--timeout", type=float, default=TIMEOUT,
                        help=f"seconds one peer call may take before it is recorded as a timeout (default {TIMEOUT:g})")
    parser.add_argument("--verbose", "-v", action="store_true", help="one line per peer and fixture")
    parser.add_argument("--worker", nargs="+", help=argparse.SUPPRESS)
    try:
        args = parser.parse_args(argv)
    except SystemExit as stop:
        return 0 if stop.code in (0, None) else 2
    if args.worker:
        worker(args.worker[0], args.worker[1:])
        return 0
    if not args.folder or not os.path.isdir(args.folder):
        print(f"compare: {args.folder!r} is not a folder", file=sys.stderr)
        return 2
    if not any(name.endswith(".json") and name != "expected.json" for name in os.listdir(args.folder)):
        print(f"compare: no rings .json files in {args.folder!r}", file=sys.stderr)
        return 2
    installed = installed_peers()
    missing = [peer for peer in args.peer or () if peer not in installed]
    if missing or not installed:
        what = (f"{', '.join(missing)} not installed" if missing else
                f"no peer installed (looked for {', '.join(PEERS)})")
        print(f"compare: {what}: pip install 'earclip-exact[peers]'", file=sys.stderr)
        return 2
    peers = args.peer or installed
    print(f"compare: {', '.join(peers)} on {args.folder}", file=sys.stderr)
    compare(args.folder, peers, args.timeout, args.verbose, progress=Progress())
    return 0


if __name__ == "__main__":
    sys.exit(main())
