"""The Python glue of the compiled core (``_core``): array conversion in, typed errors out.

The core works on two kinds of point sets (``csrc/points.hpp``): float64 coordinates in
Shewchuk's safe domain (0 or magnitude in [2^-200, 2^200]), decided entirely in C++ with the GIL
released; and any other exact coordinates, for which Python passes float approximations (for the
spatial grids only), exact ranks of the coordinates (for comparisons) and callbacks answering
orient2d and incircle exactly on point ids. The same C++ code runs on both.

A work function of ``_core`` returns bytes (the result arrays) on success and a tuple
``(status, where, message)`` when the input is not well formed; this module turns those into the
project's errors (the witness search runs here, in Python, only on rejection). A failure of
``triangulate_loops`` is an ``InternalError`` carrying the input, since the loops handed to the
core are well formed by construction (the boundary pre-pass checked them).
"""
import sys
from fractions import Fraction
from itertools import chain

import numpy as np
from predicates import incircle, orient2d, to_exact, to_float

from ..errors import InputError, InternalError
from . import _core

# Status codes of csrc/points.hpp.
(OK, OVERLAP, CROSSING, ALTERNATION, BASE_WINDING, CALLBACK_ERROR, INTERNAL, TOO_LARGE,
 NOT_A_TRIANGULATION, OUT_OF_DOMAIN) = range(10)

SAFE_LO = 2.0 ** -200
SAFE_HI = 2.0 ** 200
_FLOAT_MAX = sys.float_info.max
_INT_EXACT = 2 ** 53
_STATUS = {1: "OVERLAP", 2: "CROSSING", 3: "ALTERNATION", 4: "BASE_WINDING", 5: "CALLBACK_ERROR",
           6: "INTERNAL", 7: "TOO_LARGE", 8: "NOT_A_TRIANGULATION", 9: "OUT_OF_DOMAIN"}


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


def exact_arguments(points):
    """(approx, ranks, orient, incircle) for the exact path of the core over `points` (pairs of
    exact Python numbers)."""
    approx, ranks = _approximations_and_ranks(points)

    def orient(a, b, c):
        return orient2d(points[a], points[b], points[c])

    def circle(a, b, c, d):
        return incircle(points[a], points[b], points[c], points[d])

    return approx, ranks, orient, circle


METHODS = ("earclip", "monotone", "auto")
_METHOD_CODE = {"earclip": 0, "monotone": 1, "auto": 2}


def loop_method(method):
    """The method that triangulates given loops: "auto" is the monotone sweep (measured faster
    than ear clipping on every benchmark family and size; ARCHITECTURE.md)."""
    return "monotone" if method == "auto" else method


def triangles_of(result):
    """The (m, 3) int64 triangles of a successful core call."""
    return np.frombuffer(result, dtype=np.int64).reshape(-1, 3)


def is_failure(result):
    return type(result) is tuple


def triangulate_strict(polygon, area_sign, method="auto"):
    """Run the strict pipeline of the core on a PolygonInput.

    Returns the core's raw result: bytes of triangles (input vertex indices) or a failure tuple.
    `area_sign(xs, ys)` gives a ring's exact area sign for the exact path; `method` is one of
    ``METHODS``.
    """
    code = _METHOD_CODE[method]
    starts = np.array(polygon.ring_starts, dtype=np.int64)
    outer = np.array(polygon.is_outer, dtype=np.uint8)
    xy = polygon.exact_float_xy()
    if xy is not None:
        result = _core.triangulate_f64(xy, starts, outer, code)  # checks the safe domain itself
        if not (type(result) is tuple and result[0] == OUT_OF_DOMAIN):
            return result
    points = list(zip(polygon.xs, polygon.ys))
    approx, ranks, orient, circle = exact_arguments(points)
    signs = np.array([area_sign(polygon.xs[a:b], polygon.ys[a:b])
                      for a, b in zip(polygon.ring_starts, polygon.ring_starts[1:])], dtype=np.int64)
    return _core.triangulate_exact(approx, ranks, starts, outer, signs, orient, circle, code)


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


def triangulate_many_f64(coords, ring_offsets, polygon_offsets, threads=1, method="auto"):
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
        np.ascontiguousarray(polygon_offsets, dtype=np.int64), int(threads), _METHOD_CODE[method])
    return (np.frombuffer(tri, dtype=np.int64).reshape(-1, 3), np.frombuffer(offsets, dtype=np.int64),
            np.frombuffer(status, dtype=np.int8))


