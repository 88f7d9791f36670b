"""Plain, deterministic builders of integer polygons: the pieces the strategies draw from.

Everything here is exact integer (or exactly rounded float) arithmetic, with no randomness, so each
builder can be read and tested on its own. The strategies in ``fuzz.strategies`` only choose the
arguments.

The main construction is the *box polygon*: the square ``[-R, R]^2`` whose four sides carry
*features* (outward bumps, spikes, teeth, bubbles, inward slits) and whose inside holds holes on a
grid of cells. Every side feature lies in its own slot of the side, in the strip outside the box
(depth ``h >= 0``; only a slit reaches depth -1), so the outer ring is simple up to the degeneracies
each feature is meant to add, and every hole stays inside the box, at least ``margin`` away from it.
"""
import math
from fractions import Fraction
from functools import cmp_to_key

SLOT = 5  # width of one side feature's slot: centre c, guard points at c - 2 and c + 2

SIDE_FEATURES = ("point", "flat", "spike", "slit", "tooth", "bubble")
HOLE_SHAPES = ("star", "star_spike", "dotted_square", "diamond", "square", "kissing", "tiny",
               "corner")


def feature_points(kind, c, h):
    """Return a side feature as local ``(t, depth)`` points around slot centre ``c``.

    ``depth`` is measured outward from the box side; ``h >= 0`` is the feature's size.

    Examples
    --------
    >>> feature_points("spike", 0, 2)
    [(-2, 0), (0, 0), (0, 3), (0, 0), (2, 0)]
    """
    if kind == "point":
        return [(c, h)]
    if kind == "flat":  # an exactly collinear run on the side
        return [(c - 1, 0), (c, 0), (c + 1, 0)]
    if kind == "spike":  # zero-width antenna outward: the region is unchanged
        return [(c - 2, 0), (c, 0), (c, h + 1), (c, 0), (c + 2, 0)]
    if kind == "slit":  # zero-width cut into the region, depth 1
        return [(c - 2, 0), (c, 0), (c, -1), (c, 0), (c + 2, 0)]
    if kind == "tooth":  # a comb tooth of depth h + 1
        return [(c - 2, 0), (c - 1, 0), (c - 1, h + 1), (c + 1, h + 1), (c + 1, 0), (c + 2, 0)]
    if kind == "bubble":  # a diamond hanging from the side at one vertex: the ring touches itself
        return [(c - 2, 0), (c, 0), (c - 1, 1), (c, 2), (c + 1, 1), (c, 0), (c + 2, 0)]
    raise ValueError(f"unknown side feature {kind!r}")


def slot_centres(R):
    """Return the slot centres along a side of half-length ``R`` (guards stay inside (-R, R))."""
    return list(range(-R + 3, R - 2, SLOT))


def side_to_global(side, R, t, depth):
    """Map local ``(t, depth)`` on side 0..3 (bottom, right, top, left) to a global point.

    Walking a side in increasing ``t`` walks the box counter-clockwise.

    Examples
    --------
    >>> [side_to_global(s, 5, 1, 2) for s in range(4)]
    [(1, -7), (7, 1), (-1, 7), (-7, -1)]
    """
    if side == 0:
        return (t, -R - depth)
    if side == 1:
        return (R + depth, t)
    if side == 2:
        return (-t, R + depth)
    return (-R - depth, -t)


def box_ring(R, sides):
    """Return the outer ring of the box polygon: corners and the local points of four sides.

    Examples
    --------
    >>> box_ring(2, [[], [(0, 1)], [], []])
    [(-2, -2), (2, -2), (3, 0), (2, 2), (-2, 2)]
    """
    corners = [(-R, -R), (R, -R), (R, R), (-R, R)]
    ring = []
    for side in range(4):
        ring.append(corners[side])
        ring.extend(side_to_global(side, R, t, d) for t, d in sides[side])
    return ring


def tent_side(R, a, q, ts):
    """Return local points ``(t, a (R - |t|) / q)`` rounded to float: Kettner's near-collinear rows.

    The points are one rounding off the two legs of a tent over the side, so consecutive triples
    are nearly but (mostly) not exactly collinear.

    Examples
    --------
    >>> tent_side(4, 1, 3, [-1, 2])
    [(-1, 1.0), (2, 0.6666666666666666)]
    """
    return [(t, float(Fraction(a * (R - abs(t)), q))) for t in sorted(set(ts)) if -R < t < R]


