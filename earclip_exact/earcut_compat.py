"""Drop-ins for mapbox/earcut (``earcut``, ``flatten``, ``deviation``) and for the Python package
mapbox_earcut (``triangulate_float32/float64/int32/int64``), to the letter of their interfaces.

What is the same: the arguments, the return types (a flat list of ints; a flat uint32 array), the
``ValueError`` on ring end indices that do not increase strictly or do not end at the vertex
count, and earcut's rule that a hole of one vertex (or of two equal vertices, which earcut's ring
reader merges) is a Steiner point: a vertex the triangles must use, at its own index.
What differs, on purpose: the triangles tile the polygon exactly (``deviation`` is 0); input that
earcut would triangulate wrongly or leave out (crossing edges, a Steiner point outside the polygon
or equal to a vertex, NaN) raises a typed error (``InvalidPolygonError`` or ``InputError``, both ValueErrors)
instead; lists are accepted where mapbox_earcut wants arrays; a shape mapbox_earcut refuses with
a TypeError raises ``InputShapeError``, a TypeError and an ``InputError``.

Imports only the public API (``api.triangulate``) and the errors.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Any, NamedTuple, TypedDict

import numpy as np
import numpy.typing as npt
from predicates import PredicateInputError, SegmentLocation, locate_point_segment, to_float

from .api import triangulate
from .errors import InputError, InputShapeError

__all__ = ["earcut", "flatten", "deviation", "triangulate_float32", "triangulate_float64",
           "triangulate_int32", "triangulate_int64", "Flattened"]


class Flattened(TypedDict):
    """What ``flatten`` returns: earcut's flat arguments."""

    vertices: list[Any]
    holes: list[int]
    dimensions: int


def flatten(data: Sequence[Sequence[Sequence[Any]]]) -> Flattened:
    """Rings of points to earcut's flat arguments, as ``earcut.flatten`` does.

    The dimension is the length of the first point; an empty ring adds no hole index (earcut's
    loop pushes an index only after a ring that has points).

    Examples
    --------
    >>> flatten([[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1], [2, 1], [2, 2]]])
    {'vertices': [0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 2, 1, 2, 2], 'holes': [4], 'dimensions': 2}
    """
    if not data or not data[0]:
        raise InputError("flatten needs at least one point in the first ring (its length is "
                         "the dimension)")
    dimensions = len(data[0][0])
    vertices: list[Any] = []
    holes: list[int] = []
    hole_index = 0
    previous = 0
    for k, ring in enumerate(data):
        for i, point in enumerate(ring):
            if len(point) < dimensions:
                raise InputError(f"{len(point)} coordinates where the first point has {dimensions}",
                                 where=f"ring {k}, vertex {i}")
            vertices.extend(point[d] for d in range(dimensions))
        if previous:
            hole_index += previous
            holes.append(hole_index)
        previous = len(ring)
    return {"vertices": vertices, "holes": holes, "dimensions": dimensions}


def deviation(vertices: Sequence[Any] | npt.ArrayLike, holes: Sequence[int] | None,
              dim: int, triangles: Sequence[int] | npt.ArrayLike) -> float:
    """earcut's relative area error of a triangulation, computed exactly and rounded once.

    ``|area(triangles) - area(polygon)| / area(polygon)``, where the polygon's area is the outer
    ring's minus the holes' (each taken positive) and the triangles' the sum of their absolute
    areas, in the (x, y) plane as in earcut; 0 when both areas are 0. Every coordinate is read
    exactly (Fractions), so a triangulation that tiles the polygon gives exactly 0.

    Examples
    --------
    >>> flat = [0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 2, 1, 2, 2]
    >>> deviation(flat, [4], 2, earcut(flat, [4]))
    0.0
    >>> deviation([0, 0, 1, 0, 1, 1, 0, 1], None, 2, [0, 1, 2])  # half the square is missing
    0.5
    """
    exact = _exact_deviation(vertices, holes, dim, triangles)
    return float(exact)


