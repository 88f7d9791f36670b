"""quality_report and format_report against hand-computed figures."""
import json
import math
from pathlib import Path

import numpy as np
import pytest

from earclip_exact.api import triangulate
from earclip_exact.mesh.quality import format_report, quality_report
from earclip_exact.result import Triangulation

DATA = Path(__file__).parent / "data" / "earcut"


def single(points):
    return Triangulation(np.array(points, dtype=np.float64), np.array([[0, 1, 2]]), points, 3)


def test_three_four_five_triangle():
    r = quality_report(single([(0, 0), (4, 0), (0, 3)]))
    # angles: 90, atan(3/4) ~ 36.87, atan(4/3) ~ 53.13; aspect 5**2 / (2 * 6); perimeter 12
    assert r["triangles"] == 1
    assert r["min_angle"] == pytest.approx(math.degrees(math.atan2(3, 4)))
    assert r["max_angle"] == pytest.approx(90)
    assert r["angle_histogram"] == [0, 0, 0, 1, 0, 1, 0, 0, 0, 1] + [0] * 8
    assert r["aspect_min"] == r["aspect_median"] == r["aspect_max"] == pytest.approx(25 / 12)
    assert r["total_edge_length"] == pytest.approx(12)


def test_equilateral_aspect_and_shared_edges_counted_once():
    h = math.sqrt(3)
    pts = [(0.0, 0.0), (2.0, 0.0), (1.0, h), (3.0, h)]
    t = Triangulation(np.array(pts), np.array([[0, 1, 2], [1, 3, 2]]), pts, 4)
    r = quality_report(t)
    assert r["aspect_max"] == pytest.approx(2 / math.sqrt(3))
    assert r["total_edge_length"] == pytest.approx(10)  # 5 distinct edges of length 2
    # every angle is 60 degrees, binned [50, 60) or [60, 70) as the float rounds
    assert r["angle_histogram"][5] + r["angle_histogram"][6] == 6
    assert r["min_angle"] == pytest.approx(60) and r["max_angle"] == pytest.approx(60)


def test_empty_triangulation_reports_dashes():
    r = quality_report(triangulate([[(0, 0), (1, 0), (2, 0)]]))
    assert r["triangles"] == 0 and r["min_angle"] is None and r["total_edge_length"] == 0
    assert "min angle (deg)                    -" in format_report(r)


@pytest.mark.parametrize("name", ["dude", "water3", "issue35"])
def test_refinement_does_not_lower_the_minimum_angle(name):
    # the constrained Delaunay triangulation maximizes the smallest angle over all triangulations
    # of the region with the same vertices (Lawson); the float report may differ by rounding only
    rings = json.loads((DATA / f"{name}.json").read_text())
    before = quality_report(triangulate(rings))
    after = quality_report(triangulate(rings, refine=True))
    assert after["min_angle"] >= before["min_angle"] * (1 - 1e-12)
    assert sum(after["angle_histogram"]) == sum(before["angle_histogram"]) == 3 * before["triangles"]


def test_format_report_has_both_columns():
    t = triangulate([[(0, 0), (4, 0), (3, 1), (0, 1)]])
    text = format_report(quality_report(t), quality_report(triangulate([[(0, 0), (4, 0), (3, 1), (0, 1)]],
                                                                        refine=True)))
    lines = text.splitlines()
    assert lines[0].split() == ["before", "after"]
    assert lines[1].split() == ["triangles", "2", "2"]
    assert any(line.startswith("  [170, 180]") for line in lines)
