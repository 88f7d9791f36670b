"""Adapters: call one triangulator on rings and return its answer in one form.

Each adapter takes rings (lists of ``(x, y)``) and returns a dict with ``triangles`` (a list of
index triples into ``vertices``) and ``vertices`` (a list of ``[x, y]``, or None when the indices
refer to the concatenated input vertices, ring by ring). They run inside the worker subprocess
(``fuzz.worker``), never in the fuzzing process, so a crash takes down only the worker.

A user target is any ``"module:function"`` whose function takes rings and returns an (m, 3)
index array into the concatenated input vertices, a flat list of 3m indices, or such a dict.
"""
import importlib

import numpy as np

from .oracle import oriented_rings


def flat_vertices(rings):
    return np.array([p for ring in rings for p in ring], dtype=np.float64).reshape(-1, 2)


def run_earclip_exact(rings):
    from earclip_exact import triangulate
    return {"triangles": triangulate(rings).triangles.tolist(), "vertices": None}


def run_mapbox_earcut(rings):
    import mapbox_earcut
    ends = np.cumsum([len(r) for r in rings]).astype(np.uint32)
    flat = mapbox_earcut.triangulate_float64(flat_vertices(rings), ends)
    return {"triangles": np.asarray(flat, dtype=np.int64).reshape(-1, 3).tolist(), "vertices": None}


def run_earcut_py(rings):
    import earcut
    data = flat_vertices(rings).reshape(-1).tolist()
    holes = np.cumsum([len(r) for r in rings])[:-1].tolist()
    flat = earcut.earcut(data, holes or None, 2)
    return {"triangles": np.asarray(flat, dtype=np.int64).reshape(-1, 3).tolist(), "vertices": None}


def run_manifold3d(rings):
    import manifold3d
    # manifold wants outer rings counter-clockwise and holes clockwise
    oriented = oriented_rings(rings)
    flips = [list(map(tuple, a)) != list(map(tuple, b)) for a, b in zip(rings, oriented)]
    tris = manifold3d.triangulate([np.array(r, dtype=np.float64).reshape(-1, 2) for r in oriented])
    # map indices of the re-oriented rings back to the input order
    index, start = [], 0
    for ring, flipped in zip(rings, flips):
        n = len(ring)
        index.extend(start + (n - 1 - k if flipped else k) for k in range(n))
        start += n
    index = np.array(index, dtype=np.int64)
    return {"triangles": index[np.asarray(tris, dtype=np.int64).reshape(-1, 3)].tolist(), "vertices": None}


def run_shapely(rings):
    import shapely
    polygon = shapely.Polygon(rings[0], rings[1:])
    result = shapely.constrained_delaunay_triangles(polygon)
    # shapely's triangles are clockwise: turn each counter-clockwise, deciding exactly
    triples = [counter_clockwise(list(t.exterior.coords)[:3]) for t in getattr(result, "geoms", [])]
    return {"triangles": triples, "vertices": None, "coordinates": True}


def counter_clockwise(corners):
    """Return three corners in counter-clockwise order (as given when their area is zero)."""
    from fractions import Fraction
    a, b, c = [(Fraction(x), Fraction(y)) for x, y in corners]
    return corners[::-1] if cross(a, b, c) < 0 else corners


def hole_points(ring):
    """Return float points strictly inside a ring, one per triangle of it, proved exactly.

    Triangulates the ring alone with earclip_exact and takes the rounded centroid of each of its
    triangles that is still strictly inside that triangle (checked with Fractions). One point per
    triangle, not per ring, so that every lobe of a ring that touches itself gets a seed.
    """
    from fractions import Fraction

    from earclip_exact import triangulate
    try:
        t = triangulate([ring])
    except Exception:
        return []
    pts = [(Fraction(x), Fraction(y)) for x, y in t.points]
    seeds = []
    for a, b, c in t.triangles.tolist():
        cx = float((pts[a][0] + pts[b][0] + pts[c][0]) / 3)
        cy = float((pts[a][1] + pts[b][1] + pts[c][1]) / 3)
        q = (Fraction(cx), Fraction(cy))
        if all(cross(pts[u], pts[v], q) > 0 for u, v in ((a, b), (b, c), (c, a))):
            seeds.append([cx, cy])
    return seeds


def cross(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def run_triangle(rings):
    import triangle
    vertices = flat_vertices(rings)
    segments, start = [], 0
    for ring in rings:
        n = len(ring)
        segments.extend([start + k, start + (k + 1) % n] for k in range(n))
        start += n
    data = {"vertices": vertices, "segments": np.array(segments, dtype=np.int32).reshape(-1, 2)}
    holes = [p for ring in rings[1:] for p in hole_points(ring)]
    if holes:
        data["holes"] = np.array(holes, dtype=np.float64)
    out = triangle.triangulate(data, "p")
    tris = out.get("triangles", np.zeros((0, 3), dtype=np.int64))
    return {"triangles": np.asarray(tris).tolist(), "vertices": np.asarray(out["vertices"]).tolist()}


def run_selftest_hang(rings):
    """A target that never answers, to test that hangs are recorded."""
    import time
    while True:
        time.sleep(1)


def run_selftest_crash(rings):
    """A target that kills its process, to test that crashes are recorded."""
    import os
    os.abort()


def run_selftest_memory(rings):
    """A target that allocates without bound, to test the memory cap."""
    hog = []
    while True:
        hog.append(bytearray(1 << 26))


def run_selftest_wrong(rings):
    """A target that answers with one fixed triangle: wrong for almost every polygon."""
    return {"triangles": [[0, 1, 2]], "vertices": None}


BUILTIN = {
    "earclip_exact": run_earclip_exact,
    "mapbox_earcut": run_mapbox_earcut,
    "earcut_py": run_earcut_py,
    "triangle": run_triangle,
    "shapely": run_shapely,
    "manifold3d": run_manifold3d,
    "selftest_hang": run_selftest_hang,
    "selftest_crash": run_selftest_crash,
    "selftest_memory": run_selftest_memory,
    "selftest_wrong": run_selftest_wrong,
}
PEER_MODULES = {"mapbox_earcut": "mapbox_earcut", "earcut_py": "earcut", "triangle": "triangle",
                "shapely": "shapely", "manifold3d": "manifold3d", "earclip_exact": "earclip_exact"}


def resolve(name):
    """Return the adapter function for a built-in target name or a ``module:function`` spec."""
    if name in BUILTIN:
        return BUILTIN[name]
    module, sep, attr = name.partition(":")
    if not sep:
        raise ValueError(f"unknown target {name!r}: use one of {', '.join(BUILTIN)} or module:function")
    if not module or not attr:
        raise ValueError(f"target {name!r} is not of the form module:function")
    function = getattr(importlib.import_module(module), attr, None)
    if not callable(function):
        raise ValueError(f"module {module!r} has no function {attr!r}")
    return lambda rings: normalize_answer(function(rings))


def normalize_answer(answer):
    """Turn a user function's answer (array, flat list, or dict) into the adapters' dict."""
    if isinstance(answer, dict):
        return answer
    if hasattr(answer, "triangles"):  # a Triangulation-like object
        return {"triangles": np.asarray(answer.triangles).tolist(),
                "vertices": np.asarray(answer.vertices).tolist()}
    return {"triangles": np.asarray(answer, dtype=np.int64).reshape(-1, 3).tolist(), "vertices": None}
