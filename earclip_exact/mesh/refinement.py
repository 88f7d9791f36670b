"""Exact constrained-Delaunay refinement: Lawson edge flips decided by exact predicates.

What it computes
----------------
The constraints are the region's boundary edges: the triangle edges used by one triangle. Every
other edge is interior and may be flipped. ``refine`` flips an interior edge ab, shared by the
counter-clockwise triangles abc and bad, to cd when d lies inside the circle through a, b, c
(exact ``incircle``) and both new triangles adc and dbc are counter-clockwise with positive area
(exact ``orient2d``; a non-convex or degenerate quadrilateral is never flipped). It stops when no
interior edge is flippable; the triangles are then the constrained Delaunay triangulation (CDT)
of the vertices and boundary edges, with no new vertices and the same triangle count.

Ties: a canonical rule
----------------------
Where four or more vertices are cocircular the CDT is not unique. Ties are broken by symbolic
perturbation: vertex p is lifted to ``(x, y, x**2 + y**2 + eps**rank(p))``, eps a positive
infinitesimal, rank(p) = 1, 2, ... the position of p in the lexicographic order of the vertices'
coordinates *in a canonical frame* F (below). When ``incircle`` of a flip candidate (two
positive triangles abc, bad) is exactly zero, the four points are cocircular and no three are
collinear, so the perturbed determinant has the sign of the cofactor of the lexicographically
smallest of them (``break_tie``): that point is lifted highest, and the diagonal avoiding it
wins. (Two vertices with equal coordinates make a degenerate quadrilateral, which is not
flipped.)

The canonical frame F is the one of the eight exact maps (x, y) -> (+-x, +-y) or (+-y, +-x) that
makes the sorted list of used vertex coordinates lexicographically smallest (then the sorted
list of boundary edges, as coordinate pairs). It is computed only when a tie first occurs.

Guarantee. The perturbed lifted points are in general position, so the perturbed CDT is unique
and depends only on the set of used vertex coordinates and the set of boundary edges, i.e. on
the region, never on a ring's start vertex, direction, or the order of the holes. For a
transform g among the eight (or a scaling by a power of two), refine(g(X)) mapped back by g^-1 is
refine(X) whenever X has no symmetry (no non-identity map of the eight sends its vertices and
boundary edges onto themselves): the frame of g(X) is F composed with g^-1, so the ranks are
the same. When X is symmetric under some maps S, refine(g(X)) mapped back is s(refine(X)) for
some s in S. Nothing better exists: a square centred on the origin has two Delaunay
triangulations, exchanged by the 90-degree rotation that maps the square onto itself.

Why it terminates
-----------------
Each flip replaces two triangles whose perturbed lifts form a reflex edge by two below them, so
the piecewise-linear lifted surface goes strictly down over the quadrilateral and stays put
elsewhere; no triangulation can come back, and there are finitely many. The predicates being
exact and the perturbation a strict order, "strictly" is decided exactly: there is no tolerance
that could let two flips undo each other.

Interior points
---------------
``insert_points`` locates each point exactly (a uniform grid of float boxes picks the candidate
triangles, exact ``orient2d`` decides), splits its triangle in three (or the two triangles on its
edge in four), then runs the same flips over every interior edge, with the
frame chosen over all vertices: the result is the canonical CDT of the region and the points.

Where it runs
------------
The flips run in the compiled core (``triangulator/csrc/refine.hpp``, through
``triangulator.core.refine_triangles``): float64 coordinates in the predicates' safe domain take
the GIL-free float path, anything else (big integers, Fractions, crossing points) the exact path
with callbacks to ``predicates``. Both are one implementation, so their results are identical.
"""
from __future__ import annotations

from collections.abc import Iterable
from typing import Any
import sys

import numpy as np

from predicates import Sign, orient2d, to_float

from ..errors import InputError
from ..result import Triangulation
from ..triangulator.core import refine_triangles
from ..triangulator.inputs import read_point

ZERO = Sign.ZERO
NEGATIVE = Sign.NEGATIVE


