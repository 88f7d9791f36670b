"""What rounding a triangulation's new vertices to float64 does to it, decided exactly.

A fill-rule triangulation has exact crossing points as vertices; its ``vertices`` array holds
them rounded to float64. ``check_rounded`` decides, with exact predicates on the rounded
coordinates, whether the mesh is still valid there. It reads only the triangulation's arrays
(``vertices``, ``exact_vertices``, ``triangles``, ``n_input``), so it shares no code with the
triangulator.
"""
import math
from fractions import Fraction

import numpy as np
from predicates import on_open_segment, orient2d


class RoundingReport:
    """What rounding the new vertices to float64 did to a triangulation (decided exactly).

    Attributes
    ----------
    valid : bool
        True when, on the float64 ``vertices``, every triangle is counter-clockwise with
        positive area, no two triangles' interiors overlap, and no vertex lies in the open
        interior of a triangle's edge.
    moved : list of int
        Vertices whose float64 coordinates differ from their exact values.
    bad_triangles : list of int
        Triangles that are clockwise or degenerate on the rounded coordinates.
    overlaps : list of (int, int)
        Pairs of triangles whose interiors overlap on the rounded coordinates.
    t_junctions : list of (int, int)
        ``(vertex, triangle)``: the vertex lies in the open interior of an edge of the triangle.
    area_change : float
        Area of the rounded mesh minus that of the exact one: each triangle's change exactly,
        rounded to float and summed with ``math.fsum`` (an exact sum over many crossings grows
        denominators of thousands of digits; this figure is for people, nothing depends on it).
    """

    def __init__(self, moved, bad_triangles, overlaps, t_junctions, area_change):
        self.moved = moved
        self.bad_triangles = bad_triangles
        self.overlaps = overlaps
        self.t_junctions = t_junctions
        self.area_change = area_change
        self.valid = not (bad_triangles or overlaps or t_junctions)

    def __repr__(self):
        return (f"RoundingReport(valid={self.valid}, moved={len(self.moved)}, "
                f"bad_triangles={len(self.bad_triangles)}, overlaps={len(self.overlaps)}, "
                f"t_junctions={len(self.t_junctions)}, area_change={self.area_change:.3g})")


def _double_area(a, b, c):
    ax, ay = Fraction(a[0]), Fraction(a[1])
    return (Fraction(b[0]) - ax) * (Fraction(c[1]) - ay) - (Fraction(b[1]) - ay) * (Fraction(c[0]) - ax)


def _separated(t, u):
    """True when some edge of CCW triangle t or u has the other triangle on its closed outer side.

    For two convex polygons this holds exactly when their interiors are disjoint: the edges of
    their Minkowski difference are the edges of either, set against a vertex of the other.
    """
    for p, q in ((t, u), (u, t)):
        for k in range(3):
            a, b = p[k], p[(k + 1) % 3]
            if all(orient2d(a, b, c) <= 0 for c in q):
                return True
    return False


