"""The predicates' oracles (tests/oracle_predicates.py) against sympy and hand-computed signs."""
import pytest
import sympy

from oracle_predicates import exact, incircle_oracle, orient2d_oracle


@pytest.mark.parametrize("a, b, c", [
    ((0, 0), (1, 0), (0, 1)), ((0.1, 0.2), (0.3, 0.5), (0.7, 1.1)), ((0.5, 0.5), (12, 12), (24, 24)),
    ((1e-300, 3e-300), (2.5, 1e300), (-7.25, 0.125))])
def test_orient2d_oracle_agrees_with_sympy(a, b, c):
    rational = [sympy.Rational(exact(v).numerator, exact(v).denominator) for v in (*a, *b, *c)]
    ax, ay, bx, by, cx, cy = rational
    matrix = sympy.Matrix([[ax, ay, 1], [bx, by, 1], [cx, cy, 1]])
    assert orient2d_oracle(a, b, c) == sympy.sign(matrix.det())


@pytest.mark.parametrize("a, b, c, d", [
    ((0, 0), (1, 0), (0, 1), (0.5, 0.5)), ((0, 0), (1, 0), (0, 1), (1, 1)),
    ((0, 0), (1, 0), (0, 1), (2, 2)), ((0.1, 0.2), (0.9, 0.3), (0.4, 1.1), (0.5, 0.5))])
def test_incircle_oracle_agrees_with_sympy(a, b, c, d):
    rows = []
    for p in (a, b, c, d):
        x, y = (sympy.Rational(exact(v).numerator, exact(v).denominator) for v in p)
        rows.append([x, y, x * x + y * y, 1])
    assert incircle_oracle(a, b, c, d) == sympy.sign(sympy.Matrix(rows).det())


def test_oracles_match_hand_computed_signs():
    # counter-clockwise unit right triangle; its circumcircle has centre (1/2, 1/2), radius^2 1/2
    assert orient2d_oracle((0, 0), (1, 0), (0, 1)) == 1
    assert orient2d_oracle((0, 0), (0, 1), (1, 0)) == -1
    assert orient2d_oracle((0, 0), (1, 1), (3, 3)) == 0
    assert incircle_oracle((0, 0), (1, 0), (0, 1), (0.5, 0.5)) == 1  # the centre is inside
    assert incircle_oracle((0, 0), (1, 0), (0, 1), (1, 1)) == 0  # (1, 1) is on the circle
    assert incircle_oracle((0, 0), (1, 0), (0, 1), (2, 2)) == -1
    assert incircle_oracle((0, 0), (0, 1), (1, 0), (0.5, 0.5)) == -1  # clockwise reverses
