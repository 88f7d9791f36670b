"""Polygon files in chunks, for ``earclip-exact triangulate-many``: read and write.

What it owns: sources (GeoJSON FeatureCollections, GeoJSON lines, GeoParquet) that yield
``Chunk``s of geometries with their attributes (a pyarrow Table), and sinks (GeoParquet, GeoJSON
lines, GeoJSON, ``.npz``) that write ``ChunkResult``s (a chunk's attributes with its batch of
triangulations, statuses and messages) chunk by chunk, in order.
GeoParquet is read a record batch at a time and written a row group at a time, so memory stays
bounded by the chunk size; GeoJSON input is parsed whole; ``.npz`` output is kept whole until
the end. Coordinates are written exactly: WKB doubles, and JSON floats in their shortest
round-trip form. Optional: needs the ``[geo]`` extra (shapely, pyarrow).

May import: ``errors``, numpy, shapely, pyarrow (pyproj where a GeoJSON names a CRS); the batch
itself comes in from the caller (it is read through its columns only).
"""
import json
import os
import sys

import numpy as np

from ..errors import InputError

GEOJSON_LINES = (".geojsonl", ".geojsons", ".geojsonseq", ".jsonl", ".ndjson")
GEOJSON = (".geojson", ".json")
PARQUET = (".parquet", ".geoparquet", ".pq")
NPZ = (".npz",)
_CRS84 = object()  # GeoParquet's default: no "crs" key at all


class Chunk:
    """Polygons to triangulate: ``wkb`` (GeoParquet) or ``geometries`` (GeoJSON mappings)."""

    def __init__(self, attributes, wkb=None, geometries=None):
        self.attributes = attributes
        self.wkb = wkb
        self.geometries = geometries

    def __len__(self):
        return self.attributes.num_rows


class ChunkResult:
    """A chunk's attributes and ``TriangulationBatch``, a status name and an error message (or
    None) a row, and the WKB of each row's triangles where the sink wants it."""

    def __init__(self, attributes, batch, statuses, messages, wkb=None):
        self.attributes = attributes
        self.batch = batch
        self.statuses = statuses
        self.messages = messages
        self.wkb = wkb


# ---------------------------------------------------------------------------------------------
# Sources

def _suffix(path):
    return os.path.splitext(path)[1].lower()


class Source:
    """A polygon file: ``total`` rows, attribute ``columns``, its CRS as GeoParquet metadata,
    and ``chunks(size)``."""

    def __init__(self, total, crs, geometry_name, columns, chunks):
        self.total = total
        self.crs = crs
        self.geometry_name = geometry_name
        self.columns = list(columns)
        self._chunks = chunks

    def chunks(self, size):
        return self._chunks(size)

    def check_new_columns(self, *names):
        """Raise InputError if a column to be added is already an attribute of the input."""
        for name in names:
            if name in self.columns:
                raise InputError(f"the input already has a column {name!r}; name the new ones "
                                 f"with --status-column / --error-column")


def open_source(path):
    """The source for ``path`` (``-`` reads GeoJSON or GeoJSON lines from standard input)."""
    suffix = _suffix(path) if path != "-" else ""
    if suffix in PARQUET:
        return _parquet_source(path)
    if path != "-" and not os.path.exists(path):
        raise InputError("no such file", where=path)
    if suffix not in GEOJSON + GEOJSON_LINES + ("",):
        raise InputError(f"unknown input format {suffix!r}; expected GeoJSON ({', '.join(GEOJSON)}), "
                         f"GeoJSON lines ({', '.join(GEOJSON_LINES)}) or GeoParquet "
                         f"({', '.join(PARQUET)})", where=path)
    try:
        text = sys.stdin.read() if path == "-" else open(path, encoding="utf-8").read()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the file ({exc})", where=path) from None
    features, crs = _geojson_features(text, path, lines=suffix in GEOJSON_LINES)
    return _feature_source(features, crs)


