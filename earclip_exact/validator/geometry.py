"""The validator's geometric tests: orientations, overlaps, winding numbers, crossings of the rings.

Every decision is an exact predicate (``predicates.orient2d`` and its batch form) or exact rational
arithmetic. Floats are used only to pick candidates, through closed bounding boxes: rounding to
nearest is monotone, so a box test on rounded coordinates never drops a true candidate.

Winding numbers and coverage are asked at a symbolically perturbed point ``m + e*n + e**2*d``
(e infinitely small, n and d independent): such a point lies on no segment, so every answer is
a plain integer, and it is the value just beside ``m`` on the side n points to.
"""
from fractions import Fraction
import math

import numpy as np

from predicates import intersection_point, orient2d, orient2d_batch, ring_orientation
from predicates import ring_orientations as ring_orientations_of


_MAX_CELLS = 64  # a box over more grid cells than this is paired directly
_PAIR_CHUNK = 1_000_000  # candidate pairs decided at a time


def orient_rows(problem, i, j, k):
    """orient2d of the point triples (i[r], j[r], k[r]) of the problem, as int8 signs."""
    if len(i) == 0:
        return np.zeros(0, dtype=np.int8)
    if problem.float_exact:
        xy = problem.xy
        return orient2d_batch(xy[i], xy[j], xy[k])
    pts = problem.fractions
    return np.array([orient2d(pts[a], pts[b], pts[c]) for a, b, c in zip(i.tolist(), j.tolist(), k.tolist())],
                    dtype=np.int8)


def orient_rows_shared(problem, i, j, k):
    """orient_rows, answering 0 without arithmetic where k is i or j (the same point id)."""
    out = np.zeros(len(i), dtype=np.int8)
    ask = np.flatnonzero((k != i) & (k != j))
    out[ask] = orient_rows(problem, i[ask], j[ask], k[ask])
    return out


def ring_orientations(problem, rings):
    """Sign of the exact signed area of each ring (+1 counter-clockwise, -1 clockwise, 0 zero area).

    ``predicates.ring_orientations`` decides it (a proven float filter, then exact expansions).
    """
    if not rings:
        return []
    if problem.float_exact:
        ids = np.concatenate(rings)
        starts = np.cumsum([0] + [len(ids_k) for ids_k in rings])
        return ring_orientations_of(problem.xy[ids, 0], problem.xy[ids, 1], starts).tolist()
    signs = []
    for ids in rings:
        pts = [problem.exact_point(i) for i in ids.tolist()]
        signs.append(int(ring_orientation([x for x, _ in pts], [y for _, y in pts])))
    return signs


def boxes(xy, *corner_ids):
    """Closed bounding boxes (xmin, xmax, ymin, ymax) of the polygons whose corners are the given id arrays."""
    xs = np.stack([xy[c, 0] for c in corner_ids])
    ys = np.stack([xy[c, 1] for c in corner_ids])
    return xs.min(axis=0), xs.max(axis=0), ys.min(axis=0), ys.max(axis=0)