def tent_to_global(side, R, points):
    """Map tent points to global floats (a second rounding of ``-R - depth``, still outside the box)."""
    return [tuple(float(v) for v in side_to_global(side, R, t, d)) for t, d in points]


def compare_directions(a, b):
    """Order two nonzero integer vectors by angle in [0, 2 pi), exactly."""
    ha = 0 if (a[1] > 0 or (a[1] == 0 and a[0] > 0)) else 1
    hb = 0 if (b[1] > 0 or (b[1] == 0 and b[0] > 0)) else 1
    if ha != hb:
        return ha - hb
    cross = a[0] * b[1] - a[1] * b[0]
    return -1 if cross > 0 else (1 if cross < 0 else 0)


def star_offsets(offsets, r):
    """Return a star-shaped ring of integer offsets around the origin, counter-clockwise.

    The four axis points at distance ``r`` are always included, so every angular gap is below pi
    and the origin lies strictly inside; of offsets in the same direction only the first is kept.

    Examples
    --------
    >>> star_offsets([(1, 1), (2, 2)], 2)
    [(2, 0), (1, 1), (0, 2), (-2, 0), (0, -2)]
    """
    seen = {}
    for dx, dy in [(r, 0), (0, r), (-r, 0), (0, -r)] + [tuple(o) for o in offsets]:
        if (dx, dy) == (0, 0):
            continue
        g = math.gcd(dx, dy)
        seen.setdefault((dx // g, dy // g), (dx, dy))
    return sorted(seen.values(), key=cmp_to_key(compare_directions))


def hole_ring(shape, x0, y0, c, offsets=()):
    """Return a hole of the given shape in the cell ``[x0, x0 + c]^2`` (``c`` even, at least 4).

    Examples
    --------
    >>> hole_ring("diamond", 0, 0, 4)
    [(2, 0), (4, 2), (2, 4), (0, 2)]
    """
    h, r = c // 2, c // 2 - 1
    if shape in ("star", "star_spike"):
        ring = [(x0 + h + dx, y0 + h + dy) for dx, dy in star_offsets(offsets, r)]
        # an antenna from a vertex to the centre and back, inside the star's kernel
        return [ring[0], (x0 + h, y0 + h)] + ring if shape == "star_spike" else ring
    if shape == "dotted_square":  # every integer point of the square's edges: collinear runs
        lo, hi = 1, c - 1
        edge = [(u, lo) for u in range(lo, hi)] + [(hi, v) for v in range(lo, hi)]
        edge += [(u, hi) for u in range(hi, lo, -1)] + [(lo, v) for v in range(hi, lo, -1)]
        return [(x0 + u, y0 + v) for u, v in edge]
    if shape == "diamond":  # touches the cell's sides at their midpoints
        return [(x0 + h, y0), (x0 + c, y0 + h), (x0 + h, y0 + c), (x0, y0 + h)]
    if shape == "square":  # the whole cell: neighbours share edges
        return [(x0, y0), (x0 + c, y0), (x0 + c, y0 + c), (x0, y0 + c)]
    if shape == "kissing":  # two triangles of the same orientation touching at the centre
        vx, vy = x0 + h, y0 + h
        return [(vx, vy), (vx + r, vy), (vx + r, vy + r), (vx, vy), (vx - r, vy), (vx - r, vy - r)]
    if shape == "tiny":
        return [(x0 + 1, y0 + 1), (x0 + 2, y0 + 1), (x0 + 1, y0 + 2)]
    if shape == "corner":  # touches the cell's lower-left corner only
        return [(x0, y0), (x0 + 2, y0 + 1), (x0 + 1, y0 + 2)]
    raise ValueError(f"unknown hole shape {shape!r}")


def grid_holes(R, margin, c, cells):
    """Return the holes of an ``n x n`` grid of cells of size ``c`` starting at ``-R + margin``.

    ``cells`` is a list of ``n * n`` entries, each None or ``(shape, offsets)``.
    """
    n = math.isqrt(len(cells))
    holes = []
    for k, cell in enumerate(cells):
        if cell is not None:
            i, j = divmod(k, n)
            holes.append(hole_ring(cell[0], -R + margin + i * c, -R + margin + j * c, c, cell[1]))
    return holes


def spiral_cells(arms):
    """Return the unit cells of a square spiral path with ``arms`` arms and one-cell walls.

    Examples
    --------
    >>> sorted(spiral_cells(1))
    [(0, 0), (1, 0), (2, 0)]
    """
    x = y = 0
    cells = {(0, 0)}
    for k in range(arms):
        dx, dy = ((1, 0), (0, 1), (-1, 0), (0, -1))[k % 4]
        for _ in range(2 * (k // 2 + 1)):
            x, y = x + dx, y + dy
            cells.add((x, y))
    return cells


def trace_cells(cells):
    """Return the boundary of a set of unit cells with no pinch points, counter-clockwise.

    Only corners are kept (collinear unit steps are merged).

    Examples
    --------
    >>> trace_cells({(0, 0), (1, 0)})
    [(0, 0), (2, 0), (2, 1), (0, 1)]
    """
    nxt = {}
    for i, j in cells:
        for a, b, nb in (((i, j), (i + 1, j), (i, j - 1)), ((i + 1, j), (i + 1, j + 1), (i + 1, j)),
                         ((i + 1, j + 1), (i, j + 1), (i, j + 1)), ((i, j + 1), (i, j), (i - 1, j))):
            if nb not in cells:
                nxt[a] = b
    start = min(nxt)
    ring, p = [start], nxt[start]
    while p != start:
        ring.append(p)
        p = nxt[p]
    return [p for k, p in enumerate(ring) if not is_collinear(ring[k - 1], p, ring[(k + 1) % len(ring)])]


def is_collinear(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) == (b[1] - a[1]) * (c[0] - a[0])


def apply_symmetry(rings, k):
    """Apply the k-th of the 8 symmetries of the square (exact on floats and ints).

    Examples
    --------
    >>> apply_symmetry([[(1, 2)]], 1), apply_symmetry([[(1, 2)]], 4)
    ([[(-2, 1)]], [[(2, 1)]])
    """
    def move(p):
        x, y = p
        if k >= 4:
            x, y = y, x
        for _ in range(k % 4):
            x, y = -y, x
        return (x, y)
    return [[move(p) for p in ring] for ring in rings]


def scale_range(rings, top=996, bottom=-1074):
    """Return the range (lo, hi) of k for which scaling every coordinate by 2**k is exact in float64.

    ``top`` bounds the largest binary exponent after scaling (996 keeps magnitudes below 1e300).

    Examples
    --------
    >>> scale_range([[(3, 0.5)]])
    (-1073, 995)
    """
    lows, highs = [], []
    for ring in rings:
        for v in (v for p in ring for v in p):
            f = Fraction(v)
            if f == 0:
                continue
            den_log = f.denominator.bit_length() - 1  # denominators of floats are powers of two
            num = abs(f.numerator)
            lows.append((num & -num).bit_length() - 1 - den_log)
            highs.append(num.bit_length() - 1 - den_log)
    if not lows:
        return (0, 0)
    return (bottom - min(lows), top - max(highs))


def scale_rings(rings, k, as_int=False):
    """Scale every coordinate by 2**k exactly (floats via ldexp; ints stay ints when ``as_int``)."""
    if as_int:
        return [[(x << k if k >= 0 else x, y << k if k >= 0 else y) for x, y in ring] for ring in rings]
    return [[(math.ldexp(float(x), k), math.ldexp(float(y), k)) for x, y in ring] for ring in rings]


def nudge(rings, moves):
    """Move chosen coordinates by a few ulps with nextafter: ``(ring, vertex, axis, ulps)`` each.

    Indices are taken modulo the sizes, so any drawn integers are usable.

    Examples
    --------
    >>> nudge([[(1.0, 0.0)]], [(0, 0, 0, 1)])
    [[(1.0000000000000002, 0.0)]]
    """
    out = [[list(map(float, p)) for p in ring] for ring in rings]
    for r, v, axis, ulps in moves:
        ring = out[r % len(out)]
        p = ring[v % len(ring)]
        for _ in range(abs(ulps)):
            p[axis] = math.nextafter(p[axis], math.inf if ulps > 0 else -math.inf)
    return [[tuple(p) for p in ring] for ring in out]


def rotate_ring(ring, start, reverse):
    """Start a ring at another vertex and optionally reverse it (the polygon is unchanged)."""
    ring = list(ring[::-1]) if reverse else list(ring)
    s = start % len(ring) if ring else 0
    return ring[s:] + ring[:s]


def duplicate_vertices(ring, picks):
    """Repeat the chosen vertices in place: consecutive duplicates."""
    out = []
    chosen = {p % len(ring) for p in picks}
    for k, p in enumerate(ring):
        out.append(p)
        if k in chosen:
            out.append(p)
    return out
