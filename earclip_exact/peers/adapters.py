"""One adapter per peer triangulator, shared by ``compare``, ``fuzz`` and the benchmarks.

Every adapter takes rings (lists of ``(x, y)``, ring 0 outer, the others holes) and is split in
two so that a benchmark times the peer alone: ``prepare(rings)`` converts the input and returns
``(call, finish)``; ``call()`` runs only the peer; ``finish(raw)`` turns its raw answer into the
one answer form::

    {"triangles": index triples into ``vertices`` (or coordinate triples when "coordinates"),
     "vertices": [[x, y], ...] or None (None: indices into the input vertices, ring by ring),
     "coordinates": bool}

``run(name, rings)`` does all three. Peers are imported inside the adapters only, so importing
this module needs none of them. Where a peer needs help (Triangle a point inside each hole,
manifold3d oriented rings, shapely's clockwise triangles) the help is decided exactly.
"""
from fractions import Fraction

import numpy as np

MODULES = {"mapbox_earcut": "mapbox_earcut", "earcut_py": "earcut", "triangle": "triangle",
           "shapely": "shapely", "manifold3d": "manifold3d"}


def flat_vertices(rings):
    """The input vertices, ring by ring, as an (n, 2) float64 array."""
    return np.array([p for ring in rings for p in ring], dtype=np.float64).reshape(-1, 2)


def index_triples(raw):
    return {"triangles": np.asarray(raw, dtype=np.int64).reshape(-1, 3).tolist(), "vertices": None,
            "coordinates": False}


def prepare_mapbox_earcut(rings):
    import mapbox_earcut
    vertices = flat_vertices(rings)
    ends = np.cumsum([len(ring) for ring in rings]).astype(np.uint32)
    return (lambda: mapbox_earcut.triangulate_float64(vertices, ends)), index_triples


def earcut_flat(rings):
    """earcut's flat coordinates and hole start indices."""
    flat = flat_vertices(rings).reshape(-1).tolist()
    holes = np.cumsum([len(ring) for ring in rings])[:-1].tolist()
    return flat, holes


def prepare_earcut_py(rings):
    import earcut
    flat, holes = earcut_flat(rings)
    return (lambda: earcut.earcut(flat, holes or None, 2)), index_triples


def prepare_shapely(rings):
    import shapely
    polygon = shapely.Polygon(rings[0], rings[1:])

    def finish(result):
        # shapely's triangles are clockwise: turn each counter-clockwise, deciding exactly
        triples = [counter_clockwise(list(t.exterior.coords)[:3]) for t in getattr(result, "geoms", [])]
        return {"triangles": triples, "vertices": None, "coordinates": True}

    return (lambda: shapely.constrained_delaunay_triangles(polygon)), finish


def prepare_manifold3d(rings):
    """manifold3d wants outer rings counter-clockwise, holes clockwise and no closing points."""
    import manifold3d
    polys, rows, start = [], [], 0
    for k, ring in enumerate(rings):
        body = list(map(tuple, ring))
        if len(body) > 1 and body[0] == body[-1]:
            body = body[:-1]
        order = list(range(len(body)))
        area = _double_area(body)
        if (area < 0) if k == 0 else (area > 0):
            order.reverse()
        polys.append(np.array([body[i] for i in order], dtype=np.float64).reshape(-1, 2))
        rows.extend(start + i for i in order)
        start += len(ring)
    rows = np.array(rows, dtype=np.int64)

    def finish(raw):
        tri = np.asarray(raw, dtype=np.int64).reshape(-1, 3)
        return {"triangles": rows[tri].tolist(), "vertices": None, "coordinates": False}

    return (lambda: manifold3d.triangulate(polys)), finish


def prepare_triangle(rings, merge_duplicates=False):
    """Triangle's constrained Delaunay triangulation of the rings' PSLG ('p': no quality points).

    Triangle needs a point inside each hole: ``hole_points`` proves each seed exactly. With
    `merge_duplicates`, vertices equal in both coordinates are merged and zero-length or repeated
    segments dropped first (Triangle crashes on some of those; the fuzzer wants to see that, a
    comparison wants the answer). Triangle may add vertices where segments cross: they come back
    in ``vertices``, as Steiner points.
    """
    import triangle
    if merge_duplicates:
        index, segments = {}, set()
        for ring in rings:
            ids = [index.setdefault((float(x), float(y)), len(index)) for x, y in ring]
            segments.update((min(a, b), max(a, b)) for a, b in zip(ids, ids[1:] + ids[:1]) if a != b)
        vertices, segments = np.array(list(index), dtype=np.float64).reshape(-1, 2), sorted(segments)
    else:
        vertices, segments, start = flat_vertices(rings), [], 0
        for ring in rings:
            n = len(ring)
            segments.extend([start + k, start + (k + 1) % n] for k in range(n))
            start += n
    data = {"vertices": vertices, "segments": np.array(segments, dtype=np.int32).reshape(-1, 2)}
    holes = [p for ring in rings[1:] for p in hole_points(ring)]
    if holes:
        data["holes"] = np.array(holes, dtype=np.float64)

    def call():
        if len(vertices) < 3 or not len(segments):
            return {"vertices": vertices, "triangles": np.zeros((0, 3), dtype=np.int64)}
        return triangle.triangulate(data, "p")

    def finish(out):
        tris = out.get("triangles", np.zeros((0, 3), dtype=np.int64))
        return {"triangles": np.asarray(tris).tolist(), "vertices": np.asarray(out["vertices"]).tolist(),
                "coordinates": False}

    return call, finish


PREPARE = {"mapbox_earcut": prepare_mapbox_earcut, "earcut_py": prepare_earcut_py,
           "triangle": prepare_triangle, "shapely": prepare_shapely, "manifold3d": prepare_manifold3d}


def run(name, rings, **options):
    """The answer dict of peer `name` on `rings` (see the module docstring)."""
    call, finish = PREPARE[name](rings, **options)
    return finish(call())


def counter_clockwise(corners):
    """The three corners in counter-clockwise order, decided exactly (as given when collinear).

    Examples
    --------
    >>> counter_clockwise([(0, 0), (0, 1), (1, 0)])
    [(1, 0), (0, 1), (0, 0)]
    """
    from predicates import orient2d
    return corners[::-1] if orient2d(*corners) < 0 else corners


def _double_area(ring):
    pts = [(Fraction(x), Fraction(y)) for x, y in ring]
    return sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(pts, pts[1:] + pts[:1]))


def hole_points(ring):
    """Float points strictly inside a ring, one per triangle of it, each proved exactly.

    Triangulates the ring alone with earclip_exact and keeps the rounded centroid of each of its
    triangles when it is still strictly inside that triangle (``orient2d``). One point per
    triangle, not per ring, so that every lobe of a ring that touches itself gets a seed; a ring
    that is not a polygon by itself gets none.
    """
    from predicates import orient2d

    from ..api import triangulate
    from ..errors import EarclipError
    try:
        t = triangulate([ring])
    except EarclipError:
        return []
    pts = [(Fraction(x), Fraction(y)) for x, y in t.exact_vertices]
    seeds = []
    for a, b, c in t.triangles.tolist():
        q = (float((pts[a][0] + pts[b][0] + pts[c][0]) / 3), float((pts[a][1] + pts[b][1] + pts[c][1]) / 3))
        if all(orient2d(pts[u], pts[v], q) > 0 for u, v in ((a, b), (b, c), (c, a))):
            seeds.append([q[0], q[1]])
    return seeds
