"""The validator's input domain equals the triangulator's (issue 15, item 5): each bug found, as a
regression case named for its shape, with the input as a literal.

Expected answers come from Fractions (signed areas by the shoelace formula), never from the code
under test.
"""
from fractions import Fraction

import numpy as np
import pytest

from earclip_exact import InputError, insert_points, triangulate, validate

H = 1.7e308  # near the largest double: differences of coordinates overflow


def exact(v):
    return Fraction(*v.as_integer_ratio())  # every real type here, numpy.longdouble included


def double_area(a, b, c):
    a, b, c = [tuple(map(exact, p)) for p in (a, b, c)]
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def exact_triangle_areas(t):
    return [double_area(*(t.exact_vertices[i] for i in row)) for row in t.triangles.tolist()]


def ring_double_area(ring):
    ring = [tuple(map(exact, p)) for p in ring]
    return sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(ring, ring[1:] + ring[:1]))


@pytest.mark.skipif(np.finfo(np.longdouble).nmant < 61, reason="long double holds no 61-bit significand here")
def test_long_double_sliver_is_not_judged_zero_area():
    sliver = np.array([[0, 0], [1, 1], [0.5, 0.5]], dtype=np.longdouble)
    sliver[2, 1] += np.longdouble(2) ** -60  # (0.5, 0.5 + 2**-60): lost when rounded to float64
    t = triangulate([sliver])
    assert [double_area(*(sliver[i] for i in row)) > 0 for row in t.triangles.tolist()] == [True]
    for form in (sliver, list(sliver), [tuple(p) for p in sliver]):
        report = validate([form], t.triangles)
        assert report.valid, report.counts()
    assert not validate([sliver], t.triangles[:, ::-1]).valid  # and clockwise is still caught


def test_pentagon_near_the_largest_double_validates_without_grid_overflow():
    pentagon = [(-H, -H), (H, -H), (H, H), (0.0, H / 2), (-H, H)]
    t = triangulate([pentagon])
    assert sum(exact_triangle_areas(t)) == ring_double_area(pentagon)
    for form in (pentagon, np.array(pentagon)):
        assert validate([form], t.triangles).valid
        short = validate([form], t.triangles[:-1])
        dropped = exact_triangle_areas(t)[-1] / 2
        assert not short.valid and short.area_deviation == -dropped


def test_numpy_and_list_coordinates_share_one_domain():
    square = [(-1e306, -1e306), (1e306, -1e306), (1e306, 1e306), (-1e306, 1e306)]
    triangles = [[0, 1, 2], [0, 2, 3]]
    assert validate([square], triangles).valid  # was "too large (more than 2**1000)" for a list
    assert validate([np.array(square)], triangles).valid  # while the same numpy array passed
    beyond = [(0, 0), (Fraction(2) ** 1024, 0), (0, 1)]
    for form in (beyond, np.array(beyond, dtype=object)):
        with pytest.raises(InputError, match="beyond the float64 range"):
            validate([form], [[0, 1, 2]])


def test_point_near_the_float_range_is_inserted_exactly():
    # points= once went through float(): an integer past 2**53 was rounded, one past the float64
    # range raised OverflowError. Now it is read by the rings' reader: exact, in the same domain.
    triangle = [(0, 0), (2 ** 1020, 0), (0, 2 ** 1020)]
    t = triangulate([triangle], points=[(2 ** 1000 + 1, 1)])
    areas = exact_triangle_areas(t)
    assert all(a > 0 for a in areas) and sum(areas) == ring_double_area(triangle)
    assert t.exact_vertices[3] == (2 ** 1000 + 1, 1)
    assert t.vertices[3].tolist() == [2.0 ** 1000, 1.0]  # rounded for display, decided exactly


def test_point_beyond_the_float_range_is_an_input_error_naming_it():
    triangle = [(0, 0), (2 ** 1020, 0), (0, 2 ** 1020)]
    with pytest.raises(InputError, match="point 0"):  # was OverflowError in float()
        triangulate([triangle], points=[(10 ** 400, 1)])


def test_long_double_and_fraction_points_are_inserted_without_rounding():
    square = [(0, 0), (1, 0), (1, 1), (0, 1)]
    near_third, third = np.longdouble(1) / 3, Fraction(1, 3)
    t = insert_points(triangulate([square]), [(near_third, third)])  # float() rounded it before
    assert t.points[-1] == (exact(near_third), third)
    assert sum(exact_triangle_areas(t)) == ring_double_area(square)
