"""The compiled orient2d / incircle (predicates/csrc/shewchuk.hpp) against exact integer arithmetic.

The oracle is ``fractions.Fraction`` arithmetic, independent of both the C++ expansions and the
Python fast paths. Inputs are chosen where the stage-A filter cannot decide (near-collinear and
near-cocircular points with full significands, Kettner's grid), so the exact expansion stage is
what is tested, and at the edges of the safe domain, where the Python path must take over.
"""
import math
import random
from fractions import Fraction

import pytest
from hypothesis import given, strategies as st

from predicates import incircle, orient2d
from predicates import _cpredicates


def exact_orient(a, b, c):
    ax, ay, bx, by, cx, cy = map(Fraction, (*a, *b, *c))
    det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx)
    return (det > 0) - (det < 0)


def exact_incircle(a, b, c, d):
    ax, ay, bx, by, cx, cy, dx, dy = map(Fraction, (*a, *b, *c, *d))
    adx, ady, bdx, bdy, cdx, cdy = ax - dx, ay - dy, bx - dx, by - dy, cx - dx, cy - dy
    det = ((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy)
           + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy)
           + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady))
    return (det > 0) - (det < 0)


def test_public_names_are_compiled():
    assert orient2d is _cpredicates.orient2d
    assert incircle is _cpredicates.incircle


def test_kettner_grid_matches_exact():
    xs = [0.5]
    for _ in range(63):
        xs.append(math.nextafter(xs[-1], math.inf))
    b, c = (12.0, 12.0), (24.0, 24.0)
    for x in xs:
        for y in xs:
            assert int(orient2d((x, y), b, c)) == exact_orient((x, y), b, c)


def _full(rng, scale):
    return rng.choice((-1.0, 1.0)) * math.ldexp(rng.getrandbits(53) | (1 << 52), scale - 53)


@pytest.mark.parametrize("scale", [-190, -60, -1, 0, 30, 190])
def test_near_collinear_full_significands(scale):
    rng = random.Random(scale)
    for _ in range(2000):
        a = (_full(rng, scale), _full(rng, scale))
        b = (_full(rng, scale), _full(rng, scale))
        t = rng.random()
        c = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))  # rounded onto the line
        if rng.random() < 0.3:
            c = (math.nextafter(c[0], math.inf), c[1])
        assert int(orient2d(a, b, c)) == exact_orient(a, b, c)


@pytest.mark.parametrize("scale", [-45, 0, 45])
def test_near_cocircular_full_significands(scale):
    rng = random.Random(100 + scale)
    for _ in range(1500):
        r = _full(rng, scale)
        pts = []
        for _ in range(4):
            angle = rng.random() * 2 * math.pi
            pts.append((r * math.cos(angle), r * math.sin(angle)))
        if rng.random() < 0.3:
            pts[3] = (math.nextafter(pts[3][0], math.inf), pts[3][1])
        assert int(incircle(*pts)) == exact_incircle(*pts), pts


def test_exactly_cocircular_and_collinear_integers_as_floats():
    for k in range(1, 200):
        a, b, c, d = (float(-k), 0.0), (float(k), 0.0), (0.0, float(k)), (0.0, float(-k))
        assert incircle(a, b, c, d) == 0
        assert orient2d((0.0, 0.0), (float(k), float(k)), (float(2 * k), float(2 * k))) == 0


finite = st.floats(allow_nan=False, allow_infinity=False)
point = st.tuples(finite, finite)


@given(point, point, point)
def test_orient_any_doubles(a, b, c):
    assert int(orient2d(a, b, c)) == exact_orient(a, b, c)


@given(point, point, point, point)
def test_incircle_any_doubles(a, b, c, d):
    assert int(incircle(a, b, c, d)) == exact_incircle(a, b, c, d)


def test_outside_the_safe_domain_goes_exact():
    tiny = 5e-324
    assert orient2d((0.0, 0.0), (0.0, tiny), (tiny, 0.0)) == -1
    huge = 1e300
    assert orient2d((huge, huge), (-huge, huge), (0.0, -huge)) == 1
    assert orient2d([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]) == 1  # lists take the fast path too
    assert orient2d((0, 0), (1, 0), (0, 1)) == 1  # ints go to the Python path


def test_bad_input_still_raises_typed_errors():
    from predicates import PredicateInputError
    with pytest.raises(PredicateInputError):
        orient2d((0.0, float("nan")), (1.0, 0.0), (0.0, 1.0))
    with pytest.raises(PredicateInputError):
        incircle((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.0,))
    with pytest.raises(TypeError):
        orient2d((0.0, 0.0), (1.0, 0.0))
