"""The Triangulation result type."""
from fractions import Fraction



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

    def __init__(self, vertices, triangles, points, n_input):
        self.vertices = vertices
        self.triangles = triangles
        self.n_input = n_input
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

    def flat(self):
        """The triangles as a flat list of vertex indices, earcut's output form."""
        return self.triangles.reshape(-1).tolist()