class Grid:
    """Boxes registered in the cells of a uniform grid (side: the median box size).

    Cell numbers come from rounded arithmetic that is monotone in the coordinates, so a box and a
    point (or two boxes) that meet always share a cell. Boxes spanning more than _MAX_CELLS cells
    are kept apart in ``big``. The arithmetic runs on halved coordinates, so that no difference of
    two finite doubles overflows (halving is monotone too), and the side is at least 2**-20 of the
    extent, so that cell numbers and their keys stay far inside int64.
    """

    def __init__(self, box):
        xmin, xmax, ymin, ymax = box
        size = np.maximum(xmax / 2 - xmin / 2, ymax / 2 - ymin / 2)
        side = float(np.percentile(size, 50)) if len(size) else 1.0
        if not side > 0:
            side = float(size.max(initial=0.0)) or 1.0
        self.x0, self.y0 = float(xmin.min(initial=0.0)) / 2, float(ymin.min(initial=0.0)) / 2
        extent = max(float(xmax.max(initial=0.0)) / 2 - self.x0, float(ymax.max(initial=0.0)) / 2 - self.y0)
        self.side = max(side, extent * 2.0 ** -20)
        self.cx0, cx1 = self.cell(xmin, self.x0), self.cell(xmax, self.x0)
        self.cy0, cy1 = self.cell(ymin, self.y0), self.cell(ymax, self.y0)
        self.cx_max, self.cy_max = int(cx1.max(initial=0)), int(cy1.max(initial=0))
        nx, ny = cx1 - self.cx0 + 1, cy1 - self.cy0 + 1
        cells = nx * ny
        self.is_big = cells > _MAX_CELLS
        self.big = np.flatnonzero(self.is_big)
        small = np.flatnonzero(~self.is_big)
        reps = cells[small]
        owner = np.repeat(small, reps)
        offset = np.arange(len(owner)) - np.repeat(np.cumsum(reps) - reps, reps)
        width = nx[owner]
        gx = self.cx0[owner] + offset % width
        gy = self.cy0[owner] + offset // width
        self.stride = self.cy_max + 2
        key = gx * self.stride + gy
        order = np.argsort(key, kind="stable")
        self.key, self.owner = key[order], owner[order]

    def cell(self, values, origin):
        return np.floor((values / 2 - origin) / self.side).astype(np.int64)

    def boxes_at(self, px, py):
        """(point index, box index) for each small box whose cell holds the point (a superset of containment)."""
        gx, gy = self.cell(px, self.x0), self.cell(py, self.y0)
        valid = (gx >= 0) & (gx <= self.cx_max) & (gy >= 0) & (gy <= self.cy_max)
        query = np.flatnonzero(valid)
        qkey = gx[query] * self.stride + gy[query]
        lo = np.searchsorted(self.key, qkey, side="left")
        hi = np.searchsorted(self.key, qkey, side="right")
        counts = hi - lo
        rows = np.repeat(query, counts)
        pos = np.repeat(lo, counts) + (np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts))
        return rows, self.owner[pos]


def box_pairs(box, strict):
    """Index pairs (i, j), i != j, whose boxes meet: in their interiors when `strict`, else as closed boxes.

    All of them at once: the concatenation of ``box_pair_chunks``.
    """
    chunks = list(box_pair_chunks(box, strict))
    if not chunks:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate([c[0] for c in chunks]), np.concatenate([c[1] for c in chunks])


def box_pair_chunks(box, strict, chunk=_PAIR_CHUNK):
    """The pairs of ``box_pairs`` in chunks of about `chunk` candidates: memory stays bounded.

    A uniform grid (cell side: the median of the box sizes) lists each pair once, in the
    cell holding the low corner of the two boxes' intersection; boxes spanning many cells are
    paired with every box directly. Cell numbers come from rounded arithmetic that is monotone in
    the coordinates, so two boxes that meet always share a cell. (The number of candidates, hence
    the time, can still be quadratic -- long slivers whose boxes overlap; the compiled sweep of
    ``compiled`` is the near-linear path for float input.)
    """
    xmin, xmax, ymin, ymax = box
    n = len(xmin)
    if n < 2:
        return
    grid = Grid(box)
    key, owner, stride, big = grid.key, grid.owner, grid.stride, grid.big
    cx0, cy0 = grid.cx0, grid.cy0

    def meeting(i, j):
        if strict:
            keep = (xmin[i] < xmax[j]) & (xmin[j] < xmax[i]) & (ymin[i] < ymax[j]) & (ymin[j] < ymax[i])
        else:
            keep = (xmin[i] <= xmax[j]) & (xmin[j] <= xmax[i]) & (ymin[i] <= ymax[j]) & (ymin[j] <= ymax[i])
        return i[keep], j[keep]

    starts = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    ends = np.r_[starts[1:], len(key)]
    group_end = np.repeat(ends, ends - starts)
    counts = group_end - np.arange(len(key)) - 1  # pairs with a later entry of the same cell
    total = np.cumsum(counts)
    lo = 0
    while lo < len(key):
        # entries lo..hi-1 pair with about `chunk` later entries (at least one entry a chunk)
        done = total[lo - 1] if lo else 0
        hi = max(lo + 1, int(np.searchsorted(total, done + chunk, side="right")))
        c = counts[lo:hi]
        first_pos = np.repeat(np.arange(lo, hi), c)
        second_pos = first_pos + 1 + (np.arange(int(c.sum())) - np.repeat(np.cumsum(c) - c, c))
        i, j = owner[first_pos], owner[second_pos]
        here = np.maximum(cx0[i], cx0[j]) * stride + np.maximum(cy0[i], cy0[j]) == key[first_pos]
        i, j = meeting(i[here], j[here])
        if len(i):
            yield i, j
        lo = hi
    for b in big.tolist():
        others = np.flatnonzero((xmin <= xmax[b]) & (xmin[b] <= xmax) & (ymin <= ymax[b]) & (ymin[b] <= ymax))
        others = others[(others != b) & (~grid.is_big[others] | (others > b))]
        i, j = meeting(np.full(len(others), b), others)
        if len(i):
            yield i, j


