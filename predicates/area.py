"""The orientation of a ring: the exact sign of its signed area, by a ladder of three stages.

``ring_orientation(xs, ys)`` is POSITIVE for a counter-clockwise ring (y up), NEGATIVE for a
clockwise one, ZERO for a ring of zero signed area (degenerate, or a figure eight whose lobes
cancel). ``ring_orientations`` decides many rings at once. Twice the signed area is
A = sum over i of x_i * y_j - x_j * y_i, j = i + 1 (mod n).

A. A float filter (float64 coordinates; numpy, one pass). Decides when |S| > B, proved below.
B. Exact expansions: each product x_i * y_j is split exactly into two doubles (Dekker's
   Two_Product, ``_expansion``), and ``math.fsum``, which returns the correctly rounded exact sum
   of doubles, gives the sign (rounding is monotone, and a nonzero sum of doubles is a nonzero
   multiple of 2**-1074, so it never rounds to 0). Valid when every nonzero coordinate lies in
   [2**-480, 2**480] (``_expansion.in_expansion_range``: no split overflows, no error term
   underflows, no sum overflows).
C. Exact rationals (Python integers over a common power of two for floats; mpq for any other
   number type: int, Fraction, numpy scalars, Decimal, mpq).

Why the filter is sound
-----------------------
Binary64, round to nearest even, u = 2**-53, v = u / (1 + u) <= u. For a ring of n >= 3 points,
the computed values are L_i = fl(x_i * y_j), R_i = fl(x_j * y_i), D_i = fl(L_i - R_i), S the
computed sum of the D_i (any order: numpy sums pairwise), M the computed sum of the
fl(|L_i| + |R_i|), and B = fl(fl((n + 3) * u * M) * 1.001). The filter answers POSITIVE when
S > B and NEGATIVE when -S > B, only when n < 2**40 and 2**-800 <= M <= 2**1000.

1. Overflow. M <= 2**1000 is finite (and not NaN): an overflowed product would have made it
   infinite, so nothing overflowed, and B <= 2**1040 * 2**-53 * 2**1000 is finite too.
2. Underflow. fl(X * Y) = X * Y * (1 + d) + h with |d| <= v and |h| <= 2**-1075 (h = 0 unless the
   product underflows); a difference or sum of doubles never loses anything to underflow.
3. Bound. Let P = sum of |L_i| + |R_i| (exact). Then |x_i * y_j| <= (|L_i| + h) / (1 - v), so
   |sum (L_i - R_i) - A| <= v/(1 - v) * (P + 2nh) + 2nh; the subtractions add at most v * P; a
   sum of n doubles in any order errs by at most g * sum |D_i| <= g * (1 + v) * P with
   g = (n - 1) u / (1 - (n - 1) u) (Higham, Accuracy and Stability, eq. 4.4). A sum of 2n
   nonnegative doubles is at least (1 - v)**n times the exact one, so P <= M / (1 - v)**n. With
   n < 2**40, n u < 2**-13, and all of this gives
   |S - A| <= (n + 1) u M (1 + 2**-11) + 4nh.
   (n + 3) * u is exact, and the double nearest 1.001 is above 1.0009999, so B is at least
   (n + 3) u M * 1.0009999 * (1 - v)**2 > (n + 1) u M (1 + 2**-11) + 2 u M, and
   2 u M >= 2**-852 exceeds 4nh < 2**-1031. So |S - A| < B, and S > B implies A > 0 (the
   NEGATIVE branch is the mirror image). ``tests/test_predicates_area.py`` checks the constant
   inequalities with Fractions and the ladder against a Fraction oracle.
"""
import math

import numpy as np

from ._exact import sign_of, to_exact
from ._expansion import in_expansion_range, split, two_product_presplit
from ._sign import SIGNS, Sign
from .errors import PredicateInputError

u = 2.0 ** -53
_MAX_POINTS = 2 ** 40
_FILTER_LO, _FILTER_HI = 2.0 ** -800, 2.0 ** 1000
_FLOAT_INT = 2 ** 53  # integers up to this magnitude are exact doubles


def _float_column(values, name):
    """`values` as a float64 array when every one is a double exactly (or None: go exact)."""
    if isinstance(values, np.ndarray):
        if values.dtype == np.float64 or (values.dtype.kind in "iu" and (
                values.size == 0 or np.abs(values).max() <= _FLOAT_INT)):
            column = values.astype(np.float64).reshape(-1)
        else:
            return None
    else:
        values = list(values)
        for v in values:
            kind = type(v)
            if not (kind is float or (kind is int and -_FLOAT_INT <= v <= _FLOAT_INT)):
                return None
        column = np.array(values, dtype=np.float64)
    if not np.isfinite(column).all():
        k = int(np.flatnonzero(~np.isfinite(column))[0])
        raise PredicateInputError(name, float(column[k]), f"coordinate {k} is not finite")
    return column


def _check_starts(starts, n):
    starts = np.asarray(starts, dtype=np.int64).reshape(-1)
    if len(starts) == 0 or starts[0] != 0 or starts[-1] != n or (np.diff(starts) < 0).any():
        raise PredicateInputError("starts", starts.tolist(),
                                  f"ring starts must rise from 0 to the point count {n}")
    return starts


