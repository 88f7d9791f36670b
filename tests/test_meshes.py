"""Mesh objects and files: every format written (by the CLI's -o and by Triangulation.write) and
read back by a reader that is not ours (trimesh, meshio, shapely, numpy, Triangle's loader), with
the same vertex rows and triangles."""
import json
import sys
from fractions import Fraction

import numpy as np
import pytest

from earclip_exact import triangulate
from earclip_exact.cli import main
from earclip_exact.errors import InputError, OptionalDependencyError
from earclip_exact.io.meshes import SUFFIXES, write_mesh
from oracle import signed_area2

# A square with a hole, a collinear run on the bottom edge, a repeated vertex (row 5, unused)
# and coordinates that are not short decimals (a float third), so that precision shows.
THIRD = 1 / 3
RINGS = [[(0, 0), (1, 0), (2, 0), (4, 0), (4, 4), (4, 4), (0, 4)],
         [(1, 1), (1, 3), (3, 3 + THIRD), (3, 1)]]
FORMATS = ["json", "geojson", "wkt", "npz", "obj", "ply", "stl", "off", "vtk", "node", "ele", "poly"]


@pytest.fixture(scope="module")
def result():
    return triangulate(RINGS)


def polygon_file(tmp_path):
    path = tmp_path / "polygon.json"
    path.write_text(json.dumps(RINGS))
    return path


def area2(points):
    """Twice the area of a ring or triangle, exactly (the oracle for every area here)."""
    return abs(signed_area2([(Fraction(x), Fraction(y)) for x, y in points]))


REGION_AREA2 = area2(RINGS[0]) - area2(RINGS[1])


def triangle_coordinates(vertices, triangles):
    return np.asarray(vertices, dtype=np.float64)[:, :2][np.asarray(triangles)]


def read_back(path, suffix):
    """(vertices (k, 2) or None, triangles (m, 3) or None, coordinates (m, 3, 2)) by another reader."""
    if suffix == "json":
        document = json.loads(path.read_text())
        return document["vertices"], document["triangles"], None
    if suffix == "geojson":
        shapely_geometry = pytest.importorskip("shapely.geometry")
        features = json.loads(path.read_text())["features"]
        coords = [list(shapely_geometry.shape(f["geometry"]).exterior.coords)[:3] for f in features]
        indices = [[f["properties"][k] for k in ("v0", "v1", "v2")] for f in features]
        return None, indices, coords
    if suffix == "wkt":
        shapely_wkt = pytest.importorskip("shapely.wkt")
        geometry = shapely_wkt.loads(path.read_text())
        return None, None, [list(g.exterior.coords)[:3] for g in geometry.geoms]
    if suffix == "npz":
        with np.load(path) as data:
            return data["vertices"], data["triangles"], None
    if suffix in ("node", "ele", "poly"):
        base = path.with_suffix("")
        try:
            import triangle
        except ImportError:
            vertices = np.loadtxt(f"{base}.node", skiprows=1)[:, 1:3]
            triangles = np.loadtxt(f"{base}.ele", skiprows=1, dtype=np.int64).reshape(-1, 4)[:, 1:]
            return vertices, triangles, None
        data = triangle.load(str(base.parent), base.name)
        return data["vertices"], data["triangles"], None
    if suffix == "vtk":
        meshio = pytest.importorskip("meshio")
        mesh = meshio.read(path)
        return mesh.points, mesh.cells_dict["triangle"], None
    trimesh = pytest.importorskip("trimesh")
    mesh = trimesh.load(path, process=False, maintain_order=True, force="mesh")
    if suffix == "stl":  # no shared vertices in STL: compare the triangles' coordinates
        return None, None, mesh.vertices[mesh.faces][:, :, :2]
    return mesh.vertices, mesh.faces, None


@pytest.mark.parametrize("how", ["cli", "write"])
@pytest.mark.parametrize("suffix", FORMATS)
def test_round_trip(tmp_path, result, suffix, how):
    if suffix in ("obj", "ply", "stl", "off", "vtk"):
        pytest.importorskip("meshio")
    out = tmp_path / f"mesh.{suffix}"
    if how == "cli":
        assert main(["triangulate", str(polygon_file(tmp_path)), "-o", str(out)]) == 0
    else:
        written = result.write(out)  # a path-like
        assert str(out) in written
    vertices, triangles, coords = read_back(out, suffix)
    if vertices is not None:
        vertices = np.asarray(vertices, dtype=np.float64)[:, :2]
        assert vertices.shape == result.vertices.shape
        assert (vertices == result.vertices).all()  # exactly: float64 rows survive the file
        assert (vertices[:len(RINGS[0])] == np.array(RINGS[0], dtype=np.float64)).all()
    if triangles is not None:
        assert (np.asarray(triangles) == result.triangles).all()
    if coords is not None:
        assert (np.asarray(coords, dtype=np.float64)
                == triangle_coordinates(result.vertices, result.triangles)).all()


