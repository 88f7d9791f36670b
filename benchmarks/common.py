"""Shared helpers for the benchmarks: fixture loading, median timing, peer adapters."""
import json
import statistics
import time
from pathlib import Path

import numpy as np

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


def flat_input(rings):
    """earcut's flat coordinates and hole indices."""
    flat, holes, count = [], [], 0
    for k, ring in enumerate(rings):
        if k:
            holes.append(count)
        for x, y in ring:
            flat.extend((x, y))
        count += len(ring)
    return flat, holes


def mapbox_runner(rings):
    """A zero-argument callable running mapbox_earcut on rings, or None if not installed."""
    try:
        import mapbox_earcut
    except ImportError:
        return None
    verts = np.array([p for r in rings for p in r], dtype=np.float64).reshape(-1, 2)
    ends = np.cumsum([len(r) for r in rings]).astype(np.uint32)
    return lambda: mapbox_earcut.triangulate_float64(verts, ends)


def earcut_py_runner(rings):
    """A zero-argument callable running the pure-Python earcut-py port, or None if not installed."""
    try:
        from earcut import earcut as earcut_py
    except ImportError:
        return None
    flat, holes = flat_input(rings)
    return lambda: earcut_py(flat, holes, 2)
