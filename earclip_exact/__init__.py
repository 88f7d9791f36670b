"""earclip-exact: exact polygon triangulation, an exact triangulation validator, formats and a CLI.

Every geometric decision goes through the exact predicates of the ``predicates`` package.
Public names other than ``validate`` and ``refine`` are loaded on first use.
"""
import importlib

_EXPORTS = {
    "triangulate": "api", "triangulate_rings": "api", "earcut": "api",
    "triangulate_float64": "api", "Triangulation": "result", "refine": "refine",
    "validate": "validate", "is_valid_triangulation": "validate",
    "check_triangulation": "validate", "ValidationReport": "validate",
    "EarclipError": "errors", "InputError": "errors", "InvalidPolygonError": "errors",
    "TriangulationDefectError": "errors", "check_rounded": "fillrule", "RoundingReport": "fillrule",
    "insert_points": "refine", "quality_report": "quality",
}

__all__ = sorted(_EXPORTS)

# These two share their module's name: bind the functions now, or importing the submodule first
# (``from earclip_exact.validate import ...``) would leave the module under the package's name.
from .refine import refine  # noqa: E402
from .validate import validate  # noqa: E402
__version__ = "0.1.0"


def __getattr__(name):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'earclip_exact' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"earclip_exact.{module}"), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
