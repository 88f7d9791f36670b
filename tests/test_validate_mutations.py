"""Mutation tests: valid triangulations of the earcut fixtures, broken in small ways, must be refuted.

tests/data/validator/ holds, for each fixture, triangles that a peer produced and the validator
accepted (regenerate with benchmarks/make_validator_data.py). Their validity is cross-checked here
on the small fixtures by an independent Fraction oracle: every triangle counter-clockwise, no two
overlapping (brute force), and the exact areas summing to the exact area of the region.
"""
from fractions import Fraction as F
import json
import math
import os

import numpy as np
import pytest

from earclip_exact import validate

HERE = os.path.dirname(__file__)
FIXTURES = os.path.join(HERE, "data", "earcut")
STORED = os.path.join(HERE, "data", "validator")
NAMES = sorted(n for n in os.listdir(STORED) if n.endswith(".json"))


def load(name):
    with open(os.path.join(FIXTURES, name), encoding="utf-8") as handle:
        rings = json.load(handle)
    with open(os.path.join(STORED, name), encoding="utf-8") as handle:
        triangles = json.load(handle)["triangles"]
    return rings, triangles


def stored_valid():
    return [n for n in NAMES if load(n)[1] is not None]


# ---- the independent oracle --------------------------------------------------------------------

def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def region_area(rings):
    """Exact area of the region: |outer| - sum |holes| (rings of nonzero area), from Fractions."""
    total = F(0)
    for k, ring in enumerate(rings):
        pts = [(F(x), F(y)) for x, y in ring]
        a = abs(sum(p[0] * q[1] - p[1] * q[0] for p, q in zip(pts, pts[1:] + pts[:1]))) / 2
        total += a if k == 0 else -a
    return total


def interiors_overlap(t, u):
    """Brute-force separating-axis test in Fractions for two counter-clockwise triangles."""
    for first, second in ((t, u), (u, t)):
        for k in range(3):
            a, b = first[k], first[(k + 1) % 3]
            if all(cross(a, b, c) <= 0 for c in second):
                return False
    return True


@pytest.mark.parametrize("name", [n for n in stored_valid() if len(load(n)[1]) <= 160][:24])
def test_stored_triangulations_pass_the_fraction_oracle(name):
    rings, triangles = load(name)
    points = [(F(x), F(y)) for ring in rings for x, y in ring]
    tris = [[points[i] for i in t] for t in triangles]
    assert all(cross(*t) > 0 for t in tris)
    assert sum(cross(*t) for t in tris) / 2 == region_area(rings)
    for i in range(len(tris)):
        for j in range(i + 1, len(tris)):
            assert not interiors_overlap(tris[i], tris[j]), (i, j)


# ---- mutations ---------------------------------------------------------------------------------

def mutations(rings, triangles):
    """(name, triangles, vertices) for each small way of breaking a valid triangulation."""
    tri = np.asarray(triangles, dtype=np.int64)
    vertices = np.array([p for ring in rings for p in ring], dtype=np.float64)
    m = len(tri)
    if m == 0:  # an empty triangulation of an empty region: any triangle is too much
        yield "add a triangle", np.array([[0, 1, 2]]), None
        return
    picks = sorted({0, m // 2, m - 1}) if m <= 3000 else [m // 2]  # keep the big fixtures quick
    for k in picks:
        yield f"drop {k}", np.delete(tri, k, axis=0), None
        flipped = tri.copy()
        flipped[k, [0, 1]] = flipped[k, [1, 0]]
        yield f"flip {k}", flipped, None
        yield f"duplicate {k}", np.vstack([tri, tri[k:k + 1]]), None
        moved_vertices = np.vstack([vertices, vertices[tri[k, 0]]])
        moved_vertices[-1, 0] = math.nextafter(moved_vertices[-1, 0], math.inf)
        moved = tri.copy()
        moved[k, 0] = len(vertices)
        yield f"move corner of {k} by one ulp", moved, moved_vertices
    if 10 <= m <= 3000:
        yield "drop every fifth", np.delete(tri, np.arange(0, m, 5), axis=0), None
    if m >= 2:
        a, b = 0, m - 1
        i = next((i for i in range(3) if vertices[tri[a, 0]].tolist() != vertices[tri[b, i]].tolist()), None)
        if i is not None:
            swapped = tri.copy()
            swapped[a, 0], swapped[b, i] = tri[b, i], tri[a, 0]
            yield "swap two indices", swapped, None


@pytest.mark.parametrize("name", stored_valid())
def test_every_mutation_is_caught_and_the_original_accepted(name):
    rings, triangles = load(name)
    assert validate(rings, triangles).valid
    for what, broken, vertices in mutations(rings, triangles):
        report = validate(rings, broken, vertices)
        assert not report.valid, what
        # the input is well formed (it has a valid triangulation): no diagnosis may say otherwise
        assert report.winding_defects == [], what


def rotate(rings):
    return [[[-y, x] for x, y in ring] for ring in rings]


def mirror(rings):
    return [[[-x, y] for x, y in ring] for ring in rings]


@pytest.mark.parametrize("name", [n for n in stored_valid() if len(load(n)[1]) <= 3000])
def test_exact_transforms_keep_the_verdict(name):
    rings, triangles = load(name)
    tri = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    first_broken = next(mutations(rings, triangles))[1]
    for transform, reverse in ((rotate, False), (mirror, True)):
        moved = transform(rings)
        assert validate(moved, tri[:, ::-1] if reverse else tri).valid
        assert not validate(moved, first_broken[:, ::-1] if reverse else first_broken).valid


def test_box_limited_search_does_not_call_well_formed_input_ill_formed():
    # Triangle's triangulation of water2 (holes seeded): invalid, but the input is well formed (it
    # has a valid triangulation). Searching only near the suspects once inferred w across a piece
    # that another edge overlapped outside the box, and reported w = -1 at (-555.5, 1389.5).
    rings, _ = load("water2.json")
    with open(os.path.join(HERE, "data", "validator_regressions", "water2-triangle.json"), encoding="utf-8") as handle:
        stored = json.load(handle)
    report = validate(rings, stored["triangles"], stored["vertices"])
    assert not report.valid
    assert report.winding_defects == []
