"""Dask: triangulate a Dask (geo)dataframe partition by partition, on any Dask scheduler.

What it owns: ``triangulate(frame, ...)``, a lazy frame whose partitions are
``earclip_exact.geo.triangulate`` of the input's partitions (same index, CRS, columns, plus the
status and error columns), so a worker holds one partition and its triangles at a time; and
``connect``, the client for a scheduler address or a local cluster of worker processes. With
dask-geopandas the frame is a dask-geopandas GeoDataFrame; without it, a plain Dask DataFrame
whose partitions are geopandas frames (a partition that is a plain pandas DataFrame with a
WKB or shapely ``geometry`` column is read as one). Optional: needs the ``[dask]`` extra.

May import: ``earclip_exact.geo``, dask, distributed, geopandas, dask-geopandas.
"""
import contextlib

from . import geo
from .errors import InputError


def triangulate(frame, *, fill_rule=None, refine=False, method=None, threads=None,
                geometry_collection=False, keep_columns=True, geometry="geometry"):
    """The triangles of every geometry of a Dask (geo)dataframe or GeoSeries, lazily.

    Parameters
    ----------
    frame : dask_geopandas.GeoDataFrame, dask_geopandas.GeoSeries or dask.dataframe.DataFrame
        The polygons; a plain Dask DataFrame holds geopandas partitions, or pandas partitions
        with a ``geometry`` column (name it with ``geometry=``) of WKB bytes or shapely objects.
    fill_rule, refine, method, threads, geometry_collection, keep_columns
        As for ``earclip_exact.geo.triangulate``; ``threads`` is per partition task.

    Returns
    -------
    dask frame
        Lazy; ``.compute()``, ``.to_parquet(...)`` or ``.partitions[i]`` run it on the current
        scheduler (the threaded one, processes, or a ``distributed`` cluster).

    Examples
    --------
    >>> import dask_geopandas, geopandas, shapely
    >>> frame = geopandas.GeoDataFrame(geometry=[shapely.box(0, 0, 1, 1), None] * 3, crs=3857)
    >>> lazy = triangulate(dask_geopandas.from_geopandas(frame, npartitions=2))
    >>> lazy.npartitions, lazy.compute()["status"].tolist()
    (2, ['ok', 'missing', 'ok', 'missing', 'ok', 'missing'])
    """
    options = dict(fill_rule=fill_rule, refine=refine, method=method, threads=threads,
                   geometry_collection=geometry_collection, keep_columns=keep_columns,
                   geometry=geometry)
    if not hasattr(frame, "map_partitions") or not hasattr(frame, "_meta"):
        raise InputError(f"expected a Dask dataframe or series, got {type(frame).__name__}")
    meta = triangulate_partition(frame._meta, **options)
    return frame.map_partitions(triangulate_partition, meta=meta, **options)


def triangulate_partition(part, *, geometry="geometry", **options):
    """One partition: ``geo.triangulate`` after reading a plain pandas partition as geopandas."""
    return geo.triangulate(as_geopandas(part, geometry), **options)


def as_geopandas(part, geometry="geometry"):
    """A geopandas frame or series as it is; a pandas frame with a WKB/shapely column as one."""
    import geopandas
    import pandas as pd
    if isinstance(part, (geopandas.GeoDataFrame, geopandas.GeoSeries)):
        return part
    if isinstance(part, pd.DataFrame) and geometry in part.columns:
        column = part[geometry]
        values = column.values
        if len(values) and any(isinstance(v, (bytes, bytearray, memoryview)) for v in values[:16]):
            series = geopandas.GeoSeries.from_wkb(values, index=part.index)
        else:
            series = geopandas.GeoSeries(values, index=part.index)
        return geopandas.GeoDataFrame(part.drop(columns=[geometry]).assign(**{geometry: series}),
                                      geometry=geometry)
    raise InputError(f"a partition of type {type(part).__name__} has no geometry column "
                     f"{geometry!r}")


@contextlib.contextmanager
def connect(scheduler=None, workers=None, threads_per_worker=1):
    """A ``distributed.Client`` to ``scheduler`` (an address), else to a new local cluster.

    A context manager. The local cluster has ``workers`` worker processes (default 1) on the
    loopback interface and is stopped on leaving; a cluster given by address is left running.
    """
    from distributed import Client, LocalCluster
    if scheduler:
        with Client(scheduler) as client:
            yield client
        return
    with LocalCluster(n_workers=workers or 1, threads_per_worker=threads_per_worker,
                      processes=True, host="127.0.0.1", dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        yield client
