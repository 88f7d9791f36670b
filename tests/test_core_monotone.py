"""The monotone sweep of the compiled core (csrc/monotone.hpp), through the binding.

Loops come from the compiled strict pre-pass (core.boundary_strict); the triangles are judged by
the independent validator: valid (the region tiled exactly, CCW non-degenerate triangles) and
conforming (no T-junctions, every boundary point a corner), no new vertices. Inputs the pre-pass
rejects are not the sweep's business (their rejection is tested with the pipeline) and are
skipped here.
"""
import json
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from earclip_exact import validate
from earclip_exact.triangulator import core
from predicates import ring_orientation
from earclip_exact.triangulator.inputs import read_polygon
from fuzz.strategies import cases
from oracle import TRANSFORMS, region_area2, transform_rings, triangles_area2

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).parent / "data" / "earcut"
FIXTURES = sorted(p.stem for p in DATA.glob("*.json") if p.stem != "expected")
LARGE = {"water-huge", "water-huge2", "water-huge3", "water", "water2", "rain", "touching-holes6"}
CORPUS = sorted(p for p in (ROOT / "fuzz" / "corpus").glob("*/*.json")
                if not p.name.endswith(".meta.json"))


def monotone(rings):
    """Triangles of the monotone sweep as lists of input vertex indices, or None when the
    pre-pass rejects the rings."""
    polygon = read_polygon(rings)
    loops = core.boundary_strict(polygon, ring_orientation)
    if isinstance(loops, tuple):
        return None
    points = list(zip(polygon.xs, polygon.ys))
    return core.triangulate_loops(points, loops, method="monotone").tolist()


def check(rings):
    """Assert the sweep's triangulation of `rings` is valid and conforming; False if rejected."""
    triangles = monotone(rings)
    if triangles is None:
        return False
    report = validate(rings, triangles)
    assert report.valid, [str(d) for d in report.defects[:3]]
    assert report.conforming, (report.t_junctions[:3], report.boundary_corners_missing[:3])
    assert not report.steiner_points
    return True


def check_area(rings):
    """check(), plus the triangles' exact area against the rings' (an oracle with Fractions)."""
    assert check(rings)
    vertices = [(Fraction(x), Fraction(y)) for ring in rings for x, y in ring]
    assert triangles_area2(vertices, monotone(rings)) == region_area2(rings)


def load(name):
    return json.loads((DATA / f"{name}.json").read_text())


@pytest.mark.parametrize("transform", sorted(TRANSFORMS))
@pytest.mark.parametrize("name", [n for n in FIXTURES if n not in LARGE])
def test_fixture_under_transform(name, transform):
    check(transform_rings(load(name), transform))


@pytest.mark.parametrize("transform", ["identity", "rot90", "mirror", "mirror_rot270"])
@pytest.mark.parametrize("name", sorted(LARGE))
def test_large_fixture_under_transform(name, transform):
    check(transform_rings(load(name), transform))


def test_fixtures_that_should_triangulate_do():
    rejected = {n for n in FIXTURES if monotone(load(n)) is None}
    assert rejected == {"bad-hole", "issue142", "simplified-us-border", "water", "water-huge",
                        "water-huge2", "issue107"}


@pytest.mark.parametrize("path", CORPUS, ids=[f"{p.parent.name}/{p.stem}" for p in CORPUS])
def test_fuzz_corpus_case(path):
    check(json.loads(path.read_text()))


@settings(max_examples=300, deadline=None, suppress_health_check=list(HealthCheck))
@given(cases())
def test_hypothesis_families(case):
    _, rings = case
    check(rings)


# Named shapes. Each is a literal that can be pasted.

SQUARE = [(0, 0), (8, 0), (8, 8), (0, 8)]

