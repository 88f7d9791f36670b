"""The witness search: an exact point where the winding number leaves {0, 1}, and winding numbers.

``find_witness`` probes each sector around a suspect point and counts the winding number of the
probe exactly (``winding_at``, a ray cast along the probe's grid row). The strict builder uses it
to name where an ill-formed polygon fails, and to fix the base winding of each component; the
fill-rule builder uses ``winding_left_of`` for the same base.
"""
import functools
import math
import sys
from fractions import Fraction

import numpy as np
from predicates import orient2d, to_float

from .planar import bounding_box
from .spatial import Grid


_FLOAT_MAX = sys.float_info.max


def _half(dx, dy):
    """0 for directions in the upper half-plane (angle in [0, pi)), 1 for the lower one."""
    return 0 if dy > 0 or (dy == 0 and dx > 0) else 1


def _ray_hit(base, d, a, b):
    """Smallest s > 0 with base + s d on the closed segment ab, or None (all exact Fractions)."""
    bx, by = base
    dx, dy = d
    ax, ay = Fraction(a[0]), Fraction(a[1])
    ex, ey = Fraction(b[0]) - ax, Fraction(b[1]) - ay
    denom = dx * ey - dy * ex
    wx, wy = ax - bx, ay - by
    if denom == 0:
        if wx * dy - wy * dx != 0:
            return None  # parallel lines
        hits = []
        for qx, qy in ((ax, ay), (ax + ex, ay + ey)):  # collinear: the endpoints ahead
            s = ((qx - bx) * dx + (qy - by) * dy) / (dx * dx + dy * dy)
            if s > 0:
                hits.append(s)
        return min(hits) if hits else None
    s = (wx * ey - wy * ex) / denom
    t = (wx * dy - wy * dx) / denom
    return s if s > 0 and 0 <= t <= 1 else None


def find_witness(bases, edges, points):
    """A point near one of `bases`, on no edge, whose winding number is outside {0, 1}.

    Around each base point, one probe goes into each sector between the edges through it, at
    half the distance to the nearest other edge along the probe, so the probe lands in the face
    that the sector opens into; its winding number is then counted exactly. Returns
    (point, winding) or None. Candidate edges come from float boxes (numpy, a filter only: a
    monotone rounding never drops a true candidate), every decision is exact.
    """
    boxes = EdgeBoxes(edges, points)
    for base in bases:
        base = (Fraction(base[0]), Fraction(base[1]))
        through, directions = _edges_through(base, edges, points, boxes)
        for d in _sector_probes(directions):
            p = _probe_point(base, d, through, edges, points, boxes)
            w = _winding_by_boxes(p, edges, points, boxes)
            if w not in (0, 1):
                return p, w
    return None


class EdgeBoxes:
    """Float bounding boxes of the edges in numpy arrays: candidate edges for a box or a row."""

    def __init__(self, edges, points):
        approx = np.array([(_approx(x), _approx(y)) for x, y in points], dtype=np.float64).reshape(-1, 2)
        ends = np.array(edges, dtype=np.int64).reshape(-1, 2)
        pa, pb = approx[ends[:, 0]], approx[ends[:, 1]]
        self.lo = np.minimum(pa, pb)
        self.hi = np.maximum(pa, pb)

    def query(self, x0, y0, x1, y1):
        """Indices of the edges whose box meets the closed box (a superset of the true ones)."""
        x0, y0, x1, y1 = _approx(x0), _approx(y0), _approx(x1), _approx(y1)
        lo, hi = self.lo, self.hi
        keep = (lo[:, 0] <= x1) & (hi[:, 0] >= x0) & (lo[:, 1] <= y1) & (hi[:, 1] >= y0)
        return np.flatnonzero(keep).tolist()

    def row_left(self, px, py):
        """Indices of the edges that may cross the horizontal line through (px, py) at or left of it."""
        x, y = _approx(px), _approx(py)
        lo, hi = self.lo, self.hi
        keep = (lo[:, 1] <= y) & (hi[:, 1] >= y) & (lo[:, 0] <= x)
        return np.flatnonzero(keep).tolist()


def _approx(value):
    """Float approximation, monotone in the exact value, clamped to the finite range."""
    if type(value) is float:
        return value
    try:
        f = to_float(value)
    except OverflowError:
        f = math.inf if value > 0 else -math.inf
    return min(max(f, -_FLOAT_MAX), _FLOAT_MAX)


