"""earclip_exact.trimesh: trimesh's triangulate_polygon to the letter, and extrusions that close.

The oracle for every volume: the polygon's area from its rings with Fractions, times the height;
the mesh's volume is recomputed exactly from its float vertices (divergence theorem, Fractions),
so "equal" means equal, not close.
"""
import inspect
from fractions import Fraction

import numpy as np
import pytest

from earclip_exact.errors import InputError, InvalidPolygonError

trimesh = pytest.importorskip("trimesh")
shapely = pytest.importorskip("shapely")
from shapely.geometry import MultiPolygon, Polygon  # noqa: E402

from earclip_exact import trimesh as engine  # noqa: E402


@pytest.fixture
def installed():
    engine.install()
    yield
    engine.uninstall()


def ring_area(ring):
    """Exact signed area of a ring (shoelace with Fractions)."""
    pts = [(Fraction(x), Fraction(y)) for x, y in ring]
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1])) / 2


def exact_area(polygon):
    polygons = polygon.geoms if polygon.geom_type == "MultiPolygon" else [polygon]
    return sum(abs(ring_area(p.exterior.coords[:-1])) - sum(abs(ring_area(h.coords[:-1]))
                                                            for h in p.interiors)
               for p in polygons)


def exact_volume(mesh):
    """Sum of det(a, b, c) / 6 over the faces, every coordinate read exactly."""
    v = [[Fraction(c) for c in row] for row in mesh.vertices.tolist()]
    total = Fraction(0)
    for a, b, c in mesh.faces.tolist():
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = v[a], v[b], v[c]
        total += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
    return total / 6


# Polygons with holes and collinear runs (each an input earcut-based engines simplify).
THIRD = 1 / 3
POLYGONS = {
    "square_with_collinear_runs": Polygon([(0, 0), (1, 0), (2, 0), (3, 0), (3, 1), (3, 2), (3, 3),
                                           (0, 3), (0, 1.5)]),
    "square_with_hole_and_runs": Polygon(
        [(0, 0), (2, 0), (4, 0), (4, 4), (2, 4), (0, 4)],
        [[(1, 1), (1, 2), (1, 3), (2, 3), (3, 3), (3, 1), (2, 1)]]),
    "two_holes_float_coordinates": Polygon(
        [(0, 0), (10, 0), (10, 10 * THIRD), (10, 20 * THIRD), (10, 10), (0, 10)],
        [[(1, 1), (1, 4), (4, 4), (4, 1)], [(6, 6), (9, 6), (9, 9), (7.5, 9), (6, 9)]]),
    "hole_touching_outer": Polygon([(0, 0), (6, 0), (6, 6), (0, 6)],
                                   [[(3, 0), (4, 2), (2, 2)]]),
    "comb": Polygon([(0, 0), (7, 0), (7, 3)] + [(x, y) for k in range(6, 0, -2)
                                                   for x, y in ((k, 3), (k, 1), (k - 1, 1), (k - 1, 3))]
                    + [(0, 3)]),
    "multipolygon_touching": MultiPolygon([Polygon([(0, 0), (2, 0), (2, 2), (0, 2)]),
                                           Polygon([(2, 2), (4, 2), (3, 2.5), (4, 4), (2, 4)])]),
    "repeated_vertices": Polygon([(0, 0), (0, 0), (4, 0), (4, 4), (4, 4), (0, 4)]),
}


# Touching at a point makes the solid pinch along a vertical edge of four faces: closed and
# consistently oriented, but not a manifold, so trimesh's is_watertight is rightly False there.
PINCHED = {"hole_touching_outer", "multipolygon_touching"}


def directed_edges_balance(mesh):
    """Every edge used as often in one direction as in the other: a closed oriented surface."""
    from collections import Counter
    edges = Counter((a, b) for f in mesh.faces.tolist() for a, b in zip(f, f[1:] + f[:1]))
    return all(edges[(b, a)] == n for (a, b), n in edges.items())


def test_signature_and_return_value_as_trimesh():
    ours = inspect.signature(engine.triangulate_polygon)
    theirs = inspect.signature(trimesh.creation.triangulate_polygon)
    assert [(p.name, p.kind, p.default) for p in ours.parameters.values()] == \
        [(p.name, p.kind, p.default) for p in theirs.parameters.values()]
    vertices, faces = engine.triangulate_polygon(POLYGONS["square_with_hole_and_runs"])
    assert vertices.dtype == np.float64 and vertices.ndim == 2 and vertices.shape[1] == 2
    assert faces.dtype == np.int64 and faces.ndim == 2 and faces.shape[1] == 3
    for empty in (Polygon(), None, MultiPolygon()):
        vertices, faces = engine.triangulate_polygon(empty)
        assert vertices.shape == (0, 2) and faces.shape == (0, 3)
        assert vertices.dtype == np.float64 and faces.dtype == np.int64


@pytest.mark.parametrize("name", sorted(POLYGONS))
def test_vertices_are_the_rings_without_closing_points(name):
    polygon = POLYGONS[name]
    vertices, faces = engine.triangulate_polygon(polygon)
    parts = polygon.geoms if polygon.geom_type == "MultiPolygon" else [polygon]
    rows = [p for part in parts for ring in [part.exterior, *part.interiors] for p in ring.coords[:-1]]
    assert vertices.tolist() == [list(p) for p in rows]
    area2 = sum(abs((b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0])
                for a, b, c in ([np.array([Fraction(x) for x in vertices[i]]) for i in f]
                                for f in faces.tolist()))
    assert area2 == 2 * exact_area(polygon)