def overlapping_pairs(problem, tri):
    """Pairs of non-degenerate triangles (given counter-clockwise, rows of `tri`) whose interiors meet.

    Separating-axis test, exact: the interiors of two convex polygons are disjoint exactly when one
    of them lies in the closed outer half-plane of an edge of the other (the edges of their
    Minkowski difference are translates of their edges).
    """
    if len(tri) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    box = boxes(problem.xy, tri[:, 0], tri[:, 1], tri[:, 2])
    found = [separated_pairs(problem, tri, i, j) for i, j in box_pair_chunks(box, strict=problem.float_exact)]
    return np.concatenate(found) if found else np.zeros((0, 2), dtype=np.int64)


def separated_pairs(problem, tri, i, j):
    """The candidate pairs (i, j) of counter-clockwise triangles that no edge separates, as (k, 2) rows."""
    separated = np.zeros(len(i), dtype=bool)
    for first, second in ((i, j), (j, i)):
        for k in range(3):
            a, b = tri[first, k], tri[first, (k + 1) % 3]
            outside = np.ones(len(i), dtype=bool)
            for c in range(3):
                corner = tri[second, c]
                # a shared corner is on the line (orientation 0) without asking
                undecided = np.flatnonzero(outside & ~separated & (corner != a) & (corner != b))
                if len(undecided) == 0:
                    continue
                o = orient_rows(problem, a[undecided], b[undecided], corner[undecided])
                outside[undecided[o > 0]] = False
            separated |= outside
    return np.stack([i[~separated], j[~separated]], axis=1)


def lexsign(*values):
    """Sign of the first nonzero value (the sign of a polynomial in an infinitesimal)."""
    for v in values:
        if v:
            return 1 if v > 0 else -1
    return 0


def cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def side_of_edge(a, b, point):
    """orient2d(a, b, P) for the perturbed point P = (m, n, d): never zero when a != b."""
    m, n, d = point
    o = int(orient2d(a, b, m))
    if o:
        return o
    e = (Fraction(b[0]) - Fraction(a[0]), Fraction(b[1]) - Fraction(a[1]))
    return lexsign(cross(e, n), cross(e, d))


def coverage_at(problem, tri, signs, box, point):
    """Sum over triangles of their orientation sign times [P inside]: the winding number of their edges at P."""
    m = point[0]
    mx, my = float(m[0]), float(m[1])
    xmin, xmax, ymin, ymax = box
    total = 0
    for t in np.flatnonzero((xmin <= mx) & (mx <= xmax) & (ymin <= my) & (my <= ymax)).tolist():
        s = int(signs[t])
        if s == 0:
            continue
        corners = [problem.scalar_point(v) for v in tri[t].tolist()]
        if all(side_of_edge(corners[k], corners[(k + 1) % 3], point) == s for k in range(3)):
            total += s
    return total


def winding_at(problem, edges, box, point):
    """Winding number at the perturbed point P of the directed edges (u, v), by a ray towards +x."""
    m, n, d = point
    mx, my = float(m[0]), float(m[1])
    xmin, xmax, ymin, ymax = box
    u, v = edges
    total = 0
    for k in np.flatnonzero((ymin <= my) & (my <= ymax) & (xmax >= mx)).tolist():
        a, b = problem.scalar_point(int(u[k])), problem.scalar_point(int(v[k]))
        sa = lexsign(a[1] - m[1], -n[1], -d[1])
        sb = lexsign(b[1] - m[1], -n[1], -d[1])
        if sa < 0 < sb and side_of_edge(a, b, point) > 0:
            total += 1
        elif sb < 0 < sa and side_of_edge(a, b, point) < 0:
            total -= 1
    return total


def beside(p, q, side, at=None):
    """The perturbed point just beside segment pq at `at` (default its midpoint): left for side=+1, right for -1."""
    m = at if at is not None else ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)
    d = (q[0] - p[0], q[1] - p[1])
    return m, (-d[1] * side, d[0] * side), d