def _winding_by_boxes(p, edges, points, boxes):
    """Winding number at p (``winding_at``'s rule) over the candidate edges of p's row."""
    return sum(_crossing_left(p, edges[k], points) for k in boxes.row_left(p[0], p[1]))


def _crossing_left(p, edge, points):
    """-1, 0 or +1: what directed `edge` adds to the winding number at p (it crosses the
    horizontal line through p strictly left of p, half-open at its ends)."""
    a, b = edge
    py = p[1]
    ay = points[a][1]
    by = points[b][1]
    if ay <= py < by:
        return -1 if orient2d(points[a], points[b], p) < 0 else 0
    if by <= py < ay:
        return 1 if orient2d(points[a], points[b], p) > 0 else 0
    return 0


def _edges_through(base, edges, points, boxes):
    """The edges whose closed segment holds base, and the directions from base to their ends."""
    through, directions = set(), []
    for k in boxes.query(base[0], base[1], base[0], base[1]):
        a, b = edges[k]
        pa, pb = points[a], points[b]
        if _ray_through_base(base, pa, pb):
            through.add(k)
            directions.extend((Fraction(q[0]) - base[0], Fraction(q[1]) - base[1]) for q in (pa, pb) if q != base)
    return through, directions


def _probe_point(base, d, through, edges, points, boxes):
    """The point half way from base, along d (at most to base + d), to the nearest other edge."""
    end = (base[0] + d[0], base[1] + d[1])
    nearest = Fraction(1)
    for k in set(boxes.query(min(base[0], end[0]), min(base[1], end[1]),
                             max(base[0], end[0]), max(base[1], end[1]))) - through:
        a, b = edges[k]
        hit = _ray_hit(base, d, points[a], points[b])
        if hit is not None and hit < nearest:
            nearest = hit
    t = nearest / 2
    return (base[0] + t * d[0], base[1] + t * d[1])


def _ray_through_base(base, a, b):
    """True when the closed segment ab contains base (such edges bound the probe's sector)."""
    return orient2d(a, b, base) == 0 and min(a, b) <= base <= max(a, b)


def _sector_probes(directions):
    """One direction strictly inside each sector between the given directions (or 4 if none)."""
    if not directions:
        return [(Fraction(1), Fraction(0)), (Fraction(0), Fraction(1)),
                (Fraction(-1), Fraction(0)), (Fraction(0), Fraction(-1))]
    origin = (Fraction(0), Fraction(0))
    unique = []
    for d in directions:
        if not any(orient2d(origin, d, u) == 0 and _half(*d) == _half(*u) for u in unique):
            unique.append(d)

    def compare(p, q):
        hp, hq = _half(*p), _half(*q)
        if hp != hq:
            return hp - hq
        return -int(orient2d(origin, p, q))

    unique.sort(key=functools.cmp_to_key(compare))
    probes = []
    for i, d1 in enumerate(unique):
        d2 = unique[(i + 1) % len(unique)]
        turn = orient2d(origin, d1, d2)
        if len(unique) > 1 and turn > 0:
            probes.append((d1[0] + d2[0], d1[1] + d2[1]))  # inside a convex sector
        else:
            probes.append((-d1[1], d1[0]))  # a sector of pi or more: turn d1 by 90 degrees
    return probes


def edge_grid(edges, points):
    """A grid of the edges' bounding boxes, for ``winding_at`` and the probes of ``find_witness``."""
    grid = Grid(*bounding_box(points), len(edges))
    for k, (a, b) in enumerate(edges):
        pa, pb = points[a], points[b]
        grid.add_box(k, min(pa[0], pb[0]), min(pa[1], pb[1]), max(pa[0], pb[0]), max(pa[1], pb[1]))
    return grid


def winding_at(p, edges, points, grid):
    """Winding number of the directed edges at point p, edges through p excluded.

    Counts the edges that cross the horizontal line through p strictly to its left, with the
    usual half-open rule for endpoints on the line, using only the grid cells of p's row. For a
    point on no edge this is its winding number; for a vertex, the winding number just left of it
    as seen by the other edges.
    """
    px, py = p
    seen = set()
    w = 0
    row = grid.row(py)
    for _, bucket in grid.column_bucket_lists(row, grid.column(px), 0):
        for k in bucket:
            if k in seen:
                continue
            seen.add(k)
            w += _crossing_left(p, edges[k], points)
    return w


def winding_left_of(pid, edges, points, grid):
    """Winding number just left of point `pid` as seen by the edges not through it (``winding_at``)."""
    return winding_at(points[pid], edges, points, grid)

