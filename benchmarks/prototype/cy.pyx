# cython: language_level=3, boundscheck=False, wraparound=False
cdef extern from "shewchuk.hpp" namespace "shewchuk":
    int orient2d(double, double, double, double, double, double)
def orient(tuple a, tuple b, tuple c):
    return orient2d(a[0], a[1], b[0], b[1], c[0], c[1])
