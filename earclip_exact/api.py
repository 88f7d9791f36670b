"""The public API: triangulate, triangulate_rings, and earcut's flat forms for people switching."""
from fractions import Fraction

import numpy as np
from predicates import ring_orientation, to_float

from .triangulator import core
from .triangulator.boundary import boundary_after_failure
from .errors import InputError, InternalError
from .fill_rules import FILL_RULES, check_fill_rule
from .triangulator.inputs import read_polygon
from .result import Triangulation
from .triangulator.core import triangulate_loops


def triangulate(rings, *, fill_rule=None, refine=False, points=None, method=None):
    """Triangulate a polygon with holes exactly.

    Parameters
    ----------
    rings : list of rings, GeoJSON mapping, or object with ``__geo_interface__``
        A list of rings, each a sequence of ``(x, y)`` or an (n, 2) array; the first ring is the
        outer boundary and the rest are holes (orientation does not matter; the closing point may
        be repeated). Or a GeoJSON Polygon or MultiPolygon (a shapely geometry, for instance).
        Coordinates are finite reals: float, int, numpy scalars or ``fractions.Fraction``.
    fill_rule : {None, "evenodd", "nonzero", "positive", "negative", "abs_geq_two"}
        None is the strict rule: outer rings are turned counter-clockwise, holes clockwise, and the
        winding number w of the rings must be 0 or 1 everywhere; the region is {w = 1}. With a
        fill rule the rings are taken as given, not re-oriented, may cross, and the region is the
        set of points whose winding number satisfies the rule (see ``triangulate_rings``).
    refine : bool
        When True, flip the interior edges to the constrained Delaunay triangulation (see
        ``earclip_exact.refine``); cocircular ties are broken canonically.
    points : sequence of (x, y), optional
        Extra vertices strictly inside the region (earcut's single-point holes, Steiner points),
        inserted after the input vertices; the result is then the constrained Delaunay
        triangulation with them. A point on the boundary or outside raises InputError.
    method : {None, "auto", "monotone", "earclip"}
        How the boundary is cut into triangles once the compiled pre-pass has checked it:
        ``"monotone"``, an O(n log n) sweep into y-monotone pieces triangulated by the stack
        method; ``"earclip"``, ear clipping with hole bridges; ``"auto"`` (the default, also for
        None) picks the sweep, which measured faster on every benchmark family and size. Every
        method meets the same contract and gives n - 2 + 2h triangles; the triangles differ.

    Returns
    -------
    Triangulation
        ``triangles`` index ``vertices``, whose first rows are the input vertices in input order.
        Every triangle is counter-clockwise with positive area; the triangles tile the region
        exactly; every input vertex on the region's boundary is a corner of the triangles there.
        ``vertices`` are float64: input coordinates that are not floats are rounded there (beyond
        the float range, to +-inf), and fill-rule crossing points are new rows rounded to the
        nearest float64; ``exact_vertices`` holds every vertex exactly, and
        ``earclip_exact.check_rounded`` decides whether the rounded mesh is still valid.
        Input vertices not on the boundary (spike tips, points of zero-area rings, the second of
        two equal points) are not used.

    Raises
    ------
    InputError
        Unusable input: not numbers, NaN or infinity, wrong shapes, an unknown option.
    InvalidPolygonError
        Under the strict rule, the winding number is outside {0, 1} somewhere; the error carries
        an exact ``witness`` point and its ``winding`` number.
    InternalError
        A bug (never the input's fault); it carries the input read, to be reported.

    Examples
    --------
    >>> t = triangulate([[(0, 0), (2, 0), (2, 2), (0, 2)]])
    >>> t.triangles.shape, t.vertices.tolist()
    ((2, 3), [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])
    >>> from earclip_exact import validate
    >>> validate([[(0, 0), (2, 0), (2, 2), (0, 2)]], t.triangles).valid
    True
    >>> triangulate([[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (1, 2), (2, 2)]]).triangles.shape
    (7, 3)
    """
    _check_options(fill_rule, refine)
    method = _check_method(method)
    polygon = read_polygon(rings)
    points = None if points is None else list(points)
    try:
        result = (_triangulate_strict(polygon, method) if fill_rule is None
                  else _triangulate_filled(polygon, fill_rule, method))
    except InternalError as exc:
        raise exc.attach_input("triangulate", rings=_as_read(polygon), fill_rule=fill_rule, refine=refine,
                               points=points, method=method)
    if points:
        from .mesh.refinement import insert_points
        return insert_points(result, points)  # inserting ends with a full pass of flips
    if refine:
        from .mesh.refinement import refine as refine_triangulation
        result = refine_triangulation(result)
    return result


