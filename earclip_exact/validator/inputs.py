"""Reading the validator's input: rings and triangles in any accepted form, checked and numbered.

Everything here is bookkeeping and exact equality of coordinates; no geometric decision is made.
The result is a ``Problem``: one table of distinct points (input points first, then points the
triangles bring in), the rings as rows of that table, and the triangles as (m, 3) point ids.
"""
from dataclasses import dataclass
from fractions import Fraction
import numbers

import numpy as np

from predicates import PredicateInputError, to_fraction

from ..errors import InputError

_FLOAT_EXACT_INT = 2 ** 53  # every integer of smaller magnitude is exact in float64
# The validator's domain: every value whose float64 rounding is finite, in every input form (float
# arrays hold no other); larger exact values would give infinite candidate boxes (``_read_number``).


@dataclass
class Coordinates:
    """Coordinates read from the input: float64 rows, plus exact Fractions when floats cannot hold them."""

    xy: np.ndarray          # (n, 2) float64; exact unless ``exact`` is given, then rounded to nearest
    exact: list = None      # list of (Fraction, Fraction) when some value is not a float64


@dataclass
class Problem:
    """The validator's input, numbered.

    ``xy`` holds every distinct point once: exact coordinates when ``float_exact``, otherwise the
    nearest floats (used only for conservative bounding boxes; rounding to nearest is monotone) and
    ``fractions`` holds the exact values.
    """

    xy: np.ndarray              # (N, 2) float64 per distinct point
    fractions: list             # exact points, (Fraction, Fraction), or None when float_exact
    float_exact: bool
    is_input: np.ndarray        # (N,) bool: the point is an input vertex
    first_row: np.ndarray       # (N,) int64: first input row of the point, -1 for new points
    rings: list                 # per ring: int64 array of point ids, closing repeat removed
    triangles: np.ndarray       # (m, 3) int64 point ids
    outer: list = None          # per ring: True for the outer ring of its polygon (ring 0 if None)

    def is_outer(self, k):
        """Whether ring k is the outer ring of its polygon (the first ring of each polygon)."""
        return k == 0 if self.outer is None else self.outer[k]

    def exact_point(self, i):
        """Point i as a pair of Fractions."""
        if self.fractions is not None:
            return self.fractions[i]
        x, y = self.xy[i]
        return Fraction(float(x)), Fraction(float(y))

    def scalar_point(self, i):
        """Point i as a pair of exact Python numbers (floats when they are exact), for predicates."""
        if self.fractions is not None:
            return self.fractions[i]
        x, y = self.xy[i]
        return float(x), float(y)


def read_coordinates(obj, where):
    """Return the (n, 2) points of `obj` (a list of [x, y] or an array) as Coordinates, or raise InputError."""
    raw = obj
    if not isinstance(raw, np.ndarray):
        if not isinstance(raw, (list, tuple)):
            raise InputError(f"expected a list of [x, y] points, got {type(obj).__name__}", where)
        if len(raw) == 0:
            return Coordinates(np.zeros((0, 2)))
        try:
            raw = np.asarray(raw)
        except (ValueError, TypeError):
            raw = np.asarray(obj, dtype=object) if _is_rectangular(obj) else None
            if raw is None:
                raise InputError("ragged: every point must be a pair [x, y]", where) from None
    if raw.size == 0 and raw.ndim <= 2:
        return Coordinates(np.zeros((0, 2)))
    if raw.ndim != 2 or raw.shape[1] != 2:
        raise InputError(f"expected points of shape (n, 2), got shape {raw.shape}", where)
    kind = raw.dtype.kind
    if kind == "f":
        if raw.dtype.itemsize > 8:  # long double: read every bit, as the triangulator does
            _check_finite(raw, where)
            xy = raw.astype(np.float64)
            return Coordinates(xy) if (xy.astype(raw.dtype) == raw).all() else read_exact(list(raw), where)
        xy = raw.astype(np.float64, copy=False)  # read only from here on
        _check_finite(xy, where)
        if raw.dtype != np.float64 or not isinstance(obj, (list, tuple)):
            return Coordinates(xy)
        if not (np.abs(xy) >= _FLOAT_EXACT_INT).any():
            return Coordinates(xy)  # a list of numbers: ints below 2**53 became floats exactly
        return read_exact(obj, where)
    if kind in "iu":
        xy = raw.astype(np.float64)
        if (np.abs(raw) < _FLOAT_EXACT_INT).all():
            return Coordinates(xy)
        return read_exact(raw.tolist(), where)
    if kind == "O":
        return read_exact(raw.tolist(), where)
    if kind in "US":
        raise InputError("a coordinate is not a real number (text)", where)
    raise InputError(f"coordinates of type {raw.dtype} are not numbers", where)


