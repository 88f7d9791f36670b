"""Many polygons in one call: ``triangulate_many`` and its columnar result, ``TriangulationBatch``.

What it owns: turning a batch of polygons (a sequence of what ``triangulate`` accepts, a numpy
array of shapely geometries, or shapely's ragged arrays) into one float64 ragged layout, handing
that to the compiled core's batch entry for the strict rule, and sending everything the core does
not handle (other options, coordinates that are not float64, ill-formed polygons, anything
special) to ``triangulate`` polygon by polygon. So every polygon's result, or its error, is the one
``triangulate`` gives it, whatever the thread count.

May import: numpy, the standard library, the public surface (``api``, ``result``, ``errors``),
the triangulator's input reader and its core's batch entry; shapely only when the input is
shapely's.
"""
import concurrent.futures
import enum

import numpy as np

from .errors import EarclipError, InputError, InvalidPolygonError
from .triangulator.inputs import read_polygon
from .result import Triangulation

_FLOAT_EXACT = 2.0 ** 53  # integers beyond this may have been rounded on their way into float64
_CHUNK = 256  # polygons a task of the thread pool, so that a task costs more than its scheduling


class Status(enum.IntEnum):
    """What happened to one polygon of a batch (the values of ``TriangulationBatch.status``)."""

    OK = 0           #: triangulated
    REJECTED = 1     #: ill-formed (``InvalidPolygonError``, with its witness)
    INPUT_ERROR = 2  #: unusable input (``InputError``)
    MISSING = 3      #: None, an empty geometry, or a GeoJSON Feature without a geometry

    @property
    def label(self):
        """The name written to files: ``"ok"``, ``"rejected"``, ``"input_error"``, ``"missing"``."""
        return self.name.lower()


STATUS_LABELS = tuple(state.label for state in Status)