def refine(triangulation: Triangulation) -> Triangulation:
    """Flip interior edges until the triangulation is constrained Delaunay (canonical on ties).

    Parameters
    ----------
    triangulation : Triangulation
        A valid triangulation (counter-clockwise triangles tiling a region), e.g. from
        ``triangulate``. Its exact ``points`` decide every flip.

    Returns
    -------
    Triangulation
        A new object over the same vertices with the same number of triangles; its triangles are
        the constrained Delaunay triangulation of the vertices and the boundary edges, ties broken
        by the rule in the module docstring. Each triangle starts at its smallest vertex index and
        the rows are sorted.

    Raises
    ------
    InputError
        A triangle that is not counter-clockwise with positive area, two triangles sharing a
        directed edge, or an index out of range: not a triangulation.

    Examples
    --------
    >>> from earclip_exact.result import Triangulation
    >>> pts = [(0, 0), (4, 0), (3, 1), (0, 1)]
    >>> skinny = Triangulation(np.array(pts, float), np.array([[0, 1, 3], [1, 2, 3]]), pts, 4)
    >>> refine(skinny).triangles.tolist()
    [[0, 1, 2], [0, 2, 3]]
    """
    points = triangulation.points
    return Triangulation(triangulation.vertices.copy(), refine_triangles(points, triangulation.triangles),
                         list(points), triangulation.n_input, triangulation.fill_rule)


def insert_points(triangulation: Triangulation,
                  points: Iterable[tuple[Any, Any]]) -> Triangulation:
    """Insert points strictly inside the region as new vertices, then flip to the canonical CDT.

    Each point is located exactly in the current triangles: strictly inside one, it splits it into
    three; on an interior edge, it splits the two triangles there into four. Then Lawson flips on
    every interior edge restore the constrained Delaunay property, ties broken as for ``refine``
    (the canonical frame is chosen over all vertices, new ones included), so the result depends
    only on the region and the set of points, not on their order.

    Parameters
    ----------
    triangulation : Triangulation
        A valid triangulation, e.g. from ``triangulate``.
    points : sequence of (x, y)
        Finite reals (float, int, numpy scalars, Fraction), each strictly inside the region.

    Returns
    -------
    Triangulation
        A new object: the new vertices are appended after the existing ones, in the given order
        (``vertices`` rows rounded to float64, ``points`` exact); each point adds two triangles.

    Raises
    ------
    InputError
        A point that is not a pair of finite reals, lies outside the region or on its boundary,
        or equals a vertex of the triangles (or an earlier point); the message names it.

    Examples
    --------
    >>> from earclip_exact.api import triangulate
    >>> t = insert_points(triangulate([[(0, 0), (2, 0), (2, 2), (0, 2)]]), [(1, 1)])
    >>> t.points[-1], len(t.triangles)
    ((1.0, 1.0), 4)
    >>> insert_points(t, [(3, 1)])
    Traceback (most recent call last):
    ...
    earclip_exact.errors.InputError: point 0: (3.0, 1.0) lies outside the region
    """
    new = [read_point(p, f"point {k}") for k, p in enumerate(points)]
    exact_points = list(triangulation.points) + new
    mesh = SplitMesh(triangulation.triangles, triangulation.vertices, exact_points,
                     capacity=len(triangulation.triangles) + 2 * len(new))
    for k in range(len(new)):
        mesh.insert(len(triangulation.points) + k, k)
    triangles = refine_triangles(exact_points, mesh.triangles())
    rows = np.array([(to_float(x), to_float(y)) for x, y in new], dtype=np.float64).reshape(-1, 2)
    return Triangulation(np.vstack([triangulation.vertices, rows]), triangles,
                         exact_points, triangulation.n_input, triangulation.fill_rule)