def test_triangle_poly_holds_the_boundary(tmp_path, result):
    write_mesh(tmp_path / "m.poly", result)
    lines = (tmp_path / "m.poly").read_text().split("\n")
    count = int(lines[1].split()[0])
    segments = {tuple(sorted(map(int, line.split()[1:3]))) for line in lines[2:2 + count]}
    # the oracle: the input rings' edges, split at the collinear vertices, repeated vertex dropped
    outer = [0, 1, 2, 3, 4, 6]
    hole = [7, 8, 9, 10]
    expected = {tuple(sorted((ring[i], ring[(i + 1) % len(ring)])))
                for ring in (outer, hole) for i in range(len(ring))}
    assert segments == expected
    markers = [int(line.split()[3]) for line in (tmp_path / "m.node").read_text().split("\n")[1:-1]]
    assert markers == [1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1]  # row 5 (the repeated vertex) is unused


def test_npz_and_json_keep_exact_new_vertices(tmp_path):
    # Two squares crossing: under "nonzero" their union, with two crossing points as new vertices.
    rings = [[(0, 0), (3, 0), (3, 3), (0, 3)], [(1, 1), (4, 1), (4, 4), (1, 4)]]
    t = triangulate(rings, fill_rule="nonzero")
    assert len(t.vertices) == 10
    write_mesh(tmp_path / "u.npz", t)
    with np.load(tmp_path / "u.npz") as data:
        exact = [(Fraction(x), Fraction(y)) for x, y in data["exact_new_vertices"].tolist()]
        assert int(data["n_input"]) == 8
    assert sorted(exact) == [(Fraction(1), Fraction(3)), (Fraction(3), Fraction(1))]
    write_mesh(tmp_path / "u.json", t)
    document = json.loads((tmp_path / "u.json").read_text())
    assert sorted(map(tuple, document["exact_new_vertices"])) == [("1", "3"), ("3", "1")]


def test_mesh_objects(result):
    trimesh = pytest.importorskip("trimesh")
    meshio = pytest.importorskip("meshio")
    shapely = pytest.importorskip("shapely")
    import shapely.geometry
    mesh = result.to_trimesh()
    assert isinstance(mesh, trimesh.Trimesh)
    assert (mesh.vertices[:, :2] == result.vertices).all() and (mesh.vertices[:, 2] == 0).all()
    assert (mesh.faces == result.triangles).all()
    m3, m2 = result.to_meshio(), result.to_meshio(dim=2)
    assert isinstance(m3, meshio.Mesh) and m3.points.shape == (11, 3) and m2.points.shape == (11, 2)
    assert (m2.cells_dict["triangle"] == result.triangles).all()
    multi = result.to_shapely()
    assert multi.geom_type == "MultiPolygon" and len(multi.geoms) == len(result)
    assert all(g.exterior.is_ccw for g in multi.geoms)
    assert sum(area2(g.exterior.coords[:3]) for g in multi.geoms) == REGION_AREA2
    assert shapely.geometry.shape(result).equals(multi)  # through __geo_interface__
    region = shapely.Polygon(RINGS[0], [RINGS[1]])
    assert shapely.unary_union(list(multi.geoms)).equals(region)


def test_geo_interface_reads_back_as_a_polygon(result):
    """The MultiPolygon of triangles is itself input: its shared edges cancel, the region remains."""
    again = triangulate(result)
    assert sum(area2([again.points[i] for i in tri]) for tri in again.triangles.tolist()) == REGION_AREA2
    geo = result.__geo_interface__
    assert geo["type"] == "MultiPolygon" and len(geo["coordinates"]) == len(result)


def test_unknown_suffix_fails_before_work(tmp_path, capsys):
    out = tmp_path / "mesh.xyz"
    assert main(["triangulate", str(polygon_file(tmp_path)), "-o", str(out)]) == 2
    error = capsys.readouterr().err
    assert "'.xyz'" in error and ".obj" in error and "triangulating" not in error
    assert not out.exists()
    with pytest.raises(InputError):
        write_mesh(tmp_path / "noext", triangulate(RINGS))
    assert set(FORMATS) == {s[1:] for s in SUFFIXES}


def test_missing_meshio_says_what_to_install(tmp_path, monkeypatch, result, capsys):
    monkeypatch.setitem(sys.modules, "meshio", None)  # import meshio now raises ImportError
    with pytest.raises(OptionalDependencyError, match=r"earclip-exact\[mesh\]"):
        write_mesh(tmp_path / "m.obj", result)
    with pytest.raises(ImportError):
        result.to_meshio()
    assert main(["triangulate", str(polygon_file(tmp_path)), "-o", str(tmp_path / "m.ply")]) == 2
    assert "pip install" in capsys.readouterr().err
