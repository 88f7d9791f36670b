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


def run_peer(peer, paths, timeout=TIMEOUT):
    """Results of one peer on every path: a dict path -> result dict (status ok/error/crash/timeout)."""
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
        proc.wait()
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


def compare(folder, peers=None, timeout=TIMEOUT, verbose=False, out=sys.stdout):
    """Run the peers on the rings files of `folder`; print the table; return the summary dict.

    Each peer's results are certified together, in one ``validate_many`` call.
    """
    paths = sorted(os.path.join(folder, name) for name in os.listdir(folder)
                   if name.endswith(".json") and name != "expected.json")
    fixtures = {}
    for path in paths:
        with open(path, encoding="utf-8") as handle:
            fixtures[path] = json.load(handle)
    summary = {}
    for peer in peers or installed_peers():
        results = run_peer(peer, paths, timeout)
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


def print_table(summary, out=sys.stdout):
    """The peer table, in Markdown."""
    print("| peer | fixtures | valid | conforming | invalid | peer error | crash/timeout | defects: results (count) |",
          file=out)
    print("|---|---|---|---|---|---|---|---|", file=out)
    for peer, row in summary.items():
        kinds = ", ".join(f"{kind} {n} ({total})" for kind, (n, total) in sorted(row["kinds"].items()))
        print(f"| {peer} | {row['fixtures']} | {row['valid']} | {row['conforming']} | {row['invalid']} | "
              f"{row['error'] + row['unreadable']} | {row['crash'] + row['timeout']} | {kinds or '-'} |", file=out)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m earclip_exact.peers.compare",
                                     description="Validate the installed peer triangulators on a folder of rings files.")
    parser.add_argument("folder", nargs="?", help="folder of rings JSON files (earcut's fixtures format)")
    parser.add_argument("--peer", action="append", choices=PEERS, help="only this peer (repeatable)")
    parser.add_argument("--timeout", type=float, default=TIMEOUT, help="seconds per peer call (default 60)")
    parser.add_argument("--verbose", "-v", action="store_true", help="one line per peer and fixture")
    parser.add_argument("--worker", nargs="+", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        worker(args.worker[0], args.worker[1:])
        return 0
    if not args.folder or not os.path.isdir(args.folder):
        print(f"compare: {args.folder!r} is not a folder", file=sys.stderr)
        return 2
    compare(args.folder, args.peer, args.timeout, args.verbose)
    return 0


if __name__ == "__main__":
    sys.exit(main())
