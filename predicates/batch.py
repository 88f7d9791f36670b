"""Vectorized orient2d and incircle over (n, 2) float64 arrays.

The stage-A filter runs in numpy on every row, in blocks of ``_BLOCK`` rows so that its
temporaries stay in cache, with the same bounds and guards as the scalar predicates (core.py
proves them). Only the rows it cannot decide go exact: for orient2d, a vectorized expansion stage
(``_expansion``) for rows in its range and Python integers for the rest; for incircle, Python
integers row by row. So a batch answer equals the scalar answer on every row.

Finiteness is checked on the undecided rows only: a NaN or an infinity always makes the filter's
error bound NaN or infinite, so such a row is never decided by the filter.
"""
import numpy as np

from . import _expansion
from .core import (_INCIRCLE_LO, _TINY, _float_incircle_exact, _float_orient_exact,
                   ccwerrboundA, iccerrboundA)
from .errors import PredicateInputError

_BLOCK = 8192  # rows per filter block: measured fastest of 2**12 .. 2**16 (benchmarks/)
_MIN_VECTOR_ROWS = 256  # below this many undecided rows, integers row by row beat the vector stage


def _as_points(array, name):
    """Return `array` as a C-contiguous (n, 2) float64 array, or raise PredicateInputError."""
    try:
        raw = np.asarray(array)
    except Exception as exc:  # ragged lists and the like
        raise PredicateInputError(name, array, f"not an array of points ({exc})") from None
    if raw.ndim != 2 or raw.shape[1] != 2:
        raise PredicateInputError(name, f"array of shape {raw.shape}", "expected shape (n, 2)")
    if raw.dtype.kind not in "fiu":
        raise PredicateInputError(name, f"array of dtype {raw.dtype}",
                                  "expected float64 coordinates (or values exact in float64)")
    points = np.ascontiguousarray(raw, dtype=np.float64)
    if raw.dtype != np.float64 and not np.array_equal(points.astype(raw.dtype), raw, equal_nan=raw.dtype.kind == "f"):
        raise PredicateInputError(name, f"array of dtype {raw.dtype}",
                                  "some coordinates are not exactly representable in float64")
    return points


