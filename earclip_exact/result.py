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
        The rule: the first ``n_input`` rows are the input vertices in input order, ring by ring,
        duplicates and closing points included, so that an index means what it meant in the
        input; any rows after them are new vertices (crossing points of a fill rule, ``points=``).
        Rows that no triangle uses stay (a repeated closing point, the second of two equal
        points, a spike tip); ``drop_unused()`` gives the mesh without them. Each row is the
        nearest float64 of the exact vertex, so two distinct exact vertices (Fractions, large
        integers) can share a row's value; ``exact_vertices`` keeps them apart.
    triangles : numpy.ndarray, shape (m, 3), int64
        Indices into ``vertices``; every triangle is counter-clockwise with positive area.
    n_input : int
        How many rows of ``vertices`` come from the input.
    exact_vertices : list of (Fraction, Fraction)
        Every vertex exactly; equal to ``vertices`` for the input rows when those are floats.
    fill_rule : str or None
        The fill rule the triangles were made for (None: the strict rule); ``validate(rings, t)``
        reads it, with the exact vertices.
    """

    vertices: npt.NDArray[np.float64]
    triangles: npt.NDArray[np.int64]
    n_input: int

    def __init__(self, vertices: npt.NDArray[np.float64], triangles: npt.NDArray[np.int64],
                 points: list[tuple[Number, Number]] | None, n_input: int,
                 fill_rule: str | None = None) -> None:
        self.vertices = vertices
        self.triangles = triangles
        self.n_input = n_input
        self.fill_rule = fill_rule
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

    def drop_unused(self) -> "tuple[Triangulation, npt.NDArray[np.int64]]":
        """The same triangles over only the vertices they use, and where each row came from.

        Returns
        -------
        Triangulation
            Rows in their original order, unused rows left out, ``triangles`` renumbered;
            ``n_input`` counts the input rows kept.
        kept : numpy.ndarray of int64
            ``kept[i]`` is the row of this triangulation that row ``i`` of the new one was.

        Examples
        --------
        >>> from earclip_exact import triangulate
        >>> t = triangulate([[(0, 0), (1, 0), (1, 1), (0, 1), (0, 0)]])  # closing point repeated
        >>> len(t.vertices), sorted(set(t.triangles.reshape(-1).tolist()))
        (5, [0, 1, 2, 3])
        >>> compact, kept = t.drop_unused()
        >>> len(compact.vertices), kept.tolist(), compact.n_input
        (4, [0, 1, 2, 3], 4)
        """
        import numpy as np
        used = np.zeros(len(self.vertices), dtype=bool)
        used[self.triangles.reshape(-1)] = True
        kept = np.flatnonzero(used).astype(np.int64)
        renumber = np.full(len(self.vertices), -1, dtype=np.int64)
        renumber[kept] = np.arange(len(kept), dtype=np.int64)
        points = None if self._points is None else [self._points[i] for i in kept.tolist()]
        compact = Triangulation(self.vertices[kept], renumber[self.triangles].reshape(-1, 3), points,
                                int(np.count_nonzero(kept < self.n_input)), self.fill_rule)
        return compact, kept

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
