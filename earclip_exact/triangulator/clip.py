"""Ear clipping of one weakly simple ring, every decision exact.

The ring is counter-clockwise with the region on its left, may visit a point more than once
(where it touches itself, and at both ends of each bridge), and no point of it lies in the open
interior of one of its edges. Node b, between a and c, is an ear when

1. a, b, c turn strictly counter-clockwise;
2. no other node's point lies in the closed triangle abc, except at its corners (a point on the
   open diagonal ac is refused too: that would leave a T-junction);
3. at each corner, no other node visiting that point has an edge pointing strictly into the
   triangle's angle there (the sector test for points the ring visits more than once), nor
   does a's other edge or c's other edge; and none of those edges ends on the open diagonal.

Then the triangle's interior and open diagonal hold no boundary point: an edge meeting the
interior would need an endpoint inside, or to cross a side (no crossings exist), or to leave a
corner into the angle (refused by 3). Cutting the ear keeps the ring weakly simple and keeps
every point off the open interior of every edge. Such an ear always exists while more than three
nodes remain: any triangulation of the face with the bridges as edges has a tree as its dual graph
(the cut face is simply connected and has no interior vertices), and a leaf of that tree is an
ear that passes all three tests. So the queue below always holds one; not finding one is a bug,
reported as such, never guessed around.

Test 2 looks only at strictly reflex nodes (earcut's reflex-vertex rule), once test 3 also refuses
a corner edge that runs along the open diagonal. Why that suffices: let H be the largest distance
from the line ac, towards b, of a point in the triangle off its corners, and L the parallel to ac
at that distance. The part of the triangle beyond L holds no boundary (an edge there would need
an endpoint there, a crossing, or to leave a corner into the angle), so it lies in the region, and
at a point p on L the node whose sector holds the direction towards b has both edges on or below
L: it is reflex, or flat with both edges along L. Follow such a straight run along L; it cannot
leave the triangle through a side, so it ends at a node on L whose second edge turns below L and
whose sector therefore spans more than a straight angle: a strictly reflex node. For H = 0 (points
only on the diagonal) the run may instead reach a or c, and test 3 refuses that edge. Cutting an
ear only shrinks the angles at a and c, so a node never turns more reflex, and the set of nodes
to look at only shrinks.
"""
from collections import deque

import numpy as np
from predicates import orient2d, orient2d_batch

from .spatial import Grid


_BATCH = 24  # from this many candidates on, one vectorized exact test beats a Python loop


class NoEarError(AssertionError):
    """Internal error: a ring with more than three nodes and no ear (a bug, never expected)."""


def _strictly_inside_angle(apex, first, second, d):
    """True when point d lies strictly inside the convex angle from ray apex->first to apex->second."""
    return orient2d(apex, first, d) > 0 and orient2d(apex, second, d) < 0


def _enters(apex, first, second, d, pa, pc):
    """True when an edge from a corner `apex` to d enters the triangle: d strictly inside the angle
    there, or d on the open diagonal pa-pc (a straight run along the diagonal)."""
    if _strictly_inside_angle(apex, first, second, d):
        return True
    return (d != pa and d != pc and orient2d(pa, pc, d) == 0
            and min(pa[0], pc[0]) <= d[0] <= max(pa[0], pc[0])
            and min(pa[1], pc[1]) <= d[1] <= max(pa[1], pc[1]))


