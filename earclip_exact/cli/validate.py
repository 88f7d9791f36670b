"""``earclip-exact validate POLYGON.json TRIANGLES.json [--json]``: certify or refute a triangulation.

Exit 0 when the triangles tile the polygon exactly, 1 when they do not, 2 when a file is
unreadable or malformed.
"""
import json
import sys
from fractions import Fraction

from ..errors import InputError
from ..io.formats import polygon_from_json, read_json

FILL_RULES = ("evenodd", "nonzero", "positive", "negative", "abs_geq_two")


EXIT_CODES = """exit codes:
  0  valid: the triangles tile the region exactly (the report says whether they also conform)
  1  invalid: the report lists the defects (overlaps, gaps, clockwise triangles, ill-formed input...)
  2  unusable input or usage: unreadable file, not JSON, NaN, infinity, coordinates beyond the
     float64 range, indices out of range or not integers
  3  an internal error (a bug: please report it with the input)"""


def add_parser(subparsers):
    import argparse
    p = subparsers.add_parser(
        "validate", help="decide exactly whether triangles tile a polygon",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXIT_CODES,
        description="Exactly validate a triangulation: every triangle counter-clockwise, no "
                    "overlap, no gap, nothing outside the region; conforming when there is also no "
                    "T-junction and every input vertex on the boundary is a corner.")
    p.add_argument("polygon", help="the polygon: earcut's rings JSON (a list of rings of [x, y]) or a "
                                   "GeoJSON Polygon or MultiPolygon; '-' reads standard input")
    p.add_argument("triangles", help="the triangles: (m, 3) indices into the concatenated input "
                                     "vertices, a flat index list, (m, 3, 2) coordinates, or the "
                                     "document 'earclip-exact triangulate' writes; '-' reads standard input")
    p.add_argument("--json", action="store_true",
                   help="print the full report as JSON (exact numbers as strings) instead of text")
    p.add_argument("--no-steiner", action="store_true",
                   help="count triangle corners that are not input vertices as defects")
    p.add_argument("--max-defects", type=non_negative_int, default=20, metavar="N",
                   help="how many defects to list in the text report (default 20; 0 lists none)")
    p.add_argument("--fill-rule", choices=FILL_RULES,
                   help="take the rings as given and validate against the region this rule fills "
                        "(default: the triangles file's 'fill_rule', else the strict rule)")
    p.set_defaults(run=run)
    return p


def non_negative_int(text):
    """argparse type: an integer of at least 0."""
    import argparse
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be at least 0, got {value}")
    return value


def load_rings(path):
    """The polygon of a file as the validator takes it: earcut rings, or a GeoJSON Polygon or MultiPolygon."""
    polygon = polygon_from_json(read_json(path))
    if isinstance(polygon, dict) and not isinstance(polygon.get("coordinates"), list):
        raise InputError(f"GeoJSON {polygon.get('type')} without a list of coordinates", where=str(path))
    return polygon


def load_triangles(path):
    """(triangles, vertices, fill rule) from a triangles file; None for what the file does not give."""
    document = read_json(path)
    rule = document.get("fill_rule") if isinstance(document, dict) else None
    if rule is not None and rule not in FILL_RULES:
        raise InputError(f"unknown 'fill_rule' {rule!r}; expected one of {', '.join(FILL_RULES)}",
                         where=str(path))
    return triangles_from_document(document, str(path)) + (rule,)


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
    triangles, vertices, rule = load_triangles(args.triangles)
    report = validate(rings, triangles, vertices, allow_steiner=not args.no_steiner,
                      fill_rule=args.fill_rule or rule)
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