def _exact_deviation(vertices: Any, holes: Any, dim: int, triangles: Any) -> Fraction:
    flat = [_exact(v, k) for k, v in enumerate(_flat_list(vertices))]
    count = len(flat) // dim
    starts = [0] + [int(h) for h in _flat_list([] if holes is None else holes, "holes")] + [count]
    area = Fraction(0)
    for ring, (a, b) in enumerate(zip(starts, starts[1:])):
        ring_area = abs(_ring_area2(flat, a, b, dim))
        area += ring_area if ring == 0 else -ring_area
    indices = [int(i) for i in _flat_list(triangles, "triangles")]
    covered = Fraction(0)
    for t in range(0, len(indices) - 2, 3):
        a, b, c = (indices[t + j] * dim for j in range(3))
        covered += abs((flat[a] - flat[c]) * (flat[b + 1] - flat[a + 1])
                       - (flat[a] - flat[b]) * (flat[c + 1] - flat[a + 1]))
    if area == 0 and covered == 0:
        return Fraction(0)
    return abs((covered - area) / area)


def _ring_area2(flat: list[Fraction], start: int, end: int, dim: int) -> Fraction:
    """Twice the signed area of the ring of vertices start..end-1, earcut's signedArea."""
    total = Fraction(0)
    j = end - 1
    for i in range(start, end):
        total += (flat[j * dim] - flat[i * dim]) * (flat[i * dim + 1] + flat[j * dim + 1])
        j = i
    return total


def _exact(value: Any, k: int) -> Fraction:
    try:
        return Fraction(value)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"{value!r} is not a finite real number", where=f"coordinate {k}") from None


def _flat_list(values: Any, what: str = "vertices") -> list[Any]:
    """A flat sequence as a list; InputError saying what is expected for a string, a mapping, a
    set, a scalar or None (not a sequence)."""
    expected = "hole start indices" if what == "holes" else "flat coordinates [x0, y0, x1, y1, ...]"
    if isinstance(values, np.ndarray):
        return list(values.reshape(-1).tolist())
    if (values is None or isinstance(values, (str, bytes, dict, set, frozenset))
            or not hasattr(values, "__len__")):
        raise InputError(f"{what} must be a sequence of {expected}, got {type(values).__name__}"
                         + (f" {values!r}" if isinstance(values, (int, float)) else ""))
    return list(values)


def earcut(vertices: Sequence[Any] | npt.ArrayLike, holes: Sequence[int] | npt.ArrayLike | None = None,
           dim: int = 2) -> list[int]:
    """Drop-in for mapbox/earcut's flat API: triangle vertex indices as a flat list.

    Parameters
    ----------
    vertices : sequence of numbers
        Flat coordinates ``[x0, y0, x1, y1, ...]`` (``dim`` numbers a vertex).
    holes : sequence of int, optional
        Index (in vertices, not coordinates) where each hole starts. A hole of one vertex (or of
        two equal ones) is a Steiner point, as in earcut, and the triangles use it at its own
        index: strictly inside the polygon, it is inserted by ``triangulate(points=...)`` (the
        triangles are then the constrained Delaunay triangulation with it); inside an edge of a
        ring, it becomes a vertex of that ring. Outside the polygon or equal to a vertex (where
        earcut leaves it unused), InputError.
    dim : int
        Coordinates per vertex. With 2, the (x, y) plane. With 3 or more, the polygon is taken
        as planar in 3-D and projected exactly by dropping the coordinate of the largest
        component of its Newell normal (coordinates beyond the third are ignored); the indices
        are unchanged and the triangles turn counter-clockwise seen from the normal's side.

    Returns
    -------
    list of int
        Three indices a triangle, as earcut returns them; unlike earcut, exact and conforming.

    Raises
    ------
    InputError
        Not numbers, a count of coordinates that is not a multiple of dim, hole indices that
        decrease or leave [0, n], a Steiner point outside the polygon or on its boundary.
    InvalidPolygonError
        The rings do not bound a polygon (see ``triangulate``).

    Examples
    --------
    >>> indices = earcut([0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 2, 1, 2, 2], holes=[4])
    >>> len(indices) // 3  # n + 2 h - 2 triangles for n vertices and h holes
    7
    >>> len(earcut([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0], dim=3))  # a square in the plane z = 0
    6
    >>> sorted(set(earcut([0, 0, 4, 0, 4, 4, 0, 4, 1, 3], holes=[4])))  # vertex 4: a Steiner point
    [0, 1, 2, 3, 4]
    """
    rings = _flat_rings(vertices, holes, dim)
    rings = _project_planar(rings) if dim >= 3 else rings
    indices: list[int] = _triangulate_with_steiner(rings, steiner_holes=True).tolist()
    return indices


