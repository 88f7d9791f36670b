"""refine through the compiled core: the float64 and exact paths, ties, bad input, threads.

Oracles: the validator, the Fraction incircle and orientation of test_refine (written there, not
in the code under test), and exact metamorphic relations: scaling every coordinate by a positive
constant (an integer, a Fraction, a power of two) changes no predicate sign and no coordinate
order, so both paths of the core must return the same triangles.
"""
import json
import threading
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from earclip_exact.api import triangulate
from earclip_exact.errors import InputError
from earclip_exact.mesh.refinement import refine
from earclip_exact.result import Triangulation
from earclip_exact import validate
from earclip_exact.triangulator.core import _float_array as float_coordinates
from earclip_exact.triangulator.core import exact_arguments, refine_triangles
from test_refine import (COCIRCULAR, circle_lattice_ring, count_ties, incircle_exact, interior_quads,
                         orient_exact)

DATA = Path(__file__).parent / "data" / "earcut"
SCALES = {
    "huge_int": 10 ** 30,             # integers beyond 2^53
    "fraction": Fraction(1, 3),       # rationals
    "tiny_float": 2.0 ** -300,        # doubles below the safe domain
    "large_float": 2.0 ** 300,        # doubles above it
}


def scaled(points, s):
    """Every coordinate times s, exactly: in integers, Fractions, or doubles times a power of two."""
    if isinstance(s, int):
        assert all(float(c).is_integer() for p in points for c in p)
        return [(int(x) * s, int(y) * s) for x, y in points]
    if isinstance(s, Fraction):
        return [(Fraction(x) * s, Fraction(y) * s) for x, y in points]
    return [(x * s, y * s) for x, y in points]


def assert_locally_delaunay_and_positive(t):
    assert all(orient_exact(*(t.points[i] for i in row)) > 0 for row in t.triangles.tolist())
    assert all(incircle_exact(*quad) <= 0 for quad in interior_quads(t))


@pytest.mark.parametrize("name", sorted(COCIRCULAR))
@pytest.mark.parametrize("scale", sorted(SCALES))
def test_exact_path_matches_float_path_on_cocircular_input(name, scale):
    rings = COCIRCULAR[name]
    base = triangulate(rings)
    points = [(float(x), float(y)) for x, y in base.points]
    assert float_coordinates(points) is not None
    moved = scaled(points, SCALES[scale])
    assert float_coordinates(moved) is None  # this one takes the exact path
    ours = refine_triangles(points, base.triangles)
    theirs = refine_triangles(moved, base.triangles)
    assert np.array_equal(ours, theirs)
    after = Triangulation(base.vertices, theirs, moved, base.n_input)
    assert count_ties(after) > 0
    assert_locally_delaunay_and_positive(after)
    assert validate(rings, ours).valid


@pytest.mark.parametrize("name", ["dude", "water3b", "eberly-3", "issue45", "building"])
def test_fraction_points_give_the_float_result_on_fixtures(name):
    rings = json.loads((DATA / f"{name}.json").read_text())
    base = triangulate(rings)
    fractions = [(Fraction(x), Fraction(y)) for x, y in base.points]
    ours = refine(base)
    theirs = refine_triangles(fractions, base.triangles)
    assert np.array_equal(ours.triangles, theirs)
    assert validate(rings, theirs).valid
    assert_locally_delaunay_and_positive(Triangulation(base.vertices, theirs, fractions, base.n_input))


def test_huge_integer_circle_is_delaunay_with_ties():
    # points on a circle of radius 65 * 10^20 (coordinates beyond 2^53), plus one Fraction vertex
    ring = [(x * 10 ** 20, y * 10 ** 20) for x, y in circle_lattice_ring(65)]
    after = triangulate([ring], refine=True)
    assert float_coordinates(after.points) is None
    assert count_ties(after) > 0
    assert validate([ring], after.triangles).valid
    assert_locally_delaunay_and_positive(after)


def test_fan_of_a_convex_polygon_flips_to_delaunay():
    # a fan from one vertex of 400 points on a parabola: many flips, every one checked
    points = [(float(k), float(k * k)) for k in range(400)]
    fan = [[0, k, k + 1] for k in range(1, 399)]
    out = refine_triangles(points, fan)
    after = Triangulation(np.array(points), out, points, len(points))
    assert len(out) == len(fan)
    assert_locally_delaunay_and_positive(after)
    assert validate([points], out).valid


def test_exact_ranks_share_one_signed_scale():
    approx, ranks, _, _ = exact_arguments([(Fraction(-1, 3), 2), (0, Fraction(1, 3)), (2 ** 70, -2)])
    # magnitudes 1/3, 2, 2^70 -> 1, 2, 3; signs kept; 0 -> 0
    assert ranks.tolist() == [[-1, 2], [0, 1], [3, -2]]
    assert np.isfinite(approx).all()
    approx, _, _, _ = exact_arguments([(10 ** 400, -(10 ** 400))])
    assert np.isfinite(approx).all() and approx[0, 0] > 0 > approx[0, 1]


@pytest.mark.parametrize("triangles, where", [
    ([[0, 2, 1]], "triangle 0"),                       # clockwise
    ([[0, 1, 2], [0, 1, 3]], "triangle 1"),            # two triangles share the directed edge 0 -> 1
    ([[0, 1, 2], [0, 1, 2]], "triangle 1"),            # the same triangle twice
    ([[0, 1, 4]], "triangle 0"),                       # collinear corners: no area
    ([[0, 0, 1]], "triangle 0"),                       # a repeated corner
])
@pytest.mark.parametrize("kind", [float, Fraction])
def test_not_a_triangulation_raises_input_error(triangles, where, kind):
    points = [(kind(x), kind(y)) for x, y in [(0, 0), (2, 0), (2, 2), (0, 2), (4, 0)]]
    with pytest.raises(InputError, match=where):
        refine_triangles(points, triangles)


@pytest.mark.parametrize("triangles", [[[0, 1, 9]], [[-1, 1, 2]]])
def test_index_out_of_range_raises_input_error(triangles):
    with pytest.raises(InputError, match="triangles"):
        refine_triangles([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)], triangles)


def test_non_finite_point_raises_on_the_exact_path():
    from predicates import PredicateInputError
    with pytest.raises(PredicateInputError):
        refine_triangles([(0.0, 0.0), (1.0, 0.0), (float("nan"), 1.0)], [[0, 1, 2]])


def test_empty_input():
    assert refine_triangles([], np.empty((0, 3), np.int64)).shape == (0, 3)


def test_threads_get_identical_results():
    rings = json.loads((DATA / "water3b.json").read_text())
    base = triangulate(rings)
    expected = refine(base).triangles
    results = []

    def work():
        results.extend(refine(base).triangles for _ in range(5))
    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 20 and all(np.array_equal(r, expected) for r in results)
