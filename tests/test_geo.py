"""earclip_exact.geo: the triangles of a GeoSeries / GeoDataFrame keep its index, CRS and columns."""
import numpy as np
import pytest

geopandas = pytest.importorskip("geopandas")
shapely = pytest.importorskip("shapely")
pandas = pytest.importorskip("pandas")

from earclip_exact import geo  # noqa: E402
from earclip_exact.batch import triangulate_many  # noqa: E402
from earclip_exact.errors import InputError  # noqa: E402
from fuzz.city import city_geometries  # noqa: E402


def city_frame(count=40, seed=2):
    geometries = city_geometries(count, seed=seed, invalid=0.1)
    geometries[3] = None
    geometries[5] = shapely.Point(0, 0)
    geometries[8] = shapely.Polygon([(0, 0), (2, 2), (2, 0), (0, 2)])  # a bow-tie
    return geopandas.GeoDataFrame({"id": np.arange(count) * 7, "name": [f"b{i}" for i in range(count)]},
                                  geometry=geometries, index=np.arange(count)[::-1] + 100,
                                  crs="EPSG:25832")


def test_frame_keeps_index_crs_and_columns():
    frame = city_frame()
    out = geo.triangulate(frame)
    assert out.index.equals(frame.index) and out.crs == frame.crs
    assert out["id"].tolist() == frame["id"].tolist() and out["name"].tolist() == frame["name"].tolist()
    batch = triangulate_many(np.asarray(frame.geometry.values, dtype=object))
    names = {0: "ok", 1: "rejected", 2: "input_error", 3: "missing"}
    assert out["status"].tolist() == [names[s] for s in batch.status.tolist()]
    assert out.loc[frame.index[3], "status"] == "missing"
    assert out.loc[frame.index[5], "status"] == "input_error"
    assert "rejected" in out["status"].tolist()
    for i, (got, want) in enumerate(zip(out.geometry.values, batch.to_shapely())):
        assert (got is None and want is None) or shapely.equals_exact(got, want, tolerance=0)
        assert pandas.isna(out["error"].iloc[i]) == (i not in batch.errors)
    rejected = out[out["status"] == "rejected"]
    assert all("winding number" in message for message in rejected["error"])


def test_series_and_collections():
    frame = city_frame(12)
    out = geo.triangulate(frame.geometry, geometry_collection=True, threads=2)
    assert list(out.columns) == ["status", "error", "geometry"] and out.index.equals(frame.index)
    kinds = {g.geom_type for g in out.geometry if g is not None}
    assert kinds == {"GeometryCollection"}
    only = geo.triangulate(frame, keep_columns=False)
    assert list(only.columns) == ["status", "error", "geometry"]


def test_refuses_what_it_cannot_use():
    frame = city_frame(12).assign(status=1)
    with pytest.raises(InputError):
        geo.triangulate(frame)
    assert geo.triangulate(frame, status_column="earclip_status")["earclip_status"].iloc[0] == "ok"
    with pytest.raises(InputError):
        geo.triangulate([shapely.box(0, 0, 1, 1)])
