"""earcut's and mapbox_earcut's interfaces to the letter, and earcut's own fixture expectations.

earcut's test (test/test.js) flattens each fixture, triangulates it, and checks the triangle count
of ``expected.json`` and that ``deviation`` stays under the accepted error. Here the same runs go
through both drop-ins (``earcut`` on the flat form, ``triangulate_float64`` on the (n, 2) form);
the deviation is computed exactly and must be 0 (it is at most earcut's accepted error, which is
what earcut's test asks). The triangle counts equal earcut's except where earcut drops vertices
that we keep as corners (collinear runs, repeated points, points of one ring on another's edge,
a Steiner point on a line through two others): there every input vertex on the boundary is a
corner of the triangles (checked by the independent validator), which only adds triangles.
"""
import json
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from earclip_exact import earcut, triangulate_float64
from earclip_exact.earcut_compat import (deviation, flatten, triangulate_float32, triangulate_int32,
                                         triangulate_int64)
from earclip_exact.errors import InputError, InputShapeError, InvalidPolygonError
from earclip_exact.validator import validate
from oracle import signed_area2

DATA = Path(__file__).parent / "data" / "earcut"
EXPECTED = json.loads((DATA / "expected.json").read_text())
NAMES = sorted(EXPECTED["triangles"])
# Not a polygon under the strict rule; earcut returns triangles with an area error on the first
# five (its accepted errors are in expected.json), and on the last two none or a wrong cover.
REJECTED = {"bad-hole": "edges cross", "issue142": "edges cross", "water": "edges cross",
            "water-huge": "edges cross", "water-huge2": "edges cross",
            "simplified-us-border": "edges cross", "issue107": "a hole outside the outer ring"}
# earcut's count is lower: it removes vertices (filterPoints) that we keep as corners.
MORE_CORNERS = {"earcut", "water2", "water4", "water-huge3", "self-tangent-3", "self-tangent-4",
                "steiner", "issue34", "issue35", "touching-holes4", "touching-holes5",
                "touching-holes6", "eberly-6", "issue52", "issue111", "boxy", "collinear-diagonal",
                "touching4", "rain", "filtered-bridge-jhl", "infinite-loop-jhl"}
LARGE = {"water-huge3", "water2", "rain", "touching-holes6", "self-tangent-4", "eberly-6"}


def load(name):
    return json.loads((DATA / f"{name}.json").read_text())


def mapbox_form(data):
    vertices = np.array([p for ring in data for p in ring], dtype=np.float64).reshape(-1, 2)
    return vertices, np.cumsum([len(ring) for ring in data]).astype(np.uint32)


def exact_deviation(flat, holes, dim, triangles):
    """earcut's deviation, recomputed here with Fractions (the oracle for ``deviation``)."""
    points = [(Fraction(flat[i]), Fraction(flat[i + 1])) for i in range(0, len(flat), dim)]
    starts = [0] + list(holes) + [len(points)]
    rings = [points[a:b] for a, b in zip(starts, starts[1:])]
    area = abs(signed_area2(rings[0])) - sum(abs(signed_area2(r)) for r in rings[1:])
    cover = sum(abs(signed_area2([points[i] for i in triangles[k:k + 3]]))
                for k in range(0, len(triangles), 3))
    return Fraction(0) if area == cover == 0 else abs((cover - area) / area)


def check_fixture(data, name, count_expected=True):
    flat = flatten(data)
    vertices, ends = mapbox_form(data)
    if name in REJECTED:
        with pytest.raises(InvalidPolygonError):
            earcut(flat["vertices"], flat["holes"], flat["dimensions"])
        return None
    indices = earcut(flat["vertices"], flat["holes"], flat["dimensions"])
    assert all(type(i) is int for i in indices) and len(indices) % 3 == 0
    assert exact_deviation(flat["vertices"], flat["holes"], 2, indices) == 0
    assert deviation(flat["vertices"], flat["holes"], flat["dimensions"], indices) == 0
    assert deviation(flat["vertices"], flat["holes"], 2, indices) <= EXPECTED["errors"].get(name, 0)
    count, expected = len(indices) // 3, EXPECTED["triangles"][name]
    if count_expected:
        assert count > expected if name in MORE_CORNERS else count == expected, (count, expected)
    if name not in LARGE:
        flat64 = triangulate_float64(vertices, ends)
        assert flat64.dtype == np.uint32 and flat64.tolist() == indices
    return indices


@pytest.mark.parametrize("name", NAMES)
def test_earcut_fixture_expectations(name):
    indices = check_fixture(load(name), name)
    if indices is not None and name not in LARGE and name != "steiner":
        rings = load(name)
        report = validate(rings, np.array(indices).reshape(-1, 3))
        assert report.valid and report.conforming, (name, report.defects[:2])


