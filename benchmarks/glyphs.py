"""Every glyph of a TrueType font as polygons: one polygon per outer contour, with its holes.

Curves are flattened at t = k/4 (quadratic) or k/8 (cubic), which keeps integer font units on a
grid of 1/16 (1/512 for cubics), so every coordinate is an exact float64. TrueType draws outer
contours clockwise and holes counter-clockwise; each hole goes to the smallest outer contour that
contains its first vertex (decided by shapely, which is only the benchmark's bookkeeping).
"""
import os

DEBIAN_FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


def default_font():
    """DejaVuSans.ttf from Debian's fonts-dejavu-core, else the copy matplotlib ships, else None."""
    if os.path.exists(DEBIAN_FONT):
        return DEBIAN_FONT
    try:
        import matplotlib
        path = os.path.join(os.path.dirname(matplotlib.__file__), "mpl-data", "fonts", "ttf",
                            "DejaVuSans.ttf")
        return path if os.path.exists(path) else None
    except ImportError:
        return None


def glyph_contours(path):
    """{glyph name: [contour, ...]}, each contour a list of (x, y) floats (not closed)."""
    from fontTools.pens.basePen import BasePen
    from fontTools.ttLib import TTFont

    class FlatteningPen(BasePen):
        def __init__(self, glyph_set):
            super().__init__(glyph_set)
            self.contours, self.current = [], []

        def _moveTo(self, p):
            self.current = [(float(p[0]), float(p[1]))]

        def _lineTo(self, p):
            self.current.append((float(p[0]), float(p[1])))

        def _qCurveToOne(self, p1, p2):
            p0 = self.current[-1]
            for k in range(1, 5):
                t = k / 4
                a, b, c = (1 - t) ** 2, 2 * t * (1 - t), t * t
                self.current.append((a * p0[0] + b * p1[0] + c * p2[0],
                                     a * p0[1] + b * p1[1] + c * p2[1]))

        def _curveToOne(self, p1, p2, p3):
            p0 = self.current[-1]
            for k in range(1, 9):
                t = k / 8
                a, b, c, d = (1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3
                self.current.append((a * p0[0] + b * p1[0] + c * p2[0] + d * p3[0],
                                     a * p0[1] + b * p1[1] + c * p2[1] + d * p3[1]))

        def _closePath(self):
            if len(self.current) >= 3:
                self.contours.append(self.current)
            self.current = []

        _endPath = _closePath

    font = TTFont(path)
    glyph_set = font.getGlyphSet()
    out = {}
    for name in font.getGlyphOrder():
        pen = FlatteningPen(glyph_set)
        glyph_set[name].draw(pen)
        if pen.contours:
            out[name] = pen.contours
    return out


def signed_area2(ring):
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]))


def glyph_polygons(path):
    """The font's glyphs as a list of polygons (lists of rings: outer first, then its holes)."""
    import shapely
    polygons = []
    for contours in glyph_contours(path).values():
        outers = [c for c in contours if signed_area2(c) < 0]
        holes = [c for c in contours if signed_area2(c) > 0]
        shapes = [shapely.Polygon(c) for c in outers]
        groups = [[c] for c in outers]
        for hole in holes:
            point = shapely.Point(hole[0])
            inside = [k for k, s in enumerate(shapes) if s.covers(point)]
            if inside:
                k = min(inside, key=lambda k: shapes[k].area)
                groups[k].append(hole)
            else:
                groups.append([hole])  # a hole in no outer contour: its own polygon
        polygons.extend(groups)
    return polygons
