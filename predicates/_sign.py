"""The three-valued result every predicate returns."""
from enum import IntEnum


class Sign(IntEnum):
    """Sign of an exact determinant: NEGATIVE = -1, ZERO = 0, POSITIVE = +1."""

    NEGATIVE = -1
    ZERO = 0
    POSITIVE = 1


NEGATIVE = Sign.NEGATIVE
ZERO = Sign.ZERO
POSITIVE = Sign.POSITIVE
SIGNS = (ZERO, POSITIVE, NEGATIVE)  # indexed by an int in {-1, 0, 1}
