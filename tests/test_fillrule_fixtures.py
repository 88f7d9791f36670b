"""Every earcut fixture under every fill rule, and a subset under the 8 exact transforms.

Fixtures without crossings: the rings are re-oriented (and doubled, or reversed) so that the rule's
region is the strict region (ring 0 outer, the others holes), which ``validate`` checks exactly:
evenodd on the rings as given; nonzero on outer counter-clockwise, holes clockwise; positive and
abs_geq_two on those rings taken twice (w in {0, 2}); negative on them reversed (w in {0, -1}).
Fixtures that cross themselves: the exact slab oracle (small ones), or the winding number against
coverage at sample points (large ones). Every result is also checked by ``validate`` with the
rule, on the rings as triangulated.
"""
import json
import random
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from earclip_exact.api import triangulate
from earclip_exact import validate

from oracle_fillrule import (RULES, cross, exact_coords, ring_edges, rule_holds,
                                  tiling_defect, winding)

DATA = Path(__file__).parent / "data" / "earcut"
NAMES = sorted(p.stem for p in DATA.glob("*.json") if p.stem != "expected")
# Fixtures whose rings cross or overlap (earcut accepts area errors on them): no strict region.
CROSSING = {"bad-hole", "issue107", "issue142", "simplified-us-border", "water", "water-huge",
            "water-huge2"}
SMALL = 400  # vertices: up to this many, the full slab oracle runs
HEAVY = {"water-huge3": ("evenodd",)}  # 12864 vertices, 5 s a rule: one rule keeps tests fast


def load(name):
    return json.loads((DATA / f"{name}.json").read_text())


def shoelace(ring):
    pts = [(Fraction(x), Fraction(y)) for x, y in ring]
    return sum((a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1])), Fraction(0))


def oriented(rings):
    """Ring 0 counter-clockwise, the others clockwise (by the exact shoelace sum)."""
    out = []
    for k, ring in enumerate(rings):
        want = 1 if k == 0 else -1
        out.append(list(ring) if shoelace(ring) * want >= 0 else list(ring)[::-1])
    return out


def rings_for_strict_region(rings, rule):
    """Rings whose region under `rule` is the strict region of `rings` (see the module docstring)."""
    if rule == "evenodd":
        return rings
    good = oriented(rings)
    if rule == "nonzero":
        return good
    if rule == "negative":
        return [ring[::-1] for ring in good]
    return good + good  # positive, abs_geq_two: w in {0, 2}


def float_coords(t):
    return np.array([[t.vertices[v] for v in row] for row in t.triangles.tolist()]).reshape(-1, 3, 2)


def check_with_validator(rings, t, rule):
    report = validate(rings, t.triangles, vertices=t.exact_vertices, fill_rule=rule)
    assert report.valid, report.defects[:3]


def check_strict_region(rings, rule):
    given = rings_for_strict_region(rings, rule)
    t = triangulate(given, fill_rule=rule)
    assert len(t.vertices) == t.n_input  # no crossings, no new vertices
    report = validate(rings, float_coords(t))
    assert report.valid, report.defects[:3]
    check_with_validator(given, t, rule)


def sample_points(rings, count, seed):
    rng = random.Random(seed)
    xs = [Fraction(p[0]) for ring in rings for p in ring]
    ys = [Fraction(p[1]) for ring in rings for p in ring]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    return [(x0 + (x1 - x0) * Fraction(rng.randrange(1, 2 ** 20), 2 ** 20),
             y0 + (y1 - y0) * Fraction(rng.randrange(1, 2 ** 20), 2 ** 20)) for _ in range(count)]


def coverage(coords, boxes, p):
    """Exact count of triangles holding p strictly inside, or None when p is on a triangle edge.

    ``boxes`` (float bounding boxes, widened by one ulp) only pick the candidates.
    """
    px, py = float(p[0]), float(p[1])
    near = np.flatnonzero((boxes[:, 0] <= px) & (boxes[:, 1] >= px)
                          & (boxes[:, 2] <= py) & (boxes[:, 3] >= py))
    count = 0
    for a, b, c in (coords[k] for k in near.tolist()):
        d = (cross(a, b, p), cross(b, c, p), cross(c, a, p))
        if all(x > 0 for x in d):
            count += 1
        elif min(d) == 0 and all(x >= 0 for x in d):
            return None
    return count


def check_large_crossing(rings, rule):
    t = triangulate(rings, fill_rule=rule)
    check_with_validator(rings, t, rule)
    coords = exact_coords(t)
    assert all(cross(*tri) > 0 for tri in coords)
    edges = ring_edges(rings)
    f = np.array([[[float(x), float(y)] for x, y in tri] for tri in coords]).reshape(-1, 3, 2)
    boxes = np.stack([np.nextafter(f[:, :, 0].min(1), -np.inf), np.nextafter(f[:, :, 0].max(1), np.inf),
                      np.nextafter(f[:, :, 1].min(1), -np.inf), np.nextafter(f[:, :, 1].max(1), np.inf)],
                     axis=1)
    for p in sample_points(rings, 40, seed=len(rings)):
        w, cover = winding(p, edges), coverage(coords, boxes, p)
        if w is not None and cover is not None:
            assert cover == (1 if rule_holds(w, rule) else 0), (p, w, cover)


CASES = [(name, rule) for name in NAMES for rule in HEAVY.get(name, RULES)]


@pytest.mark.parametrize("name,rule", CASES)
def test_fixture_under_rule(name, rule):
    rings = load(name)
    if name not in CROSSING:
        check_strict_region(rings, rule)
    elif sum(map(len, rings)) <= SMALL:
        t = triangulate(rings, fill_rule=rule)
        assert tiling_defect(rings, exact_coords(t), rule) is None
        check_with_validator(rings, t, rule)
    else:
        check_large_crossing(rings, rule)


TRANSFORMS = [lambda x, y: (x, y), lambda x, y: (-y, x), lambda x, y: (-x, -y),
              lambda x, y: (y, -x), lambda x, y: (-x, y), lambda x, y: (x, -y),
              lambda x, y: (y, x), lambda x, y: (-y, -x)]
TRANSFORMED = ["bad-hole", "issue107", "issue142", "dude", "issue16", "issue45", "touching4",
               "hole-touching-outer", "self-tangent-1", "shared-points", "steiner",
               "touching-holes2", "filtered-bridge-jhl", "issue119", "water3b"]


@pytest.mark.parametrize("k", range(8))
@pytest.mark.parametrize("name", TRANSFORMED)
def test_fixture_under_exact_transform(name, k):
    rings = [[TRANSFORMS[k](*p) for p in ring] for ring in load(name)]
    for rule in (RULES[k % 5], RULES[(k + 2) % 5]):
        if name in CROSSING:
            t = triangulate(rings, fill_rule=rule)
            assert tiling_defect(rings, exact_coords(t), rule) is None, rule
            check_with_validator(rings, t, rule)
        else:
            check_strict_region(rings, rule)
