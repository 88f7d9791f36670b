"""orient2d and incircle: Shewchuk's stage-A float filter, then exact arithmetic when it cannot decide.

Reference: J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
Predicates", Discrete & Computational Geometry 18 (1997), and his predicates.c. The names
``ccwerrboundA``, ``iccerrboundA``, ``detleft``, ``detright``, ``detsum``, ``permanent`` follow the paper.

Deviations from predicates.c, each needed for a proof that holds for every double:

* Shewchuk's error bounds assume that no operation overflows or underflows; the filters here carry
  their own guards, proved below, and the exact path decides everything outside them. This is what
  gives (0, 0), (0, 5e-324), (5e-324, 0) its true sign, NEGATIVE, where predicates.c answers 0.
* Stages B to D (floating-point expansions) are replaced by exact integer arithmetic on the
  values' integer ratios (``_float_orient_exact``, ``_float_incircle_exact``); the batch forms
  add a vectorized expansion stage (``_expansion``). ARCHITECTURE.md gives the measurements.

Why the orient2d filter is sound for every pair of finite doubles
-----------------------------------------------------------------
Binary64, round to nearest even, u = 2**-53, v = u / (1 + u). Write x = ax - cx, y = by - cy,
z = ay - cy, w = bx - cx (exact reals), T = x*y - z*w (the exact determinant), and L = detleft,
R = detright, D = det, S = detsum, B = fl(ccwerrboundA * S) for the computed values. The filter
returns POSITIVE only when D > B with ``_TINY`` = 2**-800 <= S <= ``_HUGE`` = the largest double.

1. Overflow. ``S <= _HUGE`` means S is finite (it also rejects NaN: comparisons with NaN are
   false). An overflowed difference or product would be +-inf, and would make S infinite or NaN
   (inf * 0 is NaN), so nothing overflowed; |D| <= S and B < S because rounding is monotone.
2. Underflow. A difference of two doubles never loses anything to underflow (both are multiples of
   2**-1074, so is their difference, and below 2**-1022 every such multiple is a double), so
   fl(x) = x(1 + d) with |d| <= v. A product may underflow: fl(X*Y) = X*Y*(1 + d) + h with
   |d| <= v and |h| <= 2**-1075. S >= 2**-800 and e*S >= 2**-852 are normal, so S and B carry
   relative errors only, and a subtraction (D) never carries an h.
3. Bound. With c = (1 + v)**3 - 1 and M = |L| + |R|: |L - x*y| <= c*|x*y| + |h_L| and
   |x*y| <= |L - h_L| / (1 - v)**3 <= (|L| + h) / (1 - v)**3 with h = 2**-1075, so
   |(L - R) - T| <= E = c/(1 - v)**3 * (M + 2h) + 2h. Rounding is monotone and B is a double, so
   D > B implies L - R > B (were L - R <= B, then D = fl(L - R) <= B), and
   B >= ccwerrboundA * S * (1 - v) >= ccwerrboundA * (1 - v)**2 * M. Hence
   T >= (L - R) - E > M*K - 2h*(1 + c/(1 - v)**3) with K = ccwerrboundA*(1 - v)**2 - c/(1 - v)**3,
   and K > 0.99 u**2 (checked exactly with Fractions in tests/test_predicates_core.py).
   M >= S/(1 + v) > 2**-801 gives M*K > 2**-908, while the underflow term is below 2**-1073:
   T > 0. The NEGATIVE branch (-D > B) is the mirror image.

The guard costs nothing on the fast path: it is one chained comparison, and ``_HUGE`` being the
largest double, every input whose products stay finite is filtered (coordinates up to ~1e154).

Why the incircle filter is sound
--------------------------------
Shewchuk proves |det - exact| <= iccerrboundA * permanent when no operation overflows or
underflows (paper, section 4.3). Here no overflow follows from a finite ``permanent`` as in step 1
(every lift and every product of the determinant is bounded by a term of the permanent). No
underflow follows from requiring every nonzero difference ``adx .. cdy`` to be at least
``_INCIRCLE_LO`` = 2**-240 in magnitude: every product of two differences is then 0 or at least
2**-480; a lift is 0 or at least 2**-480; a difference of two such products is a multiple of
2**-532, so it is 0 or at least 2**-532; and the outer products are 0 or at least 2**-1012, all
normal. (A lower bound on the permanent alone would not do: an underflowed inner product can be
multiplied by a huge lift.) Rows outside the guard go exact.
"""
from ._exact import incircle_exact, orient2d_exact, point_to_exact
from ._sign import NEGATIVE, POSITIVE, ZERO

