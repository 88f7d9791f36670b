"""The exact triangulation validator: prove or refute that triangles tile a polygon.

The region
----------
Orient ring 0 (the outer ring; in a GeoJSON MultiPolygon, the first ring of each polygon)
counter-clockwise and every other ring (a hole) clockwise, by the sign of its exact signed area;
a ring of zero signed area has no orientation and is taken as given. Let B be the 1-chain of these directed edges and w(p) its winding number at a point p on
no edge. The polygon is well
formed when w is 0 or 1 everywhere; the region is {w = 1}.

Why coverage is decided exactly
-------------------------------
Let T be the triangles and dT the 1-chain of their directed edges. For a point p on no edge the
winding number of dT at p is the number of counter-clockwise triangles containing p minus the
number of clockwise ones (winding numbers add over chains, and a triangle winds +1 or -1 around
its interior, 0 outside). The validator checks

1. every triangle is counter-clockwise with positive area (exact ``orient2d``);
2. no two triangles have intersecting interiors (the sweep below; or an exact separating-axis
   test on candidate pairs from bounding boxes; or, when 1 and 3 hold, the equivalent statement
   that w is 0 or 1, see below);
3. dT - B vanishes as a 1-chain: on every supporting line (an exact rational key), the signed
   multiplicities of all segments on it sum to zero on every elementary interval between the
   endpoints lying on that line. Segments with the same two endpoints are cancelled first, by
   point id; that is the same sum, evaluated early.

If 3 holds, dT and B have the same winding number everywhere off the segments, so by 1 the
coverage count cov(p) equals w(p). By 2, cov is 0 or 1, hence w is 0 or 1: the input is well
formed, and the triangles cover exactly {w = 1}, with disjoint interiors -- they tile the region.
Conversely a tiling gives cov = 1 on {w = 1} and 0 elsewhere, i.e. cov = w off the segments, and
two chains whose winding numbers agree everywhere are equal (the jump of the winding number
across a segment is its multiplicity), so 3 holds.

The compiled proof (``compiled``, C++ in ``csrc/certify.hpp``)
------------------------------------------------------------------
For float coordinates in Shewchuk's safe domain (each 0 or 2**-200 <= |v| <= 2**200, where his
orient2d is exact) a single sweep proves 1-3 together in O(n log n) time and O(n) memory, or says
that it cannot; then the exact path below decides. It never refutes: it can make a validation
faster, never change its verdict. The segments are the triangle edges and the oriented ring
edges, merged by point id, each with its triangle multiplicity t and boundary multiplicity b.
The sweep line is x + e*y = const (e infinitely small), so no segment is parallel to it, and
"above" a segment means on its left, directed from its lexicographically smaller end.

* Pieces. A point lying inside an active segment splits it there; segments leaving one point
  along one ray are merged into the shortest (counts summed), the rest going on from its end.
  So the pieces are exactly the elementary intervals of 3, and checking t == b on each piece is
  check 3. A proper crossing of two pieces stops the proof (Shamos-Hoey: at the leftmost
  crossing, two of the pieces through it were neighbours in the status since they last became
  neighbours, and every pair that becomes neighbours is tested exactly). Before the leftmost
  crossing the status is consistently ordered, so every point lying inside a piece is found.
* Coverage. Crossing a piece upward changes cov by its t (a counter-clockwise triangle lies on
  the left of its edges directed forward and on the right of those directed backward). The value
  just above each piece is cov just below it (the value above its lower neighbour, or 0) plus t,
  fixed when the piece is inserted; it stays right while the piece is active, because at every
  point the t of the pieces ending there and of those starting there sum to the same value (each
  triangle with a corner there contributes equally to both, and a split piece to both halves).
  Every point on no segment lies just above some piece, or below all of them (cov = 0), so
  checking 0 <= cov <= 1 above every piece is check 2 for all triangles at once.
* Orientation (check 1) is orient2d per triangle; the ring orientations are the exact signs of
  their areas, summed as expansions (Two_Product, Grow_Expansion_Zeroelim).
The same sweep lists the T-junctions and the unused input vertices on the region's boundary
(the points where pieces with b != 0 meet), as the exact path does.

In the same situation (1 and 3), 2 is equivalent to w <= 1, a property of the rings alone. It is
proven fastest by asking the coverage count (= w) just beside one piece of every chain of ring
pieces (``prove_well_formed``), since a face where w > 1 lies beside some piece; when that does
not apply (crossing rings, Fractions) the separating-axis test decides.

This is also why w must lie in {0, 1}: with w = 2 somewhere (say two outer rings overlapping) no set of non-overlapping triangles has the
boundary B, and reading the region as {w = 1} would silently drop the doubled part; such input
is reported as ``ill_formed_input`` with an exact witness point on no edge and its winding number.

Fill rules
----------
With ``fill_rule`` the rings are taken as given (not re-oriented) and the region is
R = {p : rule(w(p))}. The ring edges are split at every crossing and every vertex touching another
edge; w on both sides of each piece is computed exactly (once per chain of pieces, by a ray from a
symbolically perturbed point), and the piece enters a new boundary chain B' with multiplicity
rule(w on its left) - rule(w on its right). The winding number of B' is the indicator of R, so
the same three checks with B' in place of B prove that the triangles tile R.

Floats serve only to pick candidates (bounding boxes of rounded coordinates, which never lose a
true candidate because rounding to nearest is monotone); every decision is an exact predicate or
exact rational arithmetic. When the triangulation is not valid, each nonzero interval of 3 is
classified by the exact value of cov - w just beside it (a symbolically perturbed point): below 0
is a ``gap`` (region not covered), above 0 an ``excess`` (covered twice, or outside the region).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from fractions import Fraction
from typing import Any

import numpy as np

from ..errors import InputError, TriangulationDefectError
from ..fill_rules import check_fill_rule, filling
from .chain import (area_of_residual, cancel_by_id, oriented_boundary_edges,
                             reduce_on_lines, triangle_edges)
from .geometry import (beside, boxes, centroid_point, coverage_at, filled_boundary, find_ill_formed,
                                orient_rows,
                                on_region_boundary, overlapping_pairs, points_inside_edges, ring_orientations, winding_at)
from .compiled import PROVEN, certify_raw
from .inputs import number_input, read_input, with_points
from .wellformed import a_proper_crossing, prove_well_formed

MAX_CLASSIFIED = 500  # beyond this many mismatched pieces, the rest are reported unclassified


class DefectKind(str, Enum):
    """What a defect is. A ``str`` (``kind == "gap"``, JSON and dict keys see the plain name)."""

    CLOCKWISE_TRIANGLE = "clockwise_triangle"
    ZERO_AREA_TRIANGLE = "zero_area_triangle"
    OUTSIDE_REGION = "outside_region"
    OVERLAP = "overlap"
    GAP = "gap"
    EXCESS = "excess"
    BOUNDARY_MISMATCH = "boundary_mismatch"
    STEINER_POINT = "steiner_point"
    T_JUNCTION = "t_junction"
    ILL_FORMED_INPUT = "ill_formed_input"

    __hash__ = str.__hash__  # hash as the plain name, so either finds a dict entry

    def __str__(self):
        return self.value


@dataclass(frozen=True)
class Defect:
    """Base class of what the validator reports; ``kind`` (a DefectKind) names it."""

    kind: DefectKind

    def __str__(self):
        return self.kind.replace("_", " ")


@dataclass(frozen=True)
class TriangleDefect(Defect):
    """A triangle that is clockwise, of zero area, or outside the region (kind says which).

    ``triangle`` is its index in the input; ``corners`` its exact corners (Fractions).
    """

    triangle: int = -1
    corners: tuple = ()

    def __str__(self):
        what = {DefectKind.CLOCKWISE_TRIANGLE: "is clockwise",
                DefectKind.ZERO_AREA_TRIANGLE: "has zero area",
                DefectKind.OUTSIDE_REGION: "lies outside the region"}.get(self.kind, self.kind)
        return f"triangle {self.triangle} {what}: corners {format_points(self.corners)}"


@dataclass(frozen=True)
class OverlapDefect(Defect):
    """Two triangles whose interiors intersect."""

    triangles: tuple = ()

    def __str__(self):
        return f"triangles {self.triangles[0]} and {self.triangles[1]} overlap"


@dataclass(frozen=True)
class BoundaryDefect(Defect):
    """A piece start -> end of a supporting line where the triangles' boundary misses the region's.

    ``kind`` is ``gap`` (cov - w < 0 on ``side``: region left uncovered), ``excess`` (cov - w > 0:
    covered twice or outside the region), or ``boundary_mismatch`` (not classified, past
    ``MAX_CLASSIFIED`` pieces). ``side`` is ``"left"`` or ``"right"`` of start -> end and ``value``
    is cov - w there; ``triangle_multiplicity`` and ``boundary_multiplicity`` are the signed
    multiplicities (direction start -> end) of triangle edges and of the oriented boundary.
    """

    start: tuple = ()
    end: tuple = ()
    side: str = ""
    value: int = 0
    triangle_multiplicity: int = 0
    boundary_multiplicity: int = 0

    def __str__(self):
        what = {DefectKind.GAP: "gap (not covered)",
                DefectKind.EXCESS: "excess (covered twice or outside)"}.get(self.kind, "boundary mismatch")
        return (f"{what} on the {self.side or 'unknown'} of the segment {format_points((self.start, self.end))}"
                f" (triangle edges {self.triangle_multiplicity}, region boundary {self.boundary_multiplicity})")


@dataclass(frozen=True)
class SteinerPoint(Defect):
    """A triangle corner that is not an input vertex."""

    point: tuple = ()
    triangles: tuple = ()

    def __str__(self):
        return f"Steiner point {format_points((self.point,))} (not an input vertex), in triangles {list(self.triangles)[:6]}"


@dataclass(frozen=True)
class TJunction(Defect):
    """An input vertex lying in the open interior of a triangle edge (edge k runs from corner k to k+1)."""

    vertex: int = -1
    point: tuple = ()
    triangle: int = -1
    edge: int = -1

    def __str__(self):
        return (f"T-junction: input vertex {self.vertex} {format_points((self.point,))} lies inside "
                f"edge {self.edge} of triangle {self.triangle}")


@dataclass(frozen=True)
class IllFormedInput(Defect):
    """The rings do not define a region: the winding number at ``witness`` (on no edge) is ``winding``."""

    witness: tuple = ()
    winding: int = 0

    def __str__(self):
        return (f"ill-formed input: winding number {self.winding} at {format_points((self.witness,))},"
                f" outside {{0, 1}}")


@dataclass
class ValidationReport:
    """The validator's verdict and everything it found.

    Attributes
    ----------
    valid : bool
        The triangles tile the region exactly (no defects).
    conforming : bool
        Valid, no T-junction, and every input vertex on the region's boundary is a triangle corner.
    defects : list of Defect
        Everything wrong, typed; Steiner points only when ``allow_steiner=False``.
    steiner_points : list of SteinerPoint
    t_junctions : list of TJunction
    area_deviation : fractions.Fraction
        Exact signed area of the triangles (clockwise ones count negative) minus the integral of
        w (the region's area when the input is well formed).
    winding_defects : list of IllFormedInput
    boundary_corners_missing : list of int
        Input rows of vertices on the region's boundary that are no triangle corner.
    """

    valid: bool
    conforming: bool
    defects: list
    steiner_points: list
    t_junctions: list
    area_deviation: Fraction
    winding_defects: list
    boundary_corners_missing: list = field(default_factory=list)
    n_triangles: int = 0

    def counts(self):
        """Number of defects per kind (T-junctions and Steiner points included under their kinds)."""
        out = {}
        for d in self.defects + self.t_junctions + ([] if any(
                d.kind == DefectKind.STEINER_POINT for d in self.defects) else self.steiner_points):
            out[d.kind.value] = out.get(d.kind.value, 0) + 1
        return out

    def to_json(self):
        """A JSON-ready dict: verdicts, counts, and each defect with exact values as strings."""
        return {
            "valid": self.valid, "conforming": self.conforming, "triangles": self.n_triangles,
            "area_deviation": str(self.area_deviation), "counts": self.counts(),
            "defects": [defect_to_json(d) for d in self.defects],
            "t_junctions": [defect_to_json(d) for d in self.t_junctions],
            "steiner_points": [defect_to_json(d) for d in self.steiner_points],
        }


def defect_to_json(defect):
    """A defect as a dict; exact numbers become strings like ``"1/3"``, pairs become lists."""
    out = {}
    for name, value in vars(defect).items():
        out[name] = json_value(value)
    out["message"] = str(defect)
    return out


def json_value(value):
    if isinstance(value, Fraction):
        return str(value) if value.denominator != 1 else int(value)
    if isinstance(value, (tuple, list)):
        return [json_value(v) for v in value]
    return value


def format_points(points):
    """Exact points as text: ``(1/3, 2)``, with a float reading when a coordinate is not an integer."""
    parts = []
    for x, y in points:
        text = f"({x}, {y})"
        if Fraction(x).denominator != 1 or Fraction(y).denominator != 1:
            text += f" ~({float(x):.17g}, {float(y):.17g})"
        parts.append(text)
    return " -> ".join(parts)


def validate(rings: Any, triangles: Any, vertices: Any = None, *, allow_steiner: bool = True,
             fill_rule: str | None = None) -> ValidationReport:
    """Decide exactly whether the triangles tile the region of the rings, and report every defect.

    Parameters
    ----------
    rings : list of rings, GeoJSON mapping, or object with ``__geo_interface__``
        What ``triangulate`` takes: a list of rings (ring 0 is the outer boundary, the others
        holes), each a list of ``[x, y]`` or an (n, 2) array, its closing point repeated or not;
        or a GeoJSON Polygon or MultiPolygon (a Feature holding one, a shapely geometry), whose
        polygons each have an outer ring first. Coordinates: any finite real (float, int,
        Fraction) whose nearest float64 is finite, as for ``triangulate``.
    triangles : array_like or Triangulation
        (m, 3) indices into the concatenated input vertices (ring by ring, as given, closing points
        included when given), a flat earcut-style list of 3m indices, (m, 3, 2) coordinates, or
        the ``Triangulation`` that ``triangulate`` returned: then its triangles, its exact
        vertices (crossing points of a fill rule exactly, not rounded) and its fill rule are used.
    vertices : array_like, optional
        (k, 2) coordinates that the indices refer to instead; they are matched to input vertices by
        exact equality, and the others are Steiner points. Rounded coordinates (``t.vertices``
        of a fill-rule result) are judged as given, so the rounded mesh may be invalid where the
        exact one is valid; ``check_rounded`` decides the rounded mesh.
    allow_steiner : bool
        When False, every triangle corner that is not an input vertex is a defect.
    fill_rule : {None, "evenodd", "nonzero", "positive", "negative", "abs_geq_two"}
        None (the default) is the strict reading above, or the rule of a ``Triangulation`` given
        as ``triangles``. With a rule, the rings are taken as given (not re-oriented, crossings
        allowed) and the region is {p : rule(w(p))}.

    Returns
    -------
    ValidationReport

    Raises
    ------
    InputError
        On NaN or infinite coordinates (or beyond the float64 range), ragged or wrongly shaped
        input, indices out of range or not integers (booleans included), triangles of None, an
        ``allow_steiner`` that is not a bool, an unknown fill rule.

    Examples
    --------
    >>> square = [[[0, 0], [2, 0], [2, 2], [0, 2]]]
    >>> validate(square, [[0, 1, 2], [0, 2, 3]]).valid
    True
    >>> report = validate(square, [[0, 1, 2]])
    >>> report.valid, report.area_deviation, sorted(report.counts())
    (False, Fraction(-2, 1), ['gap'])
    >>> validate(square, [[0, 2, 1], [0, 2, 3]]).defects[0].kind
    <DefectKind.CLOCKWISE_TRIANGLE: 'clockwise_triangle'>
    """
    if allow_steiner is not True and allow_steiner is not False:
        raise InputError(f"allow_steiner must be True or False, got {allow_steiner!r}", "allow_steiner")
    check_fill_rule(fill_rule, allow_none=True)
    triangles, vertices, fill_rule = unpack_triangulation(triangles, vertices, fill_rule)
    raw = read_input(rings, triangles, vertices)
    single = raw.outer is None or not any(raw.outer[1:])  # the compiled proof: one polygon
    if fill_rule is None and raw.float_exact and single:
        status, t_junctions, missing = certify_raw(raw)
        if status == PROVEN:
            return proven_report(input_rows(raw), len(raw.triangles), t_junctions, missing)
    return Validation(number_input(raw), allow_steiner, fill_rule).run()


def input_rows(raw):
    """The (n, 2) float64 input vertices of a RawInput, ring by ring."""
    return np.concatenate([c.xy for c in raw.rings]) if raw.rings else np.zeros((0, 2))


def proven_report(xy, n_triangles, t_junctions, missing):
    """The report of a triangulation the compiled path proved valid.

    `xy`: the input rows; `t_junctions`: (input row, triangle edge 3 t + k) pairs; `missing`:
    input rows of unused vertices on the region's boundary.
    """
    point = lambda row: (Fraction(float(xy[row, 0])), Fraction(float(xy[row, 1])))
    found = sorted(t_junctions, key=lambda re: (re[1], float(xy[re[0], 0]), float(xy[re[0], 1])))
    junctions = [TJunction(DefectKind.T_JUNCTION, row, point(row), e // 3, e % 3) for row, e in found]
    conforming = not junctions and not missing
    return ValidationReport(True, conforming, [], [], junctions, Fraction(0), [], sorted(missing), n_triangles)


def unpack_triangulation(triangles, vertices, fill_rule):
    """(triangles, vertices, fill_rule) of a ``Triangulation`` given as ``triangles``; else as given.

    Read by its attributes (``triangles``, ``exact_vertices`` or the cheaper ``points``, and
    ``fill_rule``), so the validator needs nothing from the triangulator's modules.
    """
    if not (hasattr(triangles, "triangles") and hasattr(triangles, "exact_vertices")):
        return triangles, vertices, fill_rule
    if vertices is not None:
        raise InputError("a Triangulation brings its own vertices; do not pass `vertices` with it",
                         "vertices")
    exact = getattr(triangles, "points", None)
    exact = triangles.exact_vertices if exact is None else exact
    rule = fill_rule if fill_rule is not None else getattr(triangles, "fill_rule", None)
    return triangles.triangles, list(exact), rule


@dataclass
class Chain:
    """The 1-chain of triangle edges minus the boundary: the triangle edges (u, v) by corner, which
    survived cancellation by id, the pieces left per supporting line, and the exact area deviation."""

    tri_u: np.ndarray
    tri_v: np.ndarray
    survived: np.ndarray
    pieces: list
    deviation: Fraction


class Validation:
    """One run of the validator; all state lives here, for the length of the call."""

    def __init__(self, problem, allow_steiner, fill_rule=None):
        self.problem = problem
        self.allow_steiner = allow_steiner
        self.fill_rule = fill_rule
        self.defects = []

    def run(self):
        """The stages, in order; each is a method below."""
        self.boundary = self.region_boundary()
        signs = self.orient_triangles()
        steiner = self.find_steiner_points()
        chain = self.reduce_chain()
        overlapping = self.find_overlaps(signs, chain)
        winding = self.diagnose_if_invalid(signs, chain, overlapping)
        return self.conclude(steiner, chain, winding)

    def region_boundary(self):
        """Directed edges (u, v) of the region's boundary: the rings oriented, or the filled region's."""
        if self.fill_rule is not None:
            return self.filled_region_boundary()
        p = self.problem
        # a ring of zero signed area has no orientation: it is taken as given (a degenerate
        # one cancels on its own; a figure eight with lobes of equal area does not)
        orientations = [1 if sign == 0 else sign * (1 if p.is_outer(k) else -1)
                        for k, sign in enumerate(ring_orientations(p, p.rings))]
        return oriented_boundary_edges(p.rings, orientations)

    def orient_triangles(self):
        """orient2d of every triangle; clockwise and zero-area ones become defects."""
        tri = self.problem.triangles
        signs = orient_rows(self.problem, tri[:, 0], tri[:, 1], tri[:, 2])
        self.report_bad_orientations(signs)
        return signs

    def reduce_chain(self):
        """The 1-chain of triangle edges minus the boundary, cancelled by id and then per line."""
        p = self.problem
        tri_u, tri_v = triangle_edges(p.triangles)
        residual, survived = cancel_by_id(tri_u, tri_v, *self.boundary)
        pieces, _ = reduce_on_lines(residual, p.exact_point)
        return Chain(tri_u, tri_v, survived, pieces, area_of_residual(residual, p.exact_point))

    def find_overlaps(self, signs, chain):
        """(k, 2) triangle index pairs whose interiors meet, each also a defect.

        Nothing to search when the chain vanishes, every triangle is counter-clockwise and the
        linear proof shows w <= 1: then coverage = w, which is 0 or 1.
        """
        p = self.problem
        tri = p.triangles
        if not chain.pieces and (signs > 0).all() and prove_well_formed(p, tri, self.boundary):
            return np.zeros((0, 2), dtype=np.int64)
        nondegenerate = np.flatnonzero(signs != 0)
        ccw_tri = np.where((signs < 0)[:, None], tri[:, ::-1], tri)
        overlapping = nondegenerate[overlapping_pairs(p, ccw_tri[nondegenerate])].reshape(-1, 2)
        for i, j in overlapping.tolist():
            self.defects.append(OverlapDefect(DefectKind.OVERLAP, (min(i, j), max(i, j))))
        return overlapping

    def diagnose_if_invalid(self, signs, chain, overlapping):
        """The winding defects, after classifying every defect (nothing to do for a valid result)."""
        if not chain.pieces and not self.defects:
            return []
        suspects = np.unique(np.concatenate([np.flatnonzero(signs <= 0), overlapping.reshape(-1)]))
        return self.diagnose(self.problem.triangles, signs, chain.pieces, chain.survived, suspects)

    def conclude(self, steiner, chain, winding):
        """The report: the verdicts, then conformity (T-junctions, boundary corners missing)."""
        t_junctions = self.find_t_junctions(chain.tri_u, chain.tri_v, chain.survived)
        missing = self.missing_boundary_corners()
        valid = not self.defects
        conforming = valid and not t_junctions and not missing
        return ValidationReport(valid, conforming, self.defects, steiner, t_junctions, chain.deviation,
                                winding, missing, len(self.problem.triangles))

    def filled_region_boundary(self):
        """Directed edges (u, v) of the boundary of {rule(w)}, w from the rings as given.

        Crossing points of the rings join the point table (as exact points that are not input
        vertices; a triangle corner equal to one gets the same id).
        """
        p = self.problem
        raw = oriented_boundary_edges(p.rings, [1] * len(p.rings))
        pieces = filled_boundary(p, raw, filling(self.fill_rule))
        self.problem = p = with_points(p, {q for piece in pieces for q in piece})
        ids = {p.exact_point(i): i for i in range(len(p.xy))}
        u = [ids[a] if jump > 0 else ids[b] for (a, b), jump in pieces.items()]
        v = [ids[b] if jump > 0 else ids[a] for (a, b), jump in pieces.items()]
        return np.array(u, dtype=np.int64), np.array(v, dtype=np.int64)

    def report_bad_orientations(self, signs):
        p = self.problem
        for t in np.flatnonzero(signs <= 0).tolist():
            kind = DefectKind.CLOCKWISE_TRIANGLE if signs[t] < 0 else DefectKind.ZERO_AREA_TRIANGLE
            corners = tuple(p.exact_point(v) for v in p.triangles[t].tolist())
            self.defects.append(TriangleDefect(kind, t, corners))

    def find_steiner_points(self):
        p = self.problem
        corners = p.triangles.reshape(-1)
        new = np.flatnonzero(~p.is_input[corners])
        by_point = {}
        for k in new.tolist():
            by_point.setdefault(int(corners[k]), []).append(k // 3)
        found = [SteinerPoint(DefectKind.STEINER_POINT, p.exact_point(v), tuple(sorted(set(ts))))
                 for v, ts in sorted(by_point.items())]
        if not self.allow_steiner:
            self.defects.extend(found)
        return found

    def diagnose(self, tri, signs, pieces, survived, suspects):
        """Explain an invalid result: ill-formed input, gap and excess pieces, triangles outside.

        Where no suspect triangle (clockwise, degenerate, overlapping) lies, the coverage count
        is 0 or 1; where the residual chain has no support nearby its winding number f is 0; and
        w = coverage - f. So w can leave {0, 1} only inside the box of the residual pieces and the
        suspects, and the search for ill-formed input is limited to it.
        """
        p = self.problem
        edge_box = boxes(p.xy, *self.boundary)
        ill = None  # the boundary of a filled region is well formed by construction
        if self.fill_rule is None:
            ill = self.find_ill_formed_quickly() or find_ill_formed(
                p, self.boundary, self.suspect_box(tri[suspects], pieces))
        winding = []
        if ill is not None:
            winding.append(IllFormedInput(DefectKind.ILL_FORMED_INPUT, ill[0], ill[1]))
            self.defects.extend(winding)
        tri_box = boxes(p.xy, tri[:, 0], tri[:, 1], tri[:, 2]) if len(tri) else None
        for n, piece in enumerate(pieces):
            base = dict(start=piece.start, end=piece.end, triangle_multiplicity=piece.triangle_mult,
                        boundary_multiplicity=piece.boundary_mult)
            if n >= MAX_CLASSIFIED:
                self.defects.append(BoundaryDefect(DefectKind.BOUNDARY_MISMATCH, **base))
                continue
            for side_sign, side in ((1, "left"), (-1, "right")):
                point = beside(piece.start, piece.end, side_sign)
                cov = coverage_at(p, tri, signs, tri_box, point) if tri_box is not None else 0
                value = cov - winding_at(p, self.boundary, edge_box, point)
                if value:
                    kind = DefectKind.GAP if value < 0 else DefectKind.EXCESS
                    self.defects.append(BoundaryDefect(kind, side=side, value=value, **base))
        touched = np.unique(np.flatnonzero(survived) // 3)
        for t in touched[signs[touched] > 0][:MAX_CLASSIFIED].tolist():
            w = winding_at(p, self.boundary, edge_box, centroid_point(p, tri[t].tolist()))
            if w != 1:
                corners = tuple(p.exact_point(v) for v in tri[t].tolist())
                self.defects.append(TriangleDefect(DefectKind.OUTSIDE_REGION, t, corners))
        return winding

    def find_ill_formed_quickly(self):
        """Two ring edges crossing properly usually make w leave {0, 1} right there: look there first.

        (Not always: an edge may be cancelled by its twin. A search near the crossing is exact
        either way; finding nothing there proves nothing, and the caller searches further.)
        """
        p = self.problem
        u, v = self.boundary
        pair = a_proper_crossing(p, u, v)
        if pair is None:
            return None
        ids = np.array([u[pair[0]], v[pair[0]], u[pair[1]], v[pair[1]]])
        xy = p.xy[ids]
        return find_ill_formed(p, self.boundary, (xy[:, 0].min(), xy[:, 0].max(), xy[:, 1].min(), xy[:, 1].max()))

    def suspect_box(self, suspect_tri, pieces):
        """The closed box of the suspect triangles and of the pieces where the chain does not vanish."""
        p = self.problem
        xy = p.xy[suspect_tri.reshape(-1)] if len(suspect_tri) else np.zeros((0, 2))
        ends = [(float(x), float(y)) for piece in pieces for x, y in (piece.start, piece.end)]
        xy = np.concatenate([xy, np.array(ends, dtype=np.float64).reshape(-1, 2)])
        if len(xy) == 0:
            return (0.0, -1.0, 0.0, -1.0)  # an empty box
        return (xy[:, 0].min(), xy[:, 0].max(), xy[:, 1].min(), xy[:, 1].max())

    def find_t_junctions(self, tri_u, tri_v, survived):
        p = self.problem
        found = set()
        # input vertices no triangle uses, on the region's boundary, lying inside a triangle edge.
        # An unused vertex off the boundary (a spike tip, a point of a zero-area ring) is not a
        # vertex of the mesh: an edge passing through it joins no two triangles wrongly.
        used = np.zeros(len(p.xy), dtype=bool)
        used[p.triangles.reshape(-1)] = True
        unused = np.flatnonzero(p.is_input & ~used)
        unused = np.array(on_region_boundary(p, unused, self.boundary), dtype=np.int64)
        for v, e in points_inside_edges(p, unused, tri_u, tri_v):
            found.add((v, e))
        # used input vertices inside a triangle edge: such an edge survives id cancellation
        edges = np.flatnonzero(survived)
        if len(edges):
            used_input = np.flatnonzero(p.is_input & used)
            for v, e in points_inside_edges(p, used_input, tri_u[edges], tri_v[edges]):
                found.add((v, int(edges[e])))
        return [TJunction(DefectKind.T_JUNCTION, int(p.first_row[v]), p.exact_point(v), e // 3, e % 3)
                for v, e in sorted(found, key=lambda ve: (ve[1], ve[0]))]

    def missing_boundary_corners(self):
        p = self.problem
        used = np.zeros(len(p.xy), dtype=bool)
        used[p.triangles.reshape(-1)] = True
        unused = np.flatnonzero(p.is_input & ~used)
        return sorted(int(p.first_row[v]) for v in on_region_boundary(p, unused, self.boundary))


def is_valid_triangulation(rings: Any, triangles: Any, vertices: Any = None, *, allow_steiner: bool = True,
                           fill_rule: str | None = None) -> bool:
    """True when the triangles tile the region of the rings exactly.

    Examples
    --------
    >>> is_valid_triangulation([[[0, 0], [1, 0], [0, 1]]], [0, 1, 2])
    True
    >>> is_valid_triangulation([[[0, 0], [1, 0], [0, 1]]], [0, 2, 1])
    False
    """
    return validate(rings, triangles, vertices, allow_steiner=allow_steiner, fill_rule=fill_rule).valid


def check_triangulation(rings: Any, triangles: Any, vertices: Any = None, *, allow_steiner: bool = True,
                        fill_rule: str | None = None) -> ValidationReport:
    """Raise TriangulationDefectError on the first defect; return the report when valid.

    Examples
    --------
    >>> check_triangulation([[[0, 0], [1, 0], [0, 1]]], [[0, 2, 1]])
    Traceback (most recent call last):
    ...
    earclip_exact.errors.TriangulationDefectError: triangle 0 is clockwise: corners (0, 0) -> (0, 1) -> (1, 0)
    """
    report = validate(rings, triangles, vertices, allow_steiner=allow_steiner, fill_rule=fill_rule)
    if report.defects:
        raise TriangulationDefectError(report.defects[0])
    return report
