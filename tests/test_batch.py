"""triangulate_many: every polygon's result (or error) is the one ``triangulate`` gives it.

The oracle is ``triangulate`` called on each polygon alone, and the validator for every
triangulation; rejections are checked by an independent Fraction winding number. Each path is
exercised: the core's batch entry (or its stand-in), the core declining polygons, other options
polygon by polygon, non-float coordinates, missing polygons, shapely arrays and ragged arrays,
with one and two threads.
"""
import json
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from earclip_exact import batch as batch_module
from earclip_exact import triangulate
from earclip_exact.batch import Status, TriangulationBatch, triangulate_many
from earclip_exact.errors import InputError, InvalidPolygonError
from earclip_exact.result import Triangulation
from earclip_exact.validator import validate
from fuzz.city import city_geometries, city_rings
from fuzz.strategies import polygons as polygon_strategy
from oracle import on_some_edge, winding_number

DATA = Path(__file__).parent / "data" / "earcut"
SMALL_FIXTURES = sorted(p.stem for p in DATA.glob("*.json")
                        if p.stem != "expected" and p.stat().st_size < 20000)


def load(name):
    return json.loads((DATA / f"{name}.json").read_text())


def expected(polygon, **options):
    """What triangulate gives one polygon: its Triangulation, the error it raises, or None."""
    if polygon is None:
        return None
    try:
        return triangulate(polygon, **options)
    except (InvalidPolygonError, InputError) as exc:
        return exc


def assert_same(got, want):
    if want is None:
        assert got is None
    elif isinstance(want, Exception):
        assert type(got) is type(want) and str(got) == str(want)
        if isinstance(want, InvalidPolygonError):
            assert (got.witness, got.winding, got.rings, got.edges) == (
                want.witness, want.winding, want.rings, want.edges)
    else:
        assert isinstance(got, Triangulation), got
        assert got.vertices.dtype == want.vertices.dtype and np.array_equal(got.vertices, want.vertices)
        assert got.triangles.dtype == want.triangles.dtype
        assert np.array_equal(got.triangles, want.triangles)
        assert got.n_input == want.n_input
        assert got.exact_vertices == want.exact_vertices


def assert_batch_matches(result, wanted):
    """The batch against per-polygon results: each item, status, errors and the columns."""
    assert isinstance(result, TriangulationBatch) and len(result) == len(wanted)
    for i, want in enumerate(wanted):
        got = result[i]
        assert_same(got, want)
        v0, v1 = result.vertex_offsets[i], result.vertex_offsets[i + 1]
        t0, t1 = result.triangle_offsets[i], result.triangle_offsets[i + 1]
        if isinstance(want, Triangulation):
            assert result.status[i] == Status.OK
            assert np.array_equal(result.vertices[v0:v1], want.vertices)
            assert np.array_equal(result.triangles[t0:t1] - v0, want.triangles)
            assert result.n_input[i] == want.n_input
        else:
            assert v0 == v1 and t0 == t1
            if want is None:
                assert result.status[i] == Status.MISSING
            else:
                assert result.status[i] == (Status.REJECTED if isinstance(want, InvalidPolygonError)
                                            else Status.INPUT_ERROR)
                assert result.errors[i] is got
    assert [type(x) for x in result] == [type(result[i]) for i in range(len(result))]


def assert_valid(rings, result):
    """The validator's verdict on a triangulation, or an independent check of a rejection."""
    if isinstance(result, InvalidPolygonError):
        assert not on_some_edge(result.witness, rings)
        assert winding_number(result.witness, rings) == result.winding not in (0, 1)
    elif isinstance(result, Triangulation):
        report = validate(rings, result.triangles)
        assert report.valid and report.conforming, report.defects[:3]


