"""A generated city of building footprints, for the batch tests and ``benchmarks/bench_batch.py``.

Streets of blocks; along each street a row of buildings that share their side walls with their
neighbours. Each footprint is a rectangle, an L, a U, or a rectangle with a courtyard (a hole),
with the neighbours' corners as collinear points on the shared walls, sometimes a few more
collinear points along the street front and sometimes a repeated vertex, as surveyed data has
them; a small share (``invalid``) are bow-ties, ill-formed on purpose. Rings are closed (the
first point repeated, as shapely and GeoParquet give them), outer rings counter-clockwise, holes
clockwise. Coordinates are multiples of 0.5 m around a projected origin, so every one is an exact
float64 and collinear points are exactly collinear. The same seed gives the same city.

Imports numpy only (shapely in ``city_geometries``).
"""
import numpy as np

ORIGIN = (500000.0, 5400000.0)  # a UTM-like origin, metres
KINDS = ("rectangle", "l_shape", "u_shape", "courtyard")


def city_ragged(count, seed=0, invalid=0.001):
    """``count`` footprints as ragged arrays ``(coords (N, 2), ring_offsets, polygon_offsets)``.

    Examples
    --------
    >>> coords, rings, polygons = city_ragged(5, seed=1)
    >>> coords.dtype, len(polygons) - 1, int(rings[-1]) == len(coords)
    (dtype('float64'), 5, True)
    """
    rng = np.random.default_rng(seed)
    blocks, ring_sizes, polygon_rings = [], [], []
    per_row = 24
    row = 0
    while len(polygon_rings) < count:
        n = min(per_row, count - len(polygon_rings))
        y0 = ORIGIN[1] + 60.0 * row
        widths = rng.integers(12, 41, size=n) * 0.5   # 6 to 20 m fronts
        depths = rng.integers(16, 61, size=n) * 0.5   # 8 to 30 m deep
        x = ORIGIN[0] + np.concatenate([[0.0], np.cumsum(widths)])
        kinds = rng.choice(len(KINDS), size=n, p=[0.55, 0.2, 0.1, 0.15]).tolist()
        draws = rng.random((n, 8)).tolist()
        widths, depths, x = widths.tolist(), depths.tolist(), x.tolist()
        for j in range(n):
            left = depths[j - 1] if j > 0 else None
            right = depths[j + 1] if j + 1 < n else None
            u = draws[j]
            rings = _footprint(u, KINDS[kinds[j]], x[j], y0, widths[j], depths[j], left, right)
            if u[7] < invalid:
                rings = [_bow_tie(x[j], y0, widths[j], depths[j])]
            for ring in rings:
                blocks.extend(ring)
                blocks.append(ring[0])  # closed
                ring_sizes.append(len(ring) + 1)
            polygon_rings.append(len(rings))
        row += 1
    coords = np.array(blocks, dtype=np.float64).reshape(-1, 2)
    ring_offsets = np.concatenate([[0], np.cumsum(ring_sizes)]).astype(np.int64)
    polygon_offsets = np.concatenate([[0], np.cumsum(polygon_rings)]).astype(np.int64)
    return coords, ring_offsets, polygon_offsets


def city_geometries(count, seed=0, invalid=0.001):
    """The same city as a numpy array of shapely Polygons."""
    import shapely
    coords, ring_offsets, polygon_offsets = city_ragged(count, seed, invalid)
    return shapely.from_ragged_array(shapely.GeometryType.POLYGON, coords,
                                     (ring_offsets, polygon_offsets))


def city_rings(count, seed=0, invalid=0.001):
    """The same city as a list of polygons, each a list of rings of (x, y) tuples."""
    coords, ring_offsets, polygon_offsets = city_ragged(count, seed, invalid)
    pairs = [tuple(p) for p in coords.tolist()]
    return [[pairs[ring_offsets[r]:ring_offsets[r + 1]]
             for r in range(polygon_offsets[p], polygon_offsets[p + 1])]
            for p in range(len(polygon_offsets) - 1)]


def _half_metres(u, lo, hi):
    """A multiple of 0.5 in [lo, hi] (rounded inwards), chosen by the uniform draw u."""
    first, last = int(np.ceil(2 * lo)), int(np.floor(2 * hi))
    return (first + min(int(u * (last - first + 1)), last - first)) * 0.5


def _footprint(u, kind, x0, y0, w, d, left, right):
    """The rings of one building at (x0, y0), front w, depth d; left/right: the neighbours' depths.

    ``u`` holds eight uniform draws in [0, 1): the shape's parameters, the front points, the
    repeated vertex, and (the last, used by the caller) whether it is a bow-tie.
    """
    if kind == "l_shape" and w >= 8 and d >= 10:
        a, d1 = _half_metres(u[0], 3, w - 3), _half_metres(u[1], 4, d - 4)  # the arm: left only
        outer = [(w, 0), (w, d1), (a, d1), (a, d), (0, d), (0, 0)]
        right_top, left_top = d1, d
    elif kind == "u_shape" and w >= 10 and d >= 10:
        a, b = _half_metres(u[0], 2, w / 2 - 2), _half_metres(u[1], 3, d - 3)
        outer = [(w, 0), (w, d), (w - a, d), (w - a, b), (a, b), (a, d), (0, d), (0, 0)]
        right_top = left_top = d
    else:
        outer = [(w, 0), (w, d), (0, d), (0, 0)]
        right_top = left_top = d
    outer = _front_points(u[2], u[3], outer, w)
    outer = _wall_points(outer, right, right_top, left, left_top, w)
    if u[4] < 0.02:  # a vertex surveyed twice
        k = int(u[5] * 50) % len(outer)
        outer = outer[:k + 1] + outer[k:]
    rings = [outer]
    if kind == "courtyard" and w >= 10 and d >= 10:
        a, b = _half_metres(u[5], 2.5, w / 2 - 2), _half_metres(u[6], 2.5, d / 2 - 2)
        rings.append([(a, b), (a, d - b), (w - a, d - b), (w - a, b)])  # clockwise
    return [[(x0 + px, y0 + py) for px, py in ring] for ring in rings]


def _front_points(u, v, outer, w):
    """Up to two collinear points on the street front y = 0, which runs from (0, 0), the ring's
    last point, to (w, 0), its first."""
    if w < 6 or u < 0.6:
        return outer
    xs = sorted({_half_metres(v, 0.5, w - 0.5), _half_metres(u, 0.5, w - 0.5)})
    return [(px, 0.0) for px in xs] + outer


def _wall_points(outer, right, right_top, left, left_top, w):
    """The neighbours' corners on the shared side walls x = w and x = 0, as vertices here."""
    out = []
    for p, q in zip([outer[-1]] + outer[:-1], outer):
        if p == (w, 0) and q[0] == w and right is not None and 0 < right < right_top:
            out.append((w, float(right)))       # going up the right wall
        if p[0] == 0 and q == (0, 0) and left is not None and 0 < left < left_top:
            out.append((0.0, float(left)))      # going down the left wall
        out.append(q)
    return out


def _bow_tie(x0, y0, w, d):
    """The building's box with two corners swapped: its two diagonals cross at the centre."""
    return [(x0, y0), (x0 + w, y0 + d), (x0 + w, y0), (x0, y0 + d)]
