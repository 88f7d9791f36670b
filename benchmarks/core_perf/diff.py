"""Differential test of the compiled strict pre-pass: this checkout's _core against a build of
the start commit's (import by path, default /tmp/old_build). Compares boundary_f64 and
boundary_exact on polygons drawn from fuzz.strategies.cases() (all families, ill_formed too):
loops canonicalised (each rotated to its smallest id, loops sorted), failures compared as
(status, where), an OVERLAP's origins as a set. Usage: python benchmarks/core_perf/diff.py [examples] [old_build_dir]"""
import importlib.util
import sys

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from earclip_exact.triangulator import _core as new_core
from earclip_exact.triangulator import core
from earclip_exact.triangulator.boundary import ring_area_sign
from earclip_exact.triangulator.inputs import read_polygon
from fuzz.strategies import ALL_FAMILIES, cases

EXAMPLES = int(sys.argv[1]) if len(sys.argv) > 1 else 3000
OLD = sys.argv[2] if len(sys.argv) > 2 else "/tmp/old_build"


def load_old():
    path = f"{OLD}/earclip_exact/triangulator/_core.cpython-311-x86_64-linux-gnu.so"
    spec = importlib.util.spec_from_file_location("earclip_exact.triangulator._core", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


old_core = load_old()
assert old_core.__file__ != new_core.__file__


def canonical(result):
    if type(result) is tuple and len(result) == 3:
        where = tuple(result[1])
        if result[0] == core.OVERLAP:  # the origins of the overlapping pieces, as a set (the glue sorts them)
            where = where[:2] + tuple(sorted(where[2:]))
        return ("fail", result[0], where)
    ids = np.frombuffer(result[0], dtype=np.int64).tolist()
    offsets = np.frombuffer(result[1], dtype=np.int64).tolist()
    loops = []
    for a, b in zip(offsets, offsets[1:]):
        loop = ids[a:b]
        k = loop.index(min(loop))
        loops.append(tuple(loop[k:] + loop[:k]))
    return ("ok", tuple(sorted(loops)))


def run_both(mod, polygon, exact_args):
    starts = np.array(polygon.ring_starts, dtype=np.int64)
    outer = np.array(polygon.is_outer, dtype=np.uint8)
    out = []
    xy = polygon.float_xy()
    if xy is not None and core.in_safe_domain(xy):
        out.append(canonical(mod.boundary_f64(xy, starts, outer)))
    approx, ranks, orient, circle, signs = exact_args
    out.append(canonical(mod.boundary_exact(approx, ranks, starts, outer, signs, orient, circle)))
    return out


stats = {"n": 0, "fail": 0, "diff": 0}
diffs = []


@settings(max_examples=EXAMPLES, deadline=None, database=None,
          suppress_health_check=list(HealthCheck))
@given(cases(ALL_FAMILIES))
def check(case):
    name, rings = case
    polygon = read_polygon(rings)
    points = list(zip(polygon.xs, polygon.ys))
    approx, ranks, orient, circle = core.exact_arguments(points)
    signs = np.array([ring_area_sign(polygon.xs[a:b], polygon.ys[a:b])
                      for a, b in zip(polygon.ring_starts, polygon.ring_starts[1:])], dtype=np.int64)
    args = (approx, ranks, orient, circle, signs)
    a = run_both(old_core, polygon, args)
    b = run_both(new_core, polygon, args)
    stats["n"] += 1
    stats["fail"] += a[-1][0] == "fail"
    if a != b:
        stats["diff"] += 1
        diffs.append((name, rings, a, b))


check()
print(stats)
for name, rings, a, b in diffs[:5]:
    print(name, rings, "\n old", a, "\n new", b)
sys.exit(1 if diffs else 0)
