"""``earclip-exact render POLYGON.json [TRIANGLES.json] -o out.svg``: draw a polygon and its triangles.

The triangles are validated first, and their defects are highlighted with a legend.
"""
from ..errors import InputError
from ..fill_rules import FILL_RULES


def add_parser(subparsers):
    p = subparsers.add_parser(
        "render", help="draw a polygon and triangles as SVG, defects highlighted",
        description="Draw the rings (and the triangles, validated exactly, with overlaps, gaps, "
                    "clockwise and zero-area triangles and T-junctions highlighted) as SVG.")
    p.add_argument("polygon", help="rings JSON or GeoJSON Polygon; '-' for stdin")
    p.add_argument("triangles", nargs="?", help="triangles JSON, any form 'validate' accepts")
    p.add_argument("-o", "--output", required=True, help="the SVG file to write ('-' for stdout)")
    p.add_argument("--width", type=int, default=800, help="picture width in pixels (default 800)")
    p.add_argument("--title", help="a caption (default: the file names)")
    p.add_argument("--fill-rule", choices=FILL_RULES,
                   help="take the rings as given and validate against the region this rule fills")
    p.set_defaults(run=run)
    return p


def run(args):
    import sys
    from .validate import load_rings, load_triangles
    from ..io.render import render_svg
    rings = load_rings(args.polygon)
    triangles, vertices = load_triangles(args.triangles) if args.triangles else (None, None)
    if args.width < 50:
        raise InputError("--width must be at least 50")
    title = args.title if args.title is not None else " + ".join(
        str(p) for p in (args.polygon, args.triangles) if p)
    text = render_svg(rings, triangles, vertices=vertices, width=args.width, title=title,
                      fill_rule=args.fill_rule)
    if args.output == "-":
        sys.stdout.write(text)
        return 0
    try:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text)
    except OSError as exc:
        raise InputError(f"cannot write the SVG ({exc.strerror or exc})", where=args.output) from None
    return 0
