"""``earclip-exact triangulate IN.json [-o OUT.json] [--svg OUT.svg]``: triangulate a rings or GeoJSON file."""
import sys
import time

from ..errors import InputError
from ..fill_rules import FILL_RULES
from ..io.formats import polygon_from_json, read_json


EXIT_CODES = """exit codes:
  0  triangulated and written
  1  the polygon is rejected: not well formed under the strict rule (the message gives an exact
     witness point and its winding number; try --fill-rule)
  2  unusable input or usage: unreadable file, not JSON, NaN, infinity, coordinates beyond the
     float64 range, wrong shapes, an unwritable output
  3  an internal error (a bug: please report it with the input)"""


def add_parser(subparsers):
    import argparse
    p = subparsers.add_parser(
        "triangulate", help="triangulate a polygon file (earcut rings JSON or GeoJSON)",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXIT_CODES,
        description="Triangulate a polygon exactly. Writes {'vertices': [[x, y], ...], "
                    "'triangles': [[i, j, k], ...]} (and 'exact_new_vertices', 'fill_rule' for a "
                    "fill rule); the first vertices are the input vertices in input order. Progress "
                    "and timing go to standard error.")
    p.add_argument("input", help="the polygon: earcut's rings JSON (a list of rings of [x, y], ring 0 "
                                 "outer, the others holes) or a GeoJSON Polygon, MultiPolygon, Feature "
                                 "or one-feature FeatureCollection; '-' reads standard input")
    p.add_argument("-o", "--output", default="-",
                   help="where to write the triangles (default '-', standard output, JSON); the suffix "
                        "picks the format: .json .geojson .wkt .npz .obj .ply .stl .off .vtk .node/.ele/.poly")
    p.add_argument("--svg", metavar="FILE", help="also draw the result, validated, to this SVG file")
    p.add_argument("--fill-rule", choices=FILL_RULES,
                   help="take the rings as given, not re-oriented, crossings allowed, and fill the points "
                        "whose winding number the rule accepts (default: the strict rule, w in {0, 1})")
    p.add_argument("--refine", action="store_true",
                   help="flip to the constrained Delaunay triangulation (same vertices, same triangle count)")
    p.add_argument("--stats", action="store_true",
                   help="print triangle quality (angles, aspect ratios, edge length) before and after "
                        "refinement to standard error")
    p.set_defaults(run=run)
    return p


def triangulation_document(result):
    """The JSON form of a Triangulation: float vertices, index triples, exact new vertices, fill rule."""
    from ..io.meshes import json_document
    return json_document(result)


def run(args):
    from ..api import triangulate
    from ..io.meshes import mesh_writer
    write = mesh_writer(args.output)  # an unknown suffix fails before any work
    polygon = polygon_from_json(read_json(args.input))
    started = time.perf_counter()
    print(f"triangulating {_vertex_count(polygon)} vertices ...", file=sys.stderr, flush=True)
    result = triangulate(polygon, fill_rule=args.fill_rule)
    if args.stats:
        from ..mesh.quality import format_report, quality_report
        from ..mesh.refinement import refine
        refined = refine(result)
        print(format_report(quality_report(result), quality_report(refined)), file=sys.stderr)
        result = refined if args.refine else result
    elif args.refine:
        from ..mesh.refinement import refine
        result = refine(result)
    write(result)
    if args.svg:
        write_svg(args.svg, polygon, result)
    print(f"{len(result.triangles)} triangles over {len(result.vertices)} vertices "
          f"in {time.perf_counter() - started:.2f} s", file=sys.stderr)
    return 0


def _vertex_count(polygon):
    """How many vertices a rings list or GeoJSON polygon has (for the progress line)."""
    try:
        return sum(len(ring) for ring in _rings_of(polygon))
    except TypeError:
        return "?"


def write_svg(path, polygon, result):
    """Draw the rings and triangles to an SVG file."""
    from ..io.render import render_svg
    text = render_svg(polygon, result)  # validated with the exact vertices and the fill rule
    try:
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text)
    except OSError as exc:
        raise InputError(f"cannot write the SVG ({exc.strerror or exc})", where=path) from None


def _rings_of(polygon):
    """Rings of a rings list or a GeoJSON Polygon/MultiPolygon, for drawing."""
    if isinstance(polygon, dict):
        if polygon.get("type") == "MultiPolygon":
            return [ring for rings in polygon.get("coordinates", []) for ring in rings]
        return polygon.get("coordinates", [])
    return polygon
