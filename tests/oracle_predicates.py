"""Independent exact oracles for the predicates tests (fractions.Fraction only), checked against
sympy in tests/test_predicates_oracle.py.

Nothing here imports the code under test: every expected sign in tests/test_predicates_*.py comes
from these functions, which share no code with predicates/.
"""
from fractions import Fraction


def exact(value):
    """Any finite real as a Fraction (Fraction(float) is exact)."""
    return Fraction(value)


def sign(value):
    return (value > 0) - (value < 0)


def orient2d_oracle(a, b, c):
    """Sign of (bx - ax)(cy - ay) - (by - ay)(cx - ax): +1 counter-clockwise (y up)."""
    ax, ay, bx, by, cx, cy = (exact(v) for v in (*a, *b, *c))
    return sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))


def incircle_oracle(a, b, c, d):
    """Sign of the 4x4 lifted determinant |x y x^2+y^2 1|, by cofactor expansion along the last column.

    +1 when d is inside the circle of counter-clockwise a, b, c.
    """
    rows = [(exact(p[0]), exact(p[1])) for p in (a, b, c, d)]
    m = [[x, y, x * x + y * y, Fraction(1)] for x, y in rows]
    return sign(_det(m))


def _det(m):
    """Exact determinant by Laplace expansion along the first row (fine for 4x4)."""
    if len(m) == 1:
        return m[0][0]
    total = Fraction(0)
    for j, value in enumerate(m[0]):
        if value:
            minor = [row[:j] + row[j + 1:] for row in m[1:]]
            total += (-1) ** j * value * _det(minor)
    return total


def cross(o, u, v):
    """Exact (u - o) x (v - o)."""
    ox, oy, ux, uy, vx, vy = (exact(t) for t in (*o, *u, *v))
    return (ux - ox) * (vy - oy) - (uy - oy) * (vx - ox)
