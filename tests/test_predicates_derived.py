"""Derived predicates against Fraction oracles that share no logic with them (parametric solutions
and an exact pseudo-angle instead of orientation signs), on small-integer inputs full of degenerate
cases, nudged last, and on each degenerate case their docstrings spell out.
"""
import math
from decimal import Decimal
from fractions import Fraction

import gmpy2
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from predicates import (PredicateInputError, SectorLocation, SegmentIntersection, SegmentLocation,
                        TriangleLocation, classify_segments, compare_xy, intersection_point,
                        locate_in_sector, locate_point_segment, point_in_triangle, same_point)

SETTINGS = settings(max_examples=400, deadline=None)


# -- oracles --------------------------------------------------------------------------------------

def fr(p):
    return Fraction(p[0]), Fraction(p[1])


def sub(p, q):
    return p[0] - q[0], p[1] - q[1]


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def det2(u, v):
    return u[0] * v[1] - u[1] * v[0]


def on_closed_segment(p, a, b):
    """p on the closed segment ab, by the parameter of p along ab (a == b: p == a)."""
    p, a, b = fr(p), fr(a), fr(b)
    if a == b:
        return p == a
    r = sub(b, a)
    return det2(r, sub(p, a)) == 0 and 0 <= dot(sub(p, a), r) <= dot(r, r)


def segment_oracle(p, a, b):
    p, a, b = fr(p), fr(a), fr(b)
    if p == a:
        return SegmentLocation.AT_START
    if p == b:
        return SegmentLocation.AT_END
    side = det2(sub(b, a), sub(p, a))
    if side:
        return SegmentLocation.LEFT if side > 0 else SegmentLocation.RIGHT
    r = sub(b, a)
    if a != b and 0 < dot(sub(p, a), r) < dot(r, r):
        return SegmentLocation.INTERIOR
    return SegmentLocation.BEYOND


def triangle_oracle(p, a, b, c):
    p, a, b, c = fr(p), fr(a), fr(b), fr(c)
    if p in (a, b, c):
        return TriangleLocation.AT_VERTEX
    area = det2(sub(b, a), sub(c, a))
    if area == 0:
        edges = [(u, v) for u, v in ((a, b), (b, c), (c, a)) if u != v]
        on = any(on_closed_segment(p, u, v) for u, v in edges)
        return TriangleLocation.ON_EDGE if on else TriangleLocation.OUTSIDE
    weights = [det2(sub(v, u), sub(p, u)) / area for u, v in ((b, c), (c, a), (a, b))]  # barycentric
    if min(weights) < 0:
        return TriangleLocation.OUTSIDE
    return TriangleLocation.ON_EDGE if min(weights) == 0 else TriangleLocation.INSIDE


def intersection_oracle(a, b, c, d):
    """(kind, the common point or None), by solving a + t r = c + u s exactly."""
    a, b, c, d = fr(a), fr(b), fr(c), fr(d)
    r, s = sub(b, a), sub(d, c)
    denom = det2(r, s)
    if denom:
        t = det2(sub(c, a), s) / denom
        u = det2(sub(c, a), r) / denom
        if not (0 <= t <= 1 and 0 <= u <= 1):
            return SegmentIntersection.DISJOINT, None
        point = (a[0] + t * r[0], a[1] + t * r[1])
        if 0 < t < 1 and 0 < u < 1:
            return SegmentIntersection.CROSSING, point
        return SegmentIntersection.TOUCHING, point
    common = {p for p in (a, b, c, d) if on_closed_segment(p, a, b) and on_closed_segment(p, c, d)}
    if not common:
        return SegmentIntersection.DISJOINT, None
    if len(common) == 1:
        return SegmentIntersection.TOUCHING, common.pop()
    return SegmentIntersection.OVERLAP, None


def diamond_angle(v):
    """An exact rational in [0, 4), strictly increasing with the counter-clockwise angle of v != 0."""
    x, y = v
    if y >= 0 and x > 0:
        return y / (x + y)
    if y > 0 and x <= 0:
        return 1 + (-x) / (-x + y)
    if y <= 0 and x < 0:
        return 2 + (-y) / (-x - y)
    return 3 + x / (x - y)