@pytest.fixture(params=["core", "declines_odd", "declines_all"])
def core(request, monkeypatch):
    """The core's batch entry as built, or one that declines some or all polygons (status 1)."""
    entry = batch_module._many_f64()
    if request.param == "core":
        return request.param

    def declining(coords, ring_offsets, polygon_offsets, threads):
        triangles, offsets, status = entry(coords, ring_offsets, polygon_offsets, threads)
        status = np.array(status, dtype=np.int8)
        declined = np.arange(len(status)) % 2 == 1 if request.param == "declines_odd" else np.ones(len(status), bool)
        status[declined] = 1
        counts = np.diff(offsets)
        counts[declined] = 0
        keep = np.repeat(~declined, np.diff(offsets))
        return triangles[keep], np.concatenate([[0], np.cumsum(counts)]), status

    monkeypatch.setattr(batch_module, "_many_f64", lambda: declining)
    return request.param


@pytest.mark.parametrize("threads", [1, 2])
def test_fixtures_match_triangulate(core, threads):
    rings = [load(name) for name in SMALL_FIXTURES]
    polygons = rings[:5] + [None] + rings[5:]
    wanted = [expected(p) for p in polygons]
    result = triangulate_many(polygons, threads=threads)
    assert_batch_matches(result, wanted)
    assert result.counts()["rejected"] >= 1 and result.counts()["missing"] == 1
    for polygon, got in zip(polygons, result):
        if polygon is not None:
            assert_valid(polygon, got)


