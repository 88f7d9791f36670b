"""earcut(dim=3): one orientation rule with dim=2, and non-planar input refused."""
from fractions import Fraction

import pytest

from earclip_exact import InputError, earcut, validate

SQUARE_CCW = [(0, 0), (1, 0), (1, 1), (0, 1)]
SQUARE_CW = SQUARE_CCW[::-1]


def cross(a, b, c):
    """Twice the signed area of a, b, c with Fractions (positive: counter-clockwise)."""
    (ax, ay), (bx, by), (cx, cy) = [(Fraction(x), Fraction(y)) for x, y in (a, b, c)]
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def flat(points):
    return [v for p in points for v in p]


@pytest.mark.parametrize("ring", [SQUARE_CCW, SQUARE_CW], ids=["ccw", "cw"])
def test_dim_3_in_the_plane_z_0_is_exactly_dim_2(ring):
    two = earcut(flat(ring))
    three = earcut(flat((x, y, 0) for x, y in ring), dim=3)
    four = earcut(flat((x, y, 0, 99) for x, y in ring), dim=4)   # the fourth coordinate is ignored
    assert two == three == four
    for k in range(0, len(three), 3):
        a, b, c = (ring[i] for i in three[k:k + 3])
        assert cross(a, b, c) > 0    # counter-clockwise seen from +z, whatever the ring's turn


@pytest.mark.parametrize("ring", [SQUARE_CCW, SQUARE_CW], ids=["ccw", "cw"])
def test_a_vertical_polygon_is_counter_clockwise_seen_from_the_dropped_axis(ring):
    # the plane x = 5: the dropped axis is x, the kept pair (y, z), seen from +x
    points = [(5, u, v) for u, v in ring]
    indices = earcut(flat(points), dim=3)
    assert len(indices) == 6
    for k in range(0, 6, 3):
        a, b, c = ((points[i][1], points[i][2]) for i in indices[k:k + 3])
        assert cross(a, b, c) > 0


def test_a_tilted_planar_polygon_with_a_hole():
    # the plane z = 2x + y (exact integers): normal (-2, -1, 1), so x is dropped, (y, z) kept
    outer = [(0, 0), (4, 0), (4, 4), (0, 4)]
    hole = [(1, 1), (1, 2), (2, 2)]
    lift = [(x, y, 2 * x + y) for x, y in outer + hole]
    indices = earcut(flat(lift), holes=[4], dim=3)
    projected = [(y, z) for _, y, z in lift]
    triangles = [indices[k:k + 3] for k in range(0, len(indices), 3)]
    report = validate([projected[:4], projected[4:]], triangles)
    assert report.valid and report.conforming
    assert all(cross(*(projected[i] for i in t)) > 0 for t in triangles)


@pytest.mark.parametrize("points, holes, vertex", [
    ([(0, 0, 0), (1, 0, 0), (1, 1, 1), (0, 1, 0)], None, 3),           # a bent outer ring
    ([(0, 0, 0), (4, 0, 0), (4, 4, 0), (0, 4, 0), (1, 1, 0), (2, 1, 0), (2, 2, 1)], [4], 6),  # a hole off the plane
    ([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 2 ** -60)], None, 3),    # one ulp-sized step
])
def test_non_planar_input_is_refused_naming_a_vertex_off_the_plane(points, holes, vertex):
    with pytest.raises(InputError, match=f"^vertex {vertex}: .*not in the plane of the outer ring"):
        earcut(flat(points), holes=holes, dim=3)
