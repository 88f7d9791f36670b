"""The fuzz strategies yield well-formed input, checked by an independent exact winding oracle."""
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from earclip_exact import triangulate
from earclip_exact.errors import InvalidPolygonError
from fuzz import shapes
from fuzz.strategies import FAMILIES, ILL_FORMED_FAMILIES, cases, family, polygons
from oracle import on_some_edge, winding_number

FEW = settings(max_examples=8, deadline=None, database=None, suppress_health_check=list(HealthCheck))


def sample_points(rings, picks):
    """Points just beside chosen edges (both sides) and at edge midpoints' neighbours, exactly."""
    edges = [(ring[i - 1], ring[i]) for ring in rings for i in range(len(ring))]
    points = []
    for pick, side in picks:
        (ax, ay), (bx, by) = edges[pick % len(edges)]
        ax, ay, bx, by = map(Fraction, (ax, ay, bx, by))
        mx, my = (ax + bx) / 2, (ay + by) / 2
        nx, ny = -(by - ay) / 1024, (bx - ax) / 1024  # a short normal, scaled like the edge
        points.append((mx + side * nx, my + side * ny))
    return [p for p in points if not on_some_edge(p, rings)]


@pytest.mark.parametrize("name", FAMILIES)
def test_family_is_well_formed_at_sampled_points(name):
    @FEW
    @given(family(name), st.lists(st.tuples(st.integers(0, 10**6), st.sampled_from((-1, 1))),
                                  min_size=6, max_size=16))
    def check(rings, picks):
        assert rings and all(len(ring) >= 3 for ring in rings)
        for p in sample_points(rings, picks):
            assert winding_number(p, rings) in (0, 1), (rings, p)
    check()


@pytest.mark.parametrize("name", ILL_FORMED_FAMILIES)
def test_ill_formed_family_is_rejected_with_a_true_witness(name):
    @FEW
    @given(family(name))
    def check(rings):
        with pytest.raises(InvalidPolygonError) as info:
            triangulate(rings)
        witness = info.value.witness
        assert not on_some_edge(witness, rings)
        w = winding_number(witness, rings)
        assert w == info.value.winding and w not in (0, 1)
    check()


@FEW
@given(family("huge"))
def test_huge_family_is_scaled_by_at_least_2_to_the_900_and_stays_below_1e300(rings):
    values = [abs(v) for ring in rings for p in ring for v in p]
    assert max(values) >= 2.0**900 and max(values) < 1e300


@FEW
@given(family("tiny"))
def test_tiny_family_reaches_the_subnormals(rings):
    assert min(abs(v) for ring in rings for p in ring for v in p if v != 0) < 2.2250738585072014e-308


@FEW
@given(family("integer"))
def test_integer_family_has_int_coordinates_exact_in_float64(rings):
    values = [v for ring in rings for p in ring for v in p]
    assert all(type(v) is int and abs(v) <= 2**53 for v in values)


def test_families_can_be_switched_off():
    seen = set()

    @FEW
    @given(cases(["spiral", "comb"]))
    def collect(case):
        seen.add(case[0])
    collect()
    assert seen <= {"spiral", "comb"} and seen
    with pytest.raises(ValueError):
        polygons(["no_such_family"])


def test_spiral_is_the_traced_boundary_of_its_cells():
    ring = shapes.trace_cells(shapes.spiral_cells(4))
    # area by the shoelace formula equals the number of cells, counted by hand: 1 + 2 + 2 + 4 + 4
    area2 = sum(ring[i - 1][0] * ring[i][1] - ring[i][0] * ring[i - 1][1] for i in range(len(ring)))
    assert area2 == 2 * 13


def test_scale_range_is_exact_at_both_ends():
    rings = [[(3.0, 0.5), (1.0, 7.0), (2.0, 2.0)]]
    lo, hi = shapes.scale_range(rings)
    for k in (lo, hi):
        scaled = shapes.scale_rings(rings, k)
        assert all(Fraction(a) == Fraction(b) * Fraction(2) ** k
                   for ring, sring in zip(rings, scaled) for p, q in zip(ring, sring) for b, a in zip(p, q))


def test_nudge_moves_by_ulps_only():
    (x, y), = shapes.nudge([[(1.0, 3.0)]], [(0, 0, 1, 2)])[0]
    assert x == 1.0 and Fraction(y) - 3 == 2 * Fraction(2) ** -51
