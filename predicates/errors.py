"""The one error type of the predicates package."""


class PredicateInputError(ValueError):
    """A predicate was given something that is not a pair of finite reals.

    Attributes
    ----------
    argument : str
        The name of the offending argument (``"a"``, ``"b"``, ...).
    value : object
        The value that was rejected.
    """

    def __init__(self, argument, value, reason):
        self.argument = argument
        self.value = value
        self.reason = reason
        super().__init__(f"argument {argument!r}: {reason} (got {value!r})")
