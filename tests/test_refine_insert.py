"""insert_points: interior points become vertices of a valid, locally Delaunay, canonical mesh.

Oracles: the validator (new vertices as Steiner points), the Fraction incircle of test_refine,
Shewchuk's Triangle, and hand-made expectations for the errors.
"""
import json
import math
import random
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from earclip_exact.api import triangulate
from earclip_exact.errors import InputError
from earclip_exact.mesh.refinement import insert_points
from earclip_exact import validate
from oracle import TRANSFORMS, transform_rings
from oracle_refine import (INVERSE, count_ties, exact, grid_boundary_ring, half_edges, incircle_exact,
                         interior_quads, symmetries, triangle_cdt, triangle_set)

DATA = Path(__file__).parent / "data" / "earcut"


def grid_case(size, centre):
    ring = grid_boundary_ring(size, size, (centre, centre))
    inner = [(x + centre, y + centre) for x in range(1, size) for y in range(1, size)]
    return [ring], inner


def transform_points(points, name):
    return [TRANSFORMS[name](x, y) for x, y in points]


def insert_checked(rings, points):
    """insert_points on triangulate(rings), with the validator and Fraction oracles applied."""
    before = triangulate(rings)
    after = insert_points(before, points)
    assert len(after.triangles) == len(before.triangles) + 2 * len(points)
    assert after.points[len(before.points):] == [tuple(p) for p in points]
    assert np.array_equal(after.vertices[:len(before.vertices)], before.vertices)
    assert validate(rings, after.triangles, after.vertices).valid
    assert set(np.unique(after.triangles).tolist()) >= set(range(len(before.points), len(after.points)))
    assert all(incircle_exact(*quad) <= 0 for quad in interior_quads(after))
    return after


@pytest.mark.parametrize("centre", [0, -3])
def test_full_grid_is_valid_delaunay_and_canonical(centre):
    rings, inner = grid_case(6, centre)
    after = insert_checked(rings, inner)
    assert count_ties(after) > 0
    expected = triangle_set(after)
    assert triangle_set(insert_points(triangulate(rings), inner[::-1])) == expected
    allowed = [{frozenset(TRANSFORMS[s](*p) for p in tri) for tri in expected} for s in symmetries(after)]
    for name in TRANSFORMS:
        moved = insert_points(triangulate(transform_rings(rings, name)), transform_points(inner, name))
        if symmetries(after) == ["identity"]:
            assert triangle_set(moved, INVERSE[name]) == expected, name
        else:
            assert triangle_set(moved, INVERSE[name]) in allowed, name


def test_point_on_interior_edge_splits_two_triangles():
    square = [[(0, 0), (2, 0), (2, 2), (0, 2)]]
    before = triangulate(square)
    half = half_edges(before)
    (a, b), = [(u, v) for u, v in half if u < v and (v, u) in half]
    (ax, ay), (bx, by) = exact(before.points[a]), exact(before.points[b])
    middle = ((ax + bx) / 2, (ay + by) / 2)
    after = insert_checked(square, [middle])
    assert len(after.triangles) == 4
    assert all(len(after.points) - 1 in row for row in after.triangles.tolist())


def test_fraction_and_numpy_points():
    rings = [[(0, 0), (9, 0), (9, 7), (0, 7)]]
    insert_checked(rings, [(Fraction(1, 3), Fraction(2, 7)), (np.int64(4), np.float64(3.5)), (8, 6.25)])


def test_matches_triangle_with_points_on_a_fixture():
    rings = json.loads((DATA / "dude.json").read_text())
    base = triangulate(rings)
    # rounded centroids of a few triangles: inside the region (checked by insert_points' errors)
    corners = base.vertices[base.triangles[::9]]
    points = [tuple(map(float, c)) for c in corners.mean(axis=1)]
    after = insert_checked(rings, points)
    assert count_ties(after) == 0
    n_points, out = triangle_cdt(rings, points)
    assert len(out["vertices"]) == n_points
    theirs = {frozenset(exact(p) for p in out["vertices"][row]) for row in out["triangles"].tolist()}
    assert triangle_set(after) <= theirs  # and validate proved they tile the region