def _filter(x, y, starts, rings):
    """Stage A for the given rings (each of >= 3 points): signs +-1 where decided, 0 elsewhere."""
    heads, ends = starts[:-1][rings], starts[1:][rings]
    following = np.arange(1, len(x) + 1) % len(x)
    following[ends - 1] = heads  # the point after a ring's last is its first
    # reduceat over [head, end) pairs; a zero appended so that an end may equal len(x)
    pairs = np.column_stack([heads, ends]).reshape(-1)
    with np.errstate(all="ignore"):
        left = x * y[following]
        right = x[following] * y
        s = np.add.reduceat(np.append(left - right, 0.0), pairs)[::2]
        m = np.add.reduceat(np.append(np.abs(left) + np.abs(right), 0.0), pairs)[::2]
        n = (ends - heads).astype(np.float64)
        bound = (n + 3.0) * u * m * 1.001
    ok = (m >= _FILTER_LO) & (m <= _FILTER_HI) & (n < _MAX_POINTS)
    return np.where(ok & (s > bound), 1, np.where(ok & (-s > bound), -1, 0)).astype(np.int8)


def _expansion_sign(x, y):
    """Stage B for one ring of doubles within the expansion range: the exact sign via fsum."""
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    p, e = two_product_presplit(x, split(x), yn, split(yn))
    q, f = two_product_presplit(xn, split(xn), y, split(y))
    total = math.fsum(np.concatenate([p, e, -q, -f]).tolist())
    return (total > 0) - (total < 0)


def _float_exact_sign(x, y):
    """Stage C for doubles: Python integers over the common power of two."""
    ratios = [v.as_integer_ratio() for v in x.tolist() + y.tolist()]
    scale = max(d for _, d in ratios)
    ints = [num * (scale // den) for num, den in ratios]
    n = len(x)
    xs, ys = ints[:n], ints[n:]
    total = sum(xs[i] * ys[i + 1 - n] - xs[i + 1 - n] * ys[i] for i in range(n))
    return (total > 0) - (total < 0)


def _exact_sign(xs, ys):
    """Stage C for any finite reals, in mpq."""
    n = len(xs)
    if n < 3:
        return 0
    ex = [to_exact(v, "xs") for v in xs]
    ey = [to_exact(v, "ys") for v in ys]
    total = sum(ex[i] * ey[i + 1 - n] - ex[i + 1 - n] * ey[i] for i in range(n))
    return int(sign_of(total))


def ring_orientations(xs, ys, starts):
    """Orientation of many rings (+1 counter-clockwise, -1 clockwise, 0 zero area) as int8.

    Ring k is points ``starts[k] .. starts[k + 1] - 1`` of the coordinate sequences `xs`, `ys`
    (the closing point not repeated; a repeated one adds nothing). Rings of fewer than three
    points have zero area.

    Examples
    --------
    >>> ring_orientations([0, 1, 0, 0, 0, 1], [0, 0, 1, 0, 1, 0], [0, 3, 6]).tolist()
    [1, -1]
    """
    x = _float_column(xs, "xs")
    y = _float_column(ys, "ys") if x is not None else None
    if x is None or y is None:
        xs, ys = list(xs), list(ys)
    n = len(x) if x is not None and y is not None else len(xs)
    if (len(y) if y is not None else len(ys)) != n:
        raise PredicateInputError("ys", f"{len(ys)} values", f"expected {n} like xs")
    starts = _check_starts(starts, n)
    counts = np.diff(starts)
    signs = np.zeros(len(counts), dtype=np.int8)
    if x is None or y is None:
        for k in np.flatnonzero(counts >= 3).tolist():
            signs[k] = _exact_sign(xs[starts[k]:starts[k + 1]], ys[starts[k]:starts[k + 1]])
        return signs
    rings = np.flatnonzero(counts >= 3)
    if len(rings):
        signs[rings] = _filter(x, y, starts, rings)
    for k in rings[signs[rings] == 0].tolist():
        rx, ry = x[starts[k]:starts[k + 1]], y[starts[k]:starts[k + 1]]
        in_range = in_expansion_range([rx, ry]).all()
        signs[k] = _expansion_sign(rx, ry) if in_range else _float_exact_sign(rx, ry)
    return signs


def ring_orientation(xs, ys):
    """POSITIVE when the closed ring (xs[i], ys[i]) is counter-clockwise, NEGATIVE when clockwise.

    ZERO when its signed area is exactly zero. The closing point need not be repeated; any
    finite reals are accepted (floats are the fast path), anything else raises
    PredicateInputError.

    Examples
    --------
    >>> ring_orientation([0, 2, 2, 0], [0, 0, 1, 1])
    <Sign.POSITIVE: 1>
    >>> ring_orientation([0.0, 1.0, 2.0], [0.0, 1.0, 2.0])  # collinear
    <Sign.ZERO: 0>
    >>> from fractions import Fraction
    >>> ring_orientation([0, Fraction(1, 3), 1], [0, 1, Fraction(1, 3)])
    <Sign.NEGATIVE: -1>
    """
    if not isinstance(xs, np.ndarray):
        xs = list(xs)
    n = len(xs)
    return SIGNS[int(ring_orientations(xs, ys, [0, n])[0])] if n >= 3 else Sign.ZERO
