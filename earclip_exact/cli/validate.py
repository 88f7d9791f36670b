"""``earclip-exact validate POLYGON.json TRIANGLES.json [--json]``: certify or refute a triangulation.

Also on files of many polygons: a GeoJSON FeatureCollection or a JSON list of polygons, with a
triangles file holding one entry per polygon (a FeatureCollection as ``triangulate-many`` writes,
triangles as MultiPolygon geometries, or a JSON list), or one file of polygons with their
triangulations (``[{"polygon": ..., "triangles": ..., "vertices": ...}, ...]``, or features with
``triangles`` in their properties). All of them are certified in one ``validate_many`` call.

Exit 0 when the triangles tile the polygon(s) exactly, 1 when some do not, 2 when a file is
unreadable or malformed.
"""
import json
import sys
from fractions import Fraction

from ..errors import InputError
from ..fill_rules import FILL_RULES
from ..io.formats import polygon_from_json, read_json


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
                                   "GeoJSON Polygon or MultiPolygon; or a file of many polygons (a "
                                   "FeatureCollection, a JSON list); '-' reads standard input")
    p.add_argument("triangles", nargs="?",
                   help="the triangles: (m, 3) indices into the concatenated input vertices, a flat "
                        "index list, (m, 3, 2) coordinates, or the document 'earclip-exact "
                        "triangulate' writes; one entry per polygon for many; left out when the "
                        "polygon file holds the triangulations; '-' reads standard input")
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
    return load_rings_document(read_json(path), path)


def load_rings_document(document, path):
    """The polygon of a document (see load_rings)."""
    polygon = polygon_from_json(document)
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
    document = read_json(args.polygon)
    if args.triangles is None or holds_many(document):
        return run_many(args, document)
    rings = load_rings_document(document, args.polygon)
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


# ---- many polygons ------------------------------------------------------------------------------

def holds_many(document):
    """True for a FeatureCollection of other than one feature, or a JSON list of polygons."""
    if isinstance(document, dict):
        return document.get("type") == "FeatureCollection" and len(document.get("features") or []) != 1
    if isinstance(document, list) and document:
        first = document[0]
        if first is None or isinstance(first, dict):
            return True
        return (isinstance(first, list) and bool(first) and isinstance(first[0], list) and bool(first[0])
                and isinstance(first[0][0], list))  # a polygon (list of rings), not a ring
    return False


def entries_of(document, where):
    """The entries of a many-polygon document: features (as dicts) or list items."""
    if isinstance(document, dict) and document.get("type") == "FeatureCollection":
        features = document.get("features")
        if not isinstance(features, list):
            raise InputError("a FeatureCollection without a list of features", where=where)
        return features
    if isinstance(document, list):
        return document
    raise InputError("expected a FeatureCollection or a JSON list with one entry per polygon", where=where)


def polygon_of(entry, where):
    """The rings of one entry (a polygon, a Feature, a GeoJSON Polygon, {"polygon": ...}), or None."""
    if entry is None:
        return None
    if isinstance(entry, dict):
        if entry.get("type") == "Feature":
            entry = entry.get("geometry")
            if entry is None:
                return None
        elif "polygon" in entry or "rings" in entry:
            entry = entry.get("polygon", entry.get("rings"))
        if isinstance(entry, dict):
            if entry.get("type") != "Polygon" or not isinstance(entry.get("coordinates"), list):
                raise InputError(f"expected a GeoJSON Polygon, got {entry.get('type')!r}", where=where)
            return entry["coordinates"]
    if not isinstance(entry, list):
        raise InputError(f"expected a polygon (a list of rings), got {type(entry).__name__}", where=where)
    return entry


def triangulation_of(entry, where):
    """(triangles, vertices) of one entry of a triangles document, or None when it has none.

    A Feature's triangles are its ``triangles`` property (with ``vertices``) or its geometry: a
    MultiPolygon or GeometryCollection of triangles (closed rings of 4 points), as coordinates.
    """
    if entry is None:
        return None
    if isinstance(entry, dict) and entry.get("type") == "Feature":
        properties = entry.get("properties") or {}
        if "triangles" in properties:
            return triangles_from_document(properties, where)
        geometry = entry.get("geometry")
        if geometry is None:
            return None
        return triangles_of_geometry(geometry, where), None
    if isinstance(entry, dict) and entry.get("type") in ("MultiPolygon", "GeometryCollection"):
        return triangles_of_geometry(entry, where), None
    if isinstance(entry, dict) and "triangles" in entry and entry["triangles"] is None:
        return None
    return triangles_from_document(entry, where)


