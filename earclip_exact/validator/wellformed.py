"""The fast proof that w is 0 or 1, for a triangulation whose chain already matches the boundary.

When every triangle is counter-clockwise and non-degenerate and the triangles' chain equals the
oriented boundary, the coverage count equals w everywhere; then "no two triangles overlap" is the
statement w <= 1 about the rings alone. This module proves it in linear time with numpy (or says
it cannot), instead of testing pairs of triangles, which is quadratic for fans of long slivers.
Everything is decided by orient2d on input points and exact comparisons of float coordinates.
"""
import numpy as np

from .geometry import Grid, box_pairs, boxes, orient_rows, orient_rows_shared


def prove_well_formed(problem, tri, edges):
    """True when w is 0 or 1 everywhere, proven from the triangles; False when not, or not proven here.

    Only for the case where the triangles are counter-clockwise, non-degenerate and their chain
    equals the boundary, so that the coverage count equals w everywhere. Then w leaves {0, 1}
    only on a face of the arrangement of the ring pieces, and every such face lies beside a
    piece. The ring edges are split at the input vertices inside them (a proper crossing gives up:
    False); pieces are merged by id, and w beside one piece of each chain of pieces (joined at
    vertices of degree 2) is the number of triangles containing the point just after the piece's
    start, on its left -- a point of the form a + e*(b - a) + e**2*rot90(b - a), for which "inside"
    is decided by orient2d on input points alone, all rows at once. The rest is numpy.
    """
    if not problem.float_exact:
        return False
    u, v = edges
    pieces = split_at_vertices(problem, u, v)
    if pieces is None:
        return False
    p, q, mult = pieces
    if len(p) == 0:
        return True
    if (mult > 1).any():
        return False
    starts = chain_starts(p, q, len(problem.xy))
    cover = cover_just_after(problem, tri, p[starts], q[starts])
    return bool(((cover == 0) | (cover == 1)).all() and ((cover - mult[starts] == 0) | (cover - mult[starts] == 1)).all())


def lex_less(xy, i, j):
    """Row-wise exact lexicographic (x, then y) comparison of points i and j: i < j."""
    return (xy[i, 0] < xy[j, 0]) | ((xy[i, 0] == xy[j, 0]) & (xy[i, 1] < xy[j, 1]))


def a_proper_crossing(problem, u, v):
    """The indices (e, f) of two directed edges that cross at a point inside both, or None."""
    if len(u) < 2:
        return None
    i, j = box_pairs(boxes(problem.xy, u, v), strict=False)
    a, b, c, d = u[i], v[i], u[j], v[j]
    o1, o2 = orient_rows_shared(problem, a, b, c), orient_rows_shared(problem, a, b, d)
    crossing = np.flatnonzero(o1 * o2 < 0)
    o3 = orient_rows_shared(problem, c[crossing], d[crossing], a[crossing])
    o4 = orient_rows_shared(problem, c[crossing], d[crossing], b[crossing])
    crossing = crossing[o3 * o4 < 0]
    return (int(i[crossing[0]]), int(j[crossing[0]])) if len(crossing) else None


