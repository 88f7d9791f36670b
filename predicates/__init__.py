"""Exact 2-D geometric predicates: a float filter with a proven error bound, exact arithmetic behind it.

Public API: ``Sign``, ``orient2d``, ``incircle``, their batch forms, the derived tests an ear
clipper and a validator need (segments, triangles, sectors, ring orientation), and exact
conversions. Nothing here imports the rest of the project.
"""
from ._exact import fraction_point, to_exact, to_float, to_fraction
from ._sign import Sign
from .batch import incircle_batch, orient2d_batch
from .core import ccwerrboundA, iccerrboundA, incircle, orient2d
from .area import ring_orientation, ring_orientations
from .derived import (SectorLocation, SegmentIntersection, SegmentLocation, TriangleLocation,
                      classify_segments, compare_xy, intersection_point, locate_in_sector,
                      locate_point_segment, on_open_segment, point_in_triangle, same_point,
                      segments_cross)
from .errors import PredicateInputError

__all__ = [
    "Sign", "PredicateInputError", "orient2d", "incircle", "orient2d_batch", "incircle_batch",
    "ccwerrboundA", "iccerrboundA",
    "SegmentLocation", "TriangleLocation", "SegmentIntersection", "SectorLocation",
    "same_point", "compare_xy", "locate_point_segment", "on_open_segment", "point_in_triangle",
    "classify_segments", "segments_cross", "locate_in_sector", "intersection_point",
    "ring_orientation", "ring_orientations",
    "to_exact", "to_fraction", "to_float", "fraction_point",
]
