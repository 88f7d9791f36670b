"""The validator's compiled proof (validator/compiled.py, csrc/certify.hpp) against its exact path.

The oracle is the exact Python path (Validation on the numbered problem), which shares no code
with the sweep: whatever the compiled path proves, the exact path must accept with the same
report (T-junctions, missing boundary corners, area deviation 0). It may decline to prove (then
validate() asks the exact path anyway); it must not decline on the stored valid triangulations.
"""
import json
import os

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from earclip_exact.validator import compiled
from fuzz.strategies import cases
from earclip_exact.validator.compiled import PROVEN, certify_raw
from earclip_exact.validator.inputs import number_input, read_input
from earclip_exact.validator.validation import Validation, input_rows, proven_report, validate

HERE = os.path.dirname(__file__)
FIXTURES = os.path.join(HERE, "data", "earcut")
STORED = os.path.join(HERE, "data", "validator")

pytestmark = pytest.mark.skipif(not compiled.available(), reason="the _vcore extension is not built")


def load(name):
    with open(os.path.join(FIXTURES, name), encoding="utf-8") as handle:
        rings = json.load(handle)
    with open(os.path.join(STORED, name), encoding="utf-8") as handle:
        return rings, json.load(handle)["triangles"]


STORED_VALID = sorted(n for n in os.listdir(STORED) if n.endswith(".json") and load(n)[1] is not None)


def both_paths(rings, triangles, vertices=None):
    """(compiled report or None when not proven, exact report)."""
    raw = read_input(rings, triangles, vertices)
    exact = Validation(number_input(raw), True, None).run()
    if not raw.float_exact:
        return None, exact
    status, t_junctions, missing = certify_raw(raw)
    fast = proven_report(input_rows(raw), len(raw.triangles), t_junctions, missing) if status == PROVEN else None
    return fast, exact


def assert_agree(rings, triangles, vertices=None):
    fast, exact = both_paths(rings, triangles, vertices)
    if fast is not None:
        assert exact.valid, [str(d) for d in exact.defects[:3]]
        assert (fast.conforming, fast.t_junctions, fast.boundary_corners_missing, fast.area_deviation,
                fast.steiner_points) == (exact.conforming, exact.t_junctions, exact.boundary_corners_missing,
                                         exact.area_deviation, exact.steiner_points)
    return fast is not None


def transforms(rings, triangles):
    """The 8 exact transforms (4 rotations by 90 degrees, each mirrored or not), triangles kept CCW."""
    tri = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    for mirror in (False, True):
        for turns in range(4):
            out = []
            for ring in rings:
                pts = [(float(x), float(y)) for x, y in ring]
                for _ in range(turns):
                    pts = [(-y, x) for x, y in pts]
                if mirror:
                    pts = [(-x, y) for x, y in pts]
                out.append(pts)
            yield out, (tri[:, ::-1] if mirror else tri)


@pytest.mark.parametrize("name", STORED_VALID)
def test_every_stored_valid_triangulation_is_proven_under_the_8_transforms(name):
    rings, triangles = load(name)
    for moved, tri in transforms(rings, triangles):
        assert assert_agree(moved, tri), name


def mutations(rings, triangles):
    from test_validate_mutations import mutations as broken
    return broken(rings, triangles)


@pytest.mark.parametrize("name", [n for n in STORED_VALID if len(load(n)[1]) <= 3000])
def test_no_mutation_is_proven(name):
    rings, triangles = load(name)
    for what, tri, vertices in mutations(rings, triangles):
        fast, exact = both_paths(rings, tri, vertices)
        assert fast is None and not exact.valid, what


def test_a_fan_covering_a_hole_is_not_proven():
    rings = [[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1], [1, 3], [3, 3], [3, 1]]]
    fast, exact = both_paths(rings, [[0, 1, 2], [0, 2, 3]])
    assert fast is None and not exact.valid


