"""Sum over the earcut fixtures of the per-call time (best of 3 timeit runs) of boundary_f64 from
an old build (argument: its _core .so) and this checkout's, against mapbox_earcut's whole
triangulation, in one run."""
import importlib.util
import json
import sys
import timeit
from pathlib import Path

import mapbox_earcut
import numpy as np

from earclip_exact.triangulator import _core as new

spec = importlib.util.spec_from_file_location("earclip_exact.triangulator._core", sys.argv[1])
old = importlib.util.module_from_spec(spec)
spec.loader.exec_module(old)
tot = {"old": 0.0, "new": 0.0, "mapbox": 0.0}
for path in sorted((Path(__file__).resolve().parent.parent / "tests/data/earcut").glob("*.json")):
    if path.stem == "expected":
        continue
    rings = json.loads(path.read_text())
    xy = np.ascontiguousarray(np.array([p for r in rings for p in r], dtype=np.float64).reshape(-1, 2))
    starts = np.cumsum([0] + [len(r) for r in rings]).astype(np.int64)
    outer = np.array([1] + [0] * (len(rings) - 1), dtype=np.uint8)
    for label, fn in [("old", lambda: old.boundary_f64(xy, starts, outer)),
                      ("new", lambda: new.boundary_f64(xy, starts, outer)),
                      ("mapbox", lambda: mapbox_earcut.triangulate_float64(xy, starts[1:].astype(np.uint32)))]:
        t = timeit.Timer(fn)
        k = max(1, t.autorange()[0] // 4)
        tot[label] += min(t.repeat(3, k)) / k
print({k: f"{v * 1e3:.1f} ms" for k, v in tot.items()},
      f"old/mapbox {tot['old'] / tot['mapbox']:.2f}, new/mapbox {tot['new'] / tot['mapbox']:.2f}")
