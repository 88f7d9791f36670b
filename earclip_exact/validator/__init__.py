"""The validator: decides exactly whether triangles tile the region of rings (``validation``, whose
docstring holds the soundness argument), with its own input reading (``inputs``), the 1-chain of
triangle edges minus the boundary (``chain``), exact geometry and witnesses (``geometry``), the
linear proof that w <= 1 (``wellformed``), the compiled proof (``compiled``, the glue of the
extension ``_vcore`` built from ``csrc/``, which includes only ``predicates/csrc/shewchuk.hpp``),
the batch form (``many``), and what rounding new vertices to float64 does to a triangulation
(``rounding``, ``check_rounded``).

May import only: ``predicates``' public API, ``earclip_exact.errors``, numpy and the standard
library. It shares no code with the triangulator, so that a bug in one cannot hide a bug in the
other (``tests/test_import_graph.py`` checks it).
"""
from .many import validate_many
from .rounding import RoundingReport, check_rounded
from .validation import (Defect, DefectKind, ValidationReport, check_triangulation, is_valid_triangulation,
                         validate)

__all__ = ["Defect", "DefectKind", "RoundingReport", "ValidationReport", "check_rounded", "check_triangulation",
           "is_valid_triangulation", "validate", "validate_many"]
