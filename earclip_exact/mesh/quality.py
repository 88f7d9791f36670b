"""Triangle quality figures for people: angles, aspect ratios, edge length (floats, no decisions).

The aspect ratio of a triangle is its longest edge divided by its shortest altitude,
``L_max**2 / (2 * area)``: 2/sqrt(3) ~ 1.155 for an equilateral triangle, unbounded for a sliver.
Everything here is computed in float64 from ``Triangulation.vertices``; it reports, it never
decides geometry.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from ..result import Triangulation

BIN_DEGREES = 10
N_BINS = 180 // BIN_DEGREES


def quality_report(triangulation: Triangulation) -> dict[str, Any]:
    """Minimum and maximum angle, angle histogram, aspect ratios and total edge length.

    Parameters
    ----------
    triangulation : Triangulation

    Returns
    -------
    dict
        ``triangles`` (count), ``min_angle`` and ``max_angle`` (degrees; None without triangles),
        ``angle_histogram`` (counts of the 3m angles in 10-degree bins [0, 10), ..., [170, 180]),
        ``aspect_min``, ``aspect_median``, ``aspect_max`` (longest edge / shortest altitude),
        ``total_edge_length`` (each edge counted once).

    Examples
    --------
    >>> from earclip_exact.api import triangulate
    >>> r = quality_report(triangulate([[(0, 0), (2, 0), (2, 2), (0, 2)]]))
    >>> r["triangles"], round(r["min_angle"], 6), round(r["max_angle"], 6), r["angle_histogram"][4]
    (2, 45.0, 90.0, 4)
    >>> round(r["aspect_max"], 6), round(r["total_edge_length"], 6)
    (2.0, 10.828427)
    """
    triangles = np.asarray(triangulation.triangles, dtype=np.int64).reshape(-1, 3)
    corners = np.asarray(triangulation.vertices, dtype=np.float64)[triangles]  # (m, 3, 2)
    report = {"triangles": len(triangles), "min_angle": None, "max_angle": None,
              "angle_histogram": [0] * N_BINS, "aspect_min": None, "aspect_median": None,
              "aspect_max": None, "total_edge_length": measure_edge_length(triangulation)}
    if not len(triangles):
        return report
    angles = measure_angles(corners)
    aspects = measure_aspect_ratios(corners)
    bins = np.minimum((angles // BIN_DEGREES).astype(np.int64), N_BINS - 1)
    report.update(min_angle=float(angles.min()), max_angle=float(angles.max()),
                  angle_histogram=np.bincount(bins.ravel(), minlength=N_BINS).tolist(),
                  aspect_min=float(aspects.min()), aspect_median=float(np.median(aspects)),
                  aspect_max=float(aspects.max()))
    return report


def measure_angles(corners):
    """The (m, 3) interior angles in degrees, angle k at corner k, from atan2(|cross|, dot)."""
    u = np.roll(corners, -1, axis=1) - corners
    v = np.roll(corners, 1, axis=1) - corners
    cross = np.abs(u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0])
    dot = (u * v).sum(axis=2)
    return np.degrees(np.arctan2(cross, dot))


def measure_aspect_ratios(corners):
    """Longest edge over shortest altitude, L_max**2 / (2 * area), per triangle (inf for area 0)."""
    edges = np.roll(corners, -1, axis=1) - corners
    longest2 = (edges ** 2).sum(axis=2).max(axis=1)
    area2 = np.abs(edges[:, 0, 0] * edges[:, 1, 1] - edges[:, 0, 1] * edges[:, 1, 0])
    with np.errstate(divide="ignore"):
        return longest2 / area2


def measure_edge_length(triangulation):
    """Total length of the distinct edges (an edge shared by two triangles counts once)."""
    triangles = np.asarray(triangulation.triangles, dtype=np.int64).reshape(-1, 3)
    if not len(triangles):
        return 0.0
    pairs = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    pairs = np.unique(np.sort(pairs, axis=1), axis=0)
    vertices = np.asarray(triangulation.vertices, dtype=np.float64)
    return float(np.hypot(*(vertices[pairs[:, 0]] - vertices[pairs[:, 1]]).T).sum())


def format_report(report_before, report_after=None):
    """The report (or two, before and after refinement) as an aligned text table.

    Examples
    --------
    >>> from earclip_exact.api import triangulate
    >>> t = triangulate([[(0, 0), (4, 0), (3, 1), (0, 1)]])
    >>> print(format_report(quality_report(t), quality_report(t)).splitlines()[0])
                                before       after
    """
    reports = [report_before] if report_after is None else [report_before, report_after]
    lines = [] if report_after is None else [f"{'':24}{'before':>12}{'after':>12}"]
    rows = [("triangles", "triangles", "{:d}"), ("min angle (deg)", "min_angle", "{:.3f}"),
            ("max angle (deg)", "max_angle", "{:.3f}"), ("aspect min", "aspect_min", "{:.3f}"),
            ("aspect median", "aspect_median", "{:.3f}"), ("aspect max", "aspect_max", "{:.4g}"),
            ("total edge length", "total_edge_length", "{:.6g}")]
    for label, key, form in rows:
        lines.append(f"{label:24}" + "".join(f"{format_value(r[key], form):>12}" for r in reports))
    lines.append("angle histogram (deg)")
    for k in range(N_BINS):
        lo = k * BIN_DEGREES
        label = f"  [{lo}, {lo + BIN_DEGREES}{']' if k == N_BINS - 1 else ')'}"
        lines.append(f"{label:24}" + "".join(f"{r['angle_histogram'][k]:>12d}" for r in reports))
    lines.append("aspect = longest edge / shortest altitude (equilateral: 1.155)")
    return "\n".join(lines)


def format_value(value, form):
    """A figure in its format, or '-' when there is none (no triangles)."""
    return "-" if value is None else form.format(value)
