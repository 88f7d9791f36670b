"""The exact validator on hand-made cases whose answers are worked out by hand or with Fractions."""
from fractions import Fraction as F
import json
import math

import numpy as np
import pytest

from earclip_exact.errors import InputError, TriangulationDefectError
from earclip_exact import check_triangulation, is_valid_triangulation, validate

SQUARE = [[[0, 0], [2, 0], [2, 2], [0, 2]]]


# ---- independent oracles (Fractions only) ------------------------------------------------------

def area2(ring):
    """Twice the signed area of a ring, exactly."""
    return sum(F(a[0]) * F(b[1]) - F(b[0]) * F(a[1]) for a, b in zip(ring, ring[1:] + ring[:1]))


def winding_number(rings, p):
    """w at p (on no edge) of ring 0 oriented counter-clockwise and the holes clockwise."""
    px, py = F(p[0]), F(p[1])
    total = 0
    for k, ring in enumerate(rings):
        ring = [tuple(map(F, q)) for q in ring]
        if len(ring) > 1 and ring[0] == ring[-1]:
            ring = ring[:-1]
        a = area2(ring)
        if a == 0:
            continue
        sign = (1 if a > 0 else -1) * (1 if k == 0 else -1)
        w = 0
        for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1]):
            side = (bx - ax) * (py - ay) - (px - ax) * (by - ay)
            if ay <= py < by and side > 0:
                w += 1
            elif by <= py < ay and side < 0:
                w -= 1
        total += sign * w
    return total


def on_some_edge(rings, p):
    px, py = F(p[0]), F(p[1])
    for ring in rings:
        for a, b in zip(ring, ring[1:] + ring[:1]):
            (ax, ay), (bx, by) = map(F, a), map(F, b)
            if (bx - ax) * (py - ay) == (px - ax) * (by - ay) and min(ax, bx) <= px <= max(ax, bx) \
                    and min(ay, by) <= py <= max(ay, by):
                return True
    return False


# ---- valid tilings -----------------------------------------------------------------------------

@pytest.mark.parametrize("triangles", [[[0, 1, 2], [0, 2, 3]], [[0, 1, 3], [1, 2, 3]]])
def test_square_split_either_way_is_valid(triangles):
    report = validate(SQUARE, triangles)
    assert report.valid and report.conforming
    assert report.defects == [] and report.area_deviation == 0


def test_all_triangle_forms_agree():
    flat = [0, 1, 2, 0, 2, 3]
    triples = [[[0, 0], [2, 0], [2, 2]], [[0, 0], [2, 2], [0, 2]]]
    vertices = [[2, 2], [0, 2], [0, 0], [2, 0]]  # the same points in another order
    remapped = [[2, 3, 0], [2, 0, 1]]
    assert validate(SQUARE, flat).valid
    assert validate(SQUARE, np.array(flat, dtype=np.int32)).valid
    assert validate(SQUARE, triples).valid
    assert validate(SQUARE, np.array(triples, dtype=float)).valid
    assert validate(SQUARE, remapped, vertices).valid
    assert validate(SQUARE, remapped, vertices).steiner_points == []


def test_closing_point_repeated_or_not():
    closed = [SQUARE[0] + [[0, 0]]]
    assert validate(closed, [[0, 1, 2], [0, 2, 3]]).valid
    assert validate(closed, [[4, 1, 2], [0, 2, 3]]).valid  # row 4 is the closing copy of row 0


def test_hole_touching_outer_ring_at_a_vertex():
    rings = [[[0, 0], [4, 0], [4, 4], [0, 4]], [[2, 0], [3, 2], [1, 2]]]
    # hand triangulation; areas 2 + 2 + 2 + 2 + 4 + 2 = 14 = 16 - 2
    triangles = [[0, 4, 6], [4, 1, 5], [1, 2, 5], [5, 2, 6], [6, 2, 3], [0, 6, 3]]
    report = validate(rings, triangles)
    assert report.valid and report.conforming


def test_touching_holes():
    rings = [[[0, 0], [6, 0], [6, 4], [0, 4]], [[1, 1], [3, 2], [1, 3]], [[5, 1], [5, 3], [3, 2]]]
    # points 5 and 9 are both (3, 2), where the holes touch; total area 20 = 24 - 2 - 2
    triangles = [[0, 1, 7], [0, 7, 5], [0, 5, 4], [0, 4, 6], [0, 6, 3], [6, 5, 3], [9, 8, 3], [8, 2, 3],
                 [1, 2, 8], [1, 8, 7]]
    report = validate(rings, triangles)
    assert report.valid and report.conforming
    dropped = validate(rings, triangles[:-1])
    assert not dropped.valid and dropped.area_deviation == -1  # triangle (6,0),(5,3),(5,1) has area 1


