"""The compiled core (bridging and ear clipping) through its binding and its Python glue.

Expected answers come from the validator (an independent implementation sharing only the
predicates) and from exact area sums; the loops come from the boundary pre-pass, as in the
pipeline, or are written by hand.
"""
import math
import threading
from fractions import Fraction

import numpy as np
import pytest

from earclip_exact import validate
from earclip_exact.triangulator.boundary import build_boundary
from earclip_exact.errors import InternalError
from earclip_exact.triangulator.inputs import read_polygon
from earclip_exact.triangulator import _core
from earclip_exact.triangulator.core import triangulate_loops
from fuzz.shapes import spiral_cells, trace_cells
from oracle import region_area2, triangles_area2

SQUARE = [(0, 0), (10, 0), (10, 10), (0, 10)]


def core_triangles(rings):
    """The core's triangles for rings, as input vertex indices, after the boundary pre-pass."""
    boundary = build_boundary(read_polygon(rings))
    tris = triangulate_loops(boundary.points, boundary.loops)
    assert tris.dtype == np.int64 and tris.shape[1:] == (3,)
    rep = boundary.representative
    return [(rep[a], rep[b], rep[c]) for a, b, c in tris.tolist()]


def check(rings):
    """Valid, conforming, no new vertices, and the exact area of the region."""
    triangles = core_triangles(rings)
    report = validate(rings, triangles)
    assert report.valid, report.defects[:3]
    assert report.conforming
    assert not report.steiner_points
    points = [p for ring in rings for p in ring]
    assert triangles_area2(points, triangles) == region_area2(rings)
    return triangles


def square(x, y, s, clockwise=False):
    ring = [(x, y), (x + s, y), (x + s, y + s), (x, y + s)]
    return ring[::-1] if clockwise else ring


def test_square_and_triangle_counts():
    assert len(check([SQUARE])) == 2
    # n = 8 points, h = 1 hole: n - 2 + 2h triangles
    assert len(check([SQUARE, square(3, 3, 3, clockwise=True)])) == 8


def test_hole_touching_outer_at_a_vertex():
    check([SQUARE, [(0, 5), (4, 7), (4, 3)]])


def test_two_holes_touching_each_other():
    check([SQUARE, [(2, 2), (2, 5), (5, 5)], [(5, 5), (8, 5), (8, 2)]])


def test_holes_sharing_their_smallest_point():
    check([SQUARE, [(3, 5), (6, 8), (6, 6)], [(3, 5), (6, 4), (6, 2)]])


def test_hole_pinched_to_itself():
    # a hole made of two triangles touching at (5, 5), traced as one loop
    check([SQUARE, [(5, 5), (2, 3), (2, 7), (5, 5), (8, 7), (8, 3)]])


def test_outer_ring_pinched():
    # a bow tie of two triangles meeting at (5, 5)
    check([[(0, 0), (5, 5), (10, 0), (10, 10), (5, 5), (0, 10)]])


def test_collinear_runs():
    ring = [(x, 0) for x in range(10)] + [(10, y) for y in range(10)]
    ring += [(x, 10) for x in range(10, 0, -1)] + [(0, y) for y in range(10, 0, -1)]
    hole = [(3, 3), (3, 4), (3, 5), (3, 6), (4, 6), (5, 6), (6, 6), (6, 5), (6, 4), (6, 3), (5, 3), (4, 3)]
    check([ring, hole])


def test_ray_through_hole_vertices_and_along_edges():
    # holes on one row: each hole's ray runs along the others' horizontal edges
    holes = [[(x, 4), (x, 6), (x + 1, 6), (x + 1, 4)] for x in range(1, 9, 2)]
    check([SQUARE] + holes)
    diamonds = [[(x, 5), (x + 0.5, 4), (x + 1, 5), (x + 0.5, 6)][::-1] for x in range(1, 9, 2)]
    check([SQUARE] + diamonds)


def comb(teeth):
    ring = [(0, 0), (2 * teeth, 0)]
    for k in range(teeth - 1, -1, -1):
        ring += [(2 * k + 2, 10), (2 * k + 1, 10), (2 * k + 1, 1), (2 * k, 1)]
    ring[-1] = (0, 10)
    return ring


def test_comb():
    check([comb(200)])


def test_square_spiral():
    check([trace_cells(spiral_cells(30))])


def round_spiral(m):
    t = np.linspace(0.0, 6 * math.pi, m)
    outer = [(float((1 + u) * math.cos(u)), float((1 + u) * math.sin(u))) for u in t]
    inner = [(float((0.5 + u) * math.cos(u)), float((0.5 + u) * math.sin(u))) for u in t]
    return outer + inner[::-1]


