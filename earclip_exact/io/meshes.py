"""A Triangulation as mesh objects (trimesh, meshio, shapely, GeoJSON) and as mesh files by suffix.

Every writer keeps the vertex rows as they are (input vertices first, in input order; unused rows
included), so that indices stay meaningful; floats are written so that they read back exactly
(shortest round-trip form in text formats, float64 in binary ones). The 3-D formats get z = 0.
This module moves data only; it decides nothing about geometry. meshio (for .obj .ply .stl .off
.vtk), trimesh and shapely are optional: ``pip install 'earclip-exact[mesh]'``.
"""
from __future__ import annotations

import json
import os
import sys
from collections.abc import Callable
from fractions import Fraction
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
import numpy.typing as npt

from ..errors import InputError, OptionalDependencyError

if TYPE_CHECKING:
    from ..result import Triangulation

__all__ = ["SUFFIXES", "write_mesh", "mesh_writer", "json_document", "geojson_document",
           "geo_interface", "wkt_text", "to_trimesh", "to_meshio", "to_shapely"]

MESHIO_FORMATS = {".obj": "obj", ".ply": "ply", ".stl": "stl", ".off": "off", ".vtk": "vtk"}
TRIANGLE_SUFFIXES = (".node", ".ele", ".poly")


def json_document(t: Triangulation) -> dict[str, Any]:
    """The JSON form: float vertices, index triples, the exact new vertices as strings, and the
    fill rule (``validate`` and ``render`` read it)."""
    document: dict[str, Any] = {"vertices": t.vertices.tolist(), "triangles": t.triangles.tolist()}
    if getattr(t, "fill_rule", None) is not None:
        document["fill_rule"] = t.fill_rule
    if len(t.vertices) > t.n_input:
        document["exact_new_vertices"] = _exact_new_vertices(t)
    return document


def _exact_new_vertices(t: Triangulation) -> list[list[str]]:
    """The rows after the input ones exactly, as ``"p/q"`` strings (``Fraction`` reads them)."""
    if len(t.vertices) == t.n_input:
        return []
    return [[str(Fraction(x)), str(Fraction(y))] for x, y in t.points[t.n_input:]]


def _triangle_rings(t: Triangulation) -> list[list[list[list[float]]]]:
    """Each triangle as a closed GeoJSON ring (counter-clockwise, as RFC 7946 wants exteriors)."""
    v = t.vertices.tolist()
    return [[[v[a], v[b], v[c], v[a]]] for a, b, c in t.triangles.tolist()]


def geo_interface(t: Triangulation) -> dict[str, Any]:
    """``__geo_interface__``: a GeoJSON MultiPolygon with one polygon a triangle."""
    return {"type": "MultiPolygon", "coordinates": _triangle_rings(t)}


def geojson_document(t: Triangulation) -> dict[str, Any]:
    """A FeatureCollection, one Polygon feature a triangle, its vertex indices as properties.

    ``geopandas.read_file`` gives a GeoDataFrame with a row a triangle and columns v0, v1, v2.
    """
    features = [{"type": "Feature", "id": k, "geometry": {"type": "Polygon", "coordinates": ring},
                 "properties": {"v0": a, "v1": b, "v2": c}}
                for k, (ring, (a, b, c)) in enumerate(zip(_triangle_rings(t), t.triangles.tolist()))]
    return {"type": "FeatureCollection", "features": features}


def wkt_text(t: Triangulation) -> str:
    """Well-known text: a MULTIPOLYGON of the triangles (``MULTIPOLYGON EMPTY`` for none)."""
    v = [f"{x!r} {y!r}" for x, y in t.vertices.tolist()]
    parts = [f"(({v[a]}, {v[b]}, {v[c]}, {v[a]}))" for a, b, c in t.triangles.tolist()]
    return "MULTIPOLYGON " + (f"({', '.join(parts)})" if parts else "EMPTY")


def _points_3d(t: Triangulation) -> npt.NDArray[np.float64]:
    return np.column_stack([t.vertices, np.zeros(len(t.vertices))]).astype(np.float64).reshape(-1, 3)


def to_trimesh(t: Triangulation) -> Any:
    """A ``trimesh.Trimesh`` in the plane z = 0, rows and faces as they are (``process=False``)."""
    trimesh = _require("trimesh", "to_trimesh")
    return trimesh.Trimesh(vertices=_points_3d(t), faces=t.triangles.copy(), process=False)


def to_meshio(t: Triangulation, dim: Literal[2, 3] = 3) -> Any:
    """A ``meshio.Mesh`` with one "triangle" cell block; points in 3-D (z = 0) or, dim=2, in 2-D."""
    meshio = _require("meshio", "to_meshio")
    if dim not in (2, 3):
        raise InputError(f"dim must be 2 or 3, got {dim!r}")
    points = _points_3d(t) if dim == 3 else t.vertices.copy()
    return meshio.Mesh(points, [("triangle", t.triangles.copy())])


def to_shapely(t: Triangulation) -> Any:
    """A ``shapely.MultiPolygon`` of the triangles (each counter-clockwise), built vectorized."""
    shapely = _require("shapely", "to_shapely")
    corners = t.vertices[t.triangles].reshape(-1, 3, 2)
    return shapely.multipolygons(shapely.polygons(corners))  # shapely closes each ring


def _require(module: str, what: str) -> Any:
    import importlib
    try:
        return importlib.import_module(module)
    except ImportError:
        name = module.split(".")[0]
        raise OptionalDependencyError(
            f"{what} needs {name}: pip install 'earclip-exact[mesh]' (or pip install {name})") from None


