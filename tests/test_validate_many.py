"""validate_many mirrors validate: on every polygon of a batch it gives validate's report."""
import json
import os
from types import SimpleNamespace

import numpy as np
import pytest

from earclip_exact.errors import InputError
from earclip_exact.validator import validate, validate_many

HERE = os.path.dirname(__file__)
FIXTURES = os.path.join(HERE, "data", "earcut")
STORED = os.path.join(HERE, "data", "validator")


def stored_batch(limit=None):
    """Every earcut fixture with its stored triangulation (or a broken one), in columns."""
    polygons, blocks, tris, vo, to = [], [], [], [0], [0]
    for name in sorted(os.listdir(STORED))[:limit]:
        with open(os.path.join(FIXTURES, name), encoding="utf-8") as handle:
            rings = json.load(handle)
        with open(os.path.join(STORED, name), encoding="utf-8") as handle:
            triangles = json.load(handle)["triangles"]
        xy = np.array([p for ring in rings for p in ring], dtype=np.float64).reshape(-1, 2)
        tri = np.asarray(triangles if triangles is not None else [], dtype=np.int64).reshape(-1, 3)
        if len(polygons) % 3 == 1 and len(tri):  # break every third one
            tri = tri[1:]
        polygons.append(rings)
        blocks.append(xy)
        tris.append(tri + vo[-1])
        vo.append(vo[-1] + len(xy))
        to.append(to[-1] + len(tri))
    return polygons, np.concatenate(tris), np.concatenate(blocks), vo, to


def summary(report):
    return (report.valid, report.conforming, report.counts(), report.t_junctions,
            report.boundary_corners_missing, report.area_deviation, report.n_triangles)


def test_every_polygon_gets_validates_report():
    polygons, tri, xy, vo, to = stored_batch()
    reports = validate_many(polygons, tri, xy, vo, to)
    assert len(reports) == len(polygons)
    assert any(r.valid for r in reports) and any(not r.valid for r in reports)
    for i, report in enumerate(reports):
        alone = validate(polygons[i], tri[to[i]:to[i + 1]] - vo[i], xy[vo[i]:vo[i + 1]])
        assert summary(report) == summary(alone), i


def test_a_batch_object_and_statuses():
    polygons, tri, xy, vo, to = stored_batch(limit=6)
    status = np.zeros(len(polygons), dtype=np.int8)
    status[2] = 1  # not triangulated: no report
    batch = SimpleNamespace(vertices=xy, triangles=tri, vertex_offsets=np.array(vo), triangle_offsets=np.array(to),
                            status=status)
    reports = validate_many(polygons, batch)
    assert reports[2] is None
    assert [summary(r) for k, r in enumerate(reports) if k != 2] == \
        [summary(r) for k, r in enumerate(validate_many(polygons, tri, xy, vo, to)) if k != 2]


def test_geojson_polygons_none_and_fill_rules():
    square = [[0, 0], [2, 0], [2, 2], [0, 2]]
    polygons = [{"type": "Polygon", "coordinates": [square + [square[0]]]}, None, [square]]
    xy = np.array(square + square + square, dtype=np.float64)
    tri = np.array([[0, 1, 2], [0, 2, 3], [8, 9, 10], [8, 10, 11]])
    reports = validate_many(polygons, tri, xy, [0, 4, 8, 12], [0, 2, 2, 4])
    assert reports[0].valid and reports[1] is None and reports[2].valid
    reports = validate_many(polygons, tri, xy, [0, 4, 8, 12], [0, 2, 2, 4], fill_rule="nonzero")
    assert reports[0].valid and reports[2].valid


@pytest.mark.parametrize("vo, to, tri, what", [
    ([0, 4], [0, 1], [[0, 1, 2]], "offsets"),                 # one offset short
    ([0, 4, 3], [0, 1, 1], [[0, 1, 2]], "never decrease"),
    ([0, 4, 8], [0, 1, 2], [[0, 1, 2], [0, 1, 2]], "outside its polygon"),
    ([0, 4, 8], [0, 1, 1], [[0, 1, 9]], "out of range"),
])
def test_unusable_columns_raise(vo, to, tri, what):
    square = [[[0, 0], [1, 0], [1, 1], [0, 1]]]
    xy = np.array(square[0] * 2, dtype=np.float64)
    with pytest.raises(InputError, match=what):
        validate_many([square, square], tri, xy, vo, to)
