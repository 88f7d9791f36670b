"""Wall-clock per call (best of several timeit runs): boundary_f64, triangulate_f64, mapbox_earcut."""
import json
import sys
import timeit
from pathlib import Path

import mapbox_earcut
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
from bench_triangulate import star_polygon  # noqa: E402

from earclip_exact.triangulator import _core  # noqa: E402

for name in sys.argv[1:] or ["star100", "rain"]:
    if name.startswith("star"):
        rings = star_polygon(int(float(name[4:])))
    else:
        rings = json.loads((Path(__file__).resolve().parent.parent / "tests/data/earcut" / f"{name}.json").read_text())
    xy = np.ascontiguousarray(np.array([p for r in rings for p in r], dtype=np.float64).reshape(-1, 2))
    starts = np.cumsum([0] + [len(r) for r in rings]).astype(np.int64)
    outer = np.array([1] + [0] * (len(rings) - 1), dtype=np.uint8)
    ends = starts[1:].astype(np.uint32)
    res = {}
    for label, fn in [("boundary", lambda: _core.boundary_f64(xy, starts, outer)),
                      ("triangulate", lambda: _core.triangulate_f64(xy, starts, outer)),
                      ("mapbox", lambda: mapbox_earcut.triangulate_float64(xy, ends))]:
        t = timeit.Timer(fn)
        k, _ = t.autorange()
        res[label] = min(t.repeat(5, k)) / k
    print(f"{name}: " + ", ".join(f"{k} {v * 1e6:.1f} us" for k, v in res.items())
          + f"; boundary/mapbox {res['boundary'] / res['mapbox']:.2f}, triangulate/mapbox {res['triangulate'] / res['mapbox']:.2f}")
