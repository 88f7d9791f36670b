"""orient2d and incircle against exact oracles: Kettner's grids, the hard-case fixtures, underflow and
overflow, every accepted number type, and bad input.
"""
import math
from decimal import Decimal
from fractions import Fraction
from pathlib import Path

import gmpy2
import numpy as np
import pytest

from predicates import (PredicateInputError, Sign, ccwerrboundA, incircle, incircle_batch, orient2d,
                        orient2d_batch)
from oracle_predicates import incircle_oracle, orient2d_oracle

DATA = Path(__file__).parent / "data" / "predicates"


# -- the constant in core.py's soundness proof --------------------------------------------------

def test_orient2d_filter_proof_constant_is_positive():
    u = Fraction(1, 2 ** 53)
    v = u / (1 + u)
    assert Fraction(ccwerrboundA) == 3 * u + 16 * u * u
    c = (1 + v) ** 3 - 1
    k = Fraction(ccwerrboundA) * (1 - v) ** 2 - c / (1 - v) ** 3
    assert k > Fraction(99, 100) * u * u
    m = Fraction(1, 2 ** 801)  # the least M = |detleft| + |detright| the guard lets through
    h = Fraction(1, 2 ** 1075)  # the largest underflow error of one product
    assert m * k > 2 * h * (1 + c / (1 - v) ** 3)


# -- Kettner et al., "Classroom examples of robustness problems in geometric computations" --------

def kettner_grid(p):
    """The 256 x 256 points p + (i, j) ulps, stepping one float at a time with math.nextafter."""
    xs, ys = [p[0]], [p[1]]
    for _ in range(255):
        xs.append(math.nextafter(xs[-1], math.inf))
        ys.append(math.nextafter(ys[-1], math.inf))
    return [(x, y) for x in xs for y in ys]


def grid_oracle_signs(grid, q, r):
    """Exact signs of orient2d(p, q, r) over the grid (Fractions, with each coordinate converted once)."""
    qx, qy, rx, ry = (Fraction(v) for v in (*q, *r))
    fx = {x: Fraction(x) for x, _ in grid}
    fy = {y: Fraction(y) for _, y in grid}
    signs = []
    for x, y in grid:
        det = (qx - fx[x]) * (ry - fy[y]) - (qy - fy[y]) * (rx - fx[x])
        signs.append((det > 0) - (det < 0))
    return signs


KETTNER = {
    "a": ((0.5, 0.5), (12.0, 12.0), (24.0, 24.0)),
    "b": ((0.50000000000002531, 0.5000000000000171), (17.300000000000001, 17.300000000000001),
          (24.00000000000005, 24.0000000000000517765)),
    "c": ((0.5, 0.5), (8.8000000000000007, 8.8000000000000007), (12.1, 12.1)),
}


@pytest.mark.parametrize("name", sorted(KETTNER))
def test_kettner_grid_has_no_disagreement(name):
    p, q, r = KETTNER[name]
    grid = kettner_grid(p)
    expected = grid_oracle_signs(grid, q, r)
    scalar = [int(orient2d(point, q, r)) for point in grid]
    batch = orient2d_batch(grid, [q] * len(grid), [r] * len(grid)).tolist()
    assert scalar == expected
    assert batch == expected
    if name == "a":
        assert (expected.count(-1), expected.count(0), expected.count(1)) == (32640, 256, 32640)


def test_kettner_grid_a_defeats_a_naive_determinant():
    p, q, r = KETTNER["a"]
    grid = kettner_grid(p)
    expected = grid_oracle_signs(grid, q, r)
    naive = [int(np.sign((q[0] - x) * (r[1] - y) - (q[1] - y) * (r[0] - x))) for x, y in grid]
    assert sum(s != e for s, e in zip(naive, expected)) > 5000  # the grid really is hard


# -- the 1000 + 1000 hard cases (tests/data/predicates, from robust-predicates, public domain) -----

