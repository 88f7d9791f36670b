"""From input rings to the oriented boundary of the region: the degeneracy pre-processing.

The region of the rings (outer rings turned counter-clockwise, holes clockwise) is {w = 1}, where w
is the winding number of the oriented rings. This module computes the boundary of that region as
a set of directed edges between input points, each with the region on its left, such that

* no point of the input lies in the open interior of an edge (edges are split at such points);
* no two edges overlap or cross (pieces running both ways cancel; a crossing is ill-formed);
* at every vertex, outgoing and incoming edges alternate around it.

It checks on the way that w is 0 or 1 everywhere, and otherwise raises InvalidPolygonError with an
exact witness point on no edge, where the winding number is outside {0, 1}.

Why the checks suffice: after splitting and cancelling, the net 1-chain has the same winding
number as the input off the edges. Across a net edge of multiplicity m, w jumps by m, so m must be
1. Around a vertex, w steps +1 across each outgoing edge and -1 across each incoming one (turning
counter-clockwise), so w takes only two consecutive values around the vertex exactly when the
edges alternate; then every face touching one connected component of edges has w in {k, k+1} for
one k. The face just left of the component's lexicographically smallest vertex gets its w from the
other components by an exact ray cast, which fixes k; k must be 0. A proper crossing of two edges
makes w take three values around the crossing point, so it is ill-formed as well; where three or
more edges cross at one point, in and out alternately, w may stay in {0, 1}: the polygon is then
well formed, the crossing point is a corner the region needs, and it becomes a new vertex (the
exact arrangement of ``fillrule.boundary_of_edges`` computes that boundary).

The checks run in the compiled core (``csrc/boundary.hpp``, one exact sweep that splits edges at
points and finds the first proper crossing, then cancelling, the alternation check, a second
sweep for the base winding of each component, and tracing). This module keeps what runs only on
rejection or on the rare inputs with crossings: the witness search and the error, and the exact
arrangement for crossings (which need rational crossing points).

A ring of zero signed area has no orientation and is taken as given (as in the validator): a
degenerate one (all its pieces cancel) contributes nothing, and a figure eight whose lobes cancel
in area is rejected wherever its lobes make w leave {0, 1}.
"""
from fractions import Fraction

import numpy as np
from predicates import orient2d, ring_orientation

from ..errors import InternalError, InvalidPolygonError
from . import core
from .fillrule import WindingOutOfRange, boundary_of_edges
from .planar import Boundary, clean_ring, number_points
from .witness import find_witness


class _Rings:
    """Input rings cleaned of repeated points and oriented: outer counter-clockwise, holes clockwise."""

    def __init__(self, polygon):
        xs, ys = polygon.xs, polygon.ys
        self.points, self.representative, self.vertex_pid = number_points(polygon)
        self.edges = []  # (from pid, to pid)
        self.edge_origin = []  # (ring, edge index within the ring as given)
        for ring in range(polygon.ring_count):
            start = polygon.ring_starts[ring]
            order = clean_ring(polygon.ring_range(ring), self.vertex_pid)
            if len(order) < 2:
                continue
            sign = ring_orientation([xs[i] for i in order], [ys[i] for i in order])
            want = 1 if polygon.is_outer[ring] else -1
            steps = [(order[k], order[(k + 1) % len(order)]) for k in range(len(order))]
            for i, j in steps:
                a, b = self.vertex_pid[i], self.vertex_pid[j]
                if sign == -want:
                    a, b = b, a
                self.edges.append((a, b))
                self.edge_origin.append((ring, i - start))


def build_boundary(polygon):
    """The oriented boundary of the region of `polygon` (a PolygonInput) under the strict rule.

    Point ids of the result are input vertex indices (the smallest one at each point), so
    ``points`` lists every input vertex and ``representative`` is the identity, plus the new
    points of a crossing of three or more edges.

    Raises
    ------
    InvalidPolygonError
        When the winding number is outside {0, 1} somewhere.
    """
    result = core.boundary_strict(polygon, ring_orientation)
    if not core.is_failure(result):
        n = len(polygon.xs)
        return Boundary(list(zip(polygon.xs, polygon.ys)), list(range(n)), result)
    return boundary_after_failure(polygon, result)


