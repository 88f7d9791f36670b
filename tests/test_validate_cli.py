"""The validate command: exit codes, human and JSON reports, every triangles file form."""
import json

import pytest

from earclip_exact.cli import main

SQUARE = [[[0, 0], [2, 0], [2, 2], [0, 2]]]


@pytest.fixture
def files(tmp_path):
    def write(name, document):
        path = tmp_path / name
        path.write_text(document if isinstance(document, str) else json.dumps(document))
        return str(path)
    return write


@pytest.mark.parametrize("triangles", [
    [[0, 1, 2], [0, 2, 3]],
    [0, 1, 2, 0, 2, 3],
    [[[0, 0], [2, 0], [2, 2]], [[0, 0], [2, 2], [0, 2]]],
    {"vertices": [[2, 2], [0, 2], [0, 0], [2, 0]], "triangles": [[2, 3, 0], [2, 0, 1]]},
    {"vertices": [[0, 0], [2, 0], [2, 2], [0, 2], [1, 1]], "triangles": [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
     "exact_new_vertices": [["1", "1"]]},
])
def test_valid_triangulations_exit_0(files, capsys, triangles):
    assert main(["validate", files("p.json", SQUARE), files("t.json", triangles)]) == 0
    assert capsys.readouterr().out.startswith("VALID")


def test_invalid_exits_1_and_says_where(files, capsys):
    assert main(["validate", files("p.json", SQUARE), files("t.json", [[0, 1, 2]])]) == 1
    out = capsys.readouterr().out
    assert out.startswith("INVALID") and "gap" in out and "(0, 0) -> (2, 2)" in out


def test_json_report(files, capsys):
    assert main(["validate", files("p.json", SQUARE), files("t.json", [[0, 2, 1], [0, 2, 3]]), "--json"]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["valid"] is False and report["area_deviation"] == "-4"
    assert report["defects"][0]["kind"] == "clockwise_triangle" and report["defects"][0]["triangle"] == 0


def test_geojson_polygon(files):
    geo = {"type": "Polygon", "coordinates": SQUARE}
    assert main(["validate", files("p.json", geo), files("t.json", [[0, 1, 2], [0, 2, 3]])]) == 0


@pytest.mark.parametrize("polygon, triangles", [
    ("not json", [[0, 1, 2]]),
    (SQUARE, "[[0, 1, 2"),
    (SQUARE, [[0, 1, 9]]),
    (SQUARE, {"no": "triangles"}),
    ([[[0, 0], [1, "x"], [0, 1]]], [[0, 1, 2]]),
    ({"type": "LineString", "coordinates": SQUARE[0]}, [[0, 1, 2]]),
])
def test_malformed_input_exits_2_without_traceback(files, capsys, polygon, triangles):
    assert main(["validate", files("p.json", polygon), files("t.json", triangles)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.startswith("earclip-exact validate:")


def test_missing_file_exits_2(files, capsys):
    assert main(["validate", "/nonexistent/p.json", files("t.json", [])]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_fill_rule_option(files):
    bowtie = [[[0, 0], [2, 2], [2, 0], [0, 2]]]
    both = [[[0, 0], [1, 1], [0, 2]], [[1, 1], [2, 0], [2, 2]]]
    assert main(["validate", files("p.json", bowtie), files("t.json", both), "--fill-rule", "nonzero"]) == 0
    assert main(["validate", files("p.json", bowtie), files("t.json", both), "--fill-rule", "positive"]) == 1
    assert main(["render", files("p.json", bowtie), files("t.json", both), "--fill-rule", "nonzero",
                 "-o", files("out.svg", "")]) == 0


# ---- many polygons in one file ------------------------------------------------------------------

def feature(geometry, **properties):
    return {"type": "Feature", "properties": properties, "geometry": geometry}


def multipolygon(*triangles):
    return {"type": "MultiPolygon", "coordinates": [[list(t) + [t[0]]] for t in triangles]}


CLOSED = [SQUARE[0] + [SQUARE[0][0]]]
HALVES = ([[0, 0], [2, 0], [2, 2]], [[0, 0], [2, 2], [0, 2]])


def test_feature_collections_as_triangulate_many_writes_them(files, capsys):
    polygons = {"type": "FeatureCollection",
                "features": [feature({"type": "Polygon", "coordinates": CLOSED}) for _ in range(3)]}
    triangles = {"type": "FeatureCollection", "features": [
        feature(multipolygon(*HALVES), status="ok"), feature(multipolygon(HALVES[0]), status="ok"),
        feature(None, status="rejected")]}
    assert main(["validate", files("p.geojson", polygons), files("t.geojson", triangles)]) == 1
    out = capsys.readouterr().out
    assert out.startswith("3 polygons: 1 valid (1 conforming), 1 invalid, 1 without a triangulation")
    assert "polygon 1: INVALID" in out and "gap" in out
    triangles["features"][1] = feature(multipolygon(*HALVES))
    assert main(["validate", files("p.geojson", polygons), files("t.geojson", triangles), "--json"]) == 0
    reports = json.loads(capsys.readouterr().out)
    assert [r and r["valid"] for r in reports] == [True, True, None]


def test_one_file_of_polygons_with_their_triangulations(files, capsys):
    both = [{"polygon": SQUARE, "triangles": [[0, 1, 2], [0, 2, 3]]},
            {"polygon": SQUARE, "triangles": [[0, 2, 1], [0, 2, 3]]},
            {"polygon": SQUARE, "vertices": [[2, 2], [0, 2], [0, 0], [2, 0]], "triangles": [[2, 3, 0], [2, 0, 1]]}]
    assert main(["validate", files("both.json", both)]) == 1
    out = capsys.readouterr().out
    assert out.startswith("3 polygons: 2 valid") and "polygon 1: INVALID" in out and "clockwise" in out
    collection = {"type": "FeatureCollection", "features": [
        feature({"type": "Polygon", "coordinates": CLOSED}, triangles=[[0, 1, 2], [0, 2, 3]]),
        feature({"type": "Polygon", "coordinates": CLOSED})]}
    assert main(["validate", files("c.geojson", collection)]) == 0
    assert capsys.readouterr().out.startswith("2 polygons: 1 valid (1 conforming), 0 invalid, 1 without")


def test_a_list_of_polygons_and_a_list_of_triangulations(files, capsys):
    assert main(["validate", files("p.json", [SQUARE, SQUARE]),
                 files("t.json", [[[0, 1, 2], [0, 2, 3]], [list(t) for t in HALVES]])]) == 0
    assert capsys.readouterr().out.startswith("2 polygons: 2 valid")


@pytest.mark.parametrize("triangles, message", [
    ([[[0, 1, 2], [0, 2, 3]]], "2 polygons but 1 triangulations"),
    ([[[0, 1, 2]], [[0, 1, 7]]], "out of range"),
    ([[[0, 1, 2]], {"type": "MultiPolygon", "coordinates": [[[[0, 0], [1, 0], [0, 1]]]]}], "closed ring"),
])
def test_unusable_many_files_exit_2(files, capsys, triangles, message):
    assert main(["validate", files("p.json", [SQUARE, SQUARE]), files("t.json", triangles)]) == 2
    assert message in capsys.readouterr().err