@pytest.mark.parametrize("point, message", [
    ((5, 5), "outside the region"),
    ((-1, 0.5), "outside the region"),
    ((2, 0), "boundary"),
    ((4, 1), "boundary"),
    ((0, 0), "vertex"),
    ((math.nan, 1), "NaN or infinite"),
    ((1, math.inf), "NaN or infinite"),
    (("1", 1), "not a real number"),
    ((True, 1), "not a real number"),
    ((1, 2, 3), "not a pair"),
    (7, "not a pair"),
])
def test_bad_point_raises_input_error_naming_it(point, message):
    square = [[(0, 0), (4, 0), (4, 4), (0, 4)]]
    with pytest.raises(InputError, match=message) as info:
        insert_points(triangulate(square), [(1, 1), point])
    assert info.value.where == "point 1"


def test_duplicate_point_raises():
    square = [[(0, 0), (4, 0), (4, 4), (0, 4)]]
    with pytest.raises(InputError, match="vertex"):
        insert_points(triangulate(square), [(1, 1), (1.0, 1.0)])


def test_point_in_a_hole_is_outside():
    rings = [[(0, 0), (9, 0), (9, 9), (0, 9)], [(3, 3), (6, 3), (6, 6), (3, 6)]]
    with pytest.raises(InputError, match="outside"):
        insert_points(triangulate(rings), [(4, 4)])


lattice_points = st.lists(st.tuples(st.integers(1, 11), st.integers(1, 7)), min_size=1, max_size=25,
                          unique=True)


@settings(max_examples=40, deadline=None)
@given(lattice_points, st.randoms(use_true_random=False))
@example([(3, 4), (2, 2), (4, 2), (2, 6), (4, 6)], random.Random(0))  # cocircular around (3, 4)
def test_random_lattice_points_in_an_l_shape(points, rnd):
    # an L-shaped region (reflex corner at (6, 4)), so constraints matter; lattice points make ties
    rings = [[(0, 0), (12, 0), (12, 4), (6, 4), (6, 8), (0, 8)]]
    points = [p for p in points if not (p[0] >= 6 and p[1] >= 4)]
    if not points:
        return
    after = insert_checked(rings, points)
    shuffled = points[:]
    rnd.shuffle(shuffled)
    reversed_ring = [rings[0][::-1]]
    assert triangle_set(insert_points(triangulate(reversed_ring), shuffled)) == triangle_set(after)
    if not count_ties(after):
        n_points, out = triangle_cdt(rings, points)
        assert len(out["vertices"]) == n_points
        theirs = {frozenset(exact(p) for p in out["vertices"][row]) for row in out["triangles"].tolist()}
        assert triangle_set(after) <= theirs


def test_a_point_in_every_triangle_of_a_fixture_with_holes():
    # many candidates per grid cell, long slivers in the big-box list, holes around
    rings = json.loads((DATA / "water3b.json").read_text())
    base = triangulate(rings)
    corners = base.vertices[base.triangles]
    points = sorted({tuple(map(float, c)) for c in corners.mean(axis=1)})
    inside = []
    for p in points:  # a rounded centroid of a sliver may leave its triangle: keep those inside
        try:
            insert_points(base, [p])
            inside.append(p)
        except InputError:
            pass
    assert len(inside) > len(points) // 2
    insert_checked(rings, inside)


def test_integer_coordinates_far_beyond_the_float_safe_domain():
    big = 3 ** 620  # about 2^982: exact integers, the exact path of the core
    rings = [[(0, 0), (4 * big, 0), (4 * big, 4 * big), (0, 4 * big)]]
    points = [(big, 2 * big), (3 * big, Fraction(5, 2) * big)]
    after = insert_points(triangulate(rings), points)
    assert after.points[-2:] == points
    # the float vertices are rounded here: the validator gets the exact points
    assert validate(rings, after.triangles, after.points).valid
    assert all(incircle_exact(*quad) <= 0 for quad in interior_quads(after))
    with pytest.raises(InputError, match="outside"):
        insert_points(triangulate(rings), [(5 * big, big)])