def sector_oracle(p, apex, first, second):
    p, o, f, s = fr(p), fr(apex), fr(first), fr(second)
    if p == o:
        return SectorLocation.AT_APEX
    fv = sub(f, o)

    def angle_from_first(q):  # q in the frame where the first ray is the positive x axis
        v = sub(q, o)
        return diamond_angle((dot(fv, v), det2(fv, v)))

    ap, as_ = angle_from_first(p), angle_from_first(s)
    if ap == 0:
        return SectorLocation.ON_FIRST
    if ap == as_:
        return SectorLocation.ON_SECOND
    if as_ == 0:
        return SectorLocation.INSIDE  # the full turn less the ray
    return SectorLocation.INSIDE if ap < as_ else SectorLocation.OUTSIDE


# -- strategies: small integers (many degeneracies), then a type and maybe a nudge --------------

small = st.integers(-3, 3)
small_point = st.tuples(small, small)
kinds = st.sampled_from(["int", "float", "Fraction", "mpq", "Decimal", "scaled"])


def as_kind(p, kind):
    x, y = p
    if kind == "float":
        return float(x), float(y)
    if kind == "Fraction":
        return Fraction(x, 3), Fraction(y, 3)  # thirds: not representable as floats
    if kind == "mpq":
        return gmpy2.mpq(x), gmpy2.mpq(y)
    if kind == "Decimal":
        return Decimal(x) / 4, Decimal(y) / 4
    if kind == "scaled":
        return math.ldexp(x, -1070), math.ldexp(y, -1070)  # subnormal coordinates
    return x, y


@st.composite
def point_sets(draw, n):
    points = draw(st.lists(small_point, min_size=n, max_size=n))
    kind = draw(kinds)
    points = [as_kind(p, kind) for p in points]
    if kind == "float" and draw(st.booleans()):  # nudge one coordinate by one ulp, last
        i, axis, up = draw(st.integers(0, n - 1)), draw(st.integers(0, 1)), draw(st.booleans())
        moved = list(points[i])
        moved[axis] = math.nextafter(moved[axis], math.inf if up else -math.inf)
        points[i] = tuple(moved)
    return points


# -- properties -----------------------------------------------------------------------------------

@SETTINGS
@given(point_sets(3))
def test_locate_point_segment_matches_oracle(points):
    assert locate_point_segment(*points) is segment_oracle(*points)


@SETTINGS
@given(point_sets(4))
def test_point_in_triangle_matches_oracle(points):
    assert point_in_triangle(*points) is triangle_oracle(*points)


@SETTINGS
@given(point_sets(4))
def test_classify_segments_and_intersection_point_match_oracle(points):
    kind, point = intersection_oracle(*points)
    assert classify_segments(*points) is kind
    assert intersection_point(*points) == point
    if point is not None:
        assert all(type(v) is Fraction for v in intersection_point(*points))


@SETTINGS
@given(point_sets(4))
def test_locate_in_sector_matches_oracle(points):
    p, apex, first, second = points
    if fr(first) == fr(apex) or fr(second) == fr(apex):
        with pytest.raises(PredicateInputError):
            locate_in_sector(p, apex, first, second)
    else:
        assert locate_in_sector(p, apex, first, second) is sector_oracle(p, apex, first, second)


@SETTINGS
@given(point_sets(2))
def test_same_point_and_compare_xy_match_oracle(points):
    p, q = fr(points[0]), fr(points[1])
    assert same_point(*points) == (p == q)
    assert compare_xy(*points) == (p > q) - (p < q)


# -- each degenerate case of the docstrings, as a named literal -------------------------------

SEGMENT_CASES = {  # p, a, b
    "left": ((1, 1), (0, 0), (2, 0)), "right": ((1, -1), (0, 0), (2, 0)),
    "at_start": ((0, 0), (0, 0), (2, 0)), "at_end": ((2, 0), (0, 0), (2, 0)),
    "interior": ((1, 0), (0, 0), (2, 0)), "beyond_after": ((3, 0), (0, 0), (2, 0)),
    "beyond_before": ((-1, 0), (0, 0), (2, 0)),
    "degenerate_segment_elsewhere": ((1, 1), (0, 0), (0, 0)),
    "degenerate_segment_at_it": ((0, 0), (0, 0), (0, 0)),
    "interior_one_ulp_off": ((0.5, math.nextafter(0.5, 1)), (0.0, 0.0), (1.0, 1.0)),
}