epsilon = 2.0 ** -53
ccwerrboundA = (3.0 + 16.0 * epsilon) * epsilon
iccerrboundA = (10.0 + 96.0 * epsilon) * epsilon
_TINY = 2.0 ** -800
_HUGE = 1.7976931348623157e308  # the largest double: "<= _HUGE" means finite and not NaN
_INCIRCLE_LO = 2.0 ** -240


def _float_orient_exact(ax, ay, bx, by, cx, cy):
    """Exact orientation sign of six finite Python floats, in Python integers.

    Each double is n / d exactly (``as_integer_ratio``, d a power of two); multiplying all of
    them by the largest d present (shifting n left by the difference of bit lengths) turns the
    determinant into an integer one with the same sign, evaluated without rounding. Unrolled on
    purpose: a loop over the values measured 2.2 us per call against 1.4 us for this form.
    """
    (n1, d1), (n2, d2), (n3, d3), (n4, d4), (n5, d5), (n6, d6) = (
        ax.as_integer_ratio(), ay.as_integer_ratio(), bx.as_integer_ratio(),
        by.as_integer_ratio(), cx.as_integer_ratio(), cy.as_integer_ratio())
    k = max(d1, d2, d3, d4, d5, d6).bit_length()
    ax, ay = n1 << (k - d1.bit_length()), n2 << (k - d2.bit_length())
    bx, by = n3 << (k - d3.bit_length()), n4 << (k - d4.bit_length())
    cx, cy = n5 << (k - d5.bit_length()), n6 << (k - d6.bit_length())
    det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx)
    return POSITIVE if det > 0 else (NEGATIVE if det < 0 else ZERO)


def _float_incircle_exact(ax, ay, bx, by, cx, cy, dx, dy):
    """Exact incircle sign of eight finite Python floats, in Python integers (as in _float_orient_exact)."""
    (n1, d1), (n2, d2), (n3, d3), (n4, d4), (n5, d5), (n6, d6), (n7, d7), (n8, d8) = (
        ax.as_integer_ratio(), ay.as_integer_ratio(), bx.as_integer_ratio(), by.as_integer_ratio(),
        cx.as_integer_ratio(), cy.as_integer_ratio(), dx.as_integer_ratio(), dy.as_integer_ratio())
    k = max(d1, d2, d3, d4, d5, d6, d7, d8).bit_length()
    dx, dy = n7 << (k - d7.bit_length()), n8 << (k - d8.bit_length())
    adx, ady = (n1 << (k - d1.bit_length())) - dx, (n2 << (k - d2.bit_length())) - dy
    bdx, bdy = (n3 << (k - d3.bit_length())) - dx, (n4 << (k - d4.bit_length())) - dy
    cdx, cdy = (n5 << (k - d5.bit_length())) - dx, (n6 << (k - d6.bit_length())) - dy
    det = ((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy)
           + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy)
           + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady))
    return POSITIVE if det > 0 else (NEGATIVE if det < 0 else ZERO)


def _orient2d_python(a, b, c):
    """POSITIVE when a, b, c turn counter-clockwise (y up), NEGATIVE when clockwise, ZERO when collinear.

    Parameters
    ----------
    a, b, c : pair of finite reals
        Points ``(x, y)``. Coordinates may be float, int of any size, numpy scalars,
        ``fractions.Fraction`` or gmpy2 ``mpz``/``mpq``; the answer is exact for all of them.

    Returns
    -------
    Sign
        The sign of the determinant ``(ax - cx) * (by - cy) - (ay - cy) * (bx - cx)``, which is
        twice the signed area of the triangle abc.

    Raises
    ------
    PredicateInputError
        If a point is not a pair, or a coordinate is NaN, infinite or not a real number.

    Examples
    --------
    >>> orient2d((0, 0), (1, 0), (0, 1))
    <Sign.POSITIVE: 1>
    >>> orient2d((0.5, 0.5), (12.0, 12.0), (24.0, 24.0))
    <Sign.ZERO: 0>
    >>> orient2d((0.0, 0.0), (0.0, 5e-324), (5e-324, 0.0))
    <Sign.NEGATIVE: -1>
    """
    try:
        ax, ay = a
        bx, by = b
        cx, cy = c
    except (TypeError, ValueError):
        ax = None  # not three pairs: the exact path below names the bad argument
    if (type(ax) is float and type(ay) is float and type(bx) is float
            and type(by) is float and type(cx) is float and type(cy) is float):
        detleft = (ax - cx) * (by - cy)
        detright = (ay - cy) * (bx - cx)
        det = detleft - detright
        detsum = abs(detleft) + abs(detright)
        if _TINY <= detsum <= _HUGE:
            if det > ccwerrboundA * detsum:
                return POSITIVE
            if -det > ccwerrboundA * detsum:
                return NEGATIVE
        if det - det == 0.0:  # det finite, so every input was finite (inf and NaN propagate)
            return _float_orient_exact(ax, ay, bx, by, cx, cy)
    return orient2d_exact(point_to_exact(a, "a"), point_to_exact(b, "b"), point_to_exact(c, "c"))