def centroid_point(problem, corners):
    """The perturbed point at the centroid of a triangle (directions +x, then +y)."""
    pts = [problem.exact_point(v) for v in corners]
    m = (sum(p[0] for p in pts) / 3, sum(p[1] for p in pts) / 3)
    return m, (Fraction(1), Fraction(0)), (Fraction(0), Fraction(1))


def find_ill_formed(problem, edges, near=None):
    """Look for a point where the winding number of the oriented boundary is outside {0, 1}.

    Returns None when there is none, else (witness, winding): an exact point on no edge.
    The edges are split at every crossing and at every vertex lying inside another edge; equal
    pieces are merged, pieces of multiplicity 0 dropped. w is asked once on the left of each chain
    of pieces through vertices of degree 2 (both sides of such a chain bound the same two faces),
    and w on the right is w on the left minus the multiplicity.

    `near`, a closed box (xmin, xmax, ymin, ymax), limits the search to faces inside it: only
    edges meeting the box are split and asked about (the winding numbers still count every edge).
    The caller passes it when it knows that w is 0 or 1 outside the box.
    """
    u, v = edges
    if len(u) == 0:
        return None
    box = boxes(problem.xy, u, v)
    if near is None:
        for chain in walk_chains(split_into_pieces(problem, u, v, box)):
            p, q, mult = chain[0]
            left = winding_at(problem, edges, box, beside(p, q, 1))
            for side, w in ((1, left), (-1, left - mult)):
                if w not in (0, 1):
                    return witness_beside(problem, edges, p, q, side), w
        return None
    # Only edges meeting the box: inside it, every crossing is among them, so the pieces are right
    # there; outside it they may not be. So chains stop at vertices outside the box, w is asked at
    # a point of the piece inside the box, and on both sides (another edge may overlap the piece
    # outside the local set).
    xmin, xmax, ymin, ymax = box
    keep = np.flatnonzero((xmin <= near[1]) & (near[0] <= xmax) & (ymin <= near[3]) & (near[2] <= ymax))
    pieces = split_into_pieces(problem, u[keep], v[keep], tuple(b[keep] for b in box))
    region = exact_box(near, problem.float_exact)
    inside = lambda point: region[0] <= point[0] <= region[1] and region[2] <= point[1] <= region[3]
    for chain in walk_chains(pieces, joins=inside):
        for p, q, _ in chain:
            clipped = clip_to_box(p, q, region)
            if clipped is None:
                continue
            at = ((clipped[0][0] + clipped[1][0]) / 2, (clipped[0][1] + clipped[1][1]) / 2)
            for side in (1, -1):
                w = winding_at(problem, edges, box, beside(p, q, side, at))
                if w not in (0, 1):
                    return witness_beside(problem, edges, p, q, side, at), w
            break
    return None


def exact_box(box, float_exact):
    """A float box (xmin, xmax, ymin, ymax) as Fractions, widened by one ulp when coordinates were rounded."""
    if float_exact:
        return tuple(Fraction(float(b)) for b in box)
    lo_x, hi_x, lo_y, hi_y = (float(b) for b in box)
    return (Fraction(math.nextafter(lo_x, -math.inf)), Fraction(math.nextafter(hi_x, math.inf)),
            Fraction(math.nextafter(lo_y, -math.inf)), Fraction(math.nextafter(hi_y, math.inf)))


def clip_to_box(p, q, box):
    """The part of segment pq inside the closed box, exactly (Liang-Barsky in Fractions), or None."""
    lo, hi = Fraction(0), Fraction(1)
    dx, dy = q[0] - p[0], q[1] - p[1]
    for delta, start, low, high in ((dx, p[0], box[0], box[1]), (dy, p[1], box[2], box[3])):
        if delta == 0:
            if not low <= start <= high:
                return None
            continue
        t1, t2 = (low - start) / delta, (high - start) / delta
        if t1 > t2:
            t1, t2 = t2, t1
        lo, hi = max(lo, t1), min(hi, t2)
        if lo > hi:
            return None
    return (p[0] + lo * dx, p[1] + lo * dy), (p[0] + hi * dx, p[1] + hi * dy)


