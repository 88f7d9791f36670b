"""earclip_exact.dask on a real local ``distributed`` cluster (two worker processes on 127.0.0.1).

Results are compared with ``triangulate_many`` on the whole frame, so they must be identical
whatever the partitioning, the scheduler and the worker that ran each partition.
"""
import os
from pathlib import Path

import numpy as np
import pytest

dask = pytest.importorskip("dask")
dd = pytest.importorskip("dask.dataframe")
distributed = pytest.importorskip("distributed")
geopandas = pytest.importorskip("geopandas")
shapely = pytest.importorskip("shapely")
pandas = pytest.importorskip("pandas")

from earclip_exact import dask as earclip_dask  # noqa: E402
from earclip_exact import geo  # noqa: E402
from fuzz.city import city_geometries  # noqa: E402


TESTS = str(Path(__file__).parent)


@pytest.fixture(scope="module")
def cluster():
    # The workers (and the fuzz targets they start) can import the test helpers.
    saved = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join([TESTS] + ([saved] if saved else []))
    try:
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                      host="127.0.0.1", dashboard_address=":0") as local:
            yield local
    finally:
        if saved is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = saved


def city_frame(count=120):
    geometries = city_geometries(count, seed=9, invalid=0.05)
    geometries[7] = None
    geometries[11] = shapely.Polygon([(0, 0), (2, 2), (2, 0), (0, 2)])  # a bow-tie
    return geopandas.GeoDataFrame({"id": np.arange(count)}, geometry=geometries,
                                  index=np.arange(count) * 3, crs="EPSG:25832")


def assert_same_frame(got, want):
    got = got.sort_index()
    assert got.index.equals(want.index) and got.crs == want.crs
    assert list(got.columns) == list(want.columns)
    assert got["status"].tolist() == want["status"].tolist()
    assert got["error"].fillna("").tolist() == want["error"].fillna("").tolist()
    assert got["id"].tolist() == want["id"].tolist()
    for a, b in zip(got.geometry.values, want.geometry.values):
        assert (a is None and b is None) or shapely.equals_exact(a, b, tolerance=0)


def test_dask_geopandas_on_a_cluster(cluster):
    dask_geopandas = pytest.importorskip("dask_geopandas")
    frame = city_frame()
    want = geo.triangulate(frame)
    lazy = earclip_dask.triangulate(dask_geopandas.from_geopandas(frame, npartitions=4))
    assert lazy.npartitions == 4
    with distributed.Client(cluster) as client:
        got = client.compute(lazy).result()
        assert len(client.scheduler_info()["workers"]) == 2
    assert_same_frame(got, want)
    assert set(got["status"]) == {"ok", "rejected", "missing"}


def test_plain_dask_frames_by_scheduler_address(cluster, tmp_path):
    """No dask-geopandas: pandas partitions with WKB geometry, as dask.dataframe.read_parquet gives."""
    frame = city_frame(60)
    want = geo.triangulate(frame)
    plain = pandas.DataFrame({"id": frame["id"], "geometry": shapely.to_wkb(frame.geometry.values)})
    with dask.config.set({"dataframe.convert-string": False}):  # keep WKB as bytes
        plain = dd.from_pandas(plain, npartitions=3)
    lazy = earclip_dask.triangulate(plain)
    with earclip_dask.connect(cluster.scheduler_address) as client:
        got = client.compute(lazy).result()
    got = geopandas.GeoDataFrame(got, geometry="geometry").set_crs(frame.crs)
    assert_same_frame(got, want)


def test_geoparquet_round_trip(cluster, tmp_path):
    dask_geopandas = pytest.importorskip("dask_geopandas")
    frame = city_frame(80)
    frame.to_parquet(tmp_path / "in.parquet", row_group_size=20)
    lazy = earclip_dask.triangulate(dask_geopandas.read_parquet(tmp_path / "in.parquet"))
    with distributed.Client(cluster):
        lazy.to_parquet(tmp_path / "out")
    got = geopandas.read_parquet(tmp_path / "out")
    assert_same_frame(got, geo.triangulate(frame))


@pytest.mark.parametrize("where", ["scheduler", "workers"])
def test_cli_on_dask_writes_what_it_writes_locally(cluster, tmp_path, where):
    from earclip_exact.cli import main
    frame = city_frame(70).rename(columns={"id": "building"})
    frame.to_parquet(tmp_path / "in.parquet")
    assert main(["triangulate-many", str(tmp_path / "in.parquet"), str(tmp_path / "local.parquet"),
                 "--no-progress"]) == 0
    on_dask = (["--scheduler", cluster.scheduler_address] if where == "scheduler"
               else ["--workers", "1"])
    assert main(["triangulate-many", str(tmp_path / "in.parquet"), str(tmp_path / "dask.parquet"),
                 "--chunk-size", "9", "--no-progress", *on_dask]) == 0
    local = geopandas.read_parquet(tmp_path / "local.parquet")
    remote = geopandas.read_parquet(tmp_path / "dask.parquet")
    assert local.to_wkb().equals(remote.to_wkb()) and local.crs == remote.crs
    assert "rejected" in set(remote["status"])


def test_fuzz_shards_on_the_cluster(cluster, tmp_path):
    from fuzz.campaign import replay
    from fuzz.parallel import run_parallel
    tally = run_parallel("fuzz_broken_target:drop_last", ["simple"], seconds=3, seed=5,
                         out_dir=str(tmp_path), scheduler=cluster.scheduler_address, per_kind=1,
                         shrink_seconds=2, timeout=20, progress=None)
    assert tally.cases > 0 and "gap" in tally.by_kind and tally.saved
    assert all(kinds for _, _, kinds in replay(str(tmp_path), timeout=20))
