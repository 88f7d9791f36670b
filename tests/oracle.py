"""Independent exact oracles for the tests: plain Fraction arithmetic, no project code."""
from fractions import Fraction as _Fraction


def Fraction(value):
    """Exact value of a coordinate, including numpy scalars that fractions.Fraction refuses."""
    try:
        return _Fraction(value)
    except TypeError:
        return _Fraction(*value.as_integer_ratio())


def signed_area2(ring):
    """Twice the exact signed area of a ring (list of (x, y)), with Fractions."""
    pts = [(Fraction(x), Fraction(y)) for x, y in ring]
    total = Fraction(0)
    for i, (x1, y1) in enumerate(pts):
        x2, y2 = pts[(i + 1) % len(pts)]
        total += x1 * y2 - x2 * y1
    return total


def oriented_rings(rings):
    """Rings turned as the strict rule says: ring 0 counter-clockwise, the others clockwise."""
    out = []
    for k, ring in enumerate(rings):
        ring = [(Fraction(x), Fraction(y)) for x, y in ring]
        area = signed_area2(ring)
        if (k == 0 and area < 0) or (k > 0 and area > 0):
            ring = ring[::-1]
        out.append(ring)
    return out


def winding_number(point, rings):
    """Exact winding number of the oriented rings at a point on no edge (crossing count)."""
    px, py = Fraction(point[0]), Fraction(point[1])
    w = 0
    for ring in oriented_rings(rings):
        for i, (ax, ay) in enumerate(ring):
            bx, by = ring[(i + 1) % len(ring)]
            cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
            if ay <= py < by and cross > 0:
                w += 1
            elif by <= py < ay and cross < 0:
                w -= 1
    return w


def on_some_edge(point, rings):
    """True when the point lies on a closed edge of some ring."""
    px, py = Fraction(point[0]), Fraction(point[1])
    for ring in rings:
        ring = [(Fraction(x), Fraction(y)) for x, y in ring]
        for i, (ax, ay) in enumerate(ring):
            bx, by = ring[(i + 1) % len(ring)]
            cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
            if cross == 0 and min(ax, bx) <= px <= max(ax, bx) and min(ay, by) <= py <= max(ay, by):
                return True
    return False


def region_area2(rings):
    """Twice the exact area of {w = 1} for a well-formed polygon: the oriented rings' signed areas."""
    return sum((signed_area2(r) for r in oriented_rings(rings)), _Fraction(0))


def triangles_area2(vertices, triangles):
    """Twice the exact total signed area of index triangles over exact vertices."""
    return sum((signed_area2([vertices[i] for i in tri]) for tri in triangles), _Fraction(0))


TRANSFORMS = {
    "identity": lambda x, y: (x, y),
    "rot90": lambda x, y: (-y, x),
    "rot180": lambda x, y: (-x, -y),
    "rot270": lambda x, y: (y, -x),
    "mirror": lambda x, y: (-x, y),
    "mirror_rot90": lambda x, y: (-y, -x),
    "mirror_rot180": lambda x, y: (x, -y),
    "mirror_rot270": lambda x, y: (y, x),
}


def transform_rings(rings, name):
    f = TRANSFORMS[name]
    return [[list(f(x, y)) for x, y in ring] for ring in rings]