def _check_finite(columns, names, rows):
    """Raise PredicateInputError naming the first row (of `rows`) with a NaN or infinite coordinate."""
    for i in range(0, len(columns), 2):
        finite = np.isfinite(columns[i]) & np.isfinite(columns[i + 1])
        if not finite.all():
            k = int(np.flatnonzero(~finite)[0])
            raise PredicateInputError(names[i // 2], [float(columns[i][k]), float(columns[i + 1][k])],
                                      f"row {int(rows[k])} has a NaN or infinite coordinate")


def _same_length(arrays, names):
    n = len(arrays[0])
    for array, name in zip(arrays, names):
        if len(array) != n:
            raise PredicateInputError(name, f"{len(array)} rows", f"expected {n} rows like the first argument")


def _orient2d_filter(ax, ay, bx, by, cx, cy, signs):
    """Stage A on one block: write decided signs (+-1) into `signs`, 0 where the filter cannot decide.

    Shewchuk's test |det| > fl(ccwerrboundA * detsum), with two exact rewrites that save passes:
    detsum = fl(|detleft| + |detright|) = max(|fl(detleft + detright)|, |det|) (with equal signs
    |detleft| + |detright| is |detleft + detright|, with opposite signs it is |detleft - detright|,
    and rounding is symmetric and monotone), and |det| > fl(ccwerrboundA * |det|) holds for every
    nonzero det. So the test is |det| > fl(ccwerrboundA * |fl(detleft + detright)|), computed
    here with the same roundings, bit for bit. The bound is raised
    to _TINY, which leaves undecided every row with detsum < _TINY (there |det| <= detsum < _TINY),
    as the guard in core.py requires. A NaN or infinite coordinate makes detleft or detright NaN or
    infinite, hence det or the bound NaN or infinite, and the row stays undecided. The one decided
    row with an infinite intermediate has finite detleft and detright of opposite signs whose
    difference overflows: there is no cancellation, and the sign of det is the exact sign.
    """
    detleft = ax - cx
    t = by - cy
    detleft *= t
    detright = ay - cy
    np.subtract(bx, cx, out=t)
    detright *= t
    det = np.subtract(detleft, detright, out=t)
    errbound = detleft
    errbound += detright
    np.abs(errbound, out=errbound)
    errbound *= ccwerrboundA
    np.maximum(errbound, _TINY, out=errbound)
    positive = det > errbound
    np.negative(errbound, out=errbound)
    np.subtract(positive.view(np.int8), (det < errbound).view(np.int8), out=signs)


def _orient2d_exact_rows(columns):
    """Exact orient2d signs (int8) of the rows given as six float64 columns."""
    n = len(columns[0])
    if n < _MIN_VECTOR_ROWS:
        rows = np.stack(columns, axis=1).tolist()
        return np.array([_float_orient_exact(*row) for row in rows], dtype=np.int8)
    signs = np.empty(n, dtype=np.int8)
    vector = _expansion.in_expansion_range(columns)
    for start in range(0, n, _BLOCK):
        block = slice(start, start + _BLOCK)
        signs[block] = _expansion.orient2d_signs(*[column[block] for column in columns])
    rest = np.flatnonzero(~vector)
    if len(rest):
        rows = np.stack([column[rest] for column in columns], axis=1).tolist()
        signs[rest] = [_float_orient_exact(*row) for row in rows]
    return signs


def orient2d_batch(a, b, c):
    """Row-wise orient2d of three (n, 2) float64 arrays, as int8 signs in {-1, 0, 1}.

    Each row's sign equals ``orient2d(a[i], b[i], c[i])``: POSITIVE (1) when the three points turn
    counter-clockwise, ZERO when collinear.

    Parameters
    ----------
    a, b, c : array_like, shape (n, 2)
        float64 coordinates (integer arrays are accepted when every value is exact in float64).

    Returns
    -------
    numpy.ndarray of int8, shape (n,)

    Raises
    ------
    PredicateInputError
        On a wrong shape, a non-numeric dtype, mismatched lengths, NaN or infinity.

    Examples
    --------
    >>> orient2d_batch([[0, 0], [0.5, 0.5]], [[1, 0], [12, 12]], [[0, 1], [24, 24]]).tolist()
    [1, 0]
    """
    a = _as_points(a, "a")
    b = _as_points(b, "b")
    c = _as_points(c, "c")
    _same_length((a, b, c), ("a", "b", "c"))
    n = len(a)
    signs = np.empty(n, dtype=np.int8)
    with np.errstate(all="ignore"):
        for start in range(0, n, _BLOCK):
            rows = slice(start, start + _BLOCK)
            _orient2d_filter(a[rows, 0], a[rows, 1], b[rows, 0], b[rows, 1], c[rows, 0], c[rows, 1],
                             signs[rows])
        undecided = np.flatnonzero(signs == 0)
        if len(undecided):
            columns = [p[undecided, k] for p in (a, b, c) for k in (0, 1)]
            _check_finite(columns, ("a", "b", "c"), undecided)
            signs[undecided] = _orient2d_exact_rows(columns)
    return signs


def _incircle_filter(ax, ay, bx, by, cx, cy, dx, dy, signs):
    """Stage A of incircle on one block, with core.py's guards: signs +-1 where decided, else 0."""
    adx, ady = ax - dx, ay - dy
    bdx, bdy = bx - dx, by - dy
    cdx, cdy = cx - dx, cy - dy
    bdxcdy, cdxbdy = bdx * cdy, cdx * bdy
    cdxady, adxcdy = cdx * ady, adx * cdy
    adxbdy, bdxady = adx * bdy, bdx * ady
    alift = adx * adx + ady * ady
    blift = bdx * bdx + bdy * bdy
    clift = cdx * cdx + cdy * cdy
    det = (alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy)
           + clift * (adxbdy - bdxady))
    permanent = ((np.abs(bdxcdy) + np.abs(cdxbdy)) * alift
                 + (np.abs(cdxady) + np.abs(adxcdy)) * blift
                 + (np.abs(adxbdy) + np.abs(bdxady)) * clift)
    # An infinite or NaN permanent makes the bound infinite or NaN and the row undecided, and
    # |det| <= permanent (rounding is monotone), so no separate overflow test is needed.
    decided = np.abs(det) > iccerrboundA * permanent
    differences = (adx, ady, bdx, bdy, cdx, cdy)
    if min(np.abs(difference).min(initial=np.inf) for difference in differences) < _INCIRCLE_LO:
        for difference in differences:  # some block row has a zero or tiny difference: row by row
            magnitude = np.abs(difference)
            decided &= (magnitude >= _INCIRCLE_LO) | (magnitude == 0.0)
    np.copyto(signs, np.where(decided, np.sign(det), 0.0), casting="unsafe")


def incircle_batch(a, b, c, d):
    """Row-wise incircle of four (n, 2) float64 arrays, as int8 signs in {-1, 0, 1}.

    Each row's sign equals ``incircle(a[i], b[i], c[i], d[i])``: POSITIVE (1) when d lies strictly
    inside the circle through a, b, c given counter-clockwise.

    Parameters
    ----------
    a, b, c, d : array_like, shape (n, 2)
        float64 coordinates (integer arrays are accepted when every value is exact in float64).

    Returns
    -------
    numpy.ndarray of int8, shape (n,)

    Raises
    ------
    PredicateInputError
        On a wrong shape, a non-numeric dtype, mismatched lengths, NaN or infinity.

    Examples
    --------
    >>> incircle_batch([[0, 0]], [[1, 0]], [[0, 1]], [[1, 1]]).tolist()
    [0]
    """
    a = _as_points(a, "a")
    b = _as_points(b, "b")
    c = _as_points(c, "c")
    d = _as_points(d, "d")
    _same_length((a, b, c, d), ("a", "b", "c", "d"))
    n = len(a)
    signs = np.empty(n, dtype=np.int8)
    with np.errstate(all="ignore"):
        for start in range(0, n, _BLOCK):
            rows = slice(start, start + _BLOCK)
            _incircle_filter(a[rows, 0], a[rows, 1], b[rows, 0], b[rows, 1], c[rows, 0], c[rows, 1],
                             d[rows, 0], d[rows, 1], signs[rows])
        undecided = np.flatnonzero(signs == 0)
        if len(undecided):
            columns = [p[undecided, k] for p in (a, b, c, d) for k in (0, 1)]
            _check_finite(columns, ("a", "b", "c", "d"), undecided)
            rows = np.stack(columns, axis=1).tolist()
            signs[undecided] = [_float_incircle_exact(*row) for row in rows]
    return signs


__all__ = ["orient2d_batch", "incircle_batch"]
