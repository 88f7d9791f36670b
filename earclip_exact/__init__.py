"""earclip-exact: exact polygon triangulation, an exact triangulation validator, formats and a CLI.

Every geometric decision goes through the exact predicates of the ``predicates`` package. The
public names are loaded on first use. The subpackages are the rooms of the house (see
ARCHITECTURE.md): ``triangulator``, ``mesh``, ``validator``, ``io``, ``cli``, ``peers``; the top
level holds the public surface (``api``, ``result``, ``errors``).
"""
import importlib

_EXPORTS = {
    "triangulate": "api", "triangulate_rings": "api", "earcut": "api",
    "triangulate_float64": "api", "Triangulation": "result", "refine": "mesh.refinement",
    "validate": "validator", "is_valid_triangulation": "validator",
    "check_triangulation": "validator", "ValidationReport": "validator", "DefectKind": "validator",
    "EarclipError": "errors", "InputError": "errors", "InvalidPolygonError": "errors",
    "TriangulationDefectError": "errors", "InternalError": "errors", "check_rounded": "validator",
    "RoundingReport": "validator", "insert_points": "mesh.refinement",
    "quality_report": "mesh.quality",
}

__all__ = sorted(_EXPORTS)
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
