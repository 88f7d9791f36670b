"""The public API: triangulate and triangulate_rings (earcut's flat forms are in earcut_compat)."""
from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import numpy as np
from predicates import ring_orientation, to_float

from .triangulator import core
from .triangulator.boundary import boundary_after_failure
from .errors import InputError, InternalError
from .fill_rules import FILL_RULES, check_fill_rule
from .triangulator.inputs import read_polygon
from .result import Triangulation
from .triangulator.core import triangulate_loops
from .types import Coordinate, FillRule, Method, PolygonLike


def triangulate(rings: PolygonLike, *, fill_rule: FillRule | None = None, refine: bool = False,
                points: Iterable[tuple[Coordinate, Coordinate]] | None = None,
                method: Method | None = None, **unknown: Any) -> Triangulation:
    """Triangulate a polygon with holes exactly.

    Parameters
    ----------
    rings : list of rings, GeoJSON mapping, or object with ``__geo_interface__``
        A list of rings, each a sequence of ``(x, y)`` or an (n, 2) array; the first ring is the
        outer boundary and the rest are holes (orientation does not matter; the closing point may
        be repeated). Or a GeoJSON Polygon or MultiPolygon (a shapely geometry, for instance).
        Coordinates are finite reals: float, int, numpy scalars or ``fractions.Fraction``, of
        magnitude within the float64 range (their nearest float64 finite); larger ones raise
        InputError naming the ring and vertex. The same domain holds for ``validate``.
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
        ``vertices`` are float64, never infinite: input coordinates that are not floats are
        rounded to the nearest float64 there (two distinct exact inputs may share a value), and
        fill-rule crossing points are new rows rounded likewise; ``exact_vertices`` holds every
        vertex exactly, and ``earclip_exact.check_rounded`` decides whether the rounded mesh is
        still valid.
        Input vertices not on the boundary (spike tips, points of zero-area rings, the second of
        two equal points) are not used.

    Raises
    ------
    InputError
        Unusable input: not numbers, NaN or infinity, wrong shapes, an unknown option (an
        unknown keyword argument included).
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
    _check_options(fill_rule, refine, unknown, "triangulate",
                   ("fill_rule", "refine", "points", "method"))
    chosen = _check_method(method)
    polygon = read_polygon(rings)
    extra = None if points is None else list(points)
    try:
        result = (_triangulate_strict(polygon, chosen) if fill_rule is None
                  else _triangulate_filled(polygon, fill_rule, chosen))
    except InternalError as exc:
        raise exc.attach_input("triangulate", rings=_as_read(polygon), fill_rule=fill_rule, refine=refine,
                               points=extra, method=method)
    if extra:
        from .mesh.refinement import insert_points
        inserted: Triangulation = insert_points(result, extra)  # ends with a full pass of flips
        return inserted
    if refine:
        from .mesh.refinement import refine as refine_triangulation
        result = refine_triangulation(result)
    return result


def triangulate_rings(rings: PolygonLike, fill_rule: FillRule = "nonzero", *,
                      refine: bool = False, **unknown: Any) -> Triangulation:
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
    _check_options(fill_rule, refine, unknown, "triangulate_rings", ("fill_rule", "refine"))
    if fill_rule is None:
        raise InputError(f"triangulate_rings needs a fill rule, one of {FILL_RULES}")
    return triangulate(rings, fill_rule=fill_rule, refine=refine)


def _check_options(fill_rule: object, refine: object, unknown: dict[str, Any] | None = None,
                   function: str = "triangulate", known: tuple[str, ...] = ()) -> None:
    if unknown:
        raise InputError(f"unknown option{'s' if len(unknown) > 1 else ''} "
                         f"{', '.join(map(repr, sorted(unknown)))}; {function} takes {', '.join(known)}")
    check_fill_rule(fill_rule, allow_none=True)
    if refine is not False and refine is not True:
        raise InputError(f"refine must be True or False, got {refine!r}")


def _check_method(method: object) -> str:
    if method is None:
        return "auto"
    if not isinstance(method, str) or method not in core.METHODS:
        raise InputError(f"unknown method {method!r}; expected None or one of {core.METHODS}")
    return method


def _triangulate_strict(polygon: Any, method: str = "auto") -> Triangulation:
    """The strict rule: one call of the compiled pipeline; on a failure, the error with its
    witness, or (three edges crossing at one point) the exact arrangement's boundary."""
    raw = core.triangulate_strict(polygon, ring_orientation, method)
    if not core.is_failure(raw):
        return _result(polygon, core.triangles_of(raw).copy())
    return _finish(polygon, boundary_after_failure(polygon, raw), method)


def _triangulate_filled(polygon: Any, fill_rule: str, method: str = "auto") -> Triangulation:
    """A fill rule: the rings as given, the boundary of the exact arrangement, then the core."""
    from .triangulator.fillrule import build_fill_boundary
    result = _finish(polygon, build_fill_boundary(polygon, fill_rule), method)
    result.fill_rule = fill_rule
    return result


def _as_read(polygon: Any) -> Any:
    """The rings as read, exact, in a form ``triangulate`` takes back with the same ring roles."""
    rings = [[(polygon.xs[i], polygon.ys[i]) for i in polygon.ring_range(r)] for r in range(polygon.ring_count)]
    if polygon.is_outer == [True] + [False] * (len(rings) - 1):
        return rings
    polygons: list[list[Any]] = []
    for ring, outer in zip(rings, polygon.is_outer):
        if outer or not polygons:
            polygons.append([])
        polygons[-1].append(ring)
    return {"type": "MultiPolygon", "coordinates": polygons}


def _finish(polygon: Any, boundary: Any, method: str = "auto") -> Triangulation:
    triangles = triangulate_loops(boundary.points, boundary.loops, core.loop_method(method))
    rep = np.asarray(boundary.representative, dtype=np.int64)
    array = rep[triangles].reshape(-1, 3)
    return _result(polygon, array, boundary.new_points)


def _result(polygon: Any, triangles: Any, new_points: Any = ()) -> Triangulation:
    """The Triangulation over the input vertices (then any new points) of `polygon`."""
    xy = polygon.exact_float_xy()
    n = len(polygon.ring_starts) and polygon.ring_starts[-1]
    if xy is not None and not new_points:
        return Triangulation(xy, triangles, None, n)  # the float array is exact
    points = list(zip(polygon.xs, polygon.ys)) + list(new_points)
    vertices = np.array([(to_float(x), to_float(y)) for x, y in points], dtype=np.float64).reshape(-1, 2)
    return Triangulation(vertices, triangles, points, n)
