"""Triangulation.vertices rows: input rows first, in order, unused rows kept; drop_unused()."""
from fractions import Fraction

import numpy as np

from earclip_exact import triangulate, validate


def test_unused_rows_stay_and_drop_unused_removes_them():
    rings = [[(0, 0), (4, 0), (4, 0), (4, 4), (0, 4), (0, 0)],   # a duplicate, the closing point
             [(1, 1), (1, 2), (2, 2), (1, 1)]]
    t = triangulate(rings)
    flat = [p for ring in rings for p in ring]
    assert t.vertices.tolist() == [[float(x), float(y)] for x, y in flat]  # input rows, in order
    used = set(t.triangles.reshape(-1).tolist())
    assert used != set(range(len(flat)))          # the closing points (5, 9) are not used
    compact, kept = t.drop_unused()
    assert kept.tolist() == sorted(used)
    assert set(compact.triangles.reshape(-1).tolist()) == set(range(len(kept)))
    assert (kept[compact.triangles] == t.triangles).all()   # the same triangles, renumbered
    assert compact.vertices.tolist() == t.vertices[kept].tolist()
    assert compact.exact_vertices == [t.exact_vertices[i] for i in kept.tolist()]
    assert compact.n_input == len(kept)
    report = validate(rings, compact.triangles, compact.vertices)
    assert report.valid and report.conforming


def test_drop_unused_keeps_new_vertices_after_the_input_ones():
    bowtie = [[(0, 0), (2, 2), (2, 0), (0, 2)]]   # crossing at (1, 1): a new vertex
    t = triangulate(bowtie, fill_rule="nonzero")
    compact, kept = t.drop_unused()
    assert compact.n_input == 4 and len(compact.vertices) == 5
    assert compact.exact_vertices[4] == (Fraction(1), Fraction(1))
    assert kept.tolist() == [0, 1, 2, 3, 4]
    assert np.array_equal(compact.triangles, t.triangles)
