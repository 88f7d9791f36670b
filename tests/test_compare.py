"""The peer comparison: judging results, the table, and (when installed) real peers in workers."""
import importlib.util
import io
import json

import pytest

from earclip_exact.peers.adapters import counter_clockwise
from earclip_exact.peers.compare import compare, judge, print_table, run_peer

SQUARE = [[[0, 0], [2, 0], [2, 2], [0, 2]]]


def test_judge_reads_every_status():
    assert judge(SQUARE, {"status": "ok", "triangles": [[0, 1, 2], [0, 2, 3]]})[1].valid
    assert not judge(SQUARE, {"status": "ok", "triangles": [[0, 1, 2]]})[1].valid
    assert judge(SQUARE, {"status": "crash", "message": "exit code -11"})[0] == "crash"
    assert judge(SQUARE, {"status": "ok", "triangles": [[0, 1, 7]]})[0] == "unreadable"


def test_clockwise_convention_is_normalised_exactly():
    assert counter_clockwise([(0, 0), (0, 1), (1, 0)]) == [(1, 0), (0, 1), (0, 0)]
    assert counter_clockwise([(0, 0), (1, 0), (0, 1)]) == [(0, 0), (1, 0), (0, 1)]


def test_table_lists_counts_per_kind():
    out = io.StringIO()
    print_table({"peer": {"fixtures": 2, "valid": 1, "conforming": 0, "invalid": 1, "error": 0, "crash": 1,
                          "timeout": 0, "unreadable": 0, "kinds": {"gap": (1, 3)}}}, out)
    assert "| peer | 2 | 1 | 0 | 1 | 0 | 1 | gap 1 (3) |" in out.getvalue()


def test_mapbox_earcut_in_a_worker(tmp_path):
    pytest.importorskip("mapbox_earcut")
    (tmp_path / "square.json").write_text(json.dumps(SQUARE))
    (tmp_path / "hole.json").write_text(json.dumps(
        [[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1], [3, 1], [3, 3], [1, 3]]]))
    out = io.StringIO()
    summary = compare(str(tmp_path), ["mapbox_earcut"], verbose=True, out=out)
    assert summary["mapbox_earcut"]["valid"] == 2
    assert "square.json" in out.getvalue()


def test_a_crashing_worker_is_recorded(tmp_path):
    pytest.importorskip("mapbox_earcut")
    bad = tmp_path / "bad.json"
    bad.write_text("[[[0, 0], [1, 0]]")  # the worker dies reading it
    good = tmp_path / "good.json"
    good.write_text(json.dumps(SQUARE))
    results = run_peer("mapbox_earcut", [str(bad), str(good)], timeout=60)
    assert results[str(bad)]["status"] == "crash"
    assert results[str(good)]["status"] == "ok"


def test_triangle_hole_seeds_in_a_sliver_hole_are_proved_inside():
    # compare seeded Triangle's holes with shapely's unchecked float point_on_surface; the
    # adapters now take only seeds proved strictly inside a triangle of the hole (exactly)
    from fractions import Fraction

    from earclip_exact.peers.adapters import hole_points
    from oracle import winding_number
    eps = 2.0 ** -45
    sliver = [(0.0, 0.0), (1.0, eps), (1.0, 2 * eps), (0.5, 1.5 * eps)]
    seeds = hole_points(sliver)
    assert seeds
    for seed in seeds:
        assert winding_number(seed, [sliver]) == 1
        assert all(Fraction(v) == v for v in seed)  # floats, as Triangle takes them


@pytest.mark.skipif(importlib.util.find_spec("triangle") is None, reason="Triangle is not installed")
def test_comparison_certifies_triangle_on_a_square_with_a_sliver_hole():
    from earclip_exact import validate
    from earclip_exact.peers.compare import run_adapter
    eps = 2.0 ** -45
    rings = [[(-1.0, -1.0), (2.0, -1.0), (2.0, 2.0), (-1.0, 2.0)],
             [(0.0, 0.0), (0.5, 1.5 * eps), (1.0, 2 * eps), (1.0, eps)]]
    answer = run_adapter("triangle", rings)
    assert validate(rings, answer["triangles"], answer["vertices"]).valid