def triangulate_rings(rings, fill_rule="nonzero", *, refine=False):
    """Triangulate a set of rings with no outer/hole roles, under a fill rule.

    Rings may come in any order and orientation and may cross each other or themselves (font
    glyph contours, the rings of a GeoJSON MultiPolygon, islands inside holes inside outers). The
    region is the set of points whose winding number w, summed over the rings as given, satisfies
    the rule: ``"evenodd"`` w odd, ``"nonzero"`` w != 0, ``"positive"`` w > 0, ``"negative"``
    w < 0, ``"abs_geq_two"`` |w| >= 2.

    Returns
    -------
    Triangulation
        As for ``triangulate``; crossing points are new vertices after the input ones.
    """
    if fill_rule is None:
        raise InputError(f"triangulate_rings needs a fill rule, one of {FILL_RULES}")
    return triangulate(rings, fill_rule=fill_rule, refine=refine)


def _check_options(fill_rule, refine):
    check_fill_rule(fill_rule, allow_none=True)
    if refine is not False and refine is not True:
        raise InputError(f"refine must be True or False, got {refine!r}")


def _check_method(method):
    if method is None:
        return "auto"
    if not isinstance(method, str) or method not in core.METHODS:
        raise InputError(f"unknown method {method!r}; expected None or one of {core.METHODS}")
    return method


def _triangulate_strict(polygon, method="auto"):
    """The strict rule: one call of the compiled pipeline; on a failure, the error with its
    witness, or (three edges crossing at one point) the exact arrangement's boundary."""
    raw = core.triangulate_strict(polygon, ring_orientation, method)
    if not core.is_failure(raw):
        return _result(polygon, core.triangles_of(raw).copy())
    return _finish(polygon, boundary_after_failure(polygon, raw), method)


def _triangulate_filled(polygon, fill_rule, method="auto"):
    """A fill rule: the rings as given, the boundary of the exact arrangement, then the core."""
    from .triangulator.fillrule import build_fill_boundary
    return _finish(polygon, build_fill_boundary(polygon, fill_rule), method)


def _as_read(polygon):
    """The rings as read, exact, in a form ``triangulate`` takes back with the same ring roles."""
    rings = [[(polygon.xs[i], polygon.ys[i]) for i in polygon.ring_range(r)] for r in range(polygon.ring_count)]
    if polygon.is_outer == [True] + [False] * (len(rings) - 1):
        return rings
    polygons = []
    for ring, outer in zip(rings, polygon.is_outer):
        if outer or not polygons:
            polygons.append([])
        polygons[-1].append(ring)
    return {"type": "MultiPolygon", "coordinates": polygons}


def _finish(polygon, boundary, method="auto"):
    triangles = triangulate_loops(boundary.points, boundary.loops, core.loop_method(method))
    rep = np.asarray(boundary.representative, dtype=np.int64)
    array = rep[triangles].reshape(-1, 3)
    return _result(polygon, array, boundary.new_points)


def _result(polygon, triangles, new_points=()):
    """The Triangulation over the input vertices (then any new points) of `polygon`."""
    xy = polygon.exact_float_xy()
    n = len(polygon.ring_starts) and polygon.ring_starts[-1]
    if xy is not None and not new_points:
        return Triangulation(xy, triangles, None, n)  # the float array is exact
    points = list(zip(polygon.xs, polygon.ys)) + list(new_points)
    vertices = np.array([(to_float(x), to_float(y)) for x, y in points], dtype=np.float64).reshape(-1, 2)
    return Triangulation(vertices, triangles, points, n)


def _flat_rings(vertices, holes, dim):
    """Rings of (x, y) from earcut's flat coordinates and hole start indices."""
    if isinstance(dim, bool) or not isinstance(dim, (int, np.integer)) or dim < 2:
        raise InputError(f"dim must be an integer >= 2, got {dim!r}")
    flat = list(vertices.reshape(-1).tolist() if isinstance(vertices, np.ndarray) else vertices)
    if len(flat) % dim:
        raise InputError(f"{len(flat)} coordinates is not a multiple of dim={dim}")
    count = len(flat) // dim
    holes = [] if holes is None else list(np.asarray(holes).reshape(-1).tolist()
                                          if isinstance(holes, np.ndarray) else holes)
    starts = [0] + [_hole_index(h, count) for h in holes] + [count]
    if any(b < a for a, b in zip(starts, starts[1:])):
        raise InputError(f"hole indices must increase and lie in [0, {count}]: {holes}")
    points = [flat[i * dim:(i + 1) * dim] for i in range(count)]
    return [points[a:b] for a, b in zip(starts, starts[1:])]