def boundary_after_failure(polygon, failure):
    """What a failed core pre-pass means: raise InvalidPolygonError with an exact witness, or,
    for a crossing of three or more edges that keeps w in {0, 1}, return the boundary of the exact
    arrangement (the crossing point a new vertex)."""
    status, where, message = failure
    if status in (core.INTERNAL, core.TOO_LARGE):
        raise InternalError(message, stage="core", where=where,
                            points=list(zip(polygon.xs, polygon.ys)),
                            loops=[list(polygon.ring_range(r)) for r in range(polygon.ring_count)])
    rings = _Rings(polygon)
    points = rings.points
    xs, ys = polygon.xs, polygon.ys

    def vertex(i):
        return (xs[i], ys[i])

    def fail(reason, bases, origins, found=None):
        found = found or find_witness(bases, rings.edges, points)
        if found is None:  # cannot happen: the checks only fail where w leaves {0, 1}
            raise InternalError(f"no witness found for an ill-formed polygon ({reason})", "witness search")
        witness, w = found
        origin = sorted({_origin_of(polygon, i) for i in origins})
        raise InvalidPolygonError(reason, witness, w, rings=sorted({r for r, _ in origin}),
                                  edges=origin)

    if status == core.OVERLAP:
        u, v = where[0], where[1]
        fail(message, [core.midpoint(vertex(u), vertex(v))], where[2:])
    if status in (core.ALTERNATION, core.BASE_WINDING):
        p = vertex(where[0])
        fail(message, [p], _edges_through(polygon, p))
    if status != core.CROSSING:
        raise InternalError(f"unexpected status {status}: {message}", "core")
    a, b, c, d = (tuple(map(Fraction, vertex(i))) for i in where[:4])
    x = _crossing_point(a, b, c, d)
    involved = list(where[4:6])
    found = find_witness([x], rings.edges, points)
    if found is not None:
        fail("edges cross", [x], involved, found)
    # Three or more edges through one point, alternating in and out: w stays in {0, 1} there,
    # and the region needs the crossing point as a vertex of its own. The exact arrangement
    # finds every crossing; any other place where w leaves {0, 1} is reported.
    try:
        return boundary_of_edges(list(points), list(rings.representative), list(rings.edges),
                                 len(polygon.xs), "positive", strict=True)
    except WindingOutOfRange as bad:
        fail("edges cross or overlap", [core.midpoint(bad.start, bad.end)], involved)


def _crossing_point(pa, pb, pc, pd):
    """The exact common point of two segments that cross properly."""
    rx, ry = pb[0] - pa[0], pb[1] - pa[1]
    sx, sy = pd[0] - pc[0], pd[1] - pc[1]
    t = ((pc[0] - pa[0]) * sy - (pc[1] - pa[1]) * sx) / (rx * sy - ry * sx)
    return (pa[0] + t * rx, pa[1] + t * ry)


def _origin_of(polygon, i):
    """(ring, edge index within the ring as given) of the input edge starting at vertex i."""
    starts = polygon.ring_starts
    lo, hi = 0, len(starts) - 2
    while lo < hi:  # the last ring starting at or before i
        mid = (lo + hi + 1) // 2
        if starts[mid] <= i:
            lo = mid
        else:
            hi = mid - 1
    return (lo, i - starts[lo])


def _edges_through(polygon, p):
    """Input vertex indices of the input edges whose closed segment contains point p."""
    xs, ys = polygon.xs, polygon.ys
    found = []
    for ring in range(polygon.ring_count):
        indices = list(polygon.ring_range(ring))
        for k, i in enumerate(indices):
            j = indices[(k + 1) % len(indices)]
            a, b = (xs[i], ys[i]), (xs[j], ys[j])
            if a == b:
                continue
            if (min(a, b) <= p <= max(a, b)) and orient2d(a, b, p) == 0:
                found.append(i)
    return found
