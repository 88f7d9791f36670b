"""The fill rules: which winding numbers w the region of a set of rings contains.

One definition for the triangulator, the validator and the command line. It decides nothing
geometric (w is computed exactly elsewhere), so the validator may share it.
"""
from __future__ import annotations

from typing import Callable

from .errors import InputError

FILL_RULES = ("evenodd", "nonzero", "positive", "negative", "abs_geq_two")

_FILLS: dict[str, Callable[[int], bool]] = {
    "evenodd": lambda w: w % 2 == 1,
    "nonzero": lambda w: w != 0,
    "positive": lambda w: w > 0,
    "negative": lambda w: w < 0,
    "abs_geq_two": lambda w: w >= 2 or w <= -2,
}


def check_fill_rule(fill_rule: object, *, allow_none: bool = False) -> str | None:
    """Return `fill_rule` when it names a rule (or is None and `allow_none`); else raise InputError.

    Examples
    --------
    >>> check_fill_rule("evenodd")
    'evenodd'
    >>> check_fill_rule("odd")
    Traceback (most recent call last):
    ...
    earclip_exact.errors.InputError: fill_rule: unknown fill rule 'odd'; expected ...
    """
    if fill_rule is None and allow_none:
        return None
    if not isinstance(fill_rule, str) or fill_rule not in _FILLS:
        expected = ("None or one of " if allow_none else "one of ") + ", ".join(FILL_RULES)
        raise InputError(f"unknown fill rule {fill_rule!r}; expected {expected}", "fill_rule")
    return fill_rule


def is_filled(w: int, fill_rule: str) -> bool:
    """True when winding number w belongs to the region under `fill_rule`.

    Examples
    --------
    >>> [is_filled(w, "abs_geq_two") for w in (-2, -1, 0, 1, 2)]
    [True, False, False, False, True]
    >>> [is_filled(w, "evenodd") for w in (-1, 0, 1, 2, 3)]
    [True, False, True, False, True]
    """
    return _FILLS[str(check_fill_rule(fill_rule))](w)


def filling(fill_rule: str) -> "Callable[[int], bool]":
    """The rule as a function of w (checked once, for loops over many windings)."""
    return _FILLS[str(check_fill_rule(fill_rule))]