def read_cases(name):
    rows = []
    for line in (DATA / name).read_text().splitlines():
        fields = line.split()
        rows.append(([float(v) for v in fields[1:-1]], int(fields[-1])))
    return rows


def sign_mapping(labelled):
    """The map from the file's labels to exact signs, established by exact evaluation, one-to-one."""
    mapping = {}
    for label, exact_sign in labelled:
        assert mapping.setdefault(label, exact_sign) == exact_sign, "labels disagree with exact signs"
    assert len(set(mapping.values())) == len(mapping)
    return mapping


def test_orient2d_hard_cases():
    cases = read_cases("orient2d.txt")
    points = [((v[0], v[1]), (v[2], v[3]), (v[4], v[5])) for v, _ in cases]
    expected = [orient2d_oracle(*p) for p in points]
    mapping = sign_mapping(zip((label for _, label in cases), expected))
    assert len(cases) == 1000 and set(mapping) == {-1, 1}
    assert [int(orient2d(*p)) for p in points] == expected
    a, b, c = (np.array([p[k] for p in points]) for k in range(3))
    assert orient2d_batch(a, b, c).tolist() == expected


def test_incircle_hard_cases():
    cases = read_cases("incircle.txt")
    points = [((v[0], v[1]), (v[2], v[3]), (v[4], v[5]), (v[6], v[7])) for v, _ in cases]
    expected = [incircle_oracle(*p) for p in points]
    mapping = sign_mapping(zip((label for _, label in cases), expected))
    assert len(cases) == 1000 and set(mapping) == {-1, 1}
    assert [int(incircle(*p)) for p in points] == expected
    a, b, c, d = (np.array([p[k] for p in points]) for k in range(4))
    assert incircle_batch(a, b, c, d).tolist() == expected


# -- underflow and overflow ---------------------------------------------------------------------

TINY = 5e-324
BIG = 1.7e308
EXTREME_ORIENT = [
    ((0.0, 0.0), (0.0, TINY), (TINY, 0.0)),
    ((0.0, 0.0), (TINY, 0.0), (0.0, TINY)),
    ((0.0, 0.0), (TINY, TINY), (2 * TINY, 2 * TINY)),
    ((TINY, 0.0), (0.0, TINY), (3 * TINY, 5 * TINY)),
    ((1e-200, 1e-200), (2e-200, 3e-200), (3e-200, 5e-200)),
    ((1e-160, 0.0), (0.0, 1e-160), (1e-160, 1e-160)),
    ((-BIG, -BIG), (BIG, BIG), (0.0, 0.0)),
    ((-BIG, -BIG), (BIG, BIG), (0.0, 1e292)),
    ((-BIG, BIG), (BIG, -BIG), (BIG, BIG)),
    ((BIG, BIG), (-BIG, BIG), (BIG, -BIG)),
    ((BIG, 0.0), (0.0, BIG), (math.nextafter(BIG / 2, 0.0), BIG / 2)),
    ((1e200, 1e200), (-1e200, 3e200), (5e-324, 1e-300)),
    ((1e155, -1e155), (-1e155, 1e155), (1e155, 1e155)),
]


@pytest.mark.parametrize("a, b, c", EXTREME_ORIENT)
def test_orient2d_underflow_and_overflow(a, b, c):
    expected = orient2d_oracle(a, b, c)
    assert orient2d(a, b, c) == expected
    assert orient2d_batch([a], [b], [c]).tolist() == [expected]


def test_tiny_triangle_is_clockwise():
    assert orient2d((0.0, 0.0), (0.0, 5e-324), (5e-324, 0.0)) is Sign.NEGATIVE