def triangulate_loops(points, loops, method="earclip"):
    """Triangles of the region bounded by loops of point ids, as an int64 (m, 3) array of ids.

    Parameters
    ----------
    points : sequence of (x, y)
        Distinct points with exact coordinates (Python floats, ints, Fractions or mpq).
    loops : sequence of sequence of int
        Closed loops of point ids with the region on their left, as the boundary pre-pass makes
        them: counter-clockwise loops bound faces, clockwise ones are their holes; no point in
        the open interior of an edge, no crossings.
    method : {"earclip", "monotone"}
        Hole bridges and ear clipping (csrc/loops.hpp), or the monotone sweep
        (csrc/monotone.hpp, O(n log n) on every input).

    Returns
    -------
    numpy.ndarray
        int64, shape (m, 3): counter-clockwise triangles of point ids, faces in loop order.

    Raises
    ------
    InternalError
        When an invariant of the core fails (a bug), with the input to reproduce it.

    Examples
    --------
    >>> t = triangulate_loops([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)], [[0, 1, 2, 3]])
    >>> t.shape, sorted(set(t.reshape(-1).tolist()))  # n - 2 triangles over the four corners
    ((2, 3), [0, 1, 2, 3])
    >>> triangulate_loops([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)], [[0, 1, 2, 3]],
    ...                   method="monotone").shape
    (2, 3)
    """
    if method not in _LOOP_METHODS:
        raise ValueError(f"method must be one of {', '.join(_LOOP_METHODS)}, got {method!r}")
    on_floats, on_exact = _LOOP_METHODS[method]
    loop_points = np.fromiter((p for loop in loops for p in loop), dtype=np.int64)
    offsets = np.zeros(len(loops) + 1, dtype=np.int64)
    np.cumsum([len(loop) for loop in loops], out=offsets[1:])
    xy = _float_array(points)
    if xy is not None:
        result = on_floats(xy, loop_points, offsets)
    else:
        result = on_exact(*_exact_call(points, loop_points, offsets))
    if isinstance(result, tuple):
        status, where, message = result
        raise InternalError(f"{_STATUS.get(status, status)}: {message}", stage="core", where=where,
                            points=list(points), loops=[list(loop) for loop in loops])
    return np.frombuffer(result, dtype=np.int64).reshape(-1, 3).copy()


# The core's entry points of each method of triangulate_loops: (float64 path, exact path).
_LOOP_METHODS = {
    "earclip": (_core.triangulate_loops_f64, _core.triangulate_loops_exact),
    "monotone": (_core.triangulate_loops_monotone_f64, _core.triangulate_loops_monotone_exact),
}


def _exact_call(points, loop_points, offsets):
    approx, ranks, orient, circle = exact_arguments(points)
    return approx, ranks, loop_points, offsets, orient, circle


def _float_array(points):
    """The points as an (n, 2) float64 array when every coordinate is a float in the safe domain
    (or an int that a float holds exactly); None otherwise (NaN and infinity included)."""
    kinds = set(map(type, chain.from_iterable(points)))
    if not kinds <= {float, int}:
        return None
    if int in kinds and not all(map(_is_double, chain.from_iterable(points))):
        return None
    xy = np.fromiter(chain.from_iterable(points), dtype=np.float64, count=2 * len(points))
    return xy.reshape(-1, 2) if in_safe_domain(xy) else None


def _is_double(value):
    """True for a Python float, or an int that a float holds exactly (|v| <= 2^53)."""
    return type(value) is float or (type(value) is int and -_INT_EXACT <= value <= _INT_EXACT)


def _approximate(value):
    """A finite float approximation of an exact number, monotone in it (clamped to the float range)."""
    f = to_float(value)
    if f == np.inf:
        return _FLOAT_MAX
    if f == -np.inf:
        return -_FLOAT_MAX
    return f


def _approximations_and_ranks(points):
    """Float approximations (n, 2) and exact ranks (n, 2) of the coordinates, the ranks on one
    signed scale (``signed_ranks``), as ``ExactPoints`` requires."""
    flat = list(chain.from_iterable(points))
    approx = np.array([_approximate(v) for v in flat], dtype=np.float64).reshape(-1, 2)
    ranks = np.array(signed_ranks(flat), dtype=np.int64).reshape(-1, 2)
    return approx, ranks


def signed_ranks(values):
    """Ranks of exact numbers on one signed scale: sign(v) * (1 + position of |v| among the
    distinct nonzero magnitudes). Order-preserving across all the values, whatever axis they
    come from, and odd (rank(-v) = -rank(v)): refine's canonical frames compare x with y and
    negate. Non-finite or non-real values raise ``predicates.PredicateInputError``."""
    exact = [to_exact(v) for v in values]
    position = {m: k + 1 for k, m in enumerate(sorted({abs(v) for v in exact if v}))}
    return [position[v] if v > 0 else -position[-v] if v else 0 for v in exact]


def refine_triangles(points, triangles):
    """Lawson flips to the canonical constrained Delaunay triangulation, in the compiled core.

    Parameters
    ----------
    points : sequence of (x, y)
        Every vertex as exact Python numbers (float, int, Fraction, ...).
    triangles : array_like, shape (m, 3)
        Counter-clockwise triangles with positive area, no directed edge used twice.

    Returns
    -------
    numpy.ndarray, shape (m, 3), int64
        The flipped triangles, each starting at its smallest index, rows sorted.

    Raises
    ------
    InputError
        A triangle index out of range, a triangle that is not counter-clockwise, or two
        triangles sharing a directed edge; the message names it.

    Examples
    --------
    >>> refine_triangles([(0, 0), (4, 0), (3, 1), (0, 1)], [[0, 1, 3], [1, 2, 3]]).tolist()
    [[0, 1, 2], [0, 2, 3]]
    """
    tris = np.ascontiguousarray(np.asarray(triangles, dtype=np.int64).reshape(-1, 3))
    xy = _float_array(points)
    try:
        if xy is not None:
            result = _core.refine_f64(xy, tris)
        else:
            approx, ranks, orient, circle = exact_arguments(points)
            result = _core.refine_exact(approx, ranks, tris, orient, circle)
    except IndexError as e:
        raise InputError(str(e), where="triangles") from None
    if is_failure(result):
        status, where, message = result
        if status == NOT_A_TRIANGULATION:
            raise InputError(message, where=f"triangle {where[0]}")
        raise InternalError(f"{_STATUS.get(status, status)}: {message}", stage="refine", where=where,
                            points=list(points))
    return triangles_of(result).copy()
