"""Reading polygon input into exact coordinates: shapes, numbers and roles, checked before any geometry.

A polygon is a list of rings (the first the outer boundary, the rest holes), a GeoJSON Polygon or
MultiPolygon mapping, or any object with ``__geo_interface__``. Every coordinate must be a finite
real; it is kept as the exact Python number it is (float, int or Fraction), never rounded.

The number domain (the same in the validator, the renderer and the CLI): a coordinate is any
finite real whose nearest float64 is finite, that is of magnitude below 2**1024 - 2**970 (the
float64 range; every float qualifies). Larger ones (``10**400``) raise InputError naming the
ring and vertex, so that ``Triangulation.vertices`` never holds an infinity.
"""
import math
import numbers
from fractions import Fraction

import numpy as np

from ..errors import InputError


class PolygonInput:
    """Rings as flat coordinate lists, with the role of each ring.

    Attributes
    ----------
    xs, ys : list
        Coordinates of every input vertex, in input order (closing points and duplicates kept).
    ring_starts : list of int
        Index of each ring's first vertex in ``xs``; ``ring_starts[-1]`` is the vertex count.
    is_outer : list of bool
        For each ring, True when it is the outer boundary of its polygon.
    """

    def __init__(self, xs, ys, ring_starts, is_outer, xy=None):
        self._xs = xs
        self._ys = ys
        self._xy = xy  # (n, 2) float64 when every coordinate came as a float: xs, ys made lazily
        self.ring_starts = ring_starts
        self.is_outer = is_outer

    @property
    def xs(self):
        if self._xs is None:
            self._xs = self._xy[:, 0].tolist()
        return self._xs

    @property
    def ys(self):
        if self._ys is None:
            self._ys = self._xy[:, 1].tolist()
        return self._ys

    def float_xy(self):
        """The (n, 2) float64 coordinates when every one is a float in the core's safe domain
        (0 or magnitude in [2^-200, 2^200]); None when the exact path is needed."""
        from .core import float_points, in_safe_domain
        if self._xy is not None:
            return self._xy if in_safe_domain(self._xy) else None
        return float_points(self.xs, self.ys)

    def exact_float_xy(self):
        """The (n, 2) float64 coordinates when every coordinate is a float (so the array is exact),
        else None."""
        if self._xy is not None:
            return self._xy
        if all(type(v) is float for v in self.xs) and all(type(v) is float for v in self.ys):
            return np.ascontiguousarray(np.array([self.xs, self.ys], dtype=np.float64).T.reshape(-1, 2))
        return None

    @property
    def ring_count(self):
        return len(self.ring_starts) - 1

    def ring_range(self, ring):
        return range(self.ring_starts[ring], self.ring_starts[ring + 1])


_FLOAT_INT = 2 ** 53  # integers up to this magnitude are exact floats, and floats are fastest


def _check_number(value, where):
    """Return value as an exact Python number (float, int or Fraction), or raise InputError."""
    kind = type(value)
    if kind is float:
        if math.isfinite(value):
            return value
        raise InputError(f"coordinate {value!r} is not finite (NaN or infinite)", where)
    if kind is int:
        return float(value) if -_FLOAT_INT <= value <= _FLOAT_INT else _in_float_range(value, where)
    if kind is bool or isinstance(value, np.bool_) or not isinstance(value, numbers.Real):
        raise InputError(f"coordinate {value!r} is not a real number", where)
    if isinstance(value, numbers.Integral):
        return _check_number(int(value), where)
    if isinstance(value, float):
        return _check_number(float(value), where)
    if isinstance(value, Fraction):
        return _in_float_range(value, where)
    try:
        numerator, denominator = value.as_integer_ratio()
    except (AttributeError, OverflowError, ValueError):
        raise InputError(f"coordinate {value!r} is not a finite real number", where) from None
    return _in_float_range(Fraction(int(numerator), int(denominator)), where)


