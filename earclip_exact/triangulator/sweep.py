"""Does any pair of segments cross? A Shamos-Hoey sweep with exact comparisons.

The segments may share endpoints and may touch only there (no point of one lies in the open
interior of another); the question is whether two of them cross properly. Events are the
endpoints in lexicographic (x, then y) order, which is a vertical sweep line turned by an
infinitesimal angle, so vertical segments need no special case. Two segments alive at the same
time are ordered by the later of their left endpoints: that point lies above or below the other
segment (one exact orient2d), or both start there and their directions decide. This order is
consistent until the leftmost crossing, and that crossing's two segments are neighbours in it at
some event before it, which is where they are tested. Should the order ever be found inconsistent
(a segment not where the search expects it), the caller falls back to checking candidate pairs.
"""
from bisect import bisect_left

from predicates import orient2d


class SweepInconsistent(Exception):
    """The sweep order broke down; use a slower method."""


class _Segment:
    __slots__ = ("left", "right", "index")

    def __init__(self, left, right, index):
        self.left = left
        self.right = right
        self.index = index

    def __lt__(self, other):
        """True when self lies below other where both are alive."""
        if self.left == other.left:
            return orient2d(self.left, other.right, self.right) < 0
        if self.left > other.left:  # self starts later: is its start below other?
            return orient2d(other.left, other.right, self.left) < 0
        return orient2d(self.left, self.right, other.left) > 0  # other starts above self


def first_crossing(segments, crosses):
    """Indices of two segments that cross, or None.

    Parameters
    ----------
    segments : list of (point, point)
        Exact endpoints; each segment has two different endpoints.
    crosses : callable
        ``crosses(i, j)`` decides exactly whether segments i and j cross properly.

    Raises
    ------
    SweepInconsistent
        If the sweep order cannot be maintained.
    """
    items = []
    for k, (p, q) in enumerate(segments):
        items.append(_Segment(p, q, k) if p < q else _Segment(q, p, k))
    starts = sorted(items, key=lambda s: (s.left, s.right))
    ends = sorted(items, key=lambda s: s.right)
    status = []
    i = j = 0
    count = len(items)
    while i < count or j < count:
        # the next event point: the smaller of the next start and the next end
        if j < count and (i >= count or ends[j].right <= starts[i].left):
            point = ends[j].right
        else:
            point = starts[i].left
        while j < count and ends[j].right == point:
            s = ends[j]
            j += 1
            k = bisect_left(status, s)
            if k >= len(status) or status[k] is not s:
                raise SweepInconsistent("a segment is not where the sweep order puts it")
            del status[k]
            if 0 < k < len(status) and crosses(status[k - 1].index, status[k].index):
                return status[k - 1].index, status[k].index
        while i < count and starts[i].left == point:
            s = starts[i]
            i += 1
            k = bisect_left(status, s)
            status.insert(k, s)
            if k > 0 and crosses(status[k - 1].index, s.index):
                return status[k - 1].index, s.index
            if k + 1 < len(status) and crosses(s.index, status[k + 1].index):
                return s.index, status[k + 1].index
    return None
