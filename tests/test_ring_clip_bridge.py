"""Unit tests of the ring topology, the ear clipper and hole bridging, each on its own.

Expected answers come from Fractions (shoelace areas, orientation signs) and from the ring
order written out by hand.
"""
from fractions import Fraction

import pytest

from earclip_exact.triangulator.bridge import bridge_holes
from earclip_exact.triangulator.clip import clip_ring
from earclip_exact.triangulator.planar import Boundary
from earclip_exact.triangulator.ring import LinkedRings
from oracle import signed_area2


def orientation2(a, b, c):
    a, b, c = [tuple(map(Fraction, p)) for p in (a, b, c)]
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def test_split_in_joins_two_rings_by_a_two_way_bridge():
    rings = LinkedRings()
    r = rings.add_loop([10, 11, 12])  # nodes 0, 1, 2
    m = rings.add_loop([20, 21, 22])  # nodes 3, 4, 5
    m2, r2 = rings.split_in(r, m)  # r -> m -> (m's ring) -> m' -> r' -> r's old next
    assert [rings.point[n] for n in rings.nodes_of(r)] == [10, 20, 21, 22, 20, 10, 11, 12]
    assert (rings.point[m2], rings.point[r2]) == (20, 10)
    back = [r]
    while rings.prev[back[-1]] != r:
        back.append(rings.prev[back[-1]])
    assert back == [r] + rings.nodes_of(r)[:0:-1]  # prev is the reverse of next


def test_remove_unlinks_a_node_and_marks_it_dead():
    rings = LinkedRings()
    start = rings.add_loop([0, 1, 2, 3])
    rings.remove(start + 1)
    assert [rings.point[n] for n in rings.nodes_of(start)] == [0, 2, 3]
    assert rings.alive == [True, False, True, True]


@pytest.mark.parametrize("name, ring", [
    ("convex_pentagon", [(0, 0), (4, 0), (5, 3), (2, 5), (-1, 3)]),
    ("comb_of_three_teeth", [(0, 0), (7, 0), (7, 3), (6, 3), (6, 1), (5, 1), (5, 3), (4, 3), (4, 1),
                             (3, 1), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]),
    ("collinear_run_on_the_base", [(0, 0), (1, 0), (2, 0), (3, 0), (3, 1), (0, 1)]),
])
def test_clip_ring_tiles_a_simple_ring_with_ccw_triangles(name, ring):
    rings = LinkedRings()
    start = rings.add_loop(list(range(len(ring))))
    triangles = clip_ring(rings, start, ring)
    assert len(triangles) == len(ring) - 2  # no new vertices: n - 2 triangles
    assert all(orientation2(*(ring[i] for i in t)) > 0 for t in triangles)
    assert sum(orientation2(*(ring[i] for i in t)) for t in triangles) == signed_area2(ring)


def test_bridge_holes_joins_a_hole_into_its_face_and_the_clipper_tiles_it():
    points = [(0, 0), (6, 0), (6, 6), (0, 6), (2, 2), (2, 4), (4, 4), (4, 2)]
    outer, hole = [0, 1, 2, 3], [4, 5, 6, 7]  # counter-clockwise outer, clockwise hole
    rings, starts = bridge_holes(Boundary(points, list(range(8)), [outer, hole]))
    assert len(starts) == 1  # one face, one ring
    visited = [rings.point[n] for n in rings.nodes_of(starts[0])]
    assert sorted(set(visited)) == list(range(8)) and len(visited) == 8 + 2  # two bridge ends doubled
    assert signed_area2([points[p] for p in visited]) == signed_area2([points[p] for p in outer]) + \
        signed_area2([points[p] for p in hole])
    triangles = clip_ring(rings, starts[0], points)
    assert len(triangles) == 8  # n + 2h - 2 with n = 8, h = 1
    assert sum(orientation2(*(points[i] for i in t)) for t in triangles) == 2 * (36 - 4)
