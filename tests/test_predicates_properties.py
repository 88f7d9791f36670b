"""Hypothesis properties of orient2d and incircle on full-significand doubles over a wide exponent range.

Doubles are built from a random 53-bit significand and an exponent (numpy's uniform values are
multiples of 2**-52, whose differences are exact and never reach the exact path). Exactly collinear
and cocircular constructions are built from small integers, scaled and shifted exactly, then nudged
by one ulp last. Every expected sign comes from the Fraction oracle.
"""
import math
from fractions import Fraction

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st

from predicates import incircle, incircle_batch, orient2d, orient2d_batch
from oracle_predicates import incircle_oracle, orient2d_oracle

SETTINGS = settings(max_examples=300, deadline=None)


def full_significand(exponents):
    """Doubles +-m * 2**e with m a random 53-bit significand (top bit set) and e from `exponents`."""
    return st.builds(lambda m, e, negative: math.ldexp(-m if negative else m, e),
                     st.integers(2 ** 52, 2 ** 53 - 1), exponents, st.booleans())


WIDE = full_significand(st.integers(-1130, 960))  # from subnormal to near overflow
NEAR = full_significand(st.integers(-60, -50))  # all in one binade range: cancellation territory
coordinate = st.one_of(WIDE, NEAR, st.just(0.0))
point = st.tuples(coordinate, coordinate)
near_point = st.tuples(NEAR, NEAR)


