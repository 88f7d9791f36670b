"""The error types of earclip_exact: one base class, narrow subclasses carrying structured data."""
from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction
from typing import Any

from predicates import to_float


class EarclipError(Exception):
    """Base class of every error earclip_exact raises on purpose."""


class InputError(EarclipError, ValueError):
    """The input is unusable: not numbers, NaN or infinity, a wrong shape, an unknown option.

    Attributes
    ----------
    where : str
        What part of the input is wrong, e.g. ``"ring 1, vertex 3"``.
    """

    where: str | None

    def __init__(self, message: str, where: str | None = None) -> None:
        self.where = where
        self._message = message
        super().__init__(f"{where}: {message}" if where else message)

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:  # errors cross processes (Dask) intact
        return self.__class__, (self._message, self.where)


class InputShapeError(InputError, TypeError):
    """An argument of the wrong shape or kind where a drop-in's original raises TypeError.

    mapbox_earcut refuses vertices that are not an (n, 2) array with a TypeError; code written for
    it keeps working, and code that catches InputError (a ValueError) does too.
    """


class OptionalDependencyError(EarclipError, ImportError):
    """A feature needs an optional package that is not installed; the message says what to install."""


class InvalidPolygonError(EarclipError, ValueError):
    """The rings are readable but do not define a region under the strict rule (w in {0, 1}).

    Attributes
    ----------
    witness : tuple of fractions.Fraction
        An exact point, on no edge of any ring, whose winding number is outside {0, 1}.
    winding : int
        The winding number of the oriented rings at ``witness``.
    rings : tuple of int
        Indices (in input order) of the rings whose edges cause it.
    edges : tuple of (int, int)
        ``(ring, edge)`` pairs, edge ``j`` of a ring running from its vertex ``j`` to ``j + 1``.
    reason : str
        A short statement of the cause ("edges cross", "hole outside the outer ring", ...).
    """

    reason: str
    witness: tuple[Fraction, Fraction]
    winding: int
    rings: tuple[int, ...]
    edges: tuple[tuple[int, int], ...]

    def __init__(self, reason: str, witness: tuple[Fraction, Fraction], winding: int,
                 rings: Iterable[int] = (), edges: Iterable[tuple[int, int]] = ()) -> None:
        self.reason = reason
        self.witness = witness
        self.winding = winding
        self.rings = tuple(rings)
        self.edges = tuple(edges)
        wx, wy = witness
        super().__init__(
            f"not a well-formed polygon: {reason}; winding number {winding} at the point "
            f"({wx}, {wy}) (~({to_float(wx):.17g}, {to_float(wy):.17g}))"
            + (f"; rings {list(self.rings)}" if self.rings else "")
            + (f"; edges (ring, edge) {list(self.edges)[:6]}" if self.edges else ""))

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        return self.__class__, (self.reason, self.witness, self.winding, self.rings, self.edges)


class TriangulationDefectError(EarclipError, ValueError):
    """Raised by ``check_triangulation`` on the first defect of a triangulation.

    Attributes
    ----------
    defect : object
        The defect found (a ``validate.Defect``).
    """

    defect: Any

    def __init__(self, defect: Any) -> None:
        self.defect = defect
        super().__init__(str(defect))

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        return self.__class__, (self.defect,)


class InternalError(AssertionError):
    """A bug in earclip_exact: a check that a proof says cannot fail, failed (never the input's fault).

    Not an ``EarclipError``: no input is supposed to cause it. Raised by the compiled core's glue,
    the fill-rule builder and the witness search; the public call that was running attaches its
    input on the way out (``attach_input``), so that ``reproduce()`` repeats it exactly.

    Attributes
    ----------
    stage : str
        Where it failed: ``"core"``, ``"fill rule"``, ``"witness search"``, ...
    where : tuple of int
        Point ids (or counts) that the failing check names.
    points : list of tuple
        The exact points handed to that stage.
    loops : list of list of int
        The loops of point ids handed to that stage.
    call : str or None
        The public function that was running (``"triangulate"``), once attached.
    input : dict or None
        Its arguments, with the rings as lists of exact ``(x, y)`` as read, once attached.
    """

    def __init__(self, message: str, stage: str = "core", where: Iterable[int] = (),
                 points: list[Any] | None = None, loops: list[list[int]] | None = None) -> None:
        self.stage = stage
        self.where = tuple(where)
        self.points = points
        self.loops = loops
        self.detail = message
        self.call: str | None = None
        self.input: dict[str, Any] | None = None
        super().__init__(f"internal error in the {stage} (a bug, please report it with the input): "
                         f"{message}" + (f"; at {list(self.where)}" if self.where else ""))

    def attach_input(self, call: str, **arguments: Any) -> "InternalError":
        """Record the public call and its arguments (the first caller to attach wins)."""
        if self.input is None:
            self.call = call
            self.input = arguments
            self.args = (f"{self.args[0]}; the input: {self.reproduce()}",)
        return self

    def reproduce(self) -> str | None:
        """A Python expression that repeats the failing call, e.g. ``triangulate([[(0, 0), ...]])``.

        Examples
        --------
        >>> e = InternalError("no ear in a ring of 4 nodes", "clip")
        >>> e.attach_input("triangulate", rings=[[(0, 0), (1, 0), (0, 1)]], fill_rule=None).reproduce()
        'triangulate([[(0, 0), (1, 0), (0, 1)]], fill_rule=None)'
        """
        if self.input is None:
            return None
        arguments = dict(self.input)
        rings = arguments.pop("rings", None)
        parts = ([repr(rings)] if rings is not None else []) + [f"{k}={v!r}" for k, v in arguments.items()]
        return f"{self.call}({', '.join(parts)})"
