"""trimesh's ``triangulate_polygon`` with the exact triangulator, and an opt-in ``install()``.

``triangulate_polygon`` has trimesh's signature and return value; ``install()`` puts it in
``trimesh.creation`` so that everything in trimesh that triangulates a polygon uses it:
``extrude_polygon``, ``revolve``'s caps, ``slice_mesh_plane``'s caps, ``Path2D.triangulate``.
Why one would: the triangles use every polygon vertex and add none (collinear runs and repeated
points kept, so the walls of an extrusion meet the caps edge to edge and the mesh is watertight),
they tile the polygon exactly, and the licence is permissive. ``engine="earcut"``, ``"manifold"``
or ``"triangle"`` still reach trimesh's own engines; ``uninstall()`` puts trimesh back.

Imports the public API only; trimesh is imported inside ``install``/``uninstall`` (the ``[mesh]``
extra), shapely not at all (a polygon is read through ``__geo_interface__``).
"""
from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from .api import triangulate
from .errors import InputError

__all__ = ["triangulate_polygon", "install", "uninstall", "is_installed", "ENGINE"]

ENGINE = "earclip_exact"
_OUR_ENGINES = (None, ENGINE, "earclip-exact")
# Triangle's switches that ask for nothing we do not do: a PSLG (p), zero-based indices (z), quiet
# or verbose (Q, V), no Steiner points on the boundary or at all (Y, YY), no iteration numbers (I).
_HARMLESS_TRIANGLE_SWITCHES = set("pzQVYI")
_ORIGINAL = "_earclip_exact_original"  # where install() keeps trimesh's own function: on ours

Result = tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]


def triangulate_polygon(polygon: Any, triangle_args: str | None = None, engine: str | None = None,
                        force_vertices: bool = False, **kwargs: Any) -> Result:
    """Triangulate a shapely Polygon or MultiPolygon exactly; trimesh's signature and return value.

    Parameters
    ----------
    polygon : shapely.geometry.Polygon or MultiPolygon, or anything with ``__geo_interface__``
        The closing point of each ring is dropped; every other vertex is a row of ``vertices``, in
        ring order (exterior, then interiors), polygon after polygon.
    triangle_args : str, optional
        Only for trimesh's ``engine="triangle"``. With this engine, switches that ask for nothing
        it does not do anyway (``p z Q V Y I``) are accepted; any other (``q``, ``a``, ``D``, ...
        ask for new vertices) raises ValueError.
    engine : str, optional
        None or ``"earclip_exact"`` for this triangulator; any other name (``"earcut"``,
        ``"manifold"``, ``"triangle"``) is passed to trimesh's own ``triangulate_polygon``.
    force_vertices : bool
        trimesh's promise that no vertex is added. Always kept under the strict rule; with a fill
        rule that creates crossing points, ValueError.
    **kwargs
        ``fill_rule`` and ``refine`` go to ``earclip_exact.triangulate``; anything else is ignored,
        as trimesh does (``extrude_polygon`` passes its keywords on to both).

    Returns
    -------
    vertices : (n, 2) float64
    faces : (m, 3) int64
        Counter-clockwise triangles indexing ``vertices``; empty arrays for an empty polygon.

    Raises
    ------
    ValueError
        ``InvalidPolygonError`` when the rings do not bound a region, ``InputError`` for bad input
        (NaN, a wrong geometry type, an unsupported ``triangle_args``).

    Examples
    --------
    >>> square = {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [2, 0], [2, 2], [0, 2], [0, 0]]]}
    >>> vertices, faces = triangulate_polygon(square)
    >>> vertices.shape, faces.shape, faces.dtype  # the collinear vertex (1, 0) is a corner
    ((5, 2), (3, 3), dtype('int64'))
    """
    if engine not in _OUR_ENGINES:
        original = _trimesh_original()
        return original(polygon, triangle_args=triangle_args, engine=engine,
                        force_vertices=force_vertices, **kwargs)
    _check_triangle_args(triangle_args)
    parts = _polygons_of(polygon)
    options = {key: kwargs[key] for key in ("fill_rule", "refine") if key in kwargs}
    vertex_blocks = [np.zeros((0, 2), dtype=np.float64)]
    face_blocks = [np.zeros((0, 3), dtype=np.int64)]
    offset = 0
    for rings in parts:
        result = triangulate(rings, **options)
        if force_vertices and len(result.vertices) > result.n_input:
            raise InputError(f"force_vertices: the fill rule {options.get('fill_rule')!r} adds "
                             f"{len(result.vertices) - result.n_input} crossing points as vertices")
        vertex_blocks.append(result.vertices)
        face_blocks.append(result.triangles + offset)
        offset += len(result.vertices)
    return (np.ascontiguousarray(np.vstack(vertex_blocks), dtype=np.float64),
            np.ascontiguousarray(np.vstack(face_blocks), dtype=np.int64))


