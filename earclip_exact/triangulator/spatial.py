"""A uniform grid of buckets over float approximations of the coordinates: a candidate filter only.

The cell of a coordinate is a monotone function of it (halving, subtracting the minimum, scaling by
a positive constant and truncating are all monotone in floating point, and so is rounding an
exact number to float). Hence a point inside a closed box always lands in a cell inside the box's
cell range: a query returns a superset of the true answers, and exact predicates decide the rest.
"""
import math
import sys


_FLOAT_MAX = sys.float_info.max


def _approx(value):
    """Float approximation of an exact number (monotone in the value), clamped to the float range."""
    if type(value) is float:
        return value
    try:
        return float(value)
    except OverflowError:
        return _FLOAT_MAX if value > 0 else -_FLOAT_MAX


class Grid:
    """Buckets of integer ids over the cells of a box.

    Parameters
    ----------
    xmin, ymin, xmax, ymax : float
        The box (float approximations are fine: ``cell_range`` clamps).
    count : int
        About how many items will be stored; the grid has about that many cells.
    """

    def __init__(self, xmin, ymin, xmax, ymax, count):
        side = max(1, int(math.sqrt(max(count, 1))))
        self.side = side
        self.hx0 = _approx(xmin) * 0.5
        self.hy0 = _approx(ymin) * 0.5
        width = _approx(xmax) * 0.5 - self.hx0
        height = _approx(ymax) * 0.5 - self.hy0
        self.sx = side / width if width > 0 else 0.0
        self.sy = side / height if height > 0 else 0.0
        if not math.isfinite(self.sx):  # a width below the float range: one column
            self.sx = 0.0
        if not math.isfinite(self.sy):
            self.sy = 0.0
        self.cells = {}

    def column(self, x):
        v = (_approx(x) * 0.5 - self.hx0) * self.sx
        return int(v) if 0 < v < self.side else (0 if not v > 0 else self.side - 1)

    def row(self, y):
        v = (_approx(y) * 0.5 - self.hy0) * self.sy
        return int(v) if 0 < v < self.side else (0 if not v > 0 else self.side - 1)

    def add_point(self, item, x, y):
        key = self.column(x) * self.side + self.row(y)
        bucket = self.cells.get(key)
        if bucket is None:
            self.cells[key] = [item]
        else:
            bucket.append(item)

    def add_box(self, item, x0, y0, x1, y1):
        """Store item in every cell that the closed box [x0, x1] x [y0, y1] touches (x0 <= x1, y0 <= y1)."""
        cells = self.cells
        side = self.side
        r0, r1 = self.row(y0), self.row(y1)
        for i in range(self.column(x0), self.column(x1) + 1):
            base = i * side
            for j in range(r0, r1 + 1):
                bucket = cells.get(base + j)
                if bucket is None:
                    cells[base + j] = [item]
                else:
                    bucket.append(item)

    def _buckets(self, x0, y0, x1, y1):
        """(key, bucket) for the non-empty cells that the closed box touches."""
        cells = self.cells
        side = self.side
        r0, r1 = self.row(y0), self.row(y1)
        for i in range(self.column(x0), self.column(x1) + 1):
            base = i * side
            for j in range(r0, r1 + 1):
                bucket = cells.get(base + j)
                if bucket:
                    yield base + j, bucket

    def query_box(self, x0, y0, x1, y1):
        """Yield the ids stored in cells that the closed box touches (ids in several cells repeat)."""
        for _, bucket in self._buckets(x0, y0, x1, y1):
            yield from bucket

    def query_box_kept(self, x0, y0, x1, y1, keep):
        """Like query_box, but drops for good the ids for which keep(id) is false: for sets that
        only shrink, such as an ear clipper's reflex nodes."""
        for key, bucket in self._buckets(x0, y0, x1, y1):  # looks cells up by key: safe to edit
            kept = [q for q in bucket if keep(q)]
            if len(kept) != len(bucket):
                if kept:
                    self.cells[key] = kept
                else:
                    del self.cells[key]
            yield from kept

    def column_bucket_lists(self, row, first_column, last_column):
        """The non-empty buckets of one row, from first_column down to last_column (descending)."""
        cells = self.cells
        side = self.side
        for i in range(first_column, last_column - 1, -1):
            bucket = cells.get(i * side + row)
            if bucket:
                yield i, bucket
