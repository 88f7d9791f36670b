"""Reading and writing the file formats: earcut's rings JSON, GeoJSON, triangle lists.

This module only moves data between files and Python lists; it decides nothing about geometry.
"""
import json

from ..errors import InputError


def read_json(path):
    """Load a JSON document from a path, or from standard input when path is ``"-"``."""
    import sys
    try:
        if path == "-":
            return json.load(sys.stdin)
        with open(path, encoding="utf-8") as handle:
            return json.load(handle)
    except OSError as exc:
        raise InputError(f"cannot read the file ({exc.strerror or exc})", where=str(path)) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"not valid JSON ({exc})", where=str(path)) from None
    except RecursionError:
        raise InputError("JSON nested too deeply to read (a polygon needs four levels)",
                         where=str(path)) from None


def polygon_from_json(document):
    """Return the polygon(s) of a JSON document as given: a list of rings, or a GeoJSON mapping.

    Accepts earcut's rings format (a list of rings, each a list of ``[x, y]``), a GeoJSON
    Polygon or MultiPolygon geometry, a Feature holding one, or a FeatureCollection with exactly
    one feature.
    """
    if isinstance(document, dict):
        kind = document.get("type")
        if kind == "FeatureCollection":
            features = document.get("features") or []
            if len(features) != 1:
                raise InputError(f"a FeatureCollection with {len(features)} features; expected one")
            document = features[0]
            kind = document.get("type") if isinstance(document, dict) else None
        if kind == "Feature":
            document = document.get("geometry")
            kind = document.get("type") if isinstance(document, dict) else None
        if kind not in ("Polygon", "MultiPolygon"):
            raise InputError(f"GeoJSON geometry of type {kind!r}; expected Polygon or MultiPolygon")
        return document
    if isinstance(document, list):
        return document
    raise InputError(f"expected a list of rings or a GeoJSON object, got {type(document).__name__}")


def write_json(path, document):
    """Write a JSON document to a path, or to standard output when path is ``"-"``."""
    import sys
    text = json.dumps(document, separators=(",", ":"))
    if path == "-":
        sys.stdout.write(text + "\n")
        return
    try:
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text + "\n")
    except OSError as exc:
        raise InputError(f"cannot write the file ({exc.strerror or exc})", where=str(path)) from None