class TriangulationBatch:
    """The triangulations of a batch of P polygons, in columns.

    Attributes
    ----------
    vertices : numpy.ndarray, shape (K, 2), float64
        The vertices of every triangulated polygon, polygon after polygon; each polygon's block is
        what ``Triangulation.vertices`` is for it (its input vertices first, in input order).
    triangles : numpy.ndarray, shape (M, 3), int64
        Indices into ``vertices`` (not into each block), counter-clockwise.
    vertex_offsets, triangle_offsets : numpy.ndarray, shape (P + 1,), int64
        Polygon ``i`` owns ``vertices[vertex_offsets[i]:vertex_offsets[i + 1]]`` and
        ``triangles[triangle_offsets[i]:triangle_offsets[i + 1]]``; empty blocks for polygons
        that were not triangulated.
    n_input : numpy.ndarray, shape (P,), int64
        How many rows of each block come from the input (the rest are fill-rule crossings).
    status : numpy.ndarray, shape (P,), int8
        A ``Status`` value per polygon.
    errors : dict of int to EarclipError
        The error of each rejected or unusable polygon, by polygon index; a rejected polygon's
        ``InvalidPolygonError`` carries its exact ``witness`` and ``winding``.

    ``len(batch)`` is P; ``batch[i]`` and iteration give each polygon's ``Triangulation``, its
    error (an exception object, returned, not raised), or None for a missing polygon.
    """

    def __init__(self, vertices, triangles, vertex_offsets, triangle_offsets, n_input, status,
                 errors, exact):
        self.vertices = vertices
        self.triangles = triangles
        self.vertex_offsets = vertex_offsets
        self.triangle_offsets = triangle_offsets
        self.n_input = n_input
        self.status = status
        self.errors = errors
        self._exact = exact  # polygon index -> Triangulation, where its vertices are not all floats

    def __len__(self):
        return len(self.status)

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(len(self)))]
        count = len(self)
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
            raise TypeError(f"batch indices must be integers or slices, not {type(index).__name__}")
        i = int(index) + count if index < 0 else int(index)
        if not 0 <= i < count:
            raise IndexError(f"polygon index {index} out of range for a batch of {count}")
        state = self.status[i]
        if state == Status.MISSING:
            return None
        if state != Status.OK:
            return self.errors[i]
        if i in self._exact:
            return self._exact[i]
        v0, v1 = self.vertex_offsets[i], self.vertex_offsets[i + 1]
        vertices = self.vertices[v0:v1].copy()
        triangles = self.triangles[self.triangle_offsets[i]:self.triangle_offsets[i + 1]] - v0
        points = list(zip(vertices[:, 0].tolist(), vertices[:, 1].tolist()))
        return Triangulation(vertices, triangles, points, int(self.n_input[i]))

    def counts(self):
        """How many polygons ended in each status, as ``{"ok": ..., "rejected": ..., ...}``."""
        tally = np.bincount(self.status.astype(np.int64), minlength=len(Status))
        return {state.label: int(tally[state]) for state in Status}

    def status_labels(self):
        """Each polygon's status as a word (``Status.label``), a list of P strings."""
        return [STATUS_LABELS[s] for s in self.status.tolist()]

    def error_messages(self):
        """Each polygon's error message, or None where it has none: a list of P."""
        messages = [None] * len(self)
        for i, error in self.errors.items():
            messages[i] = str(error)
        return messages

    def to_shapely(self, geometry_collection=False):
        """Each polygon's triangles as a shapely geometry: a numpy object array of length P.

        A MultiPolygon of the triangles (the form GeoParquet, GeoPandas and GIS read), or with
        ``geometry_collection=True`` a GeometryCollection of triangle Polygons. An empty one for a
        polygon with no triangles; None for missing, rejected and unusable polygons.
        """
        import shapely
        count = len(self)
        closed = np.concatenate([self.triangles, self.triangles[:, :1]], axis=1)  # (M, 4)
        coords = self.vertices[closed.reshape(-1)]
        m = len(self.triangles)
        if geometry_collection:
            parts = shapely.polygons(coords.reshape(m, 4, 2))
            owner = np.repeat(np.arange(count), np.diff(self.triangle_offsets))
            out = np.full(count, None, dtype=object)
            out[self.status == Status.OK] = shapely.from_wkt("GEOMETRYCOLLECTION EMPTY")
            if m:
                shapely.geometrycollections(parts, indices=owner, out=out)
            return out
        # One vectorized call: each triangle a one-ring part of its polygon's MultiPolygon.
        out = shapely.from_ragged_array(
            shapely.GeometryType.MULTIPOLYGON, coords.reshape(-1, 2),
            (np.arange(0, 4 * m + 1, 4, dtype=np.int64), np.arange(m + 1, dtype=np.int64),
             self.triangle_offsets))
        out[self.status != Status.OK] = None
        return out

    def __repr__(self):
        shown = ", ".join(f"{n} {name}" for name, n in self.counts().items() if n)
        return (f"TriangulationBatch({len(self)} polygons: {shown or 'none'}; "
                f"{len(self.triangles)} triangles over {len(self.vertices)} vertices)")


def triangulate_many(polygons, *, fill_rule=None, refine=False, method=None, threads=None):
    """Triangulate many polygons; each result is the one ``triangulate`` gives, or its error.

    Parameters
    ----------
    polygons : sequence, numpy array of shapely geometries, or ragged arrays
        A sequence of anything ``triangulate`` accepts (lists of rings, GeoJSON mappings, shapely
        geometries; None for a missing polygon); a GeoJSON FeatureCollection (its features, a
        Feature without a geometry being missing); a numpy array (or GeoSeries) of shapely
        geometries; or shapely's ragged arrays, ``(coords, ring_offsets, polygon_offsets)`` or
        ``shapely.to_ragged_array``'s ``(GeometryType.POLYGON, coords, (ring_offsets,
        polygon_offsets))`` (MULTIPOLYGON too): coords ``(N, 2)``, ring offsets into coords,
        polygon offsets into the rings.
    fill_rule, refine, method
        As for ``triangulate``, the same for every polygon.
    threads : int, optional
        Threads to run on (default 1). The results do not depend on it.

    Returns
    -------
    TriangulationBatch
        Columnar vertices and triangles with offsets, a status per polygon, the errors.

    Raises
    ------
    InputError
        Only for what concerns the whole batch: an unknown option, a bad thread count, ragged
        arrays whose offsets do not fit. A bad polygon never stops the batch: its status and
        error say what is wrong with it.

    Examples
    --------
    >>> square = [[(0, 0), (2, 0), (2, 2), (0, 2)]]
    >>> bowtie = [[(0, 0), (2, 2), (2, 0), (0, 2)]]
    >>> batch = triangulate_many([square, None, bowtie])
    >>> batch
    TriangulationBatch(3 polygons: 1 ok, 1 rejected, 1 missing; 2 triangles over 4 vertices)
    >>> [Status(s).name for s in batch.status]
    ['OK', 'MISSING', 'REJECTED']
    >>> batch[0].triangles.shape, batch[1] is None, type(batch[2]).__name__
    ((2, 3), True, 'InvalidPolygonError')
    >>> batch.vertex_offsets.tolist(), batch.triangle_offsets.tolist()
    ([0, 4, 4, 4], [0, 2, 2, 2])
    """
    threads = _check_threads(threads)
    _check_options(fill_rule, refine, method)
    options = {"fill_rule": fill_rule, "refine": refine}
    if method is not None:
        options["method"] = method
    native = fill_rule is None and not refine
    plan = _plan(polygons, native)
    return _run(plan, options, native, threads, method or "auto")


