"""``earclip-exact demo``: the predicates and the triangulator at work on embedded examples."""
import json
import math
from importlib import resources

from predicates import orient2d


EXIT_CODES = """exit codes:
  0  the demo ran and its triangulation is valid and conforming
  1  the validator rejected the demo's triangulation (a bug: please report it)
  2  the SVG file cannot be written"""


def add_parser(subparsers):
    import argparse
    p = subparsers.add_parser("demo", help="show exact predicates and an exact triangulation",
                              formatter_class=argparse.RawDescriptionHelpFormatter, epilog=EXIT_CODES,
                              description="Compare a naive float orientation test with the exact "
                                          "one, then triangulate, validate and draw an embedded "
                                          "polygon with holes and degeneracies.")
    p.add_argument("-o", "--svg", default="earclip-demo.svg", metavar="FILE",
                   help="where to draw the result (default earclip-demo.svg in the current directory)")
    p.set_defaults(run=run)
    return p


def naive_orient(a, b, c):
    """The textbook float determinant, rounding included: what the exact predicate replaces."""
    det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (det > 0) - (det < 0)


def kettner_disagreements(size=256):
    """Kettner et al.'s grid near the line through (12, 12), (24, 24): wrong naive signs, exact counts."""
    q, r = (12.0, 12.0), (24.0, 24.0)
    xs = [0.5]
    for _ in range(size - 1):
        xs.append(math.nextafter(xs[-1], 1.0))
    wrong = 0
    counts = {-1: 0, 0: 0, 1: 0}
    for x in xs:
        for y in xs:
            exact = int(orient2d((x, y), q, r))
            counts[exact] += 1
            wrong += naive_orient((x, y), q, r) != exact
    return wrong, counts


def load_demo_polygon():
    text = resources.files("earclip_exact").joinpath("data/demo.json").read_text(encoding="utf-8")
    return json.loads(text)


def run(args):
    from ..api import triangulate
    from .triangulate import write_svg
    from ..validator.validation import validate
    wrong, counts = kettner_disagreements()
    print("1. orient2d on Kettner's 256 x 256 grid of floats next to the line through "
          "(12, 12) and (24, 24):")
    print(f"   exact signs: {counts[-1]} clockwise, {counts[0]} collinear, {counts[1]} counter-clockwise")
    print(f"   a naive float determinant gets {wrong} of the {256 * 256} signs wrong")
    demo = load_demo_polygon()
    rings = demo["rings"]
    print(f"2. {demo['description']}")
    result = triangulate(rings)
    report = validate(rings, result.triangles)
    used = len({i for tri in result.triangles.tolist() for i in tri})
    print(f"   {len(rings)} rings, {sum(map(len, rings))} input vertices: {len(result.triangles)} "
          f"triangles over {used} distinct corners")
    print(f"   validator: valid={report.valid}, conforming={report.conforming}, "
          f"area deviation={report.area_deviation}")
    write_svg(args.svg, rings, result)
    print(f"   drawn to {args.svg}")
    return 0 if report.valid and report.conforming else 1

