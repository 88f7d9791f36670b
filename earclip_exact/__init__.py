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
    "check_triangulation": "validator", "ValidationReport": "validator", "validate_many": "validator",
    "DefectKind": "validator",
    "EarclipError": "errors", "InputError": "errors", "InvalidPolygonError": "errors",
    "TriangulationDefectError": "errors", "InputShapeError": "errors", "InternalError": "errors",
    "OptionalDependencyError": "errors", "check_rounded": "validator",
    "RoundingReport": "validator", "insert_points": "mesh.refinement",
    "quality_report": "mesh.quality",
    "triangulate_many": "batch", "TriangulationBatch": "batch",
}

__all__ = sorted(_EXPORTS)
__version__ = "0.1.0"

if TYPE_CHECKING:  # what type checkers see (re-exported "as" themselves); at run time, lazy
    # flake8: the names are used by importers of the package, not here.
    from .api import triangulate as triangulate  # noqa: F401
    from .api import triangulate_rings as triangulate_rings  # noqa: F401
    from .batch import TriangulationBatch as TriangulationBatch  # noqa: F401
    from .batch import triangulate_many as triangulate_many  # noqa: F401
    from .earcut_compat import earcut as earcut  # noqa: F401
    from .earcut_compat import triangulate_float64 as triangulate_float64  # noqa: F401
    from .errors import EarclipError as EarclipError  # noqa: F401
    from .errors import InputError as InputError  # noqa: F401
    from .errors import InputShapeError as InputShapeError  # noqa: F401
    from .errors import InternalError as InternalError  # noqa: F401
    from .errors import InvalidPolygonError as InvalidPolygonError  # noqa: F401
    from .errors import OptionalDependencyError as OptionalDependencyError  # noqa: F401
    from .errors import TriangulationDefectError as TriangulationDefectError  # noqa: F401
    from .mesh.quality import quality_report as quality_report  # noqa: F401
    from .mesh.refinement import insert_points as insert_points  # noqa: F401
    from .mesh.refinement import refine as refine  # noqa: F401
    from .result import Triangulation as Triangulation  # noqa: F401
    from .validator import DefectKind as DefectKind  # noqa: F401
    from .validator import RoundingReport as RoundingReport  # noqa: F401
    from .validator import ValidationReport as ValidationReport  # noqa: F401
    from .validator import check_rounded as check_rounded  # noqa: F401
    from .validator import check_triangulation as check_triangulation  # noqa: F401
    from .validator import is_valid_triangulation as is_valid_triangulation  # noqa: F401
    from .validator import validate as validate  # noqa: F401
    from .batch import TriangulationBatch as TriangulationBatch  # noqa: F401
    from .batch import triangulate_many as triangulate_many  # noqa: F401
    from .validator import validate_many as validate_many  # noqa: F401


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'earclip_exact' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"earclip_exact.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return __all__