# ---------------------------------------------------------------------------------------------
# The plan: which polygon goes where, and the float64 ragged arrays of those the core may take.

class _Plan:
    """Polygons sorted into missing ones, ragged float64 ones and ones for ``triangulate``.

    ``coords``, ``ring_offsets``, ``polygon_offsets`` are the ragged layout of the polygons listed
    in ``ragged`` (their batch indices); ``original(i)`` is what ``triangulate`` gets for polygon
    i. Every polygon not missing and not ragged goes to ``triangulate``.
    """

    def __init__(self, count, original):
        self.count = count
        self.original = original
        self.missing = np.zeros(count, dtype=bool)
        self.ragged = np.zeros(0, dtype=np.int64)
        self.coords = np.zeros((0, 2), dtype=np.float64)
        self.ring_offsets = np.zeros(1, dtype=np.int64)
        self.polygon_offsets = np.zeros(1, dtype=np.int64)


def _plan(polygons, for_core):
    """The plan for a batch; ``for_core=False`` skips the ragged layout nobody will read."""
    ragged = _as_ragged_tuple(polygons)
    if ragged is not None:
        return _plan_ragged(*ragged)
    if _is_shapely_array(polygons):
        return _plan_shapely(np.asarray(polygons, dtype=object), for_core)
    if isinstance(polygons, dict) and polygons.get("type") == "FeatureCollection":
        features = polygons.get("features")
        if not isinstance(features, list):
            raise InputError("a GeoJSON FeatureCollection without a list of features")
        polygons = features
    if isinstance(polygons, (str, bytes, dict)) or not hasattr(polygons, "__len__"):
        if hasattr(polygons, "__iter__") and not isinstance(polygons, (str, bytes, dict)):
            polygons = list(polygons)
        else:
            raise InputError(f"expected a sequence of polygons, got {type(polygons).__name__}")
    items = list(polygons)
    if items and all(_is_shapely(g) or g is None for g in items) and any(_is_shapely(g) for g in items):
        return _plan_shapely(_object_array(items), for_core)
    return _plan_sequence(items, for_core)


def _object_array(items):
    out = np.empty(len(items), dtype=object)
    out[:] = items
    return out


def _is_shapely(obj):
    return type(obj).__module__.startswith("shapely")


def _is_shapely_array(obj):
    if isinstance(obj, np.ndarray):
        return obj.dtype == object and obj.ndim == 1 and (
            obj.size == 0 or any(_is_shapely(g) for g in obj[:64]) or any(_is_shapely(g) for g in obj))
    return type(obj).__name__ == "GeoSeries" or type(obj).__name__ == "GeometryArray"


