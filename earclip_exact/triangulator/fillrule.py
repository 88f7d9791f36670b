"""Fill rules: the boundary of {p : rule(w(p))} for rings that may cross, with exact crossing points.

The rings are taken as given (no re-orientation, no outer/hole roles) and w is their winding
number. The pipeline, every decision exact:

1. The rings' edges are split at every point where they meet (``arrangement.split_edges``):
   input vertices lying on other edges, and proper crossings, constructed as Fraction pairs.
2. Pieces running both ways cancel (``boundary.cancel_pieces``): each remaining piece carries a
   net multiplicity m, and w jumps by m across it (higher on its left).
3. The winding number on the left of every piece: around each vertex, turning counter-clockwise,
   w steps +m across an outgoing piece and -m across an incoming one, so one known sector fixes
   every sector there, and a walk over the vertices spreads it through a connected component.
   The first sector of a component is the one towards -x at its lexicographically smallest
   vertex, whose w comes from the other components by an exact ray cast
   (``boundary.winding_left_of``).
4. A piece is kept where the rule holds on exactly one side, turned to have the region on its
   left. Around a vertex the kept pieces are where membership changes, so entering and leaving
   alternate: outgoing and incoming kept pieces alternate, as ``boundary.trace_loops`` needs.

The result satisfies the invariants of ``boundary.build_boundary``, so hole bridging and ear
clipping run unchanged. New points are the crossing points that are vertices of the region's
boundary; a crossing equal to an input point is that input point.

Rounding. The triangulation is exact in the rational vertices (``Triangulation.exact_vertices``).
``Triangulation.vertices`` rounds each new vertex to the nearest float64 (each coordinate moves
by at most half an ulp; input vertices never move). That cannot change which vertices a triangle
uses, nor anything about a triangulation without crossings (then there are no new vertices). It
can make a thin triangle next to a crossing degenerate or clockwise, make two triangles overlap
slightly, bend an input edge at a crossing point (the rounded point is in general off the edge's
line), and change the area by a few ulps. ``check_rounded`` (in the validator) decides exactly
whether the rounded mesh is still valid.
"""
from __future__ import annotations

import functools

from predicates import orient2d, to_float

from .arrangement import edge_grid, split_edges
from .planar import Boundary, cancel_pieces, clean_ring, number_points, trace_loops
from .witness import winding_left_of
from ..errors import InternalError
from ..fill_rules import check_fill_rule, filling


def read_rings_as_given(polygon):
    """Distinct points, their representatives, and the rings' directed edges as given.

    Consecutive repeated points and a repeated closing point are dropped; rings with fewer than
    two distinct points have no edges.
    """
    points, representative, vertex_pid = number_points(polygon)
    edges = []
    for ring in range(polygon.ring_count):
        order = [vertex_pid[i] for i in clean_ring(polygon.ring_range(ring), vertex_pid)]
        if len(order) >= 2:
            edges.extend(zip(order, order[1:] + order[:1]))
    return points, representative, edges


def approximations(points):
    """Float approximations of the points: rounding is monotone, so a < b when float(a) < float(b)."""
    return [(to_float(x), to_float(y)) for x, y in points]


def _in_lower_half(c, q, fc, fq):
    """True when the direction c -> q has angle in [pi, 2 pi): (y, x) of q below that of c.

    Decided by comparisons only: subtracting a Fraction from a float gives a float in Python, so
    differences of mixed coordinates are not exact, but comparisons are. The float
    approximations ``fc``, ``fq`` decide whenever they differ (monotone rounding); only ties
    compare the exact numbers, which is slow for a Fraction against a float.
    """
    if fq[1] != fc[1]:
        return fq[1] < fc[1]
    if q[1] != c[1]:
        return q[1] < c[1]
    if fq[0] != fc[0]:
        return fq[0] < fc[0]
    return q[0] < c[0]


def lexicographic_key(points, approx):
    """Sort key of point ids by exact (x, y), with the float approximations deciding first."""
    return lambda v: (approx[v][0], points[v][0], approx[v][1], points[v][1])


