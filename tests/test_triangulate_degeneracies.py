"""One named case for each degeneracy of the README's behaviour table, checked by independent oracles."""
import math

import numpy as np
import sys

import pytest

from earclip_exact import triangulate
from earclip_exact.errors import InputError, InvalidPolygonError
from earclip_exact import validate
from oracle import region_area2, signed_area2, triangles_area2, winding_number
from contract import check


@pytest.fixture(autouse=True, params=["earclip", "monotone"])
def method(request, monkeypatch):
    """Every test here runs once per method ("auto" is the monotone sweep): the module's
    ``triangulate`` takes that method."""
    import functools
    import earclip_exact
    monkeypatch.setattr(sys.modules[__name__], "triangulate",
                        functools.partial(earclip_exact.triangulate, method=request.param))
    return request.param


SQUARE = [(0, 0), (4, 0), (4, 4), (0, 4)]


def corners(result):
    return {tuple(result.vertices[i]) for i in result.triangles.reshape(-1).tolist()}


def test_closing_point_repeated_or_not():
    open_ring = check([SQUARE])
    closed = check([SQUARE + [SQUARE[0]]])
    assert len(open_ring.triangles) == len(closed.triangles) == 2
    assert len(closed.vertices) == 5  # the closing point keeps its row


def test_consecutive_duplicates():
    result = check([[(0, 0), (0, 0), (4, 0), (4, 0), (4, 0), (4, 4), (0, 4)]])
    assert len(result.triangles) == 2


def test_duplicates_far_apart_ring_touches_itself():
    # An hourglass: the ring passes (2, 2) twice; two triangles-worth lobes touching at a point.
    ring = [(0, 0), (4, 0), (2, 2), (4, 4), (0, 4), (2, 2)]
    result = check([ring])
    assert len(result.triangles) == 2
    assert (2, 2) in corners(result)


