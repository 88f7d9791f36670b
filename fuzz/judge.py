"""Judge an outcome: the defect kinds of a target's answer on one polygon, by the exact validator.

Kinds
-----
crash, timeout
    The worker died, or was killed at the time cap.
raised:TYPE
    The target raised on well-formed input (``raised:InvalidPolygonError`` included).
bad_witness
    An ``InvalidPolygonError`` whose witness is on an edge, or whose winding number, recomputed
    exactly with Fractions (``fuzz.oracle``), is not the one reported or lies in {0, 1}.
accepted_ill_formed
    earclip_exact answered on input that has a point of winding number outside {0, 1}.
gap, excess, overlap, clockwise_triangle, zero_area_triangle, ... (the validator's kinds)
    The triangles do not tile the region.
t_junction, boundary_corner_missing
    The triangles tile the region but do not conform to the input vertices.
bad_output
    The answer is unreadable (indices out of range, NaN, wrong shape).
generator_ill_formed
    The generated input itself is ill formed (a bug of the strategies, not of the target).

An empty list means the outcome is right.
"""
from fractions import Fraction

from .families import ILL_FORMED_FAMILIES
from .oracle import winding_number

SEVERITY = ("crash", "timeout", "generator_ill_formed", "bad_witness", "accepted_ill_formed",
            "bad_output", "overlap", "excess", "gap", "outside_region", "clockwise_triangle",
            "zero_area_triangle", "boundary_mismatch")


def judge(rings, outcome, family=None):
    """Return the sorted defect kinds of an ``Outcome`` on ``rings`` (empty when it is right).

    Examples
    --------
    >>> from fuzz.targets import Outcome
    >>> square = [[(0, 0), (2, 0), (2, 2), (0, 2)]]
    >>> judge(square, Outcome("t", triangles=[[0, 1, 2], [0, 2, 3]]))
    []
    >>> judge(square, Outcome("t", triangles=[[0, 1, 2]]))
    ['gap']
    >>> judge(square, Outcome("t", timed_out=True))
    ['timeout']
    """
    expect_rejection = family in ILL_FORMED_FAMILIES
    if outcome.crashed:
        return ["crash"]
    if outcome.timed_out:
        return ["timeout"]
    if outcome.error_type == "InvalidPolygonError" and outcome.witness is not None:
        return judge_rejection(rings, outcome, expect_rejection)
    if outcome.error_type is not None:
        return [] if expect_rejection else [f"raised:{outcome.error_type}"]
    if expect_rejection:
        return ["accepted_ill_formed"] if outcome.target.startswith("earclip_exact") else []
    return judge_triangles(rings, outcome)


def judge_rejection(rings, outcome, expect_rejection):
    """Check a rejection's witness with the exact winding number; say whether it was due."""
    witness = tuple(Fraction(v) for v in outcome.witness)
    w = winding_number(rings, witness)
    if w is None or w in (0, 1) or w != outcome.winding:
        return ["bad_witness"]
    return [] if expect_rejection else ["generator_ill_formed"]


def judge_triangles(rings, outcome):
    """Validate the answered triangles exactly; return the defect and conformance kinds."""
    from earclip_exact.errors import InputError
    from earclip_exact import validate
    try:
        report = validate([[list(p) for p in ring] for ring in rings], outcome.triangles or [],
                          None if outcome.coordinates else outcome.vertices)
    except InputError:
        return ["bad_output"]
    except Exception as exc:  # the oracle itself failed: record it, keep fuzzing
        return [f"validator_error:{type(exc).__name__}"]
    kinds = set()
    for defect in report.defects:
        kinds.add("generator_ill_formed" if defect.kind == "ill_formed_input" else str(defect.kind))
    if report.valid and not report.conforming:
        if report.t_junctions:
            kinds.add("t_junction")
        if report.boundary_corners_missing:
            kinds.add("boundary_corner_missing")
        if not kinds:
            kinds.add("not_conforming")
    return sorted(kinds)


def primary_kind(kinds):
    """The most severe of the kinds: the one a shrink must keep and a file is named after."""
    for kind in SEVERITY:
        if kind in kinds:
            return kind
    return sorted(kinds)[0]
