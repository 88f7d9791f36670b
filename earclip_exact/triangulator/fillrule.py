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
line), and change the area by a few ulps. ``check_rounded`` decides exactly whether the rounded
mesh is still valid.
"""
import functools
import math
from fractions import Fraction

from predicates import on_open_segment, orient2d, to_float

from .arrangement import edge_grid, split_edges
from .planar import Boundary, cancel_pieces, trace_loops
from .witness import winding_left_of
from ..errors import InternalError
from ..fill_rules import check_fill_rule, filling
from .spatial import Grid

def read_rings_as_given(polygon):
    """Distinct points, their representatives, and the rings' directed edges as given.

    Consecutive repeated points and a repeated closing point are dropped; rings with fewer than
    two distinct points have no edges.
    """
    points, representative, vertex_pid = [], [], []
    ids = {}
    for i, key in enumerate(zip(polygon.xs, polygon.ys)):
        pid = ids.get(key)
        if pid is None:
            pid = ids[key] = len(points)
            points.append(key)
            representative.append(i)
        vertex_pid.append(pid)
    edges = []
    for ring in range(polygon.ring_count):
        order = []
        for i in polygon.ring_range(ring):
            if not order or order[-1] != vertex_pid[i]:
                order.append(vertex_pid[i])
        while len(order) > 1 and order[-1] == order[0]:
            order.pop()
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


# ---------------------------------------------------------------------------- rounded meshes

class RoundingReport:
    """What rounding the new vertices to float64 did to a triangulation (decided exactly).

    Attributes
    ----------
    valid : bool
        True when, on the float64 ``vertices``, every triangle is counter-clockwise with
        positive area, no two triangles' interiors overlap, and no vertex lies in the open
        interior of a triangle's edge.
    moved : list of int
        Vertices whose float64 coordinates differ from their exact values.
    bad_triangles : list of int
        Triangles that are clockwise or degenerate on the rounded coordinates.
    overlaps : list of (int, int)
        Pairs of triangles whose interiors overlap on the rounded coordinates.
    t_junctions : list of (int, int)
        ``(vertex, triangle)``: the vertex lies in the open interior of an edge of the triangle.
    area_change : float
        Area of the rounded mesh minus that of the exact one: each triangle's change exactly,
        rounded to float and summed with ``math.fsum`` (an exact sum over many crossings grows
        denominators of thousands of digits; this figure is for people, nothing depends on it).
    """

    def __init__(self, moved, bad_triangles, overlaps, t_junctions, area_change):
        self.moved = moved
        self.bad_triangles = bad_triangles
        self.overlaps = overlaps
        self.t_junctions = t_junctions
        self.area_change = area_change
        self.valid = not (bad_triangles or overlaps or t_junctions)

    def __repr__(self):
        return (f"RoundingReport(valid={self.valid}, moved={len(self.moved)}, "
                f"bad_triangles={len(self.bad_triangles)}, overlaps={len(self.overlaps)}, "
                f"t_junctions={len(self.t_junctions)}, area_change={self.area_change:.3g})")


def _double_area(a, b, c):
    ax, ay = Fraction(a[0]), Fraction(a[1])
    return (Fraction(b[0]) - ax) * (Fraction(c[1]) - ay) - (Fraction(b[1]) - ay) * (Fraction(c[0]) - ax)


def _separated(t, u):
    """True when some edge of CCW triangle t or u has the other triangle on its closed outer side.

    For two convex polygons this holds exactly when their interiors are disjoint: the edges of
    their Minkowski difference are the edges of either, set against a vertex of the other.
    """
    for p, q in ((t, u), (u, t)):
        for k in range(3):
            a, b = p[k], p[(k + 1) % 3]
            if all(orient2d(a, b, c) <= 0 for c in q):
                return True
    return False


def check_rounded(triangulation):
    """Decide exactly whether the triangulation is still a valid mesh on its float64 vertices.

    Only triangles with a moved vertex (a new vertex whose float64 rounding is not exact) can
    have changed, so only they are tested, against the triangles near them.

    Returns
    -------
    RoundingReport

    Examples
    --------
    >>> from earclip_exact.api import triangulate
    >>> t = triangulate([[(0, 0), (3, 3), (3, 0), (0, 3)]], fill_rule="nonzero")
    >>> t.exact_vertices[4]
    (Fraction(3, 2), Fraction(3, 2))
    >>> check_rounded(t).valid
    True
    >>> t = triangulate([[(0, 0), (3, 1), (3, 0), (0, 1)]], fill_rule="nonzero")
    >>> r = check_rounded(t)
    >>> r.moved, r.valid  # the crossing (3/2, 1/2) is a float: nothing moved
    ([], True)
    >>> t = triangulate([[(0, 0), (3, 1), (3, 0), (0, 1)], [(0, 0), (1, 3), (2, 0)]],
    ...                 fill_rule="evenodd")
    >>> r = check_rounded(t)  # two of the four crossings are not floats
    >>> [t.exact_vertices[i] for i in r.moved]
    [(Fraction(3, 10), Fraction(9, 10)), (Fraction(9, 5), Fraction(3, 5))]
    >>> r.valid, r.area_change != 0
    (True, True)
    """
    exact = triangulation.exact_vertices
    rounded = [tuple(row) for row in triangulation.vertices.tolist()]
    moved = [i for i in range(triangulation.n_input, len(exact))
             if (Fraction(rounded[i][0]), Fraction(rounded[i][1])) != exact[i]]
    triangles = [tuple(row) for row in triangulation.triangles.tolist()]
    moved_set = set(moved)
    affected = [k for k, t in enumerate(triangles) if moved_set.intersection(t)]
    changes = []
    bad = []
    for k in affected:
        a, b, c = triangles[k]
        if orient2d(rounded[a], rounded[b], rounded[c]) <= 0:
            bad.append(k)
        changes.append(float((_double_area(rounded[a], rounded[b], rounded[c])
                              - _double_area(exact[a], exact[b], exact[c])) / 2))
    area_change = math.fsum(changes)
    overlaps, t_junctions = [], []
    if affected:
        overlaps, t_junctions = _find_overlaps(triangles, rounded, affected, set(bad))
    return RoundingReport(moved, bad, overlaps, t_junctions, area_change)


def _find_overlaps(triangles, rounded, affected, bad):
    """Overlapping pairs and T-junctions involving the affected triangles (rounded coordinates)."""
    used = sorted({v for t in triangles for v in t})
    xs = [rounded[v][0] for v in used]
    ys = [rounded[v][1] for v in used]
    boxes = []
    for a, b, c in triangles:
        tx = (rounded[a][0], rounded[b][0], rounded[c][0])
        ty = (rounded[a][1], rounded[b][1], rounded[c][1])
        boxes.append((min(tx), min(ty), max(tx), max(ty)))
    grid = Grid(min(xs), min(ys), max(xs), max(ys), len(triangles))
    for k, box in enumerate(boxes):
        grid.add_box(k, *box)
    vertex_grid = Grid(min(xs), min(ys), max(xs), max(ys), len(used))
    for v in used:
        vertex_grid.add_point(v, *rounded[v])
    affected_set = set(affected)
    overlaps, t_junctions = set(), set()
    for k in affected:
        tk = [rounded[v] for v in triangles[k]]
        for j in set(grid.query_box(*boxes[k])):
            if j == k or (j in affected_set and j < k) or k in bad or j in bad:
                continue
            if not _separated(tk, [rounded[v] for v in triangles[j]]):
                overlaps.add((min(j, k), max(j, k)))
        for v in set(vertex_grid.query_box(*boxes[k])):
            p = rounded[v]
            if any(on_open_segment(p, tk[e], tk[(e + 1) % 3]) for e in range(3)):
                t_junctions.add((v, k))
        for v in triangles[k]:  # a moved vertex on an edge of an unaffected triangle
            p = rounded[v]
            for j in set(grid.query_box(p[0], p[1], p[0], p[1])):
                tj = [rounded[u] for u in triangles[j]]
                if any(on_open_segment(p, tj[e], tj[(e + 1) % 3]) for e in range(3)):
                    t_junctions.add((v, j))
    return sorted(overlaps), sorted(t_junctions)