def _geojson_features(text, path, lines):
    """The features of a FeatureCollection, a lone Feature or geometry, or GeoJSON lines."""
    stripped = text.lstrip("\x1e \t\r\n")
    if not lines:
        try:
            document = json.loads(text)
        except json.JSONDecodeError as exc:
            if stripped.startswith("{") and "\n" in stripped.strip():
                lines = True  # maybe GeoJSON lines without the usual suffix
            else:
                raise InputError(f"not JSON: {exc}", where=path) from None
        else:
            return _features_of(document, path), _geojson_crs(document, path)
    features = []
    for number, line in enumerate(text.splitlines(), 1):
        line = line.strip("\x1e \t\r")  # RFC 8142 record separators
        if not line:
            continue
        try:
            document = json.loads(line)
        except json.JSONDecodeError as exc:
            raise InputError(f"line {number} is not JSON: {exc}", where=path) from None
        features.extend(_features_of(document, f"{path}, line {number}"))
    return features, _CRS84


def _features_of(document, where):
    if not isinstance(document, dict):
        raise InputError(f"expected a GeoJSON object, got {type(document).__name__}", where=where)
    kind = document.get("type")
    if kind == "FeatureCollection":
        features = document.get("features")
        if not isinstance(features, list):
            raise InputError("a FeatureCollection without a list of features", where=where)
        return features
    if kind == "Feature":
        return [document]
    if kind in ("Polygon", "MultiPolygon", "GeometryCollection", "Point", "LineString",
                "MultiPoint", "MultiLineString"):
        return [{"type": "Feature", "properties": {}, "geometry": document}]
    raise InputError(f"expected GeoJSON features, got type {kind!r}", where=where)


def _geojson_crs(document, where):
    """RFC 7946 GeoJSON is CRS84; an old-style named ``crs`` member is kept (with pyproj)."""
    named = document.get("crs") if isinstance(document, dict) else None
    if not named:
        return _CRS84
    try:
        import pyproj
        return pyproj.CRS.from_user_input(named["properties"]["name"]).to_json_dict()
    except Exception:  # noqa: BLE001 - a CRS we cannot read is reported, not guessed
        raise InputError(f"cannot read the GeoJSON crs member {named!r} (pyproj needed)",
                         where=where) from None


def _feature_source(features, crs):
    import pyarrow as pa
    rows, geometries = [], []
    for feature in features:
        if not isinstance(feature, dict) or feature.get("type") != "Feature":
            rows.append({})
            geometries.append(feature)  # triangulate says what is wrong with it
            continue
        properties = feature.get("properties") or {}
        row = dict(properties) if isinstance(properties, dict) else {"properties": properties}
        if "id" in feature and "id" not in row:
            row = {"id": feature["id"], **row}
        rows.append(row)
        geometries.append(feature.get("geometry"))
    attributes = _attributes_table(rows, len(features), pa)

    def chunks(size):
        for start in range(0, len(features), size):
            yield Chunk(attributes.slice(start, size), geometries=geometries[start:start + size])

    return Source(len(features), crs, "geometry", attributes.column_names, chunks)


def _attributes_table(rows, count, pa):
    """Feature properties as columns; a column of mixed types is kept as JSON text."""
    names = list(dict.fromkeys(name for row in rows for name in row))
    columns = {}
    for name in names:
        values = [row.get(name) for row in rows]
        try:
            columns[name] = pa.array(values)
        except (pa.ArrowInvalid, pa.ArrowTypeError, pa.ArrowNotImplementedError, OverflowError):
            columns[name] = pa.array([None if v is None else json.dumps(v) for v in values])
    if not columns:
        return pa.table({"__row": pa.nulls(count)}).drop(["__row"])
    return pa.table(columns)


