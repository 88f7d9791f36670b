"""Shared helpers for the benchmarks: fixture loading, median timing, the peers (through
``earclip_exact.peers.adapters``, the adapters compare and fuzz use too)."""
import json
import statistics
import time
from pathlib import Path


FIXTURES = Path(__file__).resolve().parent.parent / "tests" / "data" / "earcut"


def load_fixtures():
    """{name: rings} for every earcut fixture."""
    return {p.stem: json.loads(p.read_text()) for p in sorted(FIXTURES.glob("*.json"))
            if p.stem != "expected"}


def median_time(fn, repeat=5, budget=2.0):
    """Median wall time of fn() over up to `repeat` runs (fewer when one run exceeds the budget)."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
        if sum(times) > budget and len(times) >= 1:
            break
    return statistics.median(times)


def peer_runner(name, rings):
    """A zero-argument callable running peer `name` alone on prepared input, or None if not installed.

    The input conversion of ``earclip_exact.peers.adapters`` happens here, outside the timing.
    """
    from earclip_exact.peers import adapters
    try:
        call, _ = adapters.PREPARE[name](rings)
    except ImportError:
        return None
    return call


def mapbox_runner(rings):
    """A zero-argument callable running mapbox_earcut on rings, or None if not installed."""
    return peer_runner("mapbox_earcut", rings)


def earcut_py_runner(rings):
    """A zero-argument callable running the pure-Python earcut-py port, or None if not installed."""
    return peer_runner("earcut_py", rings)