BATCH_SETTINGS = settings(max_examples=25, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@BATCH_SETTINGS
@given(st.lists(st.one_of(polygon_strategy(["simple", "holes", "touching", "spikes", "collinear",
                                            "duplicates", "ill_formed", "tiny", "integer"]),
                          st.none()), min_size=1, max_size=8),
       st.sampled_from([1, 2]))
def test_generated_polygons_match_triangulate(polygons, threads):
    wanted = [expected(p) for p in polygons]
    result = triangulate_many(polygons, threads=threads)
    assert_batch_matches(result, wanted)
    for polygon, got in zip(polygons, result):
        if polygon is not None:
            assert_valid(polygon, got)


BOW_TIE = [[(0, 0), (2, 2), (2, 0), (0, 2)]]
PENTAGRAM = [[(0, 3), (2, -3), (-3, 1), (3, 1), (-2, -3)]]
SQUARE_WITH_HOLE = [[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (1, 2), (2, 2)]]


@pytest.mark.parametrize("options", [
    {"fill_rule": "evenodd"}, {"fill_rule": "nonzero"}, {"refine": True},
    {"fill_rule": "negative", "refine": True}, {"method": "monotone"}, {"method": "earclip"}])
@pytest.mark.parametrize("threads", [1, 2])
def test_other_options_go_polygon_by_polygon(options, threads):
    polygons = [BOW_TIE, PENTAGRAM, SQUARE_WITH_HOLE, None, load("dude"), [[(0, 0), (1, "x")]]] * 40
    wanted = [expected(p, **options) for p in polygons]
    result = triangulate_many(polygons, threads=threads, **options)
    assert_batch_matches(result, wanted)
    crossing = result[1]
    if options.get("fill_rule"):  # the pentagram's crossings are new vertices, exact
        assert len(crossing.vertices) > crossing.n_input
        assert any(c.denominator > 1 for point in crossing.exact_vertices for c in point)
    else:
        assert isinstance(crossing, InvalidPolygonError)


def test_coordinates_that_are_not_float64_are_read_exactly():
    big = 2 ** 60
    polygons = [
        [[(Fraction(0), Fraction(0)), (Fraction(1, 3), 0), (Fraction(1, 3), Fraction(1, 3))]],
        [[(big, 0), (big + 1, 0), (big + 1, 1), (big, 1)]],         # beyond float64's integers
        [np.array([[0, 0], [3, 0], [3, 3]], dtype=np.int32)],
        [np.array([[0, 0], [3, 0], [3, 3]], dtype=np.float32)],
        [np.array([[0, 0], [big, 0], [big, big]], dtype=np.int64)],  # exact ints, not floats
        [[(0.0, 0.0), (1, 0.0), (True, 1.0)]],                      # a bool is no coordinate
        [[(0.0, 0.0), (float("nan"), 0.0), (1.0, 1.0)]],
        [[(0.0, 0.0), (float("inf"), 0.0), (1.0, 1.0)]],
        [np.array([[0, 0], [1, 0], [1, 1]], dtype=np.longdouble)],
        [[(0.5, 0.0), (1.5, 0.0)]],                                 # two points: nothing
        [],                                                          # no rings: empty
        "not a polygon",
        42,
    ]
    wanted = [expected(p) for p in polygons]
    for threads in (1, 2):
        assert_batch_matches(triangulate_many(polygons, threads=threads), wanted)
    assert triangulate_many(polygons)[1].exact_vertices[1] == (big + 1, 0)


def test_geojson_and_missing_features():
    square = {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]]}
    two = {"type": "MultiPolygon", "coordinates": [
        [[[0, 0], [1, 0], [1, 1], [0, 0]]], [[[1, 1], [2, 1], [2, 2], [1, 1]]]]}
    feature = {"type": "Feature", "properties": {}, "geometry": square}
    empty_feature = {"type": "Feature", "properties": {}, "geometry": None}
    point = {"type": "Point", "coordinates": [0, 0]}
    polygons = [square, two, feature, empty_feature, point]
    result = triangulate_many(polygons)
    assert result.status.tolist() == [Status.OK, Status.OK, Status.OK, Status.MISSING,
                                      Status.INPUT_ERROR]
    assert_batch_matches(result, [expected(square), expected(two), expected(feature), None,
                                  expected(point)])
    collection = {"type": "FeatureCollection", "features": polygons}
    assert_batch_matches(triangulate_many(collection), [expected(square), expected(two),
                                                        expected(feature), None, expected(point)])
    with pytest.raises(InputError):
        triangulate_many({"type": "FeatureCollection"})


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")
def test_shapely_arrays_and_ragged_arrays():
    shapely = pytest.importorskip("shapely")
    geometries = np.concatenate([city_geometries(60, seed=5, invalid=0.1), np.array([
        None, shapely.Polygon(), shapely.Point(1, 2),
        shapely.MultiPolygon([shapely.box(0, 0, 1, 1)]),
        shapely.MultiPolygon([shapely.box(0, 0, 1, 1), shapely.box(1, 1, 2, 2)]),
        shapely.Polygon([(0, 0, 5), (1, 0, 6), (1, 1, 7)]),
        shapely.Polygon([(0, 0), (float("nan"), 0), (1, 1)]),
        shapely.from_wkt("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 3 1, 3 3, 1 3, 1 1), "
                         "(2 0, 2 4, 2.5 4, 2.5 0, 2 0))")], dtype=object)])
    wanted = [None if g is None or g.is_empty else expected(g) for g in geometries]
    for threads in (1, 2):
        assert_batch_matches(triangulate_many(geometries, threads=threads), wanted)
    assert_batch_matches(triangulate_many(list(geometries)), wanted)
    geopandas = pytest.importorskip("geopandas")
    assert_batch_matches(triangulate_many(geopandas.GeoSeries(geometries)), wanted)
    # Ragged arrays of the polygons, in both of shapely's forms; the ragged form's polygons are
    # their rings as arrays, which is what triangulate is asked about.
    polygons_only = np.array([g for g in geometries if g is not None and g.geom_type == "Polygon"
                              and not g.is_empty and not g.has_z], dtype=object)
    kind, coords, offsets = shapely.to_ragged_array(polygons_only)
    ring_offsets, polygon_offsets = offsets
    rings_of = [[coords[ring_offsets[r]:ring_offsets[r + 1]]
                 for r in range(polygon_offsets[p], polygon_offsets[p + 1])]
                for p in range(len(polygons_only))]
    wanted_ragged = [expected(rings) for rings in rings_of]
    assert_batch_matches(triangulate_many((kind, coords, offsets)), wanted_ragged)
    assert_batch_matches(triangulate_many((coords, ring_offsets, polygon_offsets), threads=2),
                         wanted_ragged)
    multi = np.array([shapely.MultiPolygon([g]) for g in polygons_only[:20]]
                     + [shapely.MultiPolygon(list(polygons_only[:3])),  # neighbours sharing walls
                        shapely.MultiPolygon([shapely.box(0, 0, 2, 2), shapely.box(1, 1, 3, 3)])],
                     dtype=object)
    ragged = shapely.to_ragged_array(multi)
    result = triangulate_many(ragged)
    for i in range(20):
        assert_same(result[i], wanted_ragged[i])
    assert_same(result[20], expected(multi[20]))
    assert result.status.tolist()[20:] == [Status.OK, Status.REJECTED]  # the boxes overlap


