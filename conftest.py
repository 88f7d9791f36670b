"""Doctests of the optional integrations are collected only where their extras are installed."""
import importlib.util


def _missing(*modules):
    return any(importlib.util.find_spec(m) is None for m in modules)


collect_ignore = []
if _missing("shapely", "geopandas", "pyarrow"):
    collect_ignore.append("earclip_exact/geo.py")
if _missing("dask", "distributed", "dask_geopandas", "geopandas"):
    collect_ignore.append("earclip_exact/dask.py")
