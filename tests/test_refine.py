"""refine: valid, conforming, locally Delaunay (Fraction oracle), Triangle's CDT, canonical.

Every expected answer comes from an oracle that shares no code with ``earclip_exact.refine``:
exact Fraction determinants written here, ``tests/oracle.py``, the validator, and Shewchuk's
Triangle.
"""
import itertools
import json
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from earclip_exact.api import triangulate
from earclip_exact.errors import InvalidPolygonError
from earclip_exact.mesh.refinement import refine
from earclip_exact import validate
from oracle import TRANSFORMS, region_area2, transform_rings
from oracle_refine import (INVERSE, boundary_edges, circle_lattice_ring, count_ties, exact, grid_boundary_ring,
                          incircle_exact, interior_quads, is_symmetric, orient_exact, symmetries, triangle_cdt,
                          triangle_set)

DATA = Path(__file__).parent / "data" / "earcut"
NAMES = sorted(p.stem for p in DATA.glob("*.json") if p.stem != "expected")
# fixtures with cocircular ties (found by the oracle below) and a few without, small enough to
# triangulate 8 + 3 times each
CANONICAL_NAMES = ["boxy", "building", "issue45", "issue149", "self-tangent-3", "touching-holes5",
                   "eberly-3", "filtered-bridge-jhl", "dude", "hole-touching-outer", "water3b"]
TRIANGLE_MAX = 1500  # Triangle comparison on fixtures up to this many triangles


@pytest.fixture(scope="module")
def refined():
    """name -> (rings, unrefined, refined), computed once per module."""
    cache = {}

    def get(name):
        if name not in cache:
            rings = json.loads((DATA / f"{name}.json").read_text())
            try:
                before = triangulate(rings)
            except InvalidPolygonError:
                pytest.skip(f"{name} is rejected by triangulate")
            cache[name] = (rings, before, refine(before))
        return cache[name]
    return get


# ---- every fixture: valid, conforming, locally Delaunay ---------------------------------------

@pytest.mark.parametrize("name", NAMES)
def test_refined_fixture_is_valid_conforming_and_locally_delaunay(refined, name):
    rings, before, after = refined(name)
    assert after is not before
    assert len(after.triangles) == len(before.triangles)
    assert np.array_equal(after.vertices, before.vertices)
    assert all(orient_exact(*(after.points[i] for i in row)) > 0 for row in after.triangles.tolist())
    assert validate(rings, after.triangles).valid
    assert boundary_edges(after) == boundary_edges(before)
    assert all(incircle_exact(*quad) <= 0 for quad in interior_quads(after))


def test_refine_leaves_its_input_alone():
    rings = [[(0, 0), (4, 0), (3, 1), (0, 1)]]
    before = triangulate(rings)
    triangles = before.triangles.copy()
    refine(before)
    assert np.array_equal(before.triangles, triangles)


def test_refine_on_fraction_coordinates():
    third = Fraction(1, 3)
    rings = [[(0, 0), (4, 0), (4 - third, 1), (third, 1)]]
    after = refine(triangulate(rings))
    assert all(incircle_exact(*quad) <= 0 for quad in interior_quads(after))
    assert sum(orient_exact(*(after.points[i] for i in row)) for row in after.triangles.tolist()) \
        == region_area2(rings)


def test_refine_on_fill_rule_output_with_rational_crossing_points():
    from earclip_exact.api import triangulate_rings
    pentagram = [[(0, 10), (6, -8), (-9, 3), (9, 3), (-6, -8)]]
    before = triangulate_rings(pentagram, "nonzero")
    after = triangulate_rings(pentagram, "nonzero", refine=True)
    assert len(after.points) > len(pentagram[0]) and any(isinstance(p[0], Fraction) for p in after.points)
    assert len(after.triangles) == len(before.triangles)
    areas = [orient_exact(*(after.points[i] for i in row)) for row in after.triangles.tolist()]
    assert min(areas) > 0
    assert sum(areas) == sum(orient_exact(*(before.points[i] for i in row)) for row in before.triangles.tolist())
    assert boundary_edges(after) == boundary_edges(before)
    assert all(incircle_exact(*quad) <= 0 for quad in interior_quads(after))


# ---- the same triangles as Shewchuk's Triangle where there are no ties ------------------------