def _check_triangle_args(triangle_args: str | None) -> None:
    if triangle_args is None:
        return
    if not isinstance(triangle_args, str):
        raise InputError(f"triangle_args must be a string of Triangle's switches, got {triangle_args!r}")
    switches = {c for c in triangle_args if not (c.isdigit() or c == ".")}  # digits: q30, a0.1
    unsupported = sorted(switches - _HARMLESS_TRIANGLE_SWITCHES)
    if unsupported:
        asked = ", ".join(map(repr, unsupported))
        raise InputError(f"triangle_args {triangle_args!r}: {asked} asks Triangle for "
                         f"what the {ENGINE} engine does not do (it adds no vertices); pass "
                         f"engine='triangle' for Triangle's own meshing")


def _polygons_of(polygon: Any) -> list[list[Any]]:
    """The polygons of a geometry, each a list of rings without their closing point."""
    if polygon is None:
        return []
    geometry = getattr(polygon, "__geo_interface__", polygon)
    if isinstance(geometry, dict):
        kind, coordinates = geometry.get("type"), geometry.get("coordinates")
        if kind == "Polygon":
            polygons = [coordinates or []]
        elif kind == "MultiPolygon":
            polygons = list(coordinates or [])
        else:
            raise InputError(f"a {kind} geometry; expected a Polygon or MultiPolygon")
    else:
        polygons = [geometry]  # earclip_exact's own form: a list of rings
    return [rings for rings in ([_open(ring) for ring in rings] for rings in polygons)
            if rings and len(rings[0])]


def _open(ring: Any) -> Any:
    """The ring without a closing point that repeats its first, (x, y) only.

    Numeric coordinates (shapely's floats) stay one array, the triangulator's fast path; others
    (Fractions from a mapping) stay the exact numbers they are.
    """
    array = np.asarray(ring)
    if array.dtype.kind in "fiu" and array.ndim == 2 and array.shape[1] >= 2:
        if len(array) > 1 and (array[0] == array[-1]).all():
            array = array[:-1]
        return array[:, :2]
    points = [tuple(p) for p in ring]
    if len(points) > 1 and points[0] == points[-1]:
        points.pop()
    return points


def _trimesh_original() -> Callable[..., Result]:
    """trimesh's own triangulate_polygon, whether or not ours is installed."""
    import trimesh.creation
    current = trimesh.creation.triangulate_polygon
    original: Callable[..., Result] = getattr(current, _ORIGINAL, current)
    return original


def install() -> None:
    """Make ``trimesh.creation.triangulate_polygon`` (and so ``extrude_polygon``) use this engine.

    Idempotent. Calls that name another engine (``engine="triangle"``, ...) still go to trimesh's
    own function; ``uninstall()`` restores it.

    Examples
    --------
    >>> import pytest; trimesh = pytest.importorskip("trimesh"); shapely = pytest.importorskip("shapely")
    >>> install()
    >>> mesh = trimesh.creation.extrude_polygon(shapely.box(0, 0, 2, 1), height=3)
    >>> mesh.is_watertight, float(mesh.volume)
    (True, 6.0)
    >>> uninstall(); is_installed()
    False
    """
    import trimesh.creation
    current = trimesh.creation.triangulate_polygon
    if hasattr(current, _ORIGINAL):
        return

    @functools.wraps(triangulate_polygon)
    def installed(polygon: Any, triangle_args: str | None = None, engine: str | None = None,
                  force_vertices: bool = False, **kwargs: Any) -> Result:
        if engine in _OUR_ENGINES:
            return triangulate_polygon(polygon, triangle_args, engine, force_vertices, **kwargs)
        theirs: Result = current(polygon, triangle_args=triangle_args, engine=engine,
                                 force_vertices=force_vertices, **kwargs)
        return theirs

    setattr(installed, _ORIGINAL, current)
    trimesh.creation.triangulate_polygon = installed


def uninstall() -> None:
    """Put trimesh's own ``triangulate_polygon`` back (nothing happens if ours is not installed)."""
    import trimesh.creation
    original = getattr(trimesh.creation.triangulate_polygon, _ORIGINAL, None)
    if original is not None:
        trimesh.creation.triangulate_polygon = original


def is_installed() -> bool:
    """Whether ``install()`` is in effect."""
    import trimesh.creation
    return hasattr(trimesh.creation.triangulate_polygon, _ORIGINAL)
