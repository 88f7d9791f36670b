"""Polygons from font glyphs, for benchmarks: DejaVu Sans (shipped with matplotlib), read with fontTools.

``glyph_polygons()`` returns ``[(name, rings)]``: one polygon per outer contour of each glyph, with
the holes that lie inside it. Quadratic (and cubic) curve pieces are flattened to ``steps``
segments each, at t = k / steps: with steps a power of two the points are exact binary fractions
of the font units. Contours are classified by the sign of their area (TrueType draws outer
contours clockwise) and each hole goes to the smallest outer contour containing its first point
(a float ray test: this is benchmark data preparation, not a geometric decision of the project).
Needs fontTools and matplotlib (for the font file); ``available()`` says whether they are there.
"""
import os


def font_path():
    """DejaVuSans.ttf from matplotlib's data folder."""
    import matplotlib
    return os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf")


def available():
    try:
        import fontTools  # noqa: F401
        return os.path.exists(font_path())
    except ImportError:
        return False


def flatten_glyph(glyph_set, name, steps=8):
    """The contours of one glyph as lists of (x, y) floats, curves flattened, closing point dropped."""
    from fontTools.pens.basePen import BasePen

    class FlattenPen(BasePen):
        def __init__(self):
            super().__init__(glyph_set)
            self.contours, self.current = [], None

        def _moveTo(self, p):
            self.current = [tuple(map(float, p))]

        def _lineTo(self, p):
            self.current.append(tuple(map(float, p)))

        def _qCurveToOne(self, p1, p2):
            (x0, y0), (x1, y1), (x2, y2) = self.current[-1], p1, p2
            for k in range(1, steps + 1):
                t = k / steps
                a, b, c = (1 - t) ** 2, 2 * t * (1 - t), t * t
                self.current.append((a * x0 + b * x1 + c * x2, a * y0 + b * y1 + c * y2))

        def _curveToOne(self, p1, p2, p3):
            (x0, y0), (x1, y1), (x2, y2), (x3, y3) = self.current[-1], p1, p2, p3
            for k in range(1, steps + 1):
                t = k / steps
                a, b, c, d = (1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3
                self.current.append((a * x0 + b * x1 + c * x2 + d * x3, a * y0 + b * y1 + c * y2 + d * y3))

        def _closePath(self):
            self._endPath()

        def _endPath(self):
            ring = self.current or []
            if len(ring) > 1 and ring[0] == ring[-1]:
                ring = ring[:-1]
            if len(ring) >= 3:
                self.contours.append(ring)
            self.current = None

    pen = FlattenPen()
    glyph_set[name].draw(pen)
    return pen.contours


def signed_area(ring):
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1])) / 2


def inside(point, ring):
    """Even-odd ray test in floats (data preparation only)."""
    x, y = point
    hit = False
    for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            hit = not hit
    return hit


def glyph_polygons(limit=None, steps=8):
    """[(name, rings)] for the glyphs of DejaVu Sans mapped by its character map (sorted by code)."""
    from fontTools.ttLib import TTFont
    font = TTFont(font_path())
    glyph_set = font.getGlyphSet()
    names = []
    for code, name in sorted(font.getBestCmap().items()):
        if name not in names:
            names.append(name)
    out = []
    for name in names[:limit]:
        contours = flatten_glyph(glyph_set, name, steps)
        outers = [c for c in contours if signed_area(c) < 0]
        holes = [c for c in contours if signed_area(c) > 0]
        if not outers:  # a font drawn the other way round
            outers, holes = holes, outers
        groups = [[outer] for outer in outers]
        for hole in holes:
            owners = [k for k, outer in enumerate(outers) if inside(hole[0], outer)]
            if owners:
                groups[min(owners, key=lambda k: abs(signed_area(outers[k])))].append(hole)
        for k, rings in enumerate(groups):
            out.append((f"{name}#{k}", [[list(p) for p in ring] for ring in rings]))
    return out
