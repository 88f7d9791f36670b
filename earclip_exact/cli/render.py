"""``earclip-exact render POLYGON.json [TRIANGLES.json] -o out.svg``: draw a polygon and its triangles.

The triangles are validated first, and their defects are highlighted with a legend.
"""
from ..errors import InputError
from ..fill_rules import FILL_RULES


EXIT_CODES = """exit codes:
  0  the picture was written (whether the triangles are valid or not: the picture says)
  2  unusable input or usage: unreadable file, not JSON, NaN, infinity, coordinates beyond the
     float64 range, indices out of range, a width below 50, an unwritable output
  3  an internal error (a bug: please report it with the input)"""


def add_parser(subparsers):
    import argparse
    p = subparsers.add_parser(
        "render", help="draw a polygon and triangles as SVG, defects highlighted",
        formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXIT_CODES,
        description="Draw the rings (outer rings solid, holes dashed) and the triangles, validated "
                    "exactly, with overlaps, gaps, clockwise and zero-area triangles, T-junctions "
                    "and Steiner points highlighted and counted in a legend, as SVG.")
    p.add_argument("polygon", help="the polygon: earcut's rings JSON or a GeoJSON Polygon or "
                                   "MultiPolygon; '-' reads standard input")
    p.add_argument("triangles", nargs="?", help="the triangles, in any form 'validate' accepts "
                                                "(omit it to draw the rings alone)")
    p.add_argument("-o", "--output", required=True, help="the SVG file to write ('-' for standard output)")
    p.add_argument("--width", type=int, default=800, help="picture width in pixels, at least 50 (default 800)")
    p.add_argument("--title", help="a caption drawn at the top (default: the file names)")
    p.add_argument("--fill-rule", choices=FILL_RULES,
                   help="validate against the region this rule fills, the rings taken as given "
                        "(default: the triangles file's 'fill_rule', else the strict rule)")
    p.set_defaults(run=run)
    return p


def run(args):
    import sys
    from .validate import load_rings, load_triangles
    from ..io.render import render_svg
    rings = load_rings(args.polygon)
    triangles, vertices, rule = load_triangles(args.triangles) if args.triangles else (None, None, None)
    if args.width < 50:
        raise InputError("--width must be at least 50")
    title = args.title if args.title is not None else " + ".join(
        str(p) for p in (args.polygon, args.triangles) if p)
    text = render_svg(rings, triangles, vertices=vertices, width=args.width, title=title,
                      fill_rule=args.fill_rule or rule)
    if args.output == "-":
        sys.stdout.write(text)
        return 0
    try:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    except OSError as exc:
        raise InputError(f"cannot write the SVG ({exc.strerror or exc})", where=args.output) from None
    return 0
