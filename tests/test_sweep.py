"""The crossing sweep agrees with a brute-force all-pairs check on random segment sets."""
from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from earclip_exact.triangulator.sweep import SweepInconsistent, first_crossing


def cross(a, b, c, d):
    """Proper crossing by Fraction cross products (independent of predicates)."""
    def o(p, q, r):
        v = (Fraction(q[0]) - p[0]) * (Fraction(r[1]) - p[1]) - (Fraction(q[1]) - p[1]) * (Fraction(r[0]) - p[0])
        return (v > 0) - (v < 0)
    o1, o2, o3, o4 = o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b)
    return o1 * o2 < 0 and o3 * o4 < 0


def on_open_segment(p, a, b):
    v = (Fraction(b[0]) - a[0]) * (Fraction(p[1]) - a[1]) - (Fraction(b[1]) - a[1]) * (Fraction(p[0]) - a[0])
    return v == 0 and p != a and p != b and min(a, b) <= p <= max(a, b)


segments_strategy = st.lists(
    st.tuples(st.tuples(st.integers(0, 6), st.integers(0, 6)),
              st.tuples(st.integers(0, 6), st.integers(0, 6))).filter(lambda s: s[0] != s[1]),
    min_size=1, max_size=12, unique=True)


@given(segments_strategy)
@settings(max_examples=600, deadline=None)
def test_sweep_matches_all_pairs(segments):
    endpoints = {p for s in segments for p in s}
    if any(on_open_segment(p, a, b) for a, b in segments for p in endpoints):
        return  # outside the sweep's precondition: no endpoint inside another segment
    if len({frozenset(s) for s in segments}) < len(segments):
        return
    expected = any(cross(*segments[i], *segments[j])
                   for i in range(len(segments)) for j in range(i + 1, len(segments)))
    try:
        found = first_crossing(segments, lambda i, j: cross(*segments[i], *segments[j]))
    except SweepInconsistent:
        assert expected  # the order can only break down when segments cross
        return
    assert (found is not None) == expected
    if found is not None:
        assert cross(*segments[found[0]], *segments[found[1]])


@given(segments_strategy)
@settings(max_examples=400, deadline=None)
def test_batch_crossing_check_matches_all_pairs(segments):
    from earclip_exact.triangulator.boundary import _find_crossing_batch
    points = sorted({(float(x), float(y)) for s in segments for x, y in s})
    pid = {p: k for k, p in enumerate(points)}
    edges = [(pid[tuple(map(float, a))], pid[tuple(map(float, b))]) for a, b in segments]
    expected = any(cross(*segments[i], *segments[j])
                   for i in range(len(segments)) for j in range(i + 1, len(segments)))
    found = _find_crossing_batch(edges, points)
    if found is False:
        return  # too crowded for the batch: the sweep decides (tested above)
    assert (found is not None) == expected
    if found is not None:
        assert cross(*segments[found[0]], *segments[found[1]])
