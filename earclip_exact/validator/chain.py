"""The 1-chain of the triangles' directed edges minus the oriented boundary, reduced exactly.

First edges with the same two endpoints cancel by point id (numpy, all of them at once). What is
left -- collinear splits, T-junctions, defects -- is grouped by exact supporting line; on each line
the signed multiplicities are summed over the elementary intervals between all endpoints on it.
A nonzero interval is a piece where the triangles' boundary does not match the region's.
"""
from dataclasses import dataclass
from fractions import Fraction

import numpy as np


@dataclass
class ResidualEdge:
    """A pair of point ids u < v whose triangle and boundary multiplicities (direction u -> v) differ."""

    u: int
    v: int
    triangle_mult: int
    boundary_mult: int


@dataclass
class Piece:
    """A segment of a supporting line where the chain does not vanish, canonical direction start -> end.

    ``triangle_mult`` and ``boundary_mult`` are the signed multiplicities (direction start -> end) of
    triangle edges and of the oriented boundary over the whole piece.
    """

    start: tuple
    end: tuple
    triangle_mult: int
    boundary_mult: int


def oriented_boundary_edges(rings, orientations):
    """The directed edges (u, v) of the oriented boundary: rings with their signs, zero-length edges dropped.

    ``orientations[k]`` is +1 to keep ring k as given, -1 to reverse it, 0 to leave it out.
    """
    kept = [(ids, sign) for ids, sign in zip(rings, orientations) if sign != 0 and len(ids) >= 2]
    if not kept:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    lengths = np.array([len(ids) for ids, _ in kept], dtype=np.int64)
    a = np.concatenate([ids for ids, _ in kept])
    b = a[next_in_ring(lengths)]
    reverse = np.repeat(np.array([sign < 0 for _, sign in kept]), lengths)
    a, b = np.where(reverse, b, a), np.where(reverse, a, b)
    keep = a != b
    return a[keep], b[keep]


def next_in_ring(lengths):
    """For rings laid end to end with these lengths: the position of each vertex's successor."""
    lengths = np.asarray(lengths, dtype=np.int64)
    nxt = np.arange(1, int(lengths.sum()) + 1)
    starts = np.cumsum(lengths) - lengths
    nxt[starts + lengths - 1] = starts
    return nxt


def triangle_edges(triangles):
    """The directed edges of every triangle, in order (t, 0), (t, 1), (t, 2): arrays u, v of length 3m."""
    u = triangles.reshape(-1)
    v = triangles[:, [1, 2, 0]].reshape(-1)
    return u, v


def cancel_by_id(tri_u, tri_v, bnd_u, bnd_v):
    """Sum triangle (+) and boundary multiplicities per unordered id pair; return the pairs that do not vanish.

    Returns a list of ResidualEdge and, for each triangle edge (index into tri_u), whether it
    survived (it lies on a residual pair).
    """
    n = int(max(tri_u.max(initial=-1), tri_v.max(initial=-1), bnd_u.max(initial=-1),
                bnd_v.max(initial=-1))) + 1
    u = np.concatenate([tri_u, bnd_u])
    v = np.concatenate([tri_v, bnd_v])
    is_tri = np.zeros(len(u), dtype=bool)
    is_tri[:len(tri_u)] = True
    nonzero = u != v
    lo, hi = np.minimum(u, v), np.maximum(u, v)
    sign = np.where(u < v, 1, -1) * nonzero
    key = lo * n + hi
    uniq, inverse = np.unique(key, return_inverse=True)
    t_sum = np.bincount(inverse, weights=sign * is_tri, minlength=len(uniq)).astype(np.int64)
    b_sum = np.bincount(inverse, weights=sign * ~is_tri, minlength=len(uniq)).astype(np.int64)
    bad = np.flatnonzero((t_sum != b_sum) & (uniq // n != uniq % n))
    residual = [ResidualEdge(int(uniq[k] // n), int(uniq[k] % n), int(t_sum[k]), int(b_sum[k]))
                for k in bad.tolist()]
    survived = np.zeros(len(uniq), dtype=bool)
    survived[bad] = True
    return residual, survived[inverse[:len(tri_u)]] & nonzero[:len(tri_u)]


def supporting_line(p, q):
    """An exact key of the line through the distinct points p < q (Fractions): slope and intercept, or x."""
    dx, dy = q[0] - p[0], q[1] - p[1]
    if dx == 0:
        return ("vertical", p[0])
    slope = dy / dx
    return ("slope", slope, p[1] - slope * p[0])


def reduce_on_lines(residual, exact_point):
    """Sum the residual chain over elementary intervals of each supporting line.

    Parameters
    ----------
    residual : list of ResidualEdge
    exact_point : callable
        Point id -> (Fraction, Fraction).

    Returns
    -------
    pieces : list of Piece
        Maximal runs of intervals with the same nonzero chain value.
    lines : dict
        Line key -> (sorted endpoints, list of (start index, end index, ResidualEdge, direction)),
        kept so that callers can find points lying inside edges.
    """
    lines = {}
    for edge in residual:
        p, q = exact_point(edge.u), exact_point(edge.v)
        direction = 1
        if q < p:
            p, q, direction = q, p, -1
        lines.setdefault(supporting_line(p, q), []).append((p, q, edge, direction))
    pieces, layout = [], {}
    for key, segments in lines.items():
        points = sorted({p for s in segments for p in s[:2]})
        index = {p: i for i, p in enumerate(points)}
        d_t = np.zeros(len(points), dtype=np.int64)
        d_b = np.zeros(len(points), dtype=np.int64)
        placed = []
        for p, q, edge, direction in segments:
            i, j = index[p], index[q]
            d_t[i] += direction * edge.triangle_mult
            d_t[j] -= direction * edge.triangle_mult
            d_b[i] += direction * edge.boundary_mult
            d_b[j] -= direction * edge.boundary_mult
            placed.append((i, j, edge, direction))
        layout[key] = (points, placed)
        t_run, b_run = np.cumsum(d_t)[:-1].tolist(), np.cumsum(d_b)[:-1].tolist()
        pieces.extend(runs_to_pieces(points, t_run, b_run))
    return pieces, layout


def runs_to_pieces(points, t_run, b_run):
    """Maximal runs of elementary intervals with the same nonzero (triangle, boundary) values."""
    pieces, start = [], None
    for k in range(len(t_run) + 1):
        value = (t_run[k], b_run[k]) if k < len(t_run) else None
        if start is not None and value != (t_run[start], b_run[start]):
            pieces.append(Piece(points[start], points[k], t_run[start], b_run[start]))
            start = None
        if start is None and value is not None and value[0] != value[1]:
            start = k
    return pieces


def area_of_residual(residual, exact_point):
    """Exact signed area of the residual chain: area of the triangles minus the integral of w.

    By Green's theorem the area enclosed by a closed 1-chain is half the sum of cross(p, q) over
    its directed segments; edges that cancel by id contribute nothing.
    """
    total = Fraction(0)
    for edge in residual:
        (px, py), (qx, qy) = exact_point(edge.u), exact_point(edge.v)
        total += (edge.triangle_mult - edge.boundary_mult) * (px * qy - py * qx)
    return total / 2
