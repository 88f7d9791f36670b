"""Shewchuk's exact floating-point expansions, vectorized over numpy arrays (one row per lane).

Used by the batch forms for the rows the float filter cannot decide. Names follow Shewchuk's paper
and predicates.c (``Split``, ``Two_Product_Presplit``, ``Two_Sum``, ``Grow_Expansion``), so each
line can be held against it. Every operation is a plain IEEE binary64 numpy ufunc (no fused
multiply-add, round to nearest even), which is what the paper assumes.

Validity (``in_expansion_range``): every nonzero coordinate c has 2**-480 <= |c| <= 2**480. Then
``split`` cannot overflow (|splitter * c| < 2**508); every partial product in
``two_product_presplit`` is a multiple of ulp(a) * ulp(b) >= 2**-1064 with at most 53 significant
bits, so it is a double and Dekker's proof goes through with no underflow; products stay below
2**961 and a sum of twelve of them below 2**965, so ``two_sum`` (exact whenever nothing
overflows, even among subnormals) never overflows. Rows outside that range go to Python integers.
"""
import numpy as np

splitter = 134217729.0  # 2**27 + 1, Shewchuk's splitter for binary64
_RANGE_LO = 2.0 ** -480
_RANGE_HI = 2.0 ** 480


def in_expansion_range(columns):
    """Boolean mask of the rows whose nonzero coordinates all lie in [2**-480, 2**480]."""
    ok = np.ones(len(columns[0]), dtype=bool)
    for column in columns:
        magnitude = np.abs(column)
        ok &= (magnitude <= _RANGE_HI) & ((magnitude >= _RANGE_LO) | (magnitude == 0.0))
    return ok


def split(a):
    """Shewchuk's Split: a = ahi + alo exactly, each half with at most 26 significant bits."""
    c = splitter * a
    ahi = c - (c - a)
    return ahi, a - ahi


def two_product_presplit(a, a_halves, b, b_halves):
    """Shewchuk's Two_Product_Presplit (Dekker): a * b = x + y exactly, x = fl(a * b).

    ``a_halves`` and ``b_halves`` are ``split(a)`` and ``split(b)``, computed once per coordinate.
    """
    ahi, alo = a_halves
    bhi, blo = b_halves
    x = a * b
    err3 = x - ahi * bhi
    err3 -= alo * bhi
    err3 -= ahi * blo
    y = alo * blo
    y -= err3
    return x, y


def two_sum(a, b):
    """Shewchuk's Two_Sum (Knuth): a + b = x + y exactly, x = fl(a + b).

    Overwrites a and b, which must be temporaries the caller owns (it saves two allocations).
    """
    x = a + b
    bvirt = x - a
    avirt = x - bvirt
    a -= avirt  # a - avirt: the round-off of a
    b -= bvirt  # b - bvirt: the round-off of b
    a += b
    return x, a


def grow_expansion(e, b):
    """Shewchuk's Grow_Expansion without zero elimination: the expansion e plus the double b.

    e is a list of arrays, a nonoverlapping expansion in increasing order of magnitude (zeros may
    appear anywhere); so is the result, one component longer. Consumes e and b.
    """
    h = []
    q = b
    for component in e:
        q, hi = two_sum(q, component)
        h.append(hi)
    h.append(q)
    return h


def sign_of_expansion(e):
    """int8 sign of a nonoverlapping expansion: the sign of its most significant nonzero component."""
    top = e[0]
    for component in e[1:]:
        top = np.where(component != 0.0, component, top)
    return np.sign(top).astype(np.int8)


def orient2d_signs(ax, ay, bx, by, cx, cy):
    """Exact orient2d signs of rows in the expansion range, as int8.

    The determinant is expanded into six products, ax*by - ay*bx + bx*cy - by*cx + cx*ay - cy*ax
    (the cx*cy terms cancel), each split exactly into two doubles by ``two_product_presplit``; the
    twelve doubles are summed exactly by ``grow_expansion``.
    """
    halves = {id(v): split(v) for v in (ax, ay, bx, by, cx, cy)}

    def product(p, q, negate):
        x, y = two_product_presplit(p, halves[id(p)], q, halves[id(q)])
        if negate:
            np.negative(x, out=x)
            np.negative(y, out=y)
        return x, y

    x, y = product(ax, by, False)
    e = [y, x]
    for p, q, negate in ((ay, bx, True), (bx, cy, False), (by, cx, True), (cx, ay, False),
                         (cy, ax, True)):
        x, y = product(p, q, negate)
        e = grow_expansion(grow_expansion(e, y), x)
    return sign_of_expansion(e)
