"""Exact tests built on orient2d: the questions an ear clipper and a validator ask.

Every function here decides with ``orient2d`` and exact comparisons of coordinates only; each
docstring spells out its degenerate cases.
"""
from enum import Enum

from ._exact import point_to_exact, to_fraction
from .core import orient2d
from .errors import PredicateInputError

_PLAIN = (float, int)


def _point(p, name):
    """Return p as a pair whose coordinates compare exactly with Python's operators.

    Python floats and ints pass through (their comparisons, even mixed, are exact) once known to be
    finite; everything else becomes exact ``mpq``, or raises PredicateInputError naming `name`.
    """
    try:
        x, y = p
    except (TypeError, ValueError):
        return point_to_exact(p, name)
    if type(x) in _PLAIN and type(y) in _PLAIN and x - x == 0 and y - y == 0:
        return x, y
    return point_to_exact(p, name)


def _compare(x, y):
    """-1, 0 or +1 as x <, ==, > y, by exact comparison (never by a rounded difference)."""
    return (x > y) - (x < y)


class SegmentLocation(Enum):
    """Where a point lies relative to a directed segment a -> b."""

    LEFT = "left"
    RIGHT = "right"
    AT_START = "at_start"
    AT_END = "at_end"
    INTERIOR = "interior"
    BEYOND = "beyond"


class TriangleLocation(Enum):
    """Where a point lies relative to a closed triangle."""

    OUTSIDE = "outside"
    ON_EDGE = "on_edge"
    AT_VERTEX = "at_vertex"
    INSIDE = "inside"


class SegmentIntersection(Enum):
    """How two closed segments meet."""

    DISJOINT = "disjoint"
    CROSSING = "crossing"
    TOUCHING = "touching"
    OVERLAP = "overlap"


class SectorLocation(Enum):
    """Where a point lies relative to the sector of a vertex."""

    INSIDE = "inside"
    OUTSIDE = "outside"
    ON_FIRST = "on_first"
    ON_SECOND = "on_second"
    AT_APEX = "at_apex"


def same_point(p, q):
    """True when p and q are the same point exactly (no tolerance).

    Examples
    --------
    >>> same_point((0.1, 0.2), (0.1, 0.2)), same_point((1, 2), (1.0, 2.0))
    (True, True)
    """
    px, py = _point(p, "p")
    qx, qy = _point(q, "q")
    return px == qx and py == qy


def compare_xy(p, q):
    """-1, 0 or +1 as p is before, equal to or after q in lexicographic (x, then y) order.

    Examples
    --------
    >>> compare_xy((0, 5), (1, 0)), compare_xy((1, 0), (1, 0)), compare_xy((1, 1), (1, 0))
    (-1, 0, 1)
    """
    px, py = _point(p, "p")
    qx, qy = _point(q, "q")
    return _compare(px, qx) or _compare(py, qy)