class _Clipper:
    """The state of clipping one ring: the turn at each node, the strictly reflex nodes in a grid, and
    the points visited more than once."""

    def __init__(self, rings, nodes, points):
        self.rings = rings
        self.points = points
        point, nxt, prv = rings.point, rings.next, rings.prev
        self.turn = {}
        for n in nodes:
            self.turn[n] = orient2d(points[point[prv[n]]], points[point[n]], points[point[nxt[n]]])
        xs = [points[point[n]][0] for n in nodes]
        ys = [points[point[n]][1] for n in nodes]
        reflex = [n for n in nodes if self.turn[n] < 0]
        self.grid = Grid(min(xs), min(ys), max(xs), max(ys), max(len(reflex), 1))
        for n in reflex:
            self.grid.add_point(n, *points[point[n]])
        at = {}
        for n in nodes:
            at.setdefault(point[n], []).append(n)
        self.pinched = {pid: ns for pid, ns in at.items() if len(ns) > 1}
        floats = all(type(x) is float for x in xs) and all(type(y) is float for y in ys)
        self.row_of = {n: k for k, n in enumerate(nodes)} if floats else None
        self.xy = np.column_stack([xs, ys]) if floats else None

    def update_convexity(self, n):
        point, nxt, prv, points = self.rings.point, self.rings.next, self.rings.prev, self.points
        self.turn[n] = orient2d(points[point[prv[n]]], points[point[n]], points[point[nxt[n]]])

    def blocker(self, b):
        """None when node b is an ear; otherwise a node whose change could make it one.

        That is b itself when b is not strictly convex, the node lying in b's triangle, the
        pinched node whose edge enters it, or the corner (a or c) whose other edge does.
        """
        rings, points = self.rings, self.points
        nxt, prv, point, alive = rings.next, rings.prev, rings.point, rings.alive
        if self.turn[b] <= 0:
            return b
        a, c = prv[b], nxt[b]
        ia, ib, ic = point[a], point[b], point[c]
        pa, pb, pc = points[ia], points[ib], points[ic]
        if _enters(pa, pb, pc, points[point[prv[a]]], pa, pc):
            return a
        if _enters(pc, pa, pb, points[point[nxt[c]]], pa, pc):
            return c
        pinched = self.pinched
        for pid, apex, first, second in ((ia, pa, pb, pc), (ib, pb, pc, pa), (ic, pc, pa, pb)):
            others = pinched.get(pid)
            if others:
                for q in others:
                    if alive[q] and q != a and q != b and q != c and (
                            _enters(apex, first, second, points[point[nxt[q]]], pa, pc)
                            or _enters(apex, first, second, points[point[prv[q]]], pa, pc)):
                        return q
        x0 = min(pa[0], pb[0], pc[0])
        x1 = max(pa[0], pb[0], pc[0])
        y0 = min(pa[1], pb[1], pc[1])
        y1 = max(pa[1], pb[1], pc[1])
        turn = self.turn
        candidates = []
        for q in self.grid.query_box_kept(x0, y0, x1, y1, lambda q: alive[q] and turn[q] < 0):
            if q == a or q == c:
                continue
            iq = point[q]
            if iq == ia or iq == ib or iq == ic:
                continue  # a corner point: its nodes passed the sector test above
            qx, qy = points[iq]
            if x0 <= qx <= x1 and y0 <= qy <= y1:
                candidates.append(q)
        if len(candidates) >= _BATCH and self.xy is not None:
            return self._first_inside_batch(candidates, pa, pb, pc)
        for q in candidates:
            pq = points[point[q]]
            if orient2d(pa, pb, pq) >= 0 and orient2d(pb, pc, pq) >= 0 and orient2d(pc, pa, pq) >= 0:
                return q
        return None

    def _first_inside_batch(self, candidates, pa, pb, pc):
        """The first candidate node in the closed triangle pa, pb, pc (one orient2d_batch call each side)."""
        q = self.xy[[self.row_of[n] for n in candidates]]
        k = len(q)
        pa = np.broadcast_to(np.array(pa, dtype=np.float64), (k, 2))
        pb = np.broadcast_to(np.array(pb, dtype=np.float64), (k, 2))
        pc = np.broadcast_to(np.array(pc, dtype=np.float64), (k, 2))
        inside = ((orient2d_batch(pa, pb, q) >= 0) & (orient2d_batch(pb, pc, q) >= 0)
                  & (orient2d_batch(pc, pa, q) >= 0))
        hits = np.flatnonzero(inside)
        return candidates[int(hits[0])] if len(hits) else None


def clip_ring(rings, start, points):
    """Triangulate the ring through node `start`; return triangles as triples of point ids (CCW).

    Candidates wait in a first-in first-out queue, in ring order at first. A node that fails the
    ear test waits on the node that blocked it, and goes back into the queue when that node
    changes (a neighbour of it is cut, which may turn it convex or move its edges) or is cut
    itself; the two neighbours of every cut ear go back too. So every node whose answer may have
    changed is tested again, and a node is tested O(1) times per change near it, not once per
    pass around the ring. Should the queue run dry while more than three nodes remain, every node
    is tested once more before the ring is declared to have no ear (which would be a bug).
    """
    nodes = rings.nodes_of(start)
    if len(nodes) < 3:
        return []
    clipper = _Clipper(rings, nodes, points)
    nxt, prv, point, alive = rings.next, rings.prev, rings.point, rings.alive
    triangles = []
    remaining = len(nodes)
    queue = deque(nodes)
    queued = set(nodes)
    waiting = {}

    def wake(n):
        for w in waiting.pop(n, ()):
            if alive[w] and w not in queued:
                queue.append(w)
                queued.add(w)

    def push(n):
        if n not in queued:
            queue.append(n)
            queued.add(n)

    while remaining > 3:
        if not queue:
            ring = [n for n in rings.nodes_of(next(n for n in nodes if alive[n]))]
            if all(clipper.blocker(n) is not None for n in ring):
                raise NoEarError(f"no ear in a ring of {remaining} nodes")
            queue.extend(ring)
            queued.update(ring)
        b = queue.popleft()
        queued.discard(b)
        if not alive[b]:
            continue
        blocker = clipper.blocker(b)
        if blocker is not None:
            if blocker != b:
                waiting.setdefault(blocker, {})[b] = None  # an ordered set: each waits once
            continue
        a, c = prv[b], nxt[b]
        triangles.append((point[a], point[b], point[c]))
        rings.remove(b)
        remaining -= 1
        clipper.update_convexity(a)
        clipper.update_convexity(c)
        for n in (c, a):
            push(n)
            wake(n)
        wake(b)
    b = next(n for n in nodes if alive[n])
    a, c = prv[b], nxt[b]
    if orient2d(points[point[a]], points[point[b]], points[point[c]]) <= 0:
        raise NoEarError("the last three nodes of a ring do not form a counter-clockwise triangle")
    triangles.append((point[a], point[b], point[c]))
    return triangles
