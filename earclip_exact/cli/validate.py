"""``earclip-exact validate POLYGON.json TRIANGLES.json [--json]``: certify or refute a triangulation.

Exit 0 when the triangles tile the polygon exactly, 1 when they do not, 2 when a file is
unreadable or malformed.
"""
import json
import sys
from fractions import Fraction

from ..errors import InputError
from ..fill_rules import FILL_RULES
from ..io.formats import polygon_from_json, read_json


def add_parser(subparsers):
    p = subparsers.add_parser(
        "validate", help="decide exactly whether triangles tile a polygon",
        description="Exactly validate a triangulation. POLYGON.json: earcut rings (list of rings of "
                    "[x, y]) or a GeoJSON Polygon. TRIANGLES.json: (m, 3) indices into the "
                    "concatenated input vertices, a flat index list, (m, 3, 2) coordinates, or "
                    "{'vertices': ..., 'triangles': ...} as written by 'earclip-exact triangulate'. "
                    "Exit 0 valid, 1 invalid, 2 unreadable input.")
    p.add_argument("polygon", help="rings JSON or GeoJSON Polygon; '-' for stdin")
    p.add_argument("triangles", help="triangles JSON; '-' for stdin")
    p.add_argument("--json", action="store_true", help="print the full report as JSON")
    p.add_argument("--no-steiner", action="store_true",
                   help="count triangle corners that are not input vertices as defects")
    p.add_argument("--max-defects", type=int, default=20, help="how many defects to list (default 20)")
    p.add_argument("--fill-rule", choices=FILL_RULES,
                   help="take the rings as given and validate against the region this rule fills")
    p.set_defaults(run=run)
    return p


def load_rings(path):
    """The rings of a polygon file: earcut rings or a GeoJSON Polygon (one polygon only)."""
    polygon = polygon_from_json(read_json(path))
    if isinstance(polygon, dict):
        if polygon.get("type") != "Polygon":
            raise InputError("validate takes one polygon; got a GeoJSON MultiPolygon", where=str(path))
        polygon = polygon.get("coordinates")
        if not isinstance(polygon, list):
            raise InputError("GeoJSON Polygon without a list of coordinates", where=str(path))
    return polygon


def load_triangles(path):
    """(triangles, vertices) from a triangles file; vertices is None unless the file gives them."""
    document = read_json(path)
    return triangles_from_document(document, str(path))


def triangles_from_document(document, where="triangles"):
    """(triangles, vertices) from a JSON document in any accepted form (see the command's help)."""
    if isinstance(document, list):
        return document, None
    if isinstance(document, dict) and "triangles" in document:
        vertices = document.get("vertices")
        exact_new = document.get("exact_new_vertices")
        if vertices is not None and exact_new:
            vertices = merge_exact_vertices(vertices, exact_new, where)
        return document["triangles"], vertices
    raise InputError("expected a list of triangles or an object with 'triangles'", where=where)


def merge_exact_vertices(vertices, exact_new, where):
    """Replace the last rows of `vertices` by their exact values, given as ``["p/q", "r/s"]``."""
    if not isinstance(vertices, list) or len(exact_new) > len(vertices):
        raise InputError("'exact_new_vertices' is longer than 'vertices'", where=where)
    try:
        exact = [(Fraction(x), Fraction(y)) for x, y in exact_new]
    except (TypeError, ValueError, ZeroDivisionError):
        raise InputError("'exact_new_vertices' must be pairs of numbers written as strings", where=where) from None
    return vertices[:len(vertices) - len(exact)] + exact


def run(args):
    from ..validator.validation import validate
    rings = load_rings(args.polygon)
    triangles, vertices = load_triangles(args.triangles)
    report = validate(rings, triangles, vertices, allow_steiner=not args.no_steiner, fill_rule=args.fill_rule)
    if args.json:
        json.dump(report.to_json(), sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        sys.stdout.write(format_report(report, args.max_defects))
    return 0 if report.valid else 1


def format_report(report, max_defects=20):
    """A short human report: the verdict, counts per kind, then the first defects, one a line."""
    verdict = "VALID" if report.valid else "INVALID"
    if report.valid:
        verdict += ", conforming" if report.conforming else ", not conforming"
    lines = [f"{verdict}: {report.n_triangles} triangles; area deviation {report.area_deviation}"
             + (f" (~{float(report.area_deviation):.6g})" if report.area_deviation.denominator != 1 else "")]
    counts = report.counts()
    if counts:
        lines.append("  " + ", ".join(f"{kind}: {n}" for kind, n in sorted(counts.items())))
    listed = report.defects + report.t_junctions
    for defect in listed[:max_defects]:
        lines.append(f"  - {defect}")
    if len(listed) > max_defects:
        lines.append(f"  ... and {len(listed) - max_defects} more (use --json for all)")
    if report.boundary_corners_missing and not report.t_junctions:
        lines.append(f"  input vertices on the boundary that are no corner: {report.boundary_corners_missing[:10]}")
    return "\n".join(lines) + "\n"
