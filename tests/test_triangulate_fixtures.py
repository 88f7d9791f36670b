"""Every earcut fixture, under the 8 exact transforms: valid and conforming, or rightly rejected.

Rejected fixtures (the strict rule needs the winding number to be 0 or 1 everywhere):
bad-hole, issue142, simplified-us-border, water, water-huge, water-huge2 have edges that cross
(earcut accepts area errors on them: see tests/data/earcut/expected.json); issue107 has a hole
outside the outer ring. For each, the witness point's winding number is recomputed here with
Fractions, independently of the triangulator.
"""
import json
import sys
from pathlib import Path

import pytest

from earclip_exact import triangulate
from earclip_exact.errors import InvalidPolygonError
from earclip_exact import validate
from oracle import TRANSFORMS, on_some_edge, transform_rings, winding_number


@pytest.fixture(autouse=True, params=["earclip", "monotone"])
def method(request, monkeypatch):
    """Every test here runs once per method ("auto" is the monotone sweep): the module's
    ``triangulate`` takes that method."""
    import functools
    import earclip_exact
    monkeypatch.setattr(sys.modules[__name__], "triangulate",
                        functools.partial(earclip_exact.triangulate, method=request.param))
    return request.param


DATA = Path(__file__).parent / "data" / "earcut"
FIXTURES = sorted(p.stem for p in DATA.glob("*.json") if p.stem != "expected")
REJECTED = {"bad-hole", "issue142", "simplified-us-border", "water", "water-huge", "water-huge2",
            "issue107"}
LARGE = {"water-huge", "water-huge2", "water-huge3", "water", "water2", "rain", "touching-holes6"}


def load(name):
    return json.loads((DATA / f"{name}.json").read_text())


def check_one(rings, name):
    try:
        result = triangulate(rings)
    except InvalidPolygonError as error:
        assert name in REJECTED, f"{name} rejected: {error}"
        assert not on_some_edge(error.witness, rings)
        assert winding_number(error.witness, rings) == error.winding
        assert error.winding not in (0, 1)
        return
    assert name not in REJECTED, f"{name} should be rejected"
    report = validate(rings, result.triangles)
    assert report.valid, (name, report.defects[:3])
    assert report.conforming, (name, report.t_junctions[:3], report.boundary_corners_missing[:3])
    assert not report.steiner_points
    assert (result.vertices[:sum(map(len, rings))] == [p for r in rings for p in r]).all()


@pytest.mark.parametrize("name", FIXTURES)
def test_fixture(name):
    check_one(load(name), name)


@pytest.mark.parametrize("transform", [t for t in TRANSFORMS if t != "identity"])
@pytest.mark.parametrize("name", [n for n in FIXTURES if n not in LARGE])
def test_fixture_transformed(name, transform):
    check_one(transform_rings(load(name), transform), name)


@pytest.mark.parametrize("transform", ["rot90", "mirror"])
@pytest.mark.parametrize("name", sorted(LARGE))
def test_large_fixture_transformed(name, transform):
    check_one(transform_rings(load(name), transform), name)
