"""Typed usage of the public API, checked by ``mypy --strict`` in CI (.ci/run) and run by
tests/test_typing.py. Each assignment to an annotated name is a claim about a return type."""
from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np
import numpy.typing as npt

import earclip_exact
from earclip_exact import InputError, InvalidPolygonError, Triangulation, earcut, triangulate
from earclip_exact import (ValidationReport, check_rounded, check_triangulation, is_valid_triangulation,
                           quality_report, refine, triangulate_float64, triangulate_rings, validate)
from earclip_exact.earcut_compat import Flattened, deviation, flatten, triangulate_int32
from earclip_exact.io.meshes import geojson_document, write_mesh
from earclip_exact.trimesh import triangulate_polygon
from earclip_exact.types import FillRule

SQUARE = [[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (1, 2), (2, 2)]]


def use_triangulate() -> int:
    t: Triangulation = triangulate(SQUARE)
    vertices: npt.NDArray[np.float64] = t.vertices
    triangles: npt.NDArray[np.int64] = t.triangles
    exact: list[tuple[Fraction, Fraction]] = t.exact_vertices
    flat: list[int] = t.flat()
    rule: FillRule = "evenodd"
    union: Triangulation = triangulate_rings(SQUARE, rule, refine=True)
    with_point = triangulate(SQUARE, points=[(3, 3)], fill_rule=None)
    geo: dict[str, Any] = t.__geo_interface__
    assert len(vertices) == len(exact) and triangles.shape[1] == 3 and len(geo["coordinates"]) == len(t)
    return len(flat) + len(union) + len(with_point) + earclip_exact.triangulate([np.eye(3)[:, :2]]).n_input


def use_validate_and_refine() -> bool:
    t = triangulate(SQUARE)
    report: ValidationReport = validate(SQUARE, t.triangles)
    ok: bool = is_valid_triangulation(SQUARE, t.triangles, allow_steiner=False)
    checked: ValidationReport = check_triangulation(SQUARE, t.triangles, t.vertices)
    refined: Triangulation = refine(t)
    figures: dict[str, Any] = quality_report(refined)
    rounded = check_rounded(triangulate_rings(SQUARE, "evenodd"))
    return (bool(report.valid) and ok and bool(checked.valid) and figures["triangles"] == 7
            and bool(rounded.valid))


def use_earcut() -> float:
    data: Flattened = flatten([[[0, 0], [4, 0], [4, 4], [0, 4]], [[1, 1]]])
    indices: list[int] = earcut(data["vertices"], data["holes"], data["dimensions"])
    out: npt.NDArray[np.uint32] = triangulate_float64(np.array([[0.0, 0], [1, 0], [1, 1]]), [3])
    ints: npt.NDArray[np.uint32] = triangulate_int32(np.array([[0, 0], [1, 0], [1, 1]], dtype=np.int32),
                                                     np.array([3], dtype=np.uint32))
    error: float = deviation(data["vertices"], data["holes"], 2, indices)
    return error + len(out) + len(ints)


def use_errors() -> str:
    try:
        triangulate([[(0, 0), (2, 2), (2, 0), (0, 2)]])
    except InvalidPolygonError as bad:
        witness: tuple[Fraction, Fraction] = bad.witness
        winding: int = bad.winding
        return f"{witness} {winding}"
    except InputError as unusable:
        where: str | None = unusable.where
        return str(where)
    return ""


def use_meshes(folder: str) -> list[str]:
    t = triangulate(SQUARE)
    document: dict[str, Any] = geojson_document(t)
    vertices, faces = triangulate_polygon({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, 1]]]})
    v: npt.NDArray[np.float64] = vertices
    f: npt.NDArray[np.int64] = faces
    assert len(document["features"]) == len(t) and len(v) == 3 and len(f) == 1
    return write_mesh(f"{folder}/square.npz", t) + t.write(f"{folder}/square.wkt")