def _triangulate_with_steiner(rings: list[list[Any]], steiner_holes: bool) -> npt.NDArray[np.int64]:
    """Flat triangle indices into the concatenated rings; holes of one point are Steiner points.

    A Steiner point strictly inside the polygon is inserted by ``triangulate(points=...)``; one on
    the interior of a ring's edge becomes a vertex of that ring there (earcut bridges it into the
    boundary, and the triangles use it). Either way the triangles use it at its own index.
    """
    kept: list[list[Any]] = []
    kept_rows: list[list[int]] = []  # the input index of each vertex of each kept ring
    steiner: list[_Steiner] = []
    start = 0
    for k, ring in enumerate(rings):
        if steiner_holes and k > 0 and _is_single_point(ring):
            where = f"hole {k - 1} (vertex {start}), a Steiner point"
            steiner.append(_Steiner((ring[0][0], ring[0][1]), start, where))
        else:
            kept.append(ring)
            kept_rows.append(list(range(start, start + len(ring))))
        start += len(ring)
    inside = [point for point in steiner if not _put_on_edge(point, kept, kept_rows)]
    try:
        result = triangulate(kept, points=[point.xy for point in inside] or None)
    except InputError as error:
        raise _renamed(error, [point.where for point in inside]) from None
    rows = [row for ring_rows in kept_rows for row in ring_rows] + [point.row for point in inside]
    index = np.array(rows, dtype=np.int64)
    return index[result.triangles.reshape(-1)]


class _Steiner(NamedTuple):
    xy: tuple[Any, Any]
    row: int  # its index in the input
    where: str  # how errors name it


def _put_on_edge(point: _Steiner, rings: list[list[Any]], rows: list[list[int]]) -> bool:
    """Insert the point into the first ring edge whose interior holds it (exactly); False if none.

    Candidates are the edges whose float bounding box holds the point's float approximation
    (rounding is monotone, so no edge that holds it exactly is missed); ``locate_point_segment``
    decides. Coordinates that are not numbers are left for ``triangulate`` to report.
    """
    try:
        px, py = to_float(point.xy[0]), to_float(point.xy[1])
        for k, ring in enumerate(rings):
            if len(ring) < 2:
                continue
            xy = np.array([(to_float(p[0]), to_float(p[1])) for p in ring], dtype=np.float64)
            nxt = np.roll(xy, -1, axis=0)
            lo, hi = np.minimum(xy, nxt), np.maximum(xy, nxt)
            near = np.flatnonzero((lo[:, 0] <= px) & (px <= hi[:, 0]) & (lo[:, 1] <= py) & (py <= hi[:, 1]))
            for j in near.tolist():
                a, b = ring[j], ring[(j + 1) % len(ring)]
                if locate_point_segment(point.xy, (a[0], a[1]), (b[0], b[1])) is SegmentLocation.INTERIOR:
                    rings[k] = [tuple(p) for p in ring]  # an array ring becomes a list to grow
                    rings[k].insert(j + 1, point.xy)
                    rows[k].insert(j + 1, point.row)
                    return True
    except (TypeError, ValueError, OverflowError, PredicateInputError):
        return False
    return False


def _is_single_point(ring: list[Any]) -> bool:
    """earcut's Steiner test: its ring reader leaves one node (one vertex, or two equal ones)."""
    if len(ring) == 1:
        return True
    return len(ring) == 2 and _same_point(ring[0], ring[1])


def _same_point(p: Any, q: Any) -> bool:
    try:
        return bool(Fraction(p[0]) == Fraction(q[0]) and Fraction(p[1]) == Fraction(q[1]))
    except (TypeError, ValueError, OverflowError, IndexError):
        return False  # not numbers: triangulate reports it with its place