@pytest.mark.parametrize("name", sorted(SEGMENT_CASES))
def test_locate_point_segment_degenerate_cases(name):
    case = SEGMENT_CASES[name]
    assert locate_point_segment(*case) is segment_oracle(*case)


TRIANGLE_CASES = {  # p, a, b, c
    "inside": ((1, 1), (0, 0), (4, 0), (0, 4)), "on_edge": ((2, 0), (0, 0), (4, 0), (0, 4)),
    "on_hypotenuse": ((2, 2), (0, 0), (4, 0), (0, 4)), "at_vertex": ((4, 0), (0, 0), (4, 0), (0, 4)),
    "outside": ((3, 3), (0, 0), (4, 0), (0, 4)),
    "on_edge_line_beyond": ((5, 0), (0, 0), (4, 0), (0, 4)),
    "clockwise_inside": ((1, 1), (0, 0), (0, 4), (4, 0)),
    "degenerate_on_span": ((1, 1), (0, 0), (2, 2), (3, 3)),
    "degenerate_off_span": ((4, 4), (0, 0), (2, 2), (3, 3)),
    "degenerate_off_line": ((1, 0), (0, 0), (2, 2), (3, 3)),
    "all_corners_equal": ((1, 1), (0, 0), (0, 0), (0, 0)),
    "all_corners_equal_at_it": ((0, 0), (0, 0), (0, 0), (0, 0)),
    "two_corners_equal_on_span": ((1, 1), (0, 0), (0, 0), (2, 2)),
}


@pytest.mark.parametrize("name", sorted(TRIANGLE_CASES))
def test_point_in_triangle_degenerate_cases(name):
    case = TRIANGLE_CASES[name]
    assert point_in_triangle(*case) is triangle_oracle(*case)


SEGMENT_PAIR_CASES = {  # a, b, c, d
    "crossing": ((0, 0), (2, 2), (0, 2), (2, 0)),
    "touching_t": ((0, 0), (2, 2), (1, 1), (3, 0)),
    "touching_endpoints": ((0, 0), (1, 1), (1, 1), (2, 0)),
    "overlap": ((0, 0), (2, 2), (1, 1), (3, 3)),
    "collinear_touching": ((0, 0), (1, 1), (1, 1), (3, 3)),
    "collinear_disjoint": ((0, 0), (2, 2), (3, 3), (4, 4)),
    "parallel": ((0, 0), (2, 0), (0, 1), (2, 1)),
    "contained": ((0, 0), (4, 0), (1, 0), (2, 0)),
    "identical": ((0, 0), (4, 0), (4, 0), (0, 0)),
    "point_on_segment": ((1, 0), (1, 0), (0, 0), (4, 0)),
    "point_at_endpoint": ((0, 0), (0, 0), (0, 0), (4, 0)),
    "point_off_segment": ((1, 1), (1, 1), (0, 0), (4, 0)),
    "point_on_line_beyond": ((5, 0), (5, 0), (0, 0), (4, 0)),
    "two_equal_points": ((1, 1), (1, 1), (1, 1), (1, 1)),
    "two_distinct_points": ((1, 1), (1, 1), (2, 1), (2, 1)),
    "line_meets_beyond_segment": ((0, 0), (1, 1), (3, 0), (3, 5)),
    "crossing_at_thirds": ((0, 0), (3, 1), (0, 1), (1, 0)),
    "near_miss_by_one_ulp": ((0.0, 0.0), (1.0, 1.0), (0.5, math.nextafter(0.5, 1)), (2.0, 3.0)),
}


@pytest.mark.parametrize("name", sorted(SEGMENT_PAIR_CASES))
def test_classify_segments_and_intersection_point_degenerate_cases(name):
    case = SEGMENT_PAIR_CASES[name]
    kind, point = intersection_oracle(*case)
    assert classify_segments(*case) is kind
    assert intersection_point(*case) == point


