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
    try:
        report = validate(rings, result["triangles"], result.get("vertices"))
    except EarclipError as exc:
        return "unreadable", None, str(exc)
    return "ok", report, ""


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
        triangles = result["triangles"]  # the adapters give counter-clockwise triangles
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