def _renamed(error: InputError, steiner_where: list[str]) -> InputError:
    """An InputError of ``points=`` ("point k: ...") restated with the hole it came from."""
    where = error.where or ""
    parts = where.split()
    if len(parts) == 2 and parts[0] == "point" and parts[1].isdigit() and int(parts[1]) < len(steiner_where):
        message = str(error)
        prefix = f"{where}: "
        message = message[len(prefix):] if message.startswith(prefix) else message
        return InputError(message, where=steiner_where[int(parts[1])])
    return error


def _flat_rings(vertices: Any, holes: Any, dim: Any) -> list[list[Any]]:
    """Rings of points from earcut's flat coordinates and hole start indices."""
    if isinstance(dim, bool) or not isinstance(dim, (int, np.integer)) or dim < 2:
        raise InputError(f"dim must be an integer >= 2, got {dim!r}")
    dim = int(dim)
    flat = _flat_list(vertices)
    if len(flat) % dim:
        raise InputError(f"{len(flat)} coordinates is not a multiple of dim={dim}")
    count = len(flat) // dim
    hole_list = [] if holes is None else _flat_list(holes, "holes")
    starts = [0] + [_hole_index(h, count) for h in hole_list] + [count]
    if any(b < a for a, b in zip(starts, starts[1:])):
        raise InputError(f"hole indices must increase and lie in [0, {count}]: {hole_list}")
    points = [flat[i * dim:(i + 1) * dim] for i in range(count)]
    return [points[a:b] for a, b in zip(starts, starts[1:])]


def _hole_index(h: Any, count: int) -> int:
    if isinstance(h, bool) or not isinstance(h, (int, np.integer)) or not 0 <= h <= count:
        raise InputError(f"hole index {h!r} is not a vertex index in [0, {count}]")
    return int(h)


def _exact_xyz(rings: list[list[Any]]) -> list[list[tuple[Fraction, ...]]]:
    """Every vertex's first three coordinates as Fractions; InputError naming the vertex otherwise."""
    out, index = [], 0
    for ring in rings:
        exact = []
        for p in ring:
            try:
                exact.append(tuple(_exact_real(v) for v in p[:3]))
            except (TypeError, ValueError, OverflowError):
                raise InputError(f"a coordinate is not a finite real: {list(p)!r}", f"vertex {index}") from None
            index += 1
        out.append(exact)
    return out


def _exact_real(value: Any) -> Fraction:
    if isinstance(value, (bool, np.bool_, str, bytes)):
        raise TypeError(value)
    return Fraction(value)


def _project_planar(rings: list[list[Any]]) -> list[list[Any]]:
    """Project planar 3-D rings to 2-D exactly: drop the axis of the largest Newell-normal component.

    The kept pair is the cyclic one ((y, z), (z, x) or (x, y)), seen from the positive side of
    the dropped axis, so that dim=3 input in the plane z = 0 gives exactly what dim=2 gives.
    Every vertex must lie exactly in the plane of the outer ring (through its first three
    vertices that are not collinear); InputError names the first that does not.
    """
    exact = _exact_xyz(rings)
    outer = exact[0] if exact else []
    normal = [Fraction(0)] * 3
    for i, a in enumerate(outer):
        b = outer[(i + 1) % len(outer)]
        normal[0] += (a[1] - b[1]) * (a[2] + b[2])
        normal[1] += (a[2] - b[2]) * (a[0] + b[0])
        normal[2] += (a[0] - b[0]) * (a[1] + b[1])
    plane = _plane_of(outer)
    if plane is not None:
        origin, plane_normal = plane
        index = 0
        for ring in exact:
            for p in ring:
                if sum(n * (c - o) for n, c, o in zip(plane_normal, p, origin)) != 0:
                    raise InputError(
                        f"{_format_xyz(p)} is not in the plane of the outer ring (exactly); "
                        "earcut with dim >= 3 takes planar polygons only: project nearly planar "
                        "input to 2-D yourself and pass dim=2", f"vertex {index}")
                index += 1
    drop = max(range(3), key=lambda k: (abs(normal[k]), k == 2))
    keep = {0: (1, 2), 1: (2, 0), 2: (0, 1)}[drop]  # cyclic order: seen from +axis, turns are kept
    return [[(p[keep[0]], p[keep[1]]) for p in ring] for ring in rings]


