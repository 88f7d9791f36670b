import sys, timeit, statistics
sys.path.insert(0, __import__('os').path.dirname(__file__))
import cy, pb


import predicates.core
from predicates import orient2d
def naive(a, b, c):
    return (a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0])
a, b, c = (0.1, 0.2), (1.3, 0.7), (0.4, 1.9)
res = {}
for name, f in [("naive python", naive), ("C-API (ours)", orient2d), ("cython", cy.orient), ("pybind11", pb.orient), ("python filter", predicates.core._orient2d_python)]:
    ts = [min(timeit.repeat(lambda: f(a, b, c), number=100000, repeat=5)) / 100000 * 1e9 for _ in range(3)]
    res[name] = statistics.median(ts)
for k, v in res.items(): print(f"{k:15s} {v:7.1f} ns  {v / res['naive python']:.2f}x naive")