def triangles_of_geometry(geometry, where):
    """(m, 3, 2) corner coordinates of a MultiPolygon / GeometryCollection of triangles."""
    if geometry.get("type") == "GeometryCollection":
        polygons = [g.get("coordinates") for g in geometry.get("geometries") or [] if isinstance(g, dict)]
    elif geometry.get("type") == "MultiPolygon":
        polygons = geometry.get("coordinates") or []
    else:
        raise InputError(f"triangles as a GeoJSON {geometry.get('type')!r}; expected a MultiPolygon", where=where)
    corners = []
    for polygon in polygons:
        if not isinstance(polygon, list) or len(polygon) != 1 or not isinstance(polygon[0], list) \
                or len(polygon[0]) != 4 or polygon[0][0] != polygon[0][3]:
            raise InputError("each triangle must be a polygon of one closed ring of 4 points", where=where)
        corners.append(polygon[0][:3])
    return corners


def load_many(args, document):
    """(polygons, triangulations): one entry each per polygon; a triangulation (triangles, vertices) or None."""
    entries = entries_of(document, args.polygon)
    polygons = [polygon_of(e, f"{args.polygon}, polygon {i}") for i, e in enumerate(entries)]
    if args.triangles is None:
        triangulations = []
        for i, entry in enumerate(entries):
            where = f"{args.polygon}, polygon {i}"
            if isinstance(entry, dict) and entry.get("type") == "Feature":
                found = (entry.get("properties") or {}).get("triangles")
                triangulations.append(None if found is None else
                                      triangles_from_document(entry["properties"], where))
            elif isinstance(entry, dict) and entry.get("triangles") is not None:
                triangulations.append(triangles_from_document(entry, where))
            else:
                triangulations.append(None)
    else:
        others = entries_of(read_json(args.triangles), args.triangles)
        if len(others) != len(entries):
            raise InputError(f"{len(entries)} polygons but {len(others)} triangulations", where=args.triangles)
        triangulations = [triangulation_of(e, f"{args.triangles}, entry {i}") for i, e in enumerate(others)]
    return polygons, triangulations


def run_many(args, document):
    from ..validator.many import batch_columns, validate_many
    polygons, triangulations = load_many(args, document)
    missing = [i for i, t in enumerate(triangulations) if t is None or polygons[i] is None]
    usable = [None if i in set(missing) else p for i, p in enumerate(polygons)]
    vertices, triangles, vertex_offsets, triangle_offsets = batch_columns(usable, triangulations)
    reports = validate_many(usable, triangles, vertices, vertex_offsets, triangle_offsets,
                            allow_steiner=not args.no_steiner, fill_rule=args.fill_rule)
    checked = [r for r in reports if r is not None]
    invalid = [i for i, r in enumerate(reports) if r is not None and not r.valid]
    if args.json:
        json.dump([None if r is None else r.to_json() for r in reports], sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        valid = len(checked) - len(invalid)
        conforming = sum(r.conforming for r in checked)
        lines = [f"{len(reports)} polygons: {valid} valid ({conforming} conforming), {len(invalid)} invalid, "
                 f"{len(reports) - len(checked)} without a triangulation"]
        for i in invalid[:args.max_defects]:
            report = reports[i]
            first = (report.defects + report.t_junctions)[:1]
            lines.append(f"  polygon {i}: INVALID, " + ", ".join(f"{k}: {n}" for k, n in sorted(report.counts().items()))
                         + (f"; {first[0]}" if first else ""))
        if len(invalid) > args.max_defects:
            lines.append(f"  ... and {len(invalid) - args.max_defects} more invalid (use --json for all)")
        sys.stdout.write("\n".join(lines) + "\n")
    return 1 if invalid else 0