SECTOR_CASES = {  # p, apex, first, second
    "convex_inside": ((1, 1), (0, 0), (1, 0), (0, 1)),
    "convex_outside": ((-1, -1), (0, 0), (1, 0), (0, 1)),
    "on_first": ((2, 0), (0, 0), (1, 0), (0, 1)), "on_second": ((0, 3), (0, 0), (1, 0), (0, 1)),
    "at_apex": ((0, 0), (0, 0), (1, 0), (0, 1)),
    "behind_first": ((-2, 0), (0, 0), (1, 0), (0, 1)),
    "reflex_inside": ((-1, -1), (0, 0), (0, 1), (1, 0)),
    "reflex_outside": ((1, 1), (0, 0), (0, 1), (1, 0)),
    "reflex_behind_first": ((0, -2), (0, 0), (0, 1), (1, 0)),
    "straight_left": ((0, 1), (0, 0), (1, 0), (-1, 0)),
    "straight_right": ((0, -1), (0, 0), (1, 0), (-1, 0)),
    "straight_on_second": ((-5, 0), (0, 0), (1, 0), (-1, 0)),
    "full_turn_inside": ((0, -1), (0, 0), (1, 0), (2, 0)),
    "full_turn_on_ray": ((3, 0), (0, 0), (1, 0), (2, 0)),
    "full_turn_behind": ((-3, 0), (0, 0), (1, 0), (2, 0)),
}


@pytest.mark.parametrize("name", sorted(SECTOR_CASES))
def test_locate_in_sector_degenerate_cases(name):
    case = SECTOR_CASES[name]
    assert locate_in_sector(*case) is sector_oracle(*case)


@pytest.mark.parametrize("apex_like", ["first", "second"])
def test_locate_in_sector_rejects_a_ray_point_at_the_apex(apex_like):
    args = {"first": (1, 0), "second": (0, 1)}
    args[apex_like] = (0.0, 0.0)
    with pytest.raises(PredicateInputError) as excinfo:
        locate_in_sector((1, 1), (0, 0), args["first"], args["second"])
    assert excinfo.value.argument == apex_like


# -- regressions and bad input ------------------------------------------------------------------

def test_compare_xy_big_int_against_float():
    # 2**53 + 1 - 2.0**53 rounds to 0.0 in floats: the comparison must not use a difference
    assert compare_xy((0, 2 ** 53 + 1), (0, 2.0 ** 53)) == 1
    assert compare_xy((2 ** 53 + 1, 0), (2.0 ** 53, 5)) == 1
    assert locate_in_sector((2 ** 53 + 1, 0), (2.0 ** 53, 0), (2.0 ** 54, 0), (0, 1)) is \
        SectorLocation.ON_FIRST


@pytest.mark.parametrize("bad", [math.nan, math.inf, "x", None, True])
def test_derived_predicates_name_the_bad_argument(bad):
    good = (0.0, 0.0)
    with pytest.raises(PredicateInputError) as excinfo:
        locate_point_segment((bad, 0.0), good, (1.0, 1.0))
    assert excinfo.value.argument == "p"
    with pytest.raises(PredicateInputError) as excinfo:
        point_in_triangle(good, (1.0, 0.0), (0.0, bad), (1.0, 1.0))
    assert excinfo.value.argument == "b"
    with pytest.raises(PredicateInputError) as excinfo:
        classify_segments(good, (1.0, 0.0), (0.0, 1.0), (bad, 1.0))
    assert excinfo.value.argument == "d"
    with pytest.raises(PredicateInputError) as excinfo:
        intersection_point(good, (1.0, 0.0), (bad, 1.0), (1.0, 1.0))
    assert excinfo.value.argument == "c"
    with pytest.raises(PredicateInputError) as excinfo:
        locate_in_sector(good, (bad, 1.0), (1.0, 0.0), (0.0, 1.0))
    assert excinfo.value.argument == "apex"
    with pytest.raises(PredicateInputError) as excinfo:
        same_point(good, (bad, 0.0))
    assert excinfo.value.argument == "q"
    with pytest.raises(PredicateInputError):
        compare_xy((1.0, 2.0, 3.0), good)
