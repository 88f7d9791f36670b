"""Vectorized orient2d and incircle over (n, 2) float64 arrays.

The stage-A filter runs in numpy on every row, with the same bounds and the same exponent guard as
the scalar predicates; only the rows it cannot decide go to the exact path, one by one. So a batch
answer equals the scalar answer on every row.
"""
import numpy as np

from .core import _TINY, _HUGE, _float_orient_exact, ccwerrboundA, iccerrboundA
from ._exact import incircle_exact, point_to_exact
from .errors import PredicateInputError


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
    if raw.dtype != np.float64 and not np.array_equal(points.astype(raw.dtype), raw):
        raise PredicateInputError(name, f"array of dtype {raw.dtype}",
                                  "some coordinates are not exactly representable in float64")
    finite = np.isfinite(points).all(axis=1)
    if not finite.all():
        row = int(np.flatnonzero(~finite)[0])
        raise PredicateInputError(name, points[row].tolist(),
                                  f"row {row} has a NaN or infinite coordinate")
    return points


def _same_length(arrays, names):
    n = len(arrays[0])
    for array, name in zip(arrays, names):
        if len(array) != n:
            raise PredicateInputError(name, f"{len(array)} rows", f"expected {n} rows like the first argument")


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
    with np.errstate(all="ignore"):
        detleft = (a[:, 0] - c[:, 0]) * (b[:, 1] - c[:, 1])
        detright = (a[:, 1] - c[:, 1]) * (b[:, 0] - c[:, 0])
        det = detleft - detright
        detsum = np.abs(detleft) + np.abs(detright)
        errbound = ccwerrboundA * detsum
        decided = (np.abs(det) > errbound) & (detsum >= _TINY) & (detsum <= _HUGE)
    signs = np.sign(det).astype(np.int8)
    undecided = np.flatnonzero(~decided)
    if len(undecided):
        rows = np.concatenate([a[undecided], b[undecided], c[undecided]], axis=1).tolist()
        signs[undecided] = [_float_orient_exact(*row) for row in rows]
    return signs


def incircle_batch(a, b, c, d):
    """Row-wise incircle of four (n, 2) float64 arrays, as int8 signs in {-1, 0, 1}.

    Each row's sign equals ``incircle(a[i], b[i], c[i], d[i])``: POSITIVE (1) when d lies strictly
    inside the circle through a, b, c given counter-clockwise.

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
    with np.errstate(all="ignore"):
        adx, ady = a[:, 0] - d[:, 0], a[:, 1] - d[:, 1]
        bdx, bdy = b[:, 0] - d[:, 0], b[:, 1] - d[:, 1]
        cdx, cdy = c[:, 0] - d[:, 0], c[:, 1] - d[:, 1]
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
        decided = ((np.abs(det) > iccerrboundA * permanent)
                   & (permanent >= _TINY) & (permanent <= _HUGE))
    signs = np.sign(det).astype(np.int8)
    for i in np.flatnonzero(~decided).tolist():
        signs[i] = incircle_exact(point_to_exact(a[i].tolist()), point_to_exact(b[i].tolist()),
                                  point_to_exact(c[i].tolist()), point_to_exact(d[i].tolist()))
    return signs


__all__ = ["orient2d_batch", "incircle_batch"]