def test_runs_of_collinear_vertices_are_kept():
    ring = [(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (4, 4), (0, 4)]
    result = check([ring])
    assert {(1, 0), (2, 0), (3, 0)} <= corners(result)
    assert len(result.triangles) == 5  # a simple polygon of 7 vertices: 7 - 2 triangles


def test_spike_into_the_region_is_not_used():
    ring = [(0, 0), (4, 0), (4, 2), (2, 2), (4, 2), (4, 4), (0, 4)]  # spike tip (2, 2)
    result = check([ring])
    assert (2, 2) not in corners(result)
    assert (4, 2) in corners(result)


def test_zero_width_slit_out_of_the_region():
    ring = [(0, 0), (2, 0), (2, -3), (2, 0), (4, 0), (4, 4), (0, 4)]  # a slit poking outside
    result = check([ring])
    assert (2, -3) not in corners(result)


def test_vertex_of_one_ring_on_edge_of_another():
    result = check([SQUARE, [(2, 0), (3, 1), (1, 1)]])  # hole vertex on the outer ring's edge
    assert (2, 0) in corners(result)


def test_hole_touching_outer_at_vertex():
    check([SQUARE, [(0, 0), (2, 1), (1, 2)]])


def test_hole_touching_outer_along_edge():
    result = check([SQUARE, [(1, 0), (3, 0), (2, 1)]])
    assert {(1, 0), (3, 0)} <= corners(result)


def test_holes_touching_each_other_at_a_vertex():
    check([SQUARE, [(1, 1), (2, 1), (2, 2), (1, 2)], [(2, 2), (3, 2), (3, 3), (2, 3)]])


def test_holes_sharing_an_edge():
    result = check([SQUARE, [(1, 1), (2, 1), (2, 3), (1, 3)], [(2, 1), (3, 1), (3, 3), (2, 3)]])
    assert (2, 2) not in corners(result)  # not an input point: nothing is added


def test_self_tangent_ring():
    # The ring touches itself at (2, 2) from inside: a notch closing at one point.
    ring = [(0, 0), (4, 0), (4, 4), (2, 4), (2, 2), (3, 3), (1, 3), (2, 2), (2, 4), (0, 4)]
    check([ring])


def test_ring_of_zero_area_is_ignored():
    result = check([SQUARE, [(1, 1), (2, 2), (3, 3), (2, 2)]])
    assert len(result.triangles) == 2


def test_rings_with_fewer_than_three_points():
    result = check([SQUARE, [(1, 1)], [(2, 2), (3, 3)], []])
    assert len(result.triangles) == 2


def test_empty_input():
    result = triangulate([])
    assert result.triangles.shape == (0, 3) and result.vertices.shape == (0, 2)


def test_empty_region():
    result = check([[(0, 0), (1, 1), (2, 2)]])
    assert len(result.triangles) == 0


def test_hole_equal_to_outer_gives_empty_region():
    result = check([SQUARE, SQUARE[::-1]])
    assert len(result.triangles) == 0


def test_one_ulp_off_a_line_is_decided_exactly():
    y = math.nextafter(0.5, 1.0)
    result = check([[(0.0, 0.0), (0.5, y), (1.0, 1.0), (0.0, 1.0)]])  # (0.5, y) is just left of y = x
    assert len(result.triangles) == 2
    result = check([[(0.0, 0.0), (1.0, 1.0), (0.5, y), (0.0, 1.0)]])  # ... and now a reflex dent
    assert len(result.triangles) == 2


def test_crossing_rings_are_rejected_with_witness():
    with pytest.raises(InvalidPolygonError) as caught:
        triangulate([[(0, 0), (2, 2), (2, 0), (0, 2)]])  # a bow tie
    assert caught.value.winding in (-1, 2)
    assert caught.value.rings == (0,)


def test_hole_outside_outer_is_rejected():
    with pytest.raises(InvalidPolygonError) as caught:
        triangulate([SQUARE, [(5, 5), (6, 5), (6, 6)]])
    assert caught.value.winding == -1
    assert 5 < caught.value.witness[0] < 6


def test_overlapping_holes_are_rejected():
    with pytest.raises(InvalidPolygonError) as caught:
        triangulate([[(0, 0), (9, 0), (9, 9), (0, 9)], [(1, 1), (4, 1), (4, 4), (1, 4)],
                     [(2, 2), (5, 2), (5, 5), (2, 5)]])
    assert caught.value.winding == -1


def test_multipolygon_of_a_square_and_a_holed_square_tiles_both():
    holed = [[(5, 0), (9, 0), (9, 4), (5, 4)], [(6, 1), (6, 3), (8, 3), (8, 1)]]  # outer ccw, hole cw
    geo = {"type": "MultiPolygon", "coordinates": [[SQUARE], holed]}
    result = triangulate(geo)
    rings = [SQUARE] + holed
    # the region of the polygons is their union: w != 0 of the rings, outers ccw and the hole cw
    report = validate(rings, result.triangles, fill_rule="nonzero")
    assert report.valid and report.conforming, report.counts()
    assert triangles_area2(result.points, result.triangles.tolist()) == (
        abs(signed_area2(SQUARE)) + abs(signed_area2(holed[0])) - abs(signed_area2(holed[1])))


def test_shapely_polygon():
    shapely = pytest.importorskip("shapely")
    poly = shapely.Polygon(SQUARE, [[(1, 1), (2, 1), (2, 2)]])
    result = triangulate(poly)
    v = result.vertices
    total = sum(abs((v[b][0] - v[a][0]) * (v[c][1] - v[a][1]) - (v[b][1] - v[a][1]) * (v[c][0] - v[a][0]))
                for a, b, c in result.triangles) / 2
    assert total == poly.area  # small integers: float areas are exact here


@pytest.mark.parametrize("bad, message", [
    ([[(0, 0), (float("nan"), 0), (1, 1)]], "not finite"),
    ([[(0, 0), (math.inf, 0), (1, 1)]], "not finite"),
    ([[(0, 0), ("a", 0), (1, 1)]], "not a real number"),
    ([[(0, 0), (True, 0), (1, 1)]], "not a real number"),
    ([[(0, 0), (1,), (1, 1)]], "2 coordinates"),
    ([[(0, 0, 0), (1, 0, 0), (1, 1, 0)]], "2 coordinates"),
    ([np.zeros((3, 3))], "shape"),
    ([np.array([[0, 0], [1, 0], [np.nan, 1]])], "not finite"),
    ([[0, 1, 2]], "pair"),
    (42, "list of rings"),
    ("rings", "list of rings"),
    ({"type": "Point", "coordinates": [0, 0]}, "Point"),
    (np.zeros((4, 2)), "wrap it in a list"),
])
def test_bad_input_raises_input_error(bad, message):
    with pytest.raises(InputError, match=message):
        triangulate(bad)


def test_unknown_options_raise():
    with pytest.raises(InputError):
        triangulate([SQUARE], fill_rule="winding")
    with pytest.raises(InputError):
        triangulate([SQUARE], refine="yes")
    with pytest.raises(InputError, match="unknown option 'tolerance'"):  # as the README promises
        triangulate([SQUARE], tolerance=1e-9)


def test_exact_number_types():
    from fractions import Fraction
    third = Fraction(1, 3)
    result = check([[(0, 0), (1, 0), (third, third), (0, 1)], ])
    assert len(result.triangles) == 2
    big = 10 ** 30
    check([[(0, 0), (big, 0), (big, big), (0, big)], [(1, 1), (2, 1), (2, 2)]])
    check([[(np.float32(0), np.int64(0)), (np.float64(2), 0), (1, np.int16(2))]])


def test_three_edges_crossing_at_one_point_keep_w_in_0_1():
    # Found by review: the three edges through (1, 1) alternate in and out, so w stays in {0, 1};
    # the region needs (1, 1) as a corner, which becomes a new vertex.
    rings = [[(0, 0), (2, 2), (1, 2), (1, 0), (2, 1), (0, 1)]]
    result = triangulate(rings)
    assert result.exact_vertices[result.n_input:] == [(1, 1)]
    report = validate(rings, result.triangles, result.exact_vertices)
    assert report.valid and report.conforming
    assert triangles_area2(result.points, result.triangles.tolist()) == region_area2(rings)


def test_figure_eight_of_zero_area_is_taken_as_given():
    # A hole whose two lobes have equal area: no orientation; taken as given, one lobe doubles w.
    with pytest.raises(InvalidPolygonError) as caught:
        triangulate([[(0, 0), (10, 0), (10, 10), (0, 10)], [(5, 5), (4, 4), (4, 6), (5, 5), (6, 4), (6, 6)]])
    assert caught.value.winding == 2
    assert winding_number(caught.value.witness,
                          [[(0, 0), (10, 0), (10, 10), (0, 10)], [(5, 5), (4, 4), (4, 6), (5, 5), (6, 4), (6, 6)]]) == 2


def test_huge_and_thin_inputs_raise_typed_errors():
    thin = [(0, 0), (1e10, 0), (1e10, 1e-300), (0, 1e-300)]
    with pytest.raises(InvalidPolygonError):
        triangulate({"type": "MultiPolygon", "coordinates": [[thin], [thin]]})
    with pytest.raises(InputError, match="beyond the float64 range"):   # the one number domain
        triangulate([[(0, 0), (10 ** 400, 0), (0, 1)]])
    big = 2 ** 1000  # exact integers beyond 2**53, still within the float64 range
    with pytest.raises(InvalidPolygonError) as caught:
        triangulate([[(0, 0), (4 * big, 4 * big), (4 * big, 0), (0, 4 * big)]])
    assert "inf" in str(caught.value) or "e+" in str(caught.value)
    result = triangulate({"type": "MultiPolygon", "coordinates": [
        [[(0, 0), (4, 0), (4, 4), (0, 4)]], [[(big, big), (2 * big, big), (2 * big, 2 * big)]]]})
    assert len(result.triangles) == 3
    assert triangles_area2(result.points, result.triangles.tolist()) == 2 * 16 + big * big  # exact areas


def test_pinwheel_crossing_with_an_ill_formed_crossing_elsewhere_is_rejected():
    rings = [[(0, 0), (2, 2), (1, 2), (1, 0), (2, 1), (0, 1)], [(10, 10), (12, 12), (12, 10), (10, 12)]]
    with pytest.raises(InvalidPolygonError) as caught:
        triangulate(rings)
    assert caught.value.winding not in (0, 1)
    assert winding_number(caught.value.witness, rings) == caught.value.winding
