"""Batch forms: input validation (shapes, dtypes, lengths, NaN and infinity naming the argument and
row), integer and float32 arrays, and agreement with the Fraction oracle on every path.
"""
import math

import numpy as np
import pytest

from predicates import PredicateInputError, incircle_batch, orient2d_batch
from oracle_predicates import incircle_oracle, orient2d_oracle

A = [[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]]
B = [[1.0, 0.0], [12.0, 12.0], [2.0, 2.0]]
C = [[0.0, 1.0], [24.0, 24.0], [3.0, 3.0 + 2.0 ** -51]]
D = [[1.0, 1.0], [0.0, 7.0], [5.0, -1.0]]


def test_orient2d_batch_small_example_matches_oracle():
    assert orient2d_batch(A, B, C).tolist() == [orient2d_oracle(*r) for r in zip(A, B, C)]


def test_incircle_batch_small_example_matches_oracle():
    assert incircle_batch(A, B, C, D).tolist() == [incircle_oracle(*r) for r in zip(A, B, C, D)]


def test_results_are_int8_arrays():
    signs = orient2d_batch(np.array(A), np.array(B), np.array(C))
    assert signs.dtype == np.int8 and signs.shape == (3,)
    assert incircle_batch(A, B, C, D).dtype == np.int8


def test_empty_batches():
    empty = np.empty((0, 2))
    assert orient2d_batch(empty, empty, empty).shape == (0,)
    assert incircle_batch(empty, empty, empty, empty).shape == (0,)


@pytest.mark.parametrize("dtype", [np.float32, np.int64, np.int32, np.uint16])
def test_exact_dtypes_are_accepted(dtype):
    a = np.array([[0, 0], [1, 1]], dtype=dtype)
    b = np.array([[4, 0], [2, 2]], dtype=dtype)
    c = np.array([[0, 4], [3, 3]], dtype=dtype)
    d = np.array([[4, 4], [9, 1]], dtype=dtype)
    assert orient2d_batch(a, b, c).tolist() == [1, 0]
    assert incircle_batch(a, b, c, d).tolist() == [incircle_oracle(*r) for r in zip(
        a.tolist(), b.tolist(), c.tolist(), d.tolist())]


def test_strided_and_fortran_arrays():
    a = np.asfortranarray(np.array(A))
    b = np.array(B + B)[::2]  # a strided view (rows 0, 2, 4 of B + B)
    expected = [orient2d_oracle(*r) for r in zip(A, [B[0], B[2], B[1]], C)]
    assert orient2d_batch(a, b, C).tolist() == expected


BAD_ARRAYS = [
    (np.zeros(3), "shape"), (np.zeros((3, 3)), "shape"), (np.zeros((3, 2, 1)), "shape"),
    (np.array([["a", "b"]] * 3), "dtype"), (np.array([[True, False]] * 3), "dtype"),
    (np.array([[1j, 0]] * 3), "dtype"), (np.array([[object(), 1]] * 3), "dtype"),
    (np.array([[2 ** 53 + 1, 0]] * 3, dtype=np.int64), "not exactly representable"),
    ([[0.0, 0.0], [1.0]], "array"), (5.0, "shape"), (None, "shape"),
]


@pytest.mark.parametrize("bad, words", BAD_ARRAYS, ids=lambda v: repr(v)[:30])
@pytest.mark.parametrize("position", range(3))
def test_orient2d_batch_rejects_bad_arrays(bad, words, position):
    args = [A, B, C]
    args[position] = bad
    with pytest.raises(PredicateInputError, match=words) as excinfo:
        orient2d_batch(*args)
    assert excinfo.value.argument == "abc"[position]


@pytest.mark.parametrize("bad, words", BAD_ARRAYS, ids=lambda v: repr(v)[:30])
def test_incircle_batch_rejects_bad_arrays(bad, words):
    with pytest.raises(PredicateInputError, match=words) as excinfo:
        incircle_batch(A, B, C, bad)
    assert excinfo.value.argument == "d"


def test_mismatched_lengths_are_rejected():
    with pytest.raises(PredicateInputError, match="rows") as excinfo:
        orient2d_batch(A, B, C[:2])
    assert excinfo.value.argument == "c"
    with pytest.raises(PredicateInputError, match="rows") as excinfo:
        incircle_batch(A, B[:1], C, D)
    assert excinfo.value.argument == "b"


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("position", range(4))
@pytest.mark.parametrize("rows", [3, 5000])  # the row-by-row and the vectorized exact stages
def test_non_finite_rows_are_named(bad, position, rows):
    points = [np.tile(np.array(p[1]), (rows, 1)) for p in (A, B, C, D)]
    points[2][:, 1] += np.arange(rows) * 2.0 ** -40  # mostly decided rows
    points[position][rows - 2] = (bad, 1.0)
    if position < 3:
        with pytest.raises(PredicateInputError, match=f"row {rows - 2}") as excinfo:
            orient2d_batch(*points[:3])
        assert excinfo.value.argument == "abc"[position]
    with pytest.raises(PredicateInputError, match=f"row {rows - 2}") as excinfo:
        incircle_batch(*points)
    assert excinfo.value.argument == "abcd"[position]


def test_nan_in_float32_array_is_reported_as_nan():
    a = np.array(A, dtype=np.float32)
    a[1, 0] = np.nan
    with pytest.raises(PredicateInputError, match="NaN") as excinfo:
        orient2d_batch(a, B, C)
    assert excinfo.value.argument == "a"


def test_extreme_rows_through_the_vectorized_stage():
    # 300 undecided rows force the vector stage; some of them lie outside its exponent range
    tiny, big = 5e-324, 1.7e308
    base = [((0.0, 0.0), (0.0, tiny), (tiny, 0.0)), ((-big, -big), (big, big), (0.0, 0.0)),
            ((1e-200, 1e-200), (2e-200, 3e-200), (3e-200, 5e-200)), ((0.5, 0.5), (12.0, 12.0), (24.0, 24.0)),
            ((1e200, 1e200), (2e200, 2e200), (3e200, 3e200)), ((2.0 ** -470, 1.0), (1.0, 2.0), (3.0, 4.0))]
    rows = base * 50
    a, b, c = (np.array([r[k] for r in rows]) for k in range(3))
    assert orient2d_batch(a, b, c).tolist() == [orient2d_oracle(*r) for r in rows]
