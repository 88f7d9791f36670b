"""The Python glue of the compiled core (``_core``): array conversion in, typed errors out.

The core works on two kinds of point sets (``csrc/points.hpp``): float64 coordinates in
Shewchuk's safe domain (0 or magnitude in [2^-200, 2^200]), decided entirely in C++ with the GIL
released; and any other exact coordinates, for which Python passes float approximations (for the
spatial grids only), exact ranks of the coordinates (for comparisons) and callbacks answering
orient2d and incircle exactly on point ids. The same C++ code runs on both.

A work function of ``_core`` returns bytes (the result arrays) on success and a tuple
``(status, where, message)`` when the input is not well formed; this module turns those into the
project's errors (the witness search runs here, in Python, only on rejection).
"""
from fractions import Fraction

import numpy as np
from predicates import incircle, orient2d, to_float

from . import _core

# Status codes of csrc/points.hpp.
OK, OVERLAP, CROSSING, ALTERNATION, BASE_WINDING, CALLBACK_ERROR, INTERNAL, TOO_LARGE = range(8)

SAFE_LO = 2.0 ** -200
SAFE_HI = 2.0 ** 200
_FLOAT_MAX = 1.7976931348623157e308


def in_safe_domain(array):
    """True when every value of a float64 array is 0 or has magnitude in [2^-200, 2^200]."""
    magnitude = np.abs(array)
    return bool(np.all((magnitude == 0) | ((magnitude >= SAFE_LO) & (magnitude <= SAFE_HI))))


def float_points(xs, ys):
    """The (n, 2) float64 array of exact coordinate lists when every value is a Python float in
    the safe domain, else None (the exact path)."""
    if not all(type(v) is float for v in xs) or not all(type(v) is float for v in ys):
        return None
    xy = np.empty((len(xs), 2), dtype=np.float64)
    xy[:, 0] = xs
    xy[:, 1] = ys
    return xy if in_safe_domain(xy) else None


def _approx(value):
    """Finite float approximation of an exact number (monotone in the value)."""
    try:
        f = to_float(value)
    except OverflowError:
        f = _FLOAT_MAX if value > 0 else -_FLOAT_MAX
    if f == float("inf"):
        return _FLOAT_MAX
    if f == float("-inf"):
        return -_FLOAT_MAX
    return f


def _ranks(values):
    """Exact rank of each value among the distinct values (Python compares int, float and
    Fraction exactly)."""
    order = {v: k for k, v in enumerate(sorted(set(values)))}
    return [order[v] for v in values]


def exact_arguments(points):
    """(approx, ranks, orient, incircle) for the exact path of the core over `points` (pairs of
    exact Python numbers)."""
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    approx = np.array([[_approx(x), _approx(y)] for x, y in points], dtype=np.float64).reshape(-1, 2)
    ranks = np.column_stack([np.array(_ranks(xs), dtype=np.int64),
                             np.array(_ranks(ys), dtype=np.int64)]).reshape(-1, 2)
    ranks = np.ascontiguousarray(ranks)

    def orient(a, b, c):
        return orient2d(points[a], points[b], points[c])

    def circle(a, b, c, d):
        return incircle(points[a], points[b], points[c], points[d])

    return approx, ranks, orient, circle


def triangles_of(result):
    """The (m, 3) int64 triangles of a successful core call."""
    return np.frombuffer(result, dtype=np.int64).reshape(-1, 3)


def is_failure(result):
    return type(result) is tuple


def triangulate_strict(polygon, area_sign):
    """Run the strict pipeline of the core on a PolygonInput.

    Returns the core's raw result: bytes of triangles (input vertex indices) or a failure tuple.
    `area_sign(xs, ys)` gives a ring's exact area sign for the exact path.
    """
    starts = np.array(polygon.ring_starts, dtype=np.int64)
    outer = np.array(polygon.is_outer, dtype=np.uint8)
    xy = polygon.float_xy()
    if xy is not None:
        return _core.triangulate_f64(xy, starts, outer)
    points = list(zip(polygon.xs, polygon.ys))
    approx, ranks, orient, circle = exact_arguments(points)
    signs = np.array([area_sign(polygon.xs[a:b], polygon.ys[a:b])
                      for a, b in zip(polygon.ring_starts, polygon.ring_starts[1:])], dtype=np.int64)
    return _core.triangulate_exact(approx, ranks, starts, outer, signs, orient, circle)


def boundary_strict(polygon, area_sign):
    """The strict pre-pass alone: loops of input vertex indices, or a failure tuple."""
    starts = np.array(polygon.ring_starts, dtype=np.int64)
    outer = np.array(polygon.is_outer, dtype=np.uint8)
    xy = polygon.float_xy()
    if xy is not None:
        result = _core.boundary_f64(xy, starts, outer)
    else:
        points = list(zip(polygon.xs, polygon.ys))
        approx, ranks, orient, circle = exact_arguments(points)
        signs = np.array([area_sign(polygon.xs[a:b], polygon.ys[a:b])
                          for a, b in zip(polygon.ring_starts, polygon.ring_starts[1:])],
                         dtype=np.int64)
        result = _core.boundary_exact(approx, ranks, starts, outer, signs, orient, circle)
    if len(result) == 3:
        return result
    ids = np.frombuffer(result[0], dtype=np.int64).tolist()
    offsets = np.frombuffer(result[1], dtype=np.int64).tolist()
    return [ids[a:b] for a, b in zip(offsets, offsets[1:])]


def midpoint(p, q):
    return ((Fraction(p[0]) + Fraction(q[0])) / 2, (Fraction(p[1]) + Fraction(q[1])) / 2)


def triangulate_many_f64(coords, ring_offsets, polygon_offsets, threads=1):
    """The strict pipeline on many float64 polygons at once, on `threads` native threads.

    ``coords`` (N, 2) float64, ``ring_offsets`` (R + 1) into coords, ``polygon_offsets`` (P + 1)
    into rings (the layout of ``shapely.to_ragged_array``); the first ring of each polygon is its
    outer ring. Returns ``(triangles, triangle_offsets, status)``: int64 (M, 3) indices local to
    each polygon's own vertex block, int64 (P + 1), int8 (P) with 0 = triangulated and 1 = not
    handled natively (outside the safe domain, not well formed, a crossing of three edges): the
    caller runs ``triangulate`` on those for the exact result or the typed error. Each polygon is
    computed alone by the same code as ``triangulate``, so the result does not depend on the
    thread count.
    """
    coords = np.ascontiguousarray(coords, dtype=np.float64)
    tri, offsets, status = _core.triangulate_many_f64(
        coords, np.ascontiguousarray(ring_offsets, dtype=np.int64),
        np.ascontiguousarray(polygon_offsets, dtype=np.int64), int(threads))
    return (np.frombuffer(tri, dtype=np.int64).reshape(-1, 3), np.frombuffer(offsets, dtype=np.int64),
            np.frombuffer(status, dtype=np.int8))