@pytest.mark.parametrize("name", NAMES)
def test_refined_fixture_matches_triangle_without_ties(refined, name):
    rings, _, after = refined(name)
    if not 0 < len(after.triangles) <= TRIANGLE_MAX:
        pytest.skip("empty or large")
    if count_ties(after):
        pytest.skip("cocircular ties: the CDT is not unique")
    n_points, out = triangle_cdt(rings)
    if len(out["vertices"]) != n_points:
        pytest.skip("Triangle added vertices")
    theirs = {frozenset(exact(out["vertices"][i]) for i in row) for row in out["triangles"].tolist()}
    ours = triangle_set(after)
    # Triangle's triangles tile the convex hull without overlap; ours are among them and have the
    # region's exact area, so they are exactly Triangle's triangles inside the region.
    assert ours <= theirs
    area2 = sum(orient_exact(*(after.points[i] for i in row)) for row in after.triangles.tolist())
    assert area2 == region_area2(rings)


# ---- canonical output ---------------------------------------------------------------------------

def ring_variants(rings):
    """The rings with other start vertices, the other direction, and the holes in reverse order."""
    def open_ring(r):
        return r[:-1] if len(r) > 1 and r[0] == r[-1] else r
    rings = [open_ring([tuple(p) for p in r]) for r in rings]
    yield "start", [r[len(r) // 3:] + r[:len(r) // 3] for r in rings]
    yield "direction", [r[::-1] for r in rings]
    yield "hole_order", rings[:1] + rings[1:][::-1]


@pytest.mark.parametrize("name", CANONICAL_NAMES)
def test_refined_fixture_ignores_ring_start_direction_and_hole_order(refined, name):
    rings, _, after = refined(name)
    for what, variant in ring_variants(rings):
        assert triangle_set(triangulate(variant, refine=True)) == triangle_set(after), what


@pytest.mark.parametrize("name", CANONICAL_NAMES)
@pytest.mark.parametrize("transform", sorted(TRANSFORMS))
def test_refined_fixture_commutes_with_exact_transforms(refined, name, transform):
    rings, _, after = refined(name)
    assert not is_symmetric(after)
    moved = triangulate(transform_rings(rings, transform), refine=True)
    assert triangle_set(moved, INVERSE[transform]) == triangle_set(after)


def test_some_canonical_fixtures_have_ties(refined):
    # the canonical tests above must exercise the tie rule, not only unique CDTs
    assert sum(count_ties(refined(name)[2]) > 0 for name in CANONICAL_NAMES) >= 6


# ---- cocircular inputs: lattice points on a circle, grid boundaries ---------------------------

COCIRCULAR = {
    "circle5": [circle_lattice_ring(5)],
    "circle65": [circle_lattice_ring(65)],
    "circle65_shifted": [circle_lattice_ring(65, (3, 1))],
    "circle25_hole_grid": [grid_boundary_ring(60, 60, (-30, -30)), circle_lattice_ring(25)],
    "grid_4x4": [grid_boundary_ring(4, 4)],
    "grid_6x2_centred": [grid_boundary_ring(6, 2, (-3, -1))],
    "grid_with_square_holes": [grid_boundary_ring(9, 9)]
    + [[(x, y), (x, y + 1), (x + 1, y + 1), (x + 1, y)] for x in (2, 6) for y in (2, 6)],
}


@pytest.mark.parametrize("name", sorted(COCIRCULAR))
def test_cocircular_input_is_valid_delaunay_and_canonical(name):
    rings = COCIRCULAR[name]
    after = triangulate(rings, refine=True)
    assert validate(rings, after.triangles).valid
    assert count_ties(after) > 0
    assert all(incircle_exact(*quad) <= 0 for quad in interior_quads(after))
    expected = triangle_set(after)
    # images of the result under the input's own symmetries: what the guarantee allows otherwise
    allowed = [{frozenset(TRANSFORMS[s](*p) for p in tri) for tri in expected} for s in symmetries(after)]
    for what, variant in ring_variants(rings):
        assert triangle_set(triangulate(variant, refine=True)) == expected, what
    for transform in TRANSFORMS:
        moved = triangle_set(triangulate(transform_rings(rings, transform), refine=True),
                             INVERSE[transform])
        if symmetries(after) == ["identity"]:
            assert moved == expected, transform
        else:
            assert moved in allowed, transform


def test_centred_square_shows_why_symmetric_inputs_cannot_be_equivariant():
    square = [[(-1, -1), (1, -1), (1, 1), (-1, 1)]]
    after = triangle_set(triangulate(square, refine=True))
    turned = triangle_set(triangulate(transform_rings(square, "rot90"), refine=True), "rot270")
    assert after != turned  # the two diagonals; no rule can return the same one for both
    assert {frozenset(TRANSFORMS["rot90"](*p) for p in tri) for tri in after} == turned


def test_uncentred_square_is_equivariant():
    square = [[(0, 0), (1, 0), (1, 1), (0, 1)]]
    after = triangle_set(triangulate(square, refine=True))
    for transform in TRANSFORMS:
        assert triangle_set(triangulate(transform_rings(square, transform), refine=True),
                            INVERSE[transform]) == after


# ---- the tie rule against an explicit perturbation ---------------------------------------------

def perturbed_incircle(quad, frame):
    """incircle with lift x**2 + y**2 + eps**rank, rank = lexicographic order in the frame, eps small."""
    f = TRANSFORMS[frame]
    ranks = {p: k for k, p in enumerate(sorted(quad, key=lambda p: f(*p)))}
    eps = Fraction(1, 10 ** 12)
    pd = quad[3]
    m = []
    for p in quad[:3]:
        # the third column may be lift(p) - lift(d) instead of |p - d|**2: they differ by
        # multiples of the first two columns
        lift_p = p[0] ** 2 + p[1] ** 2 + eps ** (ranks[p] + 1)
        lift_d = pd[0] ** 2 + pd[1] ** 2 + eps ** (ranks[pd] + 1)
        m.append((p[0] - pd[0], p[1] - pd[1], lift_p - lift_d))
    (a1, a2, a3), (b1, b2, b3), (c1, c2, c3) = m
    det = a1 * (b2 * c3 - b3 * c2) - a2 * (b1 * c3 - b3 * c1) + a3 * (b1 * c2 - b2 * c1)
    return (det > 0) - (det < 0)


# refine's frames (swap, sx, sy), (x, y) -> (sx * x, sy * y) then swapped, in the order that
# decides between frames that tie; named by the transforms of oracle.py
FRAME_ORDER = ["identity", "mirror_rot180", "mirror", "rot180",
               "mirror_rot270", "rot90", "rot270", "mirror_rot90"]


def canonical_frame(points, edges):
    """The rule of refine's docstring: the frame making the sorted mapped points (then the sorted
    boundary edges) smallest, the first in FRAME_ORDER among equals."""
    def key(name):
        f = TRANSFORMS[name]
        return (sorted(f(*p) for p in points), sorted(sorted((f(*u), f(*v))) for u, v in edges))
    return min(FRAME_ORDER, key=key)


def test_tie_rule_matches_explicit_perturbation():
    # every convex quadrilateral of cocircular lattice points, under every exact transform, both
    # diagonals as input: the core keeps or flips the diagonal exactly as the explicit
    # perturbation in the canonical frame says, and both inputs give the same diagonal
    from earclip_exact.triangulator.core import refine_triangles
    circle = circle_lattice_ring(5, (1, 2))  # counter-clockwise, 12 points
    frames_seen = set()
    for transform in TRANSFORMS:
        f = TRANSFORMS[transform]
        for quad in itertools.combinations(circle, 4):
            p = [f(*q) for q in quad]
            if orient_exact(p[0], p[1], p[2]) < 0:
                p = p[::-1]  # a mirror reverses the turn
            edges = list(zip(p, p[1:] + p[:1]))
            frame = canonical_frame(p, edges)
            frames_seen.add(frame)
            # diagonal p0 p2: a = p0, b = p2, c = apex(a -> b) = p3, d = apex(b -> a) = p1
            flip = perturbed_incircle((p[0], p[2], p[3], p[1]), frame) > 0
            expected = {frozenset((p[1], p[2], p[3])), frozenset((p[1], p[3], p[0]))} if flip \
                else {frozenset((p[0], p[1], p[2])), frozenset((p[0], p[2], p[3]))}
            for triangles in ([[0, 1, 2], [0, 2, 3]], [[1, 2, 3], [1, 3, 0]]):
                out = refine_triangles(p, triangles).tolist()
                assert {frozenset(p[i] for i in row) for row in out} == expected, (p, frame)
    assert len(frames_seen) >= 4  # the canonical frame itself is exercised, not one frame only