# Files -------------------------------------------------------------------------------------------

def mesh_writer(path: str | os.PathLike[str]) -> Callable[[Triangulation], list[str]]:
    """The writer for a path, chosen by its suffix (``"-"``: JSON on standard output).

    Raises InputError for an unknown suffix, before any work is done, so that the CLI can check
    ``-o`` first.
    """
    text = os.fspath(path)
    if text == "-":
        return lambda t: _write_text("-", json.dumps(json_document(t), separators=(",", ":")))
    suffix = os.path.splitext(text)[1].lower()
    if suffix == ".json":
        return lambda t: _write_text(text, json.dumps(json_document(t), separators=(",", ":")))
    if suffix == ".geojson":
        return lambda t: _write_text(text, json.dumps(geojson_document(t), separators=(",", ":")))
    if suffix == ".wkt":
        return lambda t: _write_text(text, wkt_text(t))
    if suffix == ".npz":
        return lambda t: _write_npz(text, t)
    if suffix in TRIANGLE_SUFFIXES:
        return lambda t: _write_triangle_files(text[:-len(suffix)], t)
    if suffix in MESHIO_FORMATS:
        _require("meshio", f"writing {suffix}")
        fmt = MESHIO_FORMATS[suffix]
        return lambda t: _write_meshio(text, fmt, t)
    raise InputError(f"unknown output suffix {suffix or '(none)'!r}; expected one of "
                     f"{' '.join(SUFFIXES)}", where=text)


def write_mesh(path: str | os.PathLike[str], t: Triangulation) -> list[str]:
    """Write a triangulation to a file whose suffix names the format; return the paths written.

    Suffixes: ``.json`` (``{"vertices", "triangles"}``, as the CLI has always written),
    ``.geojson`` (a FeatureCollection of triangles), ``.wkt`` (a MULTIPOLYGON), ``.npz``
    (``vertices``, ``triangles``, ``n_input``, ``exact_new_vertices``), ``.obj`` ``.ply`` ``.stl``
    ``.off`` ``.vtk`` (through meshio; STL stores no shared vertices nor unused ones), and
    Triangle's ``.node`` / ``.ele`` / ``.poly`` (any of the three writes all three next to each
    other, 0-based; the ``.poly`` holds the boundary edges as segments, no hole points).

    Examples
    --------
    >>> import tempfile, os
    >>> from earclip_exact import triangulate
    >>> t = triangulate([[(0, 0), (2, 0), (2, 2), (0, 2)]])
    >>> folder = tempfile.mkdtemp()
    >>> [os.path.basename(p) for p in write_mesh(os.path.join(folder, "square.node"), t)]
    ['square.node', 'square.ele', 'square.poly']
    """
    return mesh_writer(path)(t)


SUFFIXES = (".json", ".geojson", ".wkt", ".npz") + tuple(MESHIO_FORMATS) + TRIANGLE_SUFFIXES


def _write_text(path: str, text: str) -> list[str]:
    if path == "-":
        sys.stdout.write(text + "\n")
        return []
    try:
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text + "\n")
    except OSError as exc:
        raise InputError(f"cannot write the file ({exc.strerror or exc})", where=path) from None
    return [path]


def _write_npz(path: str, t: Triangulation) -> list[str]:
    exact = _exact_new_vertices(t)
    try:
        with open(path, "wb") as handle:
            np.savez(handle, vertices=t.vertices, triangles=t.triangles,
                     n_input=np.int64(t.n_input),
                     exact_new_vertices=np.array(exact, dtype=str).reshape(-1, 2))
    except OSError as exc:
        raise InputError(f"cannot write the file ({exc.strerror or exc})", where=path) from None
    return [path]


def _write_meshio(path: str, fmt: str, t: Triangulation) -> list[str]:
    mesh = to_meshio(t)
    try:
        mesh.write(path, file_format=fmt)
    except OSError as exc:
        raise InputError(f"cannot write the file ({exc.strerror or exc})", where=path) from None
    return [path]


def _boundary_edges(t: Triangulation) -> list[tuple[int, int]]:
    """Directed edges of exactly one triangle whose reverse is in none: the region's boundary."""
    directed = [(int(a), int(b)) for tri in t.triangles.tolist()
                for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0]))]
    present = set(directed)
    return [(a, b) for a, b in directed if (b, a) not in present]


def _write_triangle_files(base: str, t: Triangulation) -> list[str]:
    """Triangle's formats: base.node (vertices, boundary marker), base.ele, base.poly (segments)."""
    segments = _boundary_edges(t)
    on_boundary = {v for edge in segments for v in edge}
    node = [f"{len(t.vertices)} 2 0 1"]
    node += [f"{i} {x!r} {y!r} {int(i in on_boundary)}" for i, (x, y) in enumerate(t.vertices.tolist())]
    ele = [f"{len(t.triangles)} 3 0"]
    ele += [f"{k} {a} {b} {c}" for k, (a, b, c) in enumerate(t.triangles.tolist())]
    poly = ["0 2 0 1", f"{len(segments)} 1"]  # 0 vertices: they are in the .node file
    poly += [f"{k} {a} {b} 1" for k, (a, b) in enumerate(segments)]
    poly += ["0"]  # no hole points
    written: list[str] = []
    for suffix, lines in ((".node", node), (".ele", ele), (".poly", poly)):
        written += _write_text(base + suffix, "\n".join(lines))
    return written