class SplitMesh:
    """Triangles under insertion: flat triangle rows, directed edge -> triangle, a grid of float boxes.

    The grid only picks candidates; every decision is an exact ``orient2d``. Why it misses
    nothing: rounding to nearest is monotone, so a point inside an exact triangle has its rounded
    coordinates inside the box of the rounded corners, and ``cell`` (monotone in each coordinate)
    puts it in a cell that the box covers. A triangle keeps its cells when it is split, since its
    pieces lie inside its box. A box covering more than ``BIG_BOX`` cells (the long slivers of
    ear clipping) goes to a list that every point checks instead.
    """

    BIG_BOX = 64

    def __init__(self, triangles, vertices, points, capacity):
        self._rows = [tuple(row) for row in np.asarray(triangles, dtype=np.int64).tolist()]
        self._points = points
        self._owner = {}
        for t, row in enumerate(self._rows):
            self._own(t, row)
        self._xy = np.asarray(vertices, dtype=np.float64).reshape(-1, 2).tolist() \
            + [(finite_float(x), finite_float(y)) for x, y in points[len(vertices):]]
        self._boxes = [self._box_of(row) for row in self._rows]
        self._grid = Grid(self._xy, max(capacity, 1))
        self._cells = {}
        self._big = []
        for t, box in enumerate(self._boxes):
            self._register(t, box)

    def triangles(self):
        return self._rows

    def insert(self, i, k):
        """Split the triangle(s) that vertex i (the k-th new point) lies in; InputError if it can't."""
        p = self._points[i]
        t, edge = self.locate(p, self._xy[i], k)
        if edge is None:
            u, v, w = self._rows[t]
            self._replace(t, [(u, v, i), (v, w, i), (w, u, i)])
            return
        u, v, w = edge
        s = self._owner.get((v, u))
        if s is None:
            raise InputError(f"{p!r} lies on the boundary of the region", where=f"point {k}")
        z = [c for c in self._rows[s] if c != u and c != v][0]
        self._replace(t, [(u, i, w), (i, v, w)])
        self._replace(s, [(v, i, z), (i, u, z)])

    def locate(self, p, approx, k):
        """(triangle, None) when p is strictly inside it, (triangle, (u, v, w)) when on its edge uv."""
        x, y = approx
        for t in self._cells.get(self._grid.cell(x, y), []) + self._big:
            x0, x1, y0, y1 = self._boxes[t]
            if not (x0 <= x <= x1 and y0 <= y <= y1):
                continue
            u, v, w = self._rows[t]
            signs = [orient2d(self._points[a], self._points[b], p) for a, b in ((u, v), (v, w), (w, u))]
            if NEGATIVE in signs:
                continue
            zeros = signs.count(ZERO)
            if zeros == 0:
                return t, None
            if zeros >= 2:
                raise InputError(f"{p!r} is a vertex of the triangulation already", where=f"point {k}")
            j = signs.index(ZERO)
            return t, ((u, v, w), (v, w, u), (w, u, v))[j]
        raise InputError(f"{p!r} lies outside the region", where=f"point {k}")

    def _replace(self, t, rows):
        """Put the first row in slot t and append the others, keeping the edge map, boxes and grid."""
        for a, b in zip(self._rows[t], self._rows[t][1:] + self._rows[t][:1]):
            del self._owner[(a, b)]
        self._rows[t] = rows[0]
        self._boxes[t] = self._box_of(rows[0])  # inside the old box: its cells still cover it
        self._own(t, rows[0])
        for row in rows[1:]:
            slot = len(self._rows)
            self._rows.append(row)
            self._boxes.append(self._box_of(row))
            self._own(slot, row)
            self._register(slot, self._boxes[slot])

    def _own(self, t, row):
        u, v, w = row
        self._owner[(u, v)] = t
        self._owner[(v, w)] = t
        self._owner[(w, u)] = t

    def _box_of(self, row):
        (ax, ay), (bx, by), (cx, cy) = (self._xy[i] for i in row)
        return min(ax, bx, cx), max(ax, bx, cx), min(ay, by, cy), max(ay, by, cy)

    def _register(self, t, box):
        i0, j0 = self._grid.cell_ij(box[0], box[2])
        i1, j1 = self._grid.cell_ij(box[1], box[3])
        if (i1 - i0 + 1) * (j1 - j0 + 1) > self.BIG_BOX:
            self._big.append(t)
            return
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                self._cells.setdefault(i * self._grid.side + j, []).append(t)


class Grid:
    """A uniform grid of about `cells` square-ish cells over the box of float points.

    ``cell_ij`` is monotone in each coordinate (a subtraction, a product by a positive constant and
    a clamp, each monotone in IEEE arithmetic), which is all the candidate search needs.
    """

    def __init__(self, xy, cells):
        xs = [x for x, _ in xy] or [0.0]
        ys = [y for _, y in xy] or [0.0]
        self._x0, self._y0 = min(xs), min(ys)
        self.side = max(1, int(cells ** 0.5))
        self._sx = self._scale(max(xs) - self._x0)
        self._sy = self._scale(max(ys) - self._y0)

    def _scale(self, span):
        if not (0.0 < span < float("inf")):
            return 0.0  # one column (or row): nothing to spread, or a span beyond float range
        return self.side / span

    def _index(self, v, v0, scale):
        if scale == 0.0:
            return 0
        c = (v - v0) * scale
        return 0 if c < 0 else self.side - 1 if c >= self.side else int(c)

    def cell_ij(self, x, y):
        return self._index(x, self._x0, self._sx), self._index(y, self._y0, self._sy)

    def cell(self, x, y):
        i, j = self.cell_ij(x, y)
        return i * self.side + j


def finite_float(v):
    """The nearest double to an exact number, clamped to the finite range (still monotone)."""
    f = to_float(v)
    return max(-sys.float_info.max, min(sys.float_info.max, f))