def _plane_of(ring: list[tuple[Fraction, ...]]) -> Any:
    """(point, normal) of the plane through the first three non-collinear vertices; None if there are none."""
    if not ring:
        return None
    a = ring[0]
    for i, b in enumerate(ring):
        if b == a:
            continue
        u = [q - p for p, q in zip(a, b)]
        for c in ring[i + 1:]:
            v = [q - p for p, q in zip(a, c)]
            normal = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            if any(normal):
                return a, normal
        return None
    return None


def _format_xyz(p: tuple[Fraction, ...]) -> str:
    return "(" + ", ".join(str(v) for v in p) + ")"


# mapbox_earcut's four functions: (n, 2) vertices of one dtype, the end index of each ring.

def triangulate_float32(vertices: npt.ArrayLike, ring_end_indices: npt.ArrayLike) -> npt.NDArray[np.uint32]:
    """mapbox_earcut's ``triangulate_float32``: vertices rounded to float32, as mapbox_earcut does.

    Examples
    --------
    >>> triangulate_float32([[0, 0], [1, 0], [1, 1], [0, 1]], [4]).dtype
    dtype('uint32')
    """
    return _triangulate_typed(vertices, ring_end_indices, np.float32)


def triangulate_float64(vertices: npt.ArrayLike, ring_end_indices: npt.ArrayLike) -> npt.NDArray[np.uint32]:
    """The mapbox_earcut form: (n, 2) vertices, each ring's end index; flat uint32 indices.

    Parameters
    ----------
    vertices : array_like, shape (n, 2)
        Every ring's vertices, one ring after another (converted to float64 as mapbox_earcut
        does; lists are accepted too).
    ring_end_indices : array_like of int
        The index one past the last vertex of each ring: strictly increasing, the last equal to
        n (empty when n is 0). The first ring is the outer boundary, the others holes; a hole of
        one vertex is a Steiner point, as in mapbox_earcut.

    Returns
    -------
    numpy.ndarray of uint32, shape (3 m,)
        Three vertex indices a triangle, counter-clockwise.

    Raises
    ------
    ValueError
        ``InputError`` for ring end indices that do not increase strictly or do not end at n
        (mapbox_earcut's ValueErrors), for NaN or infinity; ``InvalidPolygonError`` for rings that
        do not bound a polygon. ``InputShapeError`` (also a TypeError, as mapbox_earcut raises)
        for vertices that are not of shape (n, 2).

    Examples
    --------
    >>> flat = triangulate_float64(np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float), [4])
    >>> flat.dtype, len(flat), sorted(set(flat.tolist()))
    (dtype('uint32'), 6, [0, 1, 2, 3])
    """
    return _triangulate_typed(vertices, ring_end_indices, np.float64)


def triangulate_int32(vertices: npt.ArrayLike, ring_end_indices: npt.ArrayLike) -> npt.NDArray[np.uint32]:
    """mapbox_earcut's ``triangulate_int32``: integer coordinates that fit in int32.

    Where mapbox_earcut would truncate a fraction or wrap an overflow silently, this raises
    InputError naming the vertex.

    Examples
    --------
    >>> len(triangulate_int32(np.array([[0, 0], [5, 0], [5, 5]], dtype=np.int32), [3]))
    3
    """
    return _triangulate_typed(vertices, ring_end_indices, np.int32)


def triangulate_int64(vertices: npt.ArrayLike, ring_end_indices: npt.ArrayLike) -> npt.NDArray[np.uint32]:
    """mapbox_earcut's ``triangulate_int64``: integer coordinates that fit in int64, read exactly.

    Examples
    --------
    >>> big = 2 ** 62
    >>> len(triangulate_int64(np.array([[0, 0], [big, 0], [0, big]], dtype=np.int64), [3]))
    3
    """
    return _triangulate_typed(vertices, ring_end_indices, np.int64)


