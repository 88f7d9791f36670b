"""The fill-rule oracle (tests/oracle_fillrule.py) on cases computed by hand."""
from fractions import Fraction

from oracle_fillrule import area_by_winding, ring_edges, tiling_defect, winding


def test_oracle_areas_of_a_ring_winding_twice():
    # By hand: the 4x4 square has w = 1 except the inner square [1, 3]^2, which the ring goes
    # around twice (w = 2), and the notch [0, 1]^2.
    ring = [(0, 0), (4, 0), (4, 4), (0, 4), (0, 1), (3, 1), (3, 3), (1, 3), (1, 0)]
    areas = area_by_winding([ring])
    # The notch [0, 1]^2 has w = 0: its bottom runs both ways and no edge closes its left side.
    assert areas == {0: 1, 1: 11, 2: 4}


def test_oracle_rejects_a_missing_triangle_and_accepts_a_square():
    square = [[(0, 0), (2, 0), (2, 2), (0, 2)]]
    f = [tuple((Fraction(x), Fraction(y)) for x, y in t) for t in
         [((0, 0), (2, 0), (2, 2)), ((0, 0), (2, 2), (0, 2))]]
    assert tiling_defect(square, f, "nonzero") is None
    assert tiling_defect(square, f[:1], "nonzero") is not None
    assert tiling_defect(square, f + f[:1], "nonzero") is not None  # covered twice


def test_oracle_winding_of_pentagram_centre():
    star = [[(0, 10), (6, -8), (-10, 3), (10, 3), (-6, -8)]]
    assert abs(winding((Fraction(0), Fraction(0)), ring_edges(star))) == 2
    assert winding((Fraction(0), Fraction(10)), ring_edges(star)) is None
