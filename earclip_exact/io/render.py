"""Drawing a polygon and its triangles as SVG text, with the validator's defects highlighted.

Pure text output, no dependency. Coordinates are drawn as floats (this is a picture; nothing is
decided here). The y axis points up, as in the data. The picture is framed by the exact bounding
box of the points, so that any input the validator takes draws in full: subnormal coordinates,
or a box wider than the float range, are mapped to the picture exactly and rounded only there.
"""
from fractions import Fraction
from html import escape

import numpy as np

from ..validator.inputs import build_problem

STYLE = {  # what each defect looks like, and its legend label
    "triangle": ("#dbe9f6", "#7a9cc6", "triangle"),
    "clockwise_triangle": ("#f5a623", "#b8741a", "clockwise triangle"),
    "zero_area_triangle": ("none", "#d0021b", "zero-area triangle"),
    "overlap": ("#e0301e", "#8b0000", "overlapping triangles"),
    "outside_region": ("#8b572a", "#5a3a1a", "triangle outside the region"),
    "gap": ("none", "#e91e63", "gap (uncovered boundary piece)"),
    "excess": ("none", "#00acc1", "excess (covered twice / outside)"),
    "boundary_mismatch": ("none", "#9013fe", "boundary mismatch"),
    "t_junction": ("#2e7d32", "#1b5e20", "T-junction (input vertex inside an edge)"),
    "steiner_point": ("#1565c0", "#0d47a1", "Steiner point (not an input vertex)"),
    "ill_formed_input": ("#ff0000", "#000000", "ill-formed input witness (w not 0 or 1)"),
    "ring": ("none", "#000000", "ring (outer / hole)"),
}


def render_svg(rings, triangles=None, report=None, *, vertices=None, width=800, title=None,
               check=True, fill_rule=None):
    """Return an SVG picture of the rings and triangles, defects highlighted, with a legend.

    Parameters
    ----------
    rings : list of rings, GeoJSON mapping, or object with ``__geo_interface__``
        As for ``validate`` (outer rings solid, holes dashed).
    triangles : array_like or Triangulation, optional
        Any form ``validate`` accepts (indices, flat indices, coordinate triples, a
        ``Triangulation`` with its exact vertices and fill rule).
    report : ValidationReport, optional
        The defects to highlight. When omitted and ``check`` is true, the triangles are validated.
    vertices : array_like, optional
        The coordinates the triangle indices refer to, as for ``validate``.
    width : int
        Width of the drawing in pixels (the height follows the aspect ratio).
    title : str, optional
        A line of text drawn at the top.
    check : bool
        Validate the triangles when no report is given (default True).
    fill_rule : str, optional
        Passed to ``validate`` when validating here.

    Returns
    -------
    str
        A complete SVG document.

    Examples
    --------
    >>> svg = render_svg([[[0, 0], [2, 0], [2, 2], [0, 2]]], [[0, 1, 2]])
    >>> svg.startswith("<svg") and "gap" in svg
    True
    """
    from ..validator.validation import unpack_triangulation, validate
    triangles, vertices, fill_rule = unpack_triangulation(triangles, vertices, fill_rule)
    problem = build_problem(rings, [] if triangles is None else triangles, vertices)
    if report is None and check and triangles is not None:
        report = validate(rings, triangles, vertices, fill_rule=fill_rule)
    frame = Frame(problem, width)
    xy = frame.picture_points(problem)
    ring_paths = [(xy[ids], problem.is_outer(k)) for k, ids in enumerate(problem.rings) if len(ids)]
    tri_xy = xy[problem.triangles] if len(problem.triangles) else np.zeros((0, 3, 2))
    body, used = [], {"ring"}
    if len(tri_xy):
        used.add("triangle")
        body.append(draw_triangles(frame, tri_xy, "triangle", width=0.6))
    defects = list(report.defects) + list(report.t_junctions) if report is not None else []
    if report is not None and not any(d.kind == "steiner_point" for d in defects):
        defects += list(report.steiner_points)
    body.append(draw_rings(frame, ring_paths))
    for defect in defects:
        mark = draw_defect(frame, defect, tri_xy)
        if mark:
            body.append(mark)
            used.add(defect.kind)
    head = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{frame.width}" '
            f'height="{frame.height + legend_height(used)}" viewBox="0 0 {frame.width} '
            f'{frame.height + legend_height(used)}" font-family="sans-serif" font-size="12">',
            '<rect width="100%" height="100%" fill="white"/>']
    if title:
        head.append(f'<text x="8" y="16" font-size="14">{escape(title)}</text>')
    if report is not None:
        verdict = ("valid" + (", conforming" if report.conforming else ", not conforming")
                   if report.valid else "INVALID")
        head.append(f'<text x="{frame.width - 8}" y="16" text-anchor="end" font-size="14">'
                    f'{escape(verdict)}</text>')
    return "\n".join(head + body + [draw_legend(frame, used, defects), "</svg>"]) + "\n"


