"""earcut's flat API, the mapbox_earcut form, 3-D planar input, and the CLI's triangulate/demo."""
import json
from fractions import Fraction

import numpy as np
import pytest

from earclip_exact import earcut, triangulate, triangulate_float64
from earclip_exact.cli import main
from earclip_exact.errors import InputError
from oracle import signed_area2

SQUARE_WITH_HOLE = [0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 2, 1, 2, 2]


def test_earcut_flat_matches_triangulate():
    flat = earcut(SQUARE_WITH_HOLE, holes=[4])
    rings = [[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (2, 1), (2, 2)]]
    assert flat == triangulate(rings).flat()
    points = [(SQUARE_WITH_HOLE[2 * i], SQUARE_WITH_HOLE[2 * i + 1]) for i in range(7)]
    area = sum(signed_area2([points[i] for i in flat[k:k + 3]]) for k in range(0, len(flat), 3))
    assert area == 2 * (16 - Fraction(1, 2))


def test_earcut_extra_dimensions_and_bad_holes():
    flat3 = [0, 0, 5, 4, 0, 5, 4, 4, 5, 0, 4, 5]  # a square in the plane z = 5
    assert len(earcut(flat3, dim=3)) == 6
    with pytest.raises(InputError):
        earcut([0, 0, 1, 0, 1], dim=2)
    with pytest.raises(InputError):
        earcut(SQUARE_WITH_HOLE, holes=[9])
    with pytest.raises(InputError):
        earcut(SQUARE_WITH_HOLE, dim=1)


def test_planar_3d_polygon_is_projected_exactly():
    # A square standing upright in the plane x = 1: projecting to (x, y) would give zero area.
    flat = [1, 0, 0, 1, 3, 0, 1, 3, 3, 1, 0, 3]
    tri = earcut(flat, dim=3)
    assert len(tri) == 6
    pts = [(flat[3 * i + 1], flat[3 * i + 2]) for i in range(4)]  # the (y, z) plane
    assert sum(abs(signed_area2([pts[i] for i in tri[k:k + 3]])) for k in (0, 3)) == 2 * 9


def test_triangulate_float64_form():
    vertices = np.array([[0, 0], [4, 0], [4, 4], [0, 4], [1, 1], [2, 1], [2, 2]], dtype=np.float64)
    flat = triangulate_float64(vertices, np.array([4, 7]))
    assert flat.dtype == np.uint32 and len(flat) == 21
    with pytest.raises(InputError):
        triangulate_float64(vertices, [3, 9])
    with pytest.raises(InputError):
        triangulate_float64(vertices.reshape(-1), [7])


def test_cli_triangulate_roundtrip(tmp_path):
    polygon = tmp_path / "p.json"
    polygon.write_text(json.dumps([[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1], [2, 1], [2, 2]]]))
    out = tmp_path / "t.json"
    assert main(["triangulate", str(polygon), "-o", str(out)]) == 0
    document = json.loads(out.read_text())
    assert len(document["triangles"]) == 7 and len(document["vertices"]) == 7
    assert main(["validate", str(polygon), str(out)]) == 0


def test_cli_rejects_and_reports(tmp_path, capsys):
    bowtie = tmp_path / "bowtie.json"
    bowtie.write_text(json.dumps([[[0, 0], [2, 2], [2, 0], [0, 2]]]))
    assert main(["triangulate", str(bowtie)]) == 1
    assert "winding number" in capsys.readouterr().err
    broken = tmp_path / "broken.json"
    broken.write_text("[[[0, 0], [1, ")
    assert main(["triangulate", str(broken)]) == 2
    assert main(["triangulate", str(tmp_path / "missing.json")]) == 2
    nan = tmp_path / "nan.json"
    nan.write_text('[[[0, 0], [1, 0], [NaN, 1]]]')
    assert main(["triangulate", str(nan)]) == 2
    assert main(["no-such-command"]) == 2
    assert main([]) == 2


def test_cli_geojson_and_svg(tmp_path):
    geo = tmp_path / "g.json"
    geo.write_text(json.dumps({"type": "Feature", "geometry": {
        "type": "Polygon", "coordinates": [[[0, 0], [3, 0], [3, 3], [0, 3], [0, 0]]]}}))
    svg = tmp_path / "g.svg"
    assert main(["triangulate", str(geo), "-o", str(tmp_path / "o.json"), "--svg", str(svg)]) == 0
    assert svg.read_text().lstrip().startswith("<")


def test_cli_demo(tmp_path, capsys):
    svg = tmp_path / "demo.svg"
    assert main(["demo", "-o", str(svg)]) == 0
    text = capsys.readouterr().out
    assert "32640 clockwise, 256 collinear, 32640 counter-clockwise" in text
    assert "valid=True" in text
    assert svg.exists()
