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

A ring of zero signed area has no orientation and is taken as given (as in the validator): a
degenerate one (all its pieces cancel) contributes nothing, and a figure eight whose lobes cancel
in area is rejected wherever its lobes make w leave {0, 1}.
"""
import functools
from fractions import Fraction

import numpy as np
from predicates import orient2d, orient2d_batch

from ..errors import InvalidPolygonError
from .candidates import box_box_pairs, iter_box_point_pairs
from .fillrule import WindingOutOfRange, boundary_of_edges
from .planar import Boundary, bounding_box, cancel_pieces, trace_loops
from .spatial import Grid
from .sweep import SweepInconsistent, first_crossing
from .witness import edge_grid, find_witness, winding_at

_EPS = 2.0 ** -53


# ---------------------------------------------------------------------------- exact measures

def ring_area_sign(xs, ys):
    """Sign (-1, 0, 1) of the exact signed area of a closed ring given by coordinate lists."""
    n = len(xs)
    if n < 3:
        return 0
    if all(type(v) is float for v in xs) and all(type(v) is float for v in ys):
        x = np.array(xs)
        y = np.array(ys)
        xn = np.roll(x, -1)
        yn = np.roll(y, -1)
        with np.errstate(all="ignore"):
            left = x * yn
            right = xn * y
            area = float(np.sum(left - right))
            magnitude = float(np.sum(np.abs(left)) + np.sum(np.abs(right)))
        # Every product and difference rounds with relative error eps, the sum adds at most
        # (n - 1) eps of the magnitude; (n + 3) eps (1 + 1e-3) bounds it all for n < 2**40.
        if 2.0 ** -800 <= magnitude <= 2.0 ** 1000 and n < 2 ** 40:
            bound = (n + 3) * _EPS * magnitude * 1.001
            if area > bound:
                return 1
            if area < -bound:
                return -1
    total = Fraction(0)
    for i in range(n):
        j = i + 1 if i + 1 < n else 0
        total += Fraction(xs[i]) * Fraction(ys[j]) - Fraction(xs[j]) * Fraction(ys[i])
    return (total > 0) - (total < 0)


def _half_towards(c, q):
    """_half of the direction c -> q, by comparisons only (a difference of a float and an int or
    Fraction is rounded in Python; a comparison never is)."""
    return 0 if q[1] > c[1] or (q[1] == c[1] and q[0] > c[0]) else 1


def sort_around(center, neighbours, points):
    """Return neighbour point ids sorted counter-clockwise by the direction center -> neighbour.

    Directions start at angle 0 (the +x axis) inclusive; no two neighbours may point the same way.
    """
    def compare(p, q):
        hp = _half_towards(points[center], points[p])
        hq = _half_towards(points[center], points[q])
        if hp != hq:
            return hp - hq
        return -int(orient2d(points[center], points[p], points[q]))

    return sorted(neighbours, key=functools.cmp_to_key(compare))


def segments_cross(a, b, c, d):
    """True when the segments ab and cd cross properly (one common point, interior to both)."""
    o1 = orient2d(a, b, c)
    o2 = orient2d(a, b, d)
    if o1 == 0 or o2 == 0 or o1 == o2:
        return False
    o3 = orient2d(c, d, a)
    o4 = orient2d(c, d, b)
    return o3 != 0 and o4 != 0 and o3 != o4


# ---------------------------------------------------------------------------- the pipeline

class _Rings:
    """Input rings cleaned of repeated points and oriented: outer counter-clockwise, holes clockwise."""

    def __init__(self, polygon):
        self.points = []  # distinct points by id
        self.representative = []
        ids = {}
        xs, ys = polygon.xs, polygon.ys
        self.vertex_pid = []
        for i in range(len(xs)):
            key = (xs[i], ys[i])
            pid = ids.get(key)
            if pid is None:
                pid = ids[key] = len(self.points)
                self.points.append(key)
                self.representative.append(i)
            self.vertex_pid.append(pid)
        self.edges = []  # (from pid, to pid)
        self.edge_origin = []  # (ring, edge index within the ring as given)
        for ring in range(polygon.ring_count):
            start = polygon.ring_starts[ring]
            order = self._clean(polygon.ring_range(ring))
            if len(order) < 2:
                continue
            sign = ring_area_sign([xs[i] for i in order], [ys[i] for i in order])
            want = 1 if polygon.is_outer[ring] else -1
            steps = [(order[k], order[(k + 1) % len(order)]) for k in range(len(order))]
            for i, j in steps:
                a, b = self.vertex_pid[i], self.vertex_pid[j]
                if sign == -want:
                    a, b = b, a
                self.edges.append((a, b))
                self.edge_origin.append((ring, i - start))

    def _clean(self, indices):
        """Vertex indices of a ring without consecutive repeats or a repeated closing point."""
        order = []
        for i in indices:
            if not order or self.vertex_pid[order[-1]] != self.vertex_pid[i]:
                order.append(i)
        while len(order) > 1 and self.vertex_pid[order[-1]] == self.vertex_pid[order[0]]:
            order.pop()
        return order


def split_at_points(edges, points):
    """Split every edge at the points lying in its open interior; return the pieces and their origins."""
    if not edges:
        return [], []
    if all(type(x) is float and type(y) is float for x, y in points):
        inside = _points_inside_edges_batch(edges, points)
    else:
        inside = _points_inside_edges_scalar(edges, points)
    pieces, origins = [], []
    for k, (a, b) in enumerate(edges):
        found = inside.get(k)
        if found:
            chain = [a] + sorted(set(found), key=lambda pid: points[pid], reverse=points[a] > points[b]) + [b]
            for u, v in zip(chain, chain[1:]):
                pieces.append((u, v))
                origins.append(k)
        else:
            pieces.append((a, b))
            origins.append(k)
    return pieces, origins


def _float_edges(edges, points):
    """Float arrays of points, edge ends, edge start and end points, and edge boxes."""
    xy = np.array(points, dtype=np.float64).reshape(-1, 2)
    ends = np.array(edges, dtype=np.int64).reshape(-1, 2)
    pa, pb = xy[ends[:, 0]], xy[ends[:, 1]]
    boxes = np.column_stack([np.minimum(pa[:, 0], pb[:, 0]), np.minimum(pa[:, 1], pb[:, 1]),
                             np.maximum(pa[:, 0], pb[:, 0]), np.maximum(pa[:, 1], pb[:, 1])])
    return xy, ends, pa, pb, boxes


def _points_inside_edges_batch(edges, points):
    """{edge index: [point ids in its open interior]} for float points, decided by orient2d_batch."""
    xy, ends, pa, pb, boxes = _float_edges(edges, points)
    inside = {}
    for edge_of, pid in iter_box_point_pairs(boxes, xy):
        keep = (pid != ends[edge_of, 0]) & (pid != ends[edge_of, 1])
        q = xy[pid]
        box = boxes[edge_of]
        keep &= (box[:, 0] <= q[:, 0]) & (q[:, 0] <= box[:, 2]) & (box[:, 1] <= q[:, 1]) & (q[:, 1] <= box[:, 3])
        edge_of, pid = edge_of[keep], pid[keep]
        on_line = orient2d_batch(pa[edge_of], pb[edge_of], xy[pid]) == 0
        for k, p in zip(edge_of[on_line].tolist(), pid[on_line].tolist()):
            if points[p] != points[edges[k][0]] and points[p] != points[edges[k][1]]:
                inside.setdefault(k, []).append(p)
    return inside


def _points_inside_edges_scalar(edges, points):
    """{edge index: [point ids in its open interior]} for exact points of any type."""
    grid = Grid(*bounding_box(points), len(points))
    for pid, (x, y) in enumerate(points):
        grid.add_point(pid, x, y)
    inside = {}
    for k, (a, b) in enumerate(edges):
        pa, pb = points[a], points[b]
        x0, x1 = (pa[0], pb[0]) if pa[0] <= pb[0] else (pb[0], pa[0])
        y0, y1 = (pa[1], pb[1]) if pa[1] <= pb[1] else (pb[1], pa[1])
        for pid in grid.query_box(x0, y0, x1, y1):
            p = points[pid]
            if x0 <= p[0] <= x1 and y0 <= p[1] <= y1 and p != pa and p != pb:
                if orient2d(pa, pb, p) == 0:
                    inside.setdefault(k, []).append(pid)
    return inside


def find_crossing(edges, points):
    """Return a pair of indices of edges that cross properly, or None.

    Float points whose edges spread evenly over a grid are checked in one batch of candidate
    pairs (numpy and ``orient2d_batch``); otherwise an exact sweep does it in near n log n.
    """
    if len(edges) < 2:
        return None
    if all(type(x) is float and type(y) is float for x, y in points):
        found = _find_crossing_batch(edges, points)
        if found is not False:
            return found

    def crosses(i, j):
        (a, b), (c, d) = edges[i], edges[j]
        return segments_cross(points[a], points[b], points[c], points[d])

    try:
        return first_crossing([(points[a], points[b]) for a, b in edges], crosses)
    except SweepInconsistent:
        return find_crossing_by_grid(edges, points)


def _find_crossing_batch(edges, points):
    """find_crossing by grid candidate pairs decided with orient2d_batch; False if too crowded."""
    xy, ends, pa, pb, boxes = _float_edges(edges, points)
    pairs = box_box_pairs(boxes)
    if pairs is None:
        return False
    i, j = pairs
    a, b, c, d = ends[i, 0], ends[i, 1], ends[j, 0], ends[j, 1]
    keep = (a != c) & (a != d) & (b != c) & (b != d)  # edges sharing an end never cross properly
    bi, bj = boxes[i], boxes[j]
    keep &= ((bi[:, 0] <= bj[:, 2]) & (bj[:, 0] <= bi[:, 2])
             & (bi[:, 1] <= bj[:, 3]) & (bj[:, 1] <= bi[:, 3]))
    i, j, a, b, c, d = i[keep], j[keep], a[keep], b[keep], c[keep], d[keep]
    if len(i) == 0:
        return None
    o1 = orient2d_batch(xy[a], xy[b], xy[c])
    o2 = orient2d_batch(xy[a], xy[b], xy[d])
    o3 = orient2d_batch(xy[c], xy[d], xy[a])
    o4 = orient2d_batch(xy[c], xy[d], xy[b])
    crossing = np.flatnonzero((o1 * o2 < 0) & (o3 * o4 < 0))
    if len(crossing) == 0:
        return None
    k = int(crossing[0])
    return int(i[k]), int(j[k])


def find_crossing_by_grid(edges, points):
    """Return a pair of indices of edges that cross properly, or None (candidate pairs by grid)."""
    if len(edges) < 2:
        return None
    grid = Grid(*bounding_box(points), len(edges))
    for k, (a, b) in enumerate(edges):
        pa, pb = points[a], points[b]
        grid.add_box(k, min(pa[0], pb[0]), min(pa[1], pb[1]), max(pa[0], pb[0]), max(pa[1], pb[1]))
    for bucket in grid.cells.values():
        if len(bucket) < 2:
            continue
        for i in range(len(bucket)):
            a, b = edges[bucket[i]]
            pa, pb = points[a], points[b]
            for j in range(i + 1, len(bucket)):
                c, d = edges[bucket[j]]
                if a == c or a == d or b == c or b == d:
                    continue
                pc, pd = points[c], points[d]
                if (max(pa[0], pb[0]) < min(pc[0], pd[0]) or max(pc[0], pd[0]) < min(pa[0], pb[0])
                        or max(pa[1], pb[1]) < min(pc[1], pd[1])
                        or max(pc[1], pd[1]) < min(pa[1], pb[1])):
                    continue
                if segments_cross(pa, pb, pc, pd):
                    return bucket[i], bucket[j]
    return None


def _components(edges, count):
    """Union-find labels of point ids connected by edges."""
    parent = list(range(count))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b in edges:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    return [find(x) for x in range(count)]


def build_boundary(polygon):
    """Compute the oriented boundary of the region of `polygon` (a PolygonInput) under the strict rule.

    Raises
    ------
    InvalidPolygonError
        When the winding number is outside {0, 1} somewhere.
    """
    rings = _Rings(polygon)
    points = rings.points
    pieces, origins = split_at_points(rings.edges, points)
    net = cancel_pieces(pieces)

    def fail(reason, bases, edge_ids):
        found = find_witness(bases, rings.edges, points)
        if found is None:  # cannot happen: the checks above only fail where w leaves {0, 1}
            raise AssertionError(f"no witness found for an ill-formed polygon ({reason})")
        witness, w = found
        origin = sorted({rings.edge_origin[k] for k in edge_ids})
        raise InvalidPolygonError(reason, witness, w, rings=sorted({r for r, _ in origin}),
                                  edges=origin)

    for (u, v), m in net.items():
        if abs(m) >= 2:
            mid = ((Fraction(points[u][0]) + Fraction(points[v][0])) / 2,
                   (Fraction(points[u][1]) + Fraction(points[v][1])) / 2)
            fail("edges overlap in the same direction (rings overlap)", [mid],
                 [origins[k] for k, (a, b) in enumerate(pieces) if {a, b} == {u, v}])
    edges = [(u, v) if m > 0 else (v, u) for (u, v), m in sorted(net.items())]
    crossing = find_crossing(edges, points)
    if crossing is not None:
        (a, b), (c, d) = edges[crossing[0]], edges[crossing[1]]
        pa, pb, pc, pd = (tuple(map(Fraction, points[q])) for q in (a, b, c, d))
        rx, ry = pb[0] - pa[0], pb[1] - pa[1]
        sx, sy = pd[0] - pc[0], pd[1] - pc[1]
        t = ((pc[0] - pa[0]) * sy - (pc[1] - pa[1]) * sx) / (rx * sy - ry * sx)
        x = (pa[0] + t * rx, pa[1] + t * ry)
        involved = [origins[k] for k, (p, q) in enumerate(pieces) if {p, q} in ({a, b}, {c, d})]
        if find_witness([x], rings.edges, points) is not None:
            fail("edges cross", [x], involved)
        # Three or more edges through one point, alternating in and out: w stays in {0, 1}
        # there, and the region needs the crossing point as a vertex of its own. The exact
        # arrangement finds every crossing; any other place where w leaves {0, 1} is reported.
        try:
            return boundary_of_edges(list(points), list(rings.representative), list(rings.edges),
                                     len(polygon.xs), "positive", strict=True)
        except WindingOutOfRange as bad:
            mid = ((Fraction(bad.start[0]) + Fraction(bad.end[0])) / 2,
                   (Fraction(bad.start[1]) + Fraction(bad.end[1])) / 2)
            fail("edges cross or overlap", [mid], involved)
    outgoing = {}
    incoming = {}
    for a, b in edges:
        outgoing.setdefault(a, []).append(b)
        incoming.setdefault(b, []).append(a)
    around = {}
    for v in set(outgoing) | set(incoming):
        outs = outgoing.get(v, [])
        ins = incoming.get(v, [])
        order = sort_around(v, outs + ins, points)
        kinds = [n in outs for n in order]  # neighbours are distinct: no two edges overlap
        if len(outs) != len(ins) or any(kinds[i] == kinds[i - 1] for i in range(len(kinds))):
            fail("the boundary winds more than once around a vertex", [points[v]],
                 [origins[k] for k, (a, b) in enumerate(pieces) if v in (a, b)])
        around[v] = (order, kinds)
    labels = _components(edges, len(points))
    lowest = {}
    for v in around:
        r = labels[v]
        if r not in lowest or points[v] < points[lowest[r]]:
            lowest[r] = v
    grid = edge_grid(edges, points) if len(lowest) > 1 else None
    for r, v in sorted(lowest.items()):
        order, kinds = around[v]
        # order starts at angle 0; the first edge counter-clockwise from the -x direction is the
        # first one in the lower half-plane, or order[0] when none lies there.
        p = points[v]
        lower = [i for i, n in enumerate(order) if _half_towards(p, points[n])]
        first = lower[0] if lower else 0
        w_left = winding_at(points[v], edges, points, grid) if grid is not None else 0
        if w_left != (0 if kinds[first] else 1):
            fail("a ring lies outside the outer ring or inside a hole, or rings overlap",
                 [points[v]], [origins[k] for k, (a, b) in enumerate(pieces) if v in (a, b)])
    return Boundary(points, rings.representative, trace_loops(edges, around))