def _plan_sequence(items, for_core):
    """Lists of rings, GeoJSON and the rest: read each by ``read_polygon``, keep the float64 ones."""
    plan = _Plan(len(items), items.__getitem__)
    blocks, ring_sizes, polygon_rings, chosen = [], [], [], []
    for i, item in enumerate(items):
        if _is_missing(item):
            plan.missing[i] = True
            continue
        if not for_core:
            continue
        try:
            polygon = read_polygon(item)
        except EarclipError:
            continue  # triangulate gives the error
        if not _fits_core(polygon):
            continue
        xs = np.array(polygon.xs, dtype=np.float64)
        ys = np.array(polygon.ys, dtype=np.float64)
        blocks.append(np.stack([xs, ys], axis=1))
        ring_sizes.append(np.diff(polygon.ring_starts))
        polygon_rings.append(polygon.ring_count)
        chosen.append(i)
    if chosen:
        plan.ragged = np.array(chosen, dtype=np.int64)
        plan.coords = np.ascontiguousarray(np.concatenate(blocks), dtype=np.float64)
        plan.ring_offsets = _offsets(np.concatenate(ring_sizes))
        plan.polygon_offsets = _offsets(np.array(polygon_rings))
    return plan


def _is_missing(item):
    if item is None:
        return True
    if _is_shapely(item):
        return bool(getattr(item, "is_empty", False))
    if isinstance(item, dict) and item.get("type") == "Feature":
        return item.get("geometry") is None
    return False


def _fits_core(polygon):
    """Whether the core's batch entry may take this polygon: one outer ring and float coordinates."""
    if polygon.ring_count == 0 or not polygon.is_outer[0] or any(polygon.is_outer[1:]):
        return False
    return all(type(v) is float for v in polygon.xs) and all(type(v) is float for v in polygon.ys)


def _offsets(sizes):
    out = np.zeros(len(sizes) + 1, dtype=np.int64)
    np.cumsum(sizes, out=out[1:])
    return out


def _plan_shapely(geometries, for_core):
    """A numpy array of shapely geometries: Polygons (and one-part MultiPolygons) go ragged."""
    import shapely
    count = len(geometries)
    plan = _Plan(count, geometries.__getitem__)
    if count == 0:
        return plan
    type_id = shapely.get_type_id(geometries)
    plan.missing = (type_id < 0) | shapely.is_empty(geometries)
    if not for_core:
        return plan
    polygonal = ~plan.missing & ((type_id == 3) | ((type_id == 6) & (shapely.get_num_geometries(geometries) == 1)))
    chosen = np.flatnonzero(polygonal)
    if len(chosen) == 0:
        return plan
    parts = geometries[chosen]
    single = type_id[chosen] == 6
    parts[single] = shapely.get_geometry(parts[single], 0)
    _, coords, (ring_offsets, polygon_offsets) = shapely.to_ragged_array(parts, include_z=False)
    _set_ragged(plan, chosen, coords, ring_offsets, polygon_offsets)
    return plan


def _set_ragged(plan, chosen, coords, ring_offsets, polygon_offsets):
    """Keep the polygons whose coordinates are exact float64; the rest go to ``triangulate``."""
    coords = np.asarray(coords)
    ring_offsets = np.asarray(ring_offsets, dtype=np.int64)
    polygon_offsets = np.asarray(polygon_offsets, dtype=np.int64)
    first_row = ring_offsets[polygon_offsets[:-1]]
    rows = ring_offsets[polygon_offsets[1:]] - first_row
    keep = np.diff(polygon_offsets) > 0  # no rings: triangulate says what that is
    if coords.dtype.kind == "f" and coords.dtype.itemsize <= 8:
        values = coords[:, :2].astype(np.float64)
    elif coords.dtype.kind in "iu":
        values = coords[:, :2].astype(np.float64)
        too_big = np.abs(values).max(axis=1, initial=0) > _FLOAT_EXACT  # not all exact in float64
        keep &= ~_any_per_block(too_big, first_row, rows)
    else:
        return  # triangulate reads other numbers exactly, or says why it cannot
    plan.ragged = np.asarray(chosen, dtype=np.int64)[keep]
    if keep.all():
        plan.coords = np.ascontiguousarray(values)
        plan.ring_offsets = ring_offsets - ring_offsets[0]
        plan.polygon_offsets = polygon_offsets - polygon_offsets[0]
        return
    picked = np.flatnonzero(keep)
    row_index = _block_indices(first_row[picked], rows[picked])
    plan.coords = np.ascontiguousarray(values[row_index])
    ring_counts = np.diff(polygon_offsets)[picked]
    ring_index = _block_indices(polygon_offsets[:-1][picked], ring_counts)
    plan.ring_offsets = _offsets(np.diff(ring_offsets)[ring_index])
    plan.polygon_offsets = _offsets(ring_counts)