def _incircle_python(a, b, c, d):
    """POSITIVE when d lies strictly inside the circle through a, b, c (given counter-clockwise).

    NEGATIVE when d lies strictly outside, ZERO when the four points are cocircular (also when a, b,
    c are collinear and d is on their line, and when two of a, b, c coincide). If a, b, c are clockwise the sign is reversed, as in Shewchuk's
    ``incircle``.

    Parameters
    ----------
    a, b, c, d : pair of finite reals
        Points ``(x, y)``, of any of the types ``orient2d`` accepts.

    Returns
    -------
    Sign

    Raises
    ------
    PredicateInputError
        If a point is not a pair, or a coordinate is NaN, infinite or not a real number.

    Examples
    --------
    >>> incircle((0, 0), (1, 0), (0, 1), (0.5, 0.5))
    <Sign.POSITIVE: 1>
    >>> incircle((0, 0), (1, 0), (0, 1), (1, 1))
    <Sign.ZERO: 0>
    >>> incircle((0, 0), (1, 0), (0, 1), (2, 2))
    <Sign.NEGATIVE: -1>
    """
    try:
        ax, ay = a
        bx, by = b
        cx, cy = c
        dx, dy = d
    except (TypeError, ValueError):
        ax = None  # not four pairs: the exact path below names the bad argument
    if (type(ax) is float and type(ay) is float and type(bx) is float and type(by) is float
            and type(cx) is float and type(cy) is float and type(dx) is float
            and type(dy) is float):
        adx = ax - dx
        bdx = bx - dx
        cdx = cx - dx
        ady = ay - dy
        bdy = by - dy
        cdy = cy - dy
        bdxcdy = bdx * cdy
        cdxbdy = cdx * bdy
        alift = adx * adx + ady * ady
        cdxady = cdx * ady
        adxcdy = adx * cdy
        blift = bdx * bdx + bdy * bdy
        adxbdy = adx * bdy
        bdxady = bdx * ady
        clift = cdx * cdx + cdy * cdy
        det = (alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy)
               + clift * (adxbdy - bdxady))
        permanent = ((abs(bdxcdy) + abs(cdxbdy)) * alift
                     + (abs(cdxady) + abs(adxcdy)) * blift
                     + (abs(adxbdy) + abs(bdxady)) * clift)
        if permanent <= _HUGE and not (  # the no-underflow guard: no nonzero |difference| < 2**-240
                (adx and -_INCIRCLE_LO < adx < _INCIRCLE_LO)
                or (ady and -_INCIRCLE_LO < ady < _INCIRCLE_LO)
                or (bdx and -_INCIRCLE_LO < bdx < _INCIRCLE_LO)
                or (bdy and -_INCIRCLE_LO < bdy < _INCIRCLE_LO)
                or (cdx and -_INCIRCLE_LO < cdx < _INCIRCLE_LO)
                or (cdy and -_INCIRCLE_LO < cdy < _INCIRCLE_LO)):
            errbound = iccerrboundA * permanent
            if det > errbound:
                return POSITIVE
            if -det > errbound:
                return NEGATIVE
        if det - det == 0.0:  # det finite, so every input was finite
            return _float_incircle_exact(ax, ay, bx, by, cx, cy, dx, dy)
    return incircle_exact(point_to_exact(a, "a"), point_to_exact(b, "b"),
                          point_to_exact(c, "c"), point_to_exact(d, "d"))


# The public names are the compiled functions: Python floats in Shewchuk's safe domain are decided
# there (predicates/csrc/shewchuk.hpp), everything else comes back to the exact Python code above.
from ._cpredicates import _setup, incircle, orient2d  # noqa: E402

_setup(NEGATIVE, ZERO, POSITIVE, _orient2d_python, _incircle_python)

__all__ = ["orient2d", "incircle", "ccwerrboundA", "iccerrboundA", "epsilon"]
