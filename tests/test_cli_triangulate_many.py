"""``earclip-exact triangulate-many``: files in, files out, identical to triangulate_many.

The expected values come from ``triangulate_many`` (itself tested against per-polygon
``triangulate``) on the same polygons; the files are read back with geopandas / json / numpy.
"""
import io
import json

import numpy as np
import pytest

geopandas = pytest.importorskip("geopandas")
shapely = pytest.importorskip("shapely")
pytest.importorskip("pyarrow")

from earclip_exact.batch import triangulate_many  # noqa: E402
from earclip_exact.cli import main  # noqa: E402
from fuzz.city import city_geometries  # noqa: E402

BOW_TIE = shapely.Polygon([(0, 0), (2, 2), (2, 0), (0, 2)])


def city_frame(count=90):
    geometries = city_geometries(count, seed=4, invalid=0.0)
    geometries[2] = None
    geometries[6] = BOW_TIE
    geometries[9] = shapely.LineString([(0, 0), (1, 1)])
    return geopandas.GeoDataFrame({"id": np.arange(count), "kind": ["house"] * count},
                                  geometry=geometries, crs="EPSG:25832")


def expected_wkb(frame):
    batch = triangulate_many(np.asarray(frame.geometry.values, dtype=object))
    return batch, shapely.to_wkb(batch.to_shapely())


def test_geoparquet_to_geoparquet(tmp_path, capsys):
    frame = city_frame()
    frame.to_parquet(tmp_path / "in.parquet", row_group_size=25)
    code = main(["triangulate-many", str(tmp_path / "in.parquet"), str(tmp_path / "out.parquet"),
                 "--chunk-size", "20", "--threads", "2"])
    assert code == 0  # with a rejected polygon and an input error among them
    out = geopandas.read_parquet(tmp_path / "out.parquet")
    batch, wkb = expected_wkb(frame)
    assert out.crs == frame.crs and out["id"].tolist() == frame["id"].tolist()
    assert out["kind"].tolist() == frame["kind"].tolist()
    assert shapely.to_wkb(out.geometry.values).tolist() == wkb.tolist()
    names = ["ok", "rejected", "input_error", "missing"]
    assert out["status"].tolist() == [names[s] for s in batch.status]
    assert out.loc[6, "status"] == "rejected" and "winding number" in out.loc[6, "error"]
    summary = capsys.readouterr().err
    assert "90 polygons: 87 triangulated, 1 rejected, 1 input errors, 1 missing" in summary


def test_geojson_to_geojson_lines_exact_coordinates(tmp_path):
    frame = city_frame(30)
    (tmp_path / "in.geojson").write_text(frame.to_json(na="null"))
    assert main(["triangulate-many", str(tmp_path / "in.geojson"), str(tmp_path / "out.geojsonl"),
                 "--no-progress"]) == 0
    features = [json.loads(line) for line in (tmp_path / "out.geojsonl").read_text().splitlines()]
    document = json.loads((tmp_path / "in.geojson").read_text())
    batch = triangulate_many([f["geometry"] for f in document["features"]])
    assert len(features) == 30
    for i, feature in enumerate(features):
        assert feature["properties"]["kind"] == "house"
        if batch.status[i] != 0:
            assert feature["geometry"] is None
            continue
        t = batch[i]
        corners = [[list(map(float, t.vertices[k])) for k in [*tri, tri[0]]] for tri in t.triangles]
        assert feature["geometry"]["coordinates"] == [[ring] for ring in corners]


def test_geojson_lines_from_stdin_to_npz(tmp_path, monkeypatch):
    frame = city_frame(25)
    lines = [json.dumps(f) for f in json.loads(frame.to_json(na="null"))["features"]]
    monkeypatch.setattr("sys.stdin", io.StringIO("\n".join(lines) + "\n"))
    assert main(["triangulate-many", "-", str(tmp_path / "out.npz"), "--chunk-size", "7"]) == 0
    arrays = np.load(tmp_path / "out.npz")
    batch = triangulate_many([json.loads(line)["geometry"] for line in lines])
    for name in ("vertices", "triangles", "vertex_offsets", "triangle_offsets", "n_input", "status"):
        assert np.array_equal(arrays[name], getattr(batch, name)), name
    assert [bool(m) for m in arrays["error"]] == [i in batch.errors for i in range(25)]


@pytest.mark.parametrize("argv, message", [
    (["IN.geojson", "OUT.csv"], "unknown output format"),
    (["missing.geojson", "OUT.parquet"], "no such file"),
    (["IN.geojson", "OUT.parquet", "--threads", "0"], "--threads must be at least 1"),
    (["IN.geojson", "OUT.parquet", "--status-column", "kind"], "already has a column 'kind'"),
    (["BAD.geojson", "OUT.parquet"], "not JSON"),
    (["IN.txt", "OUT.parquet"], "unknown input format"),
])
def test_unusable_input_exits_2(tmp_path, monkeypatch, capsys, argv, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "IN.geojson").write_text(city_frame(12).to_json(na="null"))
    (tmp_path / "IN.txt").write_text("x")
    (tmp_path / "BAD.geojson").write_text("{not json")
    assert main(["triangulate-many", *argv]) == 2
    assert message in capsys.readouterr().err