def split_at_vertices(problem, u, v):
    """Pieces (p, q, multiplicity > 0) of the directed edges split at vertices inside them, merged by id.

    None when two edges cross properly (a crossing point is not an input vertex).
    """
    xy = problem.xy
    n = len(xy)
    if len(u) == 0:
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, empty
    i, j = box_pairs(boxes(xy, u, v), strict=False)
    a, b, c, d = u[i], v[i], u[j], v[j]
    o1, o2 = orient_rows_shared(problem, a, b, c), orient_rows_shared(problem, a, b, d)
    o3, o4 = orient_rows_shared(problem, c, d, a), orient_rows_shared(problem, c, d, b)
    if ((o1 * o2 < 0) & (o3 * o4 < 0)).any():
        return None
    forward = lex_less(xy, u, v)
    e_lo, e_hi = np.where(forward, u, v), np.where(forward, v, u)
    split_edge, split_point = [], []
    for zero, point, edge, e_u, e_v in ((o1 == 0, c, i, a, b), (o2 == 0, d, i, a, b),
                                         (o3 == 0, a, j, c, d), (o4 == 0, b, j, c, d)):
        rows = np.flatnonzero(zero & (point != e_u) & (point != e_v))  # on the line, not an end
        point, edge = point[rows], edge[rows]
        inside = lex_less(xy, e_lo[edge], point) & lex_less(xy, point, e_hi[edge])
        split_edge.append(edge[inside])
        split_point.append(point[inside])
    split_edge, split_point = np.concatenate(split_edge), np.concatenate(split_point)
    tails, heads = [u], [v]
    keep = np.ones(len(u), dtype=bool)
    if len(split_edge):
        order = np.lexsort((split_point, split_edge))
        split_edge, split_point = split_edge[order], split_point[order]
        fresh = np.r_[True, (split_edge[1:] != split_edge[:-1]) | (split_point[1:] != split_point[:-1])]
        split_edge, split_point = split_edge[fresh], split_point[fresh]
        for e in np.unique(split_edge).tolist():
            inner = split_point[split_edge == e]
            forward = bool(lex_less(xy, np.array([u[e]]), np.array([v[e]]))[0])
            sign = 1.0 if forward else -1.0
            inner = inner[np.lexsort((sign * xy[inner, 1], sign * xy[inner, 0]))]
            path = np.r_[u[e], inner, v[e]]
            tails.append(path[:-1])
            heads.append(path[1:])
            keep[e] = False
        tails[0], heads[0] = u[keep], v[keep]
    t, h = np.concatenate(tails), np.concatenate(heads)
    lo, hi = np.minimum(t, h), np.maximum(t, h)
    key, inverse = np.unique(lo * n + hi, return_inverse=True)
    total = np.bincount(inverse, weights=np.where(t < h, 1, -1), minlength=len(key)).astype(np.int64)
    nonzero = total != 0
    key, total = key[nonzero], total[nonzero]
    lo, hi = key // n, key % n
    p = np.where(total > 0, lo, hi)
    q = np.where(total > 0, hi, lo)
    return p, q, np.abs(total)


def chain_starts(p, q, n):
    """One piece of each chain of pieces p -> q joined at vertices of degree 2 (numpy pointer jumping)."""
    degree = np.bincount(p, minlength=n) + np.bincount(q, minlength=n)
    out_of = np.full(n, -1, dtype=np.int64)
    out_of[p] = np.arange(len(p))
    nxt = np.where(degree[q] == 2, out_of[q], -1)
    starts = np.flatnonzero(degree[p] != 2)  # chains that begin at a special vertex
    ended = nxt < 0
    label = np.arange(len(p))
    hop = np.where(ended, np.arange(len(p)), nxt)
    for _ in range(max(1, int(len(p)).bit_length())):
        ended = ended | ended[hop]
        label = np.minimum(label, label[hop])
        hop = hop[hop]
    loops = np.unique(label[~ended])  # closed chains through degree-2 vertices only
    return np.concatenate([starts, loops])


def cover_just_after(problem, tri, a, b):
    """For each directed piece a -> b (input points): how many triangles contain a + e*(b-a) + e**2*rot90(b-a)."""
    xy = problem.xy
    box = boxes(xy, tri[:, 0], tri[:, 1], tri[:, 2])
    xmin, xmax, ymin, ymax = box
    grid = Grid(box)
    px, py = xy[a, 0], xy[a, 1]
    rows, cols = grid.boxes_at(px, py)
    for t in grid.big.tolist():
        hit = np.flatnonzero((xmin[t] <= px) & (px <= xmax[t]) & (ymin[t] <= py) & (py <= ymax[t]))
        rows, cols = np.r_[rows, hit], np.r_[cols, np.full(len(hit), t)]
    held = (xmin[cols] <= px[rows]) & (px[rows] <= xmax[cols]) & (ymin[cols] <= py[rows]) & (py[rows] <= ymax[cols])
    rows, cols = rows[held], cols[held]
    inside = np.ones(len(rows), dtype=bool)
    qa, qb = a[rows], b[rows]
    for k in range(3):
        ti, tj = tri[cols, k], tri[cols, (k + 1) % 3]
        side = np.zeros(len(rows), dtype=np.int64)
        ask = np.flatnonzero((ti != qa) & (tj != qa))  # a corner of the edge: on its line
        side[ask] = orient_rows(problem, ti[ask], tj[ask], qa[ask])
        tie = np.flatnonzero(side == 0)
        ask = tie[(ti[tie] != qb[tie]) & (tj[tie] != qb[tie])]
        side[ask] = orient_rows(problem, ti[ask], tj[ask], qb[ask])
        tie = tie[side[tie] == 0]  # edge collinear with the piece: same direction means left
        side[tie] = np.where(lex_less(xy, ti[tie], tj[tie]) == lex_less(xy, qa[tie], qb[tie]), 1, -1)
        inside &= side > 0
    return np.bincount(rows[inside], minlength=len(a))
