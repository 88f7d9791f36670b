"""Independent exact oracles and shapes for the refinement tests (Fractions; Triangle as a peer).

Shared by tests/test_refine.py and tests/test_refine_insert.py; nothing here imports the code
under test.
"""
from fractions import Fraction

import numpy as np
import pytest

from oracle import TRANSFORMS


INVERSE = {"identity": "identity", "rot90": "rot270", "rot180": "rot180", "rot270": "rot90",
           "mirror": "mirror", "mirror_rot90": "mirror_rot90", "mirror_rot180": "mirror_rot180",
           "mirror_rot270": "mirror_rot270"}


def exact(p):
    return Fraction(p[0]), Fraction(p[1])


def orient_exact(a, b, c):
    (ax, ay), (bx, by), (cx, cy) = exact(a), exact(b), exact(c)
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def incircle_exact(a, b, c, d):
    """The 3x3 incircle determinant in Fractions: > 0 when d is inside circle abc (abc CCW)."""
    dx, dy = exact(d)
    m = []
    for p in (a, b, c):
        x, y = exact(p)
        x, y = x - dx, y - dy
        m.append((x, y, x * x + y * y))
    (a1, a2, a3), (b1, b2, b3), (c1, c2, c3) = m
    return a1 * (b2 * c3 - b3 * c2) - a2 * (b1 * c3 - b3 * c1) + a3 * (b1 * c2 - b2 * c1)


def half_edges(t):
    """{(u, v): w} for the directed edges of the CCW triangles (u, v, w)."""
    out = {}
    for u, v, w in t.triangles.tolist():
        out[(u, v)] = w
        out[(v, w)] = u
        out[(w, u)] = v
    return out


def interior_quads(t):
    """(a, b, c, d) as coordinates for every interior edge ab with triangles abc and bad."""
    half = half_edges(t)
    pts = t.points
    return [(pts[a], pts[b], pts[c], pts[half[(b, a)]])
            for (a, b), c in half.items() if a < b and (b, a) in half]


def boundary_edges(t):
    """The one-sided edges, as frozensets of exact coordinates."""
    half = half_edges(t)
    return {frozenset((exact(t.points[a]), exact(t.points[b]))) for a, b in half if (b, a) not in half}


def triangle_set(t, transform="identity"):
    """The triangles as a set of frozensets of exact coordinates, mapped by a transform of oracle."""
    f = TRANSFORMS[transform]
    return {frozenset(f(*exact(t.points[i])) for i in row) for row in t.triangles.tolist()}


def count_ties(t):
    return sum(incircle_exact(*quad) == 0 for quad in interior_quads(t))


def is_symmetric(t):
    """True when a non-identity transform maps the used vertices onto themselves (oracle side)."""
    used = {exact(t.points[i]) for i in np.unique(t.triangles)}
    return any({TRANSFORMS[name](*p) for p in used} == used for name in TRANSFORMS if name != "identity")


def triangle_cdt(rings, points=()):
    """Triangle's constrained Delaunay triangulation ('p') of the rings' points and edges (+ points).

    Triangle is an optional peer (``pip install -e '.[peers]'``): without it these tests skip.
    """
    triangle = pytest.importorskip("triangle")
    index, segments = {}, set()
    for ring in rings:
        ids = [index.setdefault(exact(p), len(index)) for p in ring]
        for a, b in zip(ids, ids[1:] + ids[:1]):
            if a != b:
                segments.add((min(a, b), max(a, b)))
    for p in points:
        index.setdefault(exact(p), len(index))
    out = triangle.triangulate({"vertices": np.array([[float(x), float(y)] for x, y in index], float),
                                "segments": np.array(sorted(segments))}, "pQ")
    return len(index), out


def circle_lattice_ring(r, centre=(0, 0)):
    """All integer points on x**2 + y**2 = r**2, in angular order: every four are cocircular."""
    pts = [(x, y) for x in range(-r, r + 1) for y in range(-r, r + 1) if x * x + y * y == r * r]
    upper = sorted((p for p in pts if p[1] > 0), key=lambda p: -p[0])
    lower = sorted((p for p in pts if p[1] < 0), key=lambda p: p[0])
    ring = [(r, 0)] + upper + [(-r, 0)] + lower
    assert len(ring) == len(pts)
    return [(x + centre[0], y + centre[1]) for x, y in ring]


def grid_boundary_ring(w, h, centre=(0, 0)):
    """The integer points on the boundary of the w x h rectangle, counter-clockwise."""
    ring = ([(x, 0) for x in range(w)] + [(w, y) for y in range(h)]
            + [(x, h) for x in range(w, 0, -1)] + [(0, y) for y in range(h, 0, -1)])
    return [(x + centre[0], y + centre[1]) for x, y in ring]


def symmetries(t):
    """The transforms (names) that map the used vertex set onto itself."""
    used = {exact(t.points[i]) for i in np.unique(t.triangles)}
    return [name for name, f in TRANSFORMS.items() if {f(*p) for p in used} == used]
