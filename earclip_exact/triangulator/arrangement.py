"""The exact segment arrangement: split directed edges at every point where they meet another edge.

Given edges between exact points, the pieces returned have no point of the arrangement in their
open interiors: every edge is cut at each input point lying inside it and at each proper crossing
with another edge, whose point is constructed exactly (a pair of Fractions). A constructed point
equal to an existing one is that point (one id per exact point), so three edges crossing at one
point, or a crossing on an input vertex, give one vertex.

Candidate pairs come from a uniform grid over the edges' bounding boxes (``spatial.Grid``, a
filter on float approximations only): each pair whose boxes meet is tested once, in the grid cell
holding the lower-left corner of the boxes' intersection, and decided by exact predicates. The
work is about the number of edges plus the number of pairs sharing a cell, so short edges (the
usual case) cost O(n + k) for k crossings; edges spanning many cells cost more.
"""
import math
from fractions import Fraction

import numpy as np
from predicates import orient2d, to_float

from .planar import bounding_box
from .spatial import Grid


def _strictly_inside(p, a, b):
    """For p collinear with a and b: True when p lies in the open segment ab."""
    if p == a or p == b:
        return False
    return (min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def crossing_point(a, b, c, d):
    """The exact common point of segments ab and cd, which must cross properly, as Fractions.

    Examples
    --------
    >>> crossing_point((0, 0), (2, 2), (0, 2), (2, 0))
    (Fraction(1, 1), Fraction(1, 1))
    """
    coordinates = [Fraction(v) for v in (a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1])]
    scale = math.lcm(*(v.denominator for v in coordinates))  # integers in units of 1/scale
    ax, ay, bx, by, cx, cy, dx, dy = (v.numerator * (scale // v.denominator) for v in coordinates)
    rx, ry = bx - ax, by - ay
    sx, sy = dx - cx, dy - cy
    denominator = rx * sy - ry * sx
    t = (cx - ax) * sy - (cy - ay) * sx  # the parameter along ab is t / denominator
    return (Fraction(ax * denominator + t * rx, denominator * scale),
            Fraction(ay * denominator + t * ry, denominator * scale))


class _Splitter:
    """The points found inside each edge, and the point ids of constructed crossings."""

    def __init__(self, points, edges):
        self.points = points
        self.edges = edges
        self.ids = {p: pid for pid, p in enumerate(points)}  # Fraction(1, 2) == 0.5, same hash
        self.inside = {}  # edge index -> point ids in its open interior
        self.crossings = 0

    def point_id(self, p):
        """The id of exact point p, adding it as a new point when it is not there yet."""
        pid = self.ids.get(p)
        if pid is None:
            pid = self.ids[p] = len(self.points)
            self.points.append(p)
        return pid

    def mark(self, k, pid):
        self.inside.setdefault(k, []).append(pid)

    def meet(self, i, j):
        """Record how edges i and j meet: a proper crossing, or endpoints lying inside the other."""
        a, b = self.edges[i]
        c, d = self.edges[j]
        points = self.points
        pa, pb, pc, pd = points[a], points[b], points[c], points[d]
        if a == c or a == d or b == c or b == d:
            self.meet_at_shared_end(i, j)
            return
        o1 = orient2d(pa, pb, pc)
        o2 = orient2d(pa, pb, pd)
        if o1 == o2 and o1 != 0:
            return  # cd on one side of ab's line
        o3 = orient2d(pc, pd, pa)
        o4 = orient2d(pc, pd, pb)
        if o3 == o4 and o3 != 0:
            return
        if o1 != 0 and o2 != 0 and o3 != 0 and o4 != 0:
            pid = self.point_id(crossing_point(pa, pb, pc, pd))
            self.crossings += 1
            self.mark(i, pid)
            self.mark(j, pid)
            return
        # Touching or collinear: an endpoint of one edge lying inside the other.
        for o, q, pq in ((o1, c, pc), (o2, d, pd)):
            if o == 0 and _strictly_inside(pq, pa, pb):
                self.mark(i, q)
        for o, q, pq in ((o3, a, pa), (o4, b, pb)):
            if o == 0 and _strictly_inside(pq, pc, pd):
                self.mark(j, q)


    def meet_at_shared_end(self, i, j):
        """Edges with a common endpoint cannot cross; collinear, one may hold the other's far end."""
        a, b = self.edges[i]
        c, d = self.edges[j]
        if {a, b} == {c, d}:
            return  # the same segment: nothing inside either
        p = b if a in (c, d) else a  # the far end of i
        q = d if c in (a, b) else c  # the far end of j
        points = self.points
        if orient2d(points[a], points[b], points[q]) != 0:
            return
        if _strictly_inside(points[q], points[a], points[b]):
            self.mark(i, q)
        if _strictly_inside(points[p], points[c], points[d]):
            self.mark(j, p)


def edge_grid(points, edges, sized_to_edges=True):
    """A grid holding each edge's index in the cells its bounding box touches; and the boxes.

    With ``sized_to_edges`` the cells are about the size of an edge (``_cell_count``), else
    there are about as many cells as edges (what ``boundary.winding_left_of`` scans by rows).
    """
    boxes = _edge_boxes(points, edges)
    cells = _cell_count(boxes) if sized_to_edges else len(edges)
    grid = Grid(*bounding_box(points), cells)
    for k, box in enumerate(boxes):
        grid.add_box(k, *box)
    return grid, boxes


def _edge_boxes(points, edges):
    boxes = []
    for a, b in edges:
        pa, pb = points[a], points[b]
        boxes.append((min(pa[0], pb[0]), min(pa[1], pb[1]), max(pa[0], pb[0]), max(pa[1], pb[1])))
    return boxes


def _lexicographic_key(p):
    """Sort key for exact (x, y) order: float approximations decide first (rounding is
    monotone), the exact numbers only on ties (a Fraction against a float is slow to compare)."""
    x, y = p
    return (x if type(x) is float else to_float(x), x,
            y if type(y) is float else to_float(y), y)


def _cell_count(boxes):
    """How many grid cells to ask for: cells about as wide and high as the average edge box.

    A grid of n cells suits edges spread over the plane, but a polygon's edges follow curves:
    with n cells a cell then holds about sqrt(n) edges and the pairs cost n^1.5. Cells the size
    of an edge keep a few edges a cell; empty cells cost nothing (the grid is a dict). Never
    fewer than n cells, nor more than (16 n)^2.
    """
    n = len(boxes)
    # Halved float approximations (no overflow in the differences): the grid is a filter only.
    box = np.array([[0.5 * to_float(v) for v in b] for b in boxes], dtype=np.float64)
    with np.errstate(all="ignore"):  # an infinite mean only means: keep n cells
        width = float(box[:, 2].max() - box[:, 0].min())
        height = float(box[:, 3].max() - box[:, 1].min())
        mean_w = float(np.mean(box[:, 2] - box[:, 0]))
        mean_h = float(np.mean(box[:, 3] - box[:, 1]))
    side = math.sqrt(n)
    for extent, mean in ((width, mean_w), (height, mean_h)):
        if extent > 0 and mean > 0 and math.isfinite(extent / mean):
            side = max(side, min(extent / mean, 16.0 * n))
    side = min(side, 16.0 * n)
    return int(side) ** 2


def _meet_candidates(splitter, boxes, grid):
    """Test every pair of edges whose boxes meet, once each, in the cell of the overlap's corner.

    The corner's cell is (max of first columns, max of first rows): cells are monotone in the
    coordinates, so the cell of a maximum is the maximum of the cells.
    """
    side = grid.side
    first = [(grid.column(x0), grid.row(y0)) for x0, y0, _, _ in boxes]
    for cell, bucket in grid.cells.items():
        count = len(bucket)
        if count < 2:
            continue
        for s in range(count):
            i = bucket[s]
            x0, y0, x1, y1 = boxes[i]
            ci, ri = first[i]
            for t in range(s + 1, count):
                j = bucket[t]
                cj, rj = first[j]
                if (ci if ci > cj else cj) * side + (ri if ri > rj else rj) != cell:
                    continue  # this pair is tested in another cell
                u0, v0, u1, v1 = boxes[j]
                if u0 > x1 or x0 > u1 or v0 > y1 or y0 > v1:
                    continue
                splitter.meet(i, j)


def split_edges(points, edges):
    """Split directed edges at every point where they meet another edge; return the pieces.

    Parameters
    ----------
    points : list of tuple
        Distinct exact points by id. New crossing points are appended to it (Fraction pairs).
    edges : list of (int, int)
        Directed edges between distinct point ids; repeats and overlaps are allowed.

    Returns
    -------
    pieces : list of (int, int)
        Each edge's pieces in order along it, in its direction. No point of ``points`` lies in
        the open interior of a piece, and two pieces meet only at common endpoints or coincide.
    crossings : int
        How many pairs of edges cross properly.

    Examples
    --------
    >>> points = [(0, 0), (2, 2), (0, 2), (2, 0)]
    >>> split_edges(points, [(0, 1), (2, 3)])
    ([(0, 4), (4, 1), (2, 4), (4, 3)], 1)
    >>> points[4]
    (Fraction(1, 1), Fraction(1, 1))
    """
    if not edges:
        return [], 0
    grid, boxes = edge_grid(points, edges)
    splitter = _Splitter(points, edges)
    _meet_candidates(splitter, boxes, grid)
    pieces = []
    for k, (a, b) in enumerate(edges):
        inside = splitter.inside.get(k)
        if not inside:
            pieces.append((a, b))
            continue
        chain = sorted(set(inside), key=lambda p: _lexicographic_key(points[p]),
                       reverse=points[a] > points[b])
        chain = [a] + chain + [b]
        pieces.extend(zip(chain, chain[1:]))
    return pieces, splitter.crossings