@pytest.mark.parametrize("name", [n for n in NAMES if n not in LARGE])
def test_exact_rotation_keeps_counts(name):
    """(x, y) -> (-y, x) is exact: the same count and an exactly zero deviation (earcut rotates too)."""
    rotated = [[[-y, x] for x, y in ring] for ring in load(name)]
    before = check_fixture(load(name), name, count_expected=False)
    after = check_fixture(rotated, name, count_expected=False)
    assert (before is None) == (after is None)
    if before is not None:
        assert len(before) == len(after)


def test_steiner_fixture_uses_every_steiner_point():
    """earcut's steiner.json: four one-point holes, all strictly inside; each is a vertex used."""
    data = load("steiner")
    flat = flatten(data)
    indices = earcut(flat["vertices"], flat["holes"])
    assert set(indices) == set(range(8))
    # 4 boundary corners and 4 interior vertices: 4 - 2 + 2 * 4 triangles (Euler).
    assert len(indices) // 3 == 10
    vertices, ends = mapbox_form(data)
    assert triangulate_float64(vertices, ends).tolist() == indices


def test_one_vertex_hole_is_a_steiner_point_at_its_index():
    flat = [0, 0, 4, 0, 4, 4, 0, 4, 1, 3, 3, 1]
    indices = earcut(flat, holes=[4, 5])
    assert sorted(set(indices)) == [0, 1, 2, 3, 4, 5] and len(indices) == 3 * 6
    # two equal points are one node in earcut's ring reader: one Steiner point, at the first index
    indices = earcut([0, 0, 4, 0, 4, 4, 0, 4, 1, 3, 1, 3], holes=[4])
    assert set(indices) == {0, 1, 2, 3, 4} and len(indices) == 3 * 4
    # a Steiner point between two holes keeps the hole after it at its own indices
    flat = [0, 0, 9, 0, 9, 9, 0, 9, 1, 1, 5, 5, 6, 5, 6, 6]
    indices = earcut(flat, holes=[4, 5])
    assert set(indices) == set(range(8))
    assert exact_deviation(flat, [4, 5], 2, indices) == 0  # the hole 5, 6, 7 is cut out exactly
    with pytest.raises(InputError, match="hole 0 .vertex 4., a Steiner point.*outside"):
        earcut([0, 0, 4, 0, 4, 4, 0, 4, 9, 9], holes=[4])  # earcut leaves it unused
    with pytest.raises(InputError, match="hole 0 .vertex 4., a Steiner point.*vertex"):
        earcut([0, 0, 4, 0, 4, 4, 0, 4, 4, 4], holes=[4])  # equal to vertex 2


def test_steiner_point_on_an_edge_becomes_a_vertex_of_that_ring():
    # on the outer ring's bottom edge, as mapbox_earcut does it: three triangles fanning from it
    flat = [0, 0, 4, 0, 4, 4, 0, 4, 2, 0]
    indices = earcut(flat, holes=[4])
    assert 4 in indices and len(indices) == 9 and exact_deviation(flat, [4], 2, indices) == 0
    points = [(0, 0), (4, 0), (4, 4), (0, 4), (2, 0)]  # the validator sees (2, 0) as a ring vertex
    rings = [[points[0], points[4], points[1], points[2], points[3]]]
    report = validate(rings, np.array(indices).reshape(-1, 3), points, allow_steiner=False)
    assert report.valid and report.conforming
    # on a hole's edges, one of them a float: x == y puts it exactly on the hole's diagonal
    x = 3 + 1 / 3
    flat = [0, 0, 9, 0, 9, 9, 0, 9, 3, 3, 6, 3, 6, 6, 4.5, 3, x, x]
    indices = earcut(flat, holes=[4, 7, 8])
    assert {7, 8} <= set(indices) and exact_deviation(flat, [4, 7, 8], 2, indices) == 0
    points = [(flat[i], flat[i + 1]) for i in range(0, len(flat), 2)]
    rings = [points[:4], [points[4], points[7], points[5], points[6], points[8]]]
    report = validate(rings, np.array(indices).reshape(-1, 3), points, allow_steiner=False)
    assert report.valid and report.conforming
    vertices, _ = mapbox_form([points[:4], points[4:7], [points[7]], [points[8]]])
    assert triangulate_float64(vertices, [4, 7, 8, 9]).tolist() == indices


@pytest.mark.parametrize("vertices, holes", [(None, None), ("0 0 1 0 0 1", None), (3, None),
                                             ([0, 0, 1, 0, 0, 1], 4), ([0, 0, 1, 0, 0, 1], "1")])
def test_earcut_arguments_that_are_not_sequences(vertices, holes):
    with pytest.raises(InputError, match="must be a sequence of"):
        earcut(vertices, holes)


def test_flatten_as_earcut():
    assert flatten([[[0, 0, 1], [1, 0, 1], [1, 1, 1]]]) == {
        "vertices": [0, 0, 1, 1, 0, 1, 1, 1, 1], "holes": [], "dimensions": 3}
    data = [[[0, 0], [9, 0], [9, 9]], [[1, 1], [2, 1], [2, 2]], [[5, 5], [6, 5], [6, 6]]]
    assert flatten(data)["holes"] == [3, 6]
    # earcut pushes an index only after a ring with points: an empty hole merges with the next
    assert flatten([data[0], [], data[1]])["holes"] == [3]
    with pytest.raises(InputError):
        flatten([])


