"""Hypothesis: random crossing rings from small integers, checked by the exact slab oracle."""
import random
from fractions import Fraction

from hypothesis import example, given, settings
from hypothesis import strategies as st

from earclip_exact.api import triangulate
from earclip_exact import validate

from oracle_fillrule import RULES, cross, exact_coords, ring_edges, rule_holds, tiling_defect, winding

coordinate = st.integers(0, 6)
ring = st.lists(st.tuples(coordinate, coordinate), min_size=3, max_size=7)
rings = st.lists(ring, min_size=1, max_size=3)
scale = st.sampled_from([1, 2, Fraction(1, 4), 0.5])  # exact: powers of two


def scaled(rings, s):
    return [[(x * s, y * s) for x, y in r] for r in rings]


def check(rs, rule):
    t = triangulate(rs, fill_rule=rule)
    coords = exact_coords(t)
    assert tiling_defect(rs, coords, rule) is None
    assert validate(rs, t.triangles, vertices=t.exact_vertices, fill_rule=rule).valid
    edges = ring_edges(rs)
    rng = random.Random(repr(rs))
    for _ in range(8):  # the winding number at sample points, against coverage
        p = (Fraction(rng.randrange(-7, 57), 8), Fraction(rng.randrange(-7, 57), 8))
        w = winding(p, edges)
        sides = [[cross(a, b, p), cross(b, c, p), cross(c, a, p)] for a, b, c in coords]
        if w is None or any(min(d) == 0 for d in sides):
            continue  # on an edge
        assert sum(all(x > 0 for x in d) for d in sides) == (1 if rule_holds(w, rule) else 0)


@settings(max_examples=120, deadline=None)
@given(rings, st.sampled_from(RULES), scale)
@example([[(0, 0), (4, 4), (4, 0), (0, 4)], [(2, 0), (2, 4), (3, 2)]], "nonzero", 1)
@example([[(0, 0), (6, 0), (0, 6), (6, 6), (0, 0), (3, 3), (6, 0)]], "evenodd", 1)
@example([[(1, 1), (5, 1), (5, 5), (1, 5)], [(1, 1), (5, 1), (5, 5), (1, 5)]], "abs_geq_two", 1)
def test_random_crossing_rings_tile_their_region(rs, rule, s):
    check(scaled(rs, s), rule)