def _triangulate_typed(vertices: npt.ArrayLike, ring_end_indices: npt.ArrayLike,
                       dtype: type[np.generic]) -> npt.NDArray[np.uint32]:
    array = _vertex_array(vertices, dtype)
    ends = _ring_ends(ring_end_indices, len(array))
    starts = [0] + ends[:-1]
    if array.dtype.kind == "f" or (array.min(initial=0) >= -2 ** 53 and array.max(initial=0) <= 2 ** 53):
        points: Any = array.astype(np.float64)  # exactly: the fast path of triangulate
    else:
        points = array.tolist()  # Python ints, exact beyond 2**53
    if isinstance(points, np.ndarray) and ends and min(b - a for a, b in zip(starts, ends)) > 2:
        fast = _core_flat(points, ends)  # no Steiner holes: one call of the compiled pipeline
        if fast is not None:
            return fast
    rings = [points[a:b] for a, b in zip(starts, ends)]
    return _triangulate_with_steiner(rings, steiner_holes=True).astype(np.uint32)


def _core_flat(xy: Any, ends: list[int]) -> npt.NDArray[np.uint32] | None:
    """The flat uint32 triangles of the compiled strict pipeline on float64 rings, or None when
    the polygon needs the general path (rejected, outside the safe domain, a crossing of three
    edges): that path gives the same triangles or the typed error."""
    from .triangulator import _core  # type: ignore[attr-defined]  # the compiled extension
    starts = np.zeros(len(ends) + 1, dtype=np.int64)
    starts[1:] = ends
    outer = np.zeros(len(ends), dtype=np.uint8)
    outer[0] = 1
    raw = _core.triangulate_f64(np.ascontiguousarray(xy, dtype=np.float64), starts, outer, 2)
    if type(raw) is tuple:
        return None
    return np.frombuffer(raw, dtype=np.int64).astype(np.uint32)


def _vertex_array(vertices: npt.ArrayLike, dtype: type[np.generic]) -> npt.NDArray[Any]:
    """The (n, 2) vertex array in the function's dtype; InputError where mapbox_earcut would lose data."""
    try:
        array = np.asarray(vertices)
    except (TypeError, ValueError) as exc:
        raise InputShapeError(f"vertices must be an (n, 2) array of numbers ({exc})") from None
    if array.ndim != 2 or array.shape[1] != 2:
        raise InputShapeError(f"vertices must have shape (n, 2), got {array.shape}")
    if array.dtype.kind not in "biuf" or array.dtype.kind == "b":
        raise InputShapeError(f"vertices must be numbers, got dtype {array.dtype}")
    if array.dtype.kind == "f":
        bad = ~np.isfinite(array)
        if bad.any():
            row = int(np.argwhere(bad)[0][0])
            raise InputError(f"{array[row].tolist()} is not a pair of finite numbers", where=f"vertex {row}")
    if np.issubdtype(dtype, np.floating):
        return array.astype(dtype)
    info = np.iinfo(dtype)  # type: ignore[type-var]
    for row, point in enumerate(array.tolist()):
        for value in point:
            if value != math.floor(value) or not info.min <= value <= info.max:
                raise InputError(f"{point} has a coordinate that is not an {np.dtype(dtype).name}",
                                 where=f"vertex {row}")
    return array.astype(dtype)


def _ring_ends(ring_end_indices: npt.ArrayLike, count: int) -> list[int]:
    """Each ring's end index, checked as mapbox_earcut checks them (with its messages)."""
    try:
        raw = np.asarray(ring_end_indices)
    except (TypeError, ValueError) as exc:
        raise InputShapeError(f"ring_end_indices must be a 1-D array of integers ({exc})") from None
    if raw.ndim > 1:
        raise InputShapeError(f"ring_end_indices must be 1-D, got shape {raw.shape}")
    values = raw.reshape(-1).tolist()
    ends: list[int] = []
    for value in values:
        if (isinstance(value, bool) or not isinstance(value, (int, float))
                or isinstance(value, float) and not (math.isfinite(value) and value.is_integer())):
            raise InputError(f"ring end index {value!r} is not an integer")
        ends.append(int(value))
    if not ends:
        if count:
            raise InputError("ring_end_indices is empty, but vertices is not! This seems like it "
                             "might not be intentional.")
        return ends
    if any(b <= a for a, b in zip([0] + ends, ends)):
        raise InputError(f"ring_end_indices must be in strictly increasing order! Got {ends[:8]}")
    if ends[-1] != count:
        raise InputError(f"The last value of ring_end_indices must be equal to the number of "
                         f"vertices! Got {ends[-1]}, expected {count}")
    return ends