def sort_around(center, neighbours, points, approx):
    """Neighbour point ids sorted counter-clockwise by direction from `center`, from angle 0.

    Like ``boundary.sort_around``, but exact for points mixing floats and Fractions.
    """
    c, fc = points[center], approx[center]
    if len(neighbours) == 2:  # the common case: one comparison
        p, q = neighbours
        hp = _in_lower_half(c, points[p], fc, approx[p])
        hq = _in_lower_half(c, points[q], fc, approx[q])
        if hp != hq:
            return [p, q] if hq else [q, p]
        return [p, q] if orient2d(c, points[p], points[q]) > 0 else [q, p]

    def compare(p, q):
        hp = _in_lower_half(c, points[p], fc, approx[p])
        hq = _in_lower_half(c, points[q], fc, approx[q])
        if hp != hq:
            return hp - hq
        return -int(orient2d(c, points[p], points[q]))

    return sorted(neighbours, key=functools.cmp_to_key(compare))


class _Star:
    """The pieces around one vertex, counter-clockwise from angle 0, with their w steps."""

    def __init__(self, v, steps, points, approx):
        self.order = sort_around(v, list(steps), points, approx)
        self.steps = [steps[n] for n in self.order]  # +m outgoing, -m incoming


def _stars(net, points, approx):
    steps = {}
    for (u, v), m in net.items():
        steps.setdefault(u, {})[v] = m
        steps.setdefault(v, {})[u] = -m
    return {v: _Star(v, s, points, approx) for v, s in steps.items()}


def _first_towards_minus_x(v, star, points, approx):
    """Index of the first piece counter-clockwise from the direction -x at v."""
    for i, n in enumerate(star.order):
        if _in_lower_half(points[v], points[n], approx[v], approx[n]):
            return i
    return 0


def _assign_sectors(v, star, start, w_before, left, points):
    """Spread w around v from the sector just clockwise of piece `start`; record w left of pieces.

    ``left[(u, x)]`` is w on the left of the piece keyed (u, x) with u < x, directed u -> x.
    Raises InternalError when a value already known disagrees (a bug, never expected).
    """
    count = len(star.order)
    w = w_before
    for k in range(start, start + count):
        n = star.order[k % count]
        step = star.steps[k % count]
        after = w + step
        # Left of v -> n is its counter-clockwise side; left of n -> v its clockwise side.
        key, value = ((v, n), after) if v < n else ((n, v), w)
        known = left.get(key)
        if known is None:
            left[key] = value
        elif known != value:
            raise InternalError(f"winding numbers disagree around point {points[v]}", "fill rule")
        w = after
    if w != w_before:
        raise InternalError(f"the pieces around point {points[v]} do not balance", "fill rule")


def left_windings(net, points):
    """Winding number left of every net piece: {(u, v): w} for the piece keys of ``cancel_pieces``."""
    approx = approximations(points)
    stars = _stars(net, points, approx)
    left = {}
    if not stars:
        return left
    expanded = []  # each piece |m| times, as directed edges, for the ray casts
    for (u, v), m in net.items():
        expanded.extend([(u, v) if m > 0 else (v, u)] * abs(m))
    # The grid of pieces is built when a second component needs a ray cast.
    grid = None
    visited = set()
    for v0 in sorted(stars, key=lexicographic_key(points, approx)):
        if v0 in visited:
            continue
        star = stars[v0]
        start = _first_towards_minus_x(v0, star, points, approx)
        if not visited:
            w0 = 0  # the first component's smallest vertex: nothing lies left of it
        else:
            if grid is None:
                grid, _ = edge_grid(points, expanded, sized_to_edges=False)
            w0 = winding_left_of(v0, expanded, points, grid)
        _assign_sectors(v0, star, start, w0, left, points)
        visited.add(v0)
        stack = list(star.order)
        while stack:
            v = stack.pop()
            if v in visited:
                continue
            visited.add(v)
            star = stars[v]
            for k, n in enumerate(star.order):
                key = (v, n) if v < n else (n, v)
                if key in left:
                    break
            w_key = left[key]
            # w just clockwise of piece k: left of n -> v is that side; left of v -> n is after it.
            w_before = w_key if v > n else w_key - star.steps[k]
            _assign_sectors(v, star, k, w_before, left, points)
            stack.extend(x for x in star.order if x not in visited)
    return left