def test_deviation_is_exact():
    third = 1 / 3  # (0, 0), (1/3, 0), (1/3, 1/3), (0, 1/3): float thirds, exact areas
    square = [0, 0, third, 0, third, third, 0, third]
    assert deviation(square, None, 2, [0, 1, 2, 0, 2, 3]) == 0
    assert deviation(square, None, 2, [0, 1, 2]) == 0.5
    assert deviation([0, 0, 0, 0, 0, 0], None, 2, []) == 0
    assert deviation([0, 0, 2, 0, 2, 2, 0, 2], [], 2, [0, 1, 2]) == 0.5
    # as in earcut, only areas count: the same half twice covers the area of the whole
    assert deviation([0, 0, 2, 0, 2, 2, 0, 2], [], 2, [0, 1, 2, 0, 1, 2]) == 0


MAPBOX_CASES = {  # ring ends -> the error mapbox_earcut raises for the unit square's 4 vertices
    "past the end": ([5], ValueError), "short of the end": ([3], ValueError),
    "decreasing": ([2, 1, 4], ValueError), "an empty ring": ([2, 2, 4], ValueError),
    "no rings": ([], ValueError), "negative": ([-1, 4], ValueError),
}


@pytest.mark.parametrize("case", sorted(MAPBOX_CASES))
def test_ring_end_errors_as_mapbox_earcut(case):
    ends, error = MAPBOX_CASES[case]
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)
    for function in (triangulate_float32, triangulate_float64, triangulate_int32, triangulate_int64):
        with pytest.raises(error) as caught:
            function(square, np.array(ends, dtype=np.int64))
        assert isinstance(caught.value, InputError)
    try:
        import mapbox_earcut
    except ImportError:
        return
    with pytest.raises(error):
        mapbox_earcut.triangulate_float64(square, np.array(ends, dtype=np.int64).astype(np.uint32))


def test_shapes_dtypes_and_outputs_as_mapbox_earcut():
    square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    for function, dtype in ((triangulate_float32, np.float32), (triangulate_float64, np.float64),
                            (triangulate_int32, np.int32), (triangulate_int64, np.int64)):
        out = function(np.array(square, dtype=dtype), np.array([4], dtype=np.uint32))
        assert out.dtype == np.uint32 and out.ndim == 1 and sorted(set(out.tolist())) == [0, 1, 2, 3]
        assert function(np.zeros((0, 2), dtype=dtype), np.array([], dtype=np.uint32)).tolist() == []
        with pytest.raises(TypeError) as caught:  # mapbox_earcut: TypeError for a wrong shape
            function(np.zeros((4, 3), dtype=dtype), np.array([4]))
        assert isinstance(caught.value, InputShapeError)
    with pytest.raises(InputError, match="vertex 2"):
        triangulate_float64([[0, 0], [1, 0], [float("nan"), 1]], [3])
    with pytest.raises(InputError, match="vertex 1"):  # mapbox_earcut truncates to 0 silently
        triangulate_int32([[0, 0], [0.5, 0], [0, 1]], [3])
    with pytest.raises(InputError, match="vertex 1"):  # and wraps this one
        triangulate_int32(np.array([[0, 0], [2 ** 40, 0], [0, 1]]), [3])
    lowest = np.iinfo(np.int64).min  # -2^63, a float64, but its neighbours below 2^53 are not
    flat = triangulate_int64(np.array([[lowest, 0], [lowest + 1, 2], [lowest + 2, 2]], dtype=np.int64), [3])
    assert len(flat) == 3  # rounded to float64, the three x would be equal: zero area
    big = 2 ** 62 + 1  # not a float64: read exactly
    out = triangulate_int64(np.array([[0, 0], [big, 0], [big, big], [0, big]], dtype=np.int64), [4])
    assert len(out) == 6
    # float32 input is rounded as mapbox_earcut rounds it: 2 + 2^-30 becomes 2, a zero-area ring
    sliver = [[0, 0], [1, 1], [2, 2 + 2 ** -30]]
    assert len(triangulate_float64(sliver, [3])) == 3
    assert len(triangulate_float32(sliver, [3])) == 0

def test_mapbox_earcut_agrees_on_a_convex_polygon():
    mapbox_earcut = pytest.importorskip("mapbox_earcut")
    hexagon = np.array([[2, 0], [4, 1], [4, 3], [2, 4], [0, 3], [0, 1]], dtype=np.float64)
    ours = triangulate_float64(hexagon, [6])
    theirs = mapbox_earcut.triangulate_float64(hexagon, np.array([6], dtype=np.uint32))
    assert ours.dtype == theirs.dtype and ours.shape == theirs.shape
    assert deviation(hexagon.reshape(-1).tolist(), None, 2, ours) == 0
