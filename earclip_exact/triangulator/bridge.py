"""Hole bridging: join every hole loop to the ring of its face by a two-way bridge (Eberly's method).

Holes are taken in lexicographic order of their smallest vertex M. The ray from M towards -x
first meets the boundary at a vertex P, or inside an edge at I; in the second case the visible
vertex is the one of smallest angle to the ray inside the triangle M, I, P (P the edge's end with
the smaller x), nearest to M on ties. Every hole whose M comes earlier is already part of a ring,
and no later hole reaches left of M, so the ray's first hit lies on the ring of M's face. Where
the ring visits the target point more than once, the node whose sector holds the direction
towards M is the one to join (an exact sector test), which is what keeps touching holes right.
"""
from fractions import Fraction

from predicates import SectorLocation, locate_in_sector, orient2d

from .boundary import ring_area_sign
from .ring import LinkedRings
from .spatial import Grid


def _sector_holds(rings, node, points, target):
    """True when the direction from node's point to `target` lies strictly inside node's sector."""
    apex = points[rings.point[node]]
    first = points[rings.point[rings.next[node]]]
    second = points[rings.point[rings.prev[node]]]
    return locate_in_sector(target, apex, first, second) is SectorLocation.INSIDE


def _node_towards(rings, candidates, points, target):
    """The one node among `candidates` whose sector holds the direction to `target`."""
    found = [n for n in candidates if _sector_holds(rings, n, points, target)]
    if len(found) != 1:
        raise AssertionError(f"bridge: {len(found)} nodes see the bridge direction, expected one")
    return found[0]


def _first_hit(m, points, segments, grid):
    """The first boundary point hit by the ray from point m towards -x.

    Returns ``("vertex", pid, x)`` or ``("edge", (a, b), x)`` with x the exact hit abscissa,
    or None when the ray meets nothing.
    """
    pm = points[m]
    mx, my = pm
    best = None
    seen = set()
    row = grid.row(my)
    for column, bucket in grid.column_bucket_lists(row, grid.column(mx), 0):
        if best is not None and column < grid.column(best[2]):
            break
        for k in bucket:
            if k in seen:
                continue
            seen.add(k)
            a, b = segments[k]
            pa, pb = points[a], points[b]
            ay, by = pa[1], pb[1]
            hit = None
            if ay == my and by == my:
                v = a if pa[0] > pb[0] else b
                if points[v][0] < mx:
                    hit = ("vertex", v, points[v][0])
            elif ay == my:
                if pa[0] < mx:
                    hit = ("vertex", a, pa[0])
            elif by == my:
                if pb[0] < mx:
                    hit = ("vertex", b, pb[0])
            elif (ay < my < by and orient2d(pa, pb, pm) < 0) or (by < my < ay and orient2d(pa, pb, pm) > 0):
                x = Fraction(pa[0]) + (Fraction(my) - Fraction(ay)) * (Fraction(pb[0]) - Fraction(pa[0])) \
                    / (Fraction(by) - Fraction(ay))
                hit = ("edge", (a, b), x)
            if hit is not None and (best is None or hit[2] > best[2]):
                best = hit
    return best


def _visible_vertex(m, hit, points, point_grid):
    """The vertex that M can see along the ray's hit edge (Eberly's rule, decided exactly).

    The hit point I = (x, My) lies inside edge ab and P is the end of ab with the smaller x. A
    point q is in the closed triangle M, I, P when it is on P's side of the horizontal line
    through M (the line MI), on M's side of the line ab (the line IP), and on the triangle's side
    of the line PM; so I itself is never constructed.
    """
    a, b = hit[1]
    pm = points[m]
    pa, pb = points[a], points[b]
    p = a if pa < pb else b
    pp = points[p]
    upper = pp[1] > pm[1]
    side_of_m = orient2d(pa, pb, pm)
    side_of_mp = orient2d(pp, pm, pa if p == b else pb)  # the triangle lies where the other end of ab is
    best = p
    for q in point_grid.query_box(pp[0], min(pp[1], pm[1]), pm[0], max(pp[1], pm[1])):
        if q == m or q == best:
            continue
        pq = points[q]
        if pq == pm or pq == pp or pq[0] >= pm[0]:
            continue
        if (pq[1] >= pm[1] if upper else pq[1] <= pm[1]) and \
                orient2d(pa, pb, pq) * side_of_m >= 0 and orient2d(pp, pm, pq) * side_of_mp >= 0:
            turn = orient2d(pm, points[best], pq)
            if (turn < 0 if upper else turn > 0):
                continue  # q is further from the ray than best
            if turn == 0 and not pq[0] > points[best][0]:
                continue  # same direction, not nearer
            best = q
    return best


def bridge_holes(boundary):
    """Link the boundary loops into one ring per face, holes joined by bridges.

    Returns
    -------
    rings : LinkedRings
    starts : list of int
        One node of each face's ring.
    """
    points = boundary.points
    rings = LinkedRings()
    outers, holes = [], []
    node_at = {}
    for loop in boundary.loops:
        first = rings.add_loop(loop)
        for k, pid in enumerate(loop):
            node_at.setdefault(pid, []).append(first + k)
        sign = ring_area_sign([points[p][0] for p in loop], [points[p][1] for p in loop])
        if sign > 0:
            outers.append(first)
        elif sign < 0:
            holes.append((min(loop, key=lambda pid: points[pid]), first, len(loop)))
        else:
            raise AssertionError("a boundary loop of zero area")
    if not holes:
        return rings, outers
    segments = []
    for loop in boundary.loops:
        segments.extend(zip(loop, loop[1:] + loop[:1]))
    all_points = list(node_at)
    xs = [points[p][0] for p in all_points]
    ys = [points[p][1] for p in all_points]
    box = (min(xs), min(ys), max(xs), max(ys))
    segment_grid = Grid(*box, len(segments))
    for k, (a, b) in enumerate(segments):
        _add_segment(segment_grid, k, points[a], points[b])
    point_grid = Grid(*box, len(all_points))
    for pid in all_points:
        point_grid.add_point(pid, *points[pid])
    holes.sort(key=lambda hole: points[hole[0]])
    for m, first, count in holes:
        pm = points[m]
        own = [n for n in node_at[m] if first <= n < first + count]
        left = (Fraction(pm[0]) - 1, Fraction(pm[1]))
        m_node = own[0] if len(own) == 1 else _node_towards(rings, own, points, left)
        hit = _first_hit(m, points, segments, segment_grid)
        if hit is None:
            raise AssertionError("bridge: a hole whose ray meets no boundary")
        r = hit[1] if hit[0] == "vertex" else _visible_vertex(m, hit, points, point_grid)
        r_node = _node_towards(rings, node_at[r], points, pm)
        m2, r2 = rings.split_in(r_node, m_node)
        node_at[m].append(m2)
        node_at[r].append(r2)
        segments.append((m, r))
        _add_segment(segment_grid, len(segments) - 1, pm, points[r])
    return rings, outers


def _add_segment(grid, k, pa, pb):
    grid.add_box(k, min(pa[0], pb[0]), min(pa[1], pb[1]), max(pa[0], pb[0]), max(pa[1], pb[1]))
