"""Ear clipping of one weakly simple ring, every decision exact.

The ring is counter-clockwise with the region on its left, may visit a point more than once
(where it touches itself, and at both ends of each bridge), and no point of it lies in the open
interior of one of its edges. Node b, between a and c, is an ear when

1. a, b, c turn strictly counter-clockwise;
2. no other node's point lies in the closed triangle abc, except at its corners (a point on the
   open diagonal ac is refused too: that would leave a T-junction);
3. at each corner, no other node visiting that point has an edge pointing strictly into the
   triangle's angle there (the sector test for points the ring visits more than once), and
   neither a's other edge nor c's other edge points into the triangle.

Then the triangle's interior and open diagonal hold no boundary point: an edge meeting the
interior would need an endpoint inside, or to cross a side (no crossings exist), or to leave a
corner into the angle (refused by 3). Cutting the ear keeps the ring weakly simple and keeps
every point off the open interior of every edge. Such an ear always exists while more than three
nodes remain: any triangulation of the face with the bridges as edges has a tree as its dual graph
(the cut face is simply connected and has no interior vertices), and a leaf of that tree is an
ear that passes all three tests. So the loop below finds one in every pass around the ring; not
finding one is a bug, reported as such, never guessed around.

Test 2 looks only at nodes that are not strictly convex (earcut's reflex-vertex rule, extended to
flat and pinched nodes): if some point lies in the triangle off its corners, the one farthest from
the line ac has a node that is not strictly convex, since a strictly convex node there would put
the outside of the region between it and b, with more boundary in the triangle above it. Cutting
an ear only shrinks the angles at a and c, so a strictly convex node never becomes reflex, and the
set of nodes to look at only shrinks.
"""
from predicates import orient2d

from .spatial import Grid


class NoEarError(AssertionError):
    """Internal error: a ring with more than three nodes and no ear (a bug, never expected)."""


def _strictly_inside_angle(apex, first, second, d):
    """True when point d lies strictly inside the convex angle from ray apex->first to apex->second."""
    return orient2d(apex, first, d) > 0 and orient2d(apex, second, d) < 0


class _Clipper:
    """The state of clipping one ring: the nodes not strictly convex, in a grid, and pinched points."""

    def __init__(self, rings, nodes, points):
        self.rings = rings
        self.points = points
        point, nxt, prv = rings.point, rings.next, rings.prev
        self.convex = {}
        for n in nodes:
            self.convex[n] = orient2d(points[point[prv[n]]], points[point[n]], points[point[nxt[n]]]) > 0
        xs = [points[point[n]][0] for n in nodes]
        ys = [points[point[n]][1] for n in nodes]
        reflex = [n for n in nodes if not self.convex[n]]
        self.grid = Grid(min(xs), min(ys), max(xs), max(ys), max(len(reflex), 1))
        for n in reflex:
            self.grid.add_point(n, *points[point[n]])
        at = {}
        for n in nodes:
            at.setdefault(point[n], []).append(n)
        self.pinched = {pid: ns for pid, ns in at.items() if len(ns) > 1}

    def update_convexity(self, n):
        point, nxt, prv, points = self.rings.point, self.rings.next, self.rings.prev, self.points
        self.convex[n] = orient2d(points[point[prv[n]]], points[point[n]], points[point[nxt[n]]]) > 0

    def is_ear(self, b):
        rings, points = self.rings, self.points
        nxt, prv, point, alive = rings.next, rings.prev, rings.point, rings.alive
        if not self.convex[b]:
            return False
        a, c = prv[b], nxt[b]
        ia, ib, ic = point[a], point[b], point[c]
        pa, pb, pc = points[ia], points[ib], points[ic]
        if _strictly_inside_angle(pa, pb, pc, points[point[prv[a]]]):
            return False
        if _strictly_inside_angle(pc, pa, pb, points[point[nxt[c]]]):
            return False
        pinched = self.pinched
        for pid, apex, first, second in ((ia, pa, pb, pc), (ib, pb, pc, pa), (ic, pc, pa, pb)):
            others = pinched.get(pid)
            if others:
                for q in others:
                    if alive[q] and q != a and q != b and q != c and (
                            _strictly_inside_angle(apex, first, second, points[point[nxt[q]]])
                            or _strictly_inside_angle(apex, first, second, points[point[prv[q]]])):
                        return False
        x0 = min(pa[0], pb[0], pc[0])
        x1 = max(pa[0], pb[0], pc[0])
        y0 = min(pa[1], pb[1], pc[1])
        y1 = max(pa[1], pb[1], pc[1])
        convex = self.convex
        for q in self.grid.query_box(x0, y0, x1, y1):
            if not alive[q] or convex[q] or q == a or q == c:
                continue
            iq = point[q]
            if iq == ia or iq == ib or iq == ic:
                continue  # a corner point: its nodes passed the sector test above
            pq = points[iq]
            qx, qy = pq
            if qx < x0 or qx > x1 or qy < y0 or qy > y1:
                continue
            if orient2d(pa, pb, pq) >= 0 and orient2d(pb, pc, pq) >= 0 and orient2d(pc, pa, pq) >= 0:
                return False
        return True


def clip_ring(rings, start, points):
    """Triangulate the ring through node `start`; return triangles as triples of point ids (CCW)."""
    nodes = rings.nodes_of(start)
    if len(nodes) < 3:
        return []
    clipper = _Clipper(rings, nodes, points)
    triangles = []
    remaining = len(nodes)
    ear = start
    stop = start
    nxt, prv, point = rings.next, rings.prev, rings.point
    while remaining > 3:
        if clipper.is_ear(ear):
            a, c = prv[ear], nxt[ear]
            triangles.append((point[a], point[ear], point[c]))
            rings.remove(ear)
            remaining -= 1
            clipper.update_convexity(a)
            clipper.update_convexity(c)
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
