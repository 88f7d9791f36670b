"""The public API: triangulate, and earcut's flat forms for people switching from earcut."""
import numpy as np

from .boundary import build_boundary
from .bridge import bridge_holes
from .clip import clip_ring
from .errors import InputError
from .inputs import read_polygon
from .result import Triangulation

FILL_RULES = ("evenodd", "nonzero", "positive", "negative", "abs_geq_two")


def triangulate(rings, *, fill_rule=None, refine=False):
    """Triangulate a polygon with holes exactly.

    Parameters
    ----------
    rings : list of rings, GeoJSON mapping, or object with ``__geo_interface__``
        A list of rings, each a sequence of ``(x, y)`` or an (n, 2) array; the first ring is the
        outer boundary and the rest are holes (orientation does not matter; the closing point may
        be repeated). A GeoJSON Polygon or MultiPolygon (a shapely geometry, for instance).
        Coordinates are finite reals: float, int, numpy scalars or ``fractions.Fraction``.
    fill_rule : None
        None is the strict rule: outer rings are turned counter-clockwise, holes clockwise, and the
        winding number w of the rings must be 0 or 1 everywhere; the region is {w = 1}.
    refine : bool
        Not yet available (raises NotImplementedError when True).

    Returns
    -------
    Triangulation
        ``triangles`` index ``vertices``, whose first rows are the input vertices in input order.
        Every triangle is counter-clockwise with positive area; the triangles tile the region
        exactly; every input vertex on the region's boundary is a corner of the triangles there.

    Raises
    ------
    InputError
        Unusable input: not numbers, NaN or infinity, wrong shapes, an unknown option.
    InvalidPolygonError
        The winding number is outside {0, 1} somewhere; carries an exact ``witness`` point.

    Examples
    --------
    >>> t = triangulate([[(0, 0), (2, 0), (2, 2), (0, 2)]])
    >>> t.triangles.tolist()
    [[3, 0, 1], [1, 2, 3]]
    >>> triangulate([[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (1, 2), (2, 2)]]).triangles.shape
    (7, 3)
    """
    if fill_rule is not None:
        if fill_rule not in FILL_RULES:
            raise InputError(f"unknown fill_rule {fill_rule!r}; expected None or one of {FILL_RULES}")
        raise NotImplementedError("fill rules are not implemented yet")
    if refine not in (False, True):
        raise InputError(f"refine must be True or False, got {refine!r}")
    if refine:
        raise NotImplementedError("refinement is not implemented yet")
    polygon = read_polygon(rings)
    boundary = build_boundary(polygon)
    linked, starts = bridge_holes(boundary)
    triangles = []
    rep = boundary.representative
    for start in starts:
        triangles.extend((rep[a], rep[b], rep[c]) for a, b, c in clip_ring(linked, start, boundary.points))
    return _result(polygon, triangles)


def _result(polygon, triangles):
    points = list(zip(polygon.xs, polygon.ys))
    vertices = np.array([(float(x), float(y)) for x, y in points], dtype=np.float64).reshape(-1, 2)
    array = np.array(triangles, dtype=np.int64).reshape(-1, 3)
    return Triangulation(vertices, array, points, len(points))