EXTREME_INCIRCLE = [
    ((0.0, 0.0), (TINY, 0.0), (0.0, TINY), (TINY, TINY)),
    ((0.0, 0.0), (2 * TINY, 0.0), (0.0, 2 * TINY), (TINY, TINY)),
    ((0.0, 0.0), (4 * TINY, 0.0), (0.0, 4 * TINY), (5 * TINY, 5 * TINY)),
    ((1e-100, 0.0), (0.0, 1e-100), (-1e-100, 0.0), (0.0, -1e-100)),
    ((1e-100, 0.0), (0.0, 1e-100), (-1e-100, 0.0), (0.0, -9.999999999999999e-101)),
    ((1e200, 0.0), (0.0, 1e200), (-1e200, 0.0), (1e-300, 5e-324)),
    ((BIG, 0.0), (0.0, BIG), (-BIG, 0.0), (0.0, -BIG)),
    ((BIG, 0.0), (0.0, BIG), (-BIG, 0.0), (0.0, 0.0)),
    ((BIG, BIG), (-BIG, BIG), (-BIG, -BIG), (BIG, -BIG)),
    ((1e300, 1e-300), (1e-300, 1e300), (-1e300, -1e-300), (1e-310, 2e-310)),
    ((1e80, 0.0), (1e-170, 1e-170), (2e-170, -1e-170), (0.0, 0.0)),
]


@pytest.mark.parametrize("a, b, c, d", EXTREME_INCIRCLE)
def test_incircle_underflow_and_overflow(a, b, c, d):
    expected = incircle_oracle(a, b, c, d)
    assert incircle(a, b, c, d) == expected
    assert incircle_batch([a], [b], [c], [d]).tolist() == [expected]


# -- every accepted number type -----------------------------------------------------------------

NEAR_COLLINEAR = [  # exact small dyadic values, so every type below can hold them exactly
    ((0.5, 0.5), (12.0, 12.0), (24.0, 24.0)),
    ((0.5, 0.5), (12.0, 12.0), (24.0, 24.0 + 2.0 ** -18)),
    ((0.5, 0.5), (12.0, 12.0 - 2.0 ** -18), (24.0, 24.0)),
    ((-3.0, 7.0), (1.0, -1.0), (5.0, -9.0)),
]
INCIRCLE_CASES = [
    ((0.0, 0.0), (4.0, 0.0), (0.0, 4.0), (4.0, 4.0)),
    ((0.0, 0.0), (4.0, 0.0), (0.0, 4.0), (4.0, 4.0 - 2.0 ** -18)),
    ((0.0, 0.0), (4.0, 0.0), (0.0, 4.0), (4.0, 4.0 + 2.0 ** -18)),
]
CONVERTERS = {
    "float": float, "numpy.float64": np.float64, "numpy.float32": np.float32,
    "Fraction": Fraction, "mpq": gmpy2.mpq, "Decimal": Decimal, "mixed": None,
}


def convert(points, kind):
    if kind == "mixed":  # a different type for every coordinate
        cycle = [float, Fraction, np.float32, gmpy2.mpq, Decimal, np.float64, float, Fraction]
        flat = [cycle[i % len(cycle)](v) for i, v in enumerate(v for p in points for v in p)]
        return [tuple(flat[i:i + 2]) for i in range(0, len(flat), 2)]
    return [(CONVERTERS[kind](x), CONVERTERS[kind](y)) for x, y in points]


@pytest.mark.parametrize("kind", sorted(CONVERTERS))
def test_every_number_type_gives_the_exact_sign(kind):
    for points in NEAR_COLLINEAR:
        assert orient2d(*convert(points, kind)) == orient2d_oracle(*points)
    for points in INCIRCLE_CASES:
        assert incircle(*convert(points, kind)) == incircle_oracle(*points)


@pytest.mark.parametrize("to_int", [int, gmpy2.mpz, np.int64], ids=["int", "mpz", "numpy.int64"])
def test_integer_types_give_the_exact_sign(to_int):
    scale = 2 ** 18  # the dyadic cases above, scaled to integers
    for points in NEAR_COLLINEAR:
        scaled = [(to_int(int(x * scale)), to_int(int(y * scale))) for x, y in points]
        assert orient2d(*scaled) == orient2d_oracle(*points)
    for points in INCIRCLE_CASES:
        scaled = [(to_int(int(x * scale)), to_int(int(y * scale))) for x, y in points]
        assert incircle(*scaled) == incircle_oracle(*points)


