"""Candidate (box, point) pairs from a uniform grid, vectorized with numpy: a filter, never a decision.

Cells are computed by the same monotone formula for points and for box corners (halve, subtract
the halved minimum, scale by a positive constant, truncate), so a point inside a closed box always
lands in a cell of the box's cell range; exact predicates then decide on the candidates.
"""
import numpy as np

_CHUNK = 1 << 20  # cells expanded at once


def _cells(values, low, scale, side):
    cells = ((values * 0.5 - low) * scale).astype(np.int64)
    return np.clip(cells, 0, side - 1)


def _frame(xmin, ymin, xmax, ymax, side):
    """Halved minima and scales of a side x side grid over a box (a zero or sub-float range: one cell)."""
    hx0, hy0 = xmin * 0.5, ymin * 0.5
    width, height = xmax * 0.5 - hx0, ymax * 0.5 - hy0
    with np.errstate(over="ignore"):
        sx = side / width if width > 0 else 0.0
        sy = side / height if height > 0 else 0.0
    return hx0, hy0, (float(sx) if np.isfinite(sx) else 0.0), (float(sy) if np.isfinite(sy) else 0.0)


def _box_cells(boxes, hx0, hy0, sx, sy, side):
    """First column, first row, rows spanned and cells spanned by each box."""
    c0 = _cells(boxes[:, 0], hx0, sx, side)
    c1 = _cells(boxes[:, 2], hx0, sx, side)
    r0 = _cells(boxes[:, 1], hy0, sy, side)
    r1 = _cells(boxes[:, 3], hy0, sy, side)
    rows = r1 - r0 + 1
    return c0, r0, rows, (c1 - c0 + 1) * rows


def iter_box_point_pairs(boxes, xy):
    """The (box index, point index) pairs whose grid cells meet, in chunks of bounded size.

    Parameters
    ----------
    boxes : ndarray, shape (m, 4)
        Closed boxes ``x0, y0, x1, y1`` with x0 <= x1, y0 <= y1 (finite float64).
    xy : ndarray, shape (n, 2)
        Points (finite float64).
    """
    m, n = len(boxes), len(xy)
    if m == 0 or n == 0:
        return
    side = max(1, int(np.sqrt(n)))
    hx0, hy0, sx, sy = _frame(xy[:, 0].min(), xy[:, 1].min(), xy[:, 0].max(), xy[:, 1].max(), side)
    point_cell = _cells(xy[:, 0], hx0, sx, side) * side + _cells(xy[:, 1], hy0, sy, side)
    order = np.argsort(point_cell, kind="stable")
    sorted_cells = point_cell[order]
    c0, r0, rows, counts = _box_cells(boxes, hx0, hy0, sx, sy, side)
    # Boxes go in chunks of about _CHUNK cells, so long edges cost time, never unbounded memory.
    total = np.cumsum(counts)
    start = 0
    while start < m:
        stop = max(start + 1, int(np.searchsorted(total, total[start] - counts[start] + _CHUNK, "right")))
        part = np.arange(start, stop, dtype=np.int64)
        start = stop
        cnt = counts[part]
        box_of = np.repeat(part, cnt)
        local = np.arange(len(box_of), dtype=np.int64) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        cell = (c0[box_of] + local // rows[box_of]) * side + r0[box_of] + local % rows[box_of]
        lo = np.searchsorted(sorted_cells, cell, "left")
        hits = np.searchsorted(sorted_cells, cell, "right") - lo
        pair_box = np.repeat(box_of, hits)
        within = np.arange(len(pair_box), dtype=np.int64) - np.repeat(np.cumsum(hits) - hits, hits)
        yield pair_box, order[np.repeat(lo, hits) + within]


def box_box_pairs(boxes, max_per_cell=64):
    """Pairs (i < j) of boxes that share a grid cell, as two int64 arrays; None when too crowded.

    The grid has about one cell per box. Returns None when some cell holds more than
    `max_per_cell` boxes or the pairs would number more than 16 a box, where pairing by cells
    stops paying (long edges); callers then use a sweep instead.
    """
    m = len(boxes)
    empty = np.zeros(0, dtype=np.int64)
    if m < 2:
        return empty, empty
    side = max(1, int(np.sqrt(m)))
    hx0, hy0, sx, sy = _frame(boxes[:, 0].min(), boxes[:, 1].min(), boxes[:, 2].max(), boxes[:, 3].max(), side)
    c0, r0, rows, counts = _box_cells(boxes, hx0, hy0, sx, sy, side)
    if counts.sum() > 64 * m:
        return None
    box_of = np.repeat(np.arange(m, dtype=np.int64), counts)
    local = np.arange(len(box_of), dtype=np.int64) - np.repeat(np.cumsum(counts) - counts, counts)
    cell = (c0[box_of] + local // rows[box_of]) * side + r0[box_of] + local % rows[box_of]
    order = np.argsort(cell, kind="stable")
    cell, box_of = cell[order], box_of[order]
    occupancy = np.unique(cell, return_counts=True)[1]
    if occupancy.max() > max_per_cell or int((occupancy * (occupancy - 1) // 2).sum()) > 16 * m:
        return None  # crowded cells: pairs would cost more than a sweep
    firsts, seconds = [], []
    for d in range(1, int(occupancy.max())):
        same = cell[d:] == cell[:-d]
        firsts.append(box_of[:-d][same])
        seconds.append(box_of[d:][same])
    if not firsts:
        return empty, empty
    i = np.concatenate(firsts)
    j = np.concatenate(seconds)
    lo, hi = np.minimum(i, j), np.maximum(i, j)
    key = np.unique(lo * m + hi)
    return key // m, key % m