NAMED = {
    # a ring touching itself at a vertex: two squares meeting at (4, 4)
    "bowtie_pinch": [[(0, 0), (4, 0), (4, 4), (8, 4), (8, 8), (4, 8), (4, 4), (0, 4)]],
    # a ring touching itself three times at one point: a four-leaf clover of triangles
    "clover_pinch": [[(0, 0), (2, -1), (4, 0), (5, 2), (4, 4), (2, 5), (0, 4), (-2, 2)]],
    "hole_touching_outer_at_vertex": [[(0, 0), (4, 0), (8, 0), (8, 8), (0, 8)],
                                      [(4, 0), (3, 2), (4, 4), (5, 2)]],
    "hole_touching_outer_at_left_corner": [SQUARE, [(0, 0), (2, 4), (4, 2)]],
    "holes_touching_each_other": [SQUARE, [(1, 1), (1, 3), (3, 3), (3, 1)],
                                  [(3, 3), (3, 5), (5, 5), (5, 3)]],
    "holes_touching_at_a_vertical_line": [SQUARE, [(2, 1), (1, 3), (2, 4), (3, 3)],
                                          [(2, 4), (1, 6), (2, 7), (3, 6)]],
    "four_holes_around_one_point": [SQUARE, [(4, 4), (2, 3), (3, 2)], [(4, 4), (5, 2), (6, 3)],
                                    [(4, 4), (6, 5), (5, 6)], [(4, 4), (3, 6), (2, 5)]],
    "hole_with_self_touch": [SQUARE, [(2, 2), (2, 4), (4, 4), (4, 6), (6, 6), (6, 4), (4, 4),
                                      (4, 2)]],
    "collinear_run_along_x": [[(0, 0)] + [(k, 0) for k in range(1, 20)] + [(20, 0), (20, 3),
                                                                          (0, 3)]],
    "collinear_run_along_y": [[(0, 0), (3, 0)] + [(3, k) for k in range(1, 20)] + [(3, 20),
                                                                                  (0, 20)]],
    "collinear_runs_on_all_sides": [[(k, 0) for k in range(10)] + [(10, k) for k in range(10)]
                                    + [(10 - k, 10) for k in range(10)]
                                    + [(0, 10 - k) for k in range(10)]],
    "collinear_hole_sides": [[(0, 0), (10, 0), (10, 10), (0, 10)],
                             [(2, 2)] + [(2, k) for k in range(3, 8)] + [(2, 8), (5, 8), (8, 8)]
                             + [(8, k) for k in range(7, 2, -1)] + [(8, 2), (5, 2)]],
    "diagonal_collinear_run": [[(0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (0, 4)]],
    "flat_merge_and_split_points": [[(0, 0), (4, 0), (6, 2), (8, 0), (12, 0), (12, 4), (8, 4),
                                     (6, 2), (4, 4), (0, 4)]],
    "vertical_split_and_merge": [[(0, 0), (4, 0), (4, 2), (2, 2), (2, 3), (4, 3), (4, 5), (0, 5)]],
    "comb_of_vertical_teeth": [[(0, 0), (20, 0)] + [p for k in range(9, -1, -1)
                                                    for p in ((2 * k + 2, 10), (2 * k + 1, 10),
                                                              (2 * k + 1, 1), (2 * k, 1))][:-1]
                               + [(0, 10)]],
    "comb_of_horizontal_teeth": [[(0, 0), (10, 0)] + [p for k in range(10)
                                                      for p in ((10, 2 * k + 1), (1, 2 * k + 1),
                                                                (1, 2 * k + 2), (10, 2 * k + 2))]
                                 [:-1] + [(0, 20)]],
    "square_spiral": [[(0, 0), (9, 0), (9, 9), (1, 9), (1, 2), (7, 2), (7, 7), (3, 7), (3, 4),
                       (5, 4), (5, 5), (4, 5), (4, 6), (6, 6), (6, 3), (2, 3), (2, 8), (8, 8),
                       (8, 1), (0, 1)]],
    "grid_of_holes": [[(0, 0), (30, 0), (30, 30), (0, 30)]]
    + [[(3 * i + 1, 3 * j + 1), (3 * i + 1, 3 * j + 2), (3 * i + 2, 3 * j + 2),
        (3 * i + 2, 3 * j + 1)] for i in range(10) for j in range(10)],
    "grid_of_touching_diamonds": [[(0, 0), (12, 0), (12, 12), (0, 12)]]
    + [[(2 * i + 2, 2 * j + 1), (2 * i + 1, 2 * j + 2), (2 * i + 2, 2 * j + 3),
        (2 * i + 3, 2 * j + 2)] for i in range(5) for j in range(5)],
    "star_with_spikes_inward": [[(0, 0), (10, 0), (10, 10), (6, 10), (5, 2), (4, 10), (0, 10)]],
    # a hole touching the outer ring at its bottom and top: the region falls in two parts
    "hole_cutting_the_region_in_two": [[(0, 0), (4, 0), (8, 0), (8, 8), (4, 8), (0, 8)],
                                       [(4, 0), (2, 4), (4, 8), (6, 4)]],
}


@pytest.mark.parametrize("transform", sorted(TRANSFORMS))
@pytest.mark.parametrize("name", sorted(NAMED))
def test_named_shape(name, transform):
    rings = [[(float(x), float(y)) for x, y in ring] for ring in NAMED[name]]
    check_area(transform_rings(rings, transform))


@pytest.mark.parametrize("name", sorted(NAMED))
def test_named_shape_on_the_exact_path(name):
    # Fractions and huge integers take the exact point set (ranks and callbacks)
    rings = [[(Fraction(x, 3) + 2 ** 60, Fraction(y, 7)) for x, y in ring] for ring in NAMED[name]]
    check_area(rings)


def test_empty_loops_give_no_triangles():
    xy = np.zeros((0, 2))
    result = core._core.triangulate_loops_monotone_f64(xy, np.zeros(0, np.int64),
                                                       np.zeros(1, np.int64))
    assert core.triangles_of(result).shape == (0, 3)


@pytest.mark.parametrize("ids, offsets, why", [
    ([0, 1], [0, 2], "fewer than three"),
    ([0, 1, 1, 2], [0, 4], "zero length"),
    ([0, 2, 1, 3], [0, 4], ""),           # crossing edges: some invariant fails
    ([0, 3, 2, 1], [0, 4], ""),           # a clockwise loop alone: nothing outside it is inside
    ([0, 1, 2, 3, 0, 1, 2, 3], [0, 4, 8], ""),  # the same loop twice
])
def test_broken_loops_are_internal_failures_not_crashes(ids, offsets, why):
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    result = core._core.triangulate_loops_monotone_f64(xy, np.array(ids, np.int64),
                                                       np.array(offsets, np.int64))
    assert core.is_failure(result), core.triangles_of(result)
    status, _, message = result
    assert status == core.INTERNAL and why in message


def test_ids_out_of_range_are_refused_by_the_binding():
    xy = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    with pytest.raises(IndexError):
        core._core.triangulate_loops_monotone_f64(xy, np.array([0, 1, 5], np.int64),
                                                  np.array([0, 3], np.int64))