def test_huge_integers_beyond_float_range():
    n = 10 ** 400
    assert orient2d((n, 1), (n + 1, 2), (n + 2, 3)) is Sign.ZERO
    assert orient2d((n, 1), (n + 1, 2), (n + 2, 4)) is Sign.POSITIVE
    assert orient2d((n, 1), (n + 1, 2), (n + 2, 3 - Fraction(1, n))) is Sign.NEGATIVE
    assert incircle((n, 0), (0, n), (-n, 0), (0, -n)) is Sign.ZERO
    assert incircle((n, 0), (0, n), (-n, 0), (0, 1 - n)) is Sign.POSITIVE


def test_big_integer_mixed_with_float_is_not_rounded():
    big = 2 ** 53 + 1  # float(big) == 2.0**53: a rounded conversion would see a collinear triple
    expected = orient2d_oracle((0, 0), (2.0 ** 53, 1.0), (big, 1.0))
    assert expected == -1
    assert orient2d((0, 0), (2.0 ** 53, 1.0), (big, 1.0)) == expected
    assert orient2d((0.0, 0.0), (2.0 ** 53, 1.0), (big, 1.0)) == expected


def test_numpy_rows_as_points():
    a, b, c = np.array([[0.5, 0.5], [12.0, 12.0], [24.0, 24.0 + 2.0 ** -18]])
    assert orient2d(a, b, c) is Sign.POSITIVE


def test_results_are_signs():
    assert type(orient2d((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))) is Sign
    assert type(orient2d((0, 0), (1, 0), (0, 1))) is Sign
    assert type(incircle((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.25, 0.25))) is Sign
    assert type(incircle((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0))) is Sign


# -- bad input ----------------------------------------------------------------------------------

BAD_COORDINATES = [math.nan, math.inf, -math.inf, np.float64("nan"), np.float32("inf"),
                   Decimal("NaN"), Decimal("Infinity"), gmpy2.mpfr("nan"), "1.0", None, True,
                   np.True_, 1 + 2j, np.complex64(1), [1.0], b"1"]
BAD_POINTS = [(1.0,), (1.0, 2.0, 3.0), 5.0, None, "xy", {}]


def assert_names(excinfo, argument, value):
    assert excinfo.value.argument == argument
    assert repr(value) in str(excinfo.value) or str(value) in str(excinfo.value)
    assert f"'{argument}'" in str(excinfo.value)


@pytest.mark.parametrize("bad", BAD_COORDINATES, ids=repr)
@pytest.mark.parametrize("position", range(3))
def test_orient2d_rejects_bad_coordinates(bad, position):
    points = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]
    points[position] = (points[position][0], bad)
    with pytest.raises(PredicateInputError) as excinfo:
        orient2d(*points)
    assert_names(excinfo, "abc"[position], bad)


@pytest.mark.parametrize("bad", BAD_COORDINATES, ids=repr)
@pytest.mark.parametrize("position", range(4))
def test_incircle_rejects_bad_coordinates(bad, position):
    points = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.25, 0.25)]
    points[position] = (bad, points[position][1])
    with pytest.raises(PredicateInputError) as excinfo:
        incircle(*points)
    assert_names(excinfo, "abcd"[position], bad)


@pytest.mark.parametrize("bad", BAD_POINTS, ids=repr)
def test_scalar_forms_reject_bad_points(bad):
    with pytest.raises(PredicateInputError) as excinfo:
        orient2d((0.0, 0.0), bad, (0.0, 1.0))
    assert excinfo.value.argument == "b"
    with pytest.raises(PredicateInputError) as excinfo:
        incircle((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), bad)
    assert excinfo.value.argument == "d"


def test_predicate_input_error_is_a_value_error():
    assert issubclass(PredicateInputError, ValueError)
