"""The whole contract of triangulate on one input, checked by the validator and the Fraction oracle.

Shared by the property and degeneracy tests.
"""
from earclip_exact import triangulate, validate
from earclip_exact.errors import InvalidPolygonError
from oracle import on_some_edge, region_area2, triangles_area2, winding_number


def check(rings):
    """The whole contract on one input: valid, conforming, exact area; or a true witness."""
    try:
        result = triangulate(rings)
    except InvalidPolygonError as error:
        assert not on_some_edge(error.witness, rings)
        assert winding_number(error.witness, rings) == error.winding
        assert error.winding not in (0, 1)
        return None
    report = validate(rings, result.triangles)
    assert report.valid, report.defects[:3]
    assert not report.steiner_points
    assert report.conforming, (report.t_junctions[:3], report.boundary_corners_missing[:3])
    assert triangles_area2(result.points, result.triangles.tolist()) == region_area2(rings)
    return result