def _parquet_source(path):
    import pyarrow as pa
    import pyarrow.parquet as pq
    try:
        handle = pq.ParquetFile(path)
    except (OSError, pa.ArrowInvalid) as exc:
        raise InputError(f"cannot read GeoParquet ({exc})", where=path) from None
    metadata = handle.schema_arrow.metadata or {}
    if b"geo" not in metadata:
        raise InputError("a Parquet file without GeoParquet 'geo' metadata", where=path)
    geo = json.loads(metadata[b"geo"])
    name = geo.get("primary_column", "geometry")
    column = geo.get("columns", {}).get(name, {})
    if column.get("encoding", "WKB").upper() != "WKB":
        raise InputError(f"geometry encoding {column.get('encoding')!r}; only WKB is read", where=path)
    crs = column["crs"] if "crs" in column else _CRS84

    def chunks(size):
        for record in handle.iter_batches(batch_size=size):
            table = pa.Table.from_batches([record])
            wkb = np.asarray(table.column(name).to_pylist(), dtype=object)
            yield Chunk(table.drop([name]), wkb=wkb)

    columns = [c for c in handle.schema_arrow.names if c != name]
    return Source(handle.metadata.num_rows, crs, name, columns, chunks)


# ---------------------------------------------------------------------------------------------
# Sinks

def open_sink(path, crs, geometry_name, status_column="status", error_column="error",
              geometry_collection=False):
    """The sink for ``path`` by its suffix; ``sink.wants_wkb`` says whether chunks need WKB."""
    suffix = _suffix(path)
    kinds = {**{s: ParquetSink for s in PARQUET}, **{s: GeoJSONLinesSink for s in GEOJSON_LINES},
             **{s: GeoJSONSink for s in GEOJSON}, **{s: NpzSink for s in NPZ}}
    if suffix not in kinds:
        raise InputError(f"unknown output format {suffix!r}; expected GeoParquet "
                         f"({', '.join(PARQUET)}), GeoJSON lines ({', '.join(GEOJSON_LINES)}), "
                         f"GeoJSON or .npz", where=path)
    return kinds[suffix](path, crs, geometry_name, status_column, error_column, geometry_collection)


class _Sink:
    wants_wkb = False

    def __init__(self, path, crs, geometry_name, status_column, error_column, geometry_collection):
        self.path, self.crs, self.geometry_name = path, crs, geometry_name
        self.status_column, self.error_column = status_column, error_column
        self.geometry_collection = geometry_collection

    def _open(self, mode="w"):
        try:
            return open(self.path, mode, encoding="utf-8") if "b" not in mode else open(self.path, mode)
        except OSError as exc:
            raise InputError(f"cannot write ({exc.strerror or exc})", where=self.path) from None


class ParquetSink(_Sink):
    """GeoParquet 1.1, WKB geometry, one row group per chunk."""

    wants_wkb = True

    def __init__(self, *args):
        super().__init__(*args)
        self.writer = None
        self.schema = None

    def write(self, result):
        import pyarrow as pa
        import pyarrow.parquet as pq
        table = result.attributes
        table = table.append_column(self.status_column, pa.array(result.statuses, pa.string()))
        table = table.append_column(self.error_column, pa.array(result.messages, pa.string()))
        table = table.append_column(self.geometry_name, pa.array(list(result.wkb), pa.binary()))
        if self.writer is None:
            column = {"encoding": "WKB",
                      "geometry_types": ["GeometryCollection" if self.geometry_collection
                                         else "MultiPolygon"]}
            if self.crs is not _CRS84:
                column["crs"] = self.crs
            geo = {"version": "1.1.0", "primary_column": self.geometry_name,
                   "columns": {self.geometry_name: column}}
            self.schema = table.schema.with_metadata({b"geo": json.dumps(geo).encode()})
            try:
                self.writer = pq.ParquetWriter(self.path, self.schema)
            except OSError as exc:
                raise InputError(f"cannot write ({exc})", where=self.path) from None
        self.writer.write_table(table.cast(self.schema))

    def close(self):
        if self.writer is None:  # no chunk at all: an empty file with the columns
            self.write(ChunkResult(_empty_attributes(), None, [], [], wkb=[]))
        self.writer.close()