def _hole_index(h, count):
    if isinstance(h, bool) or not isinstance(h, (int, np.integer)) or not 0 <= h <= count:
        raise InputError(f"hole index {h!r} is not a vertex index in [0, {count}]")
    return int(h)


def _project_planar(rings):
    """Drop the coordinate of the largest component of the outer ring's Newell normal (exactly)."""
    outer = rings[0] if rings else []
    normal = [Fraction(0)] * 3
    for i, p in enumerate(outer):
        q = outer[(i + 1) % len(outer)]
        try:
            a = [Fraction(v) for v in p[:3]]
            b = [Fraction(v) for v in q[:3]]
        except (TypeError, ValueError, OverflowError):
            raise InputError(f"vertex {i} has a coordinate that is not a finite real: {p!r}") from None
        normal[0] += (a[1] - b[1]) * (a[2] + b[2])
        normal[1] += (a[2] - b[2]) * (a[0] + b[0])
        normal[2] += (a[0] - b[0]) * (a[1] + b[1])
    drop = max(range(3), key=lambda k: (abs(normal[k]), k == 2))
    keep = {0: (1, 2), 1: (2, 0), 2: (0, 1)}[drop]  # cyclic order: seen from +axis, turns are kept
    if normal[drop] < 0:
        keep = keep[::-1]  # seen from the normal's side, so that the triangles face the normal
    return [[(p[keep[0]], p[keep[1]]) for p in ring] for ring in rings]


def earcut(vertices, holes=None, dim=2):
    """Drop-in for mapbox/earcut's flat API: triangle vertex indices as a flat list.

    Parameters
    ----------
    vertices : sequence of numbers
        Flat coordinates ``[x0, y0, x1, y1, ...]`` (``dim`` numbers a vertex).
    holes : sequence of int, optional
        Index (in vertices, not coordinates) where each hole starts.
    dim : int
        Coordinates per vertex. With 2, the (x, y) plane. With 3 or more, the polygon is taken
        as planar in 3-D and projected exactly by dropping the coordinate of the largest
        component of its Newell normal (coordinates beyond the third are ignored); the indices
        are unchanged and the triangles turn counter-clockwise seen from the normal's side.

    Returns
    -------
    list of int
        Three indices a triangle, as earcut returns them; unlike earcut, exact and conforming.

    Examples
    --------
    >>> indices = earcut([0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 2, 1, 2, 2], holes=[4])
    >>> len(indices) // 3  # n + 2 h - 2 triangles for n vertices and h holes
    7
    >>> len(earcut([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0], dim=3))  # a square in the plane z = 0
    6
    """
    rings = _flat_rings(vertices, holes, dim)
    rings = _project_planar(rings) if dim >= 3 else rings
    return triangulate(rings).flat()


def triangulate_float64(vertices, ring_end_indices):
    """The mapbox_earcut form: (n, 2) float64 vertices and each ring's end index; flat uint32 indices.

    Examples
    --------
    >>> flat = triangulate_float64(np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float), [4])
    >>> flat.dtype, len(flat), sorted(set(flat.tolist()))
    (dtype('uint32'), 6, [0, 1, 2, 3])
    """
    array = np.asarray(vertices)
    if array.ndim != 2 or array.shape[1] != 2:
        raise InputError(f"vertices must have shape (n, 2), got {array.shape}")
    ends = np.asarray(ring_end_indices).reshape(-1)
    if ends.dtype.kind not in "iu":
        raise InputError(f"ring end indices must be integers, got {ends.dtype}: {ends.tolist()[:5]}")
    ends = [int(e) for e in ends.tolist()]
    starts = [0] + ends[:-1]
    if ends and ends[-1] != len(array) or any(b < a for a, b in zip(starts, ends)):
        raise InputError(f"ring end indices must increase and end at {len(array)}: {ends}")
    rings = [array[a:b] for a, b in zip(starts, ends)]
    flat = triangulate(rings).triangles.reshape(-1)
    return flat.astype(np.uint32)
