"""orient2d and incircle: Shewchuk's stage-A float filter, then exact arithmetic when it cannot decide.

Reference: J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust Geometric
Predicates", Discrete & Computational Geometry 18 (1997), and his predicates.c. The names
``ccwerrboundA``, ``iccerrboundA``, ``detleft``, ``detright``, ``detsum``, ``permanent`` follow the paper.

Deviations from predicates.c, each needed for a proof that holds for every double:

* Shewchuk's error bounds assume that no operation overflows or underflows. The filter here decides
  only when the magnitude it compares against (``detsum`` or ``permanent``) lies in
  [``_TINY``, ``_HUGE``]; outside that range, and for any non-finite intermediate, the exact path
  decides. At ``detsum >= 2**-800`` an underflowed product is off by at most 2**-1075, far below the
  16 eps**2 * detsum of slack in ``ccwerrboundA``; at ``detsum <= 2**1000`` no operation overflows.
  This is what gives (0, 0), (0, 5e-324), (5e-324, 0) its true sign, NEGATIVE, where predicates.c
  answers 0.
* Stages B to D (floating-point expansions) are replaced by exact integer or rational arithmetic;
  ARCHITECTURE.md gives the measurement behind that choice.
"""
import math

from ._exact import incircle_exact, orient2d_exact, point_to_exact
from ._sign import NEGATIVE, POSITIVE, ZERO

epsilon = 2.0 ** -53
ccwerrboundA = (3.0 + 16.0 * epsilon) * epsilon
iccerrboundA = (10.0 + 96.0 * epsilon) * epsilon
_TINY = 2.0 ** -800
_HUGE = 2.0 ** 1000
_frexp = math.frexp
_SCALE53 = 9007199254740992.0  # 2**53


def _float_orient_exact(ax, ay, bx, by, cx, cy):
    """Exact orientation sign of six finite Python floats, in Python integers.

    Each double is m * 2**e with an integer m of at most 53 bits; shifting every m to the smallest
    exponent present makes the determinant an integer expression, evaluated without rounding.
    """
    values = (ax, ay, bx, by, cx, cy)
    parts = []
    emin = 0
    for v in values:
        f, e = _frexp(v)
        m = int(f * _SCALE53)
        parts.append((m, e))
        if m and e < emin:
            emin = e
    ax, ay, bx, by, cx, cy = [m << (e - emin) if m else 0 for m, e in parts]
    det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx)
    return POSITIVE if det > 0 else (NEGATIVE if det < 0 else ZERO)


def orient2d(a, b, c):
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
            if det - det == 0.0 or detsum == 0.0:  # every intermediate finite: inputs were finite
                return _float_orient_exact(ax, ay, bx, by, cx, cy)
    except (TypeError, ValueError):
        pass  # the exact path below names the bad argument
    return orient2d_exact(point_to_exact(a, "a"), point_to_exact(b, "b"), point_to_exact(c, "c"))


def incircle(a, b, c, d):
    """POSITIVE when d lies strictly inside the circle through a, b, c (given counter-clockwise).

    NEGATIVE when d lies strictly outside, ZERO when the four points are cocircular (or a, b, c are
    collinear and d is on their line). If a, b, c are clockwise the sign is reversed, as in Shewchuk's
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
            if _TINY <= permanent <= _HUGE:
                errbound = iccerrboundA * permanent
                if det > errbound:
                    return POSITIVE
                if -det > errbound:
                    return NEGATIVE
    except (TypeError, ValueError):
        pass
    return incircle_exact(point_to_exact(a, "a"), point_to_exact(b, "b"),
                          point_to_exact(c, "c"), point_to_exact(d, "d"))


__all__ = ["orient2d", "incircle", "ccwerrboundA", "iccerrboundA", "epsilon"]
