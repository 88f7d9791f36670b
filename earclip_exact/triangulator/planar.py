"""The planar boundary layer shared by the strict builder (``boundary``) and the fill-rule builder.

Both builders end in the same place: a set of directed edges between distinct points, each with
the region on its left, pieces running both ways cancelled (``cancel_pieces``), walked into loops
(``trace_loops``) and returned as a ``Boundary``, which hole bridging and ear clipping consume.
Both read the rings the same way: points numbered by exact equality (``number_points``) and
rings cleaned of repeated points (``clean_ring``).
Imports nothing from the project.
"""


class Boundary:
    """The oriented boundary of the region, as loops of point ids.

    Attributes
    ----------
    points : list of tuple
        Distinct points (exact coordinates), indexed by point id.
    representative : list of int
        For each point id, the output vertex index: the smallest input vertex index at that
        point, or ``n_input + k`` for the k-th entry of ``new_points``.
    loops : list of list of int
        Closed loops of point ids, each with the region on its left; a counter-clockwise loop
        is the outer boundary of a face, a clockwise one a hole of a face.
    new_points : list of tuple
        Exact points that are vertices of the boundary but not of the input, in output order.
    """

    def __init__(self, points, representative, loops, new_points=()):
        self.points = points
        self.representative = representative
        self.loops = loops
        self.new_points = list(new_points)  # exact points not in the input (fill-rule crossings)


def number_points(polygon):
    """Distinct points by id (exact equality), the first input vertex at each, and each vertex's id."""
    points, representative, vertex_pid = [], [], []
    ids = {}
    for i, key in enumerate(zip(polygon.xs, polygon.ys)):
        pid = ids.get(key)
        if pid is None:
            pid = ids[key] = len(points)
            points.append(key)
            representative.append(i)
        vertex_pid.append(pid)
    return points, representative, vertex_pid


def clean_ring(indices, vertex_pid):
    """Vertex indices of a ring without consecutive repeats or a repeated closing point."""
    order = []
    for i in indices:
        if not order or vertex_pid[order[-1]] != vertex_pid[i]:
            order.append(i)
    while len(order) > 1 and vertex_pid[order[-1]] == vertex_pid[order[0]]:
        order.pop()
    return order


def bounding_box(points):
    """(xmin, ymin, xmax, ymax) of a non-empty list of points."""
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    return min(xs), min(ys), max(xs), max(ys)


def cancel_pieces(pieces):
    """Net multiplicity of each undirected piece: {(u, v): m} with u < v, m != 0 (u -> v if m > 0)."""
    net = {}
    for a, b in pieces:
        key, step = ((a, b), 1) if a < b else ((b, a), -1)
        net[key] = net.get(key, 0) + step
    return {key: m for key, m in net.items() if m}


def trace_loops(edges, around):
    """Loops of the region's boundary: from each edge u -> v, go on along the first edge clockwise at v."""
    position = {}
    for v, (order, _) in around.items():
        for i, n in enumerate(order):
            position[(v, n)] = i
    unused = set(edges)
    loops = []
    for start in edges:
        if start not in unused:
            continue
        loop = []
        u, v = start
        while (u, v) in unused:
            unused.discard((u, v))
            loop.append(u)
            order, _ = around[v]
            w = order[position[(v, u)] - 1]  # first neighbour clockwise from the ray v -> u
            u, v = v, w
        loops.append(loop)
    return loops