def _geometry_json(batch, i, geometry_collection, status):
    """The triangles of polygon i as a GeoJSON geometry (exact floats), or None."""
    if status != "ok":
        return None
    triangles = batch.triangles[batch.triangle_offsets[i]:batch.triangle_offsets[i + 1]]
    corners = batch.vertices[np.concatenate([triangles, triangles[:, :1]], axis=1)].tolist()
    if geometry_collection:
        return {"type": "GeometryCollection",
                "geometries": [{"type": "Polygon", "coordinates": [ring]} for ring in corners]}
    return {"type": "MultiPolygon", "coordinates": [[ring] for ring in corners]}


def _feature_lines(self, result):
    rows = result.attributes.to_pylist()
    for i, row in enumerate(rows):
        row[self.status_column] = result.statuses[i]
        row[self.error_column] = result.messages[i]
        geometry = _geometry_json(result.batch, i, self.geometry_collection, result.statuses[i])
        feature = {"type": "Feature", "properties": row, "geometry": geometry}
        yield json.dumps(feature, default=str, allow_nan=False)


class GeoJSONLinesSink(_Sink):
    """One GeoJSON Feature a line, properties with the status and error."""

    def write(self, result):
        if not hasattr(self, "handle"):
            self.handle = self._open()
        for line in _feature_lines(self, result):
            self.handle.write(line + "\n")

    def close(self):
        if not hasattr(self, "handle"):
            self.handle = self._open()
        self.handle.close()


class GeoJSONSink(_Sink):
    """A GeoJSON FeatureCollection, written feature by feature."""

    def write(self, result):
        if not hasattr(self, "handle"):
            self.handle = self._open()
            self.handle.write('{"type": "FeatureCollection", "features": [\n')
            self.first = True
        for line in _feature_lines(self, result):
            self.handle.write(("" if self.first else ",\n") + line)
            self.first = False

    def close(self):
        if not hasattr(self, "handle"):
            self.write(ChunkResult(_empty_attributes(), None, [], []))
        self.handle.write("\n]}\n")
        self.handle.close()


def _empty_attributes():
    import pyarrow as pa
    return pa.table({"x": pa.array([], pa.int8())}).drop(["x"])


class NpzSink(_Sink):
    """The batch columns of the whole run in one ``.npz`` (kept in memory until the end).

    Arrays: vertices (K, 2), triangles (M, 3) into vertices, vertex_offsets and
    triangle_offsets (P + 1), n_input (P,), status (P,) int8 (0 ok, 1 rejected, 2 input error,
    3 missing), error (P,) str (empty where there is none).
    """

    def __init__(self, *args):
        super().__init__(*args)
        self.parts, self.messages = [], []

    def write(self, result):
        self.parts.append(result.batch)
        self.messages.extend(m or "" for m in result.messages)

    def close(self):
        parts = self.parts
        vertex_base = np.cumsum([0] + [len(b.vertices) for b in parts])
        arrays = {
            "vertices": _stack([b.vertices for b in parts], (0, 2), np.float64),
            "triangles": _stack([b.triangles + base for b, base in zip(parts, vertex_base)],
                                (0, 3), np.int64),
            "vertex_offsets": _offsets([np.diff(b.vertex_offsets) for b in parts]),
            "triangle_offsets": _offsets([np.diff(b.triangle_offsets) for b in parts]),
            "n_input": _stack([b.n_input for b in parts], (0,), np.int64),
            "status": _stack([b.status for b in parts], (0,), np.int8),
            "error": np.array(self.messages, dtype=str),
        }
        try:
            np.savez_compressed(self.path, **arrays)
        except OSError as exc:
            raise InputError(f"cannot write ({exc.strerror or exc})", where=self.path) from None


def _stack(arrays, empty_shape, dtype):
    return np.concatenate(arrays).astype(dtype) if arrays else np.zeros(empty_shape, dtype=dtype)


def _offsets(sizes):
    sizes = _stack(sizes, (0,), np.int64)
    return np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
