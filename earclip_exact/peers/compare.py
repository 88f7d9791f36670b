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

from . import adapters

PEERS = ("mapbox_earcut", "earcut-py", "triangle", "shapely", "manifold3d")
TIMEOUT = 60.0  # seconds per peer call


# ---- the worker side: runs in a separate process, prints one JSON line per fixture -------------

ADAPTERS = {"mapbox_earcut": "mapbox_earcut", "earcut-py": "earcut_py", "triangle": "triangle",
            "shapely": "shapely", "manifold3d": "manifold3d"}  # display name -> ``adapters`` name
MODULES = {peer: adapters.MODULES[name] for peer, name in ADAPTERS.items()}


def run_adapter(peer, rings):
    """One peer's answer, as a user would call it (Triangle gets a clean PSLG: see ``adapters``)."""
    options = {"merge_duplicates": True} if peer == "triangle" else {}
    return adapters.run(ADAPTERS[peer], rings, **options)


def worker(peer, paths):
    """Run one peer on each file and print one JSON line per file (the worker process's job)."""
    for path in paths:
        with open(path, encoding="utf-8") as handle:
            rings = json.load(handle)
        started = time.perf_counter()
        try:
            result = run_adapter(peer, rings)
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
    try:
        report = validate(rings, result["triangles"], result.get("vertices"))
    except EarclipError as exc:
        return "unreadable", None, str(exc)
    return "ok", report, ""


def compare(folder, peers=None, timeout=TIMEOUT, verbose=False, out=sys.stdout):
    """Run the peers on the rings files of `folder`; print the table; return the summary dict."""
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
        for path in paths:
            status, report, message = judge(fixtures[path], results[path])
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