def _in_closed_box(p, a, b):
    """True when p lies in the closed axis-aligned box of a and b (used for collinear points)."""
    return (min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def locate_point_segment(p, a, b):
    """Where p lies relative to the directed segment a -> b.

    Returns LEFT or RIGHT when p is off the line (LEFT = counter-clockwise side, y up);
    AT_START or AT_END when p equals a or b; INTERIOR when p is on the open segment; BEYOND when
    p is on the line but outside the closed segment. A degenerate segment (a == b) has no sides:
    every point other than a is BEYOND.

    Examples
    --------
    >>> [locate_point_segment(p, (0, 0), (2, 0)).name for p in [(1, 1), (1, -1), (0, 0), (2, 0), (1, 0), (3, 0)]]
    ['LEFT', 'RIGHT', 'AT_START', 'AT_END', 'INTERIOR', 'BEYOND']
    """
    p = _point(p, "p")
    a = _point(a, "a")
    b = _point(b, "b")
    if p == a:
        return SegmentLocation.AT_START
    if p == b:
        return SegmentLocation.AT_END
    s = orient2d(a, b, p)
    if s > 0:
        return SegmentLocation.LEFT
    if s < 0:
        return SegmentLocation.RIGHT
    if a != b and _in_closed_box(p, a, b):
        return SegmentLocation.INTERIOR
    return SegmentLocation.BEYOND


def on_open_segment(p, a, b):
    """True when p lies in the open segment ab (on it, and neither a nor b); False for a == b.

    The yes/no form of ``locate_point_segment(p, a, b) is SegmentLocation.INTERIOR``, with one
    orient2d and, only for collinear p, exact comparisons of coordinates.

    Examples
    --------
    >>> [on_open_segment(p, (0, 0), (2, 2)) for p in [(1, 1), (0, 0), (3, 3), (1, 0)]]
    [True, False, False, False]
    """
    if orient2d(a, b, p) != 0:
        return False
    p = _point(p, "p")
    a = _point(a, "a")
    b = _point(b, "b")
    return p != a and p != b and _in_closed_box(p, a, b)


def point_in_triangle(p, a, b, c):
    """Where p lies relative to the closed triangle abc, of either orientation.

    OUTSIDE, ON_EDGE (on an open edge), AT_VERTEX (equal to a, b or c) or INSIDE (strictly
    inside). A degenerate triangle (collinear corners) has no inside: p is AT_VERTEX, ON_EDGE
    when it lies on the segment spanned by the corners, or OUTSIDE.

    Examples
    --------
    >>> [point_in_triangle(p, (0, 0), (4, 0), (0, 4)).name for p in [(1, 1), (2, 0), (4, 0), (3, 3)]]
    ['INSIDE', 'ON_EDGE', 'AT_VERTEX', 'OUTSIDE']
    """
    p = _point(p, "p")
    a = _point(a, "a")
    b = _point(b, "b")
    c = _point(c, "c")
    if p == a or p == b or p == c:
        return TriangleLocation.AT_VERTEX
    s = orient2d(a, b, c)
    if s == 0:
        for u, v in ((a, b), (b, c), (c, a)):
            if orient2d(u, v, p) == 0 and _in_closed_box(p, u, v) and u != v:
                return TriangleLocation.ON_EDGE
        return TriangleLocation.OUTSIDE
    o1 = orient2d(a, b, p) * s
    o2 = orient2d(b, c, p) * s
    o3 = orient2d(c, a, p) * s
    if o1 < 0 or o2 < 0 or o3 < 0:
        return TriangleLocation.OUTSIDE
    if o1 == 0 or o2 == 0 or o3 == 0:
        return TriangleLocation.ON_EDGE
    return TriangleLocation.INSIDE


def classify_segments(a, b, c, d):
    """How the closed segments ab and cd meet.

    CROSSING: they share exactly one point, interior to both. TOUCHING: they share exactly one
    point, an endpoint of at least one of them (this includes a degenerate segment lying on the
    other). OVERLAP: collinear and sharing a piece of positive length. DISJOINT: no common point.

    Examples
    --------
    >>> [classify_segments((0, 0), (2, 2), *cd).name for cd in [((0, 2), (2, 0)), ((1, 1), (3, 0)), ((1, 1), (3, 3)), ((3, 3), (4, 4))]]
    ['CROSSING', 'TOUCHING', 'OVERLAP', 'DISJOINT']
    """
    a = _point(a, "a")
    b = _point(b, "b")
    c = _point(c, "c")
    d = _point(d, "d")
    o1 = orient2d(a, b, c)
    o2 = orient2d(a, b, d)
    o3 = orient2d(c, d, a)
    o4 = orient2d(c, d, b)
    if o1 == 0 and o2 == 0 and o3 == 0 and o4 == 0:
        lo1, hi1 = min(a, b), max(a, b)  # collinear: lexicographic order is order along the line
        lo2, hi2 = min(c, d), max(c, d)
        lo, hi = max(lo1, lo2), min(hi1, hi2)
        if lo < hi:
            return SegmentIntersection.OVERLAP
        if lo == hi:
            return SegmentIntersection.TOUCHING
        return SegmentIntersection.DISJOINT
    if o1 * o2 > 0 or o3 * o4 > 0:
        return SegmentIntersection.DISJOINT
    if o1 and o2 and o3 and o4:
        return SegmentIntersection.CROSSING
    return SegmentIntersection.TOUCHING


def segments_cross(a, b, c, d):
    """True when the segments ab and cd cross properly: one common point, interior to both.

    The yes/no form of ``classify_segments(a, b, c, d) is SegmentIntersection.CROSSING``: four
    orient2d signs, each pair of endpoints strictly on opposite sides of the other's line.

    Examples
    --------
    >>> segments_cross((0, 0), (2, 2), (0, 2), (2, 0)), segments_cross((0, 0), (2, 2), (1, 1), (2, 0))
    (True, False)
    """
    o1 = orient2d(a, b, c)
    o2 = orient2d(a, b, d)
    if o1 == 0 or o2 == 0 or o1 == o2:
        return False
    o3 = orient2d(c, d, a)
    o4 = orient2d(c, d, b)
    return o3 != 0 and o4 != 0 and o3 != o4


def locate_in_sector(p, apex, first, second):
    """Where p lies relative to the open sector swept counter-clockwise from ray apex->first to ray apex->second.

    This is the test for a vertex that a polygon visits more than once: with the region on the
    left of a counter-clockwise ring, the region near vertex v with neighbours u (before) and w
    (after) is the sector from ray v->w to ray v->u. The sector may be reflex. AT_APEX when p is
    the apex; ON_FIRST / ON_SECOND when p lies on the open ray; INSIDE / OUTSIDE otherwise.
    When both rays point the same way the sector is the full turn less that ray (ON_FIRST there).
    ``first`` and ``second`` must differ from ``apex`` (else PredicateInputError).

    Examples
    --------
    >>> [locate_in_sector(p, (0, 0), (1, 0), (0, 1)).name for p in [(1, 1), (-1, -1), (2, 0), (0, 3), (0, 0)]]
    ['INSIDE', 'OUTSIDE', 'ON_FIRST', 'ON_SECOND', 'AT_APEX']
    >>> locate_in_sector((-1, -1), (0, 0), (0, 1), (1, 0)).name  # the reflex sector
    'INSIDE'
    """
    p = _point(p, "p")
    o = _point(apex, "apex")
    f = _point(first, "first")
    s = _point(second, "second")
    if f == o:
        raise PredicateInputError("first", first, "the ray's point must differ from the apex")
    if s == o:
        raise PredicateInputError("second", second, "the ray's point must differ from the apex")
    if p == o:
        return SectorLocation.AT_APEX
    of = orient2d(o, f, p)
    if of == 0 and _same_direction(o, f, p):
        return SectorLocation.ON_FIRST
    os_ = orient2d(o, s, p)
    if os_ == 0 and _same_direction(o, s, p):
        return SectorLocation.ON_SECOND
    turn = orient2d(o, f, s)
    if turn > 0:
        inside = of > 0 and os_ < 0
    elif turn < 0:
        inside = of > 0 or os_ < 0
    elif _same_direction(o, f, s):
        inside = True  # full turn less the ray, and p is not on the ray
    else:
        inside = of > 0  # a straight angle: the half-plane left of apex->first
    return SectorLocation.INSIDE if inside else SectorLocation.OUTSIDE


def _same_direction(o, u, v):
    """For collinear o, u, v (u, v != o): True when u and v lie on the same ray from o."""
    return (_compare(u[0], o[0]) == _compare(v[0], o[0])
            and _compare(u[1], o[1]) == _compare(v[1], o[1]))


def intersection_point(a, b, c, d):
    """The exact point where the segments ab and cd meet, as a pair of Fractions, or None.

    None when they are DISJOINT, and also when they OVERLAP (they share a whole piece, not a
    point: use ``classify_segments`` to tell the two apart). For CROSSING and TOUCHING segments
    the single common point is returned exactly.

    Examples
    --------
    >>> intersection_point((0, 0), (1, 1), (0, 1), (1, 0))
    (Fraction(1, 2), Fraction(1, 2))
    >>> intersection_point((0, 0), (3, 1), (0, 1), (1, 0))
    (Fraction(3, 4), Fraction(1, 4))
    """
    kind = classify_segments(a, b, c, d)
    if kind in (SegmentIntersection.DISJOINT, SegmentIntersection.OVERLAP):
        return None
    a = point_to_exact(a, "a")
    b = point_to_exact(b, "b")
    c = point_to_exact(c, "c")
    d = point_to_exact(d, "d")
    rx, ry = b[0] - a[0], b[1] - a[1]
    sx, sy = d[0] - c[0], d[1] - c[1]
    denom = rx * sy - ry * sx
    if denom == 0:  # collinear or degenerate, touching at one shared point
        for p in (a, b):
            if classify_segments(p, p, c, d) is SegmentIntersection.TOUCHING:
                return to_fraction(p[0]), to_fraction(p[1])
        return to_fraction(c[0]), to_fraction(c[1])
    t = ((c[0] - a[0]) * sy - (c[1] - a[1]) * sx) / denom
    return to_fraction(a[0] + t * rx), to_fraction(a[1] + t * ry)


__all__ = ["SegmentLocation", "TriangleLocation", "SegmentIntersection", "SectorLocation",
           "same_point", "compare_xy", "locate_point_segment", "on_open_segment", "point_in_triangle",
           "classify_segments", "segments_cross", "locate_in_sector", "intersection_point"]