def test_holes_may_be_given_in_either_orientation():
    outer = [[0, 0], [4, 0], [4, 4], [0, 4]]
    hole = [[1, 1], [3, 1], [3, 3], [1, 3]]
    triangles = [[0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]]
    assert validate([outer, hole], triangles).valid
    assert validate([outer[::-1], hole[::-1]], [[3 - a if a < 4 else 11 - a for a in t] for t in triangles]).valid


def test_fractions_and_big_integers_are_exact():
    third = F(1, 3)
    rings = [[[0, 0], [1, 0], [1, third], [0, third]]]
    assert validate(rings, [[0, 1, 2], [0, 2, 3]]).valid
    big = 2 ** 60
    rings = [[[0, 0], [big + 1, 0], [big + 1, big], [0, big]]]
    assert validate(rings, [[0, 1, 2], [0, 2, 3]]).valid
    report = validate(rings, [[0, 1, 2]])
    assert report.area_deviation == -F((big + 1) * big, 2)


# ---- defects -----------------------------------------------------------------------------------

def test_missing_triangle_is_a_gap_along_the_diagonal():
    report = validate(SQUARE, [[0, 1, 2]])
    assert not report.valid
    assert report.area_deviation == -2
    gaps = {(d.start, d.end): (d.side, d.value) for d in report.defects if d.kind == "gap"}
    assert set(d.kind for d in report.defects) == {"gap"}
    # the uncovered triangle (0,0),(2,2),(0,2): its three sides, each with the hole on its inner side
    assert gaps == {((0, 0), (2, 2)): ("left", -1), ((0, 2), (2, 2)): ("right", -1),
                    ((0, 0), (0, 2)): ("right", -1)}


def test_duplicated_triangle_is_an_overlap():
    report = validate(SQUARE, [[0, 1, 2], [0, 2, 3], [0, 1, 2]])
    assert [d.triangles for d in report.defects if d.kind == "overlap"] == [(0, 2)]
    assert report.area_deviation == 2
    assert {d.kind for d in report.defects} == {"overlap", "excess"}


def test_flipped_triangle():
    report = validate(SQUARE, [[0, 2, 1], [0, 2, 3]])
    kinds = [d.kind for d in report.defects]
    assert kinds[0] == "clockwise_triangle" and report.defects[0].triangle == 0
    assert report.area_deviation == -4  # the flipped triangle counts -2 instead of +2
    with pytest.raises(TriangulationDefectError) as info:
        check_triangulation(SQUARE, [[0, 2, 1], [0, 2, 3]])
    assert info.value.defect.kind == "clockwise_triangle"
    assert not is_valid_triangulation(SQUARE, [[0, 2, 1], [0, 2, 3]])


