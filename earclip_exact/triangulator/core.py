"""The Python glue of the compiled core: exact points and loops in, triangles of point ids out.

Two paths into the same C++ (``csrc/loops.hpp``), chosen per call:

* every coordinate a Python float (or an int below 2^53) in Shewchuk's safe domain (0, or magnitude in
  [2^-200, 2^200]): the points go in as one float64 array and the core decides everything with
  its own exact predicates, the GIL released;
* anything else (integers beyond what a float holds, Fractions, rational crossing points, tiny
  or huge floats): the core gets float approximations (for its grids only), the exact rank of
  every coordinate among the distinct values (for comparisons), and callbacks to the exact
  ``predicates.orient2d`` / ``incircle`` on point ids.

A failure inside the core comes back as a (status, where, message) tuple; here it becomes an
``earclip_exact.errors.InternalError`` carrying the input, since the loops handed to the core
are well formed by construction (the boundary pre-pass checked them).
"""
import sys
from itertools import chain

import numpy as np
from predicates import incircle, orient2d, to_float

from ..errors import InternalError
from . import _core

_SAFE_LO = 2.0 ** -200
_SAFE_HI = 2.0 ** 200
_FLOAT_MAX = sys.float_info.max
_INT_EXACT = 2 ** 53

# The core's status codes (points.hpp, enum Status).
_STATUS = {1: "OVERLAP", 2: "CROSSING", 3: "ALTERNATION", 4: "BASE_WINDING", 5: "CALLBACK_ERROR",
           6: "INTERNAL", 7: "TOO_LARGE"}


def triangulate_loops(points, loops):
    """Triangles of the region bounded by loops of point ids, as an int64 (m, 3) array of ids.

    Parameters
    ----------
    points : sequence of (x, y)
        Distinct points with exact coordinates (Python floats, ints, Fractions or mpq).
    loops : sequence of sequence of int
        Closed loops of point ids with the region on their left, as the boundary pre-pass makes
        them: counter-clockwise loops bound faces, clockwise ones are their holes; no point in
        the open interior of an edge, no crossings.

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
    >>> triangulate_loops([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)], [[0, 1, 2, 3]]).tolist()
    [[3, 0, 1], [3, 1, 2]]
    """
    loop_points = np.fromiter((p for loop in loops for p in loop), dtype=np.int64)
    offsets = np.zeros(len(loops) + 1, dtype=np.int64)
    np.cumsum([len(loop) for loop in loops], out=offsets[1:])
    xy = _float_array(points)
    if xy is not None:
        result = _core.triangulate_loops_f64(xy, loop_points, offsets)
    else:
        approx, ranks = _approximations_and_ranks(points)
        result = _core.triangulate_loops_exact(
            approx, ranks, loop_points, offsets,
            lambda a, b, c: orient2d(points[a], points[b], points[c]),
            lambda a, b, c, d: incircle(points[a], points[b], points[c], points[d]))
    if isinstance(result, tuple):
        status, where, message = result
        raise InternalError(f"{_STATUS.get(status, status)}: {message}", stage="core", where=where,
                            points=list(points), loops=[list(loop) for loop in loops])
    return np.frombuffer(result, dtype=np.int64).reshape(-1, 3).copy()


def _float_array(points):
    """The points as an (n, 2) float64 array when every coordinate is a float in the safe domain
    (or an int that a float holds exactly); None otherwise."""
    flat = list(chain.from_iterable(points))
    kinds = set(map(type, flat))
    if not kinds <= {float, int}:
        return None
    if int in kinds and not all(_is_double(v) for v in flat):
        return None
    xy = np.array(flat, dtype=np.float64).reshape(-1, 2)
    magnitude = np.abs(xy)
    if not np.all((magnitude == 0) | ((magnitude >= _SAFE_LO) & (magnitude <= _SAFE_HI))):
        return None
    return xy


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
    """Float approximations (n, 2) and exact ranks (n, 2): the position of each coordinate among
    the sorted distinct values of its axis, the sort comparing the exact numbers."""
    n = len(points)
    approx = np.empty((n, 2), dtype=np.float64)
    ranks = np.empty((n, 2), dtype=np.int64)
    for axis in (0, 1):
        values = [p[axis] for p in points]
        rank_of = {v: k for k, v in enumerate(sorted(set(values)))}
        ranks[:, axis] = [rank_of[v] for v in values]
        approx[:, axis] = [_approximate(v) for v in values]
    return approx, ranks