def _kept_pieces(net, left, fill_rule):
    """Directed pieces where membership changes, with the region on their left."""
    kept = []
    filled = filling(fill_rule)
    for (u, v), m in net.items():
        w_left = left[(u, v)]
        inside_left = filled(w_left)
        if inside_left != filled(w_left - m):
            kept.append((u, v) if inside_left else (v, u))
    return kept


def _compact(points, representative, n_input_points, n_input, kept):
    """Renumber so that only the new points on kept pieces stay, in lexicographic order."""
    used = sorted({p for e in kept for p in e if p >= n_input_points}, key=points.__getitem__)
    new_id = {p: n_input_points + k for k, p in enumerate(used)}
    new_points = [points[p] for p in used]
    all_points = points[:n_input_points] + new_points
    rep = representative + [n_input + k for k in range(len(used))]
    edges = [(new_id.get(a, a), new_id.get(b, b)) for a, b in kept]
    return all_points, rep, new_points, edges


def build_fill_boundary(polygon, fill_rule):
    """The oriented boundary of the region {p : rule(w(p))} of rings taken as given.

    Parameters
    ----------
    polygon : inputs.PolygonInput
        The rings; ``is_outer`` is ignored and no ring is re-oriented.
    fill_rule : {"evenodd", "nonzero", "positive", "negative", "abs_geq_two"}
        w odd, w != 0, w > 0, w < 0, |w| >= 2, for w the winding number of the rings.

    Returns
    -------
    boundary.Boundary
        With the invariants of ``boundary.build_boundary``. ``new_points`` are the crossing
        points on the region's boundary, exact Fraction pairs in lexicographic order; their
        representatives are ``n_input + k``. See the module docstring for what rounding them to
        float64 in the Triangulation can and cannot do, and ``check_rounded``.

    Examples
    --------
    >>> from earclip_exact.triangulator.inputs import read_polygon
    >>> bow_tie = read_polygon([[(0, 0), (2, 2), (2, 0), (0, 2)]])
    >>> b = build_fill_boundary(bow_tie, "nonzero")
    >>> b.new_points
    [(Fraction(1, 1), Fraction(1, 1))]
    >>> sorted(len(loop) for loop in b.loops)
    [3, 3]
    """
    check_fill_rule(fill_rule)
    points, representative, edges = read_rings_as_given(polygon)
    return boundary_of_edges(points, representative, edges, len(polygon.xs), fill_rule)


class WindingOutOfRange(Exception):
    """Raised by ``boundary_of_edges(..., strict=True)``: w leaves {0, 1} beside this piece."""

    def __init__(self, start, end):
        self.start = start
        self.end = end
        super().__init__(f"the winding number leaves {{0, 1}} beside the piece {start} -> {end}")


def boundary_of_edges(points, representative, edges, n_input, fill_rule, strict=False):
    """The oriented boundary of {rule(w)} for directed edges between distinct points.

    ``points`` and ``representative`` describe the input points (representative: the input
    vertex index of each); ``n_input`` is the number of input vertices. The strict rule uses this
    (with its rings oriented, rule "positive" and ``strict=True``) when edges cross at a point
    where w stays in {0, 1}, a point the region needs as a new vertex; ``strict`` raises
    WindingOutOfRange where w is anything but 0 or 1 beside a piece.
    """
    n_input_points = len(points)
    pieces, _ = split_edges(points, edges)
    net = cancel_pieces(pieces)
    left = left_windings(net, points)
    if strict:
        for (u, v), m in net.items():
            if left[(u, v)] not in (0, 1) or left[(u, v)] - m not in (0, 1):
                raise WindingOutOfRange(points[u], points[v])
    kept = _kept_pieces(net, left, fill_rule)
    points, representative, new_points, kept = _compact(
        points, representative, n_input_points, n_input, kept)
    neighbours = {}
    for a, b in kept:
        neighbours.setdefault(a, []).append(b)
        neighbours.setdefault(b, []).append(a)
    approx = approximations(points)
    around = {v: (sort_around(v, ns, points, approx), None) for v, ns in neighbours.items()}
    return Boundary(points, representative, trace_loops(kept, around), new_points)