def check_rounded(triangulation):
    """Decide exactly whether the triangulation is still a valid mesh on its float64 vertices.

    Only triangles with a moved vertex (a new vertex whose float64 rounding is not exact) can
    have changed, so only they are tested, against the triangles near them.

    Returns
    -------
    RoundingReport

    Examples
    --------
    >>> from earclip_exact.api import triangulate
    >>> t = triangulate([[(0, 0), (3, 3), (3, 0), (0, 3)]], fill_rule="nonzero")
    >>> t.exact_vertices[4]
    (Fraction(3, 2), Fraction(3, 2))
    >>> check_rounded(t).valid
    True
    >>> t = triangulate([[(0, 0), (3, 1), (3, 0), (0, 1)]], fill_rule="nonzero")
    >>> r = check_rounded(t)
    >>> r.moved, r.valid  # the crossing (3/2, 1/2) is a float: nothing moved
    ([], True)
    >>> t = triangulate([[(0, 0), (3, 1), (3, 0), (0, 1)], [(0, 0), (1, 3), (2, 0)]],
    ...                 fill_rule="evenodd")
    >>> r = check_rounded(t)  # two of the four crossings are not floats
    >>> [t.exact_vertices[i] for i in r.moved]
    [(Fraction(3, 10), Fraction(9, 10)), (Fraction(9, 5), Fraction(3, 5))]
    >>> r.valid, r.area_change != 0
    (True, True)
    """
    exact = triangulation.exact_vertices
    rounded = [tuple(row) for row in triangulation.vertices.tolist()]
    moved = [i for i in range(triangulation.n_input, len(exact))
             if (Fraction(rounded[i][0]), Fraction(rounded[i][1])) != exact[i]]
    triangles = [tuple(row) for row in triangulation.triangles.tolist()]
    moved_set = set(moved)
    affected = [k for k, t in enumerate(triangles) if moved_set.intersection(t)]
    changes = []
    bad = []
    for k in affected:
        a, b, c = triangles[k]
        if orient2d(rounded[a], rounded[b], rounded[c]) <= 0:
            bad.append(k)
        changes.append(float((_double_area(rounded[a], rounded[b], rounded[c])
                              - _double_area(exact[a], exact[b], exact[c])) / 2))
    area_change = math.fsum(changes)
    overlaps, t_junctions = [], []
    if affected:
        overlaps, t_junctions = _find_overlaps(triangles, rounded, affected, set(bad))
    return RoundingReport(moved, bad, overlaps, t_junctions, area_change)


def _find_overlaps(triangles, rounded, affected, bad):
    """Overlapping pairs and T-junctions involving the affected triangles (rounded coordinates).

    Candidates come from closed bounding boxes of the rounded (float) coordinates, which are the
    coordinates judged here, so the box tests are exact; every decision is an exact predicate.
    """
    xy = np.array(rounded, dtype=np.float64).reshape(-1, 2)
    tri = np.array(triangles, dtype=np.int64).reshape(-1, 3)
    lo, hi = xy[tri].min(axis=1), xy[tri].max(axis=1)  # (m, 2) box corners
    used = np.unique(tri)
    affected_set = set(affected)
    overlaps, t_junctions = set(), set()
    for k in affected:
        tk = [rounded[v] for v in triangles[k]]
        near = np.flatnonzero((lo[:, 0] <= hi[k, 0]) & (lo[k, 0] <= hi[:, 0])
                              & (lo[:, 1] <= hi[k, 1]) & (lo[k, 1] <= hi[:, 1])).tolist()
        for j in near:
            if j == k or (j in affected_set and j < k) or k in bad or j in bad:
                continue
            if not _separated(tk, [rounded[v] for v in triangles[j]]):
                overlaps.add((min(j, k), max(j, k)))
        inside = used[(xy[used, 0] >= lo[k, 0]) & (xy[used, 0] <= hi[k, 0])
                      & (xy[used, 1] >= lo[k, 1]) & (xy[used, 1] <= hi[k, 1])]
        t_junctions.update((v, k) for v in inside.tolist() if _on_an_edge(rounded[v], tk))
        for v in triangles[k]:  # a moved vertex on an edge of an unaffected triangle
            p = rounded[v]
            holding = np.flatnonzero((lo[:, 0] <= p[0]) & (p[0] <= hi[:, 0])
                                     & (lo[:, 1] <= p[1]) & (p[1] <= hi[:, 1])).tolist()
            t_junctions.update((v, j) for j in holding if _on_an_edge(p, [rounded[u] for u in triangles[j]]))
    return sorted(overlaps), sorted(t_junctions)


def _on_an_edge(p, corners):
    """True when p lies in the open interior of an edge of the triangle with these corners."""
    return any(on_open_segment(p, corners[e], corners[(e + 1) % 3]) for e in range(3))