def test_to_shapely():
    shapely = pytest.importorskip("shapely")
    polygons = [SQUARE_WITH_HOLE, None, BOW_TIE, [[(0, 0), (1, 0), (2, 0)]]]
    result = triangulate_many(polygons)
    geometries = result.to_shapely()
    assert geometries[1] is None and geometries[2] is None
    assert geometries[3].geom_type == "MultiPolygon" and geometries[3].is_empty
    multi = geometries[0]
    assert multi.geom_type == "MultiPolygon" and len(multi.geoms) == len(result[0].triangles)
    t = result[0]
    for part, triangle in zip(multi.geoms, t.triangles):
        assert [tuple(c) for c in part.exterior.coords] == [
            tuple(t.vertices[k]) for k in [*triangle, triangle[0]]]
    collection = result.to_shapely(geometry_collection=True)[0]
    assert collection.geom_type == "GeometryCollection" and len(collection.geoms) == 7


def test_indexing_and_summary():
    result = triangulate_many([SQUARE_WITH_HOLE, None, BOW_TIE, [[(0, 0), (1, "x")]]])
    assert len(result) == 4
    assert result[-4].triangles.shape == (7, 3) and result[-3] is None
    assert [type(x).__name__ for x in result[1:]] == ["NoneType", "InvalidPolygonError", "InputError"]
    assert result.counts() == {"ok": 1, "rejected": 1, "input_error": 1, "missing": 1}
    assert set(result.errors) == {2, 3}
    with pytest.raises(IndexError):
        result[4]
    with pytest.raises(TypeError):
        result["0"]
    assert len(triangulate_many([])) == 0


@pytest.mark.parametrize("kwargs", [
    {"threads": 0}, {"threads": True}, {"threads": 1.5}, {"fill_rule": "odd"}, {"refine": 1},
    {"method": "nonexistent-method"}])
def test_batch_options_are_checked_once(kwargs):
    with pytest.raises(InputError):
        triangulate_many([SQUARE_WITH_HOLE], **kwargs)


@pytest.mark.parametrize("ragged", [
    (np.zeros((4, 2)), np.array([0, 5]), np.array([0, 1])),       # ring past the coordinates
    (np.zeros((4, 2)), np.array([0, 4]), np.array([0, 2])),       # polygon past the rings
    (np.zeros((4, 2)), np.array([0, 3, 2, 4]), np.array([0, 3])),  # decreasing
    (np.zeros((4, 2)), np.array([0.0, 4.0]), np.array([0, 1])),    # not integers
    (np.zeros((4, 1)), np.array([0, 4]), np.array([0, 1])),        # not (N, 2)
])
def test_bad_ragged_arrays_are_input_errors(ragged):
    with pytest.raises(InputError):
        triangulate_many(ragged)


def test_city_is_triangulated_and_valid():
    polygons = city_rings(150, seed=11, invalid=0.05)
    result = triangulate_many(polygons, threads=2)
    assert result.counts()["rejected"] >= 1 and result.counts()["ok"] >= 100
    assert_batch_matches(result, [expected(p) for p in polygons])
    for rings, got in zip(polygons, result):
        assert_valid(rings, got)


def test_batches_and_errors_survive_pickling():
    """Dask and process pools move results between processes: errors keep their data."""
    import pickle
    result = triangulate_many([SQUARE_WITH_HOLE, BOW_TIE, [[(0, 0), (1, "x")]], None])
    copy = pickle.loads(pickle.dumps(result))
    assert_batch_matches(copy, [result[0], result[1], result[2], None])
    assert copy[2].where == result[2].where == "ring 0, vertex 1"