class Frame:
    """The map from data coordinates to picture coordinates (y flipped, margins kept).

    Floats are used when they are safe (the points are exact floats and the box's extent is a
    normal float far from overflow); otherwise every point is mapped with exact rationals from
    the exact bounding box, and only the picture coordinate is rounded.
    """

    margin = 24

    def __init__(self, problem, width):
        self.width = int(width)
        inner = self.width - 2 * self.margin
        xy = problem.xy.reshape(-1, 2)
        self.exact = not _floats_are_safe(problem)
        if len(xy) == 0:
            lo, hi = (0, 0), (1, 1)
        elif self.exact:
            points = [problem.exact_point(i) for i in range(len(xy))]
            lo = (min(p[0] for p in points), min(p[1] for p in points))
            hi = (max(p[0] for p in points), max(p[1] for p in points))
        else:
            lo, hi = tuple(xy.min(axis=0).tolist()), tuple(xy.max(axis=0).tolist())
        number = Fraction if self.exact else float
        span = (number(hi[0] - lo[0]), number(hi[1] - lo[1]))
        extent = max(span) if max(span) > 0 else number(1)
        self.lo, self.top = (number(lo[0]), number(lo[1])), number(hi[1])
        self.scale = number(inner) / extent
        self.height = int(round(float(span[1] * self.scale))) + 2 * self.margin + 8

    def picture_points(self, problem):
        """(N, 2) picture coordinates of every point of the problem."""
        if not self.exact:
            xy = problem.xy.reshape(-1, 2)
            return np.column_stack([self.margin + (xy[:, 0] - self.lo[0]) * self.scale,
                                    self.margin + 8 + (self.top - xy[:, 1]) * self.scale])
        return np.array([(self.x(x), self.y(y)) for x, y in map(problem.exact_point, range(len(problem.xy)))],
                        dtype=np.float64).reshape(-1, 2)

    def x(self, value):
        """The picture x of a data x (exact or float)."""
        if self.exact:
            return self.margin + float((Fraction(value) - self.lo[0]) * self.scale)
        return self.margin + (float(value) - self.lo[0]) * self.scale

    def y(self, value):
        if self.exact:
            return self.margin + 8 + float((self.top - Fraction(value)) * self.scale)
        return self.margin + 8 + (self.top - float(value)) * self.scale

    def point(self, p):
        """Text of a data point (exact or float) in picture coordinates."""
        return f"{self.x(p[0]):.2f},{self.y(p[1]):.2f}"


def picture_point(p):
    """Text of a point already in picture coordinates."""
    return f"{p[0]:.2f},{p[1]:.2f}"


_SAFE = 2.0 ** 1000  # well inside the float range, so differences and scales do not overflow


def _floats_are_safe(problem):
    """Whether float arithmetic maps every point to the picture without overflow or underflow."""
    if not problem.float_exact or len(problem.xy) == 0:
        return problem.float_exact
    xy = problem.xy.reshape(-1, 2)
    span = float((xy.max(axis=0) - xy.min(axis=0)).max()) if np.abs(xy).max() < _SAFE else float("inf")
    return span == 0 or 2.0 ** -900 < span < _SAFE


