"""The Triangulation result type."""
from fractions import Fraction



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

    def __init__(self, vertices, triangles, points, n_input, fill_rule=None):
        self.vertices = vertices
        self.triangles = triangles
        self.n_input = n_input
        self.fill_rule = fill_rule
        # Exact coordinates, one pair per vertex, as exact Python numbers; None when `vertices`
        # holds every vertex exactly (float input), in which case they are made on first use.
        self._points = points

    @property
    def exact_vertices(self):
        return [(Fraction(x), Fraction(y)) for x, y in self.points]

    @property
    def points(self):
        """Every vertex as a pair of exact Python numbers (float, int or Fraction)."""
        if self._points is None:
            self._points = [tuple(row) for row in self.vertices.tolist()]
        return self._points

    def __len__(self):
        return len(self.triangles)

    def __repr__(self):
        return (f"Triangulation({len(self.triangles)} triangles over {len(self.vertices)} vertices"
                f", {len(self.vertices) - self.n_input} new)")

    def drop_unused(self):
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

    def flat(self):
        """The triangles as a flat list of vertex indices, earcut's output form."""
        return self.triangles.reshape(-1).tolist()
