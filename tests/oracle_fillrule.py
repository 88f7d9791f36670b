"""An exact oracle for fill-rule triangulations, independent of earclip_exact (its own tests are in
tests/test_fillrule_oracle.py).

The oracle cuts the plane into vertical slabs at every x where something happens (an endpoint, or
a crossing found by testing all pairs), so that inside a slab the edges are ordered bottom to
top. Walking up a slab, w (the rings' winding number) steps +1 across an edge running towards +x
and -1 across one running towards -x; the triangles' coverage count steps the same way across
their (counter-clockwise) edges. The triangles tile the region exactly when, in every trapezoid of
positive height, the coverage is 1 where the rule holds and 0 elsewhere. Everything is Fraction.
"""
from fractions import Fraction

import numpy as np

RULES = ("evenodd", "nonzero", "positive", "negative", "abs_geq_two")


def rule_holds(w, rule):
    return {"evenodd": w % 2 == 1, "nonzero": w != 0, "positive": w > 0, "negative": w < 0,
            "abs_geq_two": abs(w) >= 2}[rule]


def ring_edges(rings):
    """Directed edges ((x, y), (x, y)) of the rings as given, as Fractions (zero-length ones dropped)."""
    edges = []
    for ring in rings:
        pts = [(Fraction(p[0]), Fraction(p[1])) for p in ring]
        for k in range(len(pts)):
            a, b = pts[k], pts[(k + 1) % len(pts)]
            if a != b:
                edges.append((a, b))
    return edges


def triangle_edges(coords):
    return [(t[k], t[(k + 1) % 3]) for t in coords for k in range(3)]


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def winding(p, edges):
    """Exact winding number of the edges at p, or None when p lies on an edge."""
    w = 0
    px, py = p
    for a, b in edges:
        if py < a[1] and py < b[1] or py > a[1] and py > b[1]:
            continue
        c = cross(a, b, p)
        if c == 0 and min(a[0], b[0]) <= px <= max(a[0], b[0]):
            return None
        if a[1] <= py < b[1] and c > 0:
            w += 1
        elif b[1] <= py < a[1] and c < 0:
            w -= 1
    return w


def crossing_xs(edges):
    """The x of every proper crossing between two edges (all pairs, float boxes only as a filter)."""
    if len(edges) < 2:
        return set()
    box = np.array([[float(min(a[0], b[0])), float(max(a[0], b[0])),
                     float(min(a[1], b[1])), float(max(a[1], b[1]))] for a, b in edges])
    xs = set()
    for i in range(len(edges) - 1):
        rest = box[i + 1:]
        near = np.flatnonzero((rest[:, 0] <= box[i, 1]) & (rest[:, 1] >= box[i, 0])
                              & (rest[:, 2] <= box[i, 3]) & (rest[:, 3] >= box[i, 2])) + i + 1
        a, b = edges[i]
        for j in near.tolist():
            c, d = edges[j]
            d1, d2, d3, d4 = cross(a, b, c), cross(a, b, d), cross(c, d, a), cross(c, d, b)
            if d1 * d2 < 0 and d3 * d4 < 0:
                t = d3 / (d3 - d4)
                xs.add(a[0] + t * (b[0] - a[0]))
    return xs


def _y_at(edge, x):
    (ax, ay), (bx, by) = edge
    return ay + (by - ay) * (x - ax) / (bx - ax)


def slab_walk(input_edges, tri_edges=()):
    """Yield (x0, x1, w, cover, area) for every trapezoid of positive height, bottom to top."""
    tagged = [(e, 0) for e in input_edges if e[0][0] != e[1][0]]
    tagged += [(e, 1) for e in tri_edges if e[0][0] != e[1][0]]
    xs = {e[0][0] for e, _ in tagged} | {e[1][0] for e, _ in tagged}
    xs |= crossing_xs([e for e, _ in tagged])
    xs = sorted(xs)
    tagged.sort(key=lambda et: min(et[0][0][0], et[0][1][0]))
    active, nxt = [], 0
    for x0, x1 in zip(xs, xs[1:]):
        while nxt < len(tagged) and min(tagged[nxt][0][0][0], tagged[nxt][0][1][0]) <= x0:
            active.append(tagged[nxt])
            nxt += 1
        active = [et for et in active if max(et[0][0][0], et[0][1][0]) >= x1]
        xm = (x0 + x1) / 2
        rows = sorted((_y_at(e, xm), _y_at(e, x0) + _y_at(e, x1), 1 if e[0][0] < e[1][0] else -1, kind)
                      for e, kind in active)
        w = cover = 0
        for k in range(len(rows) - 1):
            ym, ysum, step, kind = rows[k]
            if kind == 0:
                w += step
            else:
                cover += step
            if rows[k + 1][0] > ym:
                yield x0, x1, w, cover, (x1 - x0) * (rows[k + 1][1] - ysum) / 2


def area_by_winding(rings):
    """Exact area of each winding-number value's set: {w: area}."""
    areas = {}
    for x0, x1, w, _, area in slab_walk(ring_edges(rings)):
        areas[w] = areas.get(w, 0) + area
    return areas


def region_area(rings, rule):
    return sum((a for w, a in area_by_winding(rings).items() if rule_holds(w, rule)), Fraction(0))


def tiling_defect(rings, coords, rule):
    """None when the triangles (coordinate triples) tile the region exactly, else a description."""
    for t in coords:
        if cross(*t) <= 0:
            return f"triangle {t} is not counter-clockwise"
    for x0, x1, w, cover, _ in slab_walk(ring_edges(rings), triangle_edges(coords)):
        if cover != (1 if rule_holds(w, rule) else 0):
            return f"between x={x0} and x={x1}: winding {w}, covered {cover} times"
    return None


def exact_coords(triangulation):
    ex = triangulation.exact_vertices
    return [tuple(ex[v] for v in t) for t in triangulation.triangles.tolist()]