def test_t_junctions_and_missing_corners_match_the_exact_path():
    # (1, 0) unused on the boundary, inside the bottom edge of the first triangle
    rings = [[[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]]
    fast, exact = both_paths(rings, [[0, 2, 3], [0, 3, 4]])
    assert fast is not None and not fast.conforming
    assert [(t.vertex, t.triangle, t.edge) for t in fast.t_junctions] == [(1, 0, 0)]
    assert fast.boundary_corners_missing == [1] == exact.boundary_corners_missing
    # a used vertex inside another triangle's edge: (1, 0) is a corner of the lower fan only
    rings = [[[0, 0], [1, -1], [2, 0], [2, 2], [0, 2]]]
    tri = [[0, 1, 2], [0, 2, 3], [0, 3, 4]]
    assert assert_agree(rings, tri)


def test_degenerate_rings_and_no_triangles():
    assert assert_agree([[[0, 0], [1, 1], [0, 0]]], [])           # a ring that cancels on its own
    assert assert_agree([[[0, 0], [1, 0], [1, 1]], [[0.5, 0.25], [0.75, 0.5], [0.5, 0.25]]], [[0, 1, 2]])
    fast, exact = both_paths([[[0, 0], [1, 0], [0, 1]]], [])       # a gap
    assert fast is None and not exact.valid


def test_overlap_through_a_floating_triangle_is_not_proven():
    # ring 0 traces T1, then T2 inside it through a spike: the chain matches, w = 2 inside T2
    rings = [[[0, 0], [8, 0], [0, 8], [0, 0], [1, 1], [3, 1], [1, 3], [1, 1]]]
    fast, exact = both_paths(rings, [[0, 1, 2], [4, 5, 6]])
    assert fast is None and not exact.valid


def test_outside_the_safe_domain_the_exact_path_decides():
    rings = [[[0, 0], [2.0 ** 300, 0], [0, 2.0 ** 300]]]
    fast, exact = both_paths(rings, [[0, 1, 2]])
    assert fast is None and exact.valid
    assert validate(rings, [[0, 1, 2]]).valid


def test_the_binding_checks_every_range():
    xy = np.zeros(8)
    good = dict(point_offsets=[0, 4], input_ends=[4], ring_ends=[4], polygon_rings=[0, 1],
                triangles=[0, 1, 2], triangle_offsets=[0, 1], corner_lo=[0], corner_hi=[4])
    for key, bad in (("point_offsets", [0, 5]), ("input_ends", [5]), ("ring_ends", [9]),
                     ("polygon_rings", [0, 2]), ("triangle_offsets", [0, 2]), ("corner_hi", [5]),
                     ("corner_lo", [-1])):
        args = dict(good, **{key: bad})
        with pytest.raises(ValueError):
            compiled.certify(xy, **args)
    status, _, _ = compiled.certify(xy, **dict(good, triangles=[0, 1, 4]))
    assert status.tolist() == [2]  # a corner out of range: not proven, nothing read out of bounds
    status, _, _ = compiled.certify(xy, **dict(good, triangles=[0, 1, -1]))
    assert status.tolist() == [2]


small = st.integers(min_value=0, max_value=4).map(float)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(small, small), min_size=3, max_size=7, unique=True),
       st.lists(st.tuples(st.integers(0, 6), st.integers(0, 6), st.integers(0, 6)), max_size=8))
def test_random_triangle_sets_proven_only_when_exactly_valid(ring, picks):
    tri = [t for t in picks if max(t) < len(ring)]
    assert_agree([ring], np.array(tri, dtype=np.int64).reshape(-1, 3))


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(small, small), min_size=3, max_size=6, unique=True),
       st.lists(st.tuples(small, small), min_size=3, max_size=4, unique=True), st.data())
def test_random_holes_and_fans(outer, hole, data):
    points = outer + hole
    n = len(points)
    tri = data.draw(st.lists(st.tuples(*[st.integers(0, n - 1)] * 3), max_size=10))
    assert_agree([outer, hole], np.array(tri, dtype=np.int64).reshape(-1, 3))


@settings(max_examples=60, deadline=None)
@given(cases(), st.integers(0, 2 ** 16))
def test_triangulations_of_fuzz_cases_and_their_mutations(rings, seed):
    from earclip_exact import triangulate
    from earclip_exact.errors import InputError, InvalidPolygonError
    try:
        result = triangulate(rings)
    except (InvalidPolygonError, InputError):  # rejected input: nothing to validate
        return
    tri = np.asarray(result.triangles, dtype=np.int64).reshape(-1, 3)
    assert_agree(rings, tri)
    if len(tri):
        rng = np.random.default_rng(seed)
        k = int(rng.integers(len(tri)))
        assert_agree(rings, np.delete(tri, k, axis=0))
        assert_agree(rings, np.vstack([tri, tri[k:k + 1]]))
        flipped = tri.copy()
        flipped[k] = flipped[k, ::-1]
        assert_agree(rings, flipped)