@pytest.mark.parametrize("m", [400, 1000])  # 2000 vertices crowd the reflex grid: the tree serves
def test_round_spiral_of_floats(m):
    check([round_spiral(m)])


def test_round_spiral_on_the_exact_path():
    check([[(Fraction(x), Fraction(y)) for x, y in round_spiral(1000)]])


def test_many_holes():
    rings = [square(0, 0, 60)]
    rings += [square(i + 0.25, j + 0.25, 0.5, clockwise=True) for i in range(60) for j in range(60)
              if (i * 7 + j * 3) % 5]
    triangles = check(rings)
    assert len(triangles) == 4 + 4 * (len(rings) - 1) - 2 + 2 * (len(rings) - 1)


def test_long_thin_triangles():
    # a long sliver with a row of reflex teeth along its diagonal
    ring = [(0, 0), (10**6, 1)] + [(10**6 - 2 * k, 2) for k in range(0, 10**6, 50_000)][1:]
    ring += [(0, 2)]
    check([ring])


def test_exact_path_fractions():
    third = Fraction(1, 3)
    rings = [[(0, 0), (1, 0), (1, 1), (0, 1)],
             [(third, third), (third, 2 * third), (2 * third, 2 * third), (2 * third, third)]]
    check(rings)


def test_exact_path_huge_integers():
    big = 2**80
    rings = [[(0, 0), (big, 0), (big, big), (0, big)],
             [(big // 3, big // 3), (big // 3, big // 2), (big // 2 + 1, big // 2), (big // 2, big // 3)]]
    check(rings)


def test_exact_path_tiny_floats():
    s = 2.0 ** -1000  # outside the float core's safe domain
    check([[(0.0, 0.0), (3 * s, 0.0), (3 * s, 3 * s), (0.0, 3 * s)],
           [(s, s), (s, 2 * s), (2 * s, 2 * s), (2 * s, s)]])


def test_float_and_exact_paths_agree():
    rings = [SQUARE, [(0, 5), (4, 7), (4, 3)], [(6, 2), (6, 8), (8, 5)]]
    boundary = build_boundary(read_polygon(rings))
    floats = triangulate_loops(boundary.points, boundary.loops)
    exact = triangulate_loops([(Fraction(x), Fraction(y)) for x, y in boundary.points], boundary.loops)
    assert floats.tolist() == exact.tolist()


def test_same_result_in_threads():
    rings = [square(0, 0, 30)] + [square(i + 0.3, j + 0.3, 0.4, clockwise=True)
                                  for i in range(30) for j in range(30)]
    boundary = build_boundary(read_polygon(rings))
    expected = triangulate_loops(boundary.points, boundary.loops).tolist()
    results = []
    threads = [threading.Thread(target=lambda: results.append(
        triangulate_loops(boundary.points, boundary.loops).tolist())) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [expected] * 4


def test_a_loop_of_two_points_is_an_internal_error():
    with pytest.raises(InternalError) as info:
        triangulate_loops([(0.0, 0.0), (1.0, 0.0)], [[0, 1]])
    assert info.value.loops == [[0, 1]]


def test_crossing_loop_is_an_internal_error_not_a_crash():
    # a figure eight breaks the core's precondition: it must fail cleanly
    with pytest.raises(InternalError):
        triangulate_loops([(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)], [[0, 1, 2, 3]])


def test_binding_checks_ids_and_offsets():
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    with pytest.raises(IndexError):
        _core.triangulate_loops_f64(xy, np.array([0, 1, 3], dtype=np.int64), np.array([0, 3], dtype=np.int64))
    with pytest.raises(ValueError):
        _core.triangulate_loops_f64(xy, np.array([0, 1, 2], dtype=np.int64), np.array([0, 2], dtype=np.int64))
    out = _core.triangulate_loops_f64(xy, np.array([0, 1, 2], dtype=np.int64), np.array([0, 3], dtype=np.int64))
    assert np.frombuffer(out, dtype=np.int64).tolist() == [2, 0, 1]


def test_callback_exception_propagates():
    def orient(a, b, c):
        raise ZeroDivisionError("from the callback")
    approx = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    ranks = np.array([[0, 0], [1, 0], [0, 1]], dtype=np.int64)
    with pytest.raises(ZeroDivisionError):
        _core.triangulate_loops_exact(approx, ranks, np.array([0, 1, 2], dtype=np.int64),
                                      np.array([0, 3], dtype=np.int64), orient, orient)