def draw_triangles(frame, tri_xy, kind, width=1.0, opacity=1.0):
    fill, stroke, _ = STYLE[kind]
    paths = " ".join("M" + " L".join(picture_point(p) for p in tri) + " Z" for tri in tri_xy)
    return (f'<path d="{paths}" fill="{fill}" fill-opacity="{opacity}" stroke="{stroke}" '
            f'stroke-width="{width}" stroke-linejoin="round"/>')


def draw_rings(frame, ring_paths):
    out = []
    for ring, outer in ring_paths:
        d = "M" + " L".join(picture_point(p) for p in ring) + " Z"
        dash = "" if outer else ' stroke-dasharray="5,3"'
        out.append(f'<path d="{d}" fill="none" stroke="#000" stroke-width="1.6"{dash}/>')
    return "\n".join(out)


def draw_defect(frame, defect, tri_xy):
    """The SVG element marking one defect, or None for kinds that have no picture."""
    kind = defect.kind
    fill, stroke, label = STYLE.get(kind, ("none", "#ff00ff", kind))
    note = f"<title>{escape(str(defect))}</title>"
    if kind in ("clockwise_triangle", "outside_region"):
        return draw_triangles(frame, tri_xy[[defect.triangle]], kind, width=1.5, opacity=0.8)[:-2] + f">{note}</path>"
    if kind == "zero_area_triangle":
        pts = " ".join(frame.point(p) for p in defect.corners)
        return (f'<polyline points="{pts}" fill="none" stroke="{stroke}" stroke-width="3">{note}</polyline>'
                + "".join(circle(frame, p, 3, stroke) for p in defect.corners))
    if kind == "overlap":
        return draw_triangles(frame, tri_xy[list(defect.triangles)], kind, width=1.2, opacity=0.45)[:-2] + f">{note}</path>"
    if kind in ("gap", "excess", "boundary_mismatch"):
        a, b = defect.start, defect.end
        return (f'<line x1="{frame.x(a[0]):.2f}" y1="{frame.y(a[1]):.2f}" x2="{frame.x(b[0]):.2f}" '
                f'y2="{frame.y(b[1]):.2f}" stroke="{stroke}" stroke-width="4" stroke-opacity="0.75" '
                f'stroke-linecap="round">{note}</line>')
    if kind == "t_junction":
        return circle(frame, defect.point, 5, fill, note)
    if kind == "steiner_point":
        x, y = frame.x(defect.point[0]), frame.y(defect.point[1])
        return f'<rect x="{x - 3:.2f}" y="{y - 3:.2f}" width="6" height="6" fill="{fill}">{note}</rect>'
    if kind == "ill_formed_input":
        x, y = frame.x(defect.witness[0]), frame.y(defect.witness[1])
        return (f'<path d="M{x - 7:.2f},{y - 7:.2f} L{x + 7:.2f},{y + 7:.2f} M{x - 7:.2f},{y + 7:.2f} '
                f'L{x + 7:.2f},{y - 7:.2f}" stroke="{fill}" stroke-width="3">{note}</path>')
    return None


def circle(frame, p, radius, color, note=""):
    return (f'<circle cx="{frame.x(p[0]):.2f}" cy="{frame.y(p[1]):.2f}" r="{radius}" fill="{color}" '
            f'fill-opacity="0.85">{note}</circle>')


def legend_height(used):
    return 20 * len(used) + 12


def draw_legend(frame, used, defects):
    counts = {}
    for d in defects:
        counts[d.kind] = counts.get(d.kind, 0) + 1
    out, y = [], frame.height + 6
    for kind in STYLE:
        if kind not in used:
            continue
        fill, stroke, label = STYLE[kind]
        swatch_fill = fill if fill != "none" else "white"
        out.append(f'<rect x="{frame.margin}" y="{y}" width="14" height="14" fill="{swatch_fill}" '
                   f'stroke="{stroke}" stroke-width="2"/>')
        suffix = f" ({counts[kind]})" if kind in counts else ""
        out.append(f'<text x="{frame.margin + 22}" y="{y + 12}">{escape(label + suffix)}</text>')
        y += 20
    return "\n".join(out)

