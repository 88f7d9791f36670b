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