@pytest.mark.parametrize("height", [3, 0.5, -2])
@pytest.mark.parametrize("name", sorted(POLYGONS))
def test_extrusion_is_watertight_with_the_exact_volume(installed, name, height):
    polygon = POLYGONS[name]
    mesh = trimesh.creation.extrude_polygon(polygon, height=height)
    assert directed_edges_balance(mesh)
    assert (mesh.is_watertight and mesh.is_winding_consistent) is (name not in PINCHED)
    assert exact_volume(mesh) == exact_area(polygon) * abs(Fraction(height))


def test_install_reaches_every_trimesh_caller_and_uninstall_restores(installed):
    polygon = POLYGONS["square_with_hole_and_runs"]
    assert engine.is_installed()
    engine.install()  # idempotent: still one layer over trimesh's own function
    original = getattr(trimesh.creation.triangulate_polygon, "_earclip_exact_original")
    assert not hasattr(original, "_earclip_exact_original")
    ours = engine.triangulate_polygon(polygon)
    via_trimesh = trimesh.creation.triangulate_polygon(polygon)
    assert all((a == b).all() for a, b in zip(ours, via_trimesh))
    engine.uninstall()
    assert trimesh.creation.triangulate_polygon is original and not engine.is_installed()


def test_path2d_triangulate_uses_it(installed):
    pytest.importorskip("networkx")  # trimesh's paths need networkx and rtree
    pytest.importorskip("rtree")
    polygon = POLYGONS["square_with_hole_and_runs"]
    # Path2D.triangulate imports triangulate_polygon from trimesh.creation at call time
    vertices, faces = trimesh.load_path(polygon).triangulate()
    assert len(faces) == len(engine.triangulate_polygon(polygon)[1])


def test_other_engines_still_reach_trimesh(installed):
    pytest.importorskip("mapbox_earcut")
    polygon = Polygon([(0, 0), (4, 0), (4, 4), (0, 4)])
    original = getattr(trimesh.creation.triangulate_polygon, "_earclip_exact_original")
    theirs = original(polygon, engine="earcut")
    for function in (trimesh.creation.triangulate_polygon, engine.triangulate_polygon):
        got = function(polygon, engine="earcut")
        assert (np.asarray(got[0]) == theirs[0]).all() and (np.asarray(got[1]) == theirs[1]).all()


def test_revolve_cap_keeps_the_vertices(installed):
    # revolve's cap triangulates the profile with force_vertices=True and reuses its indices
    profile = [(0, 0), (1, 0), (2, 0), (2, 1), (1, 2), (0, 2)]  # a collinear run on the axis side
    mesh = trimesh.creation.revolve(profile, angle=np.pi, cap=True, sections=8)
    assert mesh.is_watertight and directed_edges_balance(mesh)


def test_slice_caps_keep_the_vertices(installed):
    pytest.importorskip("scipy")  # slice_mesh_plane's cap looks vertices up in a KD-tree
    pytest.importorskip("networkx")
    box = trimesh.creation.box(extents=(2, 2, 2))
    half = trimesh.intersections.slice_mesh_plane(box, plane_normal=[0, 0, 1], plane_origin=[0, 0, 0],
                                                  cap=True)
    assert half.is_watertight and exact_volume(half) == 4


def test_options_and_errors():
    crossing = {"type": "Polygon", "coordinates": [[[0, 0], [2, 2], [2, 0], [0, 2]]]}
    with pytest.raises(InvalidPolygonError):
        engine.triangulate_polygon(crossing)
    vertices, faces = engine.triangulate_polygon(crossing, fill_rule="nonzero")
    assert len(vertices) == 5  # the crossing point, a new vertex
    with pytest.raises(ValueError, match="force_vertices"):
        engine.triangulate_polygon(crossing, force_vertices=True, fill_rule="nonzero")
    square = Polygon([(0, 0), (1, 0), (1, 1), (0, 1)])
    assert len(engine.triangulate_polygon(square, triangle_args="pzQ")[1]) == 2
    with pytest.raises(ValueError, match="'q'"):
        engine.triangulate_polygon(square, triangle_args="pq30")
    with pytest.raises(InputError, match="LineString"):
        engine.triangulate_polygon(shapely.LineString([(0, 0), (1, 1)]))
    # keywords meant for trimesh.Trimesh (extrude_polygon passes them on to both) are ignored
    assert len(engine.triangulate_polygon(square, process=False, validate=True)[1]) == 2
    with_z = Polygon([(0, 0, 5), (2, 0, 5), (2, 2, 5), (0, 2, 5)])  # z is dropped, as trimesh's 2-D
    vertices, faces = engine.triangulate_polygon(with_z)
    assert vertices.shape == (4, 2) and len(faces) == 2
    exact = {"type": "Polygon", "coordinates": [[[0, 0], [Fraction(1, 3), 0], [1, 1], [0, 0]]]}
    vertices, faces = engine.triangulate_polygon(exact)  # Fractions are read exactly, then rounded
    assert vertices[1, 0] == 1 / 3 and len(faces) == 1
    nan = {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [float("nan"), 1]]]}
    with pytest.raises(InputError):
        engine.triangulate_polygon(nan)
