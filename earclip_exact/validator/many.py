"""Validating many polygons in one call: ``validate_many`` on the columnar batch form.

The batch form is ``triangulate_many``'s: one ``vertices (K, 2)`` table and one ``triangles (M, 3)``
table of indices into it, with ``vertex_offsets`` and ``triangle_offsets`` (P + 1 each) cutting
them into per-polygon blocks, and the P input polygons beside them. Everything float-exact goes to
the compiled proof in one call (the GIL released); each polygon it does not prove goes to
``validate``'s exact path alone. So each polygon's report is the one ``validate`` gives it.

May import: numpy, the standard library, ``earclip_exact.errors`` and the validator's own modules.
"""
import numpy as np

from ..errors import InputError
from .compiled import PROVEN, certify
from .inputs import read_coordinates, read_rings, read_triangles
from ..fill_rules import check_fill_rule
from .validation import proven_report, validate


def validate_many(polygons, triangles, vertices=None, vertex_offsets=None, triangle_offsets=None, *,
                  allow_steiner=True, fill_rule=None):
    """Validate the triangulations of many polygons given in columns; one report per polygon.

    Parameters
    ----------
    polygons : sequence of P polygons
        Each a list of rings (as ``validate`` takes them) or a GeoJSON Polygon mapping; None for a
        polygon that has no triangulation to check.
    triangles : (M, 3) array_like of int, or a batch
        Indices into ``vertices`` (the whole table, not each block). A batch is any object with
        the attributes ``vertices``, ``triangles``, ``vertex_offsets``, ``triangle_offsets`` (and
        optionally ``status``, where nonzero means "not triangulated": that polygon's report is
        None), such as ``triangulate_many``'s result; then the other arguments are left out.
    vertices : (K, 2) array_like
        The vertices the triangles use, polygon after polygon; they are matched to the polygon's
        input vertices by exact equality (as ``validate``'s ``vertices``), the others are Steiner
        points.
    vertex_offsets, triangle_offsets : (P + 1,) array_like of int
        Polygon i owns ``vertices[vertex_offsets[i]:vertex_offsets[i + 1]]`` and
        ``triangles[triangle_offsets[i]:triangle_offsets[i + 1]]``; its triangles must index
        its own block.
    allow_steiner, fill_rule
        As for ``validate``.

    Returns
    -------
    list of ValidationReport or None

    Raises
    ------
    InputError
        On unusable input, with the polygon (and ring or triangle) it is about.

    Examples
    --------
    >>> squares = [[[[0, 0], [1, 0], [1, 1], [0, 1]]], [[[0, 0], [2, 0], [2, 2], [0, 2]]]]
    >>> vertices = [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0], [2, 0], [2, 2], [0, 2]]
    >>> reports = validate_many(squares, [[0, 1, 2], [0, 2, 3], [4, 5, 6]], vertices, [0, 4, 8], [0, 2, 3])
    >>> [r.valid for r in reports]
    [True, False]
    """
    check_fill_rule(fill_rule, allow_none=True)
    status = None
    if hasattr(triangles, "triangles") and hasattr(triangles, "vertex_offsets"):
        batch = triangles
        if vertices is not None or vertex_offsets is not None or triangle_offsets is not None:
            raise InputError("give either a batch or the arrays, not both", "triangles")
        vertices, triangles = batch.vertices, batch.triangles
        vertex_offsets, triangle_offsets = batch.vertex_offsets, batch.triangle_offsets
        status = getattr(batch, "status", None)
    if vertices is None or vertex_offsets is None or triangle_offsets is None:
        raise InputError("validate_many needs vertices, vertex_offsets and triangle_offsets (or a batch)",
                         "triangles")
    polygons = list(polygons)
    count = len(polygons)
    vo = read_offsets(vertex_offsets, count, "vertex_offsets")
    to = read_offsets(triangle_offsets, count, "triangle_offsets")
    table = read_coordinates(vertices, "vertices")
    if vo[-1] != len(table.xy):
        raise InputError(f"vertex_offsets end at {vo[-1]}, but there are {len(table.xy)} vertices", "vertex_offsets")
    _, tri = read_triangles(np.asarray(triangles) if not isinstance(triangles, list) else triangles,
                            len(table.xy))
    if to[-1] != len(tri):
        raise InputError(f"triangle_offsets end at {to[-1]}, but there are {len(tri)} triangles", "triangle_offsets")
    owner = np.repeat(np.arange(count), np.diff(to))
    local = tri - vo[owner][:, None]
    outside = np.flatnonzero(((local < 0) | (local >= np.diff(vo)[owner][:, None])).any(axis=1))
    if len(outside):
        t = int(outside[0])
        raise InputError(f"triangle {t} indexes a vertex outside its polygon's block", f"polygon {int(owner[t])}")
    if status is not None:
        status = np.asarray(status).reshape(-1)
        if len(status) != count:
            raise InputError(f"the batch has {len(status)} statuses for {count} polygons", "status")
    rings = [None] * count
    for i, polygon in enumerate(polygons):
        if polygon is None or (status is not None and status[i] != 0):
            continue
        rings[i] = read_polygon_rings(polygon, i)
    reports = [None] * count
    blocks = lambda i: (table.xy[vo[i]:vo[i + 1]], local[to[i]:to[i + 1]])
    fast = [i for i in range(count) if rings[i] is not None and fill_rule is None and table.exact is None
            and all(c.exact is None for c in rings[i])]
    if fast:
        proven = certify_blocks([rings[i] for i in fast], [blocks(i) for i in fast])
        for i, report in zip(fast, proven):
            reports[i] = report
    for i in range(count):
        if rings[i] is None or reports[i] is not None:
            continue
        rows = table.exact[vo[i]:vo[i + 1]] if table.exact is not None else table.xy[vo[i]:vo[i + 1]]
        ring_values = [c.exact if c.exact is not None else c.xy for c in rings[i]]
        try:
            reports[i] = validate(ring_values, local[to[i]:to[i + 1]], rows, allow_steiner=allow_steiner,
                                  fill_rule=fill_rule)
        except InputError as exc:
            raise InputError(str(exc), f"polygon {i}") from None
    return reports


