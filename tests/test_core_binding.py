"""The compiled core's binding refuses what it cannot use, whatever the buffers hold.

Every index that comes from the caller is checked once at the boundary (STYLE: compiled code),
so these calls must raise a clear Python exception (or return a failure tuple), never crash or
read out of bounds. The sanitizer job of .ci/run runs this module under AddressSanitizer and
UndefinedBehaviorSanitizer.
"""
import numpy as np
import pytest

from earclip_exact.triangulator import _core

SQUARE = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64)


def test_loop_ids_out_of_range_raise():
    with pytest.raises(IndexError):
        _core.triangulate_loops_f64(SQUARE, np.array([0, 1, 7], dtype=np.int64), np.array([0, 3], dtype=np.int64))
    with pytest.raises(IndexError):
        _core.triangulate_loops_f64(SQUARE, np.array([0, -1, 2], dtype=np.int64), np.array([0, 3], dtype=np.int64))


@pytest.mark.parametrize("offsets", [[0, 5], [1, 3], [0, 2, 1, 3], []])
def test_bad_loop_offsets_raise(offsets):
    with pytest.raises(ValueError):
        _core.triangulate_loops_f64(SQUARE, np.array([0, 1, 2], dtype=np.int64), np.array(offsets, dtype=np.int64))


@pytest.mark.parametrize("starts,outer", [([0, 5], [1]), ([0, 2], [1]), ([1, 4], [1]), ([0, 4], [1, 0]),
                                          ([0, 3, 2, 4], [1, 0, 0]), ([], [])])
def test_bad_ring_starts_raise(starts, outer):
    with pytest.raises(ValueError):
        _core.triangulate_f64(SQUARE, np.array(starts, dtype=np.int64), np.array(outer, dtype=np.uint8))


def test_wrong_dtypes_raise_type_errors():
    with pytest.raises(TypeError):
        _core.triangulate_f64(SQUARE.astype(np.float32), np.array([0, 4]), np.array([1], dtype=np.uint8))
    with pytest.raises(TypeError):
        _core.triangulate_f64(SQUARE, np.array([0, 4], dtype=np.int32), np.array([1], dtype=np.uint8))
    with pytest.raises(TypeError):
        _core.triangulate_f64(SQUARE, np.array([0, 4]), np.array([1], dtype=np.int64))
    with pytest.raises(ValueError):  # numpy's own refusal of a non-contiguous buffer
        _core.triangulate_f64(SQUARE[:, ::-1], np.array([0, 4]), np.array([1], dtype=np.uint8))
    with pytest.raises(TypeError):
        _core.triangulate_f64(SQUARE)


def test_odd_coordinate_count_raises():
    with pytest.raises(ValueError):
        _core.triangulate_f64(np.zeros(7), np.array([0, 3]), np.array([1], dtype=np.uint8))


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf, 1e300, 1e-300, 5e-324])
def test_values_outside_the_safe_domain_are_refused(value):
    xy = SQUARE.copy()
    xy[2, 1] = value
    with pytest.raises(ValueError):
        _core.triangulate_loops_f64(xy, np.array([0, 1, 2, 3]), np.array([0, 4]))
    with pytest.raises(ValueError):
        _core.boundary_f64(xy, np.array([0, 4]), np.array([1], dtype=np.uint8))
    # the one-call pipeline answers OUT_OF_DOMAIN (status 9) naming the vertex: the glue goes exact
    status, where, _ = _core.triangulate_f64(xy, np.array([0, 4]), np.array([1], dtype=np.uint8))
    assert (status, where) == (9, (2,))


def test_triangle_ids_out_of_range_raise():
    with pytest.raises(IndexError):
        _core.refine_f64(SQUARE, np.array([[0, 1, 9]], dtype=np.int64))
    with pytest.raises(ValueError):
        _core.refine_f64(SQUARE, np.array([0, 1], dtype=np.int64))


def test_batch_offsets_are_checked():
    coords = np.vstack([SQUARE, SQUARE + 2])
    with pytest.raises(ValueError):
        _core.triangulate_many_f64(coords, np.array([0, 4, 9]), np.array([0, 1, 2]), 1)
    with pytest.raises(ValueError):
        _core.triangulate_many_f64(coords, np.array([0, 4, 8]), np.array([0, 3]), 1)
    with pytest.raises(ValueError):
        _core.triangulate_many_f64(coords, np.array([0, 6, 4, 8]), np.array([0, 1, 3]), 1)


def test_exact_callbacks_that_raise_propagate():
    approx = SQUARE.copy()
    ranks = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.int64)

    def orient(a, b, c):
        raise KeyError("boom")

    with pytest.raises(KeyError):
        _core.triangulate_exact(approx, ranks, np.array([0, 4]), np.array([1], dtype=np.uint8),
                                np.array([1]), orient, orient)


def test_exact_callbacks_returning_garbage_raise():
    approx = SQUARE.copy()
    ranks = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.int64)
    with pytest.raises(TypeError):
        _core.triangulate_exact(approx, ranks, np.array([0, 4]), np.array([1], dtype=np.uint8),
                                np.array([1]), lambda a, b, c: "x", lambda a, b, c, d: 0)
