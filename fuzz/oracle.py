"""Exact winding numbers and signed areas over Fractions, the harness's own small oracle.

These are deliberately written from scratch (no predicates, no earclip_exact), so that checks of
generated input and of reported witnesses do not rest on the code they check.
"""
from fractions import Fraction


def signed_area2(ring):
    """Return twice the exact signed area of a ring (positive when counter-clockwise).

    Examples
    --------
    >>> signed_area2([(0, 0), (2, 0), (0, 2)])
    Fraction(4, 1)
    """
    pts = [(Fraction(x), Fraction(y)) for x, y in ring]
    return sum((pts[i - 1][0] * pts[i][1] - pts[i][0] * pts[i - 1][1] for i in range(len(pts))),
               Fraction(0))


def oriented_rings(rings):
    """Return the rings oriented by the strict rule: ring 0 counter-clockwise, the others clockwise.

    Rings of zero area are returned as given (they contribute nothing to the winding number).

    Examples
    --------
    >>> oriented_rings([[(0, 0), (0, 1), (1, 0)]])
    [[(1, 0), (0, 1), (0, 0)]]
    """
    out = []
    for k, ring in enumerate(rings):
        ring = [tuple(p) for p in ring]
        area = signed_area2(ring)
        want = 1 if k == 0 else -1
        out.append(ring[::-1] if area * want < 0 else ring)
    return out


def winding_number(rings, point):
    """Return the exact winding number of the strictly oriented rings at ``point``, None on an edge.

    Examples
    --------
    >>> square = [[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (2, 1), (2, 2), (1, 2)]]
    >>> winding_number(square, (3, 3)), winding_number(square, (1.5, 1.5)), winding_number(square, (4, 1))
    (1, 0, None)
    """
    px, py = Fraction(point[0]), Fraction(point[1])
    w = 0
    for ring in oriented_rings(rings):
        pts = [(Fraction(x), Fraction(y)) for x, y in ring]
        for i in range(len(pts)):
            (ax, ay), (bx, by) = pts[i - 1], pts[i]
            cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
            if cross == 0 and min(ax, bx) <= px <= max(ax, bx) and min(ay, by) <= py <= max(ay, by):
                return None
            if ay <= py < by and cross > 0:
                w += 1
            elif by <= py < ay and cross < 0:
                w -= 1
    return w