def _is_rectangular(obj):
    return all(isinstance(p, (list, tuple, np.ndarray)) and len(p) == 2 for p in obj)


def _check_finite(xy, where):
    if np.isfinite(xy).all():
        return
    bad = ~np.isfinite(xy).all(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise InputError("NaN or infinite coordinate", f"{where}, vertex {i}")


def read_exact(points, where):
    """Read points one by one into Fractions (the slow path: Fractions, big integers, mixed types)."""
    exact = []
    for i, p in enumerate(points):
        try:
            x, y = p
        except (TypeError, ValueError):
            raise InputError(f"a point must be a pair [x, y], got {p!r}", f"{where}, vertex {i}") from None
        exact.append((_read_number(x, where, i), _read_number(y, where, i)))
    xy = np.array([(float(x), float(y)) for x, y in exact], dtype=np.float64).reshape(-1, 2)
    if all(float(x) == x and float(y) == y for x, y in exact):
        return Coordinates(xy)
    return Coordinates(xy, exact)


def _read_number(value, where, i):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InputError(f"coordinate {value!r} is not a real number", f"{where}, vertex {i}")
    try:
        exact = to_fraction(value)
    except PredicateInputError:
        raise InputError(f"coordinate {value!r} is NaN or infinite", f"{where}, vertex {i}") from None
    try:
        float(exact)
    except OverflowError:  # the triangulator's rule: the nearest float64 must be finite
        raise InputError(f"coordinate ~1e{len(str(abs(exact.numerator) // exact.denominator)) - 1} "
                         "is beyond the float64 range (magnitude 2**1024 or more after rounding)",
                         f"{where}, vertex {i}") from None
    return exact


def read_rings(rings):
    """Return the rings as a list of Coordinates; raise InputError on anything that is not rings."""
    return read_polygons(rings)[0]


def read_polygons(rings):
    """Return (list of Coordinates, per ring True when it is its polygon's outer ring).

    Rings are a list (ring 0 outer, the others holes), a GeoJSON Polygon or MultiPolygon mapping
    (or a Feature holding one), or an object with ``__geo_interface__`` (a shapely geometry):
    the first ring of each polygon is an outer ring, the others its holes.
    """
    polygons = _geojson_polygons(rings)
    if polygons is None:
        if isinstance(rings, np.ndarray) and rings.ndim == 2:
            rings = [rings]
        if not isinstance(rings, (list, tuple, np.ndarray)):
            raise InputError(f"expected a list of rings, got {type(rings).__name__}", "rings")
        coords = [read_coordinates(ring, f"ring {k}") for k, ring in enumerate(rings)]
        return coords, [k == 0 for k in range(len(coords))]
    coords, outer = [], []
    for polygon in polygons:
        if not isinstance(polygon, (list, tuple)):
            raise InputError(f"a GeoJSON polygon must be a list of rings, got {type(polygon).__name__}",
                             f"ring {len(coords)}")
        for k, ring in enumerate(polygon):
            where = f"ring {len(coords)}"
            if not isinstance(ring, (list, tuple)) or not all(
                    isinstance(p, (list, tuple)) and len(p) >= 2 for p in ring):
                raise InputError("a GeoJSON ring must be a list of positions [x, y, ...]", where)
            coords.append(read_coordinates([list(p[:2]) for p in ring], where))
            outer.append(k == 0)
    return coords, outer


def _geojson_polygons(obj):
    """The polygons of a GeoJSON-like object as lists of rings; None when it is not GeoJSON."""
    if hasattr(obj, "__geo_interface__"):
        obj = obj.__geo_interface__
    if not isinstance(obj, dict):
        return None
    kind = obj.get("type")
    if kind == "Feature":
        return _geojson_polygons(obj.get("geometry"))
    coordinates = obj.get("coordinates")
    if kind == "Polygon":
        return [list(coordinates or [])]
    if kind == "MultiPolygon":
        return [list(polygon) for polygon in coordinates or []]
    raise InputError(f"GeoJSON geometry of type {kind!r}; expected Polygon or MultiPolygon", "rings")


def read_triangles(triangles, n_vertices, where="triangles"):
    """Return ('indices', (m, 3) int64) or ('coordinates', Coordinates of 3m points).

    Accepts (m, 3) indices, a flat index list of length 3m, or (m, 3, 2) coordinates.
    """
    if triangles is None:
        raise InputError("no triangles given (None); pass [] for none", where)
    if isinstance(triangles, (str, bytes, dict)) or not hasattr(triangles, "__len__"):
        raise InputError(f"expected (m, 3) indices, a flat index list or (m, 3, 2) coordinates, "
                         f"got {type(triangles).__name__}", where)
    if not isinstance(triangles, np.ndarray) and _holds_a_bool(triangles):
        raise InputError("triangle indices must be integers, got a boolean (True/False)", where)
    try:
        raw = np.asarray(triangles)
    except (ValueError, TypeError):
        raw = _coordinate_triples(triangles, where)
    if raw.size == 0:
        return "indices", np.zeros((0, 3), dtype=np.int64)
    if raw.ndim == 3 and raw.shape[1:] == (3, 2):
        return "coordinates", read_coordinates(list(raw.reshape(-1, 2)) if raw.dtype.kind == "O"
                                               else raw.reshape(-1, 2), where)
    if raw.ndim == 1:
        if len(raw) % 3:
            raise InputError(f"a flat index list must have a multiple of 3 entries, got {len(raw)}", where)
        raw = raw.reshape(-1, 3)
    if raw.ndim != 2 or raw.shape[1] != 3:
        raise InputError(f"expected (m, 3) indices, a flat index list or (m, 3, 2) coordinates, "
                         f"got shape {raw.shape}", where)
    if raw.dtype.kind not in "iu" or raw.dtype == np.bool_:
        if raw.dtype.kind == "O" and all(isinstance(v, int) and not isinstance(v, bool)
                                         for v in raw.reshape(-1).tolist()):
            raw = np.array(raw.tolist(), dtype=object)
        else:
            raise InputError(f"triangle indices must be integers, got {raw.dtype} values", where)
    bad = [(i, v) for i, v in enumerate(raw.reshape(-1).tolist()) if not 0 <= v < n_vertices] \
        if raw.dtype.kind == "O" or (raw.min() < 0 or raw.max() >= n_vertices) else []
    if bad:
        i, v = bad[0]
        raise InputError(f"index {v} out of range: there are {n_vertices} vertices",
                         f"{where}, triangle {i // 3}")
    return "indices", raw.astype(np.int64, copy=False)


def _holds_a_bool(values):
    """Whether a nested list holds a bool anywhere (numpy would silently read True as 1)."""
    stack = [values]
    while stack:
        item = stack.pop()
        if isinstance(item, (bool, np.bool_)):
            return True
        if isinstance(item, (list, tuple)):
            stack.extend(item)
    return False


def _coordinate_triples(triangles, where):
    try:
        out = np.empty((len(triangles), 3, 2), dtype=object)
        for i, tri in enumerate(triangles):
            if len(tri) != 3:
                raise ValueError
            for j, p in enumerate(tri):
                if len(p) != 2:
                    raise ValueError
                out[i, j] = tuple(p)
        return out
    except (TypeError, ValueError):
        raise InputError("ragged triangles: expected (m, 3) indices, a flat index list or "
                         "(m, 3, 2) coordinates", where) from None


@dataclass
class RawInput:
    """The input read and checked but not numbered: rings, the extra vertex rows, corner indices.

    ``triangles`` index the ring rows (concatenated) when ``extra`` is None, else the rows of
    ``extra`` (the given ``vertices``, or the corners of triangles given as coordinates).
    """

    rings: list                 # Coordinates per ring
    extra: Coordinates          # or None
    triangles: np.ndarray       # (m, 3) int64
    outer: list = None          # per ring: True for the outer ring of its polygon

    @property
    def float_exact(self):
        return all(c.exact is None for c in self.rings) and (self.extra is None or self.extra.exact is None)


def read_input(rings, triangles, vertices=None):
    """Read and check the whole input (RawInput); raise InputError on anything unusable."""
    ring_coords, outer = read_polygons(rings)
    n_rows = sum(len(c.xy) for c in ring_coords)
    extra = None
    if vertices is not None:
        extra = read_coordinates(vertices, "vertices")
        form, tri = read_triangles(triangles, len(extra.xy))
        if form == "coordinates":
            raise InputError("with `vertices`, triangles must be indices, not coordinates", "triangles")
    else:
        form, tri = read_triangles(triangles, n_rows)
        if form == "coordinates":
            extra, tri = tri, np.arange(len(tri.xy), dtype=np.int64).reshape(-1, 3)
    return RawInput(ring_coords, extra, tri, outer)


def build_problem(rings, triangles, vertices=None):
    """Read and number the whole input: see the module docstring."""
    return number_input(read_input(rings, triangles, vertices))


def number_input(raw):
    """The Problem of a RawInput: distinct points numbered, rings and triangles as point ids."""
    ring_coords, extra, tri, outer = raw.rings, raw.extra, raw.triangles, raw.outer
    sizes = [len(c.xy) for c in ring_coords]
    n_rows = sum(sizes)
    parts = ring_coords + ([extra] if extra is not None else [])
    all_xy = np.concatenate([c.xy for c in parts]) if parts else np.zeros((0, 2))
    exact = None
    if any(c.exact is not None for c in parts):
        exact = []
        for c in parts:
            exact.extend(c.exact if c.exact is not None else
                         [(Fraction(float(x)), Fraction(float(y))) for x, y in c.xy])
    row_ids, uxy, ufrac = number_points(all_xy, exact)
    is_input = np.zeros(len(uxy), dtype=bool)
    is_input[row_ids[:n_rows]] = True
    first_row = np.full(len(uxy), -1, dtype=np.int64)
    first_row[row_ids[:n_rows][::-1]] = np.arange(n_rows - 1, -1, -1, dtype=np.int64)
    ring_ids, start = [], 0
    for size in sizes:
        ids = row_ids[start:start + size]
        if size > 1 and ids[0] == ids[-1]:
            ids = ids[:-1]
        ring_ids.append(ids)
        start += size
    tri_ids = row_ids[n_rows + tri] if extra is not None else row_ids[tri]
    return Problem(uxy, ufrac, ufrac is None, is_input, first_row, ring_ids,
                   tri_ids.reshape(-1, 3), outer)


def number_points(xy, exact):
    """Give each distinct point an id (exact equality); return (row ids, distinct xy, distinct exact)."""
    if exact is None:
        if len(xy) == 0:
            return np.zeros(0, dtype=np.int64), xy, None
        order = np.lexsort((xy[:, 1], xy[:, 0]))
        s = xy[order]
        new = np.ones(len(s), dtype=bool)
        new[1:] = (s[1:, 0] != s[:-1, 0]) | (s[1:, 1] != s[:-1, 1])
        group = np.cumsum(new) - 1
        ids = np.empty(len(xy), dtype=np.int64)
        ids[order] = group
        return ids, s[new] + 0.0, None  # + 0.0 turns -0.0 into 0.0
    seen = {}
    ids = np.array([seen.setdefault(p, len(seen)) for p in exact], dtype=np.int64)
    points = list(seen)
    uxy = np.array([(float(x), float(y)) for x, y in points], dtype=np.float64).reshape(-1, 2)
    return ids, uxy, points


def with_points(problem, points):
    """The problem with the exact points that are not in its table yet appended (not input vertices)."""
    known = {problem.exact_point(i) for i in range(len(problem.xy))}
    new = sorted(q for q in points if q not in known)
    if not new:
        return problem
    xy = np.vstack([problem.xy, np.array([(float(x), float(y)) for x, y in new], dtype=np.float64)])
    exact_floats = problem.float_exact and all(float(x) == x and float(y) == y for x, y in new)
    fractions = None if exact_floats else [problem.exact_point(i) for i in range(len(problem.xy))] + new
    return Problem(xy, fractions, fractions is None, np.r_[problem.is_input, np.zeros(len(new), dtype=bool)],
                   np.r_[problem.first_row, np.full(len(new), -1, dtype=np.int64)], problem.rings,
                   problem.triangles, problem.outer)
