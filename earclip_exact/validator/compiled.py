"""The validator's compiled fast path: prove a triangulation valid in near-linear time, or pass.

``certify`` hands flat arrays to the extension ``_vcore`` (C++, ``validator/csrc/certify.hpp``),
which shares only Shewchuk's predicates with the rest of the project. For each polygon it
answers ``PROVEN`` (valid, conforming, no Steiner corner, area deviation 0: checks 1-3 of the
soundness argument in ``validation.py`` hold, 2 by a sweep over the triangle edges) or a reason why
it did not prove it; the exact Python path then decides and explains. It never refutes: a
verdict of invalid, and every defect, always comes from the exact Python path.
"""
import numpy as np

try:
    from . import _vcore
except ImportError:  # not built (a source checkout without `pip install -e .`): the exact path only
    _vcore = None

PROVEN = 0
REASONS = {1: "a coordinate outside the safe domain", 2: "an index out of range",
           3: "a triangle clockwise or degenerate", 4: "a Steiner corner",
           5: "the chain does not cancel by point ids", 6: "two triangle edges touch",
           7: "triangles overlap", 8: "too many points"}


def available():
    """True when the compiled fast path is built."""
    return _vcore is not None


def certify(xy, point_offsets, input_ends, ring_ends, polygon_rings, triangles, triangle_offsets,
            corner_lo, corner_hi):
    """(status, t_junctions, missing); see ``_vcore.certify`` for the layout.

    status: int8 per polygon, 0 = proven valid. t_junctions: (k, 3) int64 rows (polygon, triangle
    edge 3 t + j, input row); missing: (k, 2) int64 rows (polygon, input row), for proven polygons.
    Without the extension every polygon gets status -1 (not proven).
    """
    n = len(point_offsets) - 1
    if _vcore is None:
        return np.full(n, -1, dtype=np.int8), np.zeros((0, 3), np.int64), np.zeros((0, 2), np.int64)
    as64 = lambda a: np.ascontiguousarray(a, dtype=np.int64).reshape(-1)
    status, tj, missing = _vcore.certify(
        np.ascontiguousarray(xy, dtype=np.float64).reshape(-1), as64(point_offsets), as64(input_ends),
        as64(ring_ends), as64(polygon_rings), as64(triangles), as64(triangle_offsets), as64(corner_lo),
        as64(corner_hi))
    return (np.frombuffer(status, dtype=np.int8), np.frombuffer(tj, dtype=np.int64).reshape(-1, 3),
            np.frombuffer(missing, dtype=np.int64).reshape(-1, 2))


def certify_raw(raw):
    """(status, t_junctions, missing) of one read input (validate_input.RawInput, float-exact).

    t_junctions: list of (input row, triangle edge 3 t + j); missing: list of input rows. The
    single-polygon call is kept lean (a few small arrays): small inputs pay little fixed cost.
    """
    if _vcore is None:
        return -1, [], []
    parts = [c.xy for c in raw.rings]
    sizes = [len(a) for a in parts]
    n_input = sum(sizes)
    if raw.extra is not None:
        parts.append(raw.extra.xy)
    xy = np.concatenate(parts) if len(parts) != 1 else parts[0]
    xy = np.ascontiguousarray(xy, dtype=np.float64).reshape(-1)
    rows = len(xy) // 2
    lo, hi = (n_input, rows) if raw.extra is not None else (0, n_input)
    tri = np.ascontiguousarray(raw.triangles, dtype=np.int64).reshape(-1)
    small = np.array([0, rows, n_input, 0, len(sizes), 0, len(tri) // 3, lo, hi], dtype=np.int64)
    status, tj, missing = _vcore.certify(xy, small[0:2], small[2:3], np.cumsum(sizes, dtype=np.int64),
                                         small[3:5], tri, small[5:7], small[7:8], small[8:9])
    if status[0] != PROVEN:
        return status[0], [], []
    tj = np.frombuffer(tj, dtype=np.int64).reshape(-1, 3) if tj else np.zeros((0, 3), dtype=np.int64)
    missing = np.frombuffer(missing, dtype=np.int64).reshape(-1, 2)[:, 1].tolist() if missing else []
    return PROVEN, [(int(r), int(e)) for _, e, r in tj.tolist()], missing
