"""``earclip-exact triangulate IN.json [-o OUT.json] [--svg OUT.svg]``: triangulate a rings or GeoJSON file."""
import sys
import time

from ..errors import InputError
from ..fill_rules import FILL_RULES
from ..io.formats import polygon_from_json, read_json, write_json


def add_parser(subparsers):
    p = subparsers.add_parser(
        "triangulate", help="triangulate a polygon file (earcut rings JSON or GeoJSON)",
        description="Triangulate a polygon exactly. Writes {'vertices': [[x, y], ...], "
                    "'triangles': [[i, j, k], ...]}; exit 1 if the polygon is rejected.")
    p.add_argument("input", help="rings JSON (list of rings of [x, y]) or GeoJSON; '-' for stdin")
    p.add_argument("-o", "--output", default="-", help="where to write the triangles (default stdout)")
    p.add_argument("--svg", help="also draw the result to this SVG file")
    p.add_argument("--fill-rule", choices=FILL_RULES,
                   help="take the rings as given and fill by this rule (crossings allowed)")
    p.add_argument("--refine", action="store_true", help="flip to the constrained Delaunay triangulation")
    p.add_argument("--stats", action="store_true",
                   help="print triangle quality (angles, aspect ratios) before and after refinement")
    p.set_defaults(run=run)
    return p


def triangulation_document(result):
    """The JSON form of a Triangulation: float vertices, index triples, exact new vertices."""
    document = {"vertices": result.vertices.tolist(), "triangles": result.triangles.tolist()}
    if len(result.vertices) > result.n_input:
        document["exact_new_vertices"] = [
            [str(x), str(y)] for x, y in result.exact_vertices[result.n_input:]]
    return document


def run(args):
    from ..api import triangulate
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
    write_json(args.output, triangulation_document(result))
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
    triangles = [[tuple(result.vertices[i]) for i in tri] for tri in result.triangles.tolist()]
    text = render_svg(_rings_of(polygon), triangles)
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