def split_into_pieces(problem, u, v, box):
    """Split the directed edges at crossings and at vertices inside them; merge equal pieces.

    Returns a dict {(p, q): multiplicity} over exact points p < q, nonzero multiplicities only.
    """
    i, j = box_pairs(box, strict=False)
    a, b, c, d = u[i], v[i], u[j], v[j]
    o1, o2 = orient_rows_shared(problem, a, b, c), orient_rows_shared(problem, a, b, d)
    o3, o4 = orient_rows_shared(problem, c, d, a), orient_rows_shared(problem, c, d, b)
    meet = ~((o1 * o2 > 0) | (o3 * o4 > 0))
    crossing = meet & (o1 * o2 < 0) & (o3 * o4 < 0)
    z_c = (o1 == 0) & (c != a) & (c != b)
    z_d = (o2 == 0) & (d != a) & (d != b)
    z_a = (o3 == 0) & (a != c) & (a != d)
    z_b = (o4 == 0) & (b != c) & (b != d)
    splits = {}
    ex = problem.exact_point
    for r in np.flatnonzero(meet & (z_a | z_b | z_c | z_d)).tolist():
        for point_id, edge, zero in ((c[r], i[r], z_c[r]), (d[r], i[r], z_d[r]),
                                     (a[r], j[r], z_a[r]), (b[r], j[r], z_b[r])):
            if zero and strictly_between(ex(point_id), ex(u[edge]), ex(v[edge])):
                splits.setdefault(int(edge), set()).add(ex(point_id))
    for r in np.flatnonzero(crossing).tolist():
        x = intersection_point(ex(a[r]), ex(b[r]), ex(c[r]), ex(d[r]))
        splits.setdefault(int(i[r]), set()).add(x)
        splits.setdefault(int(j[r]), set()).add(x)
    pieces = {}
    for k in range(len(u)):
        p, q = ex(u[k]), ex(v[k])
        inner = sorted(splits.get(k, ()), reverse=q < p)
        chain = [p] + inner + [q]
        for s, t in zip(chain, chain[1:]):
            key, sign = ((s, t), 1) if s < t else ((t, s), -1)
            pieces[key] = pieces.get(key, 0) + sign
    return {key: mult for key, mult in pieces.items() if mult}


def strictly_between(p, a, b):
    """For p collinear with a and b: True when p lies in the open segment ab."""
    return min(a, b) < p < max(a, b)


def walk_chains(pieces, joins=None):
    """Yield the chains of pieces joined at degree-2 vertices, each a list of directed (p, q, multiplicity > 0).

    Along a chain the face on the left (and the one on the right) stays the same. `joins`, when
    given, says which vertices may join two pieces into one chain.
    """
    directed = [(p, q, m) if m > 0 else (q, p, -m) for (p, q), m in pieces.items()]
    degree, outgoing = {}, {}
    for k, (p, q, _) in enumerate(directed):
        degree[p] = degree.get(p, 0) + 1
        degree[q] = degree.get(q, 0) + 1
        outgoing.setdefault(p, []).append(k)
    seen = [False] * len(directed)
    for k in range(len(directed)):
        if seen[k]:
            continue
        chain, step = [], k
        while not seen[step]:
            seen[step] = True
            chain.append(directed[step])
            head = directed[step][1]
            if degree[head] != 2 or (joins is not None and not joins(head)):
                break
            step = outgoing[head][0]
        yield chain


def filled_boundary(problem, edges, rule):
    """The oriented boundary of {p : rule(w(p))} for the winding number w of the directed edges.

    Returns {(p, q): multiplicity} over exact points p -> q: each piece of the arrangement of the
    edges (split at crossings and touching vertices) with multiplicity rule(w on its left) -
    rule(w on its right), which is 0, 1 or -1; pieces where it is 0 are left out.
    """
    u, v = edges
    out = {}
    if len(u) == 0:
        return out
    box = boxes(problem.xy, u, v)
    for chain in walk_chains(split_into_pieces(problem, u, v, box)):
        p, q, mult = chain[0]
        left = winding_at(problem, edges, box, beside(p, q, 1))
        jump = int(bool(rule(left))) - int(bool(rule(left - mult)))
        if jump:
            for p, q, _ in chain:
                out[(p, q)] = jump
    return out