def _in_float_range(value, where):
    """Return the exact value when its nearest float64 is finite; InputError otherwise."""
    try:
        float(value)
    except OverflowError:
        raise InputError(f"coordinate {_magnitude(value)} is beyond the float64 range (magnitude "
                         "2**1024 or more after rounding); scale the input by a power of two, which "
                         "is exact", where) from None
    return value


def _magnitude(value):
    """A short text for an exact number too large for a float: its sign and power of ten."""
    value = Fraction(value)
    digits = len(str(abs(value.numerator) // value.denominator))
    return f"{'-' if value < 0 else ''}~1e{digits - 1}"


def _ring_from_array(array, where, dims):
    """Coordinates of a ring given as a numpy array of shape (n, 2) (or (n, >=2) with dims='geojson')."""
    if array.ndim != 2 or (array.shape[1] != 2 and not (dims == "geojson" and array.shape[1] >= 2)):
        if array.size == 0:
            return [], []
        raise InputError(f"a ring must have shape (n, 2), got {array.shape}", where)
    if array.dtype.kind == "f" and array.dtype.itemsize <= 8:
        values = array[:, :2].astype(np.float64)
        bad = ~np.isfinite(values).all(axis=1)
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise InputError(f"a coordinate is not finite: {array[row].tolist()}", f"{where}, vertex {row}")
        return values
    if array.dtype.kind in "iu":
        return ([_check_number(v, where) for v in array[:, 0].tolist()],
                [_check_number(v, where) for v in array[:, 1].tolist()])
    if array.dtype.kind not in "Of":
        raise InputError(f"ring coordinates have dtype {array.dtype}; expected real numbers", where)
    xs, ys = [], []
    for i, row in enumerate(array):
        xs.append(_check_number(row[0], f"{where}, vertex {i}"))
        ys.append(_check_number(row[1], f"{where}, vertex {i}"))
    return xs, ys


def _ring_from_sequence(ring, where, dims):
    """Coordinates of a ring given as a sequence of (x, y) pairs."""
    xs, ys = [], []
    for i, point in enumerate(ring):
        if isinstance(point, (str, bytes)) or not hasattr(point, "__len__"):
            raise InputError(f"a vertex must be a pair (x, y), got {point!r}", f"{where}, vertex {i}")
        if len(point) != 2 and not (dims == "geojson" and len(point) >= 2):
            raise InputError(f"a vertex must have 2 coordinates, got {len(point)}: {list(point)!r}",
                             f"{where}, vertex {i}")
        xs.append(_check_number(point[0], f"{where}, vertex {i}"))
        ys.append(_check_number(point[1], f"{where}, vertex {i}"))
    return xs, ys


_PAIR_TYPES = {list, tuple}
_PLAIN = {float, int}


def _is_plain_float_ring(ring):
    """True when every vertex is a list or tuple of two Python floats or ints that a float64 holds
    exactly (|v| <= 2^53): then one numpy conversion reads the ring exactly. The type checks run
    as C-level maps (set(map(type, ...))), not a Python loop per coordinate."""
    if not set(map(type, ring)) <= _PAIR_TYPES or set(map(len, ring)) != {2}:
        return False
    flat = [v for p in ring for v in p]
    kinds = set(map(type, flat))
    if kinds == {float}:
        return True
    if not kinds <= _PLAIN:
        return False
    return all(-_FLOAT_INT <= v <= _FLOAT_INT for v in flat if type(v) is int)


def _read_ring(ring, where, dims):
    if isinstance(ring, np.ndarray):
        return _ring_from_array(ring, where, dims)
    if isinstance(ring, (str, bytes, dict, set, frozenset)) or not hasattr(ring, "__iter__"):
        raise InputError(f"a ring must be a sequence of (x, y) points, got {type(ring).__name__}", where)
    ring = list(ring)
    if ring and _is_plain_float_ring(ring):
        array = np.array(ring, dtype=np.float64)
        bad = ~np.isfinite(array).all(axis=1)
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            value = next(v for v in ring[row] if not np.isfinite(v))
            raise InputError(f"coordinate {value!r} is not finite", f"{where}, vertex {row}")
        return array
    return _ring_from_sequence(ring, where, dims)


def _geojson_polygons(obj):
    """The polygons of a GeoJSON-like object, as a list of lists of rings; None if not GeoJSON."""
    if hasattr(obj, "__geo_interface__"):
        obj = obj.__geo_interface__
    if not isinstance(obj, dict):
        return None
    kind = obj.get("type")
    if kind == "Feature":
        geometry = obj.get("geometry")
        if not isinstance(geometry, dict) and not hasattr(geometry, "__geo_interface__"):
            raise InputError(f"a GeoJSON Feature without a geometry (got {geometry!r})")
        return _geojson_polygons(geometry)
    coordinates = obj.get("coordinates")
    if kind == "Polygon":
        return [coordinates if coordinates is not None else []]
    if kind == "MultiPolygon":
        return list(coordinates if coordinates is not None else [])
    raise InputError(f"GeoJSON geometry of type {kind!r}; expected Polygon or MultiPolygon")


def read_polygon(polygon):
    """Check `polygon` and return it as a PolygonInput; raise InputError naming what is wrong.

    Examples
    --------
    >>> p = read_polygon([[(0, 0), (4, 0), (4, 4)], [[1, 1], [2, 1], [2, 2]]])
    >>> p.ring_starts, p.is_outer
    ([0, 3, 6], [True, False])
    >>> read_polygon([[(0, 0), (float("nan"), 0), (1, 1)]])
    Traceback (most recent call last):
    ...
    earclip_exact.errors.InputError: ring 0, vertex 1: coordinate nan is not finite
    """
    polygons = _geojson_polygons(polygon)
    dims = "geojson" if polygons is not None else "plain"
    if polygons is None:
        if isinstance(polygon, np.ndarray) and polygon.ndim == 2:
            raise InputError("expected a list of rings; got one (n, 2) array (wrap it in a list)")
        if isinstance(polygon, (str, bytes)) or not hasattr(polygon, "__iter__"):
            raise InputError(f"expected a list of rings, got {type(polygon).__name__}")
        polygons = [list(polygon)]
    parts, starts, is_outer = [], [0], []
    ring_index = 0
    for rings in polygons:
        if isinstance(rings, (str, bytes)) or not hasattr(rings, "__iter__"):
            raise InputError(f"a polygon must be a list of rings, got {type(rings).__name__}")
        for k, ring in enumerate(rings):
            part = _read_ring(ring, f"ring {ring_index}", dims)
            parts.append(part)
            starts.append(starts[-1] + len(part if isinstance(part, np.ndarray) else part[0]))
            is_outer.append(k == 0)
            ring_index += 1
    if all(isinstance(part, np.ndarray) for part in parts):  # floats only: one exact array
        xy = np.concatenate(parts) if parts else np.empty((0, 2), dtype=np.float64)
        return PolygonInput(None, None, starts, is_outer, xy=np.ascontiguousarray(xy))
    xs, ys = [], []
    for part in parts:
        if isinstance(part, np.ndarray):
            xs.extend(part[:, 0].tolist())
            ys.extend(part[:, 1].tolist())
        else:
            xs.extend(part[0])
            ys.extend(part[1])
    return PolygonInput(xs, ys, starts, is_outer)


def read_point(p, where):
    """One (x, y) point read as the rings' vertices are (exact float, int or Fraction), or InputError.

    The one coordinate reader of the triangulating side: ``triangulate(points=...)`` and
    ``insert_points`` use it, so they accept exactly what the rings accept.
    """
    try:
        x, y = p
    except (TypeError, ValueError):
        raise InputError(f"{p!r} is not a pair (x, y)", where) from None
    return _check_number(x, where), _check_number(y, where)
