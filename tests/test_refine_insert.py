"""insert_points: interior points become vertices of a valid, locally Delaunay, canonical mesh.

Oracles: the validator (new vertices as Steiner points), the Fraction incircle of test_refine,
Shewchuk's Triangle, and hand-made expectations for the errors.
"""
import json
import math
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from earclip_exact.api import triangulate
from earclip_exact.errors import InputError
from earclip_exact.refine import insert_points
from earclip_exact.validate import validate
from oracle import TRANSFORMS, transform_rings
from test_refine import (INVERSE, count_ties, exact, grid_boundary_ring, half_edges, incircle_exact, interior_quads,
                         symmetries, triangle_set)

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
    import triangle
    rings = json.loads((DATA / "dude.json").read_text())
    base = triangulate(rings)
    # rounded centroids of a few triangles: inside the region (checked by insert_points' errors)
    corners = base.vertices[base.triangles[::9]]
    points = [tuple(map(float, c)) for c in corners.mean(axis=1)]
    after = insert_checked(rings, points)
    assert count_ties(after) == 0
    index, segments = {}, set()
    for ring in rings:
        ids = [index.setdefault(tuple(p), len(index)) for p in ring]
        segments |= {(min(a, b), max(a, b)) for a, b in zip(ids, ids[1:] + ids[:1]) if a != b}
    for p in points:
        index.setdefault(p, len(index))
    out = triangle.triangulate({"vertices": np.array(list(index), float),
                                "segments": np.array(sorted(segments))}, "pQ")
    assert len(out["vertices"]) == len(index)
    theirs = {frozenset((Fraction(x), Fraction(y)) for x, y in out["vertices"][row]) for row in out["triangles"]}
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
