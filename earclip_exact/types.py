"""Type aliases of the public API, for annotations (``mypy --strict`` checks the public surface).

Nothing here runs at call time: the functions check their input themselves and raise InputError.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from fractions import Fraction
from typing import Any, Literal, Protocol, Union

import numpy as np
import numpy.typing as npt

__all__ = ["Coordinate", "Point", "Ring", "Rings", "PolygonLike", "FillRule", "Method",
           "SupportsGeoInterface"]

Coordinate = Union[float, int, Fraction, np.floating[Any], np.integer[Any]]
"""A finite real: float, int, Fraction or a numpy scalar (NaN and infinity are refused)."""

Point = Sequence[Coordinate]
"""``(x, y)``; earcut's 3-D forms take ``(x, y, z)``."""

Ring = Union[Sequence[Point], npt.NDArray[Any]]
"""A ring: a sequence of points or an (n, 2) array; the closing point may be repeated."""

Rings = Sequence[Ring]
"""The outer ring first, then the holes."""

FillRule = Literal["evenodd", "nonzero", "positive", "negative", "abs_geq_two"]
Method = Literal["auto", "monotone", "earclip"]


class SupportsGeoInterface(Protocol):
    """A shapely geometry, or anything else with ``__geo_interface__`` (a Polygon or MultiPolygon)."""

    @property
    def __geo_interface__(self) -> Mapping[str, Any]: ...


PolygonLike = Union[Rings, Mapping[str, Any], SupportsGeoInterface]
"""What ``triangulate`` reads: rings, a GeoJSON Polygon/MultiPolygon mapping, or a geometry."""
