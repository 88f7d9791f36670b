"""The Triangulation result type."""
from __future__ import annotations

import os
from fractions import Fraction
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

Number = Any  # an exact Python number: float, int or Fraction


class Triangulation:
    """Triangles over a vertex array: what ``triangulate`` returns.

    Attributes
    ----------
    vertices : numpy.ndarray, shape (k, 2), float64
        The first ``n_input`` rows are the input vertices in input order, ring by ring, duplicates
        and closing points included; any rows after them are new vertices (crossing points of a
        fill rule), rounded to the nearest float64.
    triangles : numpy.ndarray, shape (m, 3), int64
        Indices into ``vertices``; every triangle is counter-clockwise with positive area.
    n_input : int
        How many rows of ``vertices`` come from the input.
    exact_vertices : list of (Fraction, Fraction)
        Every vertex exactly; equal to ``vertices`` for the input rows when those are floats.
    """

    vertices: npt.NDArray[np.float64]
    triangles: npt.NDArray[np.int64]
    n_input: int

    def __init__(self, vertices: npt.NDArray[np.float64], triangles: npt.NDArray[np.int64],
                 points: list[tuple[Number, Number]] | None, n_input: int) -> None:
        self.vertices = vertices
        self.triangles = triangles
        self.n_input = n_input
        # Exact coordinates, one pair per vertex, as exact Python numbers; None when `vertices`
        # holds every vertex exactly (float input), in which case they are made on first use.
        self._points = points

    @property
    def exact_vertices(self) -> list[tuple[Fraction, Fraction]]:
        return [(Fraction(x), Fraction(y)) for x, y in self.points]

    @property
    def points(self) -> list[tuple[Number, Number]]:
        """Every vertex as a pair of exact Python numbers (float, int or Fraction)."""
        if self._points is None:
            self._points = [tuple(row) for row in self.vertices.tolist()]
        return self._points

    def __len__(self) -> int:
        return len(self.triangles)

    def __repr__(self) -> str:
        return (f"Triangulation({len(self.triangles)} triangles over {len(self.vertices)} vertices"
                f", {len(self.vertices) - self.n_input} new)")

    def flat(self) -> list[int]:
        """The triangles as a flat list of vertex indices, earcut's output form."""
        flat: list[int] = self.triangles.reshape(-1).tolist()
        return flat

    # Other libraries' objects (earclip_exact.io.meshes; the packages are optional extras).

    def to_trimesh(self) -> Any:
        """A ``trimesh.Trimesh`` in the plane z = 0, with these rows and faces (not processed)."""
        from .io.meshes import to_trimesh
        return to_trimesh(self)

    def to_meshio(self, dim: Literal[2, 3] = 3) -> Any:
        """A ``meshio.Mesh`` with one "triangle" cell block, points in 3-D (z = 0) or 2-D."""
        from .io.meshes import to_meshio
        return to_meshio(self, dim)

    def to_shapely(self) -> Any:
        """A ``shapely.MultiPolygon``, one polygon a triangle (counter-clockwise)."""
        from .io.meshes import to_shapely
        return to_shapely(self)

    @property
    def __geo_interface__(self) -> dict[str, Any]:
        """GeoJSON MultiPolygon of the triangles: ``shapely.geometry.shape(t)`` and geopandas read it."""
        from .io.meshes import geo_interface
        return geo_interface(self)

    def write(self, path: str | os.PathLike[str]) -> list[str]:
        """Write to a mesh file chosen by suffix (see ``earclip_exact.io.meshes.write_mesh``)."""
        from .io.meshes import write_mesh
        return write_mesh(path, self)
