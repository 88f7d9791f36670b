"""Ear clipping of one weakly simple ring, every decision exact.

The ring is counter-clockwise with the region on its left, may visit a point more than once
(where it touches itself, and at both ends of each bridge), and no point of it lies in the open
interior of one of its edges. Node b, between a and c, is an ear when

1. a, b, c turn strictly counter-clockwise;
2. no other node's point lies in the closed triangle abc, except at its corners (a point on the
   open diagonal ac is refused too: that would leave a T-junction);
3. at each corner, no other node visiting that point has an edge pointing strictly into the
   triangle's angle there (the sector test for points the ring visits more than once).

Then the triangle's interior and open diagonal hold no boundary point: an edge meeting the
interior would need an endpoint inside, or to cross a side (no crossings exist), or to leave a
corner into the angle (refused by 3). Cutting the ear keeps the ring weakly simple and keeps
every point off the open interior of every edge. Such an ear always exists while more than three
nodes remain: any triangulation of the face with the bridges as edges has a tree as its dual graph
(the cut face is simply connected and has no interior vertices), and a leaf of that tree is an
ear that passes all three tests. So the loop below finds one in every pass around the ring; not
finding one is a bug, reported as such, never guessed around.
"""
from predicates import orient2d

from .spatial import Grid


class NoEarError(AssertionError):
    """Internal error: a ring with more than three nodes and no ear (a bug, never expected)."""


def _strictly_inside_angle(apex, first, second, d):
    """True when point d lies strictly inside the convex angle from ray apex->first to apex->second."""
    return orient2d(apex, first, d) > 0 and orient2d(apex, second, d) < 0


def _is_ear(rings, b, points, grid):
    nxt, prv, point, alive = rings.next, rings.prev, rings.point, rings.alive
    a, c = prv[b], nxt[b]
    pa, pb, pc = points[point[a]], points[point[b]], points[point[c]]
    if orient2d(pa, pb, pc) <= 0:
        return False
    x0 = min(pa[0], pb[0], pc[0])
    x1 = max(pa[0], pb[0], pc[0])
    y0 = min(pa[1], pb[1], pc[1])
    y1 = max(pa[1], pb[1], pc[1])
    # The triangle's own neighbours: a's other edge and c's other edge must stay out of it.
    if _strictly_inside_angle(pa, pb, pc, points[point[prv[a]]]):
        return False
    if _strictly_inside_angle(pc, pa, pb, points[point[nxt[c]]]):
        return False
    for q in grid.query_box(x0, y0, x1, y1):
        if not alive[q] or q == a or q == b or q == c:
            continue
        pq = points[point[q]]
        qx, qy = pq
        if qx < x0 or qx > x1 or qy < y0 or qy > y1:
            continue
        if pq == pa or pq == pb or pq == pc:
            if pq == pa:
                apex, first, second = pa, pb, pc
            elif pq == pb:
                apex, first, second = pb, pc, pa
            else:
                apex, first, second = pc, pa, pb
            if (_strictly_inside_angle(apex, first, second, points[point[nxt[q]]])
                    or _strictly_inside_angle(apex, first, second, points[point[prv[q]]])):
                return False
            continue
        if orient2d(pa, pb, pq) >= 0 and orient2d(pb, pc, pq) >= 0 and orient2d(pc, pa, pq) >= 0:
            return False
    return True


def clip_ring(rings, start, points):
    """Triangulate the ring through node `start`; return triangles as triples of point ids (CCW)."""
    nodes = rings.nodes_of(start)
    if len(nodes) < 3:
        return []
    xs = [points[rings.point[n]][0] for n in nodes]
    ys = [points[rings.point[n]][1] for n in nodes]
    grid = Grid(min(xs), min(ys), max(xs), max(ys), len(nodes))
    for n, x, y in zip(nodes, xs, ys):
        grid.add_point(n, x, y)
    triangles = []
    remaining = len(nodes)
    ear = start
    stop = start
    nxt, prv, point = rings.next, rings.prev, rings.point
    while remaining > 3:
        if _is_ear(rings, ear, points, grid):
            a, c = prv[ear], nxt[ear]
            triangles.append((point[a], point[ear], point[c]))
            rings.remove(ear)
            remaining -= 1
            ear = nxt[c]
            stop = ear
            continue
        ear = nxt[ear]
        if ear == stop:
            raise NoEarError(f"no ear in a ring of {remaining} nodes")
    a, b, c = prv[ear], ear, nxt[ear]
    if orient2d(points[point[a]], points[point[b]], points[point[c]]) <= 0:
        raise NoEarError("the last three nodes of a ring do not form a counter-clockwise triangle")
    triangles.append((point[a], point[b], point[c]))
    return triangles
