"""The validator takes what the triangulator takes and gives: Triangulations, GeoJSON, shapely."""
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from earclip_exact import check_rounded, triangulate, validate
from earclip_exact.cli import main

ROOT = Path(__file__).resolve().parent.parent
PENTAGRAM = [[(0, 10), (6, -8), (-10, 3), (10, 3), (-6, -8)]]   # clockwise, crossing itself
SQUARE_WITH_HOLE = [[[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]], [[1, 1], [2, 1], [2, 2], [1, 1]]]
MULTI = {"type": "MultiPolygon",
         "coordinates": [SQUARE_WITH_HOLE, [[[5, 0], [6, 0], [6, 1], [5, 0]]]]}


class GeoObject:
    """Anything with __geo_interface__ (what shapely, geopandas and others give)."""

    def __init__(self, mapping):
        self.__geo_interface__ = mapping


def exact_area2(corners):
    (ax, ay), (bx, by), (cx, cy) = [(Fraction(x), Fraction(y)) for x, y in corners]
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


@pytest.mark.parametrize("rule", ["evenodd", "nonzero", "positive", "negative", "abs_geq_two"])
def test_a_fill_rule_triangulation_validates_with_its_exact_vertices(rule):
    t = triangulate(PENTAGRAM, fill_rule=rule)
    assert t.fill_rule == rule
    report = validate(PENTAGRAM, t)               # the README's call
    assert report.valid and report.conforming
    same = validate(PENTAGRAM, t.triangles, t.exact_vertices, fill_rule=rule)
    assert same.valid and same.counts() == report.counts()


def test_rounded_crossings_are_judged_as_given():
    t = triangulate(PENTAGRAM, fill_rule="nonzero")
    exact = t.exact_vertices
    assert any((Fraction(float(x)), Fraction(float(y))) != (x, y) for x, y in exact[t.n_input:])
    # crossings rounded to float64 are off the ring edges: against the exact rings the rounded
    # mesh leaves slivers, and validate says so; check_rounded judges the rounded mesh itself
    rounded = validate(PENTAGRAM, t.triangles, t.vertices, fill_rule="nonzero")
    assert not rounded.valid and {"gap", "excess"} & set(rounded.counts())
    assert len(check_rounded(t).moved) > 0


def test_a_triangulation_with_vertices_too_is_refused():
    t = triangulate(SQUARE_WITH_HOLE)
    with pytest.raises(ValueError, match="brings its own vertices"):
        validate(SQUARE_WITH_HOLE, t, t.vertices)


def test_an_explicit_fill_rule_overrides_the_triangulation_s():
    t = triangulate(PENTAGRAM, fill_rule="evenodd")   # centre (w = -2) left empty
    report = validate(PENTAGRAM, t, fill_rule="nonzero")
    assert not report.valid and "gap" in report.counts()


@pytest.mark.parametrize("form", ["dict", "feature", "geo_interface"])
def test_geojson_multipolygons_validate_with_one_outer_ring_per_polygon(form):
    polygon = {"dict": MULTI, "feature": {"type": "Feature", "geometry": MULTI, "properties": {}},
               "geo_interface": GeoObject(MULTI)}[form]
    t = triangulate(polygon)
    report = validate(polygon, t)
    assert report.valid and report.conforming
    assert validate(polygon, t.triangles).valid
    # each triangle counter-clockwise, and the exact area is the region's: 16 - 1/2 + 1/2
    assert all(exact_area2([t.exact_vertices[i] for i in tri]) > 0 for tri in t.triangles.tolist())
    assert sum(exact_area2([t.exact_vertices[i] for i in tri]) for tri in t.triangles.tolist()) == 2 * 16
    # read as plain rings, the second outer ring is a hole outside the first: not this region
    rings = [ring for poly in MULTI["coordinates"] for ring in poly]
    assert not validate(rings, t.triangles).valid


def test_shapely_geometries_validate():
    shapely = pytest.importorskip("shapely")
    polygon = shapely.Polygon(SQUARE_WITH_HOLE[0], [SQUARE_WITH_HOLE[1]])
    multi = shapely.MultiPolygon([polygon, shapely.Polygon([(5, 0), (6, 0), (6, 1)])])
    for geometry in (polygon, multi):
        t = triangulate(geometry)
        assert validate(geometry, t).valid and validate(geometry, t.triangles).valid


def test_the_cli_validates_and_renders_multipolygons(tmp_path, capsys):
    (tmp_path / "multi.json").write_text(json.dumps(MULTI))
    assert main(["triangulate", str(tmp_path / "multi.json"), "-o", str(tmp_path / "t.json")]) == 0
    assert main(["validate", str(tmp_path / "multi.json"), str(tmp_path / "t.json")]) == 0
    assert capsys.readouterr().out.startswith("VALID, conforming")
    assert main(["render", str(tmp_path / "multi.json"), str(tmp_path / "t.json"),
                 "-o", str(tmp_path / "m.svg")]) == 0
    svg = (tmp_path / "m.svg").read_text()
    assert "valid, conforming" in svg and svg.count("stroke-dasharray") == 1  # one hole, two outers


def test_the_cli_reads_the_fill_rule_from_the_triangulation_file(tmp_path, capsys):
    (tmp_path / "star.json").write_text(json.dumps(PENTAGRAM))
    assert main(["triangulate", str(tmp_path / "star.json"), "--fill-rule", "evenodd",
                 "-o", str(tmp_path / "t.json"), "--svg", str(tmp_path / "t.svg")]) == 0
    assert json.loads((tmp_path / "t.json").read_text())["fill_rule"] == "evenodd"
    assert ">valid, conforming<" in (tmp_path / "t.svg").read_text()
    assert main(["validate", str(tmp_path / "star.json"), str(tmp_path / "t.json")]) == 0
    assert capsys.readouterr().out.startswith("VALID, conforming")
    assert main(["validate", str(tmp_path / "star.json"), str(tmp_path / "t.json"),
                 "--fill-rule", "nonzero"]) == 1


def test_the_cli_validates_a_multipolygon_in_a_real_process(tmp_path):
    (tmp_path / "multi.json").write_text(json.dumps(MULTI))
    run = [sys.executable, "-m", "earclip_exact"]
    done = subprocess.run(run + ["triangulate", "multi.json", "-o", "t.json"], cwd=tmp_path,
                          capture_output=True, text=True, env={"PYTHONPATH": str(ROOT)}, timeout=300)
    assert done.returncode == 0, done.stderr
    done = subprocess.run(run + ["validate", "multi.json", "t.json"], cwd=tmp_path,
                          capture_output=True, text=True, env={"PYTHONPATH": str(ROOT)}, timeout=300)
    assert done.returncode == 0 and done.stdout.startswith("VALID, conforming"), done.stderr
