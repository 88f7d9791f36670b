"""earclip-exact: exact polygon triangulation, an exact triangulation validator, formats and a CLI.

Every geometric decision goes through the exact predicates of the ``predicates`` package. The
public names are loaded on first use. The subpackages are the rooms of the house (see
ARCHITECTURE.md): ``triangulator``, ``mesh``, ``validator``, ``io``, ``cli``, ``peers``; the top
level holds the public surface (``api``, ``result``, ``errors``).
"""
import importlib
from typing import TYPE_CHECKING, Any

_EXPORTS = {
    "triangulate": "api", "triangulate_rings": "api", "earcut": "earcut_compat",
    "triangulate_float64": "earcut_compat", "Triangulation": "result", "refine": "mesh.refinement",
    "validate": "validator", "is_valid_triangulation": "validator",
    "check_triangulation": "validator", "ValidationReport": "validator",
    "EarclipError": "errors", "InputError": "errors", "InvalidPolygonError": "errors",
    "TriangulationDefectError": "errors", "check_rounded": "triangulator.fillrule",
    "RoundingReport": "triangulator.fillrule", "insert_points": "mesh.refinement",
    "quality_report": "mesh.quality",
}

__all__ = sorted(_EXPORTS)

if TYPE_CHECKING:  # what type checkers see (re-exported "as" themselves); at run time, lazy
    from .api import triangulate as triangulate, triangulate_rings as triangulate_rings
    from .earcut_compat import earcut as earcut, triangulate_float64 as triangulate_float64
    from .errors import EarclipError as EarclipError, InputError as InputError
    from .errors import InvalidPolygonError as InvalidPolygonError
    from .errors import TriangulationDefectError as TriangulationDefectError
    from .mesh.quality import quality_report as quality_report
    from .mesh.refinement import insert_points as insert_points, refine as refine
    from .result import Triangulation as Triangulation
    from .triangulator.fillrule import RoundingReport as RoundingReport, check_rounded as check_rounded
    from .validator import ValidationReport as ValidationReport, validate as validate
    from .validator import check_triangulation as check_triangulation
    from .validator import is_valid_triangulation as is_valid_triangulation


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'earclip_exact' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"earclip_exact.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return __all__
