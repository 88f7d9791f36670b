"""Exact rational arithmetic: the only module of the project that imports gmpy2.

Every number reaching this module is turned into a ``gmpy2.mpq`` without rounding, so the
determinants below are the exact values and their signs are never wrong.
"""
import math
import numbers
from fractions import Fraction

import gmpy2
from gmpy2 import mpq, mpz

from ._sign import SIGNS
from .errors import PredicateInputError

_MPQ = type(mpq(0))
_MPZ = type(mpz(0))


def to_exact(value, argument="value"):
    """Return `value` as an exact ``mpq``; raise PredicateInputError unless it is a finite real."""
    kind = type(value)
    if kind is float:
        if value - value != 0.0:  # NaN or infinity
            raise PredicateInputError(argument, value, "coordinate is not finite")
        return mpq(value)
    if kind is _MPQ:
        return value
    if kind is int or kind is _MPZ:
        return mpq(value)
    if kind is bool or isinstance(value, (str, bytes, complex)):
        raise PredicateInputError(argument, value, "coordinate is not a real number")
    if isinstance(value, Fraction):
        return mpq(value.numerator, value.denominator)
    if isinstance(value, float):  # numpy.float64 and other float subclasses
        return to_exact(float(value), argument)
    if isinstance(value, numbers.Integral):  # numpy integers (they lack as_integer_ratio), int subclasses
        return mpq(int(value))
    ratio = getattr(value, "as_integer_ratio", None)  # numpy scalars, Decimal, ...
    if ratio is None:
        raise PredicateInputError(argument, value, "coordinate is not a real number")
    try:
        numerator, denominator = ratio()
    except (OverflowError, ValueError):  # infinities and NaN of numpy or Decimal
        raise PredicateInputError(argument, value, "coordinate is not finite") from None
    return mpq(int(numerator), int(denominator))


def point_to_exact(point, argument="point"):
    """Return `point` as a pair of exact ``mpq``; raise PredicateInputError unless it is two finite reals."""
    try:
        x, y = point
    except (TypeError, ValueError):
        raise PredicateInputError(argument, point, "a point must be a pair (x, y)") from None
    return to_exact(x, argument), to_exact(y, argument)


def sign_of(value):
    """Return the Sign of an exact number."""
    return SIGNS[gmpy2.sign(value)]


def orient2d_exact(a, b, c):
    """Sign of the exact orientation determinant of three exact points (POSITIVE = counter-clockwise)."""
    ax, ay = a
    bx, by = b
    cx, cy = c
    return SIGNS[gmpy2.sign((ax - cx) * (by - cy) - (ay - cy) * (bx - cx))]


def incircle_exact(a, b, c, d):
    """Sign of the exact incircle determinant (POSITIVE = d inside the circle of counter-clockwise a, b, c)."""
    dx, dy = d
    adx, ady = a[0] - dx, a[1] - dy
    bdx, bdy = b[0] - dx, b[1] - dy
    cdx, cdy = c[0] - dx, c[1] - dy
    alift = adx * adx + ady * ady
    blift = bdx * bdx + bdy * bdy
    clift = cdx * cdx + cdy * cdy
    det = (alift * (bdx * cdy - cdx * bdy)
           + blift * (cdx * ady - adx * cdy)
           + clift * (adx * bdy - bdx * ady))
    return SIGNS[gmpy2.sign(det)]


def orient2d_floats(ax, ay, bx, by, cx, cy):
    """Exact orientation sign of six Python floats, validating them (the fallback of the filter)."""
    return orient2d_exact(
        (to_exact(ax, "a"), to_exact(ay, "a")),
        (to_exact(bx, "b"), to_exact(by, "b")),
        (to_exact(cx, "c"), to_exact(cy, "c")))


def to_fraction(value):
    """Return an exact number as a ``fractions.Fraction``."""
    value = to_exact(value)
    return Fraction(int(value.numerator), int(value.denominator))


def to_float(value):
    """Round an exact number to the nearest float64 (ties to even); overflow gives +-inf.

    The one float approximation of the project: floats pass through, Fractions are divided
    directly (both correctly rounded); anything else goes through mpq.
    """
    kind = type(value)
    if kind is float and value - value == 0.0:
        return value
    if kind is Fraction:
        try:
            return float(value)
        except OverflowError:
            return math.inf if value > 0 else -math.inf
    value = to_exact(value)
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def fraction_point(x, y):
    """Return the exact point (x, y) as a pair of Fractions."""
    return to_fraction(x), to_fraction(y)


def exact_sum(values):
    """Exact sum of exact numbers as an mpq."""
    total = mpq(0)
    for v in values:
        total += v
    return total