def test_zero_area_sliver():
    rings = [[[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]]
    report = validate(rings, [[0, 1, 2], [0, 2, 3], [0, 3, 4]])
    assert [(d.kind, d.triangle) for d in report.defects] == [("zero_area_triangle", 0)]
    assert report.area_deviation == 0


def test_t_junction_tiling_is_valid_but_not_conforming():
    rings = [[[0, 0], [1, 0], [2, 0], [2, 2], [0, 2]]]
    report = validate(rings, [[0, 2, 3], [0, 3, 4]])
    assert report.valid and not report.conforming
    assert [(t.vertex, t.point, t.triangle, t.edge) for t in report.t_junctions] == [(1, (1, 0), 0, 0)]
    assert report.boundary_corners_missing == [1]


def test_interior_t_junction_between_triangles():
    rings = [[[0, 0], [2, 0], [2, 2], [1, 1], [0, 2]]]  # reflex vertex (1, 1)
    # (0,0),(2,0),(1,1) | (2,0),(2,2),(1,1) | (0,0),(1,1),(0,2): a fan, conforming
    assert validate(rings, [[0, 1, 3], [1, 2, 3], [0, 3, 4]]).conforming
    square = [[[0, 0], [2, 0], [2, 2], [0, 2]], [[1, 1], [1, 1], [1, 1]]]  # a zero-area hole at the centre
    # unused and off the region's boundary: the diagonal through it is no T-junction
    report = validate(square, [[0, 1, 2], [0, 2, 3]])
    assert report.valid and report.conforming and report.t_junctions == []
    # used by the triangles on one side of the diagonal, inside the long edge on the other side
    report = validate(square, [[0, 1, 4], [1, 2, 4], [0, 2, 3]])
    assert report.valid and not report.conforming
    assert [(t.vertex, t.triangle, t.edge) for t in report.t_junctions] == [(4, 2, 0)]


def test_ring_winding_twice_through_a_touching_vertex_is_caught():
    # a ring that runs round the square, then round a smaller square inside it from the shared
    # corner (0, 0): w = 2 inside the small one. Triangulating both loops gives matching edges, all
    # counter-clockwise, so only the overlap (or w = 2) can refute it.
    ring = [[0, 0], [4, 0], [4, 4], [0, 4], [0, 0], [2, 1], [2, 2], [1, 2]]
    report = validate([ring], [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    assert not report.valid and report.area_deviation == 0
    assert {d.kind for d in report.defects} == {"overlap", "ill_formed_input"}
    [defect] = report.winding_defects
    assert defect.winding == 2 == winding_number([ring], defect.witness)
    twice = [[0, 0], [4, 0], [4, 4], [0, 4]] * 2
    assert not validate([twice], [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]).valid


def test_triangle_outside_the_region():
    report = validate(SQUARE, [[[0, 0], [2, 0], [2, 2]], [[0, 0], [2, 2], [0, 2]], [[3, 0], [4, 0], [4, 1]]])
    assert [d.triangle for d in report.defects if d.kind == "outside_region"] == [2]
    assert report.area_deviation == F(1, 2)
    assert {d.kind for d in report.steiner_points} == {"steiner_point"} and len(report.steiner_points) == 3


def test_steiner_points_are_defects_only_when_asked():
    triples = [[[0, 0], [2, 0], [1, 1]], [[2, 0], [2, 2], [1, 1]], [[2, 2], [0, 2], [1, 1]], [[0, 2], [0, 0], [1, 1]]]
    report = validate(SQUARE, triples)
    assert report.valid and [s.point for s in report.steiner_points] == [(1, 1)]
    strict = validate(SQUARE, triples, allow_steiner=False)
    assert not strict.valid and [d.kind for d in strict.defects] == ["steiner_point"]


def test_one_ulp_move_is_caught():
    x = math.nextafter(2.0, 3.0)
    report = validate(SQUARE, [[[0, 0], [x, 0], [2, 2]], [[0, 0], [2, 2], [0, 2]]])
    assert not report.valid
    assert report.area_deviation == F(x) - 2  # area x instead of 2


# ---- ill-formed input --------------------------------------------------------------------------

@pytest.mark.parametrize("rings, expected", [
    ([[[0, 0], [4, 0], [4, 4], [0, 4]], [[3, 1], [6, 1], [6, 3], [3, 3]]], -1),   # hole sticking out
    ([[[0, 10], [6, -8], [-10, 3], [10, 3], [-6, -8]]], 2),                        # pentagram
    ([[[0, 0], [4, 0], [4, 4], [0, 4]], [[5, 0], [6, 0], [6, 1]]], -1),           # hole outside
])
def test_ill_formed_input_has_an_exact_witness(rings, expected):
    report = validate(rings, [])
    assert not report.valid
    [defect] = report.winding_defects
    assert defect.kind == "ill_formed_input" and defect.winding == expected
    assert not on_some_edge(rings, defect.witness)
    assert winding_number(rings, defect.witness) == expected


def test_well_formed_input_has_no_winding_defect():
    assert validate(SQUARE, []).winding_defects == []
    assert validate(SQUARE, [[0, 1, 2]]).winding_defects == []


# ---- bad input ---------------------------------------------------------------------------------

@pytest.mark.parametrize("rings, triangles, words", [
    ([[[0, 0], [1, float("nan")], [0, 1]]], [[0, 1, 2]], "NaN"),
    ([[[0, 0], [1, float("inf")], [0, 1]]], [[0, 1, 2]], "NaN or infinite"),
    ([[[0, 0], [1, 0, 3], [0, 1]]], [[0, 1, 2]], "pair"),
    ([[[0, 0], [1, 0], [0]]], [[0, 1, 2]], "pair"),
    ([[[0, 0], [1, "a"], [0, 1]]], [[0, 1, 2]], "not a real number"),
    ([np.array([[False, False], [True, False], [False, True]])], [[0, 1, 2]], "not numbers"),
    ([[[0, 0], [1, None], [0, 1]]], [[0, 1, 2]], "not a real number"),
    ([[[0, 0], [1, 0], [0, 1]]], [[0, 1, 3]], "out of range"),
    ([[[0, 0], [1, 0], [0, 1]]], [[0, 1, -1]], "out of range"),
    ([[[0, 0], [1, 0], [0, 1]]], [[0, 1.5, 2]], "integers"),
    ([[[0, 0], [1, 0], [0, 1]]], [0, 1], "multiple of 3"),
    ([[[0, 0], [1, 0], [0, 1]]], [[0, 1], [2]], "ragged"),
    ([[[0, 0], [1, 0], [0, 1]]], [[0, 1, 2, 3]], "shape"),
    ("not rings", [], "list of rings"),
])
def test_bad_input_raises_input_error(rings, triangles, words):
    with pytest.raises(InputError, match=words):
        validate(rings, triangles)


def test_unknown_fill_rule_is_an_input_error():
    with pytest.raises(InputError, match="fill rule"):
        validate(SQUARE, [], fill_rule="sideways")


# ---- fill rules: rings as given, region {rule(w)} ----------------------------------------------

BOWTIE = [[[0, 0], [2, 2], [2, 0], [0, 2]]]  # crosses itself at (1, 1)
LEFT = [[0, 0], [1, 1], [0, 2]]   # w = +1 there (counter-clockwise lobe)
RIGHT = [[1, 1], [2, 0], [2, 2]]  # w = -1 there


@pytest.mark.parametrize("rule, triangles, valid", [
    ("nonzero", [LEFT, RIGHT], True), ("evenodd", [LEFT, RIGHT], True),
    ("positive", [LEFT], True), ("negative", [RIGHT], True), ("abs_geq_two", [], True),
    ("positive", [LEFT, RIGHT], False), ("negative", [LEFT], False), ("nonzero", [LEFT], False),
])
def test_fill_rules_on_a_bowtie(rule, triangles, valid):
    report = validate(BOWTIE, triangles, fill_rule=rule)
    assert report.valid == valid
    assert [s.point for s in report.steiner_points] == ([(1, 1)] if triangles else [])


OVERLAPPING = [[[0, 0], [2, 0], [2, 2], [0, 2]], [[1, 1], [3, 1], [3, 3], [1, 3]]]  # w = 2 on [1,2]^2
MIDDLE = [[[1, 1], [2, 1], [2, 2]], [[1, 1], [2, 2], [1, 2]]]
RIM = [[[0, 0], [2, 0], [1, 1]], [[2, 0], [2, 1], [1, 1]], [[0, 0], [1, 1], [0, 2]], [[0, 2], [1, 1], [1, 2]],
       [[2, 1], [3, 1], [2, 2]], [[3, 1], [3, 3], [2, 2]], [[2, 2], [3, 3], [1, 3]], [[1, 3], [1, 2], [2, 2]]]


@pytest.mark.parametrize("rule, triangles, area", [
    ("nonzero", MIDDLE + RIM, 7), ("positive", MIDDLE + RIM, 7), ("abs_geq_two", MIDDLE, 1),
    ("evenodd", RIM, 6),
])
def test_fill_rules_on_overlapping_squares(rule, triangles, area):
    assert validate(OVERLAPPING, triangles, fill_rule=rule).valid
    wrong = validate(OVERLAPPING, MIDDLE + RIM if rule == "evenodd" else triangles[1:], fill_rule=rule)
    assert not wrong.valid
    expected = 1 if rule == "evenodd" else -F(1, 2)  # the doubled middle counted once more; one half-square missing
    assert wrong.area_deviation == expected
    assert validate(OVERLAPPING, [], fill_rule="negative").valid


def test_defect_kinds_are_an_enum_that_reads_as_its_name():
    from earclip_exact import DefectKind
    report = validate([[[0, 0], [2, 0], [2, 2], [0, 2]]], [[0, 2, 1], [0, 2, 3]])
    kind = report.defects[0].kind
    assert kind is DefectKind.CLOCKWISE_TRIANGLE
    assert kind == "clockwise_triangle" and f"{kind}" == "clockwise_triangle"
    assert {"clockwise_triangle": 1}[kind] == 1  # hashes as its name
    assert json.loads(json.dumps(report.to_json()))["defects"][0]["kind"] == "clockwise_triangle"
    assert set(report.counts()) <= {k.value for k in DefectKind}
