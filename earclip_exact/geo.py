"""GeoPandas in, GeoPandas out: the triangles of every geometry of a GeoSeries or GeoDataFrame.

What it owns: one function, ``triangulate``, which runs ``triangulate_many`` on a frame's
geometries and returns a GeoDataFrame with the same index and CRS, the triangles of each polygon
as a MultiPolygon (or a GeometryCollection), and a status and an error column. Optional: needs
the ``[geo]`` extra (shapely, geopandas, pyarrow).

May import: the public batch API, numpy, pandas, geopandas, shapely.
"""
from .batch import triangulate_many
from .errors import InputError


def triangulate(data, *, fill_rule=None, refine=False, method=None, threads=None,
                geometry_collection=False, keep_columns=True, status_column="status",
                error_column="error"):
    """Triangulate every geometry of a GeoSeries or GeoDataFrame.

    Parameters
    ----------
    data : geopandas.GeoSeries or geopandas.GeoDataFrame
        Polygons and MultiPolygons; None and empty geometries are ``missing``, other geometry
        types ``input_error``.
    fill_rule, refine, method, threads
        As for ``triangulate_many``.
    geometry_collection : bool
        Triangles as a GeometryCollection of Polygons instead of a MultiPolygon.
    keep_columns : bool
        For a GeoDataFrame, keep its other columns (default); else only the new ones.
    status_column, error_column : str
        Names of the two new columns: the status (``"ok"``, ``"rejected"``, ``"input_error"``,
        ``"missing"``) and the error message (missing, NaN, where there is none); both of
        pandas' string dtype, so that they go to Parquet as strings.

    Returns
    -------
    geopandas.GeoDataFrame
        The same index and CRS; the geometry column (same name as the input's) holds the
        triangles, None where there are none to give.

    Examples
    --------
    >>> import geopandas, shapely
    >>> frame = geopandas.GeoDataFrame(
    ...     {"name": ["square", "bow-tie", "none"]},
    ...     geometry=[shapely.box(0, 0, 2, 2), shapely.Polygon([(0, 0), (2, 2), (2, 0), (0, 2)]), None],
    ...     index=[10, 20, 30], crs="EPSG:3857")
    >>> out = triangulate(frame)
    >>> out[["name", "status"]].values.tolist(), out.crs.to_epsg(), out.index.tolist()
    ([['square', 'ok'], ['bow-tie', 'rejected'], ['none', 'missing']], 3857, [10, 20, 30])
    >>> len(out.geometry[10].geoms)
    2
    """
    import geopandas
    import numpy as np
    import pandas as pd
    if isinstance(data, geopandas.GeoDataFrame):
        series = data.geometry
        name = data.geometry.name
    elif isinstance(data, geopandas.GeoSeries):
        series, name = data, (data.name if isinstance(data.name, str) else "geometry")
    else:
        raise InputError(f"expected a GeoSeries or GeoDataFrame, got {type(data).__name__}")
    batch = triangulate_many(np.asarray(series.values, dtype=object), fill_rule=fill_rule,
                             refine=refine, method=method, threads=threads)
    status = np.array(batch.status_labels(), dtype=object)
    errors = np.array(batch.error_messages(), dtype=object)
    columns = {}
    if isinstance(data, geopandas.GeoDataFrame) and keep_columns:
        for column in (status_column, error_column):
            if column in data.columns and column != name:
                raise InputError(f"the frame already has a column {column!r}; choose another "
                                 f"name with status_column= / error_column=")
        columns = {c: data[c] for c in data.columns if c != name}
    columns[status_column] = pd.Series(status, index=series.index, dtype="str")
    columns[error_column] = pd.Series(errors, index=series.index, dtype="str")  # NaN: no error
    geometry = geopandas.GeoSeries(batch.to_shapely(geometry_collection), index=series.index,
                                   crs=series.crs, name=name)
    columns[name] = geometry
    return geopandas.GeoDataFrame(columns, index=series.index, geometry=name, crs=series.crs)