def witness_beside(problem, edges, p, q, side, at=None):
    """An exact point on no edge, beside the midpoint of piece pq on the given side, with the same w.

    It lies on the segment from m (`at`, default the midpoint) to m + n (n: the piece's normal on that side), half
    way to the first edge met there; only edges whose box meets that segment's box are asked.
    """
    m, n, _ = beside(p, q, side, at)
    end = (m[0] + n[0], m[1] + n[1])
    u, v = edges
    xmin, xmax, ymin, ymax = boxes(problem.xy, u, v)
    lo_x, hi_x = sorted((float(m[0]), float(end[0])))
    lo_y, hi_y = sorted((float(m[1]), float(end[1])))
    near = np.flatnonzero((xmin <= hi_x) & (lo_x <= xmax) & (ymin <= hi_y) & (lo_y <= ymax))
    best = Fraction(1)
    for a_id, b_id in zip(u[near].tolist(), v[near].tolist()):
        a, b = problem.exact_point(a_id), problem.exact_point(b_id)
        e = (b[0] - a[0], b[1] - a[1])
        denom = cross(n, e)
        if denom == 0:
            continue
        am = (a[0] - m[0], a[1] - m[1])
        t = cross(am, e) / denom
        s = cross(am, n) / denom
        if 0 < t < best and 0 <= s <= 1:
            best = t
    step = best / 2
    return m[0] + step * n[0], m[1] + step * n[1]


def points_inside_edges(problem, point_ids, edge_u, edge_v):
    """(point id, edge index) for each point lying in the open interior of an edge (u, v)."""
    found = []
    if len(point_ids) == 0 or len(edge_u) == 0:
        return found
    xmin, xmax, ymin, ymax = boxes(problem.xy, edge_u, edge_v)
    chunk = max(1, 2_000_000 // len(edge_u))
    for start in range(0, len(point_ids), chunk):
        ids = point_ids[start:start + chunk]
        px, py = problem.xy[ids, 0][:, None], problem.xy[ids, 1][:, None]
        rows, cols = np.nonzero((xmin <= px) & (px <= xmax) & (ymin <= py) & (py <= ymax))
        if len(rows) == 0:
            continue
        pid = ids[rows]
        on_line = orient_rows(problem, edge_u[cols], edge_v[cols], pid) == 0
        for p, e in zip(pid[on_line].tolist(), cols[on_line].tolist()):
            if p != edge_u[e] and p != edge_v[e] and strictly_between(
                    problem.exact_point(p), problem.exact_point(edge_u[e]), problem.exact_point(edge_v[e])):
                found.append((p, e))
    return found


def on_region_boundary(problem, vertex_ids, edges):
    """The vertices of `vertex_ids` lying on the support of the boundary chain (multiplicity not 0).

    For each vertex v, the directed edges ending at v or passing through it are summed per ray
    from v (an exact direction key); v is on the region's boundary when some ray's sum is not 0.
    A spike (an edge walked there and back) therefore does not count as boundary.
    """
    u, v = edges
    if len(vertex_ids) == 0 or len(u) == 0:
        return []
    ends = np.concatenate([u, v])
    order = np.argsort(ends, kind="stable")
    sorted_ends = ends[order]
    through = {}
    for p, e in points_inside_edges(problem, vertex_ids, u, v):
        through.setdefault(p, []).append(e)
    found = []
    for p in vertex_ids.tolist():
        lo, hi = np.searchsorted(sorted_ends, [p, p + 1])
        rays = []  # [(point toward, summed sign)], one entry per distinct ray from p
        here = problem.scalar_point(p)
        for k in order[lo:hi].tolist():
            e = k % len(u)
            other, sign = (v[e], 1) if k < len(u) else (u[e], -1)
            add_to_ray(rays, here, problem.scalar_point(int(other)), sign)
        for e in through.get(p, []):
            add_to_ray(rays, here, problem.scalar_point(int(v[e])), 1)
            add_to_ray(rays, here, problem.scalar_point(int(u[e])), -1)
        if any(total for _, total in rays):
            found.append(p)
    return found


def add_to_ray(rays, origin, toward, sign):
    """Add `sign` to the ray from origin through toward (same ray: collinear, same quadrant; exact)."""
    for k, (point, total) in enumerate(rays):
        if orient2d(origin, point, toward) == 0 and same_side(origin, point, toward):
            rays[k] = (point, total + sign)
            return
    rays.append((toward, sign))


def same_side(o, p, q):
    """For p, q on a line through o (both != o): True when they lie on the same ray from o."""
    return ((p[0] > o[0]) - (p[0] < o[0]) == (q[0] > o[0]) - (q[0] < o[0])
            and (p[1] > o[1]) - (p[1] < o[1]) == (q[1] > o[1]) - (q[1] < o[1]))
