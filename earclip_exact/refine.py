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
perturbation: vertex p is lifted to ``(x, y, x**2 + y**2 + eps**rank(p))``, eps infinitesimal,
rank(p) the position of p in the lexicographic order of the vertices' coordinates *in a canonical
frame* F (below). When ``incircle`` is exactly zero the four points are distinct, cocircular and
no three are collinear, so the perturbed determinant has the sign of the cofactor of the
lexicographically smallest of them (``break_tie``): that point is lifted highest, and the
diagonal avoiding it wins.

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

Data layout
-----------
One dict ``apex`` maps a directed edge, as the integer key ``u * n + v``, to the third corner w
of the counter-clockwise triangle (u, v, w). The twin key ``v * n + u`` gives the triangle on the
other side; a flip rewrites six entries and deletes two. A stack of undirected edges holds the
edges to check.
"""
import numpy as np

from predicates import Sign, incircle, orient2d

from .result import Triangulation

POSITIVE = Sign.POSITIVE
ZERO = Sign.ZERO
NEGATIVE = Sign.NEGATIVE
FRAMES = tuple((swap, sx, sy) for swap in (False, True) for sx in (1, -1) for sy in (1, -1))


def refine(triangulation):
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

    Examples
    --------
    >>> from earclip_exact.result import Triangulation
    >>> pts = [(0, 0), (4, 0), (3, 1), (0, 1)]
    >>> skinny = Triangulation(np.array(pts, float), np.array([[0, 1, 3], [1, 2, 3]]), pts, 4)
    >>> refine(skinny).triangles.tolist()
    [[0, 1, 2], [0, 2, 3]]
    """
    points = triangulation.points
    n = len(points)
    apex = build_apex_map(triangulation.triangles, n)
    ties = TieBreaker(points, apex, n)
    flip_to_delaunay(apex, list_interior_edges(apex, n), points, n, ties)
    return Triangulation(triangulation.vertices.copy(), triangles_from_apex(apex, n),
                         list(points), triangulation.n_input)


def build_apex_map(triangles, n):
    """The dict {u * n + v: w} over the directed edges of the counter-clockwise triangles (u, v, w)."""
    apex = {}
    for u, v, w in np.asarray(triangles, dtype=np.int64).reshape(-1, 3).tolist():
        apex[u * n + v] = w
        apex[v * n + w] = u
        apex[w * n + u] = v
    return apex


def list_interior_edges(apex, n):
    """A flat stack [u0, v0, u1, v1, ...] of the edges with a triangle on both sides, each once."""
    stack = []
    for key in apex:
        u, v = divmod(key, n)
        if u < v and v * n + u in apex:
            stack.append(u)
            stack.append(v)
    return stack


def flip_to_delaunay(apex, stack, points, n, ties):
    """Pop edges and flip every one that is not locally Delaunay, pushing the four edges around it."""
    while stack:
        b = stack.pop()
        a = stack.pop()
        c = apex.get(a * n + b)
        d = apex.get(b * n + a)
        if c is None or d is None:
            continue  # a boundary edge, or an edge flipped away since it was pushed
        if not is_flippable(points[a], points[b], points[c], points[d], ties):
            continue
        del apex[a * n + b]
        del apex[b * n + a]
        apex[a * n + d] = c
        apex[d * n + c] = a
        apex[c * n + a] = d
        apex[d * n + b] = c
        apex[b * n + c] = d
        apex[c * n + d] = b
        stack.extend((a, d, d, b, b, c, c, a))


def is_flippable(pa, pb, pc, pd, ties):
    """True when edge ab of triangles abc and bad should become cd: d in circle abc, quad convex."""
    sign = incircle(pa, pb, pc, pd)
    if sign is ZERO:
        sign = ties.break_tie(pa, pb, pc, pd)
    return (sign is POSITIVE and orient2d(pa, pd, pc) is POSITIVE
            and orient2d(pd, pb, pc) is POSITIVE)


def triangles_from_apex(apex, n):
    """The triangles of the apex map, each from its smallest index, rows sorted (an int64 array)."""
    rows = []
    for key, w in apex.items():
        u, v = divmod(key, n)
        if u < v and u < w:
            rows.append((u, v, w))
    rows.sort()
    return np.array(rows, dtype=np.int64).reshape(-1, 3)


class TieBreaker:
    """The symbolic-perturbation sign of a zero ``incircle``; finds the canonical frame on first use.

    One is made per call of ``refine``, so no state outlives the call.
    """

    def __init__(self, points, apex, n):
        self._points = points
        self._apex = apex
        self._n = n
        self._frame = None

    def break_tie(self, pa, pb, pc, pd):
        """Sign of incircle(a, b, c, d) with every lift raised by eps**rank; the input sign was zero.

        ``incircle`` is alternating in its four arguments and raising the lift of its last argument
        by a positive amount makes it NEGATIVE when a, b, c are counter-clockwise; so with the
        i-th point dominant the sign is that of an ``orient2d`` of the other three, in the order
        that brings point i last. A repeated point (an orient2d of zero) is left as a tie.
        """
        if self._frame is None:
            self._frame = find_canonical_frame(self._points, self._apex, self._n)
        swap, sx, sy = self._frame
        keys = [frame_key(p, swap, sx, sy) for p in (pa, pb, pc, pd)]
        first = keys.index(min(keys))
        if first == 3:
            return Sign(-orient2d(pa, pb, pc))
        if first == 0:
            return orient2d(pd, pb, pc)
        if first == 1:
            return orient2d(pa, pd, pc)
        return orient2d(pa, pb, pd)


def frame_key(p, swap, sx, sy):
    """The point p in a frame: (x, y) -> (sx * x, sy * y), then swapped; exact for every number type."""
    x, y = p
    x, y = sx * x, sy * y
    return (y, x) if swap else (x, y)


def find_canonical_frame(points, apex, n):
    """The frame among the eight making the sorted used vertices, then sorted boundary edges, smallest.

    Ties between frames (a symmetric region) go to the first in ``FRAMES``.
    """
    used = sorted({key // n for key in apex})
    best = None
    for frame in FRAMES:
        key = sorted(frame_key(points[i], *frame) for i in used)
        if best is None or key < best[0]:
            best = (key, [frame])
        elif key == best[0]:
            best[1].append(frame)
    frames = best[1]
    if len(frames) == 1:
        return frames[0]
    edges = [divmod(key, n) for key in apex if (key % n) * n + key // n not in apex]
    return min(frames, key=lambda f: sorted(sorted((frame_key(points[u], *f), frame_key(points[v], *f)))
                                             for u, v in edges))