def ulp_nudges():
    """No nudge half of the time, else one ulp in x, y or both."""
    return st.one_of(st.just((0, 0)), st.sampled_from([(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (-1, 1)]))


def nudge(p, steps):
    """p moved by the given number of ulps in x and y (nextafter, so exactly one float at a time)."""
    x, y = p
    for _ in range(abs(steps[0])):
        x = math.nextafter(x, math.copysign(math.inf, steps[0]))
    for _ in range(abs(steps[1])):
        y = math.nextafter(y, math.copysign(math.inf, steps[1]))
    return x, y


def is_exact(value, target):
    return math.isfinite(value) and Fraction(value) == target


@st.composite
def collinear_triples(draw):
    """Three exactly collinear points a + u*(dx, dy)*2**k, 2**k at least a's ulp, the third nudged last.

    Returns the points and whether they are exactly collinear (the construction rounds only when
    a coordinate crosses into a coarser binade, which the Fraction check catches).
    """
    ax, ay = draw(st.tuples(st.one_of(NEAR, WIDE), NEAR))
    dx, dy = draw(st.integers(-9, 9)), draw(st.integers(-9, 9))
    k = math.frexp(math.ulp(max(abs(ax), abs(ay))))[1] - 1 + draw(st.integers(0, 12))
    s, t = draw(st.integers(-20, 20)), draw(st.integers(-20, 20))
    step = Fraction(2) ** k
    exact = [(Fraction(ax) + dx * u * step, Fraction(ay) + dy * u * step) for u in (0, s, t)]
    points = [(ax + math.ldexp(dx * u, k), ay + math.ldexp(dy * u, k)) for u in (0, s, t)]
    collinear = all(is_exact(p[0], e[0]) and is_exact(p[1], e[1]) for p, e in zip(points, exact))
    steps = draw(ulp_nudges())
    points[2] = nudge(points[2], steps)
    return points, collinear and steps == (0, 0)


@st.composite
def cocircular_quads(draw):
    """Four points of a circle with a Pythagorean radius, scaled by 2**k and shifted, one nudged last."""
    (p, q, r) = draw(st.sampled_from([(3, 4, 5), (5, 12, 13), (8, 15, 17), (7, 24, 25), (20, 21, 29)]))
    on_circle = [(r, 0), (0, r), (-r, 0), (0, -r), (p, q), (q, p), (-p, q), (-q, -p), (p, -q), (-q, p)]
    chosen = draw(st.lists(st.sampled_from(on_circle), min_size=4, max_size=4, unique=True))
    k = draw(st.integers(-1100, 900))
    cx, cy = draw(st.integers(-2 ** 20, 2 ** 20)), draw(st.integers(-2 ** 20, 2 ** 20))
    exact = [(Fraction(cx + x) * Fraction(2) ** k, Fraction(cy + y) * Fraction(2) ** k) for x, y in chosen]
    points = [(math.ldexp(cx + x, k), math.ldexp(cy + y, k)) for x, y in chosen]
    cocircular = all(is_exact(pt[0], e[0]) and is_exact(pt[1], e[1]) for pt, e in zip(points, exact))
    steps = draw(ulp_nudges())
    points[3] = nudge(points[3], steps)
    return points, cocircular and steps == (0, 0)


def rotate90(p):
    return -p[1], p[0]


def mirror(p):
    return -p[0], p[1]


def swap(p):
    return p[1], p[0]


def scale(p, k):
    return math.ldexp(p[0], k), math.ldexp(p[1], k)


def scales_exactly(points, k):
    try:
        return all(is_exact(math.ldexp(v, k), Fraction(v) * Fraction(2) ** k) for p in points for v in p)
    except OverflowError:
        return False


@SETTINGS
@given(point, point, point)
@example((0.0, 0.0), (0.0, 5e-324), (5e-324, 0.0))
@example((1.7e308, 1.7e308), (-1.7e308, -1.7e308), (1.7e308, -1.7e308))
def test_orient2d_is_exact_on_wide_doubles(a, b, c):
    assert orient2d(a, b, c) == orient2d_oracle(a, b, c)


@SETTINGS
@given(near_point, near_point, near_point)
def test_orient2d_is_exact_on_close_doubles(a, b, c):
    assert orient2d(a, b, c) == orient2d_oracle(a, b, c)


@SETTINGS
@given(collinear_triples())
def test_orient2d_on_collinear_constructions_and_their_nudges(case):
    points, collinear = case
    expected = orient2d_oracle(*points)
    if collinear:
        assert expected == 0  # the construction is exact
    assert orient2d(*points) == expected


@SETTINGS
@given(point, point, point)
def test_orient2d_symmetries(a, b, c):
    s = orient2d(a, b, c)
    assert orient2d(b, a, c) == -s  # antisymmetry
    assert orient2d(a, c, b) == -s
    assert orient2d(b, c, a) == s  # cyclic invariance
    assert orient2d(c, a, b) == s


@SETTINGS
@given(st.one_of(collinear_triples().map(lambda case: case[0]), st.tuples(point, point, point)))
def test_orient2d_exact_transforms(points):
    s = orient2d(*points)
    assert orient2d(*map(rotate90, points)) == s
    assert orient2d(*map(mirror, points)) == -s
    assert orient2d(*map(swap, points)) == -s
    for k in (-7, 1, 30):
        if scales_exactly(points, k):
            assert orient2d(*(scale(p, k) for p in points)) == s


@SETTINGS
@given(st.lists(st.one_of(collinear_triples().map(lambda case: case[0]),
                          st.tuples(point, point, point)), min_size=1, max_size=40))
def test_orient2d_batch_equals_scalar(triples):
    a, b, c = (np.array([t[k] for t in triples]) for k in range(3))
    assert orient2d_batch(a, b, c).tolist() == [int(orient2d(*t)) for t in triples]


def test_orient2d_batch_equals_scalar_through_the_vector_exact_stage():
    # enough undecided rows to take the vectorized expansion stage, plus rows outside its range
    rng = np.random.default_rng(20261213)
    m = rng.integers(2 ** 52, 2 ** 53, size=(3000, 6)).astype(np.float64)
    e = rng.integers(-1100, 960, size=(3000, 6))
    e[:2000] = rng.integers(-55, -50, size=(2000, 6))
    values = np.ldexp(m * rng.choice([-1.0, 1.0], size=m.shape), e)
    values[:1000, 4:] = values[:1000, :2] + (values[:1000, 2:4] - values[:1000, :2]) * 2.0  # collinear-ish
    a, b, c = values[:, 0:2], values[:, 2:4], values[:, 4:6]
    expected = [orient2d_oracle(tuple(p), tuple(q), tuple(r)) for p, q, r in zip(a, b, c)]
    assert orient2d_batch(a, b, c).tolist() == expected


@SETTINGS
@given(point, point, point, point)
def test_incircle_is_exact_on_wide_doubles(a, b, c, d):
    assert incircle(a, b, c, d) == incircle_oracle(a, b, c, d)


@SETTINGS
@given(cocircular_quads())
@example(([(3.0, 4.0), (-3.0, 4.0), (-5.0, 0.0), (0.0, -5.0)], True))
@example(([(5e-324, 0.0), (0.0, 5e-324), (-5e-324, 0.0), (0.0, -5e-324)], True))
def test_incircle_on_cocircular_constructions_and_their_nudges(case):
    points, cocircular = case
    expected = incircle_oracle(*points)
    if cocircular:
        assert expected == 0  # the construction is exact
    assert incircle(*points) == expected


@SETTINGS
@given(st.one_of(cocircular_quads().map(lambda case: case[0]), st.tuples(point, point, point, point)))
def test_incircle_symmetries_and_exact_transforms(points):
    a, b, c, d = points
    s = incircle(a, b, c, d)
    assert incircle(b, a, c, d) == -s  # swapping two of a, b, c reverses the orientation
    assert incircle(b, c, a, d) == s  # cyclic invariance
    assert incircle(*map(rotate90, points)) == s
    assert incircle(*map(mirror, points)) == -s
    assert incircle(*map(swap, points)) == -s
    for k in (-3, 2):
        if scales_exactly(points, k):
            assert incircle(*(scale(p, k) for p in points)) == s


@SETTINGS
@given(st.lists(st.one_of(cocircular_quads().map(lambda case: case[0]),
                          st.tuples(point, point, point, point)), min_size=1, max_size=30))
def test_incircle_batch_equals_scalar(quads):
    a, b, c, d = (np.array([q[k] for q in quads]) for k in range(4))
    assert incircle_batch(a, b, c, d).tolist() == [int(incircle(*q)) for q in quads]