def read_offsets(offsets, count, where):
    """(count + 1,) int64 offsets, starting at 0, never decreasing; else InputError."""
    values = np.asarray(offsets)
    if values.ndim != 1 or len(values) != count + 1 or (values.size and values.dtype.kind not in "iu"):
        raise InputError(f"expected {count + 1} integer offsets (one more than the polygons)", where)
    values = values.astype(np.int64)
    if values[0] != 0 or (np.diff(values) < 0).any():
        raise InputError("offsets must start at 0 and never decrease", where)
    return values


def read_polygon_rings(polygon, i):
    """The rings (list of Coordinates) of polygon i: a list of rings or a GeoJSON Polygon mapping."""
    if isinstance(polygon, dict):
        if polygon.get("type") != "Polygon" or not isinstance(polygon.get("coordinates"), list):
            raise InputError("a polygon mapping must be a GeoJSON Polygon with coordinates", f"polygon {i}")
        polygon = polygon["coordinates"]
    try:
        return read_rings(polygon)
    except InputError as exc:
        raise InputError(str(exc), f"polygon {i}, {exc.where}" if getattr(exc, "where", None) else f"polygon {i}") \
            from None


def certify_blocks(rings, blocks):
    """Reports (or None where not proven) of polygons given as ring Coordinates and (vertex rows, local triangles)."""
    parts, sizes, n_input, ring_sizes, n_rings, tris, n_tri = [], [], [], [], [], [], []
    for polygon_rings, (rows, tri) in zip(rings, blocks):
        ring_xy = [c.xy for c in polygon_rings]
        parts.extend(ring_xy)
        parts.append(rows)
        inputs = sum(len(a) for a in ring_xy)
        n_input.append(inputs)
        sizes.append(inputs + len(rows))
        ring_sizes.extend(len(a) for a in ring_xy)
        n_rings.append(len(ring_xy))
        tris.append(tri)
        n_tri.append(len(tri))
    xy = np.concatenate(parts) if parts else np.zeros((0, 2))
    point_offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
    starts = point_offsets[:-1]
    input_ends = starts + np.asarray(n_input, dtype=np.int64)
    # rings end to end from each polygon's first row: ring r ends where the sizes so far reach
    ring_sizes = np.asarray(ring_sizes, dtype=np.int64)
    before = np.repeat(np.cumsum(n_input) - np.asarray(n_input, dtype=np.int64), n_rings)
    ring_ends = np.repeat(starts, n_rings) + np.cumsum(ring_sizes) - before
    polygon_rings = np.concatenate([[0], np.cumsum(n_rings)]).astype(np.int64)
    status, tj, missing = certify(xy, point_offsets, input_ends, ring_ends, polygon_rings,
                                  np.concatenate(tris) if tris else np.zeros((0, 3), np.int64),
                                  np.concatenate([[0], np.cumsum(n_tri)]), input_ends, point_offsets[1:])
    out = []
    tj_of = split_by_polygon(tj, len(rings))
    missing_of = split_by_polygon(missing, len(rings))
    for k, polygon_rings_k in enumerate(rings):
        if status[k] != PROVEN:
            out.append(None)
            continue
        inputs = np.concatenate([c.xy for c in polygon_rings_k]) if polygon_rings_k else np.zeros((0, 2))
        out.append(proven_report(inputs, n_tri[k], [(int(r), int(e)) for _, e, r in tj_of[k].tolist()],
                                 missing_of[k][:, 1].tolist()))
    return out


def split_by_polygon(rows, count):
    """Rows (polygon, ...) sorted by polygon, cut into one array per polygon."""
    cuts = np.searchsorted(rows[:, 0], np.arange(count + 1)) if len(rows) else np.zeros(count + 1, dtype=np.int64)
    return [rows[cuts[k]:cuts[k + 1]] for k in range(count)]


def batch_columns(polygons, triangulations):
    """The batch form of per-polygon triangulations: (vertices, triangles, vertex_offsets, triangle_offsets).

    `triangulations[i]` is None (nothing to check) or (triangles, vertices) in any form that
    ``validate`` takes (vertices None: indices into the polygon's input vertices, or coordinates).

    A polygon's vertex block is its ``vertices`` when given, else the corners of triangles given
    as coordinates, else its input vertices (ring by ring) which its indices refer to.
    """
    table, tris, vertex_offsets, triangle_offsets = [], [], [0], [0]
    for i, (rings, found) in enumerate(zip(polygons, triangulations)):
        rows, tri = [], np.zeros((0, 3), dtype=np.int64)
        if rings is not None and found is not None:
            triangles, vertices = found
            rows = list(vertices) if vertices is not None else [p for ring in rings for p in ring]
            form, tri = read_triangles(triangles, len(rows), f"polygon {i}, triangles")
            if form == "coordinates":
                if vertices is not None:
                    raise InputError("with vertices, triangles must be indices", where=f"polygon {i}")
                rows = tri.exact if tri.exact is not None else tri.xy.tolist()
                tri = np.arange(len(rows), dtype=np.int64).reshape(-1, 3)
        table.extend(rows)
        tris.append(tri + vertex_offsets[-1])
        vertex_offsets.append(vertex_offsets[-1] + len(rows))
        triangle_offsets.append(triangle_offsets[-1] + len(tri))
    return table, np.concatenate(tris), vertex_offsets, triangle_offsets
