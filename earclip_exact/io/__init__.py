"""Input and output for people and files: JSON, GeoJSON and triangle files (``formats``), SVG
drawings of rings, triangles and defects (``render``), and a Triangulation as mesh files and
other libraries' mesh objects (``meshes``: meshio, trimesh, shapely, GeoJSON, WKT, Triangle's
files).

May import: ``earclip_exact.errors``, the validator (``render`` draws its defects), numpy and the
standard library; never the triangulator. meshio, trimesh and shapely (the ``[mesh]`` extra) are
imported inside the functions that need them.
"""
