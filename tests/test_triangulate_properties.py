"""Hypothesis properties of triangulate: always valid and conforming, or rejected with a true witness.

Strategies build input from small integers and nudge it last, so failures shrink to a few
readable vertices.
"""
import math
from fractions import Fraction

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from earclip_exact import triangulate
from earclip_exact.errors import InvalidPolygonError
from earclip_exact import validate
from oracle import on_some_edge, region_area2, transform_rings, triangles_area2, winding_number, TRANSFORMS

SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def check(rings):
    """The whole contract on one input: valid, conforming, exact area; or a true witness."""
    try:
        result = triangulate(rings)
    except InvalidPolygonError as error:
        assert not on_some_edge(error.witness, rings)
        assert winding_number(error.witness, rings) == error.winding
        assert error.winding not in (0, 1)
        return None
    report = validate(rings, result.triangles)
    assert report.valid, report.defects[:3]
    assert not report.steiner_points
    assert report.conforming, (report.t_junctions[:3], report.boundary_corners_missing[:3])
    assert triangles_area2(result.points, result.triangles.tolist()) == region_area2(rings)
    return result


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
    collinear = draw(st.booleans())
    rings = [square_ring(k, collinear)]
    for i in range(k):
        for j in range(k):
            if not kept[i * k + j]:
                hole = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
                if draw(st.booleans()):
                    hole = hole[::-1]
                shift = draw(st.integers(0, 3))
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


@st.composite
def nudged(draw, rings):
    """Move some vertices by one ulp (math.nextafter): near-degenerate input, decided exactly."""
    out = []
    for ring in rings:
        ring = [list(map(float, p)) for p in ring]
        for p in ring:
            if draw(st.integers(0, 4)) == 0:
                axis = draw(st.integers(0, 1))
                p[axis] = math.nextafter(p[axis], draw(st.sampled_from([math.inf, -math.inf])))
        out.append(ring)
    return out


@given(star_polygons(), st.lists(star_polygons(), max_size=2), st.data())
@SETTINGS
@example(outer=[(0, -1), (1, 0), (0, 1), (-1, 0)], holes=[], data=None)
def test_random_polygons_valid_or_rejected(outer, holes, data):
    rings = [outer] + [[(x / 8, y / 8) for x, y in h] for h in holes]
    check(rings)
    if data is not None:
        check(data.draw(nudged(rings)))


@given(cell_polygons(), st.data())
@SETTINGS
def test_duplicates_and_collinear_inserted(polygon, data):
    rings, _ = polygon
    out = []
    for ring in rings:
        new = []
        for i, p in enumerate(ring):
            new.append(p)
            q = ring[(i + 1) % len(ring)]
            choice = data.draw(st.integers(0, 3))
            if choice == 1:
                new.append(p)  # a consecutive duplicate
            elif choice == 2:
                new.append(((p[0] + q[0]) / 2, (p[1] + q[1]) / 2))  # a collinear vertex
        if data.draw(st.booleans()):
            new.append(new[0])  # the closing point repeated
        out.append(new)
    check(out)


@given(cell_polygons(), st.data())
@SETTINGS
def test_near_degenerate_cells_valid_or_rejected(polygon, data):
    rings, _ = polygon
    check(data.draw(nudged(rings)))
