"""Hypothesis properties of triangulate: always valid and conforming, or rejected with a true witness.

Strategies build input from small integers and nudge it last, so failures shrink to a few
readable vertices.
"""
import math
from fractions import Fraction

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from contract import check
from oracle import transform_rings, triangles_area2, TRANSFORMS

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def square_ring(k, collinear):
    """The boundary of [0, k]^2, counter-clockwise, with every grid point on it when `collinear`."""
    step = 1 if collinear else k
    ring = [(x, 0) for x in range(0, k, step)] + [(k, y) for y in range(0, k, step)]
    ring += [(x, k) for x in range(k, 0, -step)] + [(0, y) for y in range(k, 0, -step)]
    return ring


@st.composite
def cell_polygons(draw):
    """A k x k square whose missing cells are unit-square holes: holes share edges, touch each
    other and the outer ring at vertices and along edges. The region is the kept cells."""
    k = draw(st.integers(1, 5))
    kept = draw(st.lists(st.booleans(), min_size=k * k, max_size=k * k))
    turns = draw(st.lists(st.tuples(st.booleans(), st.integers(0, 3)), min_size=k * k, max_size=k * k))
    rings = [square_ring(k, draw(st.booleans()))]
    for cell, ((reverse, shift), keep) in enumerate(zip(turns, kept)):
        if not keep:
            i, j = divmod(cell, k)
            hole = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
            hole = hole[::-1] if reverse else hole
            rings.append(hole[shift:] + hole[:shift])
    return rings, sum(kept)


@given(cell_polygons(), st.sampled_from(sorted(TRANSFORMS)), st.integers(-3, 3))
@SETTINGS
def test_cells_with_holes(polygon, transform, power):
    rings, kept = polygon
    scale = Fraction(2) ** power
    rings = [[(float(x * scale), float(y * scale)) for x, y in ring] for ring in rings]
    rings = transform_rings(rings, transform)
    result = check(rings)
    assert result is not None  # cell polygons are always well formed
    assert triangles_area2(result.points, result.triangles.tolist()) == 2 * kept * scale * scale


@st.composite
def star_polygons(draw):
    """A polygon star-shaped around the origin from small integer vertices, angles sorted exactly."""
    pts = draw(st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6)).filter(lambda p: p != (0, 0)),
                        min_size=3, max_size=14, unique=True))
    pts.sort(key=lambda p: math.atan2(p[1], p[0]))  # only orders the input; any order is a valid test
    return pts


def nudge(rings, moves):
    """Move the vertices named by `moves` ((vertex, axis, up), counted over all rings) by one ulp."""
    flat = [list(map(float, p)) for ring in rings for p in ring]
    for vertex, axis, up in moves:
        p = flat[vertex % len(flat)]
        p[axis] = math.nextafter(p[axis], math.inf if up else -math.inf)
    out, start = [], 0
    for ring in rings:
        out.append(flat[start:start + len(ring)])
        start += len(ring)
    return out


def nudged(rings):
    """Some vertices moved by one ulp (math.nextafter), drawn last: near-degenerate input."""
    moves = st.lists(st.tuples(st.integers(0, 200), st.integers(0, 1), st.booleans()), max_size=6)
    return moves.map(lambda m: nudge(rings, m))


star_rings = st.tuples(star_polygons(), st.lists(star_polygons(), max_size=2)).map(
    lambda oh: [oh[0]] + [[(x / 8, y / 8) for x, y in h] for h in oh[1]])


@given(star_rings.flatmap(lambda rings: st.tuples(st.just(rings), nudged(rings))))
@SETTINGS
@example(([[(0, -1), (1, 0), (0, 1), (-1, 0)]], [[(0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)]]))
def test_random_polygons_valid_or_rejected(case):
    rings, near = case
    check(rings)
    check(near)


def with_duplicates_and_collinear(rings, choices, closing):
    """Insert after each vertex nothing (0, 3), a duplicate (1) or the edge's midpoint (2)."""
    out, k = [], 0
    for ring, close in zip(rings, closing):
        new = []
        for i, p in enumerate(ring):
            new.append(p)
            q = ring[(i + 1) % len(ring)]
            if choices[k] == 1:
                new.append(p)  # a consecutive duplicate
            elif choices[k] == 2:
                new.append(((p[0] + q[0]) / 2, (p[1] + q[1]) / 2))  # a collinear vertex
            k += 1
        out.append(new + [new[0]] if close else new)  # the closing point repeated, or not
    return out


def duplicates_and_collinear(polygon):
    rings, _ = polygon
    n = sum(len(ring) for ring in rings)
    return st.tuples(st.lists(st.integers(0, 3), min_size=n, max_size=n),
                     st.lists(st.booleans(), min_size=len(rings), max_size=len(rings))).map(
        lambda drawn: with_duplicates_and_collinear(rings, *drawn))


@given(cell_polygons().flatmap(duplicates_and_collinear))
@SETTINGS
def test_duplicates_and_collinear_inserted(rings):
    check(rings)


@given(cell_polygons().flatmap(lambda polygon: nudged(polygon[0])))
@SETTINGS
def test_near_degenerate_cells_valid_or_rejected(rings):
    check(rings)
