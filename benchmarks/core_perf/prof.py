"""One input for profiling the strict pre-pass: python benchmarks/core_perf/prof.py {star100,rain,star1e5} [calls] [what]
what: boundary (default) or triangulate. Run under valgrind --tool=callgrind and read the
inclusive cost of eec::build_boundary (callgrind_annotate --inclusive=yes)."""
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
from bench_triangulate import star_polygon  # noqa: E402

from earclip_exact.triangulator import _core  # noqa: E402

name = sys.argv[1]
calls = int(sys.argv[2]) if len(sys.argv) > 2 else 1
what = sys.argv[3] if len(sys.argv) > 3 else "boundary"
if name.startswith("star"):
    rings = star_polygon(int(float(name[4:])))
else:
    rings = json.loads((Path(__file__).resolve().parent.parent / "tests/data/earcut" / f"{name}.json").read_text())
xy = np.ascontiguousarray(np.array([p for r in rings for p in r], dtype=np.float64).reshape(-1, 2))
starts = np.cumsum([0] + [len(r) for r in rings]).astype(np.int64)
outer = np.array([1] + [0] * (len(rings) - 1), dtype=np.uint8)
fn = _core.boundary_f64 if what == "boundary" else _core.triangulate_f64
for _ in range(calls):
    r = fn(xy, starts, outer)
assert not (type(r) is tuple and len(r) == 3), r