def _any_per_block(flags, starts, counts):
    """For each block of rows ``[start, start + count)``, whether any row is flagged."""
    cumulative = np.concatenate([[0], np.cumsum(flags, dtype=np.int64)])
    return cumulative[starts + counts] - cumulative[starts] > 0


def _block_indices(starts, counts):
    """The concatenation of ``arange(start, start + count)`` over the blocks, without a loop."""
    counts = np.asarray(counts, dtype=np.int64)
    total = int(counts.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    block_start_in_output = np.cumsum(counts) - counts
    return np.repeat(np.asarray(starts, dtype=np.int64) - block_start_in_output, counts) + np.arange(total)


def _as_ragged_tuple(obj):
    """``(coords, ring_offsets, polygon_offsets[, part_offsets])`` if obj is ragged arrays, else None."""
    if not isinstance(obj, tuple) or not 2 <= len(obj) <= 4:
        return None
    items = list(obj)
    if type(items[0]).__name__ == "GeometryType" or isinstance(items[0], (int, np.integer)):
        kind = int(items.pop(0))
    else:
        kind = None
    if not items or not isinstance(items[0], np.ndarray) or items[0].ndim != 2:
        return None
    if len(items) == 2 and isinstance(items[1], (tuple, list)):
        items = [items[0], *items[1]]
    if not all(isinstance(a, np.ndarray) and a.ndim == 1 for a in items[1:]):
        return None
    if kind is None:
        kind = 3 if len(items) == 3 else 6
    if kind not in (3, 6) or len(items) != (3 if kind == 3 else 4):
        raise InputError("ragged arrays must be POLYGON (coords, ring offsets, polygon offsets) "
                         "or MULTIPOLYGON (coords, ring, polygon and part offsets)")
    return items


def _check_offsets(offsets, end, what):
    if offsets.dtype.kind not in "iu":
        raise InputError(f"{what} must be integers, got {offsets.dtype}")
    offsets = offsets.astype(np.int64)
    if len(offsets) == 0 or offsets[0] != 0 or offsets[-1] != end or np.any(np.diff(offsets) < 0):
        raise InputError(f"{what} must start at 0, never decrease, and end at {end}")
    return offsets


def _plan_ragged(coords, ring_offsets, polygon_offsets, part_offsets=None):
    """Shapely's ragged layout; a MULTIPOLYGON's one-part geometries go ragged, the rest whole."""
    if coords.ndim != 2 or coords.shape[1] < 2:
        raise InputError(f"ragged coords must have shape (N, 2), got {coords.shape}")
    ring_offsets = _check_offsets(ring_offsets, len(coords), "ring offsets")
    polygon_offsets = _check_offsets(polygon_offsets, len(ring_offsets) - 1, "polygon offsets")
    coords2 = coords[:, :2]

    def rings_of(polygon):
        return [coords2[ring_offsets[r]:ring_offsets[r + 1]]
                for r in range(polygon_offsets[polygon], polygon_offsets[polygon + 1])]

    if part_offsets is None:
        plan = _Plan(len(polygon_offsets) - 1, rings_of)
        _set_ragged(plan, np.arange(plan.count), coords, ring_offsets, polygon_offsets)
        return plan
    part_offsets = _check_offsets(part_offsets, len(polygon_offsets) - 1, "part offsets")
    parts = np.diff(part_offsets)

    def original(geometry):
        return {"type": "MultiPolygon", "coordinates": [
            rings_of(p) for p in range(part_offsets[geometry], part_offsets[geometry + 1])]}

    plan = _Plan(len(part_offsets) - 1, original)
    plan.missing = parts == 0
    single = np.flatnonzero(parts == 1)
    first = part_offsets[single]
    sub_polygon_offsets = np.concatenate([[0], np.cumsum(np.diff(polygon_offsets)[first])])
    ring_index = _block_indices(polygon_offsets[first], np.diff(polygon_offsets)[first])
    sub_ring_offsets = np.concatenate([[0], np.cumsum(np.diff(ring_offsets)[ring_index])])
    row_index = _block_indices(ring_offsets[ring_index], np.diff(ring_offsets)[ring_index])
    _set_ragged(plan, single, coords[row_index], sub_ring_offsets, sub_polygon_offsets)
    return plan


# ---------------------------------------------------------------------------------------------
# Running the plan and putting the columns together.

def _run(plan, options, native, threads, method="auto"):
    count = plan.count
    status = np.full(count, Status.MISSING, dtype=np.int8)
    vertex_counts = np.zeros(count, dtype=np.int64)
    triangle_counts = np.zeros(count, dtype=np.int64)
    n_input = np.zeros(count, dtype=np.int64)
    core_ok = np.zeros(0, dtype=np.int64)
    local = np.zeros((0, 3), dtype=np.int64)
    local_offsets = np.zeros(1, dtype=np.int64)
    to_python = np.ones(count, dtype=bool)
    to_python[plan.missing] = False
    if native and len(plan.ragged):
        many = _many_f64()
        arguments = (plan.coords, plan.ring_offsets, plan.polygon_offsets, threads)
        local, local_offsets, core_status = (many(*arguments) if method == "auto"
                                             else many(*arguments, method=method))
        local = np.asarray(local, dtype=np.int64).reshape(-1, 3)
        local_offsets = np.asarray(local_offsets, dtype=np.int64)
        done = np.asarray(core_status) == 0
        core_ok = plan.ragged[done]
        to_python[core_ok] = False
        rows = np.diff(plan.ring_offsets[plan.polygon_offsets])
        status[core_ok] = Status.OK
        vertex_counts[core_ok] = rows[done]
        n_input[core_ok] = rows[done]
        triangle_counts[core_ok] = np.diff(local_offsets)[done]
    python_indices = np.flatnonzero(to_python)
    outcomes = _triangulate_each(plan.original, python_indices, options, threads)
    errors, exact = {}, {}
    for i, outcome in zip(python_indices.tolist(), outcomes):
        if isinstance(outcome, Triangulation):
            status[i] = Status.OK
            vertex_counts[i] = len(outcome.vertices)
            triangle_counts[i] = len(outcome.triangles)
            n_input[i] = outcome.n_input
            exact[i] = outcome
        else:
            status[i] = Status.REJECTED if isinstance(outcome, InvalidPolygonError) else Status.INPUT_ERROR
            errors[i] = outcome
    vertex_offsets = _offsets(vertex_counts)
    triangle_offsets = _offsets(triangle_counts)
    vertices = np.empty((vertex_offsets[-1], 2), dtype=np.float64)
    triangles = np.empty((triangle_offsets[-1], 3), dtype=np.int64)
    if len(core_ok):
        _fill_from_core(plan, local, local_offsets, core_ok, vertex_offsets, triangle_offsets,
                        vertices, triangles)
    for i, t in exact.items():
        vertices[vertex_offsets[i]:vertex_offsets[i + 1]] = t.vertices
        triangles[triangle_offsets[i]:triangle_offsets[i + 1]] = t.triangles + vertex_offsets[i]
    # Polygons whose vertices are all floats are rebuilt from the columns when asked for.
    exact = {i: t for i, t in exact.items() if len(t.vertices) > t.n_input or not _all_floats(t)}
    return TriangulationBatch(vertices, triangles, vertex_offsets, triangle_offsets, n_input,
                              status, errors, exact)


def _all_floats(t):
    return all(type(x) is float and type(y) is float for x, y in t.points)


def _fill_from_core(plan, local, local_offsets, core_ok, vertex_offsets, triangle_offsets,
                    vertices, triangles):
    """Copy the core's polygons into their blocks: coordinates as given, indices made global."""
    position = np.searchsorted(plan.ragged, core_ok)  # their places in the core's arrays
    first_row = plan.ring_offsets[plan.polygon_offsets[:-1]][position]
    rows = plan.ring_offsets[plan.polygon_offsets[1:]][position] - first_row
    vertices[_block_indices(vertex_offsets[core_ok], rows)] = plan.coords[_block_indices(first_row, rows)]
    tri_counts = np.diff(local_offsets)[position]
    source = _block_indices(local_offsets[position], tri_counts)
    shift = np.repeat(vertex_offsets[core_ok], tri_counts)
    triangles[_block_indices(triangle_offsets[core_ok], tri_counts)] = local[source] + shift[:, None]


def _triangulate_one(polygon, options):
    """``triangulate``'s result for one polygon, or the error it raised (a bug still propagates)."""
    from .api import triangulate
    try:
        return triangulate(polygon, **options)
    except (InvalidPolygonError, InputError) as exc:
        return exc


def _triangulate_each(original, indices, options, threads):
    def chunk(block):
        return [_triangulate_one(original(i), options) for i in block]

    blocks = [indices[k:k + _CHUNK].tolist() for k in range(0, len(indices), _CHUNK)]
    if threads == 1 or len(blocks) <= 1:
        return [outcome for block in blocks for outcome in chunk(block)]
    with concurrent.futures.ThreadPoolExecutor(max_workers=threads) as pool:
        return [outcome for done in pool.map(chunk, blocks) for outcome in done]


def _check_threads(threads):
    if threads is None:
        return 1
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise InputError(f"threads must be an integer >= 1 or None, got {threads!r}")
    return int(threads)


def _check_options(fill_rule, refine, method):
    """Options are checked once for the batch, by ``triangulate`` itself on an empty polygon."""
    from .api import triangulate
    options = {"fill_rule": fill_rule, "refine": refine}
    if method is not None:
        options["method"] = method
    try:
        triangulate([], **options)
    except TypeError:
        raise InputError(f"method={method!r}: this triangulate takes no method") from None


# ---------------------------------------------------------------------------------------------
# The core's batch entry, or its pure-Python stand-in.

def _many_f64():
    """The compiled core's ``triangulate_many_f64`` where it is built, else ``_fallback_many_f64``."""
    try:
        from .triangulator import core
    except ImportError:
        return _fallback_many_f64
    return getattr(core, "triangulate_many_f64", _fallback_many_f64)


def _fallback_many_f64(coords, ring_offsets, polygon_offsets, threads):
    """A pure-Python stand-in for the core's batch entry, with its signature and contract.

    Returns ``(triangles, triangle_offsets, status)``: triangles (M, 3) int64 local to each
    polygon's vertex block, offsets (P + 1,), status (P,) int8, 0 triangulated, 1 not handled
    (here: any error, or a result with new vertices), for the caller to ask ``triangulate``.
    """
    from .api import triangulate
    count = len(polygon_offsets) - 1

    def one(p):
        rings = [coords[ring_offsets[r]:ring_offsets[r + 1]]
                 for r in range(polygon_offsets[p], polygon_offsets[p + 1])]
        try:
            result = triangulate(rings)
        except EarclipError:
            return None
        return result.triangles if len(result.vertices) == result.n_input else None

    def chunk(block):
        return [one(p) for p in block]

    blocks = [range(k, min(k + _CHUNK, count)) for k in range(0, count, _CHUNK)]
    if threads > 1 and len(blocks) > 1:
        with concurrent.futures.ThreadPoolExecutor(max_workers=threads) as pool:
            results = [r for done in pool.map(chunk, blocks) for r in done]
    else:
        results = [r for block in blocks for r in chunk(block)]
    status = np.array([0 if r is not None else 1 for r in results], dtype=np.int8)
    pieces = [r if r is not None else np.zeros((0, 3), dtype=np.int64) for r in results]
    offsets = _offsets(np.array([len(r) for r in pieces], dtype=np.int64))
    triangles = np.concatenate(pieces) if pieces else np.zeros((0, 3), dtype=np.int64)
    return triangles.astype(np.int64).reshape(-1, 3), offsets, status
